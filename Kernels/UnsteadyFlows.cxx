// SPDX-License-Identifier: BSD-3-Clause
#include "UnsteadyFlows.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>

namespace curviflow
{

namespace
{
constexpr double Pi = 3.14159265358979323846;
/// DoubleGyre's extent along z.
constexpr double GyreDepth = 0.2;

/// The C-infinity step: 0 for s <= 0, 1 for s >= 1, e^(-1/s) / (e^(-1/s) + e^(-1/(1-s))).
double SmoothStep(double s)
{
  if (s <= 0.0)
  {
    return 0.0;
  }
  if (s >= 1.0)
  {
    return 1.0;
  }
  const double a = std::exp(-1.0 / s), b = std::exp(-1.0 / (1.0 - s));
  return a / (a + b);
}

glm::dvec3 DoubleGyreVelocity(const UnsteadyParameters& p, const glm::dvec3& x, double t)
{
  const double s = p.Epsilon * std::sin(p.Omega * t);
  const double f = s * x.x * x.x + (1.0 - 2.0 * s) * x.x;
  const double fx = 2.0 * s * x.x + (1.0 - 2.0 * s);
  return glm::dvec3(-Pi * p.Amplitude * std::sin(Pi * f) * std::cos(Pi * x.y),
    Pi * p.Amplitude * std::cos(Pi * f) * std::sin(Pi * x.y) * fx, 0.0);
}

/// The Lamb-Oseen kernel K(d) of the header (2D, per unit circulation).
glm::dvec2 LambOseen(const glm::dvec2& d, double rc)
{
  const double r2 = glm::dot(d, d), rc2 = rc * rc, q = r2 / rc2;
  // (1 - exp(-r^2 / r_c^2)) / r^2, by its series on the core.
  const double f = q < 1e-8 ? (1.0 - 0.5 * q) / rc2 : -std::expm1(-q) / r2;
  return f / (2.0 * Pi) * glm::dvec2(-d.y, d.x);
}

glm::dvec3 VortexStreetVelocity(const UnsteadyParameters& p, const glm::dvec3& x, double t)
{
  const double a = VortexStreetCylinderRadius, outer = VortexStreetOuterRadius;
  const double r2 = x.x * x.x + x.y * x.y, r = std::sqrt(r2);
  if (!(r >= a))
  {
    return glm::dvec3(0.0); // inside the body
  }
  const double a2 = a * a, r4 = r2 * r2;
  glm::dvec2 v(p.FreeStream * (1.0 - a2 * (x.x * x.x - x.y * x.y) / r4),
    -p.FreeStream * 2.0 * a2 * x.x * x.y / r4);
  const double g = SmoothStep((r - a) / a) * SmoothStep(outer - r);
  if (g == 0.0)
  {
    return glm::dvec3(v, 0.0);
  }
  const double born = 2.0 * a, gone = outer - 1.0, half = 0.5 * p.SheddingPeriod;
  const double grow = p.ConvectionSpeed * half, life = (gone - born) / p.ConvectionSpeed;
  glm::dvec2 street(0.0);
  const long long first = static_cast<long long>(std::floor((t - life) / half));
  const long long last = static_cast<long long>(std::ceil(t / half));
  for (long long n = first; n <= last; ++n)
  {
    const double xn = born + p.ConvectionSpeed * (t - double(n) * half);
    const double e = SmoothStep((xn - born) / grow) * SmoothStep(0.5 * (gone - xn));
    if (e == 0.0)
    {
      continue;
    }
    const bool upper = (n % 2 + 2) % 2 == 0;
    const glm::dvec2 centre(xn, upper ? p.VortexRowOffset : -p.VortexRowOffset);
    const double gamma = (upper ? -1.0 : 1.0) * p.VortexCirculation * e;
    street += gamma * LambOseen(glm::dvec2(x.x, x.y) - centre, p.VortexCoreRadius);
  }
  return glm::dvec3(v + g * street, 0.0);
}

bool Finite(std::initializer_list<double> values)
{
  for (const double v : values)
  {
    if (!std::isfinite(v))
    {
      return false;
    }
  }
  return true;
}

/// The maps of a case, derived once for all nodes.
class Layout
{
public:
  explicit Layout(const UnsteadyParameters& p)
    : P(p)
    , GyreX(2.0, p.Dims[0] - 1, p.Case == UnsteadyCase::DoubleGyre ? p.Grading : 1.0)
    , GyreY(1.0, p.Dims[1] - 1, p.Case == UnsteadyCase::DoubleGyre ? p.Grading : 1.0)
    , Radial(VortexStreetOuterRadius - VortexStreetCylinderRadius, p.Dims[0] - 1, p.Grading)
    , Dtheta(2.0 * Pi / std::max(p.Dims[1] - 1, 1))
    , Dz((p.Case == UnsteadyCase::DoubleGyre ? GyreDepth : 1.0) / std::max(p.Dims[2] - 1, 1))
  {
  }

  glm::dvec3 Point(const glm::dvec3& xi, double t) const
  {
    if (this->P.Case == UnsteadyCase::DoubleGyre)
    {
      return glm::dvec3(this->GyreX.At(xi.x), this->GyreY.At(xi.y), this->Dz * xi.z);
    }
    const double r = this->Radius(xi.x), th = this->Angle(xi.y, t);
    return glm::dvec3(r * std::cos(th), r * std::sin(th), this->Dz * xi.z);
  }

  glm::dmat3 Jacobian(const glm::dvec3& xi, double t) const
  {
    glm::dmat3 m(0.0);
    m[2][2] = this->Dz;
    if (this->P.Case == UnsteadyCase::DoubleGyre)
    {
      m[0][0] = this->GyreX.Derivative(xi.x);
      m[1][1] = this->GyreY.Derivative(xi.y);
      return m;
    }
    const double th = this->Angle(xi.y, t), c = std::cos(th), s = std::sin(th);
    const double dr = this->RadiusDerivative(xi.x), r = this->Radius(xi.x);
    m[0] = glm::dvec3(dr * c, dr * s, 0.0);
    m[1] = glm::dvec3(-r * this->Dtheta * s, r * this->Dtheta * c, 0.0);
    return m;
  }

  glm::dvec3 GridVelocity(const glm::dvec3& xi, double t) const
  {
    if (this->P.Case != UnsteadyCase::RotatingGrid)
    {
      return glm::dvec3(0.0);
    }
    const glm::dvec3 x = this->Point(xi, t);
    return this->P.Omega * glm::dvec3(-x.y, x.x, 0.0);
  }

private:
  double Radius(double i) const
  {
    if (this->P.Case == UnsteadyCase::RotatingGrid)
    {
      return RotatingGridRadii[0] +
        (RotatingGridRadii[1] - RotatingGridRadii[0]) * i / std::max(this->P.Dims[0] - 1, 1);
    }
    return VortexStreetCylinderRadius + this->Radial.At(i);
  }
  double RadiusDerivative(double i) const
  {
    if (this->P.Case == UnsteadyCase::RotatingGrid)
    {
      return (RotatingGridRadii[1] - RotatingGridRadii[0]) / std::max(this->P.Dims[0] - 1, 1);
    }
    return this->Radial.Derivative(i);
  }
  double Angle(double j, double t) const
  {
    return this->Dtheta * j +
      (this->P.Case == UnsteadyCase::RotatingGrid ? this->P.Omega * t : 0.0);
  }

  UnsteadyParameters P;
  TwoSidedStretching GyreX;
  TwoSidedStretching GyreY;
  GeometricAxis Radial;
  double Dtheta;
  double Dz;
};

void Put(std::vector<double>& a, std::size_t n, const glm::dvec3& v)
{
  a[3 * n] = v.x;
  a[3 * n + 1] = v.y;
  a[3 * n + 2] = v.z;
}
} // namespace

TwoSidedStretching::TwoSidedStretching(double length, int cells, double grading)
  : Length(length)
  , Cells(std::max(cells, 1))
{
  if (!(grading > 1.0) || !std::isfinite(grading) || this->Cells < 3)
  {
    return;
  }
  // Largest (middle) over smallest (first) cell for a trial beta: increasing in beta.
  const int mid = (this->Cells - 1) / 2;
  auto ratio = [&](double beta)
  {
    this->BetaValue = beta;
    return (this->At(mid + 1) - this->At(mid)) / (this->At(1) - this->At(0));
  };
  double lo = 0.0, hi = 1.0;
  while (ratio(hi) < grading && hi < 600.0)
  {
    lo = hi;
    hi *= 2.0;
  }
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it)
  {
    const double m = 0.5 * (lo + hi);
    (ratio(m) < grading ? lo : hi) = m;
  }
  this->BetaValue = 0.5 * (lo + hi);
}

double TwoSidedStretching::At(double m) const
{
  const double s = m / this->Cells;
  if (this->BetaValue == 0.0)
  {
    return this->Length * s;
  }
  const double b = this->BetaValue;
  return 0.5 * this->Length * (1.0 + std::tanh(b * (s - 0.5)) / std::tanh(0.5 * b));
}

double TwoSidedStretching::Derivative(double m) const
{
  if (this->BetaValue == 0.0)
  {
    return this->Length / this->Cells;
  }
  const double b = this->BetaValue, c = std::cosh(b * (m / this->Cells - 0.5));
  return 0.5 * this->Length * b / (this->Cells * std::tanh(0.5 * b) * c * c);
}

UnsteadyParameters UnsteadyParametersFor(UnsteadyCase c, int ni, int nj, int nk)
{
  UnsteadyParameters p;
  p.Case = c;
  p.Dims[0] = ni;
  p.Dims[1] = nj;
  p.Dims[2] = nk;
  return p;
}

const char* UnsteadyCaseName(UnsteadyCase c)
{
  switch (c)
  {
    case UnsteadyCase::DoubleGyre:
      return "double-gyre";
    case UnsteadyCase::RotatingGrid:
      return "rotating-grid";
    case UnsteadyCase::VortexStreet:
      return "vortex-street";
  }
  return nullptr;
}

double UnsteadyPeriod(const UnsteadyParameters& p)
{
  switch (p.Case)
  {
    case UnsteadyCase::DoubleGyre:
      return p.Epsilon == 0.0 || p.Omega == 0.0 ? 0.0 : 2.0 * Pi / std::abs(p.Omega);
    case UnsteadyCase::RotatingGrid:
      return p.Omega == 0.0 ? 0.0 : 2.0 * Pi / std::abs(p.Omega);
    case UnsteadyCase::VortexStreet:
      return p.SheddingPeriod;
  }
  return 0.0;
}

glm::dvec3 UnsteadyVelocity(const UnsteadyParameters& p, const glm::dvec3& x, double t)
{
  switch (p.Case)
  {
    case UnsteadyCase::DoubleGyre:
      return DoubleGyreVelocity(p, x, t);
    case UnsteadyCase::RotatingGrid:
      return glm::dvec3(0.0);
    case UnsteadyCase::VortexStreet:
      return VortexStreetVelocity(p, x, t);
  }
  return glm::dvec3(0.0);
}

glm::dvec3 UnsteadyGridPoint(const UnsteadyParameters& p, const glm::dvec3& xi, double t)
{
  return Layout(p).Point(xi, t);
}

glm::dvec3 UnsteadyGridVelocity(const UnsteadyParameters& p, const glm::dvec3& xi, double t)
{
  return Layout(p).GridVelocity(xi, t);
}

glm::dmat3 UnsteadyJacobian(const UnsteadyParameters& p, const glm::dvec3& xi, double t)
{
  return Layout(p).Jacobian(xi, t);
}

std::string ValidateUnsteadyParameters(const UnsteadyParameters& p)
{
  if (!UnsteadyCaseName(p.Case))
  {
    return "unknown unsteady case " + std::to_string(int(p.Case));
  }
  const bool polar = p.Case != UnsteadyCase::DoubleGyre;
  if (p.Dims[0] < 2 || p.Dims[1] < (polar ? 3 : 2) || p.Dims[2] < 2)
  {
    return std::string(UnsteadyCaseName(p.Case)) + " needs at least 2 nodes along every axis" +
      (polar ? " and 3 along j (the angle)" : "") + ", not " + std::to_string(p.Dims[0]) + " x " +
      std::to_string(p.Dims[1]) + " x " + std::to_string(p.Dims[2]);
  }
  if (double(p.Dims[0]) * p.Dims[1] * p.Dims[2] > 1e9)
  {
    return "more than 1e9 nodes";
  }
  if (!(p.Grading >= 1.0 && p.Grading <= 1e12))
  {
    return "Grading must be in [1, 1e12]";
  }
  if (!Finite(
        { p.Amplitude, p.Epsilon, p.Omega, p.FreeStream, p.VortexCirculation, p.VortexRowOffset }))
  {
    return "Amplitude, Epsilon, Omega, FreeStream, VortexCirculation and VortexRowOffset must "
           "be finite";
  }
  if (p.Case == UnsteadyCase::VortexStreet &&
    !(p.SheddingPeriod > 0.0 && p.ConvectionSpeed > 0.0 && p.VortexCoreRadius > 0.0 &&
      Finite({ p.SheddingPeriod, p.ConvectionSpeed, p.VortexCoreRadius })))
  {
    return "vortex-street needs a finite SheddingPeriod, ConvectionSpeed and VortexCoreRadius, "
           "all > 0";
  }
  return std::string();
}

UnsteadyStepData GenerateUnsteadyStep(const UnsteadyParameters& p, double t)
{
  UnsteadyStepData out;
  out.Time = t;
  out.Grid.Error = std::isfinite(t) ? ValidateUnsteadyParameters(p) : "the time is not finite";
  if (!out.Grid.Error.empty())
  {
    return out;
  }
  const int ni = p.Dims[0], nj = p.Dims[1], nk = p.Dims[2];
  const std::size_t n = std::size_t(ni) * nj * nk;
  std::copy(p.Dims, p.Dims + 3, out.Grid.Dims);
  out.Grid.Points.assign(3 * n, 0.0);
  out.Grid.Velocity.assign(3 * n, 0.0);
  out.Grid.ExactIndexVelocity.assign(3 * n, 0.0);
  const bool moving = p.Case == UnsteadyCase::RotatingGrid;
  if (moving && p.WriteGridVelocity)
  {
    out.GridVelocity.assign(3 * n, 0.0);
  }
  const Layout layout(p);
  for (int k = 0; k < nk; ++k)
  {
    for (int j = 0; j < nj; ++j)
    {
      for (int i = 0; i < ni; ++i)
      {
        const std::size_t id = (std::size_t(k) * nj + j) * ni + i;
        const glm::dvec3 xi(i, j, k);
        const glm::dvec3 x = layout.Point(xi, t);
        const glm::dvec3 v = UnsteadyVelocity(p, x, t);
        const glm::dvec3 w = layout.GridVelocity(xi, t);
        Put(out.Grid.Points, id, x);
        Put(out.Grid.Velocity, id, v);
        Put(out.Grid.ExactIndexVelocity, id, glm::inverse(layout.Jacobian(xi, t)) * (v - w));
        if (!out.GridVelocity.empty())
        {
          Put(out.GridVelocity, id, w);
        }
      }
    }
  }
  return out;
}

glm::dvec3 TraceUnsteadyPathline(
  const UnsteadyParameters& p, const glm::dvec3& x0, double t0, double t1, int steps)
{
  glm::dvec3 x = x0;
  if (steps < 1)
  {
    return x;
  }
  const double h = (t1 - t0) / steps;
  for (int s = 0; s < steps; ++s)
  {
    const double t = t0 + s * h;
    const glm::dvec3 k1 = UnsteadyVelocity(p, x, t);
    const glm::dvec3 k2 = UnsteadyVelocity(p, x + 0.5 * h * k1, t + 0.5 * h);
    const glm::dvec3 k3 = UnsteadyVelocity(p, x + 0.5 * h * k2, t + 0.5 * h);
    const glm::dvec3 k4 = UnsteadyVelocity(p, x + h * k3, t + h);
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

} // namespace curviflow
