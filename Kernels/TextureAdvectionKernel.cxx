// SPDX-License-Identifier: BSD-3-Clause
#include "TextureAdvectionKernel.h"

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace curviflow
{

bool CanonicalPosition(const AdvectionField& f, glm::dvec3& p)
{
  for (int a = 0; a < 3; ++a)
  {
    const int t = f.Dims[a];
    if (t <= 1)
    {
      p[a] = 0.0;
      continue;
    }
    const double last = double(t - 1);
    if (f.Periodic[a])
    {
      p[a] = std::fmod(p[a], last);
      if (p[a] < 0.0)
      {
        p[a] += last;
      }
      if (p[a] >= last) // fmod round-off
      {
        p[a] = 0.0;
      }
      continue;
    }
    // Slack for round-off of traces ending exactly on a face: float32 velocities carry a
    // relative error of ~1e-7, so 1e-4 texel covers any texture size up to 2^20 texels.
    const double slack = 1e-4;
    if (!(p[a] >= -slack && p[a] <= last + slack))
    {
      return false;
    }
    p[a] = std::min(std::max(p[a], 0.0), last);
  }
  return true;
}

namespace
{
/// Cell and weights of a canonical position along each axis.
struct Stencil
{
  int C[3];
  double W[3];
  Stencil(const AdvectionField& f, const glm::dvec3& p)
  {
    for (int a = 0; a < 3; ++a)
    {
      if (f.Dims[a] <= 1)
      {
        C[a] = 0;
        W[a] = 0.0;
        continue;
      }
      C[a] = std::min(int(std::floor(p[a])), f.Dims[a] - 2);
      W[a] = p[a] - C[a];
    }
  }
  /// Weight and texel index of corner @p corner; weight 0 for corners off a flat axis.
  double Corner(const AdvectionField& f, int corner, std::int64_t& index) const
  {
    double w = 1.0;
    int n[3];
    for (int a = 0; a < 3; ++a)
    {
      const int o = (corner >> a) & 1;
      if (f.Dims[a] <= 1 && o)
      {
        return 0.0;
      }
      w *= o ? W[a] : 1.0 - W[a];
      n[a] = C[a] + o;
    }
    index = f.Index(n[0], n[1], n[2]);
    return w;
  }
};
}

int TrilinearCorners(
  const AdvectionField& f, const glm::dvec3& p, std::int64_t index[8], double weight[8])
{
  const Stencil s(f, p);
  int n = 0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const double w = s.Corner(f, corner, index[n]);
    if (w != 0.0)
    {
      weight[n++] = w;
    }
  }
  return n;
}

double SampleScalar(const AdvectionField& f, const float* values, const glm::dvec3& p, bool& valid)
{
  const Stencil s(f, p);
  double v = 0.0;
  valid = true;
  for (int corner = 0; corner < 8; ++corner)
  {
    std::int64_t idx;
    const double w = s.Corner(f, corner, idx);
    if (w == 0.0)
    {
      continue;
    }
    if (f.Valid && !f.Valid[idx])
    {
      valid = false;
    }
    v += w * values[idx];
  }
  return v;
}

namespace
{
/**
 * Calls visit(weight, value) for each corner with non-zero weight of a padded trilinear lookup
 * at @p pIn (padding and holes give the inflow value), in a fixed order. False, without a
 * call, when the position lies beyond the padding layer (or is not a number).
 */
template <typename Visit>
bool VisitPaddedCorners(
  const AdvectionField& f, const float* values, const glm::dvec3& pIn, float inflow, Visit&& visit)
{
  // Per axis: two (index, weight) pairs; index -1 or T is the inflow padding layer.
  int idx[3][2];
  double w[3][2];
  for (int a = 0; a < 3; ++a)
  {
    const int t = f.Dims[a];
    double p = pIn[a];
    if (t <= 1)
    {
      idx[a][0] = idx[a][1] = 0;
      w[a][0] = 1.0;
      w[a][1] = 0.0;
      continue;
    }
    const double last = double(t - 1);
    if (f.Periodic[a])
    {
      p = std::fmod(p, last);
      p = p < 0.0 ? p + last : p;
      p = p >= last ? 0.0 : p;
    }
    else if (!(p > -1.0 && p < last + 1.0))
    {
      return false;
    }
    const int c = std::min(int(std::floor(p)), t - 1); // -1 .. T-1
    const double frac = p - c;
    idx[a][0] = c;
    idx[a][1] = c + 1; // 0 .. T
    w[a][0] = 1.0 - frac;
    w[a][1] = frac;
  }
  for (int corner = 0; corner < 8; ++corner)
  {
    double wt = 1.0;
    int n[3];
    bool pad = false;
    for (int a = 0; a < 3; ++a)
    {
      const int o = (corner >> a) & 1;
      wt *= w[a][o];
      n[a] = idx[a][o];
      pad = pad || n[a] < 0 || n[a] >= f.Dims[a];
    }
    if (wt == 0.0)
    {
      continue;
    }
    if (pad)
    {
      visit(wt, inflow);
      continue;
    }
    const std::int64_t id = f.Index(n[0], n[1], n[2]);
    visit(wt, (f.Valid && !f.Valid[id]) ? inflow : values[id]);
  }
  return true;
}
}

double SamplePadded(
  const AdvectionField& f, const float* values, const glm::dvec3& pIn, float inflow)
{
  double v = 0.0;
  if (!VisitPaddedCorners(f, values, pIn, inflow, [&](double wt, float value) { v += wt * value; }))
  {
    return inflow; // beyond the padding layer (or not a number)
  }
  return v;
}

void SampleRange(const AdvectionField& f, const float* values, const glm::dvec3& p, float inflow,
  float& lo, float& hi)
{
  lo = std::numeric_limits<float>::max();
  hi = -std::numeric_limits<float>::max();
  if (!VisitPaddedCorners(f, values, p, inflow,
        [&](double weight, float value)
        {
          if (weight > LimiterMinimumWeight)
          {
            lo = std::min(lo, value);
            hi = std::max(hi, value);
          }
        }))
  {
    lo = hi = inflow;
  }
}

glm::dvec3 SampleVelocityAt(const AdvectionField& f, const glm::dvec3& pIn, double t)
{
  glm::dvec3 p = pIn;
  for (int a = 0; a < 3; ++a)
  {
    const double last = double(std::max(f.Dims[a] - 1, 0));
    if (f.Dims[a] <= 1)
    {
      p[a] = 0.0;
    }
    else if (f.Periodic[a])
    {
      p[a] = std::fmod(p[a], last);
      p[a] = p[a] < 0.0 ? p[a] + last : p[a];
      p[a] = p[a] >= last ? 0.0 : p[a];
    }
    else
    {
      p[a] = std::isfinite(p[a]) ? std::min(std::max(p[a], 0.0), last) : 0.0;
    }
  }
  const Stencil s(f, p);
  const double later = f.LaterWeight(t);
  glm::dvec3 u(0.0);
  for (int corner = 0; corner < 8; ++corner)
  {
    std::int64_t idx;
    const double w = s.Corner(f, corner, idx);
    if (w == 0.0)
    {
      continue;
    }
    const float* v0 = f.Velocity + 3 * idx;
    glm::dvec3 v(v0[0], v0[1], v0[2]);
    if (later > 0.0)
    {
      const float* v1 = f.LaterVelocity + 3 * idx;
      v += later * (glm::dvec3(v1[0], v1[1], v1[2]) - v); // exactly v0 where v1 == v0
    }
    u += w * v;
  }
  for (int a = 0; a < 3; ++a)
  {
    u[a] = f.Dims[a] > 1 ? u[a] * f.Dims[a] : 0.0;
  }
  return u;
}

namespace
{
/// One integrator step of @p h back from @p p at time @p t, @p k1 the velocity there.
glm::dvec3 IntegratorStep(const AdvectionField& f, const glm::dvec3& p, double t, double h,
  const glm::dvec3& k1, Integrator integrator)
{
  const double mid = t - 0.5 * h;
  switch (integrator)
  {
    case Integrator::Euler:
      return p - h * k1;
    case Integrator::RK2:
      return p - h * SampleVelocityAt(f, p - 0.5 * h * k1, mid);
    case Integrator::RK4:
    default:
    {
      const glm::dvec3 k2 = SampleVelocityAt(f, p - 0.5 * h * k1, mid);
      const glm::dvec3 k3 = SampleVelocityAt(f, p - 0.5 * h * k2, mid);
      const glm::dvec3 k4 = SampleVelocityAt(f, p - h * k3, t - h);
      return p - h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }
}

/// A sub-step ends the trace when it covers the remaining time to this relative slack, so
/// that round-off never leaves a vanishing last sub-step (on either path).
constexpr double SubStepSlack = 1e-5;
}

int BackTrace(const AdvectionField& f, glm::dvec3& p, double dt, Integrator integrator,
  const SubStepRule& rule, bool* capped)
{
  return BackTraceFrom(f, p, f.LaterTime, dt, integrator, rule, capped);
}

int BackTraceFrom(const AdvectionField& f, glm::dvec3& p, double time, double dt,
  Integrator integrator, const SubStepRule& rule, bool* capped)
{
  const double sign = dt < 0.0 ? -1.0 : 1.0;
  double remaining = std::abs(dt);
  const int cap = std::max(rule.MaximumSubSteps, 1);
  int taken = 0;
  double t = time;
  while (taken < cap)
  {
    const glm::dvec3 k1 = SampleVelocityAt(f, p, t);
    const double travel = glm::length(k1) * remaining;
    const bool fits = !(travel > rule.MaximumTexels * (1.0 + SubStepSlack));
    const bool last = fits || taken + 1 == cap;
    if (capped)
    {
      *capped = !fits;
    }
    const double h = last ? remaining : rule.MaximumTexels / glm::length(k1);
    p = IntegratorStep(f, p, t, sign * h, k1, integrator);
    ++taken;
    if (last)
    {
      break;
    }
    remaining -= h;
    t -= sign * h;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (f.Periodic[a] && f.Dims[a] > 1)
    {
      const double last = double(f.Dims[a] - 1);
      p[a] = std::fmod(p[a], last);
      p[a] = p[a] < 0.0 ? p[a] + last : p[a];
      p[a] = p[a] >= last ? 0.0 : p[a];
    }
  }
  return taken;
}

namespace
{
glm::dvec3 TexelPosition(const AdvectionField& f, std::int64_t n)
{
  const int t0 = f.Dims[0], t1 = f.Dims[1];
  return glm::dvec3(double(n % t0), double((n / t0) % t1), double(n / (std::int64_t(t0) * t1)));
}

/// Where the back-trace of texel @p n over the step of @p o ends: given, or traced.
glm::dvec3 DeparturePoint(const AdvectionField& f, const AdvectionStepOptions& o, std::int64_t n)
{
  if (o.Departures)
  {
    return o.Departures[n];
  }
  glm::dvec3 p = TexelPosition(f, n);
  BackTraceFrom(f, p, o.EndTime, o.TimeStep, o.Method, o.SubSteps);
  return p;
}
}

void TraceDepartures(const AdvectionField& f, const AdvectionStepOptions& o, bool reverse,
  glm::dvec3* out, std::int64_t begin, std::int64_t end)
{
  AdvectionStepOptions trace = reverse ? TransportOnly(o, true) : o;
  trace.Departures = nullptr;
  for (std::int64_t n = begin; n < end; ++n)
  {
    out[n] = (f.Valid && !f.Valid[n]) ? TexelPosition(f, n) : DeparturePoint(f, trace, n);
  }
}

bool DeparturePoints::Serves(const AdvectionStepOptions& o, std::int64_t texels, bool reverse) const
{
  const auto n = static_cast<std::size_t>(texels);
  return this->TimeStep == o.TimeStep && this->Method == o.Method &&
    this->SubSteps.MaximumTexels == o.SubSteps.MaximumTexels &&
    this->SubSteps.MaximumSubSteps == o.SubSteps.MaximumSubSteps && this->Forward.size() == n &&
    (!reverse || this->Reverse.size() == n);
}

void DeparturePoints::Prepare(const AdvectionStepOptions& o, std::int64_t texels, bool reverse)
{
  this->TimeStep = o.TimeStep;
  this->Method = o.Method;
  this->SubSteps = o.SubSteps;
  this->Forward.resize(static_cast<std::size_t>(texels));
  this->Reverse.resize(reverse ? static_cast<std::size_t>(texels) : 0);
}

void DeparturePoints::Attach(AdvectionStepOptions& o) const
{
  o.Departures = this->Forward.empty() ? nullptr : this->Forward.data();
  o.ReverseDepartures = this->Reverse.empty() ? nullptr : this->Reverse.data();
}

void AdvectScalarStep(const AdvectionField& f, const float* in, float* out,
  const AdvectionStepOptions& o, std::int64_t begin, std::int64_t end)
{
  const float keep = 1.0f - o.Attenuation;
  for (std::int64_t n = begin; n < end; ++n)
  {
    if (f.Valid && !f.Valid[n])
    {
      out[n] = o.InflowValue; // holes hold the inflow value
      continue;
    }
    const glm::dvec3 p = DeparturePoint(f, o, n);
    float v = static_cast<float>(SamplePadded(f, in, p, o.InflowValue));
    v *= keep;
    if (o.Injection)
    {
      v = std::max(v, o.Injection[n]);
    }
    if (o.Blend)
    {
      v = (1.0f - o.BlendWeight) * v + o.BlendWeight * o.Blend[n];
    }
    out[n] = v;
  }
}

double TexelSpeedQuantile(const AdvectionField& f, const std::uint8_t* excluded, double quantile)
{
  std::vector<double> speeds;
  speeds.reserve(static_cast<std::size_t>(f.NumberOfTexels()));
  for (std::int64_t n = 0; n < f.NumberOfTexels(); ++n)
  {
    if ((f.Valid && !f.Valid[n]) || (excluded && excluded[n]))
    {
      continue;
    }
    double s2 = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      const double u = f.Dims[a] > 1 ? double(f.Velocity[3 * n + a]) * f.Dims[a] : 0.0;
      s2 += u * u;
    }
    speeds.push_back(std::sqrt(s2));
  }
  if (speeds.empty())
  {
    return 0.0;
  }
  const double q = std::min(std::max(quantile, 0.0), 1.0);
  const auto k = static_cast<std::size_t>(q * double(speeds.size() - 1) + 0.5);
  std::nth_element(speeds.begin(), speeds.begin() + k, speeds.end());
  return speeds[k];
}

AdvectionStepOptions TransportOnly(const AdvectionStepOptions& options, bool reverse)
{
  AdvectionStepOptions o;
  o.Scheme = AdvectionScheme::SemiLagrangian;
  o.TimeStep = reverse ? -options.TimeStep : options.TimeStep;
  // The reverse predictor traces forward from the step's start.
  o.EndTime = reverse ? options.EndTime - options.TimeStep : options.EndTime;
  o.Method = options.Method;
  o.InflowValue = options.InflowValue;
  o.SubSteps = options.SubSteps;
  o.Departures = reverse ? options.ReverseDepartures : options.Departures;
  return o;
}

void MacCormackCorrectionStep(const AdvectionField& f, const float* in, const float* hat,
  const float* tilde, float* out, const AdvectionStepOptions& o, std::int64_t begin,
  std::int64_t end)
{
  const float keep = 1.0f - o.Attenuation;
  for (std::int64_t n = begin; n < end; ++n)
  {
    if (f.Valid && !f.Valid[n])
    {
      out[n] = o.InflowValue;
      continue;
    }
    const glm::dvec3 p = DeparturePoint(f, o, n);
    float lo, hi;
    SampleRange(f, in, p, o.InflowValue, lo, hi);
    float v = hat[n] + 0.5f * (in[n] - tilde[n]);
    v = std::min(std::max(v, lo), hi) * keep;
    if (o.Injection)
    {
      v = std::max(v, o.Injection[n]);
    }
    if (o.Blend)
    {
      v = (1.0f - o.BlendWeight) * v + o.BlendWeight * o.Blend[n];
    }
    out[n] = v;
  }
}

void AdvectCoordinateStep(const AdvectionField& f, const float* in, float* out, double dt,
  Integrator method, std::int64_t begin, std::int64_t end, const SubStepRule& rule, double endTime)
{
  for (std::int64_t n = begin; n < end; ++n)
  {
    glm::dvec3 p = TexelPosition(f, n);
    bool ok = !f.Valid || f.Valid[n];
    if (ok)
    {
      BackTraceFrom(f, p, endTime, dt, method, rule);
      ok = CanonicalPosition(f, p);
    }
    glm::dvec3 c(0.0);
    if (ok)
    {
      const Stencil s(f, p);
      glm::dvec3 ref(0.0);
      bool first = true;
      for (int corner = 0; corner < 8 && ok; ++corner)
      {
        std::int64_t idx;
        const double w = s.Corner(f, corner, idx);
        if (w == 0.0)
        {
          continue;
        }
        glm::dvec3 q(in[3 * idx], in[3 * idx + 1], in[3 * idx + 2]);
        if (q.x < 0.0 || (f.Valid && !f.Valid[idx]))
        {
          ok = false; // a corner already came from outside
          break;
        }
        if (first)
        {
          ref = q;
          first = false;
        }
        // Unwrap across periodic seams relative to the first corner.
        for (int a = 0; a < 3; ++a)
        {
          const double period = double(f.Dims[a] - 1);
          if (f.Periodic[a] && period > 0.0)
          {
            q[a] += period * std::round((ref[a] - q[a]) / period);
          }
        }
        c += w * q;
      }
      ok = ok && CanonicalPosition(f, c);
    }
    for (int a = 0; a < 3; ++a)
    {
      out[3 * n + a] = ok ? static_cast<float>(c[a]) : -1.0f;
    }
  }
}

SubStepStatistics MeasureSubSteps(
  const AdvectionField& f, double dt, Integrator integrator, const SubStepRule& rule)
{
  return MeasureSubSteps(f, dt, integrator, rule, 0, f.NumberOfTexels());
}

SubStepStatistics Combine(const SubStepStatistics& a, const SubStepStatistics& b)
{
  SubStepStatistics s;
  s.Texels = a.Texels + b.Texels;
  s.Mean =
    s.Texels > 0 ? (a.Mean * double(a.Texels) + b.Mean * double(b.Texels)) / double(s.Texels) : 0.0;
  s.Maximum = std::max(a.Maximum, b.Maximum);
  s.Capped = a.Capped + b.Capped;
  for (int bin = 0; bin < 6; ++bin)
  {
    s.Histogram[bin] = a.Histogram[bin] + b.Histogram[bin];
  }
  return s;
}

SubStepStatistics MeasureSubSteps(const AdvectionField& f, double dt, Integrator integrator,
  const SubStepRule& rule, std::int64_t begin, std::int64_t end)
{
  SubStepStatistics s;
  double total = 0.0;
  for (std::int64_t n = begin; n < end; ++n)
  {
    if (f.Valid && !f.Valid[n])
    {
      continue;
    }
    glm::dvec3 p = TexelPosition(f, n);
    bool capped = false;
    const int k = BackTrace(f, p, dt, integrator, rule, &capped);
    ++s.Texels;
    total += k;
    s.Maximum = std::max(s.Maximum, k);
    s.Capped += capped ? 1 : 0;
    const int bin = k <= 1 ? 0 : k <= 2 ? 1 : k <= 4 ? 2 : k <= 8 ? 3 : k <= 16 ? 4 : 5;
    ++s.Histogram[bin];
  }
  s.Mean = s.Texels > 0 ? total / double(s.Texels) : 0.0;
  return s;
}

float QuantiseHalf(float v)
{
  return glm::unpackHalf1x16(glm::packHalf1x16(v));
}

float HashUniform(std::uint64_t index, std::uint64_t seed)
{
  // splitmix64 of (index, seed): reproducible, independent of thread count and platform.
  std::uint64_t z = index * 0x9E3779B97F4A7C15ull + (seed + 1) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<float>((z >> 40) * (1.0 / 16777216.0));
}

} // namespace curviflow
