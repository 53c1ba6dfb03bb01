// SPDX-License-Identifier: BSD-3-Clause
#include "ReferenceRayCastKernel.h"

#include "TextureAdvectionKernel.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace curviflow
{
namespace
{
/// Cells a walk may cross between two samples before the locator takes over.
constexpr int MaximumWalkSteps = 8;
/// A ray stops once its opacity reaches this.
constexpr double OpaqueEnough = 0.999;
/// Rays (nearly) parallel to the planes cross none.
constexpr double ParallelRay = 1e-12;

/// The corners of cell @p c of @p g.
void Corners(const StructuredGrid& g, const std::array<int, 3>& c, glm::dvec3 out[8])
{
  for (int b = 0; b < 8; ++b)
  {
    out[b] = g.Point(g.NodeIndex(c[0] + (b & 1), c[1] + ((b >> 1) & 1), c[2] + ((b >> 2) & 1)));
  }
}

/// The ray o + t d's parameter interval inside the box [lo, hi] (empty: t0 > t1).
void ClipToBox(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& lo, const glm::dvec3& hi,
  double& t0, double& t1)
{
  for (int a = 0; a < 3; ++a)
  {
    if (std::abs(d[a]) < ParallelRay)
    {
      if (o[a] < lo[a] || o[a] > hi[a])
      {
        t0 = 1.0;
        t1 = 0.0;
      }
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
}
} // namespace

bool ReferenceRayCaster::SetBlocks(const std::vector<ReferenceBlock>& blocks)
{
  this->Blocks = blocks;
  this->Locators.clear();
  this->Bounds.clear();
  for (const ReferenceBlock& b : blocks)
  {
    auto locator = std::make_unique<StructuredCellLocator>();
    if (!b.Texture || !b.Grid.Points || b.TexDims[0] < 1 || b.TexDims[1] < 1 || b.TexDims[2] < 1 ||
      !locator->Build(b.Grid))
    {
      return false;
    }
    glm::dvec3 lo(1e300), hi(-1e300);
    for (std::int64_t n = 0; n < b.Grid.NumberOfNodes(); ++n)
    {
      lo = glm::min(lo, b.Grid.Point(n));
      hi = glm::max(hi, b.Grid.Point(n));
    }
    this->Locators.push_back(std::move(locator));
    this->Bounds.push_back({ { lo, hi } });
  }
  return !blocks.empty();
}

bool ReferenceRayCaster::Walk(
  const glm::dvec3& x, std::size_t b, std::array<int, 3>& cell, glm::dvec3& xi) const
{
  const StructuredGrid& g = this->Blocks[b].Grid;
  for (int step = 0; step < MaximumWalkSteps; ++step)
  {
    glm::dvec3 c[8];
    Corners(g, cell, c);
    glm::dvec3 r(0.5);
    if (InvertTrilinear(c, x, r))
    {
      xi = glm::dvec3(cell[0], cell[1], cell[2]) + glm::clamp(r, 0.0, 1.0);
      return true;
    }
    bool moved = false;
    for (int a = 0; a < 3 && std::isfinite(r[a]); ++a)
    {
      if (r[a] < 0.0 && cell[a] > 0)
      {
        --cell[a];
        moved = true;
      }
      else if (r[a] > 1.0 && cell[a] < g.Dims[a] - 2)
      {
        ++cell[a];
        moved = true;
      }
    }
    if (!moved)
    {
      return false;
    }
  }
  return false;
}

bool ReferenceRayCaster::Locate(
  const glm::dvec3& x, int& block, std::array<int, 3>& cell, glm::dvec3& xi, bool& walked) const
{
  walked = false;
  if (block >= 0 && this->Walk(x, std::size_t(block), cell, xi))
  {
    walked = true;
    return true;
  }
  for (std::size_t b = 0; b < this->Blocks.size(); ++b)
  {
    const auto& box = this->Bounds[b];
    if (glm::any(glm::lessThan(x, box[0])) || glm::any(glm::greaterThan(x, box[1])) ||
      !this->Locators[b]->Locate(x, xi))
    {
      continue;
    }
    block = int(b);
    for (int a = 0; a < 3; ++a)
    {
      cell[a] = std::min(std::max(int(std::floor(xi[a])), 0), this->Blocks[b].Grid.Dims[a] - 2);
    }
    return true;
  }
  return false;
}

float ReferenceRayCaster::Sample(std::size_t b, const glm::dvec3& xi, bool color) const
{
  const ReferenceBlock& blk = this->Blocks[b];
  const std::array<int, 3> dims = color
    ? std::array<int, 3>{ { blk.Grid.Dims[0], blk.Grid.Dims[1], blk.Grid.Dims[2] } }
    : blk.TexDims;
  const float* values = color ? blk.Color : blk.Texture;
  // The texel position of xi (clamped to the texels, as the GPU's linear filter), looked up as
  // the advection's CPU reference does.
  AdvectionField f;
  glm::dvec3 p(0.0);
  for (int a = 0; a < 3; ++a)
  {
    const int t = dims[a], n = blk.Grid.Dims[a];
    f.Dims[a] = t;
    p[a] =
      (t > 1 && n > 1) ? std::min(std::max(xi[a] * (t - 1) / (n - 1), 0.0), double(t - 1)) : 0.0;
  }
  bool valid = true;
  return float(SampleScalar(f, values, p, valid));
}

ReferenceStatistics ReferenceRayCaster::Render(
  const ReferenceView& view, const ReferenceTransfer& tf, std::vector<float>& rgba) const
{
  rgba.assign(std::size_t(4) * view.Width * view.Height, 0.0f);
  std::atomic<std::int64_t> samples(0), walks(0), searches(0);
  std::vector<double> planes(view.Planes);
  std::sort(planes.begin(), planes.end());
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const auto& box : this->Bounds)
  {
    lo = glm::min(lo, box[0]);
    hi = glm::max(hi, box[1]);
  }
  auto device = [&](double x, double y, double z)
  {
    const glm::dvec4 p = view.DeviceToModel * glm::dvec4(x, y, z, 1.0);
    return glm::dvec3(p) / p.w; // (relative to view.Origin)
  };
  auto lookup = [&](double v, double lo, double hi, glm::dvec4& c)
  {
    const double u = std::min(std::max((v - lo) / (hi - lo), 0.0), 1.0);
    const double f = u * (tf.TableSize - 1);
    const int i = std::min(int(f), tf.TableSize - 2);
    const double s = f - i;
    for (int q = 0; q < 4; ++q)
    {
      c[q] = (1.0 - s) * tf.Table[4 * i + q] + s * tf.Table[4 * (i + 1) + q];
    }
  };
  auto classify = [&](std::size_t b, const glm::dvec3& xi, double cosTheta, glm::dvec4& c)
  {
    lookup(this->Sample(b, xi), tf.Lo, tf.Hi, c);
    if (this->Blocks[b].Color)
    {
      glm::dvec4 colour;
      lookup(this->Sample(b, xi, true), tf.ColorLo, tf.ColorHi, colour);
      c = glm::dvec4(glm::dvec3(colour), c.a);
    }
    if (view.Perspective)
    {
      c.a = 1.0 - std::pow(1.0 - std::min(std::max(c.a, 0.0), 1.0), 1.0 / cosTheta);
    }
  };
  vtkSMPTools::For(0, view.Height,
    [&](vtkIdType row0, vtkIdType row1)
    {
      std::int64_t inside = 0, walked = 0, searched = 0;
      for (vtkIdType py = row0; py < row1; ++py)
        for (int px = 0; px < view.Width; ++px)
        {
          const std::size_t pixel = std::size_t(py) * view.Width + px;
          const double x = 2.0 * (px + 0.5) / view.Width - 1.0;
          const double y = 2.0 * (py + 0.5) / view.Height - 1.0;
          const glm::dvec3 near = device(x, y, -1.0), d = device(x, y, 1.0) - near;
          double t0 = 0.0, t1 = 1.0;
          if (view.Depth)
          {
            const glm::dvec3 stop = device(x, y, view.Depth[pixel]) - near;
            t1 = glm::dot(stop, d) / glm::dot(d, d);
          }
          const glm::dvec3 o = view.Origin + near;
          ClipToBox(o, d, lo, hi, t0, t1);
          const double denom = glm::dot(view.Normal, d);
          if (!(t1 >= t0) || std::abs(denom) < ParallelRay * glm::length(d))
          {
            continue;
          }
          const double cosTheta = view.Perspective
            ? std::max(std::abs(glm::dot(glm::normalize(d), view.ViewAxis)), 1e-3)
            : 1.0;
          const double start = glm::dot(view.Normal, o);
          glm::dvec4 acc(0.0);
          int block = -1;
          std::array<int, 3> cell = { { 0, 0, 0 } };
          const std::size_t n = planes.size();
          for (std::size_t q = 0; q < n && acc.a < OpaqueEnough; ++q)
          {
            // Front to back: increasing t.
            const double t = (planes[denom > 0.0 ? q : n - 1 - q] - start) / denom;
            if (t < t0 || t > t1)
            {
              continue;
            }
            glm::dvec3 xi;
            bool byWalk = false;
            if (!this->Locate(o + t * d, block, cell, xi, byWalk))
            {
              continue;
            }
            ++inside;
            walked += byWalk;
            searched += !byWalk;
            glm::dvec4 c;
            classify(std::size_t(block), xi, cosTheta, c);
            const double a = (1.0 - acc.a) * c.a;
            acc += glm::dvec4(glm::dvec3(c) * a, a);
          }
          for (int q = 0; q < 4; ++q)
          {
            rgba[4 * pixel + q] = float(acc[q]);
          }
        }
      samples += inside;
      walks += walked;
      searches += searched;
    });
  ReferenceStatistics s;
  s.Samples = samples;
  s.Walks = walks;
  s.Searches = searches;
  return s;
}

} // namespace curviflow
