// SPDX-License-Identifier: BSD-3-Clause
// What a frame leaves out changes nothing in the picture (issue 12): frustum culling with the
// camera close to the cylinder grid (part of it out of view), and empty-space skipping of a
// sparse dye (a ball of dye, zero elsewhere, zero opacity at zero) with pre-integration,
// without it, and jittered: each picture equals the one drawn with the option off, pixel for
// pixel, while cells are left out and fewer triangles drawn. Skipping stays off for an opacity
// function that is not zero at the background value and for maximum intensity projection.
#include "CurviFlowImageCompare.h"
#include "CurviFlowScalarCylinder.h"
#include "CurviFlowTestMacros.h"
#include "vtkCurvilinearSliceMapper.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <iostream>
#include <vector>

namespace
{
constexpr int Size = 160;

/// The cylinder grid with a ball of dye "d" (1 at its centre, 0 beyond radius 0.35).
vtkSmartPointer<vtkStructuredGrid> DyedCylinder()
{
  auto grid = cftest::ScalarCylinder({ { 16, 65, 10 } }, 1.0, { { 0.0, 0.0, 0.0 } });
  vtkNew<vtkFloatArray> d;
  d->SetName("d");
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
  {
    double x[3];
    grid->GetPoint(p, x);
    const double r = std::sqrt(std::pow(x[0] - 0.9, 2) + x[1] * x[1] + std::pow(x[2] - 0.5, 2));
    d->InsertNextValue(float(std::max(0.0, 1.0 - r / 0.35)));
  }
  grid->GetPointData()->AddArray(d);
  return grid;
}

/// The scene seen from the side and above.
struct Scene : cftest::ScalarScene
{
  Scene(vtkStructuredGrid* grid, const char* array)
    : cftest::ScalarScene(grid, array, 0.1, Size)
  {
    vtkCamera* cam = this->Renderer->GetActiveCamera();
    cam->SetFocalPoint(0.0, 0.0, 0.3);
    cam->SetPosition(2.0, -4.0, 3.0);
    cam->SetViewUp(0, 0, 1);
    cam->SetClippingRange(1.0, 12.0);
  }
  std::vector<unsigned char> Render()
  {
    this->Window->Render();
    return cftest::Capture(this->Window);
  }
};

/// The picture with @p on and off (through @p set), which must be the same; @p left gets the
/// cells left out with it on, @p triangles the triangles with it on and off.
template <typename Set, typename Left>
bool SamePicture(Scene& s, Set set, Left left, vtkIdType& leftOut, vtkIdType triangles[2])
{
  set(false);
  const std::vector<unsigned char> off = s.Render();
  triangles[1] = s.Mapper->GetLastTriangleCount();
  set(true);
  const std::vector<unsigned char> on = s.Render();
  triangles[0] = s.Mapper->GetLastTriangleCount();
  leftOut = left();
  double mean;
  int max;
  cftest::Difference(off, on, mean, max);
  std::cout << "  covered " << cftest::Covered(on) << ", difference mean " << mean << " max " << max
            << std::endl;
  return cftest::Covered(on) > 100 && max == 0;
}

int CheckCulling()
{
  auto grid = DyedCylinder();
  Scene s(grid, "s");
  s.Mapper->EmptySpaceSkippingOff();
  // Close to the grid, looking at one side: much of it out of view.
  vtkCamera* cam = s.Renderer->GetActiveCamera();
  cam->SetFocalPoint(0.8, -0.6, 0.5);
  cam->SetPosition(1.6, -2.2, 1.3);
  cam->SetClippingRange(0.1, 12.0);
  vtkIdType culled = 0, triangles[2];
  std::cout << "frustum culling, camera close to the grid:" << std::endl;
  const bool same = SamePicture(
    s, [&](bool on) { s.Mapper->SetFrustumCulling(on); },
    [&] { return s.Mapper->GetLastCulledCells(); }, culled, triangles);
  std::cout << "  " << culled << " cells culled, triangles " << triangles[0] << " (without "
            << triangles[1] << ")" << std::endl;
  CF_CHECK(same && culled > 1000 && triangles[0] < triangles[1]);
  return EXIT_SUCCESS;
}

int CheckSkipping()
{
  auto grid = DyedCylinder();
  Scene s(grid, "d");
  vtkNew<vtkPiecewiseFunction> opacity; // zero at zero
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(1.0, 0.8);
  s.Property->SetScalarOpacity(opacity);
  const char* variants[] = { "pre-integrated", "one sample per slice", "jittered" };
  for (int v = 0; v < 3; ++v)
  {
    s.Mapper->SetPreIntegration(v == 0);
    s.Mapper->SetUseJittering(v == 2);
    vtkIdType skipped = 0, triangles[2];
    std::cout << "empty-space skipping of a ball of dye, " << variants[v] << ":" << std::endl;
    const bool same = SamePicture(
      s, [&](bool on) { s.Mapper->SetEmptySpaceSkipping(on); },
      [&] { return s.Mapper->GetLastSkippedCells(); }, skipped, triangles);
    std::cout << "  " << skipped << " of " << (15 * 64 * 9) << " cells skipped, triangles "
              << triangles[0] << " (without " << triangles[1] << ")" << std::endl;
    CF_CHECK(same && skipped > 4000 && triangles[0] < triangles[1] / 2);
  }
  // Not skipped: opacity above zero at zero, and maximum intensity projection.
  opacity->AddPoint(0.0, 0.01);
  s.Render();
  const vtkIdType visibleBackground = s.Mapper->GetLastSkippedCells();
  opacity->AddPoint(0.0, 0.0);
  s.Mapper->SetBlendModeToMaximumIntensity();
  s.Render();
  const vtkIdType mip = s.Mapper->GetLastSkippedCells();
  std::cout << "skipped with opacity 0.01 at zero: " << visibleBackground
            << ", with maximum intensity projection: " << mip << std::endl;
  CF_CHECK(visibleBackground == 0 && mip == 0);
  return EXIT_SUCCESS;
}

/// SliceCountFromTexture: fewer slices where the texture (one texel per node) has fewer
/// texels along the view, the picture close to the default's (pre-integrated); a
/// SampleDistance of the user's stays.
int CheckSliceCount()
{
  auto grid = DyedCylinder();
  Scene s(grid, "s");
  const std::vector<unsigned char> all = s.Render();
  const int planes = s.Mapper->GetLastPlaneCount();
  s.Mapper->SliceCountFromTextureOn();
  const std::vector<unsigned char> fewer = s.Render();
  const int chosen = s.Mapper->GetLastPlaneCount();
  const bool fromTexture = s.Mapper->GetLastSlicesFromTexture();
  double mean;
  int max;
  cftest::Difference(all, fewer, mean, max);
  s.Mapper->SetSampleDistance(0.01);
  s.Render();
  const int given = s.Mapper->GetLastPlaneCount();
  std::cout << "slice count from the texture: " << chosen << " slices instead of " << planes
            << ", difference mean " << mean << " max " << max
            << "; a sample distance of 0.01: " << given << " slices" << std::endl;
  CF_CHECK(fromTexture && chosen < planes && mean < 1.0 && given > planes &&
    !s.Mapper->GetLastSlicesFromTexture());
  return EXIT_SUCCESS;
}
} // namespace

int TestSliceMapperCulling(int, char*[])
{
  if (CheckCulling() != EXIT_SUCCESS || CheckSliceCount() != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return CheckSkipping();
}
