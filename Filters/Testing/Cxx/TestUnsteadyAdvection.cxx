// SPDX-License-Identifier: BSD-3-Clause
// Unsteady texture advection: the kernel's time interpolation (exact for a field linear in time,
// at every stage and sub-step; exactly the steady step for equal fields) and
// vtkUnsteadyTextureAdvection through a time series delivered by UPDATE_TIME_STEP (analytic
// pathlines of a time-linear flow, the steady series equal to vtkTextureAdvection, continuation
// equal to one run, at most two fields held, each stored step read once, bad input).
#include "CSpaceTestUtilities.h"
#include "CurviFlowTestMacros.h"
#include "TextureAdvectionKernel.h"
#include "vtkTextureAdvection.h"
#include "vtkUnsteadyTextureAdvection.h"

#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkImageAlgorithm.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

using namespace curviflow;

namespace
{
/// Texel-space velocity of a series as a function of the texel position and the time.
using VelocityFunction = std::function<glm::dvec3(const glm::dvec3&, double)>;

/// A C-Space image series: TIME_STEPS, and the step at UPDATE_TIME_STEP ("CSpaceVelocity").
class SeriesSource : public vtkImageAlgorithm
{
public:
  static SeriesSource* New();
  vtkTypeMacro(SeriesSource, vtkImageAlgorithm);
  std::vector<double> Times;
  int Dims[3] = { 24, 20, 6 };
  VelocityFunction Velocity;
  double DeliveryOffset = 0.0; ///< a faulty reader: delivers another time than requested
  int Executions = 0;

protected:
  SeriesSource() { this->SetNumberOfInputPorts(0); }
  int RequestInformation(
    vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    vtkInformation* info = out->GetInformationObject(0);
    const int extent[6] = { 0, this->Dims[0] - 1, 0, this->Dims[1] - 1, 0, this->Dims[2] - 1 };
    info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), this->Times.data(),
      static_cast<int>(this->Times.size()));
    const double range[2] = { this->Times.front(), this->Times.back() };
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
    return 1;
  }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    vtkInformation* info = out->GetInformationObject(0);
    const double t = info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    vtkImageData* image = vtkImageData::GetData(out, 0);
    image->SetDimensions(this->Dims);
    vtkNew<vtkFloatArray> u;
    u->SetName("CSpaceVelocity");
    u->SetNumberOfComponents(3);
    u->SetNumberOfTuples(image->GetNumberOfPoints());
    for (vtkIdType n = 0; n < image->GetNumberOfPoints(); ++n)
    {
      const glm::dvec3 p(n % this->Dims[0], (n / this->Dims[0]) % this->Dims[1],
        n / (this->Dims[0] * this->Dims[1]));
      const glm::dvec3 v = this->Velocity(p, t);
      for (int a = 0; a < 3; ++a)
        u->SetComponent(n, a, v[a] / this->Dims[a]);
    }
    image->GetPointData()->SetVectors(u);
    image->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t + this->DeliveryOffset);
    ++this->Executions;
    return 1;
  }
};
vtkStandardNewMacro(SeriesSource);

std::vector<double> Series(int n, double dt)
{
  std::vector<double> t(n);
  for (int k = 0; k < n; ++k)
    t[k] = k * dt;
  return t;
}

/// A smooth initial texture on @p dims texels.
vtkSmartPointer<vtkImageData> InitialTexture(const int dims[3])
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(dims);
  vtkNew<vtkFloatArray> v;
  v->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType n = 0; n < image->GetNumberOfPoints(); ++n)
  {
    const double i = double(n % dims[0]), j = double((n / dims[0]) % dims[1]);
    v->SetValue(n, float(0.5 + 0.25 * std::sin(0.4 * i) * std::cos(0.3 * j)));
  }
  image->GetPointData()->SetScalars(v);
  return image;
}

// ---- the kernel -------------------------------------------------------------------------

int CheckLinearInTime()
{
  // u(t) = a + (b - a) t / 2 over [0, 2], uniform: the exact back-trace from t = 2 over 2 moves
  // by the integral a + b, whatever the integrator's stages and sub-steps (RK4 is exact there).
  AdvectionField f;
  f.Dims[0] = 40;
  f.Dims[1] = 30;
  f.Dims[2] = 5;
  const glm::dvec3 a(1.5, -0.5, 0.25), b(-2.5, 1.0, 0.0);
  std::vector<float> v0(3 * f.NumberOfTexels()), v1(v0.size());
  for (std::int64_t n = 0; n < f.NumberOfTexels(); ++n)
    for (int c = 0; c < 3; ++c)
    {
      v0[3 * n + c] = float(a[c] / f.Dims[c]);
      v1[3 * n + c] = float(b[c] / f.Dims[c]);
    }
  f.Velocity = v0.data();
  f.LaterVelocity = v1.data();
  f.EarlierTime = 0.0;
  f.LaterTime = 2.0;
  CF_CHECK(f.IsUnsteady() && f.LaterWeight(1.0) == 0.5 && f.LaterWeight(5.0) == 1.0);
  const glm::dvec3 start(20.0, 15.0, 2.0);
  const glm::dvec3 exact = start - (a + b);
  SubStepRule fine;
  fine.MaximumSubSteps = 16;
  fine.MaximumTexels = 0.3;
  for (const SubStepRule& rule : { SubStepRule(), fine })
  {
    glm::dvec3 p = start;
    const int taken = BackTraceFrom(f, p, 2.0, 2.0, Integrator::RK4, rule);
    CF_CHECK_MSG(glm::length(p - exact) < 1e-5,
      "RK4, " << taken << " sub-steps: error " << glm::length(p - exact));
  }
  // Euler samples only the step's end (t = 2): off by |b - a| / 2 x 2 = |b - a|.
  glm::dvec3 p = start;
  BackTraceFrom(f, p, 2.0, 2.0, Integrator::Euler);
  CF_CHECK_MSG(std::abs(glm::length(p - exact) - glm::length(b - a)) < 1e-5,
    "Euler error " << glm::length(p - exact));
  // The reverse predictor of MacCormack traces forward from the step's start.
  AdvectionStepOptions o;
  o.TimeStep = 0.5;
  o.EndTime = 3.0;
  CF_CHECK(TransportOnly(o, true).EndTime == 2.5 && TransportOnly(o, false).EndTime == 3.0);
  return EXIT_SUCCESS;
}

int CheckEqualFieldsAreSteady()
{
  // Two equal fields give the steady step bit for bit (a non-uniform, swirling field).
  AdvectionField f;
  f.Dims[0] = 32;
  f.Dims[1] = 28;
  f.Dims[2] = 4;
  std::vector<float> v(3 * f.NumberOfTexels()), in(f.NumberOfTexels());
  for (std::int64_t n = 0; n < f.NumberOfTexels(); ++n)
  {
    const double i = double(n % 32) - 15.5, j = double((n / 32) % 28) - 13.5;
    v[3 * n] = float(-0.1 * j / 32);
    v[3 * n + 1] = float(0.1 * i / 28);
    v[3 * n + 2] = 0.0f;
    in[n] = float(std::sin(0.3 * i) * std::cos(0.2 * j));
  }
  f.Velocity = v.data();
  std::vector<float> steady(in.size()), unsteady(in.size());
  AdvectionStepOptions o;
  o.TimeStep = 1.7;
  o.SubSteps.MaximumSubSteps = 8;
  AdvectScalarStep(f, in.data(), steady.data(), o, 0, f.NumberOfTexels());
  std::vector<float> copy = v;
  f.LaterVelocity = copy.data();
  f.EarlierTime = 0.0;
  f.LaterTime = 4.0;
  o.EndTime = 2.9;
  AdvectScalarStep(f, in.data(), unsteady.data(), o, 0, f.NumberOfTexels());
  CF_CHECK(steady == unsteady);
  return EXIT_SUCCESS;
}

// ---- the filter -------------------------------------------------------------------------

/// The filter on a source, the initial texture set.
struct Setup
{
  vtkNew<SeriesSource> Source;
  vtkNew<vtkUnsteadyTextureAdvection> Advection;
  vtkSmartPointer<vtkImageData> Initial;
  Setup(const std::vector<double>& times, VelocityFunction velocity,
    glm::ivec3 dims = glm::ivec3(24, 20, 6))
  {
    std::copy(&dims[0], &dims[0] + 3, this->Source->Dims);
    this->Source->Times = times;
    this->Source->Velocity = std::move(velocity);
    this->Initial = InitialTexture(this->Source->Dims);
    this->Advection->SetInputConnection(this->Source->GetOutputPort());
    this->Advection->SetInitialTextureData(this->Initial);
  }
  const float* Texture()
  {
    return vtkFloatArray::SafeDownCast(this->Advection->GetOutput()->GetPointData()->GetScalars())
      ->GetPointer(0);
  }
};

int CheckAnalyticPathlines()
{
  // u(t) = (0.8 + 0.4 t, -0.3 t, 0) texels per time, stored at t = 0, 1, ..., 5: linear in time,
  // so the stored steps' interpolation is exact and every texel's origin is analytic. (The
  // coordinates' outside marker spreads from the inflow faces by the travel and a texel a step,
  // so the check keeps to texels further than that from them.)
  Setup s(
    Series(6, 1.0),
    [](const glm::dvec3&, double t) { return glm::dvec3(0.8 + 0.4 * t, -0.3 * t, 0.0); },
    glm::ivec3(40, 30, 4));
  s.Advection->SetMode(vtkUnsteadyTextureAdvection::COORDINATES);
  s.Advection->SetTimeStep(0.5);
  s.Advection->Update();
  vtkUnsteadyTextureAdvection* adv = s.Advection;
  CF_CHECK_MSG(adv->GetLastTime() == 5.0 && adv->GetLastStoredStepsRead() == 6 &&
      adv->GetLastResidentFields() <= 2 && s.Source->Executions == 6,
    "time " << adv->GetLastTime() << ", read " << adv->GetLastStoredStepsRead() << ", resident "
            << adv->GetLastResidentFields() << ", executions " << s.Source->Executions);
  CF_CHECK_MSG(adv->GetLastTotalSteps() == 10, adv->GetLastTotalSteps());
  const glm::dvec3 travel(0.8 * 5 + 0.2 * 25, -0.15 * 25, 0.0); // the integral over [0, 5]
  vtkDataArray* c = adv->GetOutput()->GetPointData()->GetArray("TextureCoordinates");
  CF_CHECK(c != nullptr);
  const int* d = s.Source->Dims;
  double worst = 0.0;
  int checked = 0;
  for (vtkIdType n = 0; n < c->GetNumberOfTuples(); ++n)
  {
    const glm::dvec3 p(n % d[0], (n / d[0]) % d[1], n / (d[0] * d[1]));
    const glm::dvec3 origin = p - travel;
    if (p.x < 21.0 || p.y > d[1] - 16.0)
      continue;
    const double* q = c->GetTuple3(n);
    const double e = glm::length(glm::dvec3(q[0], q[1], q[2]) - origin);
    worst = std::max(worst, e);
    ++checked;
  }
  CF_CHECK_MSG(checked > 100 && worst < 1e-4, checked << " texels, worst " << worst << " texels");
  vtkInformation* info = adv->GetOutput()->GetInformation();
  CF_CHECK(info->Get(vtkDataObject::DATA_TIME_STEP()) == 5.0);
  return EXIT_SUCCESS;
}

int CheckSteadySeries()
{
  // All stored steps equal: the steady advection's texture, step for step.
  auto swirl = [](const glm::dvec3& p, double)
  { return glm::dvec3(-0.05 * (p.y - 9.5), 0.05 * (p.x - 11.5), 0.0); };
  Setup s(Series(4, 2.0), swirl);
  s.Advection->SetTimeStep(0.5);
  s.Advection->Update();
  CF_CHECK(s.Advection->GetLastTotalSteps() == 12);
  s.Source->Update();
  vtkNew<vtkImageData> still;
  still->ShallowCopy(s.Source->GetOutput());
  vtkNew<vtkTextureAdvection> steady;
  steady->SetInputData(still);
  steady->SetInitialTextureData(s.Initial);
  steady->SetInitialTexture(vtkTextureAdvection::INPUT_TEXTURE);
  steady->SetTimeStep(0.5);
  steady->SetNumberOfSteps(12);
  steady->Update();
  const float* a = s.Texture();
  const float* b =
    vtkFloatArray::SafeDownCast(steady->GetOutput()->GetPointData()->GetScalars())->GetPointer(0);
  double worst = 0.0;
  for (vtkIdType n = 0; n < still->GetNumberOfPoints(); ++n)
    worst = std::max(worst, double(std::abs(a[n] - b[n])));
  CF_CHECK_MSG(worst < 1e-6, "unsteady vs steady: " << worst);
  return EXIT_SUCCESS;
}

int CheckContinuation()
{
  // Two updates, to t = 2.5 then t = 6, give the texture of one run to t = 6; a jump back
  // restarts from the start.
  auto flow = [](const glm::dvec3& p, double t)
  { return glm::dvec3(0.5 + 0.1 * std::sin(t), 0.02 * (p.x - 10.0), 0.0); };
  Setup once(Series(7, 1.0), flow);
  once.Advection->SetScheme(vtkUnsteadyTextureAdvection::MACCORMACK);
  once.Advection->SetContinuousInjection(true);
  once.Advection->SetAttenuation(0.05);
  once.Advection->Update();
  Setup twice(Series(7, 1.0), flow);
  vtkUnsteadyTextureAdvection* adv = twice.Advection;
  adv->SetScheme(vtkUnsteadyTextureAdvection::MACCORMACK);
  adv->SetContinuousInjection(true);
  adv->SetAttenuation(0.05);
  adv->UseSeriesTimeRangeOff();
  adv->SetStartTime(0.0);
  adv->SetEndTime(2.5);
  adv->Update();
  const int first = adv->GetLastStepsTaken();
  CF_CHECK(adv->GetLastTime() == 2.5 && !adv->GetLastContinued());
  adv->SetEndTime(6.0);
  adv->Update();
  CF_CHECK_MSG(
    adv->GetLastContinued() && adv->GetLastTotalSteps() == first + adv->GetLastStepsTaken(),
    "continued " << adv->GetLastContinued() << ", steps " << first << " + "
                 << adv->GetLastStepsTaken());
  CF_CHECK_MSG(adv->GetLastStoredStepsRead() <= 5, adv->GetLastStoredStepsRead());
  // Steps are split per stored interval, so the split at 2.5 changes the steps in [2, 3]: the
  // same time step elsewhere; the textures agree to the scheme's truncation there.
  const float* a = once.Texture();
  const float* b = twice.Texture();
  double worst = 0.0;
  for (vtkIdType n = 0; n < twice.Initial->GetNumberOfPoints(); ++n)
    worst = std::max(worst, double(std::abs(a[n] - b[n])));
  CF_CHECK_MSG(worst < 0.05, "continued vs one run: " << worst);
  adv->SetEndTime(1.0);
  adv->Update();
  CF_CHECK(!adv->GetLastContinued() && adv->GetLastTime() == 1.0);
  // Continuing exactly on stored times gives one run's texture bit for bit.
  adv->SetEndTime(3.0);
  adv->Update();
  adv->SetEndTime(6.0);
  adv->Update();
  b = twice.Texture();
  for (vtkIdType n = 0; n < twice.Initial->GetNumberOfPoints(); ++n)
    CF_CHECK_MSG(a[n] == b[n], "texel " << n << ": " << a[n] << " vs " << b[n]);
  return EXIT_SUCCESS;
}

int CheckStreakline()
{
  // Continuous injection from a disc of dye (diameter D) in a uniform flow of constant speed
  // turning at omega: the streak is the disc swept along the analytic streakline
  // x(tau) = x_s + integral_tau^T u, whose mean over tau is x_s + (1/T) integral_0^T t u(t).
  // The dye's centroid lies there, with the disc's two half ends at x_s and x(0).
  const double speed = 1.2, omega = 0.1, end = 10.0, radius = 1.5;
  auto u = [=](double t)
  { return speed * glm::dvec3(std::cos(omega * t), std::sin(omega * t), 0.0); };
  Setup s(
    Series(11, 1.0), [=](const glm::dvec3&, double t) { return u(t); }, glm::ivec3(48, 40, 3));
  const glm::dvec3 source(10.0, 12.0, 1.0);
  vtkDataArray* disc = s.Initial->GetPointData()->GetScalars();
  const int* d = s.Source->Dims;
  for (vtkIdType n = 0; n < disc->GetNumberOfTuples(); ++n)
  {
    const glm::dvec3 p(n % d[0], (n / d[0]) % d[1], 1.0);
    disc->SetComponent(n, 0, glm::length(p - source) <= radius ? 1.0 : 0.0);
  }
  s.Initial->Modified();
  s.Advection->SetContinuousInjection(true);
  s.Advection->SetScheme(vtkUnsteadyTextureAdvection::MACCORMACK);
  s.Advection->SetTimeStep(0.25);
  s.Advection->Update();
  glm::dvec3 mean(0.0), start = source;
  const int samples = 10000;
  for (int k = 0; k < samples; ++k)
  {
    // x(tau) for tau at the midpoints, the inner integral by the midpoint rule too.
    const double tau = end * (k + 0.5) / samples;
    glm::dvec3 x = source;
    const int inner = 200;
    for (int j = 0; j < inner; ++j)
      x += u(tau + (end - tau) * (j + 0.5) / inner) * (end - tau) / double(inner);
    mean += x / double(samples);
    if (k == 0)
      start = x;
  }
  const double diameter = 2.0 * radius, length = speed * end,
               half = 3.14159265 * radius * radius / 2.0;
  const glm::dvec3 exact =
    (diameter * length * mean + half * (source + start)) / (diameter * length + 2.0 * half);
  const float* v = s.Texture();
  glm::dvec3 centroid(0.0);
  double mass = 0.0;
  for (vtkIdType n = 0; n < disc->GetNumberOfTuples(); ++n)
  {
    if (n / (d[0] * d[1]) != 1)
      continue; // (the middle plane)
    const glm::dvec3 p(n % d[0], (n / d[0]) % d[1], 1.0);
    centroid += double(v[n]) * p;
    mass += v[n];
  }
  centroid /= mass;
  const double error = glm::length(centroid - exact);
  std::cout << "streakline from continuous injection: centroid " << error
            << " texels from the analytic one (" << mass << " texels of dye)\n";
  CF_CHECK_MSG(error <= 1.0, "centroid off by " << error << " texels");
  return EXIT_SUCCESS;
}

int CheckLongSeries()
{
  // 200 stored steps: each read once, at most two fields held whatever the length.
  Setup s(Series(200, 0.5),
    [](const glm::dvec3&, double t) { return glm::dvec3(0.3 * std::sin(t), 0.2, 0.0); });
  s.Advection->SetTimeStep(0.5);
  s.Advection->Update();
  CF_CHECK_MSG(s.Advection->GetLastStoredStepsRead() == 200 &&
      s.Advection->GetLastResidentFields() <= 2 && s.Source->Executions == 200 &&
      s.Advection->GetLastTotalSteps() == 199,
    s.Advection->GetLastStoredStepsRead() << " read, " << s.Advection->GetLastResidentFields()
                                          << " held, " << s.Source->Executions << " executions");
  return EXIT_SUCCESS;
}

/// The update fails with an error that contains @p words.
int ExpectError(vtkAlgorithm* algorithm, const std::string& words)
{
  cftest::ErrorCatcher errors(algorithm);
  const int ok = algorithm->GetExecutive()->Update();
  CF_CHECK_MSG(!ok && errors.HasError() && errors.Message().find(words) != std::string::npos,
    "expected an error with '" << words << "', got: " << errors.Message());
  return EXIT_SUCCESS;
}

int CheckBadInput()
{
  auto uniform = [](const glm::dvec3&, double) { return glm::dvec3(0.5, 0.0, 0.0); };
  {
    Setup s({ 0.0, 1.0, 1.0, 2.0 }, uniform);
    CF_CHECK(ExpectError(s.Advection, "do not increase") == EXIT_SUCCESS);
  }
  {
    Setup s({ 3.0 }, uniform);
    CF_CHECK(ExpectError(s.Advection, "needs two or more") == EXIT_SUCCESS);
  }
  {
    Setup s(Series(3, 1.0), uniform);
    const int other[3] = { 5, 5, 5 };
    s.Advection->SetInitialTextureData(InitialTexture(other));
    CF_CHECK(ExpectError(s.Advection, "initial texture") == EXIT_SUCCESS);
  }
  {
    Setup s(Series(3, 1.0), uniform);
    s.Source->DeliveryOffset = 0.25;
    CF_CHECK(ExpectError(s.Advection, "UPDATE_TIME_STEP") == EXIT_SUCCESS);
  }
  {
    Setup s(Series(3, 1.0), uniform);
    s.Advection->UseSeriesTimeRangeOff();
    s.Advection->SetStartTime(0.5);
    s.Advection->SetEndTime(7.0);
    CF_CHECK(ExpectError(s.Advection, "inside the series") == EXIT_SUCCESS);
    // The same filter works once the request is good.
    s.Advection->SetEndTime(1.5);
    CF_CHECK(s.Advection->GetExecutive()->Update() && s.Advection->GetLastTime() == 1.5);
  }
  return EXIT_SUCCESS;
}
} // namespace

int TestUnsteadyAdvection(int, char*[])
{
  if (CheckLinearInTime() || CheckEqualFieldsAreSteady() || CheckAnalyticPathlines() ||
    CheckSteadySeries() || CheckContinuation() || CheckBadInput() || CheckStreakline() ||
    CheckLongSeries())
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
