// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowFlowScales.h
 * @brief The flow's own scales of structured grids (FlowScaleKernel.h) measured from VTK data:
 * the volume-weighted median speed, the mean flow direction, the body length from the walls
 * (vtkCurvilinearWallFilter's output) or the domain. The front ends set the default run in
 * these terms (curviflow::PlanTravel).
 */
#ifndef CurviFlowFlowScales_h
#define CurviFlowFlowScales_h

#include "CurviFlowFiltersModule.h" // for export macro
#include "FlowScaleKernel.h"        // for FlowScales

#include <string>
#include <vector>

class vtkPolyData;
class vtkStructuredGrid;

namespace curviflow
{
/**
 * The scales of the flow on @p grids (point vectors @p velocity, 3 components) with the wall
 * surface @p walls (nullptr or empty: none). False, with the reason in @p error, when a grid
 * lacks the array or no cell carries a finite velocity and a volume.
 */
CURVIFLOWFILTERS_EXPORT bool MeasureFlowScales(const std::vector<vtkStructuredGrid*>& grids,
  const std::string& velocity, vtkPolyData* walls, FlowScales& scales, std::string& error);

/**
 * The direction of the sum of @p grids' point vectors @p velocity (unit; the finite tuples;
 * zero when they sum to nothing or a grid lacks the array as three components).
 */
CURVIFLOWFILTERS_EXPORT void MeanFlowDirection(
  const std::vector<vtkStructuredGrid*>& grids, const std::string& velocity, double direction[3]);
}

#endif
