// SPDX-License-Identifier: BSD-3-Clause
#include "PlanarPolygonFill.h"

#include "vtkCellArray.h"
#include "vtkContourTriangulator.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace curviflow
{

namespace
{
/// Shewchuk's error bound (3 + 16 eps) eps of the floating-point orientation determinant
/// relative to the sum of the magnitudes of its two products (eps = 2^-53).
constexpr double OrientErrorBound = 3.3306690738754716e-16;

/// 2 sqrt(3): makes Quality 1 for an equilateral triangle (from twice its area).
constexpr double EquilateralQualityScale = 3.4641016151377546;

/// A circumcircle test whose determinant is not above this times the sum of the magnitudes of
/// its terms counts as "not inside" (no flip): round-off cannot make flips cycle.
constexpr double InCircleTolerance = 1e-10;

/// DelaunayFlips stops after this many flip tests per triangle (plus FlipBudgetBase).
constexpr std::size_t FlipBudgetPerTriangle = 50;
constexpr std::size_t FlipBudgetBase = 100;

/// The plane's first axis is unitNormal x e_x unless |unitNormal.x| reaches this (then x e_y),
/// so that the cross product is never short.
constexpr double PlaneAxisLimit = 0.6;

/// Name of an undirected edge (a, b): the two ids packed, smaller first.
inline std::uint64_t EdgeKey(std::uint32_t a, std::uint32_t b)
{
  if (b < a)
  {
    std::swap(a, b);
  }
  return (std::uint64_t(a) << 32) | b;
}

/// Shape quality of a triangle: 4 sqrt(3) area / (sum of squared edges), 1 when equilateral.
double Quality(const Vec2& a, const Vec2& b, const Vec2& c)
{
  const double area2 = (b.X - a.X) * (c.Y - a.Y) - (b.Y - a.Y) * (c.X - a.X);
  const double l2 = (b.X - a.X) * (b.X - a.X) + (b.Y - a.Y) * (b.Y - a.Y) +
    (c.X - b.X) * (c.X - b.X) + (c.Y - b.Y) * (c.Y - b.Y) + (a.X - c.X) * (a.X - c.X) +
    (a.Y - c.Y) * (a.Y - c.Y);
  return l2 > 0.0 ? EquilateralQualityScale * area2 / l2 : 0.0;
}

/// The polygon that ClipEars has left: a doubly linked list over the positions in V, with the
/// orientation at each vertex and whether it is an ear (with the ear's shape quality).
struct EarClipper
{
  const std::vector<int>& V;
  const std::vector<Vec2>& P;
  std::vector<int> Prv, Nxt, State; ///< neighbours; Orient(previous, vertex, next)
  std::vector<char> Ear;
  std::vector<double> Shape; ///< Quality of the ear's triangle
  int Head = 0;              ///< where the searches start: after the last removed vertex
  int M = 0;                 ///< number of vertices left

  EarClipper(const std::vector<int>& v, const std::vector<Vec2>& p)
    : V(v)
    , P(p)
  {
    const int n = int(v.size());
    this->Prv.resize(n);
    this->Nxt.resize(n);
    this->State.resize(n);
    this->Ear.assign(n, 0);
    this->Shape.assign(n, 0.0);
    for (int i = 0; i < n; ++i)
    {
      this->Prv[i] = (i + n - 1) % n;
      this->Nxt[i] = (i + 1) % n;
    }
    for (int i = 0; i < n; ++i)
    {
      this->State[i] = this->Turn(i);
    }
    this->M = n;
    for (int i = 0; i < n; ++i)
    {
      this->Evaluate(i);
    }
  }

  const Vec2& At(int i) const { return this->P[this->V[i]]; }
  int Turn(int i) const
  {
    return Orient(this->At(this->Prv[i]), this->At(i), this->At(this->Nxt[i]));
  }
  std::array<int, 3> Triangle(int i) const
  {
    return { this->V[this->Prv[i]], this->V[i], this->V[this->Nxt[i]] };
  }

  /// Whether vertex i is an ear now.
  void Evaluate(int i)
  {
    this->Ear[i] = 0;
    if (this->State[i] <= 0)
    {
      return;
    }
    const Vec2& a = this->At(this->Prv[i]);
    const Vec2& b = this->At(i);
    const Vec2& c = this->At(this->Nxt[i]);
    const double x0 = std::min({ a.X, b.X, c.X }), x1 = std::max({ a.X, b.X, c.X });
    const double y0 = std::min({ a.Y, b.Y, c.Y }), y1 = std::max({ a.Y, b.Y, c.Y });
    for (int j = this->Nxt[this->Nxt[i]]; j != this->Prv[i]; j = this->Nxt[j])
    {
      const Vec2& q = this->At(j);
      if (this->State[j] > 0 || q.X < x0 || q.X > x1 || q.Y < y0 || q.Y > y1 || SamePoint(q, a) ||
        SamePoint(q, b) || SamePoint(q, c))
      {
        continue;
      }
      if (Orient(a, b, q) >= 0 && Orient(b, c, q) >= 0 && Orient(c, a, q) >= 0)
      {
        return;
      }
    }
    this->Ear[i] = 1;
    this->Shape[i] = Quality(a, b, c);
  }

  /// Unlink vertex i and update its neighbours.
  void Remove(int i)
  {
    this->Nxt[this->Prv[i]] = this->Nxt[i];
    this->Prv[this->Nxt[i]] = this->Prv[i];
    this->Head = this->Nxt[i];
    for (int j : { this->Prv[i], this->Nxt[i] })
    {
      this->State[j] = this->Turn(j);
    }
    --this->M;
    if (this->M > 3)
    {
      this->Evaluate(this->Prv[i]);
      this->Evaluate(this->Nxt[i]);
    }
  }

  /// The best-shaped ear, or -1; the second pass re-evaluates every vertex (one that became
  /// convex may have freed other ears).
  int BestEar()
  {
    int best = -1;
    for (int pass = 0; pass < 2 && best < 0; ++pass)
    {
      int j = this->Head;
      for (int k = 0; k < this->M; ++k, j = this->Nxt[j])
      {
        if (pass == 1)
        {
          this->Evaluate(j);
        }
        if (this->Ear[j] && (best < 0 || this->Shape[j] > this->Shape[best]))
        {
          best = j;
        }
      }
    }
    return best;
  }
};

/**
 * Nesting of loops of area @p area (twice the signed area; loops of zero area are skipped):
 * @p depth, the number of loops containing each loop, and @p parent, the smallest of them (or
 * -1), decided at a vertex of the loop that lies on no other loop.
 */
void LoopNesting(const std::vector<Vec2>& p, const std::vector<std::vector<int>>& loops,
  const std::vector<double>& area, std::vector<int>& depth, std::vector<int>& parent)
{
  const std::size_t nl = loops.size();
  depth.assign(nl, 0);
  parent.assign(nl, -1);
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
}

/**
 * Position in the counter-clockwise polygon @p poly of the vertex that a hole's rightmost vertex
 * @p m is bridged to (Eberly), or poly.size() when the ray from m towards +x hits no edge.
 */
std::size_t BridgeVertex(const std::vector<Vec2>& p, const std::vector<int>& poly, const Vec2& m)
{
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
    return poly.size();
  }
  // Candidate: the edge's end with the larger x, unless a non-convex vertex of the polygon
  // lies in the triangle (m, hit point, candidate): then the one closest in angle to +x.
  std::size_t best =
    p[poly[edge]].X >= p[poly[(edge + 1) % poly.size()]].X ? edge : (edge + 1) % poly.size();
  const Vec2 ip{ hit, m.Y };
  if (SamePoint(p[poly[edge]], ip))
  {
    best = edge; // the ray hits a vertex
  }
  else if (SamePoint(p[poly[(edge + 1) % poly.size()]], ip))
  {
    best = (edge + 1) % poly.size();
  }
  const Vec2 c0 = p[poly[best]];
  if (!SamePoint(c0, ip))
  {
    const int side = Orient(m, ip, c0);
    double bestSlope = std::numeric_limits<double>::max(), bestDist = bestSlope;
    for (std::size_t k = 0; k < poly.size(); ++k)
    {
      const Vec2& q = p[poly[k]];
      const Vec2& qa = p[poly[(k + poly.size() - 1) % poly.size()]];
      const Vec2& qb = p[poly[(k + 1) % poly.size()]];
      if (Orient(qa, q, qb) > 0 || SamePoint(q, c0))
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
      return k;
    }
  }
  return best;
}

/// Splices the clockwise @p hole into @p poly along a bridge from its rightmost vertex (both
/// ways, so bridge vertices repeat); false (poly unchanged) when there is no bridge.
bool BridgeHole(const std::vector<Vec2>& p, const std::vector<int>& hole, std::vector<int>& poly)
{
  std::size_t im = 0;
  for (std::size_t k = 1; k < hole.size(); ++k)
  {
    if (p[hole[k]].X > p[hole[im]].X)
    {
      im = k;
    }
  }
  const std::size_t best = BridgeVertex(p, poly, p[hole[im]]);
  if (best == poly.size())
  {
    return false;
  }
  std::vector<int> merged(poly.begin(), poly.begin() + best + 1);
  for (std::size_t k = 0; k <= hole.size(); ++k)
  {
    merged.push_back(hole[(im + k) % hole.size()]);
  }
  merged.insert(merged.end(), poly.begin() + best, poly.end());
  poly.swap(merged);
  return true;
}

/// FillLoops and DelaunayFlips in coordinates along @p pu, @p pv from the first loop point.
void EarClippingFill(const std::vector<glm::dvec3>& X, const std::vector<std::vector<int>>& loops,
  const glm::dvec3& pu, const glm::dvec3& pv, std::vector<std::array<int, 3>>& tris)
{
  const glm::dvec3 o = X[loops[0][0]];
  std::vector<Vec2> p(X.size());
  for (std::size_t k = 0; k < X.size(); ++k)
  {
    p[k] = Vec2{ glm::dot(X[k] - o, pu), glm::dot(X[k] - o, pv) };
  }
  if (FillLoops(p, loops, tris))
  {
    DelaunayFlips(p, tris);
  }
}

/// vtkContourTriangulator's fill of the loops (reversed when @p flip) about @p unitNormal.
void ContourTriangulatorFill(const std::vector<glm::dvec3>& X,
  const std::vector<std::vector<int>>& loops, const glm::dvec3& unitNormal, bool flip,
  std::vector<std::array<int, 3>>& tris)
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
  for (const auto& loop : loops)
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
  double normal[3] = { unitNormal.x, unitNormal.y, unitNormal.z };
  vtkContourTriangulator::TriangulateContours(poly, 0, lines->GetNumberOfCells(), fill, normal);
  vtkIdType npts;
  const vtkIdType* pts;
  for (fill->InitTraversal(); fill->GetNextCell(npts, pts);)
  {
    for (vtkIdType k = 1; k + 1 < npts; ++k)
    {
      tris.push_back({ int(pts[0]), int(pts[k]), int(pts[k + 1]) });
    }
  }
}

/// |twice the area covered by @p tris - |area2||, triangles counted unsigned.
double AreaError(const std::vector<glm::dvec3>& X, const std::vector<std::array<int, 3>>& tris,
  const glm::dvec3& unitNormal, double area2)
{
  double a = 0.0;
  for (const auto& tri : tris)
  {
    a += std::abs(glm::dot(unitNormal, glm::cross(X[tri[1]] - X[tri[0]], X[tri[2]] - X[tri[0]])));
  }
  return std::abs(a - std::abs(area2));
}
} // namespace

int Orient(const Vec2& a, const Vec2& b, const Vec2& c)
{
  const double l = (a.X - c.X) * (b.Y - c.Y), r = (a.Y - c.Y) * (b.X - c.X);
  const double det = l - r, bound = OrientErrorBound * (std::abs(l) + std::abs(r));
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

int InsideLoop(const Vec2& q, const std::vector<int>& loop, const std::vector<Vec2>& p)
{
  bool in = false;
  for (std::size_t k = 0, n = loop.size(); k < n; ++k)
  {
    const Vec2& a = p[loop[k]];
    const Vec2& b = p[loop[(k + 1) % n]];
    if (SamePoint(a, q))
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

bool ClipEars(
  const std::vector<int>& v, const std::vector<Vec2>& p, std::vector<std::array<int, 3>>& tris)
{
  if (v.size() < 3)
  {
    return true;
  }
  EarClipper c(v, p);
  bool ok = true;
  while (c.M > 3)
  {
    const int best = c.BestEar();
    if (best >= 0)
    {
      tris.push_back(c.Triangle(best));
      c.Remove(best);
      continue;
    }
    // No ear: drop a collinear vertex or spike (no area), else clip a convex vertex anyway.
    int drop = -1, convex = -1;
    for (int j = c.Head, k = 0; k < c.M; ++k, j = c.Nxt[j])
    {
      if (c.State[j] == 0 && drop < 0)
      {
        drop = j;
      }
      if (c.State[j] > 0 && convex < 0)
      {
        convex = j;
      }
    }
    if (drop >= 0)
    {
      c.Remove(drop);
    }
    else if (convex >= 0)
    {
      tris.push_back(c.Triangle(convex));
      c.Remove(convex);
      ok = false;
    }
    else
    {
      return false;
    }
  }
  if (c.State[c.Head] > 0)
  {
    tris.push_back(c.Triangle(c.Head));
  }
  return ok;
}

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
  std::vector<int> depth, parent;
  LoopNesting(p, loops, area, depth, parent);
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
      if (!BridgeHole(p, loops[hh.second], poly))
      {
        ok = false;
      }
    }
    ok = ClipEars(poly, p, tris) && ok;
  }
  return ok;
}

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
      half[sl] = { EdgeKey(std::uint32_t(t[sl % 3]), std::uint32_t(t[(sl % 3 + 1) % 3])), sl };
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
  std::size_t budget = FlipBudgetPerTriangle * tris.size() + FlipBudgetBase;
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
    if (!(det > InCircleTolerance * scale))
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

double LoopsSignedArea2(const std::vector<glm::dvec3>& X,
  const std::vector<std::vector<int>>& loops, const glm::dvec3& normal)
{
  double area = 0.0;
  for (const auto& loop : loops)
  {
    const glm::dvec3& o = X[loop[0]];
    for (std::size_t k = 1; k + 1 < loop.size(); ++k)
    {
      area += glm::dot(normal, glm::cross(X[loop[k]] - o, X[loop[k + 1]] - o));
    }
  }
  return area;
}

FillStatus FillPlanarLoops(const std::vector<glm::dvec3>& X,
  const std::vector<std::vector<int>>& loops, const glm::dvec3& unitNormal,
  std::vector<std::array<int, 3>>& tris)
{
  tris.clear();
  if (loops.empty())
  {
    return FillStatus::Exact;
  }
  const glm::dvec3& nu = unitNormal;
  const double area = LoopsSignedArea2(X, loops, nu);
  const glm::dvec3 pu =
    glm::normalize(std::abs(nu.x) < PlaneAxisLimit ? glm::cross(nu, glm::dvec3(1.0, 0.0, 0.0))
                                                   : glm::cross(nu, glm::dvec3(0.0, 1.0, 0.0)));
  const glm::dvec3 pv = glm::cross(nu, pu); // (pu, pv, nu) is right-handed
  EarClippingFill(X, loops, pu, pv, tris);
  FillStatus status = FillStatus::Exact;
  double miss = AreaError(X, tris, nu, area);
  if (!(miss <= FillExactTolerance * std::abs(area)))
  {
    // The loops go to vtkContourTriangulator turned so that they enclose positive area about
    // the normal.
    std::vector<std::array<int, 3>> other;
    ContourTriangulatorFill(X, loops, nu, area < 0.0, other);
    const double otherMiss = AreaError(X, other, nu, area);
    if (otherMiss < miss)
    {
      tris.swap(other);
      miss = otherMiss;
    }
    status =
      miss <= FillCoverTolerance * std::abs(area) ? FillStatus::Covered : FillStatus::NotCovered;
  }
  tris.erase(
    std::remove_if(tris.begin(), tris.end(),
      [](const std::array<int, 3>& t) { return t[0] == t[1] || t[1] == t[2] || t[2] == t[0]; }),
    tris.end());
  return status;
}

} // namespace curviflow
