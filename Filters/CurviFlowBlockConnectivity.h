// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowBlockConnectivity.h
 * @brief The block-to-block interfaces of structured grids as field data (the adapter of
 * BlockConnectivityKernel; its array names are in CurviFlowFieldContract.h).
 */
#ifndef CurviFlowBlockConnectivity_h
#define CurviFlowBlockConnectivity_h

#include "BlockConnectivityKernel.h"

#include <vector>

class vtkFieldData;
class vtkStructuredGrid;

namespace curviflow
{

/**
 * The interfaces between @p grids (nodes coinciding within @p relativeTolerance of the
 * diagonal of their bounding box), put on @p fd as names::BlockInterfaces and the counts;
 * @p report receives what the kernel reported, @p ghosts (when given) every block's ghost
 * layers across the interfaces (InterfaceGhostLayers).
 */
std::vector<BlockInterface> AddBlockConnectivity(const std::vector<vtkStructuredGrid*>& grids,
  double relativeTolerance, vtkFieldData* fd, ConnectivityReport& report,
  std::vector<GhostLayers>* ghosts = nullptr);

} // namespace curviflow

#endif
