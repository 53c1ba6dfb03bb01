// SPDX-License-Identifier: BSD-3-Clause
// Grids far from the origin (issue 14 #6): the mapper uploads its vertices relative to the
// bounds' centre (in double until then) and folds the shift into the camera matrices, the
// cropping and the clipping planes, so a cylinder grid translated by 1e6 and by 1e8 (with the
// camera and a clipping plane translated alike) renders the untranslated grid's picture.
// In float without the shift, 1e8 has a spacing of 8 and the grid of size 2 collapses. The
// exact reference (REFERENCE mode) renders the grid translated by 1e8 as at the origin too.
#include "CurviFlowImageCompare.h"
#include "CurviFlowScalarCylinder.h"
#include "CurviFlowTestMacros.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkCurvilinearSliceMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkStructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <iostream>
#include <vector>

namespace
{
/// The picture of the cylinder grid translated by @p t (double points), seen and clipped
/// from the same relative place.
std::vector<unsigned char> Picture(
  vtkRenderWindow* win, const double t[3], int mode = vtkCurvilinearSliceMapper::PER_CELL)
{
  const vtkSmartPointer<vtkStructuredGrid> grid =
    cftest::ScalarCylinder({ { 12, 49, 8 } }, 1.0, { { t[0], t[1], t[2] } });
  vtkNew<vtkCurvilinearSliceMapper> mapper;
  mapper->SetInputDataObject(grid);
  mapper->SelectScalarArray("s");
  mapper->SetScalarModeToUsePointFieldData();
  vtkNew<vtkPlane> plane; // keeps x >= -0.3 (relative)
  plane->SetOrigin(t[0] - 0.3, t[1], t[2]);
  plane->SetNormal(1.0, 0.0, 0.0);
  vtkNew<vtkPlaneCollection> planes;
  planes->AddItem(plane);
  mapper->SetMode(mode);
  if (mode != vtkCurvilinearSliceMapper::REFERENCE) // (the reference does not clip)
    mapper->SetClippingPlanes(planes);
  vtkNew<vtkVolumeProperty> prop;
  cftest::ScalarCylinderProperty(prop, 0.1);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(prop);
  vtkNew<vtkRenderer> ren;
  ren->AddVolume(volume);
  win->GetRenderers()->RemoveAllItems();
  win->SetSize(160, 160);
  win->SetMultiSamples(0);
  win->AddRenderer(ren);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetFocalPoint(t[0], t[1], t[2]);
  cam->SetPosition(t[0] + 2.0, t[1] - 4.0, t[2] + 3.0);
  cam->SetViewUp(0, 0, 1);
  cam->SetClippingRange(1.0, 12.0);
  win->Render();
  return cftest::Capture(win);
}
}

int TestSliceMapperLargeCoordinates(int, char*[])
{
  vtkNew<vtkRenderWindow> win;
  const double origin[3] = { 0.0, 0.0, 0.0 };
  const std::vector<unsigned char> base = Picture(win, origin);
  CF_CHECK(cftest::Covered(base) > 2000);
  for (const double offset : { 1e6, 1e8 })
  {
    const double t[3] = { offset, -2.0 * offset, 0.5 * offset };
    const std::vector<unsigned char> far = Picture(win, t);
    double mean;
    int max;
    cftest::Difference(base, far, mean, max);
    std::cout << "grid translated by " << offset << ": covered pixels " << cftest::Covered(far)
              << " (at the origin " << cftest::Covered(base) << "), image difference mean " << mean
              << " max " << max << std::endl;
    CF_CHECK(mean < 0.05 && max <= 8);
  }
  // The exact reference (REFERENCE mode: rays in double) too.
  const std::vector<unsigned char> exact =
    Picture(win, origin, vtkCurvilinearSliceMapper::REFERENCE);
  const double t[3] = { 1e8, -2e8, 0.5e8 };
  const std::vector<unsigned char> farExact = Picture(win, t, vtkCurvilinearSliceMapper::REFERENCE);
  double mean;
  int max;
  cftest::Difference(exact, farExact, mean, max);
  std::cout << "reference, grid translated by 1e8: covered pixels " << cftest::Covered(farExact)
            << " (at the origin " << cftest::Covered(exact) << "), image difference mean " << mean
            << " max " << max << std::endl;
  CF_CHECK(cftest::Covered(exact) > 2000 && mean < 0.05 && max <= 8);
  return EXIT_SUCCESS;
}
