// SPDX-License-Identifier: BSD-3-Clause
// The LOX post (real data, an O-grid with a periodic j seam and IBlank): a P-Space rake of
// dye upstream of the post, advected in C-Space across the seam and rendered per cell. The
// seam is invisible: relabelling the grid so that the seam lies elsewhere (j' = j + 38 mod
// 75) and running the whole pipeline again gives the same picture. Image regression test on
// the original labelling. Boundary subdivision stays close to the per-cell picture. (j = 0 lies
// downstream of the post, in its wake; j = 38 upstream, on the stagnation line the middle seeds of
// the rake follow, so the relabelled seam runs through the dye.)
#include "CurviFlowData.h"
#include "CurviFlowImageCompare.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkTextureAdvection.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <iostream>
#include <vector>

namespace
{
/// The grid with its j index shifted by @p shift along the periodic seam (plane N-1 == 0).
vtkSmartPointer<vtkStructuredGrid> ShiftSeam(vtkStructuredGrid* g, int shift)
{
  int nd[3];
  g->GetDimensions(nd);
  const int period = nd[1] - 1;
  auto out = vtkSmartPointer<vtkStructuredGrid>::New();
  out->SetDimensions(nd);
  vtkNew<vtkPoints> pts;
  out->GetPointData()->CopyAllocate(g->GetPointData());
  vtkIdType q = 0;
  for (int k = 0; k < nd[2]; ++k)
    for (int j = 0; j < nd[1]; ++j)
      for (int i = 0; i < nd[0]; ++i)
      {
        const int js = (j + shift) % period;
        const vtkIdType p = (vtkIdType(k) * nd[1] + js) * nd[0] + i;
        pts->InsertNextPoint(g->GetPoint(p));
        out->GetPointData()->CopyData(g->GetPointData(), p, q++);
      }
  out->SetPoints(pts);
  return out;
}

struct Picture
{
  vtkNew<vtkCToCSpaceResample> CSpace;
  vtkNew<vtkTextureAdvection> Advection;
  vtkNew<vtkPolyData> Rake;
  vtkNew<vtkCurvilinearSliceMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkColorTransferFunction> Color;
  vtkNew<vtkPiecewiseFunction> Opacity;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;

  explicit Picture(vtkStructuredGrid* grid)
  {
    this->CSpace->SetInputData(grid);
    this->CSpace->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
    vtkNew<vtkPoints> rp;
    vtkNew<vtkCellArray> rl;
    std::vector<vtkIdType> ids;
    for (int s = 0; s < 9; ++s)
    {
      rp->InsertNextPoint(-3.0, -2.0 + 4.0 * s / 8.0, 2.4);
      ids.push_back(s);
    }
    rl->InsertNextCell(9, ids.data());
    this->Rake->SetPoints(rp);
    this->Rake->SetLines(rl);
    this->Advection->SetInputConnection(this->CSpace->GetOutputPort());
    this->Advection->SetGridData(grid);
    this->Advection->SetSeedData(this->Rake);
    this->Advection->SetInitialTexture(vtkTextureAdvection::DYE_SEEDS);
    this->Advection->SetDyeRadius(0.4);
    this->Advection->ContinuousInjectionOn();
    this->Advection->SetAttenuation(0.01);
    this->Advection->SetIntegrator(vtkTextureAdvection::RK4);
    this->Advection->SetNumberOfSteps(120);
    this->Advection->SetTimeStep(0.08);
    this->Mapper->SetInputData(grid);
    this->Mapper->SetTextureConnection(this->Advection->GetOutputPort());
    this->Mapper->SetSampleDistance(0.1);
    this->Color->AddRGBPoint(0.0, 0.1, 0.3, 0.9);
    this->Color->AddRGBPoint(0.6, 0.2, 0.9, 0.8);
    this->Color->AddRGBPoint(1.0, 1.0, 0.9, 0.4);
    this->Opacity->AddPoint(0.0, 0.0);
    this->Opacity->AddPoint(0.05, 0.0);
    this->Opacity->AddPoint(1.0, 0.9);
    this->Property->SetColor(this->Color);
    this->Property->SetScalarOpacity(this->Opacity);
    this->Property->SetInterpolationTypeToLinear();
    this->Property->SetScalarOpacityUnitDistance(0.3);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->SetBackground(0.0, 0.0, 0.0);
    this->Window->SetSize(360, 270);
    this->Window->SetMultiSamples(0);
    this->Window->AddRenderer(this->Renderer);
    vtkCamera* cam = this->Renderer->GetActiveCamera();
    cam->SetFocalPoint(2.0, 0.0, 1.5);
    cam->SetPosition(-3.0, -9.0, 9.0);
    cam->SetViewUp(0.0, 0.0, 1.0);
    cam->SetClippingRange(1.0, 60.0);
  }
};
}

int TestSliceMapperLOXPost(int argc, char* argv[])
{
  const std::string dir = cfdata::DataDirectory();
  if (dir.empty())
  {
    std::cout << "shared/data not found: skipped" << std::endl;
    return 125;
  }
  auto grid = cfdata::ReadPlot3D(dir + "/lox_post/postxyz.bin", dir + "/lox_post/postq.bin");
  if (!grid)
  {
    return EXIT_FAILURE;
  }
  auto shifted = ShiftSeam(grid, 38);
  Picture b(shifted);
  b.Window->Render();
  const auto moved = cftest::Capture(b.Window);
  Picture a(grid);
  a.Window->Render();
  const auto original = cftest::Capture(a.Window);
  double mean;
  int max;
  cftest::Difference(original, moved, mean, max);
  long differ = 0;
  for (std::size_t i = 0; i < original.size(); ++i)
    differ += std::abs(int(original[i]) - int(moved[i])) > 2 ? 1 : 0;
  std::cout << "LOX post: " << a.Mapper->GetLastTriangleCount() << " triangles, "
            << cftest::Covered(original, 20) << " pixels with dye; seam at j=0 vs j=38: mean |"
            << "difference| " << mean << ", max " << max << ", " << differ
            << " channels differ by more than 2 levels" << std::endl;
  if (cftest::Covered(original, 20) < 2000 || mean > 0.05 || differ > 20)
  {
    return EXIT_FAILURE;
  }
  // Boundary subdivision of the O-grid: its fill triangles cross the seam and are cut there
  // (WrapPeriodic). The wall-clustered radial index is far from linear in P-Space, so the
  // picture needs deeper refinement here than on the blunt fin; it converges to the per-cell
  // one.
  a.Mapper->SetModeToBoundarySubdivision();
  double meanB[2];
  for (int depth : { 2, 3 })
  {
    a.Mapper->SetSubdivisionDepth(depth);
    a.Window->Render();
    int maxB;
    cftest::Difference(original, cftest::Capture(a.Window), meanB[depth - 2], maxB);
    std::cout << "boundary subdivision (depth " << depth
              << "): " << a.Mapper->GetLastTriangleCount()
              << " triangles, vs per cell: mean |difference| " << meanB[depth - 2] << ", max "
              << maxB << std::endl;
  }
  if (!(meanB[1] < 0.5 * meanB[0]) || meanB[1] > 1.5)
  {
    return EXIT_FAILURE;
  }
  a.Mapper->SetModeToPerCell();
  a.Window->Render();
  return cftest::CompareWithBaseline(a.Window, argc, argv);
}
