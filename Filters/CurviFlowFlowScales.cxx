// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowFlowScales.h"

#include "CurviFlowGridPoints.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStructuredGrid.h"

#include <cmath>

namespace curviflow
{
bool MeasureFlowScales(const std::vector<vtkStructuredGrid*>& grids, const std::string& velocity,
  vtkPolyData* walls, FlowScales& scales, std::string& error)
{
  FlowScaleAccumulator acc;
  std::vector<double> vectors;
  for (std::size_t b = 0; b < grids.size(); ++b)
  {
    vtkStructuredGrid* grid = grids[b];
    vtkDataArray* v = grid ? grid->GetPointData()->GetArray(velocity.c_str()) : nullptr;
    if (!v || v->GetNumberOfComponents() != 3)
    {
      error = "block " + std::to_string(b) + " has no 3-component point array '" + velocity + "'";
      return false;
    }
    const GridPoints points(grid);
    vectors.resize(points.Points.size());
    for (vtkIdType t = 0; t < grid->GetNumberOfPoints(); ++t)
    {
      v->GetTuple(t, &vectors[3 * t]);
    }
    acc.AddBlock(points.View.Dims, points.Points.data(), vectors.data());
  }
  if (walls && walls->GetNumberOfPoints() > 0)
  {
    std::vector<double> wall(3 * static_cast<std::size_t>(walls->GetNumberOfPoints()));
    for (vtkIdType t = 0; t < walls->GetNumberOfPoints(); ++t)
    {
      walls->GetPoint(t, &wall[3 * t]);
    }
    acc.AddWallPoints(wall.data(), walls->GetNumberOfPoints());
  }
  scales = acc.Finish();
  if (scales.Cells == 0)
  {
    error = "no cell of the grid has a finite velocity and a volume: the flow has no scale";
    return false;
  }
  return true;
}

void MeanFlowDirection(
  const std::vector<vtkStructuredGrid*>& grids, const std::string& velocity, double m[3])
{
  m[0] = m[1] = m[2] = 0.0;
  for (vtkStructuredGrid* g : grids)
  {
    vtkDataArray* v = g->GetPointData()->GetArray(velocity.c_str());
    for (vtkIdType t = 0; v && v->GetNumberOfComponents() == 3 && t < v->GetNumberOfTuples(); ++t)
    {
      double x[3];
      v->GetTuple(t, x);
      if (std::isfinite(x[0] + x[1] + x[2]))
        vtkMath::Add(m, x, m);
    }
  }
  vtkMath::Normalize(m);
}
}
