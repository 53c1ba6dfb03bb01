// SPDX-License-Identifier: BSD-3-Clause
// Blur of the advection schemes, measured on a dye blob (a sharp disk of radius 6 texels in
// i and j) carried once round the synthetic
// cylinder (solid-body rotation: a uniform shift of 0.32 texels per step along the periodic
// j axis of C-Space, 200 RK4 steps). Semi-Lagrangian transport smears the blob's edges over
// many texels and lowers its peak; MacCormack blurs less; the level set keeps the 10-90 % edge
// width within 2 texels, its size, and brings the centroid back within 1 texel. Every scheme
// keeps the maximum principle. The filter's MACCORMACK scheme gives the kernel's result.
#include "CSpaceTestUtilities.h"
#include "CurviFlowTestFlows.h"
#include "CurviFlowTestMacros.h"
#include "TextureAdvectionKernel.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkTextureAdvection.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

using namespace curviflow;

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr int StepsPerRevolution = 200;
constexpr int BlobI = 8, BlobJ = 18; ///< the dye blob: a disk round this texel (all k)
constexpr double BlobRadius = 6.0;   ///< texels

/// The rotating cylinder's C-Space field (17 x 65 x 5 texels, period 64 along j).
struct Cylinder : cftest::ResampledFlow
{
  AdvectionField F;
  Cylinder()
  {
    cftest::SetRotatingCylinder(*this, 2.0);
    this->Resample->Update();
    vtkImageData* img = vtkImageData::SafeDownCast(this->Resample->GetOutputDataObject(0));
    img->GetDimensions(this->F.Dims);
    this->F.Periodic[1] = true;
    this->F.Velocity =
      vtkFloatArray::SafeDownCast(img->GetPointData()->GetArray("CSpaceVelocity"))->GetPointer(0);
  }
  std::vector<float> Blob() const
  {
    std::vector<float> v(this->F.NumberOfTexels(), 0.0f);
    for (std::int64_t n = 0; n < this->F.NumberOfTexels(); ++n)
    {
      const int i = int(n % this->F.Dims[0]), j = int((n / this->F.Dims[0]) % this->F.Dims[1]);
      const double r2 = double(i - BlobI) * (i - BlobI) + double(j - BlobJ) * (j - BlobJ);
      v[n] = r2 <= BlobRadius * BlobRadius ? 1.0f : 0.0f;
    }
    return v;
  }
};

/// One revolution with @p scheme (kernel steps, serial).
std::vector<float> Revolve(const AdvectionField& f, std::vector<float> v, AdvectionScheme scheme)
{
  AdvectionStepOptions o;
  o.Scheme = scheme;
  o.TimeStep = 2.0 * Pi / StepsPerRevolution;
  o.Method = Integrator::RK4;
  const std::int64_t n = f.NumberOfTexels();
  std::vector<float> out(n), hat(n), tilde(n);
  for (int s = 0; s < StepsPerRevolution; ++s)
  {
    if (scheme == AdvectionScheme::MacCormack)
    {
      MacCormackStep(f, v.data(), hat.data(), tilde.data(), out.data(), o,
        [n](auto&& kernel) { kernel(std::int64_t(0), n); });
    }
    else
    {
      AdvectScalarStep(f, v.data(), out.data(), o, 0, n);
    }
    v.swap(out);
  }
  return v;
}

/// The profile along j through the blob's centre (k = 2), without the seam duplicate.
std::vector<double> Profile(const AdvectionField& f, const std::vector<float>& v)
{
  std::vector<double> p(f.Dims[1] - 1);
  for (int j = 0; j + 1 < f.Dims[1]; ++j)
  {
    p[j] = v[f.Index(BlobI, j, f.Dims[2] / 2)];
  }
  return p;
}

/// Where the periodic profile @p p first crosses @p level going from @p from in direction
/// @p dir (linear interpolation between texels), in texels from @p from.
double Crossing(const std::vector<double>& p, int from, int dir, double level)
{
  const int n = int(p.size());
  for (int s = 0; s < n; ++s)
  {
    const double a = p[((from + dir * s) % n + n) % n];
    const double b = p[((from + dir * (s + 1)) % n + n) % n];
    if ((a - level) * (b - level) <= 0.0 && a != b)
    {
      return s + (level - a) / (b - a);
    }
  }
  return n;
}

/// The widest 10-90 % edge of the box's two edges, searched outward from the box's peak.
double EdgeWidth(const std::vector<double>& p)
{
  const int peak = int(std::max_element(p.begin(), p.end()) - p.begin());
  double width = 0.0;
  for (int dir : { -1, 1 })
  {
    width = std::max(width, Crossing(p, peak, dir, 0.1) - Crossing(p, peak, dir, 0.9));
  }
  return width;
}

/// Circular centroid along j (texels), and the second moment about it.
void Moments(const std::vector<double>& p, double& centroid, double& spread)
{
  const int n = int(p.size());
  double s = 0.0, c = 0.0, w = 0.0;
  for (int j = 0; j < n; ++j)
  {
    s += p[j] * std::sin(2.0 * Pi * j / n);
    c += p[j] * std::cos(2.0 * Pi * j / n);
    w += p[j];
  }
  centroid = std::atan2(s, c) / (2.0 * Pi) * n;
  centroid = centroid < 0.0 ? centroid + n : centroid;
  double m2 = 0.0;
  for (int j = 0; j < n; ++j)
  {
    double d = j - centroid;
    d -= n * std::round(d / n);
    m2 += p[j] * d * d;
  }
  spread = std::sqrt(m2 / w);
}

/// @p adv set up to carry the blob on the cylinder's field (an INPUT_TEXTURE).
void BlobAdvection(const Cylinder& cyl, vtkTextureAdvection* adv)
{
  const std::vector<float> blob = cyl.Blob();
  vtkNew<vtkImageData> initial;
  initial->SetDimensions(cyl.F.Dims);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(initial->GetNumberOfPoints());
  std::copy(blob.begin(), blob.end(), values->GetPointer(0));
  initial->GetPointData()->SetScalars(values);
  adv->SetInputConnection(cyl.Resample->GetOutputPort());
  adv->SetInitialTextureData(initial);
  adv->SetInitialTexture(vtkTextureAdvection::INPUT_TEXTURE);
}

/// One revolution of the box through the filter (CPU) with @p scheme.
std::vector<float> FilterRevolve(const Cylinder& cyl, int scheme)
{
  const std::vector<float> box = cyl.Blob();
  vtkNew<vtkTextureAdvection> adv;
  BlobAdvection(cyl, adv);
  adv->SetScheme(scheme);
  adv->SetNumberOfSteps(StepsPerRevolution);
  adv->SetTimeStep(2.0 * Pi / StepsPerRevolution);
  adv->Update();
  vtkDataArray* out = adv->GetOutput()->GetPointData()->GetScalars();
  std::vector<float> v(box.size());
  for (std::size_t n = 0; n < v.size(); ++n)
  {
    v[n] = float(out->GetComponent(vtkIdType(n), 0));
  }
  return v;
}

int CheckSchemes(const Cylinder& cyl)
{
  const auto p0 = Profile(cyl.F, cyl.Blob());
  double c0, s0;
  Moments(p0, c0, s0);
  const char* names[3] = { "semi-Lagrangian", "MacCormack", "level set" };
  double widths[3], centroids[3], spreads[3];
  float lo[3], hi[3];
  for (int k = 0; k < 3; ++k)
  {
    const std::vector<float> v = FilterRevolve(cyl, k);
    auto p = Profile(cyl.F, v);
    lo[k] = *std::min_element(v.begin(), v.end());
    hi[k] = *std::max_element(v.begin(), v.end());
    Moments(p, centroids[k], spreads[k]);
    // The edge width of the profile normalised to its own peak (a blurred box never reaches
    // 0.9 of the original height).
    const double peak = *std::max_element(p.begin(), p.end());
    for (double& x : p)
    {
      x /= peak;
    }
    widths[k] = EdgeWidth(p);
    std::cout << names[k] << ": peak " << peak << ", 10-90 % edge " << widths[k]
              << " texels, spread " << spreads[k] << " (initial " << s0 << "), centroid moved "
              << std::abs(centroids[k] - c0) << ", range [" << lo[k] << ", " << hi[k] << "]\n";
  }
  // The level set keeps the edge and the centroid; the others blur.
  CF_CHECK(widths[2] <= 2.0);
  CF_CHECK(std::abs(centroids[2] - c0) <= 1.0);
  CF_CHECK(std::abs(spreads[2] - s0) <= 0.1 * s0);
  CF_CHECK(widths[0] > 3.0 * widths[2] && widths[1] > 2.0 * widths[2]);
  CF_CHECK(spreads[1] < spreads[0]); // MacCormack blurs less than semi-Lagrangian
  for (int k = 0; k < 3; ++k)
  {
    CF_CHECK(lo[k] >= 0.0f && hi[k] <= 1.0f); // maximum principle
  }
  return EXIT_SUCCESS;
}

/// The filter's MACCORMACK scheme (vtkSMPTools passes) equals the serial kernel steps.
int CheckFilter(const Cylinder& cyl)
{
  const std::vector<float> box = cyl.Blob();
  vtkNew<vtkTextureAdvection> adv;
  BlobAdvection(cyl, adv);
  adv->SetSchemeToMacCormack();
  adv->SetNumberOfSteps(StepsPerRevolution);
  adv->SetTimeStep(2.0 * Pi / StepsPerRevolution);
  adv->Update();
  vtkDataArray* out = adv->GetOutput()->GetPointData()->GetScalars();
  const std::vector<float> ref = Revolve(cyl.F, box, AdvectionScheme::MacCormack);
  double diff = 0.0;
  for (std::size_t n = 0; n < ref.size(); ++n)
  {
    diff = std::max(diff, std::abs(out->GetComponent(vtkIdType(n), 0) - ref[n]));
  }
  std::cout << "filter vs kernel (MacCormack): max |difference| " << diff << "\n";
  CF_CHECK(diff <= 1e-6);
  return EXIT_SUCCESS;
}
}

int TestSharpAdvection(int, char*[])
{
  Cylinder cyl;
  if (CheckSchemes(cyl) != EXIT_SUCCESS || CheckFilter(cyl) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
