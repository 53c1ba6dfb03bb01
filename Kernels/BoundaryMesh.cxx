// SPDX-License-Identifier: BSD-3-Clause
#include "BoundaryMesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>
#include <unordered_map>

namespace curviflow
{

namespace
{
/// Union-find with the smallest index as the representative.
struct DisjointSets
{
  std::vector<std::uint32_t> Parent;
  explicit DisjointSets(std::size_t n)
    : Parent(n)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      this->Parent[i] = std::uint32_t(i);
    }
  }
  std::uint32_t Find(std::uint32_t i)
  {
    while (this->Parent[i] != i)
    {
      this->Parent[i] = this->Parent[this->Parent[i]];
      i = this->Parent[i];
    }
    return i;
  }
  void Join(std::uint32_t a, std::uint32_t b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a != b)
    {
      this->Parent[std::max(a, b)] = std::min(a, b);
    }
  }
};

/// Parity of the permutation that sorts (a, b, c) (all distinct): true for an even one.
bool EvenOrder(std::uint32_t a, std::uint32_t b, std::uint32_t c)
{
  return (a < b && b < c) || (b < c && c < a) || (c < a && a < b);
}

/// A face quad: corners in outward order, the diagonal from corner 0 (lowest i,j,k) to corner 2
/// (highest).
struct Quad
{
  std::uint32_t V[4]; ///< boundary nodes (vx), later merged vertices
  glm::dvec3 Xi[4];   ///< node indices
};

/**
 * The face quads of the non-periodic axes, by axis, side, then rows of the face, and their
 * nodes @p vx in order of first use (the seam plane of a periodic axis is plane 0).
 */
void FaceQuads(const StructuredGrid& grid, const double period[3], std::vector<glm::dvec3>& vx,
  std::vector<Quad>& quads)
{
  const int* dims = grid.Dims;
  std::unordered_map<std::int64_t, std::uint32_t> vertexOfNode;
  auto vertex = [&](const int idx[3])
  {
    int c[3] = { idx[0], idx[1], idx[2] };
    for (int a = 0; a < 3; ++a)
    {
      if (period[a] > 0.0 && c[a] == dims[a] - 1)
      {
        c[a] = 0;
      }
    }
    const std::int64_t node = grid.NodeIndex(c[0], c[1], c[2]);
    auto it = vertexOfNode.emplace(node, std::uint32_t(vx.size()));
    if (it.second)
    {
      vx.push_back(grid.Point(node));
    }
    return it.first->second;
  };
  for (int a = 0; a < 3; ++a)
  {
    if (period[a] > 0.0)
    {
      continue;
    }
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    const int du[4] = { 0, 1, 1, 0 }, dv[4] = { 0, 0, 1, 1 };
    for (int side = 0; side < 2; ++side)
    {
      for (int v = 0; v + 1 < dims[c]; ++v)
      {
        for (int u = 0; u + 1 < dims[b]; ++u)
        {
          Quad q;
          for (int corner = 0; corner < 4; ++corner)
          {
            int idx[3];
            idx[a] = side ? dims[a] - 1 : 0;
            idx[b] = u + du[corner];
            idx[c] = v + dv[corner];
            q.V[corner] = vertex(idx);
            q.Xi[corner] = glm::dvec3(idx[0], idx[1], idx[2]);
          }
          // (e_b, e_c) turns about +e_a: reverse on the low side so that faces point outward.
          if (side == 0)
          {
            std::swap(q.V[1], q.V[3]);
            std::swap(q.Xi[1], q.Xi[3]);
          }
          quads.push_back(q);
        }
      }
    }
  }
}

/**
 * Merge coincident nodes @p vx (within BoundaryMergeTolerance of the bounding-box diagonal,
 * transitively) into @p merged, numbered in order of their smallest node, and renumber the quads.
 * The nodes are quantised to cells of the tolerance and compared within 27 cells.
 */
void MergeVertices(
  const std::vector<glm::dvec3>& vx, std::vector<Quad>& quads, std::vector<glm::dvec3>& merged)
{
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (const glm::dvec3& p : vx)
  {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const double tol = vx.empty() ? 0.0 : BoundaryMergeTolerance * glm::length(hi - lo);
  const double cell = tol > 0.0 ? tol : 1.0;
  using Cell = std::tuple<long long, long long, long long>;
  auto cellOf = [&](const glm::dvec3& p)
  {
    return Cell(std::llround(std::floor((p.x - lo.x) / cell)),
      std::llround(std::floor((p.y - lo.y) / cell)), std::llround(std::floor((p.z - lo.z) / cell)));
  };
  std::vector<std::pair<Cell, std::uint32_t>> cells(vx.size());
  for (std::size_t i = 0; i < vx.size(); ++i)
  {
    cells[i] = { cellOf(vx[i]), std::uint32_t(i) };
  }
  std::sort(cells.begin(), cells.end());
  DisjointSets sets(vx.size());
  for (std::size_t i = 0; i < vx.size(); ++i)
  {
    const Cell c = cellOf(vx[i]);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
        {
          const Cell nc(std::get<0>(c) + dx, std::get<1>(c) + dy, std::get<2>(c) + dz);
          auto it =
            std::lower_bound(cells.begin(), cells.end(), std::make_pair(nc, std::uint32_t(0)));
          for (; it != cells.end() && it->first == nc; ++it)
          {
            if (it->second != i && glm::length(vx[it->second] - vx[i]) <= tol)
            {
              sets.Join(std::uint32_t(i), it->second);
            }
          }
        }
  }
  std::vector<std::uint32_t> vertexOf(vx.size());
  for (std::size_t i = 0; i < vx.size(); ++i)
  {
    const std::uint32_t root = sets.Find(std::uint32_t(i));
    if (root == i)
    {
      vertexOf[i] = std::uint32_t(merged.size());
      merged.push_back(vx[i]);
    }
    else
    {
      vertexOf[i] = vertexOf[root]; // root < i: already numbered
    }
  }
  for (Quad& q : quads)
  {
    for (std::uint32_t& v : q.V)
    {
      v = vertexOf[v];
    }
  }
}

/**
 * Triangles of the quads, two per quad split along the diagonal from corner 0, without the
 * collapsed ones (a repeated vertex). Coincident quads (same 4 distinct vertices, e.g. both sides
 * of a cut) cancel in pairs first: their diagonals differ, so their triangles would not.
 */
std::vector<BoundaryTriangle> QuadTriangles(const std::vector<Quad>& quads)
{
  std::vector<char> keepQuad(quads.size(), 1);
  {
    std::vector<std::pair<std::array<std::uint32_t, 4>, std::size_t>> keys;
    for (std::size_t i = 0; i < quads.size(); ++i)
    {
      std::array<std::uint32_t, 4> k = { quads[i].V[0], quads[i].V[1], quads[i].V[2],
        quads[i].V[3] };
      std::sort(k.begin(), k.end());
      if (k[0] != k[1] && k[1] != k[2] && k[2] != k[3])
      {
        keys.emplace_back(k, i);
      }
    }
    std::sort(keys.begin(), keys.end());
    for (std::size_t s = 0; s < keys.size();)
    {
      std::size_t e = s;
      while (e < keys.size() && keys[e].first == keys[s].first)
      {
        ++e;
      }
      for (std::size_t r = s; r + 1 < e; r += 2)
      {
        keepQuad[keys[r].second] = keepQuad[keys[r + 1].second] = 0;
      }
      s = e;
    }
  }
  std::vector<BoundaryTriangle> tris;
  for (std::size_t i = 0; i < quads.size(); ++i)
  {
    if (!keepQuad[i])
    {
      continue;
    }
    const Quad& q = quads[i];
    const int split[2][3] = { { 0, 1, 2 }, { 0, 2, 3 } };
    for (const auto& s : split)
    {
      BoundaryTriangle t;
      for (int v = 0; v < 3; ++v)
      {
        t.V[v] = q.V[s[v]];
        t.Xi[v] = q.Xi[s[v]];
      }
      if (t.V[0] != t.V[1] && t.V[1] != t.V[2] && t.V[2] != t.V[0])
      {
        tris.push_back(t);
      }
    }
  }
  return tris;
}

/// @p tris without the coincident triangles of opposite orientation, which cancel in pairs,
/// appended to @p kept in their order.
void CancelOpposite(const std::vector<BoundaryTriangle>& tris, std::vector<BoundaryTriangle>& kept)
{
  std::vector<char> keep(tris.size(), 1);
  std::vector<std::tuple<std::array<std::uint32_t, 3>, bool, std::size_t>> keys(tris.size());
  for (std::size_t i = 0; i < tris.size(); ++i)
  {
    std::array<std::uint32_t, 3> k = { tris[i].V[0], tris[i].V[1], tris[i].V[2] };
    std::sort(k.begin(), k.end());
    keys[i] = std::make_tuple(k, EvenOrder(tris[i].V[0], tris[i].V[1], tris[i].V[2]), i);
  }
  std::sort(keys.begin(), keys.end());
  for (std::size_t s = 0; s < keys.size();)
  {
    std::size_t e = s, mid = s;
    while (e < keys.size() && std::get<0>(keys[e]) == std::get<0>(keys[s]))
    {
      mid += !std::get<1>(keys[e]); // odd ones sort first
      ++e;
    }
    const std::size_t pairs = std::min(mid - s, e - mid);
    for (std::size_t r = 0; r < pairs; ++r)
    {
      keep[std::get<2>(keys[s + r])] = keep[std::get<2>(keys[mid + r])] = 0;
    }
    s = e;
  }
  for (std::size_t i = 0; i < tris.size(); ++i)
  {
    if (keep[i])
    {
      kept.push_back(tris[i]);
    }
  }
}

/// Edges of @p tris not shared by exactly one pair of opposite half-edges.
std::size_t CountOpenEdges(const std::vector<BoundaryTriangle>& tris)
{
  std::vector<std::pair<std::uint64_t, int>> half;
  half.reserve(3 * tris.size());
  for (const BoundaryTriangle& t : tris)
  {
    for (int e = 0; e < 3; ++e)
    {
      const std::uint32_t a = t.V[e], b = t.V[(e + 1) % 3];
      half.emplace_back(EdgeKey(a, b), a < b ? 1 : -1);
    }
  }
  std::sort(half.begin(), half.end());
  std::size_t open = 0;
  for (std::size_t s = 0; s < half.size();)
  {
    std::size_t e = s;
    int up = 0, down = 0;
    while (e < half.size() && half[e].first == half[s].first)
    {
      (half[e].second > 0 ? up : down)++;
      ++e;
    }
    open += !(up == 1 && down == 1);
    s = e;
  }
  return open;
}
} // namespace

bool BoundaryMesh::Build(const StructuredGrid& grid, const double period[3])
{
  *this = BoundaryMesh();
  if (!grid.Points || grid.Dims[0] < 2 || grid.Dims[1] < 2 || grid.Dims[2] < 2)
  {
    return false;
  }
  std::vector<glm::dvec3> vx;
  std::vector<Quad> quads;
  FaceQuads(grid, period, vx, quads);
  MergeVertices(vx, quads, this->VX);
  CancelOpposite(QuadTriangles(quads), this->Tris);
  this->OpenEdges = CountOpenEdges(this->Tris);
  return true;
}

} // namespace curviflow
