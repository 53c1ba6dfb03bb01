// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowFlowScales.h"

#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStructuredGrid.h"

#include <sstream>

namespace curviflow
{
bool MeasureFlowScales(const std::vector<vtkStructuredGrid*>& grids, const std::string& velocity,
  vtkPolyData* walls, FlowScales& scales, std::string& error)
{
  FlowScaleAccumulator acc;
  std::vector<double> points, vectors;
  for (std::size_t b = 0; b < grids.size(); ++b)
  {
    vtkStructuredGrid* grid = grids[b];
    vtkDataArray* v = grid ? grid->GetPointData()->GetArray(velocity.c_str()) : nullptr;
    if (!v || v->GetNumberOfComponents() != 3)
    {
      error = "block " + std::to_string(b) + " has no 3-component point array '" + velocity + "'";
      return false;
    }
    const vtkIdType n = grid->GetNumberOfPoints();
    points.resize(3 * static_cast<std::size_t>(n));
    vectors.resize(3 * static_cast<std::size_t>(n));
    for (vtkIdType t = 0; t < n; ++t)
    {
      grid->GetPoint(t, &points[3 * t]);
      v->GetTuple(t, &vectors[3 * t]);
    }
    int dims[3];
    grid->GetDimensions(dims);
    acc.AddBlock(dims, points.data(), vectors.data());
  }
  if (walls && walls->GetNumberOfPoints() > 0)
  {
    points.resize(3 * static_cast<std::size_t>(walls->GetNumberOfPoints()));
    for (vtkIdType t = 0; t < walls->GetNumberOfPoints(); ++t)
    {
      walls->GetPoint(t, &points[3 * t]);
    }
    acc.AddWallPoints(points.data(), walls->GetNumberOfPoints());
  }
  scales = acc.Finish();
  if (scales.Cells == 0)
  {
    error = "no cell of the grid has a finite velocity and a volume: the flow has no scale";
    return false;
  }
  return true;
}

std::string FlowScalesSummary(const FlowScales& s)
{
  std::ostringstream o;
  o << "reference speed " << s.ReferenceSpeed << " (volume-weighted median), body length "
    << s.BodyLength
    << (s.FromWalls ? " (the walls along the mean flow)"
                    : " (the domain along the mean flow: no walls)")
    << ", mean flow (" << s.MeanFlow[0] << ", " << s.MeanFlow[1] << ", " << s.MeanFlow[2] << ")";
  return o.str();
}
}
