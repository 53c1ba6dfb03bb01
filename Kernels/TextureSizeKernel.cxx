// SPDX-License-Identifier: BSD-3-Clause
#include "TextureSizeKernel.h"

#include <algorithm>
#include <cmath>

namespace curviflow
{
namespace
{
/// A node on the screen: pixel coordinates, and whether it is visible (in front of the
/// camera and inside the viewport).
struct ScreenPoint
{
  float X = 0.0f, Y = 0.0f;
  bool Visible = false;
};

ScreenPoint Project(const double* p, const ScreenView& view)
{
  const double* m = view.WorldToDevice;
  const double x = m[0] * p[0] + m[1] * p[1] + m[2] * p[2] + m[3];
  const double y = m[4] * p[0] + m[5] * p[1] + m[6] * p[2] + m[7];
  const double z = m[8] * p[0] + m[9] * p[1] + m[10] * p[2] + m[11];
  const double w = m[12] * p[0] + m[13] * p[1] + m[14] * p[2] + m[15];
  ScreenPoint s;
  if (!(w > 0.0))
  {
    return s; // behind (or on) the camera's plane
  }
  const double nx = x / w, ny = y / w, nz = z / w;
  s.Visible = std::abs(nx) <= 1.0 && std::abs(ny) <= 1.0 && std::abs(nz) <= 1.0;
  s.X = static_cast<float>(0.5 * (nx + 1.0) * view.Width);
  s.Y = static_cast<float>(0.5 * (ny + 1.0) * view.Height);
  return s;
}
} // namespace

void ProjectedEdges::Add(const double* xyz, const int dims[3], const ScreenView& view)
{
  const std::int64_t n = std::int64_t(dims[0]) * dims[1] * dims[2];
  std::vector<ScreenPoint> screen(static_cast<std::size_t>(n));
  for (std::int64_t id = 0; id < n; ++id)
  {
    screen[id] = Project(xyz + 3 * id, view);
  }
  const std::int64_t stride[3] = { 1, dims[0], std::int64_t(dims[0]) * dims[1] };
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        const int ijk[3] = { i, j, k };
        const std::int64_t id = i + stride[1] * j + stride[2] * k;
        const ScreenPoint& a = screen[id];
        for (int axis = 0; axis < 3; ++axis)
        {
          if (ijk[axis] + 1 >= dims[axis] || !a.Visible)
            continue;
          const ScreenPoint& b = screen[id + stride[axis]];
          if (b.Visible)
            this->Pixels[axis].push_back(std::hypot(b.X - a.X, b.Y - a.Y));
        }
      }
}

std::array<double, 3> ProjectedEdges::Quantile(double fraction) const
{
  std::array<double, 3> q = { { 0.0, 0.0, 0.0 } };
  for (int a = 0; a < 3; ++a)
  {
    std::vector<float> v = this->Pixels[a];
    if (v.empty())
      continue;
    const auto at = static_cast<std::size_t>(
      std::lround(std::clamp(fraction, 0.0, 1.0) * static_cast<double>(v.size() - 1)));
    std::nth_element(v.begin(), v.begin() + at, v.end());
    q[a] = v[at];
  }
  return q;
}

std::int64_t TexelsAt(const std::array<int, 3>& nodes, const std::array<double, 3>& factors)
{
  std::int64_t t = 1;
  for (int a = 0; a < 3; ++a)
  {
    t *= nodes[a] > 1 ? std::llround(factors[a] * (nodes[a] - 1)) + 1 : 1;
  }
  return t;
}

namespace
{
std::int64_t TotalTexels(
  const std::vector<std::array<int, 3>>& nodes, const std::array<double, 3>& factors)
{
  std::int64_t t = 0;
  for (const auto& n : nodes)
    t += TexelsAt(n, factors);
  return t;
}

std::array<double, 3> Scaled(const std::array<double, 3>& f, double s)
{
  return { { std::max(1.0, s * f[0]), std::max(1.0, s * f[1]), std::max(1.0, s * f[2]) } };
}
} // namespace

TextureSizing SizeTextures(const std::vector<std::array<int, 3>>& nodes,
  const std::array<double, 3>& pixelsPerCell, double pixelsPerTexel, double maxFactor,
  std::int64_t maxTexels)
{
  constexpr double ScaleTolerance = 1e-3;
  TextureSizing sizing;
  for (int a = 0; a < 3; ++a)
  {
    const double f = pixelsPerCell[a] > 0.0 ? pixelsPerCell[a] / pixelsPerTexel : 1.0;
    sizing.Factors[a] = std::clamp(f, 1.0, std::max(1.0, maxFactor));
  }
  sizing.Texels = TotalTexels(nodes, sizing.Factors);
  if (sizing.Texels <= maxTexels)
  {
    return sizing;
  }
  sizing.Limited = true;
  // Bisection on the common scale s: texels grow monotonically with it.
  double lo = 0.0, hi = 1.0;
  while (hi - lo > ScaleTolerance)
  {
    const double mid = 0.5 * (lo + hi);
    (TotalTexels(nodes, Scaled(sizing.Factors, mid)) <= maxTexels ? lo : hi) = mid;
  }
  sizing.Factors = Scaled(sizing.Factors, lo);
  sizing.Texels = TotalTexels(nodes, sizing.Factors);
  return sizing;
}

} // namespace curviflow
