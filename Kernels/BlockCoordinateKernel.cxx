// SPDX-License-Identifier: BSD-3-Clause
#include "BlockCoordinateKernel.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>

namespace curviflow
{
namespace
{
/// A coordinate this close to a block's texels (in texels) lies inside the block.
constexpr double InsideTexels = 1e-4;

/// Wrap the @p periodic axes of @p c into [0, T-1) of @p texels.
void WrapPeriodic(const bool periodic[3], const int texels[3], glm::dvec3& c)
{
  for (int a = 0; a < 3; ++a)
  {
    const double period = double(texels[a] - 1);
    if (periodic[a] && period > 0.0)
    {
      c[a] -= period * std::floor(c[a] / period);
    }
  }
}

void WrapPeriodic(const HaloBlock& blk, glm::dvec3& c)
{
  WrapPeriodic(blk.Periodic.data(), blk.Texels.data(), c);
}

/// Unwrap @p q across @p periodic seams (period T-1 of @p texels) to lie nearest @p ref.
void Unwrap(const bool periodic[3], const int texels[3], const glm::dvec3& ref, glm::dvec3& q)
{
  for (int a = 0; a < 3; ++a)
  {
    const double period = double(texels[a] - 1);
    if (periodic[a] && period > 0.0)
    {
      q[a] += period * std::round((ref[a] - q[a]) / period);
    }
  }
}

bool Lost(const float* c)
{
  return c[0] < LostCoordinateBelow;
}

/// How far, in texels, the tangential coordinates of @p c lie outside side @p s's patch.
double OutsidePatch(const BlockInterface& s, const HaloBlock& blk, const glm::dvec3& c)
{
  const int axis = s.FaceA / 2;
  double outside = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    if (a == axis || blk.Texels[a] < 2 || blk.Nodes[a] < 2)
    {
      continue;
    }
    const double perNode = double(blk.Texels[a] - 1) / (blk.Nodes[a] - 1);
    const double x = std::min(std::max(c[a], 0.0), double(blk.Texels[a] - 1));
    outside = std::max({ outside, s.RangeA[a] * perNode - x, x - s.RangeA[3 + a] * perNode });
  }
  return outside;
}
}

void ResetBlockCoordinates(
  const HaloLayout& layout, float* coords, std::int64_t begin, std::int64_t end)
{
  const std::int64_t d0 = layout.Dim(0), d1 = layout.Dim(1);
  for (std::int64_t n = begin; n < end; ++n)
  {
    coords[3 * n] = float(n % d0 - layout.Lower[0]);
    coords[3 * n + 1] = float((n / d0) % d1 - layout.Lower[1]);
    coords[3 * n + 2] = float(n / (d0 * d1) - layout.Lower[2]);
  }
}

void AdvectBlockCoordinateStep(const AdvectionField& f, const float* in, float* out, double dt,
  Integrator method, std::int64_t begin, std::int64_t end, const SubStepRule& rule)
{
  const std::int64_t d0 = f.Dims[0], d1 = f.Dims[1];
  for (std::int64_t n = begin; n < end; ++n)
  {
    glm::dvec3 p(double(n % d0), double((n / d0) % d1), double(n / (d0 * d1)));
    bool ok = !f.Valid || f.Valid[n];
    if (ok)
    {
      BackTrace(f, p, dt, method, rule);
      ok = CanonicalPosition(f, p);
    }
    glm::dvec3 c(0.0);
    if (ok)
    {
      std::int64_t index[8];
      double weight[8];
      const int corners = TrilinearCorners(f, p, index, weight);
      glm::dvec3 ref(0.0);
      for (int q = 0; q < corners && ok; ++q)
      {
        const float* v = in + 3 * index[q];
        ok = !Lost(v) && (!f.Valid || f.Valid[index[q]]);
        glm::dvec3 x(v[0], v[1], v[2]);
        ref = q == 0 ? x : ref;
        Unwrap(f.Periodic, f.Dims, ref, x);
        c += weight[q] * x;
      }
      // Periodic axes have no ghost layers: the extended texture's period is the block's.
      WrapPeriodic(f.Periodic, f.Dims, c);
    }
    for (int a = 0; a < 3; ++a)
    {
      out[3 * n + a] = ok ? static_cast<float>(c[a]) : LostCoordinate;
    }
  }
}

void ExchangeCoordinateHalo(
  const HaloPlan& plan, const std::vector<HaloBlock>& blocks, const std::vector<float*>& coords)
{
  // Each frame's map from the source's frame (the side's BlockB) back to the target's.
  std::vector<BlockInterface> back;
  back.reserve(plan.Sides.size());
  for (const BlockInterface& s : plan.Sides)
  {
    back.push_back(InverseInterface(s));
  }
  for (std::size_t b = 0; b < plan.Gathers.size(); ++b)
  {
    const std::vector<HaloGather>& gathers = plan.Gathers[b];
    vtkSMPTools::For(0, static_cast<std::int64_t>(gathers.size()),
      [&](std::int64_t begin, std::int64_t end)
      {
        for (std::int64_t g = begin; g < end; ++g)
        {
          const HaloGather& h = gathers[g];
          const HaloBlock& source = blocks[h.Source];
          const float* src = coords[h.Source];
          bool ok = true;
          glm::dvec3 c(0.0), ref(0.0);
          for (int q = 0; q < h.Corners && ok; ++q)
          {
            const float* v = src + 3 * h.Corner[q];
            ok = !Lost(v);
            glm::dvec3 x(v[0], v[1], v[2]);
            ref = q == 0 ? x : ref;
            Unwrap(source.Periodic.data(), source.Texels.data(), ref, x);
            c += double(h.Weight[q]) * x;
          }
          float* t = coords[b] + 3 * h.Target;
          if (!ok)
          {
            t[0] = t[1] = t[2] = LostCoordinate;
            continue;
          }
          const BlockInterface& i = back[h.Frame];
          const std::array<double, 3> m =
            MapTexelPosition(i, blocks[i.BlockA], blocks[i.BlockB], { { c.x, c.y, c.z } });
          glm::dvec3 mapped(m[0], m[1], m[2]);
          WrapPeriodic(blocks[b], mapped);
          for (int a = 0; a < 3; ++a)
          {
            t[a] = static_cast<float>(mapped[a]);
          }
        }
      });
  }
}

std::vector<AffineTexelMap> CoordinateFrameMaps(
  const HaloPlan& plan, const std::vector<HaloBlock>& blocks)
{
  std::vector<AffineTexelMap> maps;
  maps.reserve(plan.Sides.size());
  for (const BlockInterface& s : plan.Sides)
  {
    const BlockInterface i = InverseInterface(s);
    auto map = [&](double x, double y, double z) {
      return MapTexelPosition(i, blocks[i.BlockA], blocks[i.BlockB], { { x, y, z } });
    };
    const std::array<double, 3> o = map(0.0, 0.0, 0.0);
    const std::array<std::array<double, 3>, 3> column = { { map(1.0, 0.0, 0.0), map(0.0, 1.0, 0.0),
      map(0.0, 0.0, 1.0) } };
    AffineTexelMap m{};
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        m[4 * r + c] = static_cast<float>(column[c][r] - o[r]);
      }
      m[4 * r + 3] = static_cast<float>(o[r]);
    }
    maps.push_back(m);
  }
  return maps;
}

bool ResolveBlockCoordinate(
  const HaloPlan& plan, const std::vector<HaloBlock>& blocks, int& block, glm::dvec3& c)
{
  // Every crossing uses one side: more crossings than sides would go round in a circle.
  for (std::size_t hop = 0; hop <= plan.Sides.size(); ++hop)
  {
    const HaloBlock& blk = blocks[block];
    WrapPeriodic(blk, c);
    int axis = -1;
    double excursion = InsideTexels;
    for (int a = 0; a < 3; ++a)
    {
      const double e = std::max(-c[a], c[a] - (blk.Texels[a] - 1));
      if (!blk.Periodic[a] && e > excursion)
      {
        axis = a;
        excursion = e;
      }
    }
    if (axis < 0)
    {
      for (int a = 0; a < 3; ++a)
      {
        c[a] = std::min(std::max(c[a], 0.0), double(blk.Texels[a] - 1));
      }
      return true;
    }
    const int face = 2 * axis + (c[axis] > 0.0 ? 1 : 0);
    const BlockInterface* best = nullptr;
    double bestOutside = InsideTexels;
    for (const BlockInterface& s : plan.Sides)
    {
      if (s.BlockA == block && s.FaceA == face)
      {
        const double outside = OutsidePatch(s, blk, c);
        if (outside <= bestOutside)
        {
          best = &s;
          bestOutside = outside;
        }
      }
    }
    if (!best)
    {
      return false;
    }
    const std::array<double, 3> m =
      MapTexelPosition(*best, blk, blocks[best->BlockB], { { c.x, c.y, c.z } });
    c = glm::dvec3(m[0], m[1], m[2]);
    block = best->BlockB;
  }
  return false;
}

void BlendBlockLagrangianNoise(const HaloPlan& plan, const std::vector<HaloBlock>& blocks,
  const std::vector<std::int64_t>& offsets, int block, const NoiseSchedule& schedule, int steps,
  const float* coords0, const float* coords1, float* out)
{
  double w[3];
  schedule.BlendWeights(steps, w);
  const int cycle[2] = { schedule.Cycle(0, steps), schedule.Cycle(1, steps) };
  const float* coords[2] = { coords0, coords1 };
  const HaloLayout& layout = plan.Layouts[block];
  const std::array<int, 3>& t = layout.Texels;
  const std::int64_t texels = std::int64_t(t[0]) * t[1] * t[2];
  vtkSMPTools::For(0, texels,
    [&](std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t n = begin; n < end; ++n)
      {
        const int i = int(n % t[0]), j = int((n / t[0]) % t[1]),
                  k = int(n / (std::int64_t(t[0]) * t[1]));
        const std::int64_t e = layout.Index(i, j, k);
        double v = 0.0;
        for (int set = 0; set < 2; ++set)
        {
          const float* c = coords[set] + 3 * e;
          std::int64_t source = offsets[block] + n; // lost: the fresh noise of the texel
          int origin = block;
          glm::dvec3 p(c[0], c[1], c[2]);
          if (!Lost(c) && ResolveBlockCoordinate(plan, blocks, origin, p))
          {
            const HaloBlock& ob = blocks[origin];
            const std::int64_t own =
              (std::int64_t(NearestTexel(p.z, ob.Texels[2], ob.Periodic[2])) * ob.Texels[1] +
                NearestTexel(p.y, ob.Texels[1], ob.Periodic[1])) *
                ob.Texels[0] +
              NearestTexel(p.x, ob.Texels[0], ob.Periodic[0]);
            source = offsets[origin] + own;
          }
          v += w[set] * (schedule.Noise(source, set, cycle[set]) - 0.5);
        }
        out[n] = static_cast<float>(std::min(std::max(0.5 + w[2] * v, 0.0), 1.0));
      }
    });
}

} // namespace curviflow
