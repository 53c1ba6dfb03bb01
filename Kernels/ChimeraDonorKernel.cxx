// SPDX-License-Identifier: BSD-3-Clause
#include "ChimeraDonorKernel.h"

#include "CellLocationKernel.h"

#include <cmath>
#include <memory>

namespace curviflow
{
namespace
{
/// Whether the cell of @p b around C-Space position @p xi has a hole among its nodes.
bool TouchesHole(const ChimeraBlock& b, const glm::dvec3& xi)
{
  if (!b.IBlank)
  {
    return false;
  }
  int base[3];
  for (int a = 0; a < 3; ++a)
  {
    base[a] = std::min(std::max(int(std::floor(xi[a])), 0), b.Dims[a] - 2);
  }
  for (int c = 0; c < 8; ++c)
  {
    const std::int64_t n =
      (std::int64_t(base[2] + (c >> 2)) * b.Dims[1] + base[1] + ((c >> 1) & 1)) * b.Dims[0] +
      base[0] + (c & 1);
    if (b.IBlank[n] == 0)
    {
      return true;
    }
  }
  return false;
}
}

std::vector<ChimeraDonor> FindChimeraDonors(
  const std::vector<ChimeraBlock>& blocks, ChimeraReport* report)
{
  ChimeraReport r;
  std::vector<ChimeraDonor> donors;
  // Locators are built on first use: only blocks that donate cost anything.
  std::vector<std::unique_ptr<StructuredCellLocator>> locators(blocks.size());
  std::vector<char> tried(blocks.size(), 0);
  auto locator = [&](std::size_t d) -> const StructuredCellLocator*
  {
    if (!tried[d])
    {
      tried[d] = 1;
      StructuredGrid g;
      for (int a = 0; a < 3; ++a)
      {
        g.Dims[a] = blocks[d].Dims[a];
      }
      g.Points = blocks[d].Points;
      auto l = std::make_unique<StructuredCellLocator>();
      if (l->Build(g))
      {
        locators[d] = std::move(l);
      }
    }
    return locators[d].get();
  };
  for (std::size_t b = 0; b < blocks.size(); ++b)
  {
    const ChimeraBlock& blk = blocks[b];
    if (!blk.IBlank || !blk.Points)
    {
      continue;
    }
    const std::int64_t n = std::int64_t(blk.Dims[0]) * blk.Dims[1] * blk.Dims[2];
    for (std::int64_t node = 0; node < n; ++node)
    {
      if (blk.IBlank[node] >= 0)
      {
        continue;
      }
      ++r.FringeNodes;
      const glm::dvec3 x(blk.Points[3 * node], blk.Points[3 * node + 1], blk.Points[3 * node + 2]);
      // The named donor first, then the others in order.
      std::vector<std::size_t> order;
      const std::int64_t named = -std::int64_t(blk.IBlank[node]) - 1;
      if (named >= 0 && named < std::int64_t(blocks.size()) && std::size_t(named) != b)
      {
        order.push_back(std::size_t(named));
      }
      for (std::size_t d = 0; d < blocks.size(); ++d)
      {
        if (d != b && (order.empty() || d != order[0]))
        {
          order.push_back(d);
        }
      }
      bool found = false;
      for (const std::size_t d : order)
      {
        const StructuredCellLocator* l = blocks[d].Points ? locator(d) : nullptr;
        glm::dvec3 xi;
        if (l && l->Locate(x, xi) && !TouchesHole(blocks[d], xi))
        {
          donors.push_back({ int(b), node, int(d), { { xi.x, xi.y, xi.z } } });
          found = true;
          break;
        }
      }
      r.Orphans += found ? 0 : 1;
    }
  }
  if (report)
  {
    *report = r;
  }
  return donors;
}

} // namespace curviflow
