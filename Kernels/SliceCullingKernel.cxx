// SPDX-License-Identifier: BSD-3-Clause
#include "SliceCullingKernel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace curviflow
{
namespace
{
/// A corner whose Jacobian's volume is below this share of its edges' product is degenerate.
constexpr double DegenerateVolumeShare = 1e-9;
}

bool OutsidePlanes(const Hexahedron& hex, const std::vector<std::array<double, 4>>& planes)
{
  for (const std::array<double, 4>& p : planes)
  {
    bool outside = true;
    for (int c = 0; c < 8 && outside; ++c)
    {
      const glm::dvec3& x = hex.X[c];
      outside = p[0] * x.x + p[1] * x.y + p[2] * x.z + p[3] < 0.0;
    }
    if (outside)
    {
      return true;
    }
  }
  return false;
}

void ValueBricks::Build(const float* values, const std::array<int, 3>& dims)
{
  this->Dims = dims;
  for (int a = 0; a < 3; ++a)
  {
    this->Bricks[a] = (std::max(dims[a], 1) + BrickTexels - 1) / BrickTexels;
  }
  const std::size_t n = std::size_t(this->Bricks[0]) * this->Bricks[1] * this->Bricks[2];
  this->Min.assign(n, std::numeric_limits<float>::infinity());
  this->Max.assign(n, -std::numeric_limits<float>::infinity());
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        const float v = values[(std::size_t(k) * dims[1] + j) * dims[0] + i];
        const std::size_t b =
          (std::size_t(k / BrickTexels) * this->Bricks[1] + j / BrickTexels) * this->Bricks[0] +
          i / BrickTexels;
        const bool finite = std::isfinite(v);
        this->Min[b] = std::min(this->Min[b], finite ? v : -std::numeric_limits<float>::infinity());
        this->Max[b] = std::max(this->Max[b], finite ? v : std::numeric_limits<float>::infinity());
      }
}

void ValueBricks::Range(
  const std::array<int, 3>& lo, const std::array<int, 3>& hi, double& min, double& max) const
{
  min = std::numeric_limits<double>::infinity();
  max = -std::numeric_limits<double>::infinity();
  int b0[3], b1[3];
  for (int a = 0; a < 3; ++a)
  {
    b0[a] = std::min(std::max(lo[a], 0), this->Dims[a] - 1) / BrickTexels;
    b1[a] = std::min(std::max(hi[a], 0), this->Dims[a] - 1) / BrickTexels;
  }
  for (int k = b0[2]; k <= b1[2]; ++k)
    for (int j = b0[1]; j <= b1[1]; ++j)
      for (int i = b0[0]; i <= b1[0]; ++i)
      {
        const std::size_t b = (std::size_t(k) * this->Bricks[1] + j) * this->Bricks[0] + i;
        min = std::min(min, double(this->Min[b]));
        max = std::max(max, double(this->Max[b]));
      }
}

void TexelBox(const Hexahedron& hex, const std::array<int, 3>& nodes,
  const std::array<int, 3>& texels, int margin, std::array<int, 3>& lo, std::array<int, 3>& hi)
{
  for (int a = 0; a < 3; ++a)
  {
    const double scale = nodes[a] > 1 ? double(texels[a] - 1) / (nodes[a] - 1) : 0.0;
    double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
    for (int c = 0; c < 8; ++c)
    {
      t0 = std::min(t0, hex.Xi[c][a] * scale);
      t1 = std::max(t1, hex.Xi[c][a] * scale);
    }
    lo[a] = std::max(int(std::floor(t0)) - margin, 0);
    hi[a] = std::min(int(std::ceil(t1)) + margin, texels[a] - 1);
  }
}

double TexelsPerLength(
  const Hexahedron& hex, const std::array<int, 3>& nodes, const std::array<int, 3>& texels)
{
  double most = 0.0;
  for (int c = 0; c < 8; ++c)
  {
    for (int a = 0; a < 3; ++a)
    {
      const int d = c ^ (1 << a);
      if (d < c)
      {
        continue; // each edge once
      }
      const double scale = nodes[a] > 1 ? double(texels[a] - 1) / (nodes[a] - 1) : 0.0;
      const double t = glm::length(hex.Xi[d] - hex.Xi[c]) * scale;
      const double x = glm::length(hex.X[d] - hex.X[c]);
      most =
        std::max(most, x > 0.0 ? t / x : (t > 0.0 ? std::numeric_limits<double>::infinity() : 0.0));
    }
  }
  return most;
}

double TexelsPerDepth(const Hexahedron& hex, const glm::dvec3& n, const std::array<int, 3>& nodes,
  const std::array<int, 3>& texels)
{
  glm::dmat3 j(0.0); // columns: P-Space length of one texel step along each axis
  for (int a = 0; a < 3; ++a)
  {
    const double scale = nodes[a] > 1 ? double(texels[a] - 1) / (nodes[a] - 1) : 0.0;
    const double steps = glm::length(hex.Xi[1 << a] - hex.Xi[0]) * scale;
    if (!(steps > 0.0))
    {
      return std::numeric_limits<double>::infinity();
    }
    j[a] = (hex.X[1 << a] - hex.X[0]) / steps;
  }
  const double det = glm::determinant(j);
  const double size = glm::length(j[0]) * glm::length(j[1]) * glm::length(j[2]);
  if (!(std::abs(det) > DegenerateVolumeShare * size))
  {
    return std::numeric_limits<double>::infinity();
  }
  const glm::dvec3 d = glm::inverse(j) * n;
  return std::max({ std::abs(d.x), std::abs(d.y), std::abs(d.z) });
}

bool ZeroOver(
  const std::vector<std::pair<double, double>>& points, bool clamping, double a, double b)
{
  if (points.empty())
  {
    return true;
  }
  if (!(a <= b))
  {
    return false; // (a NaN range is never skipped)
  }
  const double first = points.front().first, last = points.back().first;
  // Beyond the points: the end values, or 0.
  if ((a < first && clamping && points.front().second != 0.0) ||
    (b > last && clamping && points.back().second != 0.0))
  {
    return false;
  }
  // Inside: every point within [a, b], and the segments that reach into it from outside.
  for (std::size_t p = 0; p < points.size(); ++p)
  {
    const bool inside = points[p].first >= a && points[p].first <= b;
    const bool reaches =
      (p + 1 < points.size() && points[p].first < a && points[p + 1].first > a) ||
      (p > 0 && points[p].first > b && points[p - 1].first < b);
    if ((inside || reaches) && points[p].second != 0.0)
    {
      return false;
    }
  }
  return true;
}

} // namespace curviflow
