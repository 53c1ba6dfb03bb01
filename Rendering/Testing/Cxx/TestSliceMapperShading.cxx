// SPDX-License-Identifier: BSD-3-Clause
// Gradient shading (vtkVolumeProperty::ShadeOn) against the analytic light: a texture f = x
// (a flat sheet of dye across x) has the P-Space normal +-x; with ambient a,
// diffuse 1, no specular and one light towards L, every pixel is (a + |n . L|) times the
// unshaded one. On a sheared grid (x = i + 0.4 j) the normal must stay +-x: the C-Space
// gradient (1, 0.4, 0) mapped with M^-T, not used as it is; and on the synthetic O-grid cylinder
// all round its axis; clustered and boundary slicing are lit as per cell. Opacity is unchanged
// by shading
// (red dye over a green background: the green channel is 255 (1 - alpha)). The volume
// property's gradient opacity takes the same P-Space gradient. The texture the shader
// differences holds its one-texel differences (curviflow::PackValueAndDifferences): a linear
// sample of them equals the difference of the linear samples one texel either way, clamped to
// the edges as the sampler clamps, to float round-off (checked at 2000 points of a random
// 5 x 4 x 3 texture within its texel centres, where fragments sample).
#include "CurviFlowImageCompare.h"
#include "CurviFlowSliceScene.h"
#include "CurviFlowTestMacros.h"
#include "ShadingBasisKernel.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkCurvilinearSliceMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <iostream>

namespace
{
const int W = 64;

/// A box [0,1]^2 x [0, 0.5] (x sheared by @p shear along j) with the point scalar f = x.
vtkSmartPointer<vtkStructuredGrid> Box(double shear)
{
  const int n[3] = { 9, 9, 5 };
  auto grid = vtkSmartPointer<vtkStructuredGrid>::New();
  grid->SetDimensions(n);
  vtkNew<vtkPoints> pts;
  vtkNew<vtkFloatArray> f;
  f->SetName("f");
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
      {
        const double y = double(j) / (n[1] - 1);
        const double x = double(i) / (n[0] - 1) + shear * (y - 0.5);
        pts->InsertNextPoint(x, y, 0.5 * k / (n[2] - 1));
        f->InsertNextValue(float(0.5 + 0.5 * x));
      }
  grid->SetPoints(pts);
  grid->GetPointData()->SetScalars(f);
  return grid;
}

struct Scene : cftest::SliceScene
{
  vtkNew<vtkLight> Light;
  Scene()
    : cftest::SliceScene(W)
  {
    // Red dye over a green background: red shows the light, green the opacity (1 - alpha).
    this->Color->RemoveAllPoints();
    this->Opacity->RemoveAllPoints();
    this->Color->AddRGBPoint(0.0, 1, 0, 0);
    this->Color->AddRGBPoint(1.0, 1, 0, 0);
    this->Renderer->SetBackground(0.0, 1.0, 0.0);
    this->Opacity->AddPoint(0.0, 0.6);
    this->Opacity->AddPoint(1.0, 0.6);
    this->Property->SetScalarOpacityUnitDistance(0.2);
    this->Property->SetAmbient(0.2);
    this->Property->SetDiffuse(1.0);
    this->Property->SetSpecular(0.0);
    this->Light->SetLightTypeToSceneLight();
    this->Light->SetFocalPoint(0.5, 0.5, 0.0);
    this->Renderer->AddLight(this->Light);
    cftest::FaceOnCamera(this->Renderer->GetActiveCamera(), 0.5, 0.5, 0.5);
  }
  std::vector<unsigned char> Render(bool shade)
  {
    this->Property->SetShade(shade);
    this->Window->Render();
    return cftest::Capture(this->Window);
  }
};

/// A sampler clamped to its edges, linear: @p v (@p d texels, x fastest, @p stride floats a
/// texel) at texel coordinates @p x (texel centres at integers).
double Linear(const float* v, const int d[3], int stride, const double x[3])
{
  int lo[3];
  double w[3];
  for (int a = 0; a < 3; ++a)
  {
    const double c = std::min(std::max(x[a], 0.0), double(d[a] - 1));
    lo[a] = std::min(int(std::floor(c)), d[a] - 1);
    w[a] = c - lo[a];
  }
  double sum = 0.0;
  for (int corner = 0; corner < 8; ++corner)
  {
    double weight = 1.0;
    int at[3];
    for (int a = 0; a < 3; ++a)
    {
      const int up = (corner >> a) & 1;
      at[a] = std::min(lo[a] + up, d[a] - 1);
      weight *= up ? w[a] : 1.0 - w[a];
    }
    sum += weight * v[stride * ((at[2] * d[1] + at[1]) * d[0] + at[0])];
  }
  return sum;
}

int CheckDifferences()
{
  const int d[3] = { 5, 4, 3 };
  const int n = d[0] * d[1] * d[2];
  std::vector<float> v(n), packed(4 * n);
  unsigned state = 12345u;
  auto random = [&state]()
  { return double((state = state * 1664525u + 1013904223u) >> 8) / double(1u << 24); };
  for (float& x : v)
    x = float(random());
  curviflow::PackValueAndDifferences(v.data(), d, 0, n, packed.data());
  double worst = 0.0;
  for (int t = 0; t < n; ++t)
    CF_CHECK(packed[4 * t] == v[t]);
  for (int s = 0; s < 2000; ++s)
  {
    const double x[3] = { (d[0] - 1.0) * random(), (d[1] - 1.0) * random(),
      (d[2] - 1.0) * random() };
    for (int a = 0; a < 3; ++a)
    {
      double up[3] = { x[0], x[1], x[2] }, down[3] = { x[0], x[1], x[2] };
      up[a] += 1.0;
      down[a] -= 1.0;
      const double expected = Linear(v.data(), d, 1, up) - Linear(v.data(), d, 1, down);
      worst = std::max(worst, std::abs(Linear(packed.data() + 1 + a, d, 4, x) - expected));
    }
  }
  std::cout << "differences in the texture against differenced samples: max |error| " << worst
            << "\n";
  CF_CHECK(worst < 1e-6);
  return EXIT_SUCCESS;
}

int Pixel(const std::vector<unsigned char>& img, double fx, double fy, int c)
{
  const int x = int(fx * W), y = int(fy * W);
  return img[3 * (y * W + x) + c];
}

/// Shaded over unshaded at the centre, against ambient + |n . L| for n = +-x.
int CheckLight(Scene& s, const double toLight[3], double expected, const char* what)
{
  s.Light->SetPosition(0.5 + toLight[0], 0.5 + toLight[1], toLight[2]);
  const auto plain = s.Render(false);
  const auto lit = s.Render(true);
  for (double fx : { 0.3, 0.5, 0.7 })
  {
    const double p = Pixel(plain, fx, 0.5, 0), q = Pixel(lit, fx, 0.5, 0);
    std::cout << what << " at x = " << fx << ": unshaded " << p << ", shaded " << q << ", analytic "
              << expected * p << std::endl;
    CF_CHECK(p > 100.0 && std::abs(q - expected * p) <= 2.0);
    CF_CHECK(Pixel(lit, fx, 0.5, 1) == Pixel(plain, fx, 0.5, 1)); // the opacity unchanged
  }
  return EXIT_SUCCESS;
}
}

/**
 * Gradient opacity g(|grad f|) = |grad f| over [0, 1]: f = 0.5 + 0.5 x has |grad f| = 0.5 in
 * P-Space on the plain and the sheared box (in C-Space the sheared one's would differ), so
 * every slab's opacity is halved and the box's opacity 1 - (1 - A)^(L/U) becomes
 * 1 - (1 - A)^(L/(2U)) for many thin slabs: red = 255 (1 - 0.4^1.25) = 174 (±2 levels).
 */
int CheckGradientOpacity(Scene& s)
{
  vtkNew<vtkPiecewiseFunction> g;
  g->AddPoint(0.0, 0.0);
  g->AddPoint(1.0, 1.0);
  s.Property->SetGradientOpacity(g);
  s.Property->DisableGradientOpacityOff();
  const auto img = s.Render(false);
  s.Property->DisableGradientOpacityOn(); // (VTK 9.1 cannot remove it: the default 1)
  const double analytic = 255.0 * (1.0 - std::pow(0.4, 1.25));
  for (double fx : { 0.3, 0.5, 0.7 })
  {
    const int red = Pixel(img, fx, 0.5, 0);
    std::cout << "gradient opacity at x = " << fx << ": red " << red << ", analytic " << analytic
              << std::endl;
    CF_CHECK(std::abs(red - analytic) <= 2.0);
  }
  return EXIT_SUCCESS;
}

/**
 * The synthetic cylinder (an O-grid annulus 0.5 <= r <= 2, periodic in theta) with the sheet
 * f = 0.5 + 0.1 x: its normal is +-x in P-Space although the grid lines turn round the axis;
 * all round the hole the light gives ambient + |n . L| (L along (1, 0, 1)), within 2 levels.
 */
int CheckCylinder(Scene& s)
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToCylinder();
  src->SetInnerRadius(0.5);
  src->SetOuterRadius(2.0);
  src->SetDimensions(17, 65, 5);
  src->Update();
  vtkNew<vtkStructuredGrid> grid;
  grid->DeepCopy(src->GetOutput());
  vtkNew<vtkFloatArray> f;
  f->SetName("f");
  for (vtkIdType n = 0; n < grid->GetNumberOfPoints(); ++n)
  {
    double x[3];
    grid->GetPoint(n, x);
    f->InsertNextValue(float(0.5 + 0.1 * x[0]));
  }
  grid->GetPointData()->SetScalars(f);
  s.Mapper->SetInputData(grid);
  cftest::FaceOnCamera(s.Renderer->GetActiveCamera(), 0.0, 0.0, 2.0);
  s.Light->SetFocalPoint(0.0, 0.0, 0.0);
  s.Light->SetPosition(1.0, 0.0, 1.0);
  const auto plain = s.Render(false);
  const auto lit = s.Render(true);
  const double expected = 0.2 + std::sqrt(0.5);
  // (x, y) = (1.25, 0), (0, 1.25), (0.9, 0.9), (0, -1.25), (-1.25, 0): fractions (x + 2) / 4.
  // (The sheet is edge-on to the eye: a two-sided normal turned towards the eye would be left to
  // the sign of rounding noise; the light is |n . L| on either side.)
  const double at[5][2] = { { 0.8125, 0.5 }, { 0.5, 0.8125 }, { 0.725, 0.725 }, { 0.5, 0.1875 },
    { 0.1875, 0.5 } };
  bool ok = true;
  for (const auto& p : at)
  {
    const double a = Pixel(plain, p[0], p[1], 0), b = Pixel(lit, p[0], p[1], 0);
    std::cout << "cylinder at " << p[0] << ", " << p[1] << ": unshaded " << a << ", shaded " << b
              << ", analytic " << expected * a << std::endl;
    ok = ok && a > 100.0 && std::abs(b - expected * a) <= 2.0;
  }
  CF_CHECK(ok);
  cftest::FaceOnCamera(s.Renderer->GetActiveCamera(), 0.5, 0.5, 0.5);
  s.Light->SetFocalPoint(0.5, 0.5, 0.0);
  return EXIT_SUCCESS;
}

int TestSliceMapperShading(int, char*[])
{
  if (CheckDifferences() != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  Scene s;
  const double oblique[3] = { 1.0, 0.0, 1.0 }, across[3] = { 0.0, 1.0, 1.0 };
  for (double shear : { 0.0, 0.4 })
  {
    vtkSmartPointer<vtkStructuredGrid> grid = Box(shear);
    s.Mapper->SetInputData(grid);
    // n = +-x: |n . L| = 1/sqrt(2) for L along (1, 0, 1), 0 for L along (0, 1, 1).
    if (CheckGradientOpacity(s) != EXIT_SUCCESS ||
      CheckLight(s, oblique, 0.2 + std::sqrt(0.5), shear > 0 ? "sheared, oblique" : "oblique") !=
        EXIT_SUCCESS ||
      CheckLight(s, across, 0.2, shear > 0 ? "sheared, across" : "across") != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
  }
  // Every slicing mode is lit the same way (clusters and the boundary are exact on an affine
  // grid).
  s.Mapper->SetInputData(Box(0.4));
  s.Mapper->SetMode(vtkCurvilinearSliceMapper::CLUSTERED);
  const bool clustered = CheckLight(s, oblique, 0.2 + std::sqrt(0.5), "clustered") == EXIT_SUCCESS;
  s.Mapper->SetMode(vtkCurvilinearSliceMapper::BOUNDARY_SUBDIVISION);
  const bool boundary = CheckLight(s, oblique, 0.2 + std::sqrt(0.5), "boundary") == EXIT_SUCCESS;
  s.Mapper->SetMode(vtkCurvilinearSliceMapper::PER_CELL);
  CF_CHECK(clustered && boundary);
  return CheckCylinder(s);
}
