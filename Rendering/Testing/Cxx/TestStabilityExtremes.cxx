// SPDX-License-Identifier: BSD-3-Clause
// Numerical stability at the extremes (issue 12): the cylinder grid scaled by 1e30 and by
// 1e-15 (camera, clipping range and opacity unit distance alike) renders the unscaled
// picture (the shaders' view coordinates are scaled by the grid's size: their squared
// lengths overflowed float beyond 1e19 and underflowed below 1e-19; smaller grids cannot be
// framed, as vtkCamera keeps its distance and clipping range at least 1e-20 deep, while the
// C-Space field is the same down to 1e-30, TestCSpaceScaleInvariance); a box of cells with aspect
// ratio 1e6 gives the analytic C-Space velocity of a uniform flow, advects to finite values and
// renders, through a vtkVolume scale of 1e-6, the picture of the unstretched box; a camera inside
// the grid sees the volume all round it, one far away sees a few pixels; a sample distance longer
// than the grid's depth draws one slice with the opacity of the whole depth.
#include "CurviFlowImageCompare.h"
#include "CurviFlowScalarCylinder.h"
#include "CurviFlowTestMacros.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkTextureAdvection.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkStructuredGrid.h"
#include "vtkTestErrorObserver.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <iostream>
#include <vector>

namespace
{
constexpr int Size = 120;

/// The cylinder grid with its points scaled by @p scale.
vtkSmartPointer<vtkStructuredGrid> Cylinder(double scale)
{
  return cftest::ScalarCylinder({ { 10, 33, 6 } }, scale, { { 0.0, 0.0, 0.0 } });
}

/// A render window with one renderer showing @p grid's scalar "s" through a slice mapper.
struct Scene : cftest::ScalarScene
{
  vtkNew<vtkTest::ErrorObserver> Errors;

  Scene(vtkDataObject* grid, double unit)
    : cftest::ScalarScene(grid, "s", unit, Size)
  {
    this->Mapper->AddObserver(vtkCommand::ErrorEvent, this->Errors);
  }
  /// Render with the camera at @p position looking at @p focal, clipping range @p clip.
  std::vector<unsigned char> Render(
    const double position[3], const double focal[3], const double clip[2])
  {
    vtkCamera* cam = this->Renderer->GetActiveCamera();
    cam->SetFocalPoint(focal[0], focal[1], focal[2]);
    cam->SetPosition(position[0], position[1], position[2]);
    cam->SetViewUp(0, 0, 1);
    cam->SetClippingRange(clip[0], clip[1]);
    this->Window->Render();
    if (this->Errors->GetError())
    {
      std::cout << "mapper error: " << this->Errors->GetErrorMessage() << std::endl;
      return {};
    }
    return cftest::Capture(this->Window);
  }
};

/// The cylinder at scale 1e30 and 1e-15 against scale 1.
int CheckScales()
{
  std::vector<unsigned char> base;
  for (const double scale : { 1.0, 1e30, 1e-15 })
  {
    Scene s(Cylinder(scale), 0.1 * scale);
    const double position[3] = { 2.0 * scale, -4.0 * scale, 3.0 * scale };
    const double focal[3] = { 0.0, 0.0, 0.0 };
    const double clip[2] = { 1.0 * scale, 12.0 * scale };
    const std::vector<unsigned char> img = s.Render(position, focal, clip);
    if (scale == 1.0)
    {
      base = img;
      CF_CHECK(cftest::Covered(base) > Size * Size / 5);
      continue;
    }
    double mean;
    int max;
    cftest::Difference(base, img, mean, max);
    std::cout << "cylinder scaled by " << scale << ": covered " << cftest::Covered(img) << " (at 1 "
              << cftest::Covered(base) << "), difference mean " << mean << " max " << max
              << std::endl;
    CF_CHECK(mean < 0.05 && max <= 8);
  }
  return EXIT_SUCCESS;
}

/// A box of Nodes^3 nodes, spacing @p stretch along x and 1 along y and z, a uniform flow
/// of one cell per time along every axis, and the scalar "s" of the unstretched node.
vtkSmartPointer<vtkStructuredGrid> Box(double stretch)
{
  constexpr int Nodes = 9;
  auto grid = vtkSmartPointer<vtkStructuredGrid>::New();
  grid->SetDimensions(Nodes, Nodes, Nodes);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> v;
  v->SetName("Velocity");
  v->SetNumberOfComponents(3);
  vtkNew<vtkFloatArray> s;
  s->SetName("s");
  for (int k = 0; k < Nodes; ++k)
    for (int j = 0; j < Nodes; ++j)
      for (int i = 0; i < Nodes; ++i)
      {
        const double x = i / (Nodes - 1.0), y = j / (Nodes - 1.0), z = k / (Nodes - 1.0);
        pts->InsertNextPoint(x * stretch, y, z);
        v->InsertNextTuple3(stretch / (Nodes - 1.0), 1.0 / (Nodes - 1.0), 1.0 / (Nodes - 1.0));
        s->InsertNextValue(float(0.5 + 0.5 * std::sin(5.0 * x + 2.0 * y) * std::cos(4.0 * z)));
      }
  grid->SetPoints(pts);
  grid->GetPointData()->SetVectors(v);
  grid->GetPointData()->AddArray(s);
  return grid;
}

/// Cells of aspect ratio 1e6: the analytic C-Space velocity, finite advection, the picture.
int CheckAspectRatio()
{
  constexpr double Stretch = 1e6;
  auto box = Box(Stretch);
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputData(box);
  cspace->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  cspace->Update();
  auto* image = vtkImageData::SafeDownCast(cspace->GetOutputDataObject(0));
  vtkDataArray* u = image->GetPointData()->GetArray("CSpaceVelocity");
  int dims[3];
  image->GetDimensions(dims);
  // One node per time along every axis: normalised texture units 1 / T per axis.
  double worst = 0.0;
  for (vtkIdType t = 0; t < u->GetNumberOfTuples(); ++t)
    for (int a = 0; a < 3; ++a)
      worst = std::max(worst, std::abs(u->GetComponent(t, a) * dims[a] - 1.0));
  std::cout << "aspect ratio 1e6: C-Space velocity off the analytic by " << worst << " (relative)"
            << std::endl;
  CF_CHECK(worst < 1e-9);
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputConnection(cspace->GetOutputPort());
  adv->SetNumberOfSteps(10);
  adv->SetTimeStep(0.1); // a tenth of a cell per step
  adv->Update();
  vtkDataArray* tex = adv->GetOutput()->GetPointData()->GetArray("AdvectedTexture");
  double range[2];
  tex->GetRange(range);
  CF_CHECK(
    std::isfinite(range[0]) && std::isfinite(range[1]) && range[0] >= 0.0 && range[1] <= 1.0);

  // The stretched box through a volume scale of 1 / Stretch equals the unstretched box.
  const double position[3] = { 2.2, -2.0, 2.4 }, focal[3] = { 0.5, 0.5, 0.5 };
  const double clip[2] = { 0.5, 8.0 };
  Scene plain(Box(1.0), 0.2);
  const std::vector<unsigned char> base = plain.Render(position, focal, clip);
  Scene stretched(box, 0.2);
  stretched.Volume->SetScale(1.0 / Stretch, 1.0, 1.0);
  const std::vector<unsigned char> img = stretched.Render(position, focal, clip);
  double mean;
  int max;
  cftest::Difference(base, img, mean, max);
  std::cout << "aspect ratio 1e6 through a volume scale: covered " << cftest::Covered(img)
            << " (unstretched " << cftest::Covered(base) << "), difference mean " << mean << " max "
            << max << std::endl;
  // (The stretched grid's C-Space coordinates round differently: one level here and there.)
  CF_CHECK(cftest::Covered(base) > Size * Size / 5 && mean < 0.2 && max <= 2);
  return EXIT_SUCCESS;
}

/// The camera inside the grid, far away, and a sample distance beyond the grid's depth.
int CheckCameras()
{
  Scene s(Cylinder(1.0), 0.1);
  const double focal[3] = { 0.0, 0.0, 0.0 };
  // Inside the annulus's material (radius between its walls), looking along the tangent.
  double bounds[6];
  s.Mapper->GetBounds(bounds);
  const double r = 0.5 * (0.5 + 0.25 * (bounds[1] - bounds[0]));
  const double inside[3] = { r, 0.0, 0.5 * (bounds[4] + bounds[5]) };
  const double ahead[3] = { r, 1.0, inside[2] };
  const double near[2] = { 1e-3, 20.0 };
  const std::vector<unsigned char> in = s.Render(inside, ahead, near);
  std::cout << "camera inside the grid: covered " << cftest::Covered(in) << " of " << Size * Size
            << ", " << s.Mapper->GetLastPlaneCount() << " planes" << std::endl;
  CF_CHECK(cftest::Covered(in) > Size * Size / 2);

  const double far[3] = { 2e4, -4e4, 3e4 };
  const double farClip[2] = { 4e4, 7e4 };
  const std::vector<unsigned char> dot = s.Render(far, focal, farClip);
  std::cout << "camera 5e4 away (the grid about a pixel): covered " << cftest::Covered(dot)
            << std::endl;
  CF_CHECK(!dot.empty() && cftest::Covered(dot) <= 9);

  const double position[3] = { 2.0, -4.0, 3.0 };
  const double clip[2] = { 1.0, 12.0 };
  s.Mapper->SetSampleDistance(100.0);
  const std::vector<unsigned char> one = s.Render(position, focal, clip);
  std::cout << "sample distance 100 (grid depth about 4): " << s.Mapper->GetLastPlaneCount()
            << " plane, covered " << cftest::Covered(one) << std::endl;
  CF_CHECK(s.Mapper->GetLastPlaneCount() == 1 && cftest::Covered(one) > Size * Size / 10);
  return EXIT_SUCCESS;
}
} // namespace

int TestStabilityExtremes(int, char*[])
{
  if (CheckScales() != EXIT_SUCCESS || CheckAspectRatio() != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return CheckCameras();
}
