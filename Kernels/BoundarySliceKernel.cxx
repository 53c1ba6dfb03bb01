// SPDX-License-Identifier: BSD-3-Clause
#include "BoundarySliceKernel.h"

#include "vtkCellArray.h"
#include "vtkContourTriangulator.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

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
/// Name of an edge (a < b) or of a vertex (a == b).
inline std::uint64_t Key(std::uint32_t a, std::uint32_t b)
{
  if (b < a)
  {
    std::swap(a, b);
  }
  return (std::uint64_t(a) << 32) | b;
}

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

/**
 * Newton iteration for the trilinear map of a cell with corners c from the start value in
 * @p r: true when |x(r) - x| <= 1e-12 times the cell diameter (r may lie outside the unit cube).
 * Stops early on a singular Jacobian or an iterate far from the cell.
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
  for (int it = 0; it < 12; ++it)
  {
    const glm::dvec3 f = TrilinearPoint(c, r) - x;
    if (glm::length(f) <= 1e-12 * diameter)
    {
      return true;
    }
    const glm::dmat3 m = TrilinearJacobian(c, r);
    const double det = glm::determinant(m);
    const double scale = glm::length(m[0]) * glm::length(m[1]) * glm::length(m[2]);
    if (!(std::abs(det) > 1e-12 * scale))
    {
      return false;
    }
    r -= glm::inverse(m) * f;
    if (!(glm::all(glm::lessThan(glm::abs(r - 0.5), glm::dvec3(8.0)))))
    {
      return false;
    }
  }
  return false;
}

/// A point in the slice plane.
struct Vec2
{
  double X, Y;
};

inline bool Same(const Vec2& a, const Vec2& b)
{
  return a.X == b.X && a.Y == b.Y;
}

/**
 * Sign of the orientation of (a, b, c): +1 counter-clockwise, -1 clockwise, 0 collinear. A
 * floating-point filter (Shewchuk's error bound) decides almost all cases; the rest are
 * recomputed in 113-bit arithmetic, where the differences and products of the doubles are exact
 * unless the coordinates differ by more than 2^60 in magnitude.
 */
int Orient(const Vec2& a, const Vec2& b, const Vec2& c)
{
  const double l = (a.X - c.X) * (b.Y - c.Y), r = (a.Y - c.Y) * (b.X - c.X);
  const double det = l - r, bound = 3.3306690738754716e-16 * (std::abs(l) + std::abs(r));
  if (det > bound)
  {
    return 1;
  }
  if (-det > bound)
  {
    return -1;
  }
#ifdef __SIZEOF_FLOAT128__
  using Wide = __float128;
#else
  using Wide = long double;
#endif
  const Wide w = (Wide(a.X) - Wide(c.X)) * (Wide(b.Y) - Wide(c.Y)) -
    (Wide(a.Y) - Wide(c.Y)) * (Wide(b.X) - Wide(c.X));
  return w > 0 ? 1 : (w < 0 ? -1 : 0);
}

/// Twice the signed area of a loop.
double LoopArea2(const std::vector<int>& loop, const std::vector<Vec2>& p)
{
  double a = 0.0;
  const Vec2& o = p[loop[0]];
  for (std::size_t k = 1; k + 1 < loop.size(); ++k)
  {
    const Vec2& b = p[loop[k]];
    const Vec2& c = p[loop[k + 1]];
    a += (b.X - o.X) * (c.Y - o.Y) - (b.Y - o.Y) * (c.X - o.X);
  }
  return a;
}

/// 1 when q is inside the loop, 0 outside, -1 on its boundary (crossing parity, exact).
int InsideLoop(const Vec2& q, const std::vector<int>& loop, const std::vector<Vec2>& p)
{
  bool in = false;
  for (std::size_t k = 0, n = loop.size(); k < n; ++k)
  {
    const Vec2& a = p[loop[k]];
    const Vec2& b = p[loop[(k + 1) % n]];
    if (Same(a, q))
    {
      return -1;
    }
    if ((a.Y > q.Y) != (b.Y > q.Y))
    {
      const int o = Orient(a, b, q);
      if (o == 0)
      {
        return -1;
      }
      if ((o > 0) == (b.Y > a.Y))
      {
        in = !in;
      }
    }
    else if (a.Y == q.Y && b.Y == q.Y && std::min(a.X, b.X) <= q.X && q.X <= std::max(a.X, b.X))
    {
      return -1;
    }
  }
  return in ? 1 : 0;
}

/// Shape quality of a triangle: 4 sqrt(3) area / (sum of squared edges), 1 when equilateral.
double Quality(const Vec2& a, const Vec2& b, const Vec2& c)
{
  const double area2 = (b.X - a.X) * (c.Y - a.Y) - (b.Y - a.Y) * (c.X - a.X);
  const double l2 = (b.X - a.X) * (b.X - a.X) + (b.Y - a.Y) * (b.Y - a.Y) +
    (c.X - b.X) * (c.X - b.X) + (c.Y - b.Y) * (c.Y - b.Y) + (a.X - c.X) * (a.X - c.X) +
    (a.Y - c.Y) * (a.Y - c.Y);
  return l2 > 0.0 ? 3.4641016151377546 * area2 / l2 : 0.0;
}

/**
 * Ear clipping of a counter-clockwise, weakly simple polygon (holes already bridged in, so
 * vertices may repeat), best-shaped ear first. An ear is a strictly convex vertex whose
 * triangle holds no other non-convex vertex (closed test, copies of its own corners excepted).
 * Collinear vertices and spikes are dropped when no ear is left. False when it had to clip a
 * vertex that is not an ear (self-intersecting input).
 */
bool ClipEars(
  const std::vector<int>& v, const std::vector<Vec2>& p, std::vector<std::array<int, 3>>& tris)
{
  const int n = int(v.size());
  if (n < 3)
  {
    return true;
  }
  std::vector<int> prv(n), nxt(n), state(n);
  std::vector<char> ear(n, 0);
  std::vector<double> quality(n, 0.0);
  for (int i = 0; i < n; ++i)
  {
    prv[i] = (i + n - 1) % n;
    nxt[i] = (i + 1) % n;
  }
  for (int i = 0; i < n; ++i)
  {
    state[i] = Orient(p[v[prv[i]]], p[v[i]], p[v[nxt[i]]]);
  }
  auto evaluate = [&](int i)
  {
    ear[i] = 0;
    if (state[i] <= 0)
    {
      return;
    }
    const Vec2& a = p[v[prv[i]]];
    const Vec2& b = p[v[i]];
    const Vec2& c = p[v[nxt[i]]];
    const double x0 = std::min({ a.X, b.X, c.X }), x1 = std::max({ a.X, b.X, c.X });
    const double y0 = std::min({ a.Y, b.Y, c.Y }), y1 = std::max({ a.Y, b.Y, c.Y });
    for (int j = nxt[nxt[i]]; j != prv[i]; j = nxt[j])
    {
      const Vec2& q = p[v[j]];
      if (state[j] > 0 || q.X < x0 || q.X > x1 || q.Y < y0 || q.Y > y1 || Same(q, a) ||
        Same(q, b) || Same(q, c))
      {
        continue;
      }
      if (Orient(a, b, q) >= 0 && Orient(b, c, q) >= 0 && Orient(c, a, q) >= 0)
      {
        return;
      }
    }
    ear[i] = 1;
    quality[i] = Quality(a, b, c);
  };
  int head = 0, m = n;
  auto remove = [&](int i)
  {
    nxt[prv[i]] = nxt[i];
    prv[nxt[i]] = prv[i];
    head = nxt[i];
    for (int j : { prv[i], nxt[i] })
    {
      state[j] = Orient(p[v[prv[j]]], p[v[j]], p[v[nxt[j]]]);
    }
    --m;
    if (m > 3)
    {
      evaluate(prv[i]);
      evaluate(nxt[i]);
    }
  };
  for (int i = 0; i < n; ++i)
  {
    evaluate(i);
  }
  bool ok = true;
  while (m > 3)
  {
    int best = -1;
    for (int pass = 0; pass < 2 && best < 0; ++pass)
    {
      int j = head;
      for (int k = 0; k < m; ++k, j = nxt[j])
      {
        if (pass == 1)
        {
          evaluate(j); // a vertex that became convex may have freed other ears
        }
        if (ear[j] && (best < 0 || quality[j] > quality[best]))
        {
          best = j;
        }
      }
    }
    if (best >= 0)
    {
      tris.push_back({ v[prv[best]], v[best], v[nxt[best]] });
      remove(best);
      continue;
    }
    // No ear: drop a collinear vertex or spike (no area), else clip a convex vertex anyway.
    int drop = -1, convex = -1;
    for (int j = head, k = 0; k < m; ++k, j = nxt[j])
    {
      if (state[j] == 0 && drop < 0)
      {
        drop = j;
      }
      if (state[j] > 0 && convex < 0)
      {
        convex = j;
      }
    }
    if (drop >= 0)
    {
      remove(drop);
    }
    else if (convex >= 0)
    {
      tris.push_back({ v[prv[convex]], v[convex], v[nxt[convex]] });
      remove(convex);
      ok = false;
    }
    else
    {
      return false;
    }
  }
  if (state[head] > 0)
  {
    tris.push_back({ v[prv[head]], v[head], v[nxt[head]] });
  }
  return ok;
}

/**
 * Triangulation of loops in the plane (2D points @p p): the nesting depth of each loop
 * (how many others contain it) makes it an outer boundary (even) or a hole (odd) of the
 * innermost loop containing it; outer loops are oriented counter-clockwise, holes clockwise,
 * holes are bridged into their outer loop from their rightmost vertex (Eberly, "Triangulation
 * by Ear Clipping"), and each resulting polygon is ear-clipped. False when a step failed.
 */
bool FillLoops(const std::vector<Vec2>& p, std::vector<std::vector<int>> loops,
  std::vector<std::array<int, 3>>& tris)
{
  bool ok = true;
  const std::size_t nl = loops.size();
  std::vector<double> area(nl);
  for (std::size_t l = 0; l < nl; ++l)
  {
    area[l] = LoopArea2(loops[l], p);
  }
  // Nesting, from a vertex of each loop that lies on no other loop.
  std::vector<int> depth(nl, 0), parent(nl, -1);
  for (std::size_t l = 0; l < nl; ++l)
  {
    if (area[l] == 0.0)
    {
      continue;
    }
    std::vector<int> inside(nl, 0);
    for (std::size_t k = 0; k < loops[l].size(); ++k)
    {
      bool clear = true;
      for (std::size_t o = 0; o < nl && clear; ++o)
      {
        if (o != l && area[o] != 0.0)
        {
          inside[o] = InsideLoop(p[loops[l][k]], loops[o], p);
          clear = inside[o] >= 0;
        }
      }
      if (clear)
      {
        break;
      }
    }
    for (std::size_t o = 0; o < nl; ++o)
    {
      if (o != l && inside[o] > 0)
      {
        ++depth[l];
        if (parent[l] < 0 || std::abs(area[o]) < std::abs(area[parent[l]]))
        {
          parent[l] = int(o);
        }
      }
    }
  }
  for (std::size_t l = 0; l < nl; ++l)
  {
    const bool hole = depth[l] % 2 == 1;
    if (area[l] != 0.0 && (area[l] > 0.0) == hole)
    {
      std::reverse(loops[l].begin(), loops[l].end());
    }
  }
  for (std::size_t l = 0; l < nl; ++l)
  {
    if (area[l] == 0.0 || depth[l] % 2 == 1)
    {
      continue;
    }
    // Holes of this loop, by decreasing largest x.
    std::vector<std::pair<double, std::size_t>> holes;
    for (std::size_t h = 0; h < nl; ++h)
    {
      if (area[h] != 0.0 && depth[h] % 2 == 1 && parent[h] == int(l))
      {
        double mx = -std::numeric_limits<double>::max();
        for (int q : loops[h])
        {
          mx = std::max(mx, p[q].X);
        }
        holes.emplace_back(mx, h);
      }
    }
    std::sort(
      holes.begin(), holes.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<int> poly = loops[l];
    for (const auto& hh : holes)
    {
      const std::vector<int>& hole = loops[hh.second];
      std::size_t im = 0;
      for (std::size_t k = 1; k < hole.size(); ++k)
      {
        if (p[hole[k]].X > p[hole[im]].X)
        {
          im = k;
        }
      }
      const Vec2 m = p[hole[im]];
      // Closest edge hit by the ray from m towards +x.
      double hit = std::numeric_limits<double>::max();
      std::size_t edge = poly.size();
      for (std::size_t k = 0; k < poly.size(); ++k)
      {
        const Vec2& a = p[poly[k]];
        const Vec2& b = p[poly[(k + 1) % poly.size()]];
        if ((a.Y > m.Y) == (b.Y > m.Y) && a.Y != m.Y && b.Y != m.Y)
        {
          continue;
        }
        double x;
        if (a.Y == b.Y)
        {
          x = std::min(a.X, b.X) >= m.X ? std::min(a.X, b.X) : std::max(a.X, b.X);
        }
        else
        {
          x = a.X + (m.Y - a.Y) * (b.X - a.X) / (b.Y - a.Y);
        }
        if (x >= m.X && x < hit)
        {
          hit = x;
          edge = k;
        }
      }
      if (edge == poly.size())
      {
        ok = false;
        continue;
      }
      // Candidate: the edge's end with the larger x, unless a non-convex vertex of the polygon
      // lies in the triangle (m, hit point, candidate): then the one closest in angle to +x.
      std::size_t best =
        p[poly[edge]].X >= p[poly[(edge + 1) % poly.size()]].X ? edge : (edge + 1) % poly.size();
      const Vec2 ip{ hit, m.Y };
      if (Same(p[poly[edge]], ip))
      {
        best = edge; // the ray hits a vertex
      }
      else if (Same(p[poly[(edge + 1) % poly.size()]], ip))
      {
        best = (edge + 1) % poly.size();
      }
      const Vec2 c0 = p[poly[best]];
      if (!Same(c0, ip))
      {
        const int side = Orient(m, ip, c0);
        double bestSlope = std::numeric_limits<double>::max(), bestDist = bestSlope;
        for (std::size_t k = 0; k < poly.size(); ++k)
        {
          const Vec2& q = p[poly[k]];
          const Vec2& qa = p[poly[(k + poly.size() - 1) % poly.size()]];
          const Vec2& qb = p[poly[(k + 1) % poly.size()]];
          if (Orient(qa, q, qb) > 0 || Same(q, c0))
          {
            continue;
          }
          if (Orient(m, ip, q) * side >= 0 && Orient(ip, c0, q) * side >= 0 &&
            Orient(c0, m, q) * side >= 0 && q.X > m.X)
          {
            const double slope = std::abs(q.Y - m.Y) / (q.X - m.X);
            const double dist = (q.X - m.X) * (q.X - m.X) + (q.Y - m.Y) * (q.Y - m.Y);
            if (slope < bestSlope || (slope == bestSlope && dist < bestDist))
            {
              bestSlope = slope;
              bestDist = dist;
              best = k;
            }
          }
        }
      }
      // Several copies of the vertex (earlier bridges): the one whose wedge holds m.
      for (std::size_t k = 0; k < poly.size(); ++k)
      {
        if (poly[k] != poly[best])
        {
          continue;
        }
        const Vec2& a = p[poly[(k + poly.size() - 1) % poly.size()]];
        const Vec2& q = p[poly[k]];
        const Vec2& b = p[poly[(k + 1) % poly.size()]];
        const bool in = Orient(a, q, b) > 0 ? (Orient(a, q, m) > 0 && Orient(q, b, m) > 0)
                                            : (Orient(a, q, m) > 0 || Orient(q, b, m) > 0);
        if (in)
        {
          best = k;
          break;
        }
      }
      std::vector<int> merged(poly.begin(), poly.begin() + best + 1);
      for (std::size_t k = 0; k <= hole.size(); ++k)
      {
        merged.push_back(hole[(im + k) % hole.size()]);
      }
      merged.insert(merged.end(), poly.begin() + best, poly.end());
      poly.swap(merged);
    }
    ok = ClipEars(poly, p, tris) && ok;
  }
  return ok;
}

/**
 * Lawson flips towards the constrained Delaunay triangulation: an edge shared by two triangles
 * (the loop edges have one) is flipped when the opposite vertex lies inside the circumcircle
 * and the quad is strictly convex (exact orientation), so ear-clipping slivers become
 * well-shaped triangles; the covered region does not change.
 */
void DelaunayFlips(const std::vector<Vec2>& p, std::vector<std::array<int, 3>>& tris)
{
  // Neighbour of each triangle edge (slot 3 t + e, edge t[e] -> t[e+1]), -1 on the loops.
  const int ns = 3 * int(tris.size());
  std::vector<int> nbr(ns, -1);
  {
    std::vector<std::pair<std::uint64_t, int>> half(ns);
    for (int sl = 0; sl < ns; ++sl)
    {
      const auto& t = tris[sl / 3];
      half[sl] = { Key(std::uint32_t(t[sl % 3]), std::uint32_t(t[(sl % 3 + 1) % 3])), sl };
    }
    std::sort(half.begin(), half.end());
    for (std::size_t k = 0; k + 1 < half.size(); ++k)
    {
      const bool pair = half[k].first == half[k + 1].first &&
        (k + 2 == half.size() || half[k + 2].first != half[k].first) &&
        (k == 0 || half[k - 1].first != half[k].first);
      const int s0 = half[k].second, s1 = half[k + 1].second;
      if (pair && tris[s0 / 3][s0 % 3] == tris[s1 / 3][(s1 % 3 + 1) % 3])
      {
        nbr[s0] = s1;
        nbr[s1] = s0;
      }
    }
  }
  auto link = [&](int a, int b)
  {
    nbr[a] = b;
    if (b >= 0)
    {
      nbr[b] = a;
    }
  };
  std::vector<int> stack;
  for (int sl = ns - 1; sl >= 0; --sl)
  {
    if (nbr[sl] > sl)
    {
      stack.push_back(sl);
    }
  }
  std::size_t budget = 50 * tris.size() + 100;
  while (!stack.empty() && budget-- > 0)
  {
    const int s1 = stack.back();
    stack.pop_back();
    const int s2 = nbr[s1];
    if (s2 < 0)
    {
      continue;
    }
    const int t1 = s1 / 3, e1 = s1 % 3, t2 = s2 / 3, e2 = s2 % 3;
    const int a = tris[t1][e1], b = tris[t1][(e1 + 1) % 3], c = tris[t1][(e1 + 2) % 3];
    const int d = tris[t2][(e2 + 2) % 3];
    const Vec2 &pa = p[a], &pb = p[b], &pc = p[c], &pd = p[d];
    if (Orient(pa, pd, pc) <= 0 || Orient(pd, pb, pc) <= 0)
    {
      continue;
    }
    const double adx = pa.X - pd.X, ady = pa.Y - pd.Y, bdx = pb.X - pd.X, bdy = pb.Y - pd.Y;
    const double cdx = pc.X - pd.X, cdy = pc.Y - pd.Y;
    const double al = adx * adx + ady * ady, bl = bdx * bdx + bdy * bdy, cl = cdx * cdx + cdy * cdy;
    const double det =
      al * (bdx * cdy - cdx * bdy) + bl * (cdx * ady - adx * cdy) + cl * (adx * bdy - bdx * ady);
    const double scale = al * std::abs(bdx * cdy - cdx * bdy) +
      bl * std::abs(cdx * ady - adx * cdy) + cl * std::abs(adx * bdy - bdx * ady);
    if (!(det > 1e-10 * scale))
    {
      continue;
    }
    // (a, b, c) + (b, a, d) -> (a, d, c) + (d, b, c).
    const int nbc = nbr[3 * t1 + (e1 + 1) % 3], nca = nbr[3 * t1 + (e1 + 2) % 3];
    const int nad = nbr[3 * t2 + (e2 + 1) % 3], ndb = nbr[3 * t2 + (e2 + 2) % 3];
    tris[t1] = { a, d, c };
    tris[t2] = { d, b, c };
    link(3 * t1, nad);
    link(3 * t1 + 1, 3 * t2 + 2);
    link(3 * t1 + 2, nca);
    link(3 * t2, ndb);
    link(3 * t2 + 1, nbc);
    for (int sl : { 3 * t1, 3 * t1 + 2, 3 * t2, 3 * t2 + 1 })
    {
      stack.push_back(sl);
    }
  }
}

/// Parity of the permutation that sorts (a, b, c) (all distinct): true for an even one.
bool EvenOrder(std::uint32_t a, std::uint32_t b, std::uint32_t c)
{
  return (a < b && b < c) || (b < c && c < a) || (c < a && a < b);
}
}

/// Per-plane work: contour points (x and xi) and the closed loops through them.
struct BoundarySlicer::Contour
{
  std::vector<glm::dvec3> X, Xi;
  std::vector<std::vector<int>> Loops;
  int Dropped = 0;
};

glm::dvec3 BoundarySlicer::Unwrap(glm::dvec3 v, const glm::dvec3& ref) const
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

bool BoundarySlicer::Build(const StructuredGrid& grid)
{
  *this = BoundarySlicer();
  if (!grid.Points || grid.Dims[0] < 2 || grid.Dims[1] < 2 || grid.Dims[2] < 2)
  {
    return false;
  }
  StructuredCellLocator locator;
  if (!locator.Build(grid))
  {
    return false;
  }
  const int* dims = grid.Dims;
  double period[3];
  for (int a = 0; a < 3; ++a)
  {
    period[a] = (grid.Periodic[a] && dims[a] >= 3) ? double(dims[a] - 1) : 0.0;
  }

  // Boundary nodes (the seam plane of a periodic axis is plane 0) and face quads, corners in
  // outward order with the diagonal from corner 0 (lowest i,j,k) to corner 2 (highest).
  struct Quad
  {
    std::uint32_t V[4];
    glm::dvec3 Xi[4];
  };
  std::unordered_map<std::int64_t, std::uint32_t> vertexOfNode;
  std::vector<glm::dvec3> vx;
  std::vector<Quad> quads;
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

  // Merge coincident vertices: quantise to cells of the tolerance, compare within 27 cells.
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (const glm::dvec3& p : vx)
  {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const double tol = vx.empty() ? 0.0 : 1e-10 * glm::length(hi - lo);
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
  std::vector<std::uint32_t> merged(vx.size());
  for (std::size_t i = 0; i < vx.size(); ++i)
  {
    const std::uint32_t root = sets.Find(std::uint32_t(i));
    if (root == i)
    {
      merged[i] = std::uint32_t(this->VX.size());
      this->VX.push_back(vx[i]);
    }
    else
    {
      merged[i] = merged[root]; // root < i: already numbered
    }
  }
  for (Quad& q : quads)
  {
    for (std::uint32_t& v : q.V)
    {
      v = merged[v];
    }
  }

  // Coincident quads (same 4 distinct vertices, e.g. both sides of a cut) cancel in pairs: their
  // diagonals differ, so their triangles would not.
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

  // Triangles; collapsed ones (a repeated vertex) are dropped.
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
  // Coincident triangles of opposite orientation cancel in pairs.
  std::vector<char> keep(tris.size(), 1);
  {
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
  }
  for (std::size_t i = 0; i < tris.size(); ++i)
  {
    if (keep[i])
    {
      this->Tris.push_back(tris[i]);
    }
  }

  // Edges not shared by exactly one pair of opposite half-edges.
  {
    std::vector<std::pair<std::uint64_t, int>> half;
    half.reserve(3 * this->Tris.size());
    for (const BoundaryTriangle& t : this->Tris)
    {
      for (int e = 0; e < 3; ++e)
      {
        const std::uint32_t a = t.V[e], b = t.V[(e + 1) % 3];
        half.emplace_back(Key(a, b), a < b ? 1 : -1);
      }
    }
    std::sort(half.begin(), half.end());
    for (std::size_t s = 0; s < half.size();)
    {
      std::size_t e = s;
      int up = 0, down = 0;
      while (e < half.size() && half[e].first == half[s].first)
      {
        (half[e].second > 0 ? up : down)++;
        ++e;
      }
      this->OpenEdges += !(up == 1 && down == 1);
      s = e;
    }
  }

  this->Grid = grid;
  this->Locator = locator;
  for (int a = 0; a < 3; ++a)
  {
    this->Period[a] = period[a];
  }
  this->Built = true;
  return true;
}

void BoundarySlicer::Depths(const glm::dvec3& n, std::vector<double>& g) const
{
  g.resize(this->VX.size());
  for (std::size_t v = 0; v < this->VX.size(); ++v)
  {
    g[v] = glm::dot(n, this->VX[v]);
  }
}

void BoundarySlicer::BuildContour(double d, const std::vector<double>& g,
  const std::uint32_t* candidates, std::size_t count, Contour& c) const
{
  c.X.clear();
  c.Xi.clear();
  c.Loops.clear();
  c.Dropped = 0;
  std::unordered_map<std::uint64_t, int> pointOf;
  pointOf.reserve(2 * std::min<std::size_t>(count, 1 << 16));
  std::vector<std::pair<int, int>> segments;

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
    key = on >= 0 ? Key(t.V[on], t.V[on]) : Key(t.V[p], t.V[q]);
    auto it = pointOf.emplace(key, int(c.X.size()));
    if (it.second)
    {
      if (on >= 0)
      {
        c.X.push_back(this->VX[t.V[on]]);
        c.Xi.push_back(t.Xi[on]);
      }
      else
      {
        if (t.V[q] < t.V[p])
        {
          std::swap(p, q);
        }
        const double s = f[p] / (f[p] - f[q]);
        const glm::dvec3& x0 = this->VX[t.V[p]];
        const glm::dvec3& x1 = this->VX[t.V[q]];
        const glm::dvec3 xi1 = this->Unwrap(t.Xi[q], t.Xi[p]);
        c.X.push_back(x0 + s * (x1 - x0));
        c.Xi.push_back(t.Xi[p] + s * (xi1 - t.Xi[p]));
      }
    }
    return it.first->second;
  };

  for (std::size_t m = 0; m < count; ++m)
  {
    const BoundaryTriangle& t = this->Tris[candidates ? candidates[m] : m];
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
  if (segments.empty())
  {
    return;
  }

  // Chain the segments. Chains are started at points with more outgoing than incoming
  // segments first (the heads of open chains: dropped, one count each), then anywhere.
  const std::size_t np = c.X.size();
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

bool BoundarySlicer::LocateNear(const glm::dvec3& x, const glm::dvec3& guess, glm::dvec3& xi) const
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
  // points at (up to 4 cells per axis and step when Newton converged outside, else one).
  const double e = 1e-6;
  std::int64_t visited[24];
  for (int step = 0; step < 24; ++step)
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
        delta = std::max(-4, int(std::floor(r[a])));
      }
      else if (r[a] > 1.0 + e)
      {
        delta = std::min(4, int(std::floor(r[a])));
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
        if (glm::all(glm::lessThanEqual(glm::abs(r - inside), glm::dvec3(0.1))))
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

void BoundarySlicer::SplitEdge(const glm::dvec3& x0, const glm::dvec3& x1, const glm::dvec3& xi0,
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
  for (int it = 0; it < 3; ++it)
  {
    const double f = glm::length(xi - xi0) - glm::length(xi1 - xi);
    if (!(std::abs(f) > 0.05 * len))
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
    const double sn = std::max(0.1, std::min(0.9, sl - fl * (sh - sl) / (fh - fl)));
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

void BoundarySlicer::SliceWith(const glm::dvec3& n, double d, int depth,
  const std::vector<double>& g, const std::uint32_t* candidates, std::size_t count,
  SliceTriangles& out) const
{
  Contour c;
  this->BuildContour(d, g, candidates, count, c);
  this->Dropped.Value += c.Dropped;
  if (c.Loops.empty())
  {
    return;
  }
  const double len = glm::length(n);
  if (!(len > 0.0) || !std::isfinite(len))
  {
    return;
  }
  const glm::dvec3 nu = n / len;

  // Orient the loops so that the enclosed area is positive about n.
  double area = 0.0;
  for (const auto& loop : c.Loops)
  {
    const glm::dvec3& o = c.X[loop[0]];
    for (std::size_t k = 1; k + 1 < loop.size(); ++k)
    {
      area += glm::dot(nu, glm::cross(c.X[loop[k]] - o, c.X[loop[k + 1]] - o));
    }
  }
  const bool flip = area < 0.0;

  // Fill with holes: own ear clipping in plane coordinates; vtkContourTriangulator when that
  // does not cover the loops' area exactly (self-intersecting loops of folded grids).
  std::vector<glm::dvec3> X = std::move(c.X), Xi = std::move(c.Xi);
  std::vector<std::array<int, 3>> tris;
  const glm::dvec3 pu =
    glm::normalize(std::abs(nu.x) < 0.6 ? glm::cross(nu, glm::dvec3(1.0, 0.0, 0.0))
                                        : glm::cross(nu, glm::dvec3(0.0, 1.0, 0.0)));
  const glm::dvec3 pv = glm::cross(nu, pu); // plane coordinates along pu, pv
  auto coverage = [&](const std::vector<std::array<int, 3>>& t)
  {
    double a = 0.0;
    for (const auto& tri : t)
    {
      a += std::abs(glm::dot(nu, glm::cross(X[tri[1]] - X[tri[0]], X[tri[2]] - X[tri[0]])));
    }
    return std::abs(a - std::abs(area));
  };
  {
    const glm::dvec3 o = X[c.Loops[0][0]];
    std::vector<Vec2> p(X.size());
    for (std::size_t k = 0; k < X.size(); ++k)
    {
      p[k] = Vec2{ glm::dot(X[k] - o, pu), glm::dot(X[k] - o, pv) };
    }
    if (FillLoops(p, c.Loops, tris))
    {
      DelaunayFlips(p, tris);
    }
  }
  double miss = coverage(tris);
  if (!(miss <= 1e-12 * std::abs(area)))
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(vtkIdType(X.size()));
    for (std::size_t k = 0; k < X.size(); ++k)
    {
      points->SetPoint(vtkIdType(k), X[k].x, X[k].y, X[k].z);
    }
    vtkNew<vtkCellArray> lines;
    std::vector<vtkIdType> ids;
    for (const auto& loop : c.Loops)
    {
      ids.assign(loop.begin(), loop.end());
      if (flip)
      {
        std::reverse(ids.begin(), ids.end());
      }
      ids.push_back(ids.front());
      lines->InsertNextCell(vtkIdType(ids.size()), ids.data());
    }
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetLines(lines);
    vtkNew<vtkCellArray> fill;
    double normal[3] = { nu.x, nu.y, nu.z };
    vtkContourTriangulator::TriangulateContours(poly, 0, lines->GetNumberOfCells(), fill, normal);
    std::vector<std::array<int, 3>> other;
    vtkIdType npts;
    const vtkIdType* pts;
    for (fill->InitTraversal(); fill->GetNextCell(npts, pts);)
    {
      for (vtkIdType k = 1; k + 1 < npts; ++k)
      {
        other.push_back({ int(pts[0]), int(pts[k]), int(pts[k + 1]) });
      }
    }
    const double otherMiss = coverage(other);
    if (otherMiss < miss)
    {
      tris.swap(other);
      miss = otherMiss;
    }
    if (!(miss <= 1e-9 * std::abs(area)))
    {
      ++this->Failed.Value;
    }
  }
  tris.erase(
    std::remove_if(tris.begin(), tris.end(),
      [](const std::array<int, 3>& t) { return t[0] == t[1] || t[1] == t[2] || t[2] == t[0]; }),
    tris.end());

  // Refinement: level l splits the edges longer than h0 / 2^l in P-Space or k0 / 2^l in
  // C-Space (h0, k0: the longest edge of the fill), at the point that halves their C-Space
  // length; the new points are cached per edge, so both triangles of an edge share them.
  depth = std::max(0, std::min(depth, 10));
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
    const double h = std::ldexp(h0, -level), k = std::ldexp(k0, -level);
    const double h2 = h * h, k2 = k * k, tiny2 = 1e-18 * h0 * h0;
    midpoints.clear();
    refined.clear();
    auto midpoint = [&](int a, int b) -> int
    {
      const glm::dvec3 dx = X[b] - X[a];
      const glm::dvec3 dxi = this->Unwrap(Xi[b], Xi[a]) - Xi[a];
      const double lx = glm::dot(dx, dx);
      if (!(lx > h2) && !(lx > tiny2 && glm::dot(dxi, dxi) > k2))
      {
        return -1;
      }
      auto it = midpoints.emplace(Key(std::uint32_t(a), std::uint32_t(b)), int(X.size()));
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
      int m[3]; // midpoint of edge (t[e], t[e+1]) or -1
      int split = 0;
      for (int e = 0; e < 3; ++e)
      {
        m[e] = midpoint(t[e], t[(e + 1) % 3]);
        split += m[e] >= 0;
      }
      if (split == 0)
      {
        refined.push_back(t);
      }
      else if (split == 3)
      {
        refined.push_back({ t[0], m[0], m[2] });
        refined.push_back({ t[1], m[1], m[0] });
        refined.push_back({ t[2], m[2], m[1] });
        refined.push_back({ m[0], m[1], m[2] });
      }
      else if (split == 1)
      {
        const int e = m[0] >= 0 ? 0 : (m[1] >= 0 ? 1 : 2);
        const int a = t[e], b = t[(e + 1) % 3], o = t[(e + 2) % 3];
        refined.push_back({ a, m[e], o });
        refined.push_back({ m[e], b, o });
      }
      else
      {
        // Rotate so that edge (v2, v0) is the unsplit one: corners v0, v1, v2, midpoints
        // m01, m12; corner triangle (m01, v1, m12) and quad (v0, m01, m12, v2).
        const int u = m[0] < 0 ? 0 : (m[1] < 0 ? 1 : 2); // unsplit edge (t[u], t[u+1])
        const int v0 = t[(u + 1) % 3], v1 = t[(u + 2) % 3], v2 = t[u];
        const int m01 = m[(u + 1) % 3], m12 = m[(u + 2) % 3];
        refined.push_back({ m01, v1, m12 });
        const double d0 = glm::length(X[m12] - X[v0]), d1 = glm::length(X[v2] - X[m01]);
        if (d0 <= d1)
        {
          refined.push_back({ v0, m01, m12 });
          refined.push_back({ v0, m12, v2 });
        }
        else
        {
          refined.push_back({ v0, m01, v2 });
          refined.push_back({ m01, m12, v2 });
        }
      }
    }
    tris.swap(refined);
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
      out.Xi.push_back(this->Unwrap(Xi[t[v]], xi0));
    }
  }
}

void BoundarySlicer::Slice(const glm::dvec3& n, double d, int depth, SliceTriangles& out) const
{
  if (!this->Built)
  {
    return;
  }
  std::vector<double> g;
  this->Depths(n, g);
  this->SliceWith(n, d, depth, g, nullptr, this->Tris.size(), out);
}

void BoundarySlicer::SliceAll(const glm::dvec3& n, const std::vector<double>& d, int depth,
  std::vector<SliceTriangles>& out) const
{
  out.assign(d.size(), SliceTriangles());
  this->Dropped.Value = 0;
  this->Failed.Value = 0;
  if (!this->Built || d.empty())
  {
    return;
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
  std::vector<std::pair<std::size_t, std::size_t>> range(this->Tris.size());
  for (std::size_t t = 0; t < this->Tris.size(); ++t)
  {
    const std::uint32_t* v = this->Tris[t].V;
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
    for (std::size_t t = 0; t < this->Tris.size(); ++t)
    {
      for (std::size_t p = range[t].first; p < range[t].second; ++p)
      {
        candidates[fill[p]++] = std::uint32_t(t);
      }
    }
  }
  vtkSMPTools::For(0, vtkIdType(np), 1,
    [&](vtkIdType p0, vtkIdType p1)
    {
      for (vtkIdType p = p0; p < p1; ++p)
      {
        this->SliceWith(n, sorted[p], depth, g, candidates.data() + offset[p],
          offset[p + 1] - offset[p], out[order[p]]);
      }
    });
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
  this->BuildContour(d, g, nullptr, this->Tris.size(), c);
  double area = 0.0;
  for (const auto& loop : c.Loops)
  {
    const glm::dvec3& o = c.X[loop[0]];
    for (std::size_t k = 1; k + 1 < loop.size(); ++k)
    {
      area += glm::dot(n, glm::cross(c.X[loop[k]] - o, c.X[loop[k + 1]] - o));
    }
  }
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
