// SPDX-License-Identifier: BSD-3-Clause
#include "BoundaryRefinement.h"

#include "BoundaryMesh.h" // for EdgeKey

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>

namespace curviflow
{

namespace
{
/// CellNewton: at most this many iterations ...
constexpr int NewtonIterations = 12;
/// ... converged when |x(r) - x| is at most this times the cell diameter ...
constexpr double NewtonTolerance = 1e-12;
/// ... stopped when |det J| is at most this times the product of its column lengths ...
constexpr double SingularJacobian = 1e-12;
/// ... or when an iterate leaves the box |r - 0.5| < NewtonReach (max norm).
constexpr double NewtonReach = 8.0;

/// LocateNear: local coordinates within this of the unit cube count as inside the cell ...
constexpr double InsideTolerance = 1e-6;
/// ... the walk visits at most this many cells ...
constexpr int MaxWalkSteps = 24;
/// ... moving at most this many cells per axis and step (after a converged Newton iteration).
constexpr int MaxWalkJump = 4;

/// Refine: edges shorter than sqrt(ShortEdge2) h0 in P-Space are not split for their C-Space
/// length (h0: the longest edge of the fill).
constexpr double ShortEdge2 = 1e-18;

/**
 * Newton iteration for the trilinear map of a cell with corners c from the start value in
 * @p r: true when |x(r) - x| <= NewtonTolerance times the cell diameter (r may lie outside the
 * unit cube). Stops early on a singular Jacobian or an iterate far from the cell.
 */
bool CellNewton(const glm::dvec3 c[8], const glm::dvec3& x, glm::dvec3& r)
{
  double diameter = 0.0;
  for (int b = 0; b < 4; ++b)
  {
    diameter = std::max(diameter, glm::length(c[b] - c[7 - b]));
  }
  if (!(diameter > 0.0))
  {
    return false;
  }
  for (int it = 0; it < NewtonIterations; ++it)
  {
    const glm::dvec3 f = TrilinearPoint(c, r) - x;
    if (glm::length(f) <= NewtonTolerance * diameter)
    {
      return true;
    }
    const glm::dmat3 m = TrilinearJacobian(c, r);
    const double det = glm::determinant(m);
    const double scale = glm::length(m[0]) * glm::length(m[1]) * glm::length(m[2]);
    if (!(std::abs(det) > SingularJacobian * scale))
    {
      return false;
    }
    r -= glm::inverse(m) * f;
    if (!(glm::all(glm::lessThan(glm::abs(r - 0.5), glm::dvec3(NewtonReach)))))
    {
      return false;
    }
  }
  return false;
}

/**
 * Re-triangulation of triangle @p t by the split points @p m of its edges (m[e] on edge
 * (t[e], t[e+1]), -1 when not split), appended to @p out: 1 split edge: 2 triangles, 2: the
 * corner triangle and the remaining quad along its shorter diagonal, 3: 4 triangles.
 */
void SplitTriangle(const std::array<int, 3>& t, const int m[3], const std::vector<glm::dvec3>& X,
  std::vector<std::array<int, 3>>& out)
{
  const int split = (m[0] >= 0) + (m[1] >= 0) + (m[2] >= 0);
  if (split == 0)
  {
    out.push_back(t);
  }
  else if (split == 3)
  {
    out.push_back({ t[0], m[0], m[2] });
    out.push_back({ t[1], m[1], m[0] });
    out.push_back({ t[2], m[2], m[1] });
    out.push_back({ m[0], m[1], m[2] });
  }
  else if (split == 1)
  {
    const int e = m[0] >= 0 ? 0 : (m[1] >= 0 ? 1 : 2);
    const int a = t[e], b = t[(e + 1) % 3], o = t[(e + 2) % 3];
    out.push_back({ a, m[e], o });
    out.push_back({ m[e], b, o });
  }
  else
  {
    // Rotate so that edge (v2, v0) is the unsplit one: corners v0, v1, v2, midpoints
    // m01, m12; corner triangle (m01, v1, m12) and quad (v0, m01, m12, v2).
    const int u = m[0] < 0 ? 0 : (m[1] < 0 ? 1 : 2); // unsplit edge (t[u], t[u+1])
    const int v0 = t[(u + 1) % 3], v1 = t[(u + 2) % 3], v2 = t[u];
    const int m01 = m[(u + 1) % 3], m12 = m[(u + 2) % 3];
    out.push_back({ m01, v1, m12 });
    const double d0 = glm::length(X[m12] - X[v0]), d1 = glm::length(X[v2] - X[m01]);
    if (d0 <= d1)
    {
      out.push_back({ v0, m01, m12 });
      out.push_back({ v0, m12, v2 });
    }
    else
    {
      out.push_back({ v0, m01, v2 });
      out.push_back({ m01, m12, v2 });
    }
  }
}
} // namespace

bool BoundaryRefiner::Build(const StructuredGrid& grid, const double period[3])
{
  *this = BoundaryRefiner();
  StructuredCellLocator locator;
  if (!locator.Build(grid))
  {
    return false;
  }
  this->Grid = grid;
  this->Locator = std::move(locator);
  for (int a = 0; a < 3; ++a)
  {
    this->Period[a] = period[a];
  }
  return true;
}

glm::dvec3 BoundaryRefiner::Unwrap(glm::dvec3 v, const glm::dvec3& ref) const
{
  for (int a = 0; a < 3; ++a)
  {
    const double p = this->Period[a];
    if (p > 0.0)
    {
      v[a] += p * std::round((ref[a] - v[a]) / p);
    }
  }
  return v;
}

bool BoundaryRefiner::LocateNear(const glm::dvec3& x, const glm::dvec3& guess, glm::dvec3& xi) const
{
  const StructuredGrid& g = this->Grid;
  int c[3];
  glm::dvec3 start; // the guess within its cell
  for (int a = 0; a < 3; ++a)
  {
    double v = guess[a];
    if (this->Period[a] > 0.0)
    {
      v -= this->Period[a] * std::floor(v / this->Period[a]);
    }
    c[a] = std::isfinite(v) ? std::max(0, std::min(g.Dims[a] - 2, int(std::floor(v)))) : 0;
    start[a] = std::isfinite(v) ? std::max(0.0, std::min(1.0, v - c[a])) : 0.5;
  }
  // Walk from the guessed cell: a few Newton steps per cell, then on to the cell the iterate
  // points at (up to MaxWalkJump cells per axis and step when Newton converged outside, else
  // one).
  const double e = InsideTolerance;
  std::int64_t visited[MaxWalkSteps];
  for (int step = 0; step < MaxWalkSteps; ++step)
  {
    const std::int64_t id = g.NodeIndex(c[0], c[1], c[2]);
    if (std::find(visited, visited + step, id) != visited + step)
    {
      break; // a cycle (folded cells)
    }
    visited[step] = id;
    glm::dvec3 corners[8];
    for (int b = 0; b < 8; ++b)
    {
      corners[b] =
        g.Point(g.NodeIndex(c[0] + (b & 1), c[1] + ((b >> 1) & 1), c[2] + ((b >> 2) & 1)));
    }
    // Start from the guess in the first cell, from the centre in the others.
    glm::dvec3 r = step == 0 ? start : glm::dvec3(0.5);
    const bool converged = CellNewton(corners, x, r);
    const glm::dvec3 inside = glm::clamp(r, glm::dvec3(0.0), glm::dvec3(1.0));
    if (converged && glm::all(glm::lessThanEqual(glm::abs(r - inside), glm::dvec3(e))))
    {
      xi = this->Unwrap(glm::dvec3(c[0], c[1], c[2]) + inside, guess);
      return true;
    }
    bool moved = false, blocked = false;
    for (int a = 0; a < 3; ++a)
    {
      int delta = 0;
      if (r[a] < -e)
      {
        delta = std::max(-MaxWalkJump, int(std::floor(r[a])));
      }
      else if (r[a] > 1.0 + e)
      {
        delta = std::min(MaxWalkJump, int(std::floor(r[a])));
      }
      if (!converged)
      {
        delta = std::max(-1, std::min(1, delta));
      }
      if (delta == 0)
      {
        continue;
      }
      int t = c[a] + delta;
      if (this->Period[a] > 0.0)
      {
        const int cellsA = g.Dims[a] - 1;
        t = ((t % cellsA) + cellsA) % cellsA;
      }
      t = std::max(0, std::min(g.Dims[a] - 2, t));
      if (t == c[a])
      {
        blocked = true;
        continue;
      }
      c[a] = t;
      moved = true;
    }
    if (!moved)
    {
      // Converged just outside a boundary face of the grid (a curved boundary face bulges
      // between its chords, round-off): its projection onto the face; farther out: outside.
      if (converged && blocked)
      {
        if (glm::all(glm::lessThanEqual(glm::abs(r - inside), glm::dvec3(FaceReach))))
        {
          xi = this->Unwrap(glm::dvec3(c[0], c[1], c[2]) + inside, guess);
          return true;
        }
        return false;
      }
      break;
    }
  }
  if (this->Locator.Locate(x, xi))
  {
    xi = this->Unwrap(xi, guess);
    return true;
  }
  return false;
}

void BoundaryRefiner::SplitEdge(const glm::dvec3& x0, const glm::dvec3& x1, const glm::dvec3& xi0,
  const glm::dvec3& xi1, glm::dvec3& x, glm::dvec3& xi) const
{
  x = 0.5 * (x0 + x1);
  const glm::dvec3 guess = 0.5 * (xi0 + xi1);
  if (!this->LocateNear(x, guess, xi))
  {
    xi = guess;
    return;
  }
  // Regula falsi on f(s) = |xi(s) - xi0| - |xi1 - xi(s)|, f(0) = -len, f(1) = len.
  const double len = glm::length(xi1 - xi0);
  double s = 0.5, sl = 0.0, sh = 1.0, fl = -len, fh = len;
  for (int it = 0; it < RegulaFalsiSteps; ++it)
  {
    const double f = glm::length(xi - xi0) - glm::length(xi1 - xi);
    if (!(std::abs(f) > SplitBalance * len))
    {
      break;
    }
    if (f < 0.0)
    {
      sl = s;
      fl = f;
    }
    else
    {
      sh = s;
      fh = f;
    }
    const double sn = std::max(SplitMin, std::min(1.0 - SplitMin, sl - fl * (sh - sl) / (fh - fl)));
    glm::dvec3 xn = x0 + sn * (x1 - x0), xin;
    if (!(sn != s) || !this->LocateNear(xn, xi0 + sn * (xi1 - xi0), xin))
    {
      break;
    }
    s = sn;
    x = xn;
    xi = xin;
  }
}

int BoundaryRefiner::Refine(int depth, std::vector<glm::dvec3>& X, std::vector<glm::dvec3>& Xi,
  std::vector<std::array<int, 3>>& tris, std::size_t maxTriangles) const
{
  depth = std::max(0, std::min(depth, MaxRefinementDepth));
  double h0 = 0.0, k0 = 0.0;
  for (const auto& t : tris)
  {
    for (int e = 0; e < 3; ++e)
    {
      const int a = t[e], b = t[(e + 1) % 3];
      h0 = std::max(h0, glm::length(X[b] - X[a]));
      k0 = std::max(k0, glm::length(this->Unwrap(Xi[b], Xi[a]) - Xi[a]));
    }
  }
  std::unordered_map<std::uint64_t, int> midpoints;
  std::vector<std::array<int, 3>> refined;
  for (int level = 1; level <= depth && h0 > 0.0; ++level)
  {
    const std::size_t points = X.size();
    const double h = std::ldexp(h0, -level), k = std::ldexp(k0, -level);
    const double h2 = h * h, k2 = k * k, tiny2 = ShortEdge2 * h0 * h0;
    midpoints.clear();
    refined.clear();
    // The split point of edge (a, b), shared by both its triangles; -1 when it stays whole.
    auto midpoint = [&](int a, int b) -> int
    {
      const glm::dvec3 dx = X[b] - X[a];
      const glm::dvec3 dxi = this->Unwrap(Xi[b], Xi[a]) - Xi[a];
      const double lx = glm::dot(dx, dx);
      if (!(lx > h2) && !(lx > tiny2 && glm::dot(dxi, dxi) > k2))
      {
        return -1;
      }
      auto it = midpoints.emplace(EdgeKey(std::uint32_t(a), std::uint32_t(b)), int(X.size()));
      if (it.second)
      {
        const int lo = std::min(a, b), hi = std::max(a, b);
        glm::dvec3 x, xi;
        this->SplitEdge(X[lo], X[hi], Xi[lo], this->Unwrap(Xi[hi], Xi[lo]), x, xi);
        X.push_back(x);
        Xi.push_back(xi);
      }
      return it.first->second;
    };
    for (const auto& t : tris)
    {
      int m[3];
      for (int e = 0; e < 3; ++e)
      {
        m[e] = midpoint(t[e], t[(e + 1) % 3]);
      }
      SplitTriangle(t, m, X, refined);
    }
    if (refined.size() > maxTriangles)
    {
      X.resize(points); // (the level's split points)
      Xi.resize(points);
      return depth - level + 1;
    }
    tris.swap(refined);
  }
  return 0;
}

} // namespace curviflow
