// SPDX-License-Identifier: BSD-3-Clause
// vtkCurvilinearSliceMapper against analytic pixel values on a box grid seen face-on with a
// parallel camera: the composited opacity of a constant field is 1 - (1 - a)^(L / unit) for
// any slice spacing (opacity correction); colouring by a second (vector) array maps its
// magnitude through the colour transfer function while the texture drives the opacity;
// cropping removes exactly the regions its flags drop; maximum and minimum intensity
// projections classify the extreme value; an unsupported blend mode is an error.
#include "CurviFlowImageCompare.h"
#include "CurviFlowTestMacros.h"
#include "vtkCurvilinearSliceMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"
#include "vtkTestErrorObserver.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <glm/glm.hpp>

#include <cmath>
#include <iostream>
#include <sstream>

namespace
{
const double L = 0.5; // box depth along the view direction
const int W = 100;    // window size; the box [0,1]^2 fills it exactly
const double A = 0.3; // opacity per unit distance
const double U = 0.1; // unit distance

struct Scene
{
  vtkNew<vtkStructuredGrid> Grid;
  vtkNew<vtkCurvilinearSliceMapper> Mapper;
  vtkNew<vtkColorTransferFunction> Color;
  vtkNew<vtkPiecewiseFunction> Opacity;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkTest::ErrorObserver> Errors;
  explicit Scene(int samples = 0)
  {
    // A sheared-free box [0,1] x [0,1] x [0,L], 6 x 6 x 4 nodes, constant scalar 1 and a
    // vector (x, 0, 0) whose magnitude is x.
    const int n[3] = { 6, 6, 4 };
    this->Grid->SetDimensions(n[0], n[1], n[2]);
    vtkNew<vtkPoints> pts;
    vtkNew<vtkFloatArray> one, vec, xz, w;
    one->SetName("one");
    xz->SetName("xz");
    w->SetName("w");
    vec->SetName("vec");
    vec->SetNumberOfComponents(3);
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
        {
          const double x = double(i) / (n[0] - 1);
          pts->InsertNextPoint(x, double(j) / (n[1] - 1), L * k / (n[2] - 1));
          one->InsertNextValue(1.0f);
          xz->InsertNextValue(float(x * k / (n[2] - 1)));      // x z / L: trilinear-exact
          w->InsertNextValue(float(1.0 - x * k / (n[2] - 1))); // 1 - x z / L
          vec->InsertNextTuple3(x, 0.0, 0.0);
        }
    this->Grid->SetPoints(pts);
    this->Grid->GetPointData()->SetScalars(one);
    this->Grid->GetPointData()->AddArray(vec);
    this->Grid->GetPointData()->AddArray(xz);
    this->Grid->GetPointData()->AddArray(w);
    this->Mapper->SetInputData(this->Grid);
    this->Color->AddRGBPoint(0.0, 1.0, 0.0, 0.0);
    this->Color->AddRGBPoint(1.0, 0.0, 0.0, 1.0);
    this->Opacity->AddPoint(0.0, 0.0);
    this->Opacity->AddPoint(1.0, A);
    this->Property->SetColor(this->Color);
    this->Property->SetScalarOpacity(this->Opacity);
    this->Property->SetScalarOpacityUnitDistance(U);
    this->Property->SetInterpolationTypeToLinear();
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Window->AddRenderer(this->Renderer);
    this->Window->SetSize(W, W);
    this->Window->SetMultiSamples(samples);
    cftest::FaceOnCamera(this->Renderer->GetActiveCamera(), 0.5, 0.5, 0.5);
    this->Mapper->AddObserver(vtkCommand::ErrorEvent, this->Errors);
  }
  std::vector<unsigned char> Render()
  {
    this->Window->Render();
    return cftest::Capture(this->Window);
  }
};

/// Channel c of the pixel at fractions (fx, fy) of the window.
int Pixel(const std::vector<unsigned char>& img, double fx, double fy, int c)
{
  const int x = int(fx * W), y = int(fy * W);
  return img[3 * (std::size_t(y) * W + x) + c];
}

const double alpha = 1.0 - std::pow(1.0 - A, L / U); // 0.8319

/// Opacity correction: the same composited opacity for any slice spacing.
int TestOpacityCorrection(Scene& s)
{
  // The colour at scalar 1 is blue: the blue channel is 255 alpha (premultiplied over black).
  for (double spacing : { 0.01, 0.05, 0.0025 })
  {
    s.Mapper->SetSampleDistance(spacing);
    const auto img = s.Render();
    const int blue = Pixel(img, 0.5, 0.5, 2), red = Pixel(img, 0.5, 0.5, 0);
    std::cout << "spacing " << spacing << ": " << s.Mapper->GetLastPlaneCount() << " planes, blue "
              << blue << " (analytic " << 255.0 * alpha << "), red " << red << std::endl;
    CF_CHECK(s.Mapper->GetLastPlaneCount() == int(std::lround(L / spacing)));
    CF_CHECK(std::abs(blue - 255.0 * alpha) <= 1.0 && red <= 1);
    CF_CHECK(s.Mapper->GetLastFloatingPointBlending());
    // Uniform over the box, background outside (the box fills the window exactly).
    CF_CHECK(std::abs(Pixel(img, 0.05, 0.95, 2) - blue) <= 1);
    CF_CHECK(!s.Errors->GetError());
  }
  return EXIT_SUCCESS;
}

/// Only the visible depth range is sliced: with the near clipping plane at z = 0.25 the
/// planes cover the lower half of the box, and the opacity is that of a depth L / 2.
int TestNearPlaneInsideBox(Scene& s)
{
  s.Mapper->SetSampleDistance(0.01);
  s.Renderer->GetActiveCamera()->SetClippingRange(4.75, 10.0);
  const auto img = s.Render();
  const double half = 1.0 - std::pow(1.0 - A, 0.5 * L / U);
  const int blue = Pixel(img, 0.5, 0.5, 2);
  std::cout << "near plane inside the box: " << s.Mapper->GetLastPlaneCount() << " planes, blue "
            << blue << " (analytic " << 255.0 * half << ")" << std::endl;
  CF_CHECK(s.Mapper->GetLastPlaneCount() == 25 && std::abs(blue - 255.0 * half) <= 1.0);
  s.Renderer->GetActiveCamera()->SetClippingRange(1.0, 10.0);
  return EXIT_SUCCESS;
}

/// Hidden cells are not sliced: blanking the column of cells 0.4 <= x <= 0.6 leaves the
/// background there and the rest unchanged.
int TestHiddenCells(Scene& s)
{
  const auto full = s.Render();
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 5; ++j)
      s.Grid->BlankCell((k * 5 + j) * 5 + 2);
  s.Grid->Modified();
  const auto img = s.Render();
  std::cout << "blanked column: blue " << Pixel(img, 0.5, 0.5, 2) << " (was "
            << Pixel(full, 0.5, 0.5, 2) << "), beside it " << Pixel(img, 0.2, 0.5, 2) << std::endl;
  CF_CHECK(Pixel(img, 0.5, 0.5, 2) == 0 && Pixel(full, 0.5, 0.5, 2) > 200);
  CF_CHECK(Pixel(img, 0.2, 0.5, 2) == Pixel(full, 0.2, 0.5, 2));
  for (int c = 0; c < 75; ++c)
    s.Grid->UnBlankCell(c);
  s.Grid->Modified();
  return EXIT_SUCCESS;
}

/// A tiny sample distance is widened to MaximumNumberOfPlanes slices, with a warning, and
/// the opacity still follows the depth.
int TestMaximumNumberOfPlanes(Scene& s)
{
  vtkNew<vtkTest::ErrorObserver> warnings;
  s.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
  s.Mapper->SetSampleDistance(1e-9);
  s.Mapper->SetMaximumNumberOfPlanes(400);
  const auto img = s.Render();
  const int blue = Pixel(img, 0.5, 0.5, 2);
  std::cout << "sample distance 1e-9: " << s.Mapper->GetLastPlaneCount() << " planes, blue " << blue
            << std::endl;
  CF_CHECK(s.Mapper->GetLastPlaneCount() == 400 && warnings->GetWarning() &&
    warnings->GetWarningMessage().find("MaximumNumberOfPlanes") != std::string::npos);
  CF_CHECK(std::abs(blue - 255.0 * alpha) <= 1.0);
  s.Mapper->SetMaximumNumberOfPlanes(4096);
  s.Mapper->SetSampleDistance(0.01);
  return EXIT_SUCCESS;
}

/// A volume transform (rotation, anisotropic scale, translation) renders as the grid with
/// its points transformed and an identity volume: planes, clipping and opacity follow the
/// model matrix.
int TestVolumeTransform(Scene& s)
{
  s.Volume->SetOrientation(20.0, 10.0, 30.0);
  s.Volume->SetScale(0.8, 1.2, 0.6);
  s.Volume->SetPosition(0.1, -0.05, 0.2);
  const auto moved = s.Render();
  vtkNew<vtkTransform> t;
  t->SetMatrix(s.Volume->GetMatrix());
  vtkNew<vtkTransformFilter> tf;
  tf->SetInputData(s.Grid);
  tf->SetTransform(t);
  tf->Update();
  vtkNew<vtkStructuredGrid> copy;
  copy->DeepCopy(tf->GetOutput());
  s.Volume->SetOrientation(0.0, 0.0, 0.0);
  s.Volume->SetScale(1.0, 1.0, 1.0);
  s.Volume->SetPosition(0.0, 0.0, 0.0);
  s.Mapper->SetInputData(copy);
  const auto reference = s.Render();
  double mean;
  int max;
  cftest::Difference(moved, reference, mean, max);
  std::cout << "volume transform vs transformed grid: mean |difference| " << mean << ", max " << max
            << ", covered " << cftest::Covered(moved) << std::endl;
  CF_CHECK(cftest::Covered(moved) > 2000 && mean < 0.05 && max <= 3);
  s.Mapper->SetInputData(s.Grid);
  return EXIT_SUCCESS;
}

/// Two viewports side by side (the accumulation buffer follows the renderer's viewport): each
/// half equals the single-viewport picture.
int TestTwoViewports(Scene& s)
{
  const auto single = s.Render();
  vtkNew<vtkRenderWindow> wide;
  wide->SetSize(2 * W, W);
  wide->SetMultiSamples(0);
  vtkNew<vtkRenderer> left, right;
  left->SetViewport(0.0, 0.0, 0.5, 1.0);
  right->SetViewport(0.5, 0.0, 1.0, 1.0);
  for (vtkRenderer* r : { left.GetPointer(), right.GetPointer() })
  {
    r->AddVolume(s.Volume);
    r->SetActiveCamera(s.Renderer->GetActiveCamera());
    wide->AddRenderer(r);
  }
  wide->Render();
  const auto both = cftest::Capture(wide);
  int worst = 0;
  for (int y = 0; y < W; ++y)
    for (int x = 0; x < W; ++x)
      for (int c = 0; c < 3; ++c)
      {
        const int v = single[3 * (y * W + x) + c];
        worst = std::max(worst, std::abs(v - int(both[3 * (y * 2 * W + x) + c])));
        worst = std::max(worst, std::abs(v - int(both[3 * (y * 2 * W + W + x) + c])));
      }
  std::cout << "two viewports vs one: max difference " << worst << std::endl;
  CF_CHECK(worst <= 1);
  s.Renderer->AddVolume(s.Volume);
  return EXIT_SUCCESS;
}

/// Perspective: a ray at angle theta to the view axis crosses the box over L / cos(theta),
/// so its opacity is 1 - (1 - a)^(L / (unit cos theta)) although every ray meets the same
/// number of (parallel) slices.
int TestPerspective(Scene& s)
{
  vtkCamera* cam = s.Renderer->GetActiveCamera();
  cam->ParallelProjectionOff();
  cam->SetPosition(0.5, 0.5, 0.9); // 0.4 above the box: rays up to 27 degrees off-axis stay
  cam->SetViewAngle(90.0);         // inside it from its top to its bottom face
  cam->SetClippingRange(0.2, 10.0);
  const auto img = s.Render();
  for (double f : { 0.5, 0.35, 0.25 })
  {
    const int px = int(f * W), py = int(0.5 * W);
    s.Renderer->SetDisplayPoint(px + 0.5, py + 0.5, 0.0);
    s.Renderer->DisplayToWorld();
    double w[4], c[3];
    s.Renderer->GetWorldPoint(w);
    cam->GetPosition(c);
    const glm::dvec3 ray =
      glm::normalize(glm::dvec3(w[0] / w[3] - c[0], w[1] / w[3] - c[1], w[2] / w[3] - c[2]));
    const double cosTheta = -ray.z;
    const double expected = 255.0 * (1.0 - std::pow(1.0 - A, L / (U * cosTheta)));
    const int blue = img[3 * (std::size_t(py) * W + px) + 2];
    std::cout << "perspective, cos(theta) = " << cosTheta << ": blue " << blue << " (analytic "
              << expected << ")" << std::endl;
    CF_CHECK(std::abs(blue - expected) <= 1.5);
  }
  cam->ParallelProjectionOn();
  cam->SetPosition(0.5, 0.5, 5.0);
  cam->SetViewAngle(30.0);
  cam->SetClippingRange(1.0, 10.0);
  return EXIT_SUCCESS;
}

/// A multisampled window accumulates in a multisampled floating-point buffer: same values.
int TestMultisampled(Scene&)
{
  Scene ms(4);
  ms.Mapper->SetSampleDistance(0.0025);
  const auto img = ms.Render();
  const int blue = Pixel(img, 0.5, 0.5, 2);
  std::cout << "4 samples per pixel, 200 planes: blue " << blue << ", floating point "
            << ms.Mapper->GetLastFloatingPointBlending() << std::endl;
  CF_CHECK(ms.Mapper->GetLastFloatingPointBlending() && std::abs(blue - 255.0 * alpha) <= 1.0);
  // Without floating-point blending, 200 faint slices lose precision in 8 bits.
  ms.Mapper->FloatingPointBlendingOff();
  const int blue8 = Pixel(ms.Render(), 0.5, 0.5, 2);
  std::cout << "8-bit blending, 200 planes: blue " << blue8 << std::endl;
  CF_CHECK(!ms.Mapper->GetLastFloatingPointBlending() && std::abs(blue8 - 255.0 * alpha) > 5.0);
  return EXIT_SUCCESS;
}

/// Colour by the magnitude of "vec" (= x): colour(x) = (1 - x, 0, x), opacity from "one".
int TestColorByVectorMagnitude(Scene& s)
{
  s.Mapper->SetSampleDistance(0.01);
  s.Mapper->SetColorArrayName("vec");
  const auto img = s.Render();
  for (double fx : { 0.15, 0.5, 0.85 })
  {
    const double x = (int(fx * W) + 0.5) / W;
    const int red = Pixel(img, fx, 0.5, 0), blue = Pixel(img, fx, 0.5, 2);
    std::cout << "colour by |vec| at x = " << x << ": red " << red << " (analytic "
              << 255.0 * alpha * (1 - x) << "), blue " << blue << " (analytic " << 255.0 * alpha * x
              << ")" << std::endl;
    CF_CHECK(std::abs(red - 255.0 * alpha * (1 - x)) <= 1.0);
    CF_CHECK(std::abs(blue - 255.0 * alpha * x) <= 1.0);
  }
  return EXIT_SUCCESS;
}

/// Nearest interpolation (vtkVolumeProperty): the colour is that of the nearest node,
/// x = 0.2 for the pixel at x = 0.155.
int TestNearestInterpolation(Scene& s)
{
  s.Property->SetInterpolationTypeToNearest();
  const auto img = s.Render();
  const int red = Pixel(img, 0.15, 0.5, 0), blue = Pixel(img, 0.15, 0.5, 2);
  std::cout << "nearest interpolation at x = 0.155: red " << red << " (analytic "
            << 255.0 * alpha * 0.8 << "), blue " << blue << " (analytic " << 255.0 * alpha * 0.2
            << ")" << std::endl;
  CF_CHECK(std::abs(red - 255.0 * alpha * 0.8) <= 1.0);
  CF_CHECK(std::abs(blue - 255.0 * alpha * 0.2) <= 1.0);
  s.Property->SetInterpolationTypeToLinear();
  return EXIT_SUCCESS;
}

/// A colour array the grid does not have: an error, nothing drawn.
int TestMissingColorArray(Scene& s)
{
  s.Mapper->SetColorArrayName("no such array");
  s.Render();
  CF_CHECK(s.Errors->GetError() &&
    s.Errors->GetErrorMessage().find("no point array 'no such array'") != std::string::npos);
  CF_CHECK(s.Mapper->GetLastTriangleCount() == 0);
  s.Errors->Clear();
  s.Mapper->SetColorArrayName(nullptr);
  return EXIT_SUCCESS;
}

/// Cropping: keep the centre column (x, y in [0.3, 0.7], all z): outside it is background,
/// inside the image is unchanged.
int TestCropping(Scene& s)
{
  const auto full = s.Render();
  s.Mapper->CroppingOn();
  s.Mapper->SetCroppingRegionPlanes(0.3, 0.7, 0.3, 0.7, -1.0, 2.0);
  s.Mapper->SetCroppingRegionFlagsToSubVolume();
  {
    const auto img = s.Render();
    const long covered = cftest::Covered(img), all = cftest::Covered(full);
    std::cout << "cropped: " << covered << " of " << all << " pixels" << std::endl;
    CF_CHECK(all == W * W && std::abs(covered - 0.16 * W * W) <= 2 * 0.4 * W + 4);
    CF_CHECK(Pixel(img, 0.5, 0.5, 2) == Pixel(full, 0.5, 0.5, 2));
    CF_CHECK(Pixel(img, 0.2, 0.5, 2) == 0 && Pixel(img, 0.5, 0.8, 2) == 0);
  }
  // The inverted cross keeps the four corner columns only.
  s.Mapper->SetCroppingRegionFlagsToInvertedCross();
  {
    const auto img = s.Render();
    CF_CHECK(Pixel(img, 0.1, 0.1, 2) == Pixel(full, 0.1, 0.1, 2));
    CF_CHECK(Pixel(img, 0.5, 0.5, 2) == 0 && Pixel(img, 0.5, 0.1, 2) == 0);
  }
  s.Mapper->CroppingOff();
  return EXIT_SUCCESS;
}

/// Clipping planes (what ParaView's clip widgets set): x >= 0.5 kept, then also y <= 0.6;
/// the kept part is unchanged, the clipped part background; on a moved volume the plane stays
/// in world coordinates. Removing the planes restores the image.
int TestClippingPlanes(Scene& s)
{
  const auto full = s.Render();
  vtkNew<vtkPlane> px, py;
  px->SetOrigin(0.5, 0.0, 0.0);
  px->SetNormal(1.0, 0.0, 0.0);
  py->SetOrigin(0.0, 0.6, 0.0);
  py->SetNormal(0.0, -1.0, 0.0);
  s.Mapper->AddClippingPlane(px);
  {
    const auto img = s.Render();
    const long covered = cftest::Covered(img);
    std::cout << "clipped at x = 0.5: " << covered << " of " << W * W << " pixels" << std::endl;
    CF_CHECK(std::abs(covered - 0.5 * W * W) <= W + 2);
    CF_CHECK(Pixel(img, 0.75, 0.5, 2) == Pixel(full, 0.75, 0.5, 2) &&
      Pixel(img, 0.75, 0.5, 0) == Pixel(full, 0.75, 0.5, 0));
    CF_CHECK(Pixel(img, 0.25, 0.5, 2) == 0 && Pixel(img, 0.25, 0.5, 0) == 0);
  }
  s.Mapper->AddClippingPlane(py);
  {
    const auto img = s.Render();
    CF_CHECK(std::abs(cftest::Covered(img) - 0.3 * W * W) <= 2 * W + 4);
    CF_CHECK(Pixel(img, 0.75, 0.3, 2) == Pixel(full, 0.75, 0.3, 2));
    CF_CHECK(Pixel(img, 0.75, 0.8, 2) == 0);
  }
  // The volume moved by 0.2 along x covers the view's x in [0.2, 1]; the world plane x = 0.5
  // still cuts at x = 0.5 (in model coordinates at 0.3).
  s.Mapper->RemoveAllClippingPlanes();
  s.Mapper->AddClippingPlane(px);
  s.Volume->SetPosition(0.2, 0.0, 0.0);
  {
    const auto img = s.Render();
    CF_CHECK_MSG(
      std::abs(cftest::Covered(img) - 0.5 * W * W) <= W + 2, "covered " << cftest::Covered(img));
    CF_CHECK(Pixel(img, 0.45, 0.5, 2) == 0 && Pixel(img, 0.55, 0.5, 2) > 0);
  }
  s.Volume->SetPosition(0.0, 0.0, 0.0);
  s.Mapper->RemoveAllClippingPlanes();
  CF_CHECK(s.Render() == full);
  return EXIT_SUCCESS;
}

/// Focus and context: the opacity scaled by |vec| = x over [0, 1]. Each of the N slabs'
/// opacity a becomes x a, so for many thin slabs the box's opacity 1 - (1 - A)^(L/U) becomes
/// 1 - (1 - x a)^N = 1 - (1 - A)^(x L/U): the blue pixel is 255 (1 - 0.7^(5 x)) (±2 levels).
int TestOpacityModulation(Scene& s)
{
  const auto full = s.Render();
  s.Mapper->SetOpacityModulationArrayName("vec");
  s.Mapper->SetOpacityModulationRange(0.0, 1.0);
  const auto img = s.Render();
  int last = -1;
  for (double fx : { 0.02, 0.25, 0.5, 0.75, 0.98 })
  {
    const int b0 = Pixel(full, fx, 0.5, 2) + Pixel(full, fx, 0.5, 0);
    const int b1 = Pixel(img, fx, 0.5, 2) + Pixel(img, fx, 0.5, 0);
    const double x = (int(fx * W) + 0.5) / W;
    const double analytic = 255.0 * (1.0 - std::pow(1.0 - A, x * L / U));
    std::cout << "opacity modulated by x at x = " << x << ": " << b1 << " of " << b0
              << " (analytic " << analytic << ")" << std::endl;
    CF_CHECK(b1 > last && b1 <= b0 && std::abs(b1 - analytic) <= 2.0);
    last = b1;
  }
  s.Mapper->SetOpacityModulationArrayName("no such array");
  s.Render();
  CF_CHECK(s.Errors->GetError() &&
    s.Errors->GetErrorMessage().find("Opacity modulation: the grid has no point array") !=
      std::string::npos);
  s.Errors->Clear();
  s.Mapper->SetOpacityModulationArrayName(nullptr);
  CF_CHECK(s.Render() == full);
  return EXIT_SUCCESS;
}

/// Maximum and minimum intensity projections of x z / L and 1 - x z / L along z: the
/// extremes over the slice planes are at the top plane z = L - spacing / 2, u = x (1 - h)
/// with h = spacing / (2 L) (1 - that for the minimum); with colour (1 - u, 0, u) and opacity
/// u, the pixel is 255 u (1 - u, 0, u).
int TestIntensityProjections(Scene& s)
{
  s.Opacity->RemoveAllPoints();
  s.Opacity->AddPoint(0.0, 0.0);
  s.Opacity->AddPoint(1.0, 1.0);
  s.Mapper->SetScalarModeToUsePointFieldData();
  for (int mode :
    { vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, vtkVolumeMapper::MINIMUM_INTENSITY_BLEND })
  {
    const bool maximum = mode == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
    s.Mapper->SelectScalarArray(maximum ? "xz" : "w");
    s.Mapper->SetBlendMode(mode);
    const auto img = s.Render();
    CF_CHECK(!s.Errors->GetError());
    const double h = s.Mapper->GetSampleDistance() / (2.0 * L);
    for (double fx : { 0.15, 0.5, 0.85 })
    {
      const double x = (int(fx * W) + 0.5) / W;
      const double u = maximum ? x * (1.0 - h) : 1.0 - x * (1.0 - h);
      const int red = Pixel(img, fx, 0.5, 0), blue = Pixel(img, fx, 0.5, 2);
      std::cout << (maximum ? "maximum" : "minimum") << " intensity at x = " << x << ": red " << red
                << " (analytic " << 255.0 * u * (1 - u) << "), blue " << blue << " (analytic "
                << 255.0 * u * u << ")" << std::endl;
      CF_CHECK(std::abs(red - 255.0 * u * (1 - u)) <= 1.0);
      CF_CHECK(std::abs(blue - 255.0 * u * u) <= 1.0);
    }
  }
  s.Mapper->SetScalarModeToDefault();
  return EXIT_SUCCESS;
}

/// Unsupported blend mode: a clear error, nothing drawn.
int TestUnsupportedBlendMode(Scene& s)
{
  s.Mapper->SetBlendModeToAdditive();
  s.Render();
  CF_CHECK(
    s.Errors->GetError() && s.Errors->GetErrorMessage().find("not supported") != std::string::npos);
  CF_CHECK(s.Mapper->GetLastTriangleCount() == 0);
  std::ostringstream print;
  s.Mapper->Print(print);
  CF_CHECK(print.str().find("Mode: PerCell") != std::string::npos);
  return EXIT_SUCCESS;
}
}

int TestSliceMapperOptions(int, char*[])
{
  // One scene for all checks, in this order: each leaves it as the next expects (the
  // multisampled check builds a scene of its own).
  Scene s;
  for (int (*test)(Scene&) : { TestOpacityCorrection, TestNearPlaneInsideBox, TestHiddenCells,
         TestMaximumNumberOfPlanes, TestVolumeTransform, TestTwoViewports, TestPerspective,
         TestMultisampled, TestColorByVectorMagnitude, TestNearestInterpolation,
         TestMissingColorArray, TestCropping, TestClippingPlanes, TestOpacityModulation,
         TestIntensityProjections, TestUnsupportedBlendMode })
    if (test(s) != EXIT_SUCCESS)
      return EXIT_FAILURE;
  return EXIT_SUCCESS;
}
