// SPDX-License-Identifier: BSD-3-Clause
// The combustor (real data, two slightly folded cells) as a general curvilinear volume: the
// grid's own Density drives the opacity and the velocity magnitude the colour (a second
// P-Space array), with the grid's outline as opaque geometry. The outline's front edges stay
// exactly their colour while the volume is composited over its back edges (depth test against
// the scene), and the boundary-subdivision mode stays close to the per-cell picture. Image
// regression test of the per-cell picture.
#include "CurviFlowData.h"
#include "CurviFlowImageCompare.h"
#include "vtkCurvilinearSliceMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"
#include "vtkStructuredGridOutlineFilter.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <iostream>

int TestSliceMapperCombustor(int argc, char* argv[])
{
  const std::string dir = cfdata::DataDirectory();
  if (dir.empty())
  {
    std::cout << "shared/data not found: skipped" << std::endl;
    return 125;
  }
  auto grid = cfdata::ReadPlot3D(dir + "/combustor/combxyz.bin", dir + "/combustor/combq.bin");
  if (!grid)
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkCurvilinearSliceMapper> mapper;
  mapper->SetInputData(grid);
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectScalarArray("Density");
  mapper->SetColorArrayName("Velocity");
  mapper->SetSampleDistance(0.06);
  vtkNew<vtkColorTransferFunction> color; // over |Velocity|
  color->AddRGBPoint(0.0, 0.23, 0.30, 0.75);
  color->AddRGBPoint(150.0, 0.87, 0.87, 0.87);
  color->AddRGBPoint(300.0, 0.71, 0.02, 0.15);
  vtkNew<vtkPiecewiseFunction> opacity; // over Density
  opacity->AddPoint(0.2, 0.0);
  opacity->AddPoint(0.4, 0.05);
  opacity->AddPoint(0.7, 0.4);
  vtkNew<vtkVolumeProperty> prop;
  prop->SetColor(color);
  prop->SetScalarOpacity(opacity);
  prop->SetInterpolationTypeToLinear();
  prop->SetScalarOpacityUnitDistance(1.0);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(prop);
  vtkNew<vtkStructuredGridOutlineFilter> outline;
  outline->SetInputData(grid);
  vtkNew<vtkPolyDataMapper> outlineMapper;
  outlineMapper->SetInputConnection(outline->GetOutputPort());
  vtkNew<vtkActor> outlineActor;
  outlineActor->SetMapper(outlineMapper);
  outlineActor->GetProperty()->SetColor(1.0, 1.0, 1.0);
  outlineActor->GetProperty()->SetLineWidth(2.0);
  outlineActor->GetProperty()->LightingOff();

  vtkNew<vtkRenderer> ren;
  ren->AddActor(outlineActor);
  ren->AddVolume(volume);
  vtkNew<vtkRenderWindow> win;
  win->SetSize(360, 300);
  win->SetMultiSamples(0);
  win->AddRenderer(ren);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetFocalPoint(8.0, 0.0, 29.8);
  cam->SetPosition(-14.0, -22.0, 44.0);
  cam->SetViewUp(0.0, 0.0, 1.0);
  ren->ResetCamera();
  cam->Zoom(1.3);

  // The outline alone: its pixels.
  volume->VisibilityOff();
  win->Render();
  const auto lines = cftest::Capture(win);
  volume->VisibilityOn();
  mapper->SetModeToBoundarySubdivision();
  mapper->SetSubdivisionDepth(2);
  win->Render();
  const vtkIdType boundaryTris = mapper->GetLastTriangleCount();
  const auto boundary = cftest::Capture(win);
  mapper->SetModeToPerCell();
  win->Render();
  const auto perCell = cftest::Capture(win);
  long front = 0, behind = 0, covered = 0;
  for (std::size_t p = 0; p + 2 < lines.size(); p += 3)
  {
    if (lines[p] == 255 && lines[p + 1] == 255 && lines[p + 2] == 255)
    {
      const bool white = perCell[p] == 255 && perCell[p + 1] == 255 && perCell[p + 2] == 255;
      (white ? front : behind) += 1;
    }
    covered += (perCell[p] > 8 || perCell[p + 1] > 8 || perCell[p + 2] > 8) ? 1 : 0;
  }
  double mean;
  int max;
  cftest::Difference(perCell, boundary, mean, max);
  std::cout << "combustor: per cell " << mapper->GetLastTriangleCount()
            << " triangles, boundary subdivision (depth 2) " << boundaryTris << "; covered pixels "
            << covered << "; outline pixels in front " << front << ", behind the volume " << behind
            << "; boundary vs per cell: mean |difference| " << mean << ", max " << max << std::endl;
  if (front < 300 || behind < 300 || covered < 20000 || mean > 1.0 ||
    !(boundaryTris < mapper->GetLastTriangleCount()))
  {
    return EXIT_FAILURE;
  }
  return cftest::CompareWithBaseline(win, argc, argv);
}
