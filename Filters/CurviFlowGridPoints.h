// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowGridPoints.h
 * @brief A vtkStructuredGrid's points as the kernels see them (curviflow::StructuredGrid).
 */
#ifndef CurviFlowGridPoints_h
#define CurviFlowGridPoints_h

#include "CSpaceTransformKernel.h" // for StructuredGrid
#include "vtkStructuredGrid.h"

#include <vector>

namespace curviflow
{
/// The grid's points copied as doubles, and the kernels' view of them (View.Points points
/// into Points: not copyable).
struct GridPoints
{
  std::vector<double> Points;
  StructuredGrid View;

  explicit GridPoints(vtkStructuredGrid* grid)
  {
    Points.resize(3 * static_cast<std::size_t>(grid->GetNumberOfPoints()));
    for (vtkIdType t = 0; t < grid->GetNumberOfPoints(); ++t)
    {
      grid->GetPoint(t, &Points[3 * t]);
    }
    grid->GetDimensions(View.Dims);
    View.Points = Points.data();
  }
  GridPoints(const GridPoints&) = delete;
  GridPoints& operator=(const GridPoints&) = delete;
};
} // namespace curviflow

#endif
