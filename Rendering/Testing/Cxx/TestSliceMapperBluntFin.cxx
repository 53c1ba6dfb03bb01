// SPDX-License-Identifier: BSD-3-Clause
// The blunt fin (real data): sparse noise advected in C-Space and a dye rake over the plate in
// front of the fin (the paper's Fig. 5c), rendered per cell (image regression test) and
// clustered 2x2x2 and by boundary subdivision (each compared with the per-cell image: their
// approximation errors, bounded).
#include "CurviFlowData.h"
#include "CurviFlowImageCompare.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkTextureAdvection.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"
#include "vtkStructuredGridGeometryFilter.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <vector>

int TestSliceMapperBluntFin(int argc, char* argv[])
{
  const std::string dir = cfdata::DataDirectory();
  if (dir.empty())
  {
    std::cout << "shared/data not found: skipped" << std::endl;
    return 125;
  }
  auto grid =
    cfdata::ReadPlot3D(dir + "/bluntfin/bluntfinxyz.bin", dir + "/bluntfin/bluntfinq.bin");
  if (!grid)
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkCToCSpaceResample> cs;
  cs->SetInputData(grid);
  cs->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");

  // A rake of particles over the plate in front of the fin.
  vtkNew<vtkPoints> rp;
  vtkNew<vtkCellArray> rl;
  std::vector<vtkIdType> ids;
  for (int s = 0; s < 16; ++s)
  {
    rp->InsertNextPoint(-5.0, 0.2 + 4.0 * s / 15.0, 1.2);
    ids.push_back(s);
  }
  rl->InsertNextCell(16, ids.data());
  vtkNew<vtkPolyData> rake;
  rake->SetPoints(rp);
  rake->SetLines(rl);
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputConnection(cs->GetOutputPort());
  adv->SetGridData(grid);
  adv->SetSeedData(rake);
  adv->SetInitialTexture(vtkTextureAdvection::DYE_SEEDS);
  adv->SetDyeRadius(0.8);
  adv->ContinuousInjectionOn();
  adv->SetAttenuation(0.02);
  adv->SetNumberOfSteps(60);
  adv->SetTimeStep(0.05);

  vtkNew<vtkCurvilinearSliceMapper> mapper;
  mapper->SetInputData(grid);
  mapper->SetTextureConnection(adv->GetOutputPort());
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.2, 0.3, 0.8);
  color->AddRGBPoint(1.0, 1.0, 0.9, 0.3);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.1, 0.0);
  opacity->AddPoint(1.0, 1.0);
  vtkNew<vtkVolumeProperty> prop;
  prop->SetColor(color);
  prop->SetScalarOpacity(opacity);
  prop->SetInterpolationTypeToLinear();
  prop->SetScalarOpacityUnitDistance(0.1);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(prop);
  // The fin surface (j = 0) and the plate (k = 0) as opaque geometry: they occlude the dye.
  vtkNew<vtkStructuredGridGeometryFilter> fin, plate;
  fin->SetInputData(grid);
  fin->SetExtent(0, 39, 0, 0, 0, 31);
  plate->SetInputData(grid);
  plate->SetExtent(0, 39, 0, 31, 0, 0);
  vtkNew<vtkPolyDataMapper> finMapper, plateMapper;
  finMapper->SetInputConnection(fin->GetOutputPort());
  finMapper->ScalarVisibilityOff();
  plateMapper->SetInputConnection(plate->GetOutputPort());
  plateMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> finActor, plateActor;
  finActor->SetMapper(finMapper);
  finActor->GetProperty()->SetColor(0.7, 0.7, 0.7);
  plateActor->SetMapper(plateMapper);
  plateActor->GetProperty()->SetColor(0.35, 0.35, 0.4);

  vtkNew<vtkRenderer> ren;
  ren->AddActor(finActor);
  ren->AddActor(plateActor);
  ren->AddVolume(volume);
  ren->SetBackground(0.1, 0.1, 0.1);
  vtkNew<vtkRenderWindow> win;
  win->SetSize(400, 300);
  win->SetMultiSamples(0);
  win->AddRenderer(ren);
  ren->GetActiveCamera()->SetPosition(-13.0, -10.0, 9.0);
  ren->GetActiveCamera()->SetFocalPoint(0.5, 2.5, 0.5);
  ren->GetActiveCamera()->SetViewUp(0.0, 0.0, 1.0);
  ren->ResetCameraClippingRange();

  // Clustered and boundary subdivision first, captured, then per cell for the baseline.
  mapper->SetMode(vtkCurvilinearSliceMapper::CLUSTERED);
  mapper->SetClusterSize(2, 2, 2);
  win->Render();
  const vtkIdType clusteredTris = mapper->GetLastTriangleCount();
  const auto clustered = cftest::Capture(win);
  mapper->SetModeToBoundarySubdivision();
  mapper->SetSubdivisionDepth(3);
  win->Render();
  const vtkIdType boundaryTris = mapper->GetLastTriangleCount();
  const auto boundary = cftest::Capture(win);
  mapper->SetMode(vtkCurvilinearSliceMapper::PER_CELL);
  win->Render();
  const vtkIdType perCellTris = mapper->GetLastTriangleCount();
  const auto perCell = cftest::Capture(win);
  double meanC, meanB;
  int maxC, maxB;
  cftest::Difference(clustered, perCell, meanC, maxC);
  cftest::Difference(boundary, perCell, meanB, maxB);
  std::cout << "triangles per cell " << perCellTris << ", clustered 2x2x2 " << clusteredTris
            << ", boundary subdivision (depth 3) " << boundaryTris
            << "; vs the per-cell image: clustered mean |difference| " << meanC << " (max " << maxC
            << "), boundary " << meanB << " (max " << maxB << ") levels" << std::endl;
  if (!(perCellTris > 3 * clusteredTris) || meanC > 8.0 || meanB > 1.5)
  {
    return EXIT_FAILURE;
  }
  return cftest::CompareWithBaseline(win, argc, argv);
}
