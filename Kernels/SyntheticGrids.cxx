// SPDX-License-Identifier: BSD-3-Clause
#include "SyntheticGrids.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace curviflow
{

namespace
{
constexpr double Pi = 3.14159265358979323846;

// Column-major, as GLM: A[c] is the image of the c-th index direction.
glm::dmat3 AffineMatrix(SyntheticCase c)
{
  if (c == SyntheticCase::Sheared)
  {
    return glm::dmat3(
      glm::dvec3(0.1, 0.0, 0.0), glm::dvec3(0.6, 0.2, 0.0), glm::dvec3(0.15, 0.9, 0.05));
  }
  // A rotation about a skew axis times an anisotropic scaling, plus a little shear.
  const glm::dvec3 axis = glm::normalize(glm::dvec3(1.0, 2.0, 3.0));
  const double ang = 0.7, cs = std::cos(ang), sn = std::sin(ang);
  glm::dmat3 r;
  for (int i = 0; i < 3; ++i)
  {
    glm::dvec3 e(0.0);
    e[i] = 1.0;
    r[i] = e * cs + glm::cross(axis, e) * sn + axis * glm::dot(axis, e) * (1.0 - cs);
  }
  const glm::dmat3 s(
    glm::dvec3(0.5, 0.0, 0.0), glm::dvec3(0.1, 0.35, 0.0), glm::dvec3(0.0, -0.05, 0.8));
  return r * s;
}

const glm::dvec3 AffineOffset(0.3, -0.2, 0.5);
const glm::dmat3 LinearFlowMatrix(
  glm::dvec3(0.1, -0.3, 0.2), glm::dvec3(0.5, 0.05, -0.1), glm::dvec3(-0.2, 0.4, -0.15));
const glm::dvec3 FlowConstant(1.0, 0.5, -0.25);

void Put(std::vector<double>& a, std::size_t n, const glm::dvec3& v)
{
  a[3 * n] = v.x;
  a[3 * n + 1] = v.y;
  a[3 * n + 2] = v.z;
}

/// Ratio q of the geometric series with first step h0 and n steps summing to h.
double StretchingRatio(double h0, int n, double h)
{
  if (h0 * n >= h)
  {
    return 1.0;
  }
  double lo = 1.0 + 1e-12, hi = 2.0;
  while (h0 * (std::pow(hi, n) - 1.0) / (hi - 1.0) < h)
  {
    hi *= 2.0;
  }
  for (int it = 0; it < 200; ++it)
  {
    const double mid = 0.5 * (lo + hi);
    (h0 * (std::pow(mid, n) - 1.0) / (mid - 1.0) < h ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// The angular extent of a polar case in radians (the paper's cylinder is closed).
double SectorRadians(const SyntheticParameters& p)
{
  return (p.Case == SyntheticCase::PaperCylinder ? 360.0 : p.SectorAngle) * Pi / 180.0;
}

/// The radius of the first radial node: 0 when the grid includes the axis.
double InnerRadiusOf(const SyntheticParameters& p)
{
  const bool withAxis =
    p.Case == SyntheticCase::PaperCylinder || (p.Case == SyntheticCase::Cylinder && p.IncludeAxis);
  return withAxis ? 0.0 : p.InnerRadius;
}

/// tan of the delta wing's half apex angle, 90 degrees - LeadingEdgeSweep.
double HalfApexTangent(const SyntheticParameters& p)
{
  return std::tan((90.0 - p.LeadingEdgeSweep) * Pi / 180.0);
}

/// Unit direction of the core of the starboard (@p side +1) or port (-1) vortex.
glm::dvec3 CoreDirection(const SyntheticParameters& p, int side)
{
  const double t = HalfApexTangent(p);
  return glm::normalize(glm::dvec3(1.0, DeltaWingCoreHeight * t, side * DeltaWingCoreSpan * t));
}

/// DeltaWingVelocity before Scale (chord 1).
glm::dvec3 DeltaWingVelocityUnscaled(const SyntheticParameters& p, const glm::dvec3& x)
{
  glm::dvec3 v(p.FreeStream, 0.0, 0.0);
  if (x.x > 0.0)
  {
    const double rc2 = p.VortexCoreRadius * x.x * p.VortexCoreRadius * x.x;
    const double gamma = p.VortexCirculation * p.FreeStream * x.x;
    for (const int side : { +1, -1 })
    {
      const glm::dvec3 e = CoreDirection(p, side);
      const glm::dvec3 d = x - glm::dot(x, e) * e;
      const double r2 = glm::dot(d, d), t = r2 / rc2;
      // (1 - exp(-r^2 / r_c^2)) / r^2, by its series on the core line.
      const double f = t < 1e-8 ? (1.0 - 0.5 * t) / rc2 : -std::expm1(-t) / r2;
      v -= double(side) * gamma / (2.0 * Pi) * f * glm::cross(e, d);
    }
  }
  return -std::expm1(-x.y / DeltaWingWallLayer) * v;
}

/// Empty when the DeltaWingVortex parameters of @p p describe a grid, else why not.
std::string ValidateDeltaWing(const SyntheticParameters& p)
{
  if (p.Dims[0] < 3 || p.Dims[1] < 3 || p.Dims[2] < 3)
  {
    return "DeltaWingVortex needs at least 3 nodes along every axis";
  }
  if (!(p.LeadingEdgeSweep > 0.0 && p.LeadingEdgeSweep < 90.0))
  {
    return "DeltaWingVortex needs 0 < LeadingEdgeSweep < 90";
  }
  if (!(p.WallGradingRatio >= 1.0) || !std::isfinite(p.WallGradingRatio))
  {
    return "DeltaWingVortex needs a finite WallGradingRatio >= 1";
  }
  if (!(p.VortexCoreRadius > 0.0) || !std::isfinite(p.VortexCoreRadius) || !(p.Height > 0.0) ||
    !std::isfinite(p.Height))
  {
    return "DeltaWingVortex needs VortexCoreRadius > 0 and Height > 0";
  }
  if (!std::isfinite(p.VortexCirculation) || !std::isfinite(p.FreeStream))
  {
    return "DeltaWingVortex needs a finite VortexCirculation and FreeStream";
  }
  return std::string();
}

/// Empty when @p p describes a grid, else why not.
std::string ValidateParameters(const SyntheticParameters& p)
{
  for (int a = 0; a < 3; ++a)
  {
    if (p.Dims[a] < 1)
    {
      return "dimensions must be >= 1";
    }
  }
  if (p.Dims[0] * double(p.Dims[1]) * p.Dims[2] < 2)
  {
    return "a grid needs at least 2 nodes";
  }
  if (!(p.Scale > 0.0) || !std::isfinite(p.Scale))
  {
    return "Scale must be positive and finite";
  }
  const bool polar = p.Case == SyntheticCase::Cylinder || p.Case == SyntheticCase::PaperCylinder ||
    p.Case == SyntheticCase::PotentialCylinder;
  const double sector = SectorRadians(p);
  const double r0 = InnerRadiusOf(p);
  if (polar &&
    (!(r0 >= 0.0) || !(p.OuterRadius > r0) || !(sector > 0.0) || sector > 2.0 * Pi + 1e-12))
  {
    return "need 0 <= InnerRadius < OuterRadius and 0 < SectorAngle <= 360";
  }
  if (p.Case == SyntheticCase::PotentialCylinder && !(p.InnerRadius > 0.0))
  {
    return "PotentialCylinder needs InnerRadius > 0 (the body)";
  }
  if (p.Case == SyntheticCase::BoundaryLayer && !(p.AspectRatio >= 1.0))
  {
    return "BoundaryLayer needs AspectRatio >= 1";
  }
  return p.Case == SyntheticCase::DeltaWingVortex ? ValidateDeltaWing(p) : std::string();
}

/// A node of the grid: its position, its P-Space velocity and its exact C-Space velocity
/// (all before Scale).
struct NodeSample
{
  glm::dvec3 X{ 0.0 };
  glm::dvec3 V{ 0.0 };
  glm::dvec3 U{ 0.0 };
};

/// The spacings and maps of the case @p p, derived once for all nodes.
class GridLayout
{
public:
  explicit GridLayout(const SyntheticParameters& p)
    : P(p)
    , R0(InnerRadiusOf(p))
    , A(AffineMatrix(p.Case))
    , Ainv(glm::inverse(A))
    , DwX(1.0, p.Dims[0] - 1, DeltaWingChordwiseGrading)
    , DwY(p.Height, p.Dims[1] - 1, p.WallGradingRatio)
  {
    const int ni = p.Dims[0], nj = p.Dims[1], nk = p.Dims[2];
    auto step = [](double len, int count) { return count > 1 ? len / (count - 1) : 0.0; };
    // Boundary layer: x uniform, y geometric from the wall, z uniform.
    this->BlDx = 1.0 / std::max(ni - 1, 1);
    this->BlH0 = this->BlDx / p.AspectRatio;
    this->BlQ = StretchingRatio(this->BlH0, std::max(nj - 1, 1), p.Height);
    this->BlDelta = this->BoundaryLayerY(BoundaryLayerThicknessFraction * (nj - 1));
    this->Dr = step(p.OuterRadius - this->R0, ni);
    this->Dth = step(SectorRadians(p), nj);
    this->Dz = step(p.Height, nk);
    this->Ci = ni / 2;
    this->Cj = nj / 2;
    this->Ck = nk / 2;
  }

  /// Node (i, j, k) of the case.
  NodeSample Sample(int i, int j, int k) const
  {
    const SyntheticParameters& p = this->P;
    const glm::dvec3 xi(i, j, k);
    NodeSample s;
    switch (p.Case)
    {
      case SyntheticCase::Affine:
      case SyntheticCase::Sheared:
        s.X = this->A * xi + AffineOffset;
        s.V = p.LinearFlow ? LinearFlowMatrix * s.X + FlowConstant : FlowConstant;
        s.U = this->Ainv * s.V;
        break;
      case SyntheticCase::Cylinder:
      case SyntheticCase::PaperCylinder:
        this->RigidRotation(i, j, k, s);
        break;
      case SyntheticCase::PotentialCylinder:
        this->PotentialFlow(i, j, k, s);
        break;
      case SyntheticCase::BoundaryLayer:
        this->BoundaryLayer(i, j, k, s);
        break;
      case SyntheticCase::Folded:
        s.X = xi;
        if (i == this->Ci && j == this->Cj && k == this->Ck)
        {
          s.X.x += p.FoldDisplacement;
        }
        s.V = FlowConstant;
        s.U = s.V; // exact for the unfolded (identity) grid
        break;
      case SyntheticCase::DeltaWingVortex:
        this->DeltaWing(i, j, k, s);
        break;
    }
    return s;
  }

private:
  /// Fraction of the wall-normal index range that the boundary-layer thickness spans.
  static constexpr double BoundaryLayerThicknessFraction = 0.25;
  /// Wall-normal velocity of the boundary layer relative to its streamwise free stream.
  static constexpr double BoundaryLayerNormalFlow = 0.05;

  /// Wall distance of wall-normal index @p eta, and its derivative.
  double BoundaryLayerY(double eta) const
  {
    const double q = this->BlQ, h0 = this->BlH0;
    return q == 1.0 ? h0 * eta : h0 * (std::pow(q, eta) - 1.0) / (q - 1.0);
  }
  double BoundaryLayerDyDeta(double eta) const
  {
    const double q = this->BlQ, h0 = this->BlH0;
    return q == 1.0 ? h0 : h0 * std::log(q) * std::pow(q, eta) / (q - 1.0);
  }

  void RigidRotation(int i, int j, int k, NodeSample& s) const
  {
    const SyntheticParameters& p = this->P;
    const double r = this->R0 + i * this->Dr, th = j * this->Dth;
    s.X = glm::dvec3(r * std::cos(th), r * std::sin(th), k * this->Dz);
    s.V = p.AngularVelocity * glm::dvec3(-s.X.y, s.X.x, 0.0);
    s.U = glm::dvec3(0.0, this->Dth > 0.0 ? p.AngularVelocity / this->Dth : 0.0, 0.0);
  }

  void PotentialFlow(int i, int j, int k, NodeSample& s) const
  {
    const SyntheticParameters& p = this->P;
    const double a = p.InnerRadius, r = this->R0 + i * this->Dr, th = j * this->Dth;
    const double cs = std::cos(th), sn = std::sin(th);
    s.X = glm::dvec3(r * cs, r * sn, k * this->Dz);
    const double vr = p.FreeStream * (1.0 - a * a / (r * r)) * cs;
    const double vt = -p.FreeStream * (1.0 + a * a / (r * r)) * sn;
    s.V = glm::dvec3(vr * cs - vt * sn, vr * sn + vt * cs, 0.0);
    s.U = glm::dvec3(
      this->Dr > 0.0 ? vr / this->Dr : 0.0, this->Dth > 0.0 ? vt / (r * this->Dth) : 0.0, 0.0);
  }

  void BoundaryLayer(int i, int j, int k, NodeSample& s) const
  {
    const SyntheticParameters& p = this->P;
    const int ni = p.Dims[0], nj = p.Dims[1];
    const double y = this->BoundaryLayerY(j);
    s.X = glm::dvec3(i * this->BlDx, y, k * this->BlDx);
    const double eta = y / this->BlDelta;
    s.V = p.FreeStream *
      glm::dvec3(std::tanh(eta), BoundaryLayerNormalFlow * eta * std::exp(-eta), 0.0);
    s.U = glm::dvec3(
      ni > 1 ? s.V.x / this->BlDx : 0.0, nj > 1 ? s.V.y / this->BoundaryLayerDyDeta(j) : 0.0, 0.0);
  }

  /// The conical grid over the delta wing; the Jacobian's columns are X'(i) (1, 0, S t),
  /// Y'(j) e_y and S' X t e_z. At the apex line (X = 0) u_k = 0 (see the header).
  void DeltaWing(int i, int j, int k, NodeSample& s) const
  {
    const SyntheticParameters& p = this->P;
    const double t = HalfApexTangent(p), nk = p.Dims[2] - 1.0;
    const double x = this->DwX.At(i), dx = this->DwX.Derivative(i);
    const double sk = (2.0 * k - nk) / nk, ds = 2.0 / nk; // exact at -1, 0 and 1
    s.X = glm::dvec3(x, this->DwY.At(j), sk * x * t);
    s.V = DeltaWingVelocityUnscaled(p, s.X);
    s.U.x = s.V.x / dx;
    s.U.y = s.V.y / this->DwY.Derivative(j);
    s.U.z = x > 0.0 ? (s.V.z - sk * t * s.V.x) / (ds * x * t) : 0.0;
  }

  const SyntheticParameters& P;
  double R0;
  glm::dmat3 A, Ainv;
  GeometricAxis DwX, DwY;
  double BlDx = 0.0, BlH0 = 0.0, BlQ = 1.0, BlDelta = 1.0;
  double Dr = 0.0, Dth = 0.0, Dz = 0.0;
  int Ci = 0, Cj = 0, Ck = 0;
};
} // namespace

const char* SyntheticCaseName(SyntheticCase c)
{
  switch (c)
  {
    case SyntheticCase::Affine:
      return "Affine";
    case SyntheticCase::Sheared:
      return "Sheared";
    case SyntheticCase::Cylinder:
      return "Cylinder";
    case SyntheticCase::PaperCylinder:
      return "PaperCylinder";
    case SyntheticCase::PotentialCylinder:
      return "PotentialCylinder";
    case SyntheticCase::BoundaryLayer:
      return "BoundaryLayer";
    case SyntheticCase::Folded:
      return "Folded";
    case SyntheticCase::DeltaWingVortex:
      return "DeltaWingVortex";
  }
  return "Unknown";
}

GeometricAxis::GeometricAxis(double length, int cells, double ratio)
  : Length(length)
  , Cells(std::max(cells, 1))
  , LogQ(cells > 1 && ratio > 1.0 ? std::log(ratio) / (cells - 1) : 0.0)
{
}

double GeometricAxis::At(double m) const
{
  return this->LogQ == 0.0
    ? this->Length * m / this->Cells
    : this->Length * std::expm1(m * this->LogQ) / std::expm1(this->Cells * this->LogQ);
}

double GeometricAxis::Derivative(double m) const
{
  return this->LogQ == 0.0
    ? this->Length / this->Cells
    : this->Length * this->LogQ * std::exp(m * this->LogQ) / std::expm1(this->Cells * this->LogQ);
}

SyntheticGridData GenerateSyntheticGrid(const SyntheticParameters& p)
{
  SyntheticGridData out;
  out.Error = ValidateParameters(p);
  if (!out.Error.empty())
  {
    return out;
  }
  const int ni = p.Dims[0], nj = p.Dims[1], nk = p.Dims[2];
  const std::size_t n = std::size_t(ni) * nj * nk;
  for (int a = 0; a < 3; ++a)
  {
    out.Dims[a] = p.Dims[a];
  }
  out.Points.assign(3 * n, 0.0);
  out.Velocity.assign(3 * n, 0.0);
  out.ExactIndexVelocity.assign(3 * n, 0.0);
  const GridLayout layout(p);
  for (int k = 0; k < nk; ++k)
  {
    for (int j = 0; j < nj; ++j)
    {
      for (int i = 0; i < ni; ++i)
      {
        const std::size_t id = (std::size_t(k) * nj + j) * ni + i;
        const NodeSample node = layout.Sample(i, j, k);
        Put(out.Points, id, node.X * p.Scale);
        Put(out.Velocity, id, node.V * p.Scale);
        Put(out.ExactIndexVelocity, id, node.U);
      }
    }
  }
  return out;
}

namespace
{
/// Signed distances of @p x to the planes bounding the delta wing's grid, all >= 0 inside.
std::array<double, 6> WedgeDistances(const SyntheticParameters& p, const glm::dvec3& x)
{
  const double t = HalfApexTangent(p);
  return { { x.x, p.Scale - x.x, x.y, p.Height * p.Scale - x.y, x.x * t - x.z, x.x * t + x.z } };
}
}

glm::dvec3 DeltaWingVelocity(const SyntheticParameters& p, const glm::dvec3& x)
{
  return p.Scale * DeltaWingVelocityUnscaled(p, x / p.Scale);
}

glm::dvec3 DeltaWingCorePoint(const SyntheticParameters& p, double x, int side)
{
  const double t = HalfApexTangent(p);
  return glm::dvec3(
    x, DeltaWingCoreHeight * t * x, (side < 0 ? -1.0 : 1.0) * DeltaWingCoreSpan * t * x);
}

AnalyticStreamline TraceDeltaWingStreamline(
  const SyntheticParameters& p, const glm::dvec3& seed, double dt, int maxSteps)
{
  AnalyticStreamline out;
  if (!ValidateParameters(p).empty() || !(dt > 0.0))
  {
    return out;
  }
  out.Points.push_back(seed);
  std::array<double, 6> a = WedgeDistances(p, seed);
  out.LeftDomain = *std::min_element(a.begin(), a.end()) < 0.0;
  glm::dvec3 x = seed;
  for (int n = 0; n < maxSteps && !out.LeftDomain; ++n)
  {
    const glm::dvec3 k1 = DeltaWingVelocity(p, x);
    const glm::dvec3 k2 = DeltaWingVelocity(p, x + 0.5 * dt * k1);
    const glm::dvec3 k3 = DeltaWingVelocity(p, x + 0.5 * dt * k2);
    const glm::dvec3 k4 = DeltaWingVelocity(p, x + dt * k3);
    glm::dvec3 next = x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    // The boundaries are planes: cut the step where its segment crosses the first one.
    const std::array<double, 6> b = WedgeDistances(p, next);
    double f = 1.0;
    for (int c = 0; c < 6; ++c)
    {
      if (b[c] < 0.0)
      {
        f = std::min(f, a[c] / (a[c] - b[c]));
        out.LeftDomain = true;
      }
    }
    next = x + f * (next - x);
    out.Length += glm::length(next - x);
    out.Points.push_back(next);
    x = next;
    a = WedgeDistances(p, x);
  }
  return out;
}

double TurnsAboutDeltaWingCore(
  const SyntheticParameters& p, const std::vector<glm::dvec3>& points, int side)
{
  // A right-handed frame (b1, b2, e) about the core direction e.
  const glm::dvec3 e = CoreDirection(p, side < 0 ? -1 : 1);
  const glm::dvec3 b1 = glm::normalize(glm::dvec3(0.0, 1.0, 0.0) - e.y * e);
  const glm::dvec3 b2 = glm::cross(e, b1);
  double total = 0.0, previous = 0.0;
  for (std::size_t n = 0; n < points.size(); ++n)
  {
    const glm::dvec3 d = points[n] - glm::dot(points[n], e) * e; // offset from the core line
    const double angle = std::atan2(glm::dot(d, b2), glm::dot(d, b1));
    if (n > 0)
    {
      const double step = angle - previous;
      total += step - 2.0 * Pi * std::round(step / (2.0 * Pi));
    }
    previous = angle;
  }
  return total / (2.0 * Pi);
}

} // namespace curviflow
