// SPDX-License-Identifier: BSD-3-Clause
// vtkTextureSeeding's DYE_SEEDS: dye at P-Space seed points and along seed lines, located in
// the grid the C-Space image was made from (one block of a multi-block among others).
#include "vtkTextureSeeding.h"
#include "vtkTextureSeedingError.h"

#include "CellLocationKernel.h"
#include "CurviFlowFieldContract.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <sstream>
#include <vector>

namespace
{
/// Samples along a seed segment that leaves the grid (the part inside is dyed at each).
constexpr int PartialSegmentSamples = 1024;
}

bool vtkTextureSeeding::SeedDye(vtkImageData* image, vtkStructuredGrid* grid, vtkPolyData* seeds,
  std::vector<float>& tex, vtkFieldData* results)
{
  using namespace curviflow;
  if (!grid || !seeds)
  {
    cfSeedError("DYE_SEEDS needs the P-Space grid (SetGridConnection) and the seeds "
                "(SetSeedConnection).");
    return false;
  }
  int gd[3];
  grid->GetDimensions(gd);
  vtkDataArray* imgGrid = image->GetFieldData()->GetArray(names::GridDimensions);
  if (!imgGrid || imgGrid->GetNumberOfTuples() != 3 || imgGrid->GetTuple1(0) != gd[0] ||
    imgGrid->GetTuple1(1) != gd[1] || imgGrid->GetTuple1(2) != gd[2])
  {
    cfSeedError("The seeding grid (" << gd[0] << "x" << gd[1] << "x" << gd[2]
                                     << ") is not the grid of the C-Space image.");
    return false;
  }
  std::vector<double> pts(3 * grid->GetNumberOfPoints());
  for (vtkIdType n = 0; n < grid->GetNumberOfPoints(); ++n)
  {
    grid->GetPoint(n, &pts[3 * n]);
  }
  StructuredGrid g;
  std::copy(gd, gd + 3, g.Dims);
  g.Points = pts.data();
  StructuredCellLocator locator;
  if (!locator.Build(g))
  {
    cfSeedError("Seeding in P-Space needs a 3D grid.");
    return false;
  }
  tex.assign(image->GetNumberOfPoints(), 0.0f);
  vtkNew<vtkDoubleArray> coords;
  coords->SetName(names::SeedCSpaceCoordinates);
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(seeds->GetNumberOfPoints());
  std::vector<char> found(seeds->GetNumberOfPoints(), 0);
  vtkIdType located = 0;
  for (vtkIdType s = 0; s < seeds->GetNumberOfPoints(); ++s)
  {
    double x[3];
    seeds->GetPoint(s, x);
    glm::dvec3 xi;
    found[s] = locator.Locate(glm::dvec3(x[0], x[1], x[2]), xi) ? 1 : 0;
    if (!found[s])
    {
      xi = glm::dvec3(-1.0);
    }
    else
    {
      ++located;
      const double c[3] = { xi.x, xi.y, xi.z };
      this->SplatDye(image, c, tex);
    }
    coords->SetTuple3(s, xi.x, xi.y, xi.z);
  }
  this->SeedLines(image, locator, seeds, coords, found, tex);
  MakeSeamConsistent(image, tex);
  results->AddArray(coords);
  vtkNew<vtkIdTypeArray> nLocated, nOutside;
  nLocated->SetName(names::SeedsLocated);
  nLocated->InsertNextValue(located);
  nOutside->SetName(names::SeedsOutside);
  nOutside->InsertNextValue(seeds->GetNumberOfPoints() - located);
  results->AddArray(nLocated);
  results->AddArray(nOutside);
  return true;
}

void vtkTextureSeeding::SeedLines(vtkImageData* image,
  const curviflow::StructuredCellLocator& locator, vtkPolyData* seeds, vtkDataArray* coords,
  const std::vector<char>& found, std::vector<float>& tex) const
{
  // Lines: bisect each segment in P-Space until consecutive C-Space samples are closer than
  // half the dye radius, so that the spheres overlap into a continuous streak.
  vtkCellArray* lines = seeds->GetLines();
  const double maxGap = std::max(0.5 * this->DyeRadius, 1e-3);
  vtkIdType npts;
  const vtkIdType* ids;
  for (lines->InitTraversal(); lines->GetNextCell(npts, ids);)
  {
    for (vtkIdType q = 0; q + 1 < npts; ++q)
    {
      if (!found[ids[q]] && !found[ids[q + 1]])
      {
        continue;
      }
      double a[3], b[3];
      seeds->GetPoint(ids[q], a);
      seeds->GetPoint(ids[q + 1], b);
      if (!found[ids[q]] || !found[ids[q + 1]])
      {
        // The segment leaves this grid (into another block, or out of the domain): the part
        // inside, sampled finely enough that the dye spheres overlap there.
        this->SeedPartialSegment(image, locator, a, b, tex);
        continue;
      }
      struct Segment
      {
        glm::dvec3 Xa, Xb, Ca, Cb;
        int Depth;
      };
      std::vector<Segment> stack;
      double ca[3], cb[3];
      coords->GetTuple(ids[q], ca);
      coords->GetTuple(ids[q + 1], cb);
      stack.push_back({ glm::dvec3(a[0], a[1], a[2]), glm::dvec3(b[0], b[1], b[2]),
        glm::dvec3(ca[0], ca[1], ca[2]), glm::dvec3(cb[0], cb[1], cb[2]), 0 });
      while (!stack.empty())
      {
        const Segment sg = stack.back();
        stack.pop_back();
        if (glm::length(sg.Cb - sg.Ca) <= maxGap || sg.Depth >= 24)
        {
          continue;
        }
        const glm::dvec3 xm = 0.5 * (sg.Xa + sg.Xb);
        glm::dvec3 cm;
        if (!locator.Locate(xm, cm))
        {
          continue; // the segment leaves the grid here
        }
        const double c[3] = { cm.x, cm.y, cm.z };
        this->SplatDye(image, c, tex);
        stack.push_back({ sg.Xa, xm, sg.Ca, cm, sg.Depth + 1 });
        stack.push_back({ xm, sg.Xb, cm, sg.Cb, sg.Depth + 1 });
      }
    }
  }
}

void vtkTextureSeeding::SeedPartialSegment(vtkImageData* image,
  const curviflow::StructuredCellLocator& locator, const double a[3], const double b[3],
  std::vector<float>& tex) const
{
  const glm::dvec3 xa(a[0], a[1], a[2]), xb(b[0], b[1], b[2]);
  for (int s = 0; s <= PartialSegmentSamples; ++s)
  {
    const glm::dvec3 x = xa + (xb - xa) * (double(s) / PartialSegmentSamples);
    glm::dvec3 xi;
    if (locator.Locate(x, xi))
    {
      const double c[3] = { xi.x, xi.y, xi.z };
      this->SplatDye(image, c, tex);
    }
  }
}
