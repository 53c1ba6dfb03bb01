// SPDX-License-Identifier: BSD-3-Clause
#include "BlockHaloKernel.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>

namespace curviflow
{
namespace
{
/// A texel position closer than this to a texel (in texels) is that texel: aligned blocks
/// copy instead of interpolating round-off weights.
constexpr double SnapTexels = 1e-6;

/// Texel position per C-Space (node) unit along each axis (0 along a flat axis).
std::array<double, 3> TexelsPerNode(const HaloBlock& b)
{
  std::array<double, 3> s{ { 0.0, 0.0, 0.0 } };
  for (int a = 0; a < 3; ++a)
  {
    s[a] = (b.Texels[a] > 1 && b.Nodes[a] > 1) ? double(b.Texels[a] - 1) / (b.Nodes[a] - 1) : 0.0;
  }
  return s;
}

/// Block B's xi of block A's xi (real-valued, beyond the patch too).
std::array<double, 3> MapXi(const BlockInterface& i, const std::array<double, 3>& xiA)
{
  std::array<double, 3> q{ { double(i.OriginB[0]), double(i.OriginB[1]), double(i.OriginB[2]) } };
  for (int a = 0; a < 3; ++a)
  {
    const int axis = std::abs(i.Transform[a]) - 1;
    const double sign = i.Transform[a] > 0 ? 1.0 : -1.0;
    q[axis] += sign * (xiA[a] - i.RangeA[a]);
  }
  return q;
}

/// The velocity map from B's frame to A's (see HaloPlan::Frames).
std::array<float, 9> VelocityFrame(
  const BlockInterface& i, const HaloBlock& target, const HaloBlock& source)
{
  // u (normalised) = dxi/dt / k with k = T (N-1) / (T-1); dxi_A[a]/dt = sign dxi_B[b]/dt.
  auto k = [](const HaloBlock& blk, int a)
  {
    return (blk.Texels[a] > 1 && blk.Nodes[a] > 1)
      ? double(blk.Texels[a]) * (blk.Nodes[a] - 1) / (blk.Texels[a] - 1)
      : 0.0;
  };
  std::array<float, 9> m{};
  for (int a = 0; a < 3; ++a)
  {
    const int b = std::abs(i.Transform[a]) - 1;
    const double sign = i.Transform[a] > 0 ? 1.0 : -1.0;
    const double kt = k(target, a);
    m[3 * a + b] = kt > 0.0 ? float(sign * k(source, b) / kt) : 0.0f;
  }
  return m;
}

/// Trilinear corners of texel position @p p in @p source's interior; false when outside.
bool Corners(const HaloLayout& source, const std::array<double, 3>& p, HaloGather& g)
{
  int base[3];
  double frac[3];
  for (int a = 0; a < 3; ++a)
  {
    const int t = source.Texels[a];
    if (p[a] < -SnapTexels || p[a] > t - 1 + SnapTexels)
    {
      return false;
    }
    double c = std::min(std::max(p[a], 0.0), double(t - 1));
    const double r = std::round(c);
    c = std::abs(c - r) < SnapTexels ? r : c;
    base[a] = std::min(int(std::floor(c)), std::max(t - 2, 0));
    frac[a] = t > 1 ? c - base[a] : 0.0;
  }
  g.Corners = 0;
  for (int q = 0; q < 8; ++q)
  {
    const int o[3] = { q & 1, (q >> 1) & 1, q >> 2 };
    double w = 1.0;
    for (int a = 0; a < 3; ++a)
    {
      w *= o[a] ? frac[a] : 1.0 - frac[a];
    }
    if (w > 0.0)
    {
      g.Corner[g.Corners] = source.Index(base[0] + o[0], base[1] + o[1], base[2] + o[2]);
      g.Weight[g.Corners++] = float(w);
    }
  }
  return true;
}

/// The ghost texels of @p face of @p target that @p i (seen from the target, as block A)
/// covers, appended to @p plan (each ghost texel once: @p taken marks them).
void AddFaceGathers(const std::vector<HaloBlock>& blocks, const BlockInterface& i, int frame,
  HaloPlan& plan, std::vector<char>& taken)
{
  const HaloBlock& tb = blocks[i.BlockA];
  const HaloLayout& tl = plan.Layouts[i.BlockA];
  const HaloLayout& sl = plan.Layouts[i.BlockB];
  const std::array<double, 3> ts = TexelsPerNode(tb), ss = TexelsPerNode(blocks[i.BlockB]);
  const int axis = i.FaceA / 2;
  const bool upper = i.FaceA % 2 == 1;
  const int layers = upper ? tl.Upper[axis] : tl.Lower[axis];
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = 0;
    hi[a] = tb.Texels[a] - 1;
  }
  lo[axis] = upper ? tb.Texels[axis] : -layers;
  hi[axis] = upper ? tb.Texels[axis] - 1 + layers : -1;
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int t = lo[0]; t <= hi[0]; ++t)
      {
        const int p[3] = { t, j, k };
        std::array<double, 3> xi{};
        bool covered = true;
        for (int a = 0; a < 3; ++a)
        {
          xi[a] = ts[a] > 0.0 ? p[a] / ts[a] : 0.0;
          // Tangential axes: within the patch (to round-off).
          covered = covered &&
            (a == axis || (xi[a] >= i.RangeA[a] - 1e-9 && xi[a] <= i.RangeA[3 + a] + 1e-9));
        }
        const std::int64_t target = tl.Index(p[0], p[1], p[2]);
        if (!covered || taken[target])
        {
          continue;
        }
        const std::array<double, 3> xiB = MapXi(i, xi);
        const std::array<double, 3> pB{ { xiB[0] * ss[0], xiB[1] * ss[1], xiB[2] * ss[2] } };
        HaloGather g;
        g.Target = target;
        g.Source = i.BlockB;
        g.Frame = frame;
        if (Corners(sl, pB, g))
        {
          taken[target] = 1;
          plan.Gathers[i.BlockA].push_back(g);
        }
      }
}

/// The block's own index of the interior texel nearest to extended index @p e; @p inside
/// says whether @p e is that texel itself.
std::int64_t NearestInterior(const HaloLayout& l, std::int64_t e, bool& inside)
{
  const std::int64_t d0 = l.Dim(0), d1 = l.Dim(1);
  const int p[3] = { int(e % d0) - l.Lower[0], int((e / d0) % d1) - l.Lower[1],
    int(e / (d0 * d1)) - l.Lower[2] };
  int q[3];
  inside = true;
  for (int a = 0; a < 3; ++a)
  {
    q[a] = std::min(std::max(p[a], 0), l.Texels[a] - 1);
    inside = inside && q[a] == p[a];
  }
  return (std::int64_t(q[2]) * l.Texels[1] + q[1]) * l.Texels[0] + q[0];
}
} // namespace

std::int64_t HaloPlan::NumberOfGathers() const
{
  std::int64_t n = 0;
  for (const auto& g : this->Gathers)
  {
    n += static_cast<std::int64_t>(g.size());
  }
  return n;
}

std::array<double, 3> MapTexelPosition(
  const BlockInterface& i, const HaloBlock& a, const HaloBlock& b, const std::array<double, 3>& pA)
{
  const std::array<double, 3> ta = TexelsPerNode(a), tb = TexelsPerNode(b);
  std::array<double, 3> xi{};
  for (int d = 0; d < 3; ++d)
  {
    xi[d] = ta[d] > 0.0 ? pA[d] / ta[d] : 0.0;
  }
  const std::array<double, 3> xiB = MapXi(i, xi);
  return { { xiB[0] * tb[0], xiB[1] * tb[1], xiB[2] * tb[2] } };
}

BlockInterface InverseInterface(const BlockInterface& i)
{
  BlockInterface r;
  r.BlockA = i.BlockB;
  r.BlockB = i.BlockA;
  r.FaceA = i.FaceB;
  r.FaceB = i.FaceA;
  r.RangeA = i.RangeB;
  r.RangeB = i.RangeA;
  r.Nodes = i.Nodes;
  for (int a = 0; a < 3; ++a)
  {
    const int b = std::abs(i.Transform[a]) - 1;
    const bool forward = i.Transform[a] > 0;
    r.Transform[b] = forward ? a + 1 : -(a + 1);
    // B's low corner of the patch is A's low end along a forward axis, its high end else.
    r.OriginB[a] = forward ? i.RangeA[a] : i.RangeA[3 + a];
  }
  return r;
}

HaloPlan BuildHaloPlan(
  const std::vector<HaloBlock>& blocks, const std::vector<BlockInterface>& interfaces, int width)
{
  HaloPlan plan;
  plan.Width = width;
  plan.Layouts.resize(blocks.size());
  plan.Gathers.resize(blocks.size());
  for (std::size_t b = 0; b < blocks.size(); ++b)
  {
    plan.Layouts[b].Texels = blocks[b].Texels;
  }
  // Both sides of every interface, each as "block A".
  std::vector<BlockInterface> sides;
  for (const BlockInterface& i : interfaces)
  {
    sides.push_back(i);
    sides.push_back(InverseInterface(i));
  }
  for (const BlockInterface& s : sides)
  {
    const int axis = s.FaceA / 2;
    const HaloBlock& blk = blocks[s.BlockA];
    if (blk.Periodic[axis] || blk.Texels[axis] < 2)
    {
      continue;
    }
    HaloLayout& l = plan.Layouts[s.BlockA];
    (s.FaceA % 2 ? l.Upper : l.Lower)[axis] = width;
  }
  std::vector<std::vector<char>> taken(blocks.size());
  for (std::size_t b = 0; b < blocks.size(); ++b)
  {
    taken[b].assign(static_cast<std::size_t>(plan.Layouts[b].NumberOfTexels()), 0);
  }
  for (const BlockInterface& s : sides)
  {
    const int axis = s.FaceA / 2;
    if (blocks[s.BlockA].Periodic[axis] || blocks[s.BlockA].Texels[axis] < 2)
    {
      continue;
    }
    plan.Frames.push_back(VelocityFrame(s, blocks[s.BlockA], blocks[s.BlockB]));
    plan.Sides.push_back(s);
    AddFaceGathers(blocks, s, int(plan.Frames.size()) - 1, plan, taken[s.BlockA]);
  }
  return plan;
}

void ToExtended(
  const HaloLayout& layout, const float* interior, int components, float fill, float* ext)
{
  std::fill(ext, ext + layout.NumberOfTexels() * components, fill);
  const int* t = layout.Texels.data();
  for (int k = 0; k < t[2]; ++k)
    for (int j = 0; j < t[1]; ++j)
    {
      const float* row = interior + (std::int64_t(k) * t[1] + j) * t[0] * components;
      std::copy(
        row, row + std::int64_t(t[0]) * components, ext + layout.Index(0, j, k) * components);
    }
}

void FromExtended(const HaloLayout& layout, const float* ext, int components, float* interior)
{
  const int* t = layout.Texels.data();
  for (int k = 0; k < t[2]; ++k)
    for (int j = 0; j < t[1]; ++j)
    {
      const float* row = ext + layout.Index(0, j, k) * components;
      std::copy(row, row + std::int64_t(t[0]) * components,
        interior + (std::int64_t(k) * t[1] + j) * t[0] * components);
    }
}

void AddFringeGathers(
  const std::vector<HaloBlock>& blocks, const std::vector<FringeTexel>& fringe, HaloPlan& plan)
{
  plan.Fringe.resize(blocks.size());
  for (const FringeTexel& f : fringe)
  {
    const std::array<double, 3> ds = TexelsPerNode(blocks[f.Donor]);
    const std::array<double, 3> p{ { f.DonorXi[0] * ds[0], f.DonorXi[1] * ds[1],
      f.DonorXi[2] * ds[2] } };
    HaloGather g;
    g.Target = plan.Layouts[f.Block].Index(f.Texel[0], f.Texel[1], f.Texel[2]);
    g.Source = f.Donor;
    g.Frame = -1;
    if (Corners(plan.Layouts[f.Donor], p, g))
    {
      plan.Fringe[f.Block].push_back(g);
    }
  }
}

void ExchangeHalo(const HaloPlan& plan, const std::vector<float*>& values)
{
  // Gathers read interior texels and write ghosts only: all of them may run at once.
  for (std::size_t b = 0; b < plan.Gathers.size(); ++b)
  {
    const std::vector<HaloGather>& gathers = plan.Gathers[b];
    vtkSMPTools::For(0, static_cast<vtkIdType>(gathers.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType q = begin; q < end; ++q)
        {
          const HaloGather& g = gathers[q];
          const float* src = values[g.Source];
          double v = 0.0;
          for (int c = 0; c < g.Corners; ++c)
          {
            v += double(g.Weight[c]) * src[g.Corner[c]];
          }
          values[b][g.Target] = float(v);
        }
      });
  }
  if (std::all_of(plan.Fringe.begin(), plan.Fringe.end(), [](const auto& f) { return f.empty(); }))
  {
    return;
  }
  // Fringe texels are interior texels that donors may read: all computed, then written.
  std::vector<std::vector<float>> fringe(plan.Fringe.size());
  for (std::size_t b = 0; b < plan.Fringe.size(); ++b)
  {
    for (const HaloGather& g : plan.Fringe[b])
    {
      double v = 0.0;
      for (int c = 0; c < g.Corners; ++c)
      {
        v += double(g.Weight[c]) * values[g.Source][g.Corner[c]];
      }
      fringe[b].push_back(float(v));
    }
  }
  for (std::size_t b = 0; b < plan.Fringe.size(); ++b)
  {
    for (std::size_t q = 0; q < fringe[b].size(); ++q)
    {
      values[b][plan.Fringe[b][q].Target] = fringe[b][q];
    }
  }
}

std::vector<AdvectionField> ExtendFields(const HaloPlan& plan,
  const std::vector<AdvectionField>& fields, std::vector<std::vector<float>>& velocity,
  std::vector<std::vector<std::uint8_t>>& valid)
{
  const std::size_t nb = fields.size();
  velocity.resize(nb);
  valid.resize(nb);
  std::vector<AdvectionField> out(nb);
  for (std::size_t b = 0; b < nb; ++b)
  {
    const HaloLayout& l = plan.Layouts[b];
    const std::int64_t n = l.NumberOfTexels();
    velocity[b].assign(3 * n, 0.0f);
    valid[b].assign(n, 0);
    for (std::int64_t e = 0; e < n; ++e)
    {
      // Interior texels map to themselves; ghosts to the nearest interior texel (a hole).
      bool inside = false;
      const std::int64_t own = NearestInterior(l, e, inside);
      for (int c = 0; c < 3; ++c)
      {
        velocity[b][3 * e + c] = fields[b].Velocity[3 * own + c];
      }
      valid[b][e] = inside ? (fields[b].Valid ? fields[b].Valid[own] : 1) : 0;
    }
  }
  // Covered ghosts: the source's velocity in the target's frame, valid where the source is.
  for (std::size_t b = 0; b < nb; ++b)
  {
    for (const HaloGather& g : plan.Gathers[b])
    {
      double u[3] = { 0.0, 0.0, 0.0 };
      bool ok = true;
      for (int c = 0; c < g.Corners; ++c)
      {
        for (int q = 0; q < 3; ++q)
        {
          u[q] += double(g.Weight[c]) * velocity[g.Source][3 * g.Corner[c] + q];
        }
        ok = ok && valid[g.Source][g.Corner[c]] != 0;
      }
      const std::array<float, 9>& m = plan.Frames[g.Frame];
      for (int r = 0; r < 3; ++r)
      {
        velocity[b][3 * g.Target + r] =
          float(m[3 * r] * u[0] + m[3 * r + 1] * u[1] + m[3 * r + 2] * u[2]);
      }
      valid[b][g.Target] = ok ? 1 : 0;
    }
  }
  for (std::size_t b = 0; b < nb; ++b)
  {
    const HaloLayout& l = plan.Layouts[b];
    // Normalised texture units of the extended texture: u_p = u_s T stays the same.
    for (int a = 0; a < 3; ++a)
    {
      const float scale = float(double(l.Texels[a]) / l.Dim(a));
      for (std::size_t t = a; scale != 1.0f && t < velocity[b].size(); t += 3)
      {
        velocity[b][t] *= scale;
      }
    }
    AdvectionField& f = out[b];
    for (int a = 0; a < 3; ++a)
    {
      f.Dims[a] = l.Dim(a);
      f.Periodic[a] = fields[b].Periodic[a];
    }
    f.Velocity = velocity[b].data();
    f.Valid = valid[b].data();
  }
  return out;
}

int HaloWidthFor(const std::vector<AdvectionField>& fields, double dt, int maximum)
{
  double largest = 0.0;
  for (const AdvectionField& f : fields)
  {
    for (int k = 0; k < f.Dims[2]; ++k)
      for (int j = 0; j < f.Dims[1]; ++j)
        for (int i = 0; i < f.Dims[0]; ++i)
        {
          const int p[3] = { i, j, k };
          bool nearFace = false;
          for (int a = 0; a < 3; ++a)
          {
            nearFace = nearFace ||
              (f.Dims[a] > 1 && !f.Periodic[a] && (p[a] < maximum || p[a] >= f.Dims[a] - maximum));
          }
          const std::int64_t t = f.Index(i, j, k);
          if (!nearFace || (f.Valid && !f.Valid[t]))
          {
            continue;
          }
          double s2 = 0.0;
          for (int a = 0; a < 3; ++a)
          {
            const double u = double(f.Velocity[3 * t + a]) * f.Dims[a];
            s2 += u * u;
          }
          largest = std::max(largest, std::sqrt(s2));
        }
  }
  const double layers = std::ceil(largest * std::abs(dt)) + 1.0;
  return int(std::min(std::max(layers, 1.0), double(maximum)));
}

} // namespace curviflow
