// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowChimera.h
 * @brief Overlapping (Chimera) blocks as field data: the donors of the fringe nodes (the
 * adapter of ChimeraDonorKernel; array names in CurviFlowFieldContract.h).
 */
#ifndef CurviFlowChimera_h
#define CurviFlowChimera_h

#include "ChimeraDonorKernel.h"

#include <vector>

class vtkFieldData;
class vtkStructuredGrid;

namespace curviflow
{
/**
 * The donors of the fringe nodes of @p grids (point array @p blanking with negative values;
 * grids without it, or without negative values, have none), put on @p fd as
 * names::ChimeraDonors with the counts, when there is a fringe node at all.
 */
ChimeraReport AddChimeraDonors(
  const std::vector<vtkStructuredGrid*>& grids, const char* blanking, vtkFieldData* fd);

/// The donors on @p fd (names::ChimeraDonors; empty without it or when malformed).
std::vector<ChimeraDonor> ReadChimeraDonors(vtkFieldData* fd);
} // namespace curviflow

#endif
