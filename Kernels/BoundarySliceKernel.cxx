// SPDX-License-Identifier: BSD-3-Clause
#include "BoundarySliceKernel.h"

#include "PlanarPolygonFill.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <utility>

namespace curviflow
{

namespace
{
/// Per-plane work: contour points (x and xi) and the closed loops through them.
struct Contour
{
  std::vector<glm::dvec3> X, Xi;
  std::vector<std::vector<int>> Loops;
  int Dropped = 0; ///< chains that did not close
};

/**
 * Cut segments of plane "g = d" (g: depth of each mesh vertex) with the boundary triangles
 * @p candidates (the first @p count triangles when null), oriented so that they chain head to
 * tail; their end points go to c.X and c.Xi, one per crossed edge or vertex on the plane.
 */
void CutSegments(const BoundaryMesh& mesh, const BoundaryRefiner& refiner, double d,
  const std::vector<double>& g, const std::uint32_t* candidates, std::size_t count, Contour& c,
  std::vector<std::pair<int, int>>& segments)
{
  std::unordered_map<std::uint64_t, int> pointOf;
  pointOf.reserve(2 * std::min<std::size_t>(count, 1 << 16));

  // The point where the plane crosses edge (p, q) of triangle t (f[p] and f[q] of opposite
  // signs under f >= 0): the vertex itself when it lies on the plane, else the edge point,
  // interpolated from the lower vertex id so that it does not depend on the triangle.
  auto cut = [&](const BoundaryTriangle& t, int p, int q, const double f[3])
  {
    std::uint64_t key;
    int on = -1;
    if (f[p] == 0.0)
    {
      on = p;
    }
    else if (f[q] == 0.0)
    {
      on = q;
    }
    key = on >= 0 ? EdgeKey(t.V[on], t.V[on]) : EdgeKey(t.V[p], t.V[q]);
    auto it = pointOf.emplace(key, int(c.X.size()));
    if (it.second)
    {
      if (on >= 0)
      {
        c.X.push_back(mesh.VX[t.V[on]]);
        c.Xi.push_back(t.Xi[on]);
      }
      else
      {
        if (t.V[q] < t.V[p])
        {
          std::swap(p, q);
        }
        const double s = f[p] / (f[p] - f[q]);
        const glm::dvec3& x0 = mesh.VX[t.V[p]];
        const glm::dvec3& x1 = mesh.VX[t.V[q]];
        const glm::dvec3 xi1 = refiner.Unwrap(t.Xi[q], t.Xi[p]);
        c.X.push_back(x0 + s * (x1 - x0));
        c.Xi.push_back(t.Xi[p] + s * (xi1 - t.Xi[p]));
      }
    }
    return it.first->second;
  };

  for (std::size_t m = 0; m < count; ++m)
  {
    const BoundaryTriangle& t = mesh.Tris[candidates ? candidates[m] : m];
    double f[3];
    bool pos[3];
    for (int v = 0; v < 3; ++v)
    {
      f[v] = g[t.V[v]] - d;
      pos[v] = f[v] >= 0.0;
    }
    if (pos[0] == pos[1] && pos[1] == pos[2])
    {
      continue;
    }
    // Along the triangle's orientation the plane is entered on the -/+ edge and left on the
    // +/- edge; the neighbour across an edge sees it reversed, so segments chain head to tail.
    int entry = 0, exit = 0;
    for (int e = 0; e < 3; ++e)
    {
      const int q = (e + 1) % 3;
      if (!pos[e] && pos[q])
      {
        entry = e;
      }
      else if (pos[e] && !pos[q])
      {
        exit = e;
      }
    }
    const int a = cut(t, entry, (entry + 1) % 3, f);
    const int b = cut(t, exit, (exit + 1) % 3, f);
    if (a != b)
    {
      segments.emplace_back(a, b);
    }
  }
}

/**
 * Chains @p segments (between @p np points) into the closed loops of @p c. Chains are started
 * at points with more outgoing than incoming segments first (the heads of open chains: dropped,
 * one count each in c.Dropped), then anywhere; loops of fewer than 3 points are left out.
 */
void ChainSegments(std::size_t np, const std::vector<std::pair<int, int>>& segments, Contour& c)
{
  std::vector<int> offset(np + 1, 0), in(np, 0), next(segments.size());
  for (const auto& s : segments)
  {
    ++offset[s.first + 1];
    ++in[s.second];
  }
  for (std::size_t p = 0; p < np; ++p)
  {
    offset[p + 1] += offset[p];
  }
  {
    std::vector<int> fill(offset.begin(), offset.end() - 1);
    for (std::size_t s = 0; s < segments.size(); ++s)
    {
      next[fill[segments[s].first]++] = int(s);
    }
  }
  std::vector<int> cursor(offset.begin(), offset.end() - 1); // first unused outgoing segment
  std::vector<char> used(segments.size(), 0);
  auto takeFrom = [&](int p) -> int
  {
    while (cursor[p] < offset[p + 1])
    {
      const int s = next[cursor[p]++];
      if (!used[s])
      {
        used[s] = 1;
        return s;
      }
    }
    return -1;
  };
  auto walk = [&](int s0)
  {
    used[s0] = 1;
    std::vector<int> loop = { segments[s0].first };
    const int start = segments[s0].first;
    int p = segments[s0].second;
    while (p != start)
    {
      loop.push_back(p);
      const int s = takeFrom(p);
      if (s < 0)
      {
        ++c.Dropped;
        return;
      }
      p = segments[s].second;
    }
    if (loop.size() >= 3)
    {
      c.Loops.push_back(std::move(loop));
    }
  };
  for (std::size_t p = 0; p < np; ++p)
  {
    for (int surplus = offset[p + 1] - offset[p] - in[p]; surplus > 0; --surplus)
    {
      const int s = takeFrom(int(p));
      if (s < 0)
      {
        break;
      }
      walk(s);
    }
  }
  for (std::size_t s = 0; s < segments.size(); ++s)
  {
    if (!used[s])
    {
      walk(int(s));
    }
  }
}

/// The contour of plane "g = d" on the triangles @p candidates of @p mesh (see CutSegments).
void BuildContour(const BoundaryMesh& mesh, const BoundaryRefiner& refiner, double d,
  const std::vector<double>& g, const std::uint32_t* candidates, std::size_t count, Contour& c)
{
  c.X.clear();
  c.Xi.clear();
  c.Loops.clear();
  c.Dropped = 0;
  std::vector<std::pair<int, int>> segments;
  CutSegments(mesh, refiner, d, g, candidates, count, c, segments);
  if (segments.empty())
  {
    return;
  }
  ChainSegments(c.X.size(), segments, c);
}
} // namespace

bool BoundarySlicer::Build(const StructuredGrid& grid)
{
  *this = BoundarySlicer();
  if (!grid.Points || grid.Dims[0] < 2 || grid.Dims[1] < 2 || grid.Dims[2] < 2)
  {
    return false;
  }
  double period[3];
  for (int a = 0; a < 3; ++a)
  {
    period[a] = (grid.Periodic[a] && grid.Dims[a] >= 3) ? double(grid.Dims[a] - 1) : 0.0;
  }
  if (!this->Refiner.Build(grid, period))
  {
    return false;
  }
  this->Mesh.Build(grid, period);
  this->Built = true;
  return true;
}

void BoundarySlicer::Depths(const glm::dvec3& n, std::vector<double>& g) const
{
  g.resize(this->Mesh.VX.size());
  for (std::size_t v = 0; v < this->Mesh.VX.size(); ++v)
  {
    g[v] = glm::dot(n, this->Mesh.VX[v]);
  }
}

BoundarySliceStatistics BoundarySlicer::SliceWith(const glm::dvec3& n, double d, int depth,
  const std::vector<double>& g, const std::uint32_t* candidates, std::size_t count,
  SliceTriangles& out, std::size_t maxTriangles) const
{
  BoundarySliceStatistics stats;
  Contour c;
  BuildContour(this->Mesh, this->Refiner, d, g, candidates, count, c);
  stats.DroppedLoops = c.Dropped;
  if (c.Loops.empty())
  {
    return stats;
  }
  const double len = glm::length(n);
  if (!(len > 0.0) || !std::isfinite(len))
  {
    return stats;
  }

  // Fill (no new points), then refine: split points are appended to X and Xi.
  std::vector<glm::dvec3> X = std::move(c.X), Xi = std::move(c.Xi);
  std::vector<std::array<int, 3>> tris;
  if (FillPlanarLoops(X, c.Loops, n / len, tris) == FillStatus::NotCovered)
  {
    stats.FailedFills = 1;
  }
  if (this->Refiner.Refine(depth, X, Xi, tris, maxTriangles) > 0)
  {
    stats.ShallowPlanes = 1;
  }

  // Output, xi unwrapped per triangle along periodic axes.
  out.X.reserve(out.X.size() + 3 * tris.size());
  out.Xi.reserve(out.Xi.size() + 3 * tris.size());
  for (const auto& t : tris)
  {
    const glm::dvec3 xi0 = Xi[t[0]];
    out.X.push_back(X[t[0]]);
    out.Xi.push_back(xi0);
    for (int v = 1; v < 3; ++v)
    {
      out.X.push_back(X[t[v]]);
      out.Xi.push_back(this->Refiner.Unwrap(Xi[t[v]], xi0));
    }
  }
  return stats;
}

BoundarySliceStatistics BoundarySlicer::Slice(
  const glm::dvec3& n, double d, int depth, SliceTriangles& out, std::size_t maxTriangles) const
{
  if (!this->Built)
  {
    return BoundarySliceStatistics();
  }
  std::vector<double> g;
  this->Depths(n, g);
  return this->SliceWith(n, d, depth, g, nullptr, this->Mesh.Tris.size(), out, maxTriangles);
}

BoundarySliceStatistics BoundarySlicer::SliceAll(const glm::dvec3& n, const std::vector<double>& d,
  int depth, std::vector<SliceTriangles>& out, std::size_t maxTriangles) const
{
  out.assign(d.size(), SliceTriangles());
  if (!this->Built || d.empty())
  {
    return BoundarySliceStatistics();
  }
  std::vector<double> g;
  this->Depths(n, g);
  const std::size_t np = d.size();
  std::vector<std::size_t> order(np);
  for (std::size_t k = 0; k < np; ++k)
  {
    order[k] = k;
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d[a] < d[b]; });
  std::vector<double> sorted(np);
  for (std::size_t k = 0; k < np; ++k)
  {
    sorted[k] = d[order[k]];
  }
  // Candidate triangles per sorted plane (CSR): those with min g < d <= max g.
  std::vector<std::size_t> offset(np + 1, 0);
  std::vector<std::pair<std::size_t, std::size_t>> range(this->Mesh.Tris.size());
  for (std::size_t t = 0; t < this->Mesh.Tris.size(); ++t)
  {
    const std::uint32_t* v = this->Mesh.Tris[t].V;
    const double lo = std::min({ g[v[0]], g[v[1]], g[v[2]] });
    const double hi = std::max({ g[v[0]], g[v[1]], g[v[2]] });
    const std::size_t first = std::upper_bound(sorted.begin(), sorted.end(), lo) - sorted.begin();
    const std::size_t last =
      std::upper_bound(sorted.begin() + first, sorted.end(), hi) - sorted.begin();
    range[t] = { first, last };
    for (std::size_t p = first; p < last; ++p)
    {
      ++offset[p + 1];
    }
  }
  for (std::size_t p = 0; p < np; ++p)
  {
    offset[p + 1] += offset[p];
  }
  std::vector<std::uint32_t> candidates(offset[np]);
  {
    std::vector<std::size_t> fill(offset.begin(), offset.end() - 1);
    for (std::size_t t = 0; t < this->Mesh.Tris.size(); ++t)
    {
      for (std::size_t p = range[t].first; p < range[t].second; ++p)
      {
        candidates[fill[p]++] = std::uint32_t(t);
      }
    }
  }
  // Statistics per plane, summed afterwards: nothing is shared between the planes' threads.
  std::vector<BoundarySliceStatistics> perPlane(np);
  vtkSMPTools::For(0, vtkIdType(np), 1,
    [&](vtkIdType p0, vtkIdType p1)
    {
      for (vtkIdType p = p0; p < p1; ++p)
      {
        perPlane[p] = this->SliceWith(n, sorted[p], depth, g, candidates.data() + offset[p],
          offset[p + 1] - offset[p], out[order[p]], maxTriangles);
      }
    });
  BoundarySliceStatistics stats;
  for (const BoundarySliceStatistics& s : perPlane)
  {
    stats += s;
  }
  return stats;
}

int BoundarySlicer::Contours(
  const glm::dvec3& n, double d, std::vector<std::vector<glm::dvec3>>& loops) const
{
  loops.clear();
  if (!this->Built)
  {
    return 0;
  }
  std::vector<double> g;
  this->Depths(n, g);
  Contour c;
  BuildContour(this->Mesh, this->Refiner, d, g, nullptr, this->Mesh.Tris.size(), c);
  const double area = LoopsSignedArea2(c.X, c.Loops, n);
  for (const auto& loop : c.Loops)
  {
    std::vector<glm::dvec3> pts;
    for (int p : loop)
    {
      pts.push_back(c.X[p]);
    }
    if (area < 0.0)
    {
      std::reverse(pts.begin(), pts.end());
    }
    loops.push_back(std::move(pts));
  }
  return c.Dropped;
}

} // namespace curviflow
