// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowBlockConnectivity.h
 * @brief The block-to-block interfaces of structured grids as field data (the adapter of
 * BlockConnectivityKernel; its array names are in CurviFlowFieldContract.h).
 */
#ifndef CurviFlowBlockConnectivity_h
#define CurviFlowBlockConnectivity_h

#include "BlockConnectivityKernel.h"

#include "vtkType.h"

#include <array>
#include <vector>

class vtkFieldData;
class vtkStructuredGrid;

namespace curviflow
{

/**
 * The last interface search of a filter, reused while its blocks are the same grids with the
 * same points (each grid's modification time, which includes its points') and the tolerance is the
 * same.
 */
struct ConnectivityCache
{
  std::vector<vtkStructuredGrid*> Grids;
  std::vector<vtkMTimeType> Times;
  double Tolerance = -1.0;
  std::vector<BlockInterface> Found;
  ConnectivityReport Report;
  std::vector<GhostLayers> Ghosts;
};

/**
 * The interfaces between @p grids (nodes coinciding within @p relativeTolerance of the
 * diagonal of their bounding box), put on @p fd as names::BlockInterfaces and the counts;
 * @p report receives what the kernel reported, @p ghosts (when given) every block's ghost
 * layers across the interfaces (InterfaceGhostLayers). With @p cache, an unchanged set of
 * blocks reuses the last search (the same results) instead of searching again.
 */
std::vector<BlockInterface> AddBlockConnectivity(const std::vector<vtkStructuredGrid*>& grids,
  double relativeTolerance, vtkFieldData* fd, ConnectivityReport& report,
  std::vector<GhostLayers>* ghosts = nullptr, ConnectivityCache* cache = nullptr);

/**
 * @p grid's points copied into @p points (3 doubles per node, the grid's order) and its node
 * counts into @p dims, as the kernels' block structs take them (BlockNodes, ChimeraBlock):
 * returns points.data().
 */
const double* CopyBlockPoints(
  vtkStructuredGrid* grid, std::vector<double>& points, std::array<int, 3>& dims);

} // namespace curviflow

#endif
