// SPDX-License-Identifier: BSD-3-Clause
#include "SyntheticGrids.h"

#include <glm/glm.hpp>

#include <cmath>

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
  }
  return "Unknown";
}

SyntheticGridData GenerateSyntheticGrid(const SyntheticParameters& p)
{
  SyntheticGridData out;
  for (int a = 0; a < 3; ++a)
  {
    if (p.Dims[a] < 1)
    {
      out.Error = "dimensions must be >= 1";
      return out;
    }
  }
  if (p.Dims[0] * double(p.Dims[1]) * p.Dims[2] < 2)
  {
    out.Error = "a grid needs at least 2 nodes";
    return out;
  }
  if (!(p.Scale > 0.0) || !std::isfinite(p.Scale))
  {
    out.Error = "Scale must be positive and finite";
    return out;
  }
  const bool polar = p.Case == SyntheticCase::Cylinder || p.Case == SyntheticCase::PaperCylinder ||
    p.Case == SyntheticCase::PotentialCylinder;
  const bool withAxis =
    p.Case == SyntheticCase::PaperCylinder || (p.Case == SyntheticCase::Cylinder && p.IncludeAxis);
  const double sector =
    (p.Case == SyntheticCase::PaperCylinder ? 360.0 : p.SectorAngle) * Pi / 180.0;
  const double r0 = withAxis ? 0.0 : p.InnerRadius;
  if (polar &&
    (!(r0 >= 0.0) || !(p.OuterRadius > r0) || !(sector > 0.0) || sector > 2.0 * Pi + 1e-12))
  {
    out.Error = "need 0 <= InnerRadius < OuterRadius and 0 < SectorAngle <= 360";
    return out;
  }
  if (p.Case == SyntheticCase::PotentialCylinder && !(p.InnerRadius > 0.0))
  {
    out.Error = "PotentialCylinder needs InnerRadius > 0 (the body)";
    return out;
  }
  if (p.Case == SyntheticCase::BoundaryLayer && !(p.AspectRatio >= 1.0))
  {
    out.Error = "BoundaryLayer needs AspectRatio >= 1";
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
  auto step = [](double len, int count) { return count > 1 ? len / (count - 1) : 0.0; };

  // Boundary layer: x uniform, y geometric from the wall, z uniform.
  const double blDx = 1.0 / std::max(ni - 1, 1);
  const double blH0 = blDx / p.AspectRatio;
  const double blQ = StretchingRatio(blH0, std::max(nj - 1, 1), p.Height);
  auto blY = [&](double eta)
  { return blQ == 1.0 ? blH0 * eta : blH0 * (std::pow(blQ, eta) - 1.0) / (blQ - 1.0); };
  auto blDyDeta = [&](double eta)
  { return blQ == 1.0 ? blH0 : blH0 * std::log(blQ) * std::pow(blQ, eta) / (blQ - 1.0); };
  const double blDelta = blY(0.25 * (nj - 1));

  const glm::dmat3 A = AffineMatrix(p.Case);
  const glm::dmat3 Ainv = glm::inverse(A);
  const double dr = step(p.OuterRadius - r0, ni), dth = step(sector, nj), dz = step(p.Height, nk);
  const int ci = ni / 2, cj = nj / 2, ck = nk / 2;

  for (int k = 0; k < nk; ++k)
  {
    for (int j = 0; j < nj; ++j)
    {
      for (int i = 0; i < ni; ++i)
      {
        const std::size_t id = (std::size_t(k) * nj + j) * ni + i;
        const glm::dvec3 xi(i, j, k);
        glm::dvec3 x(0.0), v(0.0), u(0.0);
        switch (p.Case)
        {
          case SyntheticCase::Affine:
          case SyntheticCase::Sheared:
          {
            x = A * xi + AffineOffset;
            v = p.LinearFlow ? LinearFlowMatrix * x + FlowConstant : FlowConstant;
            u = Ainv * v;
            break;
          }
          case SyntheticCase::Cylinder:
          case SyntheticCase::PaperCylinder:
          {
            const double r = r0 + i * dr, th = j * dth;
            x = glm::dvec3(r * std::cos(th), r * std::sin(th), k * dz);
            v = p.AngularVelocity * glm::dvec3(-x.y, x.x, 0.0);
            u = glm::dvec3(0.0, dth > 0.0 ? p.AngularVelocity / dth : 0.0, 0.0);
            break;
          }
          case SyntheticCase::PotentialCylinder:
          {
            const double a = p.InnerRadius, r = r0 + i * dr, th = j * dth;
            const double cs = std::cos(th), sn = std::sin(th);
            x = glm::dvec3(r * cs, r * sn, k * dz);
            const double vr = p.FreeStream * (1.0 - a * a / (r * r)) * cs;
            const double vt = -p.FreeStream * (1.0 + a * a / (r * r)) * sn;
            v = glm::dvec3(vr * cs - vt * sn, vr * sn + vt * cs, 0.0);
            u = glm::dvec3(dr > 0.0 ? vr / dr : 0.0, dth > 0.0 ? vt / (r * dth) : 0.0, 0.0);
            break;
          }
          case SyntheticCase::BoundaryLayer:
          {
            const double y = blY(j);
            x = glm::dvec3(i * blDx, y, k * blDx);
            const double eta = y / blDelta;
            v = p.FreeStream * glm::dvec3(std::tanh(eta), 0.05 * eta * std::exp(-eta), 0.0);
            u = glm::dvec3(ni > 1 ? v.x / blDx : 0.0, nj > 1 ? v.y / blDyDeta(j) : 0.0, 0.0);
            break;
          }
          case SyntheticCase::Folded:
          {
            x = xi;
            if (i == ci && j == cj && k == ck)
            {
              x.x += p.FoldDisplacement;
            }
            v = FlowConstant;
            u = v; // exact for the unfolded (identity) grid
            break;
          }
        }
        Put(out.Points, id, x * p.Scale);
        Put(out.Velocity, id, v * p.Scale);
        Put(out.ExactIndexVelocity, id, u);
      }
    }
  }
  return out;
}

} // namespace curviflow
