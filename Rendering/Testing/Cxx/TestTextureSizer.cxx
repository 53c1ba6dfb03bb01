// SPDX-License-Identifier: BSD-3-Clause
// Texture sizes from the screen: the projected cell size of a grid seen by a camera (exact
// for a box grid under a parallel projection), the per-axis factors, the memory budget that
// scales them down or refuses them, and vtkCToCSpaceResample's AxisSamplingFactors.
#include "CurviFlowTestMacros.h"
#include "TextureSizeKernel.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearTextureSizer.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStructuredGrid.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <string>

namespace
{
/// A box grid of @p nx x @p ny x @p nz nodes over [0, 2] x [0, 1] x [0, 1] with a uniform
/// flow along x.
vtkSmartPointer<vtkStructuredGrid> BoxGrid(int nx, int ny, int nz)
{
  vtkNew<vtkPoints> pts;
  vtkNew<vtkDoubleArray> v;
  v->SetName("Velocity");
  v->SetNumberOfComponents(3);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
      {
        pts->InsertNextPoint(2.0 * i / (nx - 1), double(j) / (ny - 1), double(k) / (nz - 1));
        v->InsertNextTuple3(1.0, 0.0, 0.0);
      }
  auto g = vtkSmartPointer<vtkStructuredGrid>::New();
  g->SetDimensions(nx, ny, nz);
  g->SetPoints(pts);
  g->GetPointData()->SetVectors(v);
  return g;
}

/// A parallel camera looking down -z at the centre of @p g, showing @p height world units
/// over the viewport's height.
void LookDownZ(vtkCamera* cam, vtkStructuredGrid* g, double height)
{
  double b[6];
  g->GetBounds(b);
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  cam->ParallelProjectionOn();
  cam->SetFocalPoint(c);
  cam->SetPosition(c[0], c[1], c[2] + 10.0);
  cam->SetViewUp(0, 1, 0);
  cam->SetParallelScale(0.5 * height);
  cam->SetClippingRange(1.0, 20.0);
}

int CheckKernel()
{
  // Budget scaling: the largest common scale that fits, factors never below 1.
  const std::vector<std::array<int, 3>> nodes = { { { 11, 11, 11 } }, { { 5, 5, 5 } } };
  const curviflow::TextureSizing free =
    curviflow::SizeTextures(nodes, { { 40.0, 20.0, 0.5 } }, 2.0, 16.0, 1 << 30);
  CF_CHECK(!free.Limited);
  CF_CHECK(free.Factors[0] == 16.0 && free.Factors[1] == 10.0 && free.Factors[2] == 1.0);
  CF_CHECK(free.Texels == 161 * 101 * 11 + 65 * 41 * 5);
  const std::int64_t limit = 50000;
  const curviflow::TextureSizing capped =
    curviflow::SizeTextures(nodes, { { 40.0, 20.0, 0.5 } }, 2.0, 16.0, limit);
  CF_CHECK(capped.Limited && capped.Texels <= limit);
  CF_CHECK(capped.Factors[2] == 1.0 && capped.Factors[0] > capped.Factors[1]);
  // Within the bisection's tolerance of the largest scale that fits.
  const double s = capped.Factors[0] / 16.0 + 2e-3;
  const std::array<double, 3> larger = { { 16.0 * s, std::max(1.0, 10.0 * s), 1.0 } };
  CF_CHECK(curviflow::TexelsAt(nodes[0], larger) + curviflow::TexelsAt(nodes[1], larger) > limit);
  return EXIT_SUCCESS;
}

int CheckSizer()
{
  // 21 x 11 x 6 nodes over [0,2]x[0,1]x[0,1]: cells 0.1 x 0.1 x 0.2. Looking down z with 1.25
  // world units over 500 pixels: 40 px per 0.1, so 40 px per cell along i and j; k is along
  // the view: no length.
  auto grid = BoxGrid(21, 11, 6);
  vtkNew<vtkCamera> cam;
  LookDownZ(cam, grid, 1.25);
  vtkNew<vtkCurvilinearTextureSizer> sizer;
  sizer->SetPixelsPerTexel(4.0);
  CF_CHECK(sizer->Compute(grid, cam, 1000, 500));
  double px[3], f[3];
  sizer->GetPixelsPerCell(px);
  sizer->GetAxisSamplingFactors(f);
  CF_CHECK_MSG(std::abs(px[0] - 40.0) < 1e-3 && std::abs(px[1] - 40.0) < 1e-3 && px[2] < 1e-3,
    px[0] << " " << px[1] << " " << px[2]);
  CF_CHECK(std::abs(f[0] - 10.0) < 1e-4 && std::abs(f[1] - 10.0) < 1e-4 && f[2] == 1.0);
  CF_CHECK(!sizer->GetBudgetLimited() && sizer->GetTexelCount() == 201 * 101 * 6);

  // The same grid in a multiblock twice shares one budget: scaled down to fit 8 MiB.
  vtkNew<vtkMultiBlockDataSet> mb;
  mb->SetBlock(0, grid);
  mb->SetBlock(1, BoxGrid(21, 11, 6));
  sizer->SetMemoryBudget(8.0);
  CF_CHECK(sizer->Compute(mb, cam, 1000, 500));
  CF_CHECK(sizer->GetBudgetLimited());
  CF_CHECK(sizer->MemoryOf(sizer->GetTexelCount()) <= 8.0);
  CF_CHECK(sizer->MemoryOf(sizer->GetTexelCount()) > 7.5);

  // The factors size vtkCToCSpaceResample's texture: T = round(f (N - 1)) + 1 per axis.
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputData(grid);
  const double factors[3] = { 2.5, 1.5, 1.0 };
  cspace->SetAxisSamplingFactors(factors);
  cspace->Update();
  int dims[3];
  vtkImageData::SafeDownCast(cspace->GetOutputDataObject(0))->GetDimensions(dims);
  CF_CHECK_MSG(
    dims[0] == 51 && dims[1] == 16 && dims[2] == 6, dims[0] << " " << dims[1] << " " << dims[2]);
  return EXIT_SUCCESS;
}

int CheckRefusals()
{
  auto grid = BoxGrid(21, 11, 6); // 1386 nodes: 0.17 MiB at 128 bytes per texel
  vtkNew<vtkCamera> cam;
  LookDownZ(cam, grid, 1.25);
  vtkNew<vtkCurvilinearTextureSizer> sizer;
  vtkNew<vtkTest::ErrorObserver> errors;
  sizer->AddObserver(vtkCommand::ErrorEvent, errors);
  sizer->AddObserver(vtkCommand::WarningEvent, errors);
  // An explicit factor above the budget is refused, naming the size and the budget.
  sizer->SetMemoryBudget(1.0);
  CF_CHECK(sizer->CheckBudget(grid, 1.5));
  CF_CHECK(!sizer->CheckBudget(grid, 4.0));
  CF_CHECK(errors->GetError() &&
    errors->GetErrorMessage().find("above the memory budget of 1") != std::string::npos);
  errors->Clear();
  // One texel per node above the budget.
  sizer->SetMemoryBudget(0.1);
  CF_CHECK(!sizer->Compute(grid, cam, 1000, 500));
  CF_CHECK(errors->GetError() &&
    errors->GetErrorMessage().find("One texel per grid node already needs 1386 texels") !=
      std::string::npos);
  errors->Clear();
  // A NaN property: refused by its setter, naming it (the value stays); no grid, no viewport.
  sizer->SetPixelsPerTexel(std::nan(""));
  CF_CHECK(errors->GetError() &&
    errors->GetErrorMessage().find("PixelsPerTexel nan is out of range") != std::string::npos &&
    sizer->GetPixelsPerTexel() == 1.0);
  errors->Clear();
  sizer->SetPixelsPerTexel(1.0);
  CF_CHECK(!sizer->CheckBudget(grid, std::nan("")) && errors->GetError());
  errors->Clear();
  vtkNew<vtkImageData> image;
  CF_CHECK(!sizer->Compute(image, cam, 1000, 500) && errors->GetError());
  errors->Clear();
  sizer->SetMemoryBudget(512.0);
  CF_CHECK(!sizer->Compute(grid, cam, 0, 500) && errors->GetError());
  errors->Clear();
  // The grid behind the camera: a warning, one texel per node.
  cam->SetPosition(1.0, 0.5, -10.0);
  cam->SetFocalPoint(1.0, 0.5, -20.0);
  CF_CHECK(sizer->Compute(grid, cam, 1000, 500));
  CF_CHECK(errors->GetWarning());
  double f[3];
  sizer->GetAxisSamplingFactors(f);
  CF_CHECK(f[0] == 1.0 && f[1] == 1.0 && f[2] == 1.0);
  return EXIT_SUCCESS;
}
} // namespace

int TestTextureSizer(int, char*[])
{
  if (CheckKernel() != EXIT_SUCCESS || CheckSizer() != EXIT_SUCCESS ||
    CheckRefusals() != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  std::cout << "texture sizes from the screen: exact cell sizes, budgets honoured" << std::endl;
  return EXIT_SUCCESS;
}
