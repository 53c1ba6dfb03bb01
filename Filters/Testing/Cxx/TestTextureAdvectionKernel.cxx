// SPDX-License-Identifier: BSD-3-Clause
// CPU reference of texture advection (TextureAdvectionKernel): identity at zero velocity,
// exact shifts, the maximum principle for steps from 1e-6 to 1e3 CFL steps, accumulation of
// tiny steps (and uint8 stagnation), periodic wrapping, and a dye blob carried once round the
// synthetic cylinder returning to its start (RK4, centroid error <= 1 texel); steps on a
// steady field's departure points equal the traced steps.
#include "CSpaceTestUtilities.h"
#include "CurviFlowTestFlows.h"
#include "TextureAdvectionKernel.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"

#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkUnsignedCharArray.h"

#include <iostream>
#include <vector>

using namespace curviflow;

namespace
{
constexpr double Pi = 3.14159265358979323846;

struct Texture
{
  AdvectionField F;
  std::vector<float> Velocity;
  Texture(int t0, int t1, int t2, glm::dvec3 texelsPerStep, bool periodic0 = false)
  {
    F.Dims[0] = t0;
    F.Dims[1] = t1;
    F.Dims[2] = t2;
    F.Periodic[0] = periodic0;
    Velocity.resize(3 * F.NumberOfTexels());
    for (std::int64_t n = 0; n < F.NumberOfTexels(); ++n)
      for (int a = 0; a < 3; ++a)
        Velocity[3 * n + a] = float(texelsPerStep[a] / F.Dims[a]);
    F.Velocity = Velocity.data();
  }
};

void Step(const AdvectionField& f, std::vector<float>& v, const AdvectionStepOptions& o)
{
  std::vector<float> out(v.size());
  AdvectScalarStep(f, v.data(), out.data(), o, 0, f.NumberOfTexels());
  v.swap(out);
}

/// Least-squares shift d (in texels, along i) between a periodic sine texture and its advection.
double EstimateShift(const std::vector<float>& before, const std::vector<float>& after, int t0)
{
  double num = 0.0, den = 0.0;
  const double k = 2.0 * Pi / (t0 - 1);
  for (std::size_t n = 0; n < before.size(); ++n)
  {
    const int i = int(n % t0);
    const double g = 0.5 * k * std::cos(k * i); // d value / d p
    num += (double(before[n]) - after[n]) * g;
    den += g * g;
  }
  return num / den;
}

/// Zero velocity: identity for every integrator and any step.
int CheckZeroVelocity()
{
  Texture t(9, 7, 5, glm::dvec3(0.0));
  std::vector<float> v(t.F.NumberOfTexels());
  for (std::size_t n = 0; n < v.size(); ++n)
    v[n] = HashUniform(n, 7);
  const std::vector<float> v0 = v;
  for (Integrator m : { Integrator::Euler, Integrator::RK2, Integrator::RK4 })
  {
    AdvectionStepOptions o;
    o.Method = m;
    o.TimeStep = 123.0;
    Step(t.F, v, o);
    CF_CHECK(v == v0);
  }
  return EXIT_SUCCESS;
}

/// Uniform velocity of k texels per step: an exact shift, inflow upstream.
int CheckExactShift()
{
  Texture t(16, 6, 4, glm::dvec3(2.0, 1.0, 0.0));
  std::vector<float> v(t.F.NumberOfTexels());
  for (std::size_t n = 0; n < v.size(); ++n)
    v[n] = HashUniform(n, 3);
  const std::vector<float> v0 = v;
  AdvectionStepOptions o;
  o.InflowValue = -1.0f;
  for (int s = 0; s < 3; ++s)
    Step(t.F, v, o);
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 16; ++i)
      {
        const float got = v[t.F.Index(i, j, k)];
        const float want = (i >= 6 && j >= 3) ? v0[t.F.Index(i - 6, j - 3, k)] : -1.0f;
        CF_CHECK_MSG(std::abs(got - want) <= 1e-5f, i << " " << j << " " << k);
      }
  return EXIT_SUCCESS;
}

/// Periodic axis: a shift of 5 texels on a 21-texel axis (period 20) wraps round the seam.
int CheckPeriodicWrap()
{
  Texture t(21, 3, 1, glm::dvec3(5.0, 0.0, 0.0), true);
  std::vector<float> v(t.F.NumberOfTexels());
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 21; ++i)
      v[t.F.Index(i, j, 0)] = float(i % 20) + 100.0f * j; // seam texel 20 == texel 0
  AdvectionStepOptions o;
  o.InflowValue = -1.0f;
  o.Method = Integrator::Euler;
  Step(t.F, v, o);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 21; ++i)
      CF_CHECK(std::abs(v[t.F.Index(i, j, 0)] - (float((i + 15) % 20) + 100.0f * j)) < 1e-4f);
  return EXIT_SUCCESS;
}

/// The potential cylinder's C-Space field (periodic along j) with one hole.
struct CylinderField
{
  vtkNew<vtkCToCSpaceResample> CSpace;
  std::vector<std::uint8_t> Valid;
  AdvectionField F;
  CylinderField()
  {
    vtkNew<vtkCurvilinearFlowSource> src;
    src->SetCaseToPotentialCylinder();
    src->SetDimensions(17, 49, 5);
    this->CSpace->SetInputConnection(src->GetOutputPort());
    this->CSpace->SetSamplingFactor(2.0);
    this->CSpace->Update();
    vtkImageData* img = vtkImageData::SafeDownCast(this->CSpace->GetOutputDataObject(0));
    img->GetDimensions(this->F.Dims);
    this->F.Periodic[1] = true;
    auto vel = vtkFloatArray::SafeDownCast(img->GetPointData()->GetArray("CSpaceVelocity"));
    this->F.Velocity = vel->GetPointer(0);
    this->Valid.assign(this->F.NumberOfTexels(), 1);
    this->Valid[this->F.Index(10, 20, 3)] = 0;
    this->F.Valid = this->Valid.data();
  }
  /// The time step of one texel at the fastest texel's speed.
  double CflStep() const
  {
    double umax = 0.0;
    for (std::int64_t n = 0; n < this->F.NumberOfTexels(); ++n)
      for (int a = 0; a < 3; ++a)
        umax = std::max(umax, std::abs(double(this->F.Velocity[3 * n + a])) * this->F.Dims[a]);
    return 1.0 / umax;
  }
};

/// Maximum principle: any step from 1e-6 to 1e3 CFL steps, on a curved field with holes.
int CheckMaximumPrinciple()
{
  const CylinderField cylinder;
  const AdvectionField& f = cylinder.F;
  const double cfl = cylinder.CflStep();
  for (double factor : { 1e-6, 1e-3, 1.0, 7.5, 1e3 })
    for (Integrator m : { Integrator::Euler, Integrator::RK4 })
    {
      std::vector<float> v(f.NumberOfTexels());
      for (std::size_t n = 0; n < v.size(); ++n)
        v[n] = 0.25f + 0.5f * HashUniform(n, 11);
      AdvectionStepOptions o;
      o.TimeStep = factor * cfl;
      o.Method = m;
      o.InflowValue = 0.25f;
      for (int s = 0; s < 4; ++s)
        Step(f, v, o);
      for (float x : v)
        CF_CHECK_MSG(std::isfinite(x) && x >= 0.25f - 1e-6f && x <= 0.75f + 1e-6f,
          "dt " << factor << " CFL: " << x);
    }
  return EXIT_SUCCESS;
}

/// Departure points: steps that look up TraceDepartures' points give the traced steps' values
/// bit for bit (semi-Lagrangian and MacCormack; sub-steps, traces leaving the domain, a hole, a
/// periodic seam), and the points serve only the options they were traced for.
int CheckDepartures()
{
  const CylinderField cylinder;
  const AdvectionField& f = cylinder.F;
  const std::int64_t n = f.NumberOfTexels();
  auto forEach = [n](auto&& kernel) { kernel(std::int64_t(0), n); };
  for (AdvectionScheme scheme : { AdvectionScheme::SemiLagrangian, AdvectionScheme::MacCormack })
  {
    AdvectionStepOptions o;
    o.Scheme = scheme;
    o.TimeStep = 7.5 * cylinder.CflStep(); // (sub-steps; traces leave the domain)
    o.InflowValue = 0.25f;
    o.SubSteps.MaximumSubSteps = 16;
    const bool reverse = scheme == AdvectionScheme::MacCormack;
    DeparturePoints d;
    CF_CHECK(!d.Serves(o, n, reverse));
    d.Prepare(o, n, reverse);
    TraceDepartures(f, o, false, d.Forward.data(), 0, n);
    if (reverse)
      TraceDepartures(f, o, true, d.Reverse.data(), 0, n);
    CF_CHECK(d.Serves(o, n, reverse) && d.Serves(o, n, false) && !d.Serves(o, n + 1, reverse));
    AdvectionStepOptions other = o;
    other.TimeStep = 0.5 * o.TimeStep;
    CF_CHECK(!d.Serves(other, n, reverse));
    other = o;
    other.SubSteps.MaximumSubSteps = 8;
    CF_CHECK(!d.Serves(other, n, reverse));
    AdvectionStepOptions cached = o;
    d.Attach(cached);
    CF_CHECK(
      cached.Departures == d.Forward.data() && (cached.ReverseDepartures != nullptr) == reverse);
    std::vector<float> traced(n), looked(n), next(n), hat(n), tilde(n);
    for (std::int64_t t = 0; t < n; ++t)
      traced[t] = looked[t] = HashUniform(t, 5);
    int moved = 0;
    for (int step = 0; step < 3; ++step)
      for (const AdvectionStepOptions* opt : { &o, &cached })
      {
        std::vector<float>& v = opt == &o ? traced : looked;
        if (reverse)
          MacCormackStep(f, v.data(), hat.data(), tilde.data(), next.data(), *opt, forEach);
        else
          AdvectScalarStep(f, v.data(), next.data(), *opt, 0, n);
        moved += next != v ? 1 : 0;
        v.swap(next);
      }
    CF_CHECK_MSG(traced == looked && moved == 6,
      "scheme " << int(scheme) << ": the looked-up steps differ from the traced ones");
  }
  std::cout << "departure points: semi-Lagrangian and MacCormack steps equal the traced ones\n";
  return EXIT_SUCCESS;
}

/// Tiny steps accumulate: 1000 steps of 1e-3 texel move a float32 texture by 1 texel +- 5 %;
/// an 8-bit texture stagnates (the paper-era trap), float16 drifts.
int CheckTinySteps()
{
  const int t0 = 64;
  Texture t(t0, 2, 1, glm::dvec3(1e-3, 0.0, 0.0), true);
  std::vector<float> v0(t.F.NumberOfTexels());
  for (std::size_t n = 0; n < v0.size(); ++n)
  {
    const int i = int(n % t0);
    v0[n] = float(0.5 + 0.5 * std::sin(2.0 * Pi * i / (t0 - 1)));
  }
  double shift[3];
  for (int precision = 0; precision < 3; ++precision)
  {
    std::vector<float> v = v0;
    for (auto& x : v)
      x = precision == 1 ? QuantiseUNorm8(x) : (precision == 2 ? QuantiseHalf(x) : x);
    const std::vector<float> start = v;
    AdvectionStepOptions o;
    o.Method = Integrator::Euler;
    for (int s = 0; s < 1000; ++s)
    {
      Step(t.F, v, o);
      for (auto& x : v)
        x = precision == 1 ? QuantiseUNorm8(x) : (precision == 2 ? QuantiseHalf(x) : x);
    }
    shift[precision] = EstimateShift(start, v, t0);
  }
  std::cout << "1000 steps of 1e-3 texel: float32 shift " << shift[0] << ", uint8 " << shift[1]
            << ", float16 " << shift[2] << " texels" << std::endl;
  CF_CHECK(std::abs(shift[0] - 1.0) <= 0.05);
  CF_CHECK(std::abs(shift[1]) <= 0.05); // stagnation: an 8-bit texture does not move
  return EXIT_SUCCESS;
}

/// Centroid (i, j) of texture @p x of field @p f: circular mean along the periodic j axis,
/// plain mean along i.
glm::dvec2 Centroid(const AdvectionField& f, const std::vector<float>& x)
{
  double s = 0.0, c = 0.0, si = 0.0, w = 0.0;
  for (std::int64_t n = 0; n < f.NumberOfTexels(); ++n)
  {
    const int i = int(n % f.Dims[0]), j = int((n / f.Dims[0]) % f.Dims[1]);
    if (j == f.Dims[1] - 1)
      continue; // the duplicated seam texel
    const double th = 2.0 * Pi * j / (f.Dims[1] - 1);
    s += x[n] * std::sin(th);
    c += x[n] * std::cos(th);
    si += x[n] * i;
    w += x[n];
  }
  double j = std::atan2(s, c) / (2.0 * Pi) * (f.Dims[1] - 1);
  return glm::dvec2(si / w, j < 0 ? j + (f.Dims[1] - 1) : j);
}

/// Dye blob once round the cylinder (a straight line in C-Space): RK4, 48 steps.
int CheckBlobRevolution()
{
  cftest::ResampledFlow cylinder;
  cftest::SetRotatingCylinder(cylinder, 2.0);
  cylinder.Resample->Update();
  vtkImageData* img = vtkImageData::SafeDownCast(cylinder.Resample->GetOutputDataObject(0));
  AdvectionField f;
  img->GetDimensions(f.Dims); // 17 x 65 x 5, period 64 texels along j
  f.Periodic[1] = true;
  f.Velocity =
    vtkFloatArray::SafeDownCast(img->GetPointData()->GetArray("CSpaceVelocity"))->GetPointer(0);
  std::vector<float> v(f.NumberOfTexels(), 0.0f);
  for (std::int64_t n = 0; n < f.NumberOfTexels(); ++n)
  {
    const int i = int(n % f.Dims[0]), j = int((n / f.Dims[0]) % f.Dims[1]);
    const double d2 = (i - 8.0) * (i - 8.0) + (j - 10.0) * (j - 10.0);
    v[n] = float(std::exp(-d2 / 8.0));
  }
  const glm::dvec2 c0 = Centroid(f, v);
  const int steps = 48;
  AdvectionStepOptions o;
  o.TimeStep = 2.0 * Pi / steps; // one revolution at omega = 1
  o.Method = Integrator::RK4;
  for (int s = 0; s < steps; ++s)
    Step(f, v, o);
  const glm::dvec2 c1 = Centroid(f, v);
  double dj = std::abs(c1.y - c0.y);
  dj = std::min(dj, (f.Dims[1] - 1) - dj);
  std::cout << "blob after one revolution: centroid moved by " << std::abs(c1.x - c0.x)
            << " (i) and " << dj << " (j) texels" << std::endl;
  CF_CHECK(std::abs(c1.x - c0.x) <= 1.0 && dj <= 1.0);
  return EXIT_SUCCESS;
}
}

int TestTextureAdvectionKernel(int, char*[])
{
  if (CheckZeroVelocity() != EXIT_SUCCESS || CheckExactShift() != EXIT_SUCCESS ||
    CheckPeriodicWrap() != EXIT_SUCCESS || CheckMaximumPrinciple() != EXIT_SUCCESS ||
    CheckTinySteps() != EXIT_SUCCESS || CheckBlobRevolution() != EXIT_SUCCESS ||
    CheckDepartures() != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
