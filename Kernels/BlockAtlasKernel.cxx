// SPDX-License-Identifier: BSD-3-Clause
#include "BlockAtlasKernel.h"

#include "vtkSMPTools.h"

#include <algorithm>

namespace curviflow
{

std::int64_t BlockAtlas::AtlasIndex(std::size_t b, std::int64_t e) const
{
  const HaloLayout& l = this->Layouts[b];
  const std::int64_t d0 = l.Dim(0), d1 = l.Dim(1);
  const std::array<int, 3>& o = this->Origin[b];
  const std::int64_t i = e % d0 + o[0], j = (e / d0) % d1 + o[1], k = e / (d0 * d1) + o[2];
  return (k * this->Dims[1] + j) * this->Dims[0] + i;
}

BlockAtlas StackBlocks(const HaloPlan& plan, int axis)
{
  BlockAtlas atlas;
  atlas.Layouts = plan.Layouts;
  atlas.StackAxis = axis;
  for (const HaloLayout& l : plan.Layouts)
  {
    std::array<int, 3> origin = { { 0, 0, 0 } };
    origin[axis] = atlas.Dims[axis];
    atlas.Origin.push_back(origin);
    for (int a = 0; a < 3; ++a)
    {
      atlas.Dims[a] = a == axis ? atlas.Dims[a] + l.Dim(a) : std::max(atlas.Dims[a], l.Dim(a));
    }
  }
  return atlas;
}

BlockAtlas LayOutBlockAtlas(const HaloPlan& plan, int maximumSide)
{
  BlockAtlas best;
  best.StackAxis = -1;
  for (int axis = 0; axis < 3; ++axis)
  {
    BlockAtlas a = StackBlocks(plan, axis);
    if (*std::max_element(a.Dims.begin(), a.Dims.end()) > maximumSide)
    {
      continue;
    }
    if (best.StackAxis < 0 || a.Dims[2] < best.Dims[2] ||
      (a.Dims[2] == best.Dims[2] && a.NumberOfTexels() < best.NumberOfTexels()))
    {
      best = a;
    }
  }
  return best;
}

void PackBlock(const BlockAtlas& atlas, std::size_t b, const float* ext, int components, float* out)
{
  const HaloLayout& l = atlas.Layouts[b];
  const int d0 = l.Dim(0), d1 = l.Dim(1), d2 = l.Dim(2);
  for (int k = 0; k < d2; ++k)
    for (int j = 0; j < d1; ++j)
    {
      const std::int64_t e = (std::int64_t(k) * d1 + j) * d0;
      std::copy(ext + e * components, ext + (e + d0) * components,
        out + atlas.AtlasIndex(b, e) * components);
    }
}

void UnpackBlock(
  const BlockAtlas& atlas, std::size_t b, const float* in, int components, float* ext)
{
  const HaloLayout& l = atlas.Layouts[b];
  const int d0 = l.Dim(0), d1 = l.Dim(1), d2 = l.Dim(2);
  for (int k = 0; k < d2; ++k)
    for (int j = 0; j < d1; ++j)
    {
      const std::int64_t e = (std::int64_t(k) * d1 + j) * d0;
      const std::int64_t a = atlas.AtlasIndex(b, e);
      std::copy(in + a * components, in + (a + d0) * components, ext + e * components);
    }
}

AtlasGathers AtlasGatherTable(const BlockAtlas& atlas, const HaloPlan& plan, int perRow)
{
  AtlasGathers g;
  g.PerRow = std::max(perRow, 1);
  std::int64_t n = plan.NumberOfGathers();
  for (const auto& f : plan.Fringe)
  {
    n += static_cast<std::int64_t>(f.size());
  }
  g.Rows = static_cast<int>((n + g.PerRow - 1) / g.PerRow);
  g.Index.assign(static_cast<std::size_t>(atlas.NumberOfTexels()), 0.0f);
  g.Frame.assign(g.Index.size(), 0.0f);
  g.Table.assign(std::size_t(4) * AtlasGathers::Corners * g.PerRow * g.Rows, 0.0f);
  const std::int64_t plane = std::int64_t(atlas.Dims[0]) * atlas.Dims[1];
  std::int64_t q = 0;
  // The exchange pass reads the texture before it: ghosts and fringe texels alike.
  for (std::size_t b = 0; b < plan.Gathers.size(); ++b)
  {
    std::vector<HaloGather> all(plan.Gathers[b]);
    if (b < plan.Fringe.size())
    {
      all.insert(all.end(), plan.Fringe[b].begin(), plan.Fringe[b].end());
    }
    for (std::size_t n = 0; n < all.size(); ++n)
    {
      const HaloGather& h = all[n];
      const auto target = static_cast<std::size_t>(atlas.AtlasIndex(b, h.Target));
      g.Index[target] = float(q + 1);
      g.Frame[target] = n < plan.Gathers[b].size() ? float(h.Frame + 1) : 0.0f;
      float* row = g.Table.data() + std::size_t(4) * AtlasGathers::Corners * q;
      for (int c = 0; c < h.Corners; ++c)
      {
        const std::int64_t a = atlas.AtlasIndex(std::size_t(h.Source), h.Corner[c]);
        row[4 * c + 0] = float(a % atlas.Dims[0]);
        row[4 * c + 1] = float((a / atlas.Dims[0]) % atlas.Dims[1]);
        row[4 * c + 2] = float(a / plane);
        row[4 * c + 3] = h.Weight[c];
      }
      ++q;
    }
  }
  return g;
}

void ExchangeAtlas(
  const BlockAtlas& atlas, const AtlasGathers& gathers, const float* in, float* out)
{
  const std::int64_t d0 = atlas.Dims[0], plane = d0 * atlas.Dims[1];
  vtkSMPTools::For(0, atlas.NumberOfTexels(),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType t = begin; t < end; ++t)
      {
        const int q = static_cast<int>(gathers.Index[t]) - 1;
        if (q < 0)
        {
          out[t] = in[t];
          continue;
        }
        const float* row = gathers.Table.data() + std::size_t(4) * AtlasGathers::Corners * q;
        float v = 0.0f;
        for (int c = 0; c < AtlasGathers::Corners; ++c)
        {
          const float w = row[4 * c + 3];
          if (w != 0.0f)
          {
            const std::int64_t x = static_cast<std::int64_t>(row[4 * c + 0]),
                               y = static_cast<std::int64_t>(row[4 * c + 1]),
                               z = static_cast<std::int64_t>(row[4 * c + 2]);
            v += w * in[z * plane + y * d0 + x];
          }
        }
        out[t] = v;
      }
    });
}

} // namespace curviflow
