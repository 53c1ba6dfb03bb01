// SPDX-License-Identifier: BSD-3-Clause
#include "SliceGeometryKernel.h"

#include "AdaptiveClusterKernel.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace curviflow
{

namespace
{
// Kuhn triangulation: tetrahedron p = (a, b, c) permutation of the axes has corners
// 0, e_a, e_a + e_b, 7.
const int KuhnTets[6][4] = { { 0, 1, 3, 7 }, { 0, 1, 5, 7 }, { 0, 2, 3, 7 }, { 0, 2, 6, 7 },
  { 0, 4, 5, 7 }, { 0, 4, 6, 7 } };

void EmitTriangle(const glm::dvec3 x[3], const glm::dvec3 xi[3], SliceTriangles& out)
{
  for (int v = 0; v < 3; ++v)
  {
    out.X.push_back(x[v]);
    out.Xi.push_back(xi[v]);
  }
}
}

void SliceHexahedron(const Hexahedron& hex, const glm::dvec3& n, double d, SliceTriangles& out)
{
  double f[8];
  for (int b = 0; b < 8; ++b)
  {
    f[b] = glm::dot(n, hex.X[b]) - d;
  }
  for (const auto& tet : KuhnTets)
  {
    int inside[4], outside[4], ni = 0, no = 0;
    for (int v : tet)
    {
      // f == 0 counts as positive, consistently for every tetrahedron sharing the vertex.
      (f[v] >= 0.0 ? inside[ni++] : outside[no++]) = v;
    }
    if (ni == 0 || no == 0)
    {
      continue;
    }
    auto cut = [&](int a, int b, glm::dvec3& x, glm::dvec3& xi)
    {
      const double t = f[a] / (f[a] - f[b]);
      x = hex.X[a] + t * (hex.X[b] - hex.X[a]);
      xi = hex.Xi[a] + t * (hex.Xi[b] - hex.Xi[a]);
    };
    glm::dvec3 x[4], xi[4];
    if (ni == 1 || no == 1)
    {
      const int apex = ni == 1 ? inside[0] : outside[0];
      const int* others = ni == 1 ? outside : inside;
      for (int k = 0; k < 3; ++k)
      {
        cut(apex, others[k], x[k], xi[k]);
      }
      EmitTriangle(x, xi, out);
    }
    else
    {
      // Quad a0-b0, a0-b1, a1-b1, a1-b0 (in cyclic order), split into two triangles.
      cut(inside[0], outside[0], x[0], xi[0]);
      cut(inside[0], outside[1], x[1], xi[1]);
      cut(inside[1], outside[1], x[2], xi[2]);
      cut(inside[1], outside[0], x[3], xi[3]);
      const glm::dvec3 t0x[3] = { x[0], x[1], x[2] }, t0xi[3] = { xi[0], xi[1], xi[2] };
      const glm::dvec3 t1x[3] = { x[0], x[2], x[3] }, t1xi[3] = { xi[0], xi[2], xi[3] };
      EmitTriangle(t0x, t0xi, out);
      EmitTriangle(t1x, t1xi, out);
    }
  }
}

std::vector<Hexahedron> GridHexahedra(
  const StructuredGrid& grid, const int cluster[3], const std::uint8_t* hiddenCells)
{
  return PartitionHexahedra(grid, UniformBreaks(grid, cluster), hiddenCells);
}

namespace
{
/// An edge of a tetrahedron cut by planes lo <= d < hi: x(d) = X0 + (d - g0) * dX (same for xi).
/// Set up once per tetrahedron and reused by every plane crossing it; always oriented from the
/// lower to the higher vertex, so the cells sharing an edge compute its points bit-identically.
struct ActiveEdge
{
  glm::dvec3 X0, Xi0, DX, DXi;
  double G0;
  void Set(const Hexahedron& h, int a, int b, const double* g)
  {
    const double inv = 1.0 / (g[b] - g[a]);
    this->G0 = g[a];
    this->X0 = h.X[a];
    this->Xi0 = h.Xi[a];
    this->DX = (h.X[b] - h.X[a]) * inv;
    this->DXi = (h.Xi[b] - h.Xi[a]) * inv;
  }
  void At(double d, glm::dvec3& x, glm::dvec3& xi) const
  {
    const double s = d - this->G0;
    x = this->X0 + s * this->DX;
    xi = this->Xi0 + s * this->DXi;
  }
};

/**
 * Slices of one hexahedron by the sorted planes: each of the 6 tetrahedra sorts its vertices
 * by depth g once; between two successive vertex depths the same three or four edges are cut,
 * so their set-up is shared by all the planes in that depth interval. For every plane p that
 * cuts the tetrahedron, @p emit(p, ne, e) gets its ne (3: a triangle, 4: a quad in cyclic
 * order) cut edges.
 */
template <typename Emit>
void SweepHexahedron(
  const Hexahedron& h, const glm::dvec3& n, const std::vector<double>& sorted, Emit&& emit)
{
  double g[8];
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (int b = 0; b < 8; ++b)
  {
    g[b] = glm::dot(n, h.X[b]);
    lo = std::min(lo, g[b]);
    hi = std::max(hi, g[b]);
  }
  const std::size_t first = std::upper_bound(sorted.begin(), sorted.end(), lo) - sorted.begin();
  if (first == sorted.size() || sorted[first] > hi)
  {
    return;
  }
  for (const auto& tet : KuhnTets)
  {
    int v[4] = { tet[0], tet[1], tet[2], tet[3] };
    // Ascending depth; ties broken by corner index (any fixed rule: tied vertices are never
    // separated by a plane).
    std::sort(v, v + 4, [&](int a, int b) { return g[a] < g[b] || (g[a] == g[b] && a < b); });
    // A plane d cuts the edges between the vertices below it (g < d) and the rest (g >= d,
    // the f >= 0 convention of SliceHexahedron).
    std::size_t p =
      std::upper_bound(sorted.begin() + first, sorted.end(), g[v[0]]) - sorted.begin();
    for (int below = 1; below <= 3 && p < sorted.size(); ++below)
    {
      const double top = g[v[below]]; // planes with g[v[below-1]] < d <= top
      if (!(sorted[p] <= top))
      {
        continue;
      }
      ActiveEdge e[4];
      int ne = 0;
      if (below == 1)
      {
        for (int k = 1; k < 4; ++k)
          e[ne++].Set(h, v[0], v[k], g);
      }
      else if (below == 2)
      {
        // Quad 0-2, 0-3, 1-3, 1-2 in cyclic order.
        e[ne++].Set(h, v[0], v[2], g);
        e[ne++].Set(h, v[0], v[3], g);
        e[ne++].Set(h, v[1], v[3], g);
        e[ne++].Set(h, v[1], v[2], g);
      }
      else
      {
        for (int k = 0; k < 3; ++k)
          e[ne++].Set(h, v[k], v[3], g);
      }
      for (; p < sorted.size() && sorted[p] <= top; ++p)
      {
        emit(p, ne, e);
      }
    }
  }
}
}

void SliceHexahedra(const std::vector<Hexahedron>& hexes, const glm::dvec3& n,
  const std::vector<double>& d, std::vector<SliceTriangles>& out, const std::uint8_t* skip)
{
  out.assign(d.size(), SliceTriangles());
  // Plane indices sorted by offset, so each hexahedron visits only the planes it spans.
  std::vector<std::size_t> order(d.size());
  for (std::size_t k = 0; k < d.size(); ++k)
  {
    order[k] = k;
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d[a] < d[b]; });
  std::vector<double> sorted(d.size());
  for (std::size_t k = 0; k < d.size(); ++k)
  {
    sorted[k] = d[order[k]];
  }
  // Fixed chunks of hexahedra, in parallel. A first sweep counts each chunk's triangles per
  // plane; their prefix sums place each chunk's triangles in the output, in chunk order (the
  // result does not depend on the number of threads); a second sweep writes them there, with
  // no reallocation and no merging copy.
  const std::size_t chunk = 4096;
  const std::size_t chunks = (hexes.size() + chunk - 1) / chunk;
  std::vector<std::vector<std::size_t>> start(chunks, std::vector<std::size_t>(d.size(), 0));
  auto forChunks = [&](auto&& body)
  {
    vtkSMPTools::For(0, static_cast<vtkIdType>(chunks),
      [&](vtkIdType c0, vtkIdType c1)
      {
        for (vtkIdType c = c0; c < c1; ++c)
        {
          const std::size_t end = std::min(hexes.size(), std::size_t(c + 1) * chunk);
          body(std::size_t(c), std::size_t(c) * chunk, end);
        }
      });
  };
  forChunks(
    [&](std::size_t c, std::size_t begin, std::size_t end)
    {
      std::vector<std::size_t>& count = start[c];
      for (std::size_t i = begin; i < end; ++i)
      {
        if (skip && skip[i])
        {
          continue;
        }
        SweepHexahedron(hexes[i], n, sorted,
          [&](std::size_t p, int ne, const ActiveEdge*) { count[p] += ne == 4 ? 2 : 1; });
      }
    });
  for (std::size_t p = 0; p < d.size(); ++p)
  {
    std::size_t total = 0;
    for (std::size_t c = 0; c < chunks; ++c)
    {
      const std::size_t count = start[c][p];
      start[c][p] = total;
      total += count;
    }
    out[order[p]].X.resize(3 * total);
    out[order[p]].Xi.resize(3 * total);
  }
  forChunks(
    [&](std::size_t c, std::size_t begin, std::size_t end)
    {
      std::vector<std::size_t>& next = start[c];
      for (std::size_t i = begin; i < end; ++i)
      {
        if (skip && skip[i])
        {
          continue;
        }
        SweepHexahedron(hexes[i], n, sorted,
          [&](std::size_t p, int ne, const ActiveEdge* e)
          {
            SliceTriangles& t = out[order[p]];
            glm::dvec3 x[4], xi[4];
            for (int k = 0; k < ne; ++k)
            {
              e[k].At(sorted[p], x[k], xi[k]);
            }
            std::size_t at = 3 * next[p];
            const int corners[6] = { 0, 1, 2, 0, 2, 3 }; // the quad as two triangles
            for (int v = 0; v < (ne == 4 ? 6 : 3); ++v, ++at)
            {
              t.X[at] = x[corners[v]];
              t.Xi[at] = xi[corners[v]];
            }
            next[p] += ne == 4 ? 2 : 1;
          });
      }
    });
}

namespace
{
/// A convex polygon with positions and C-Space coordinates.
struct Polygon
{
  std::vector<glm::dvec3> X, Xi;
};

/// The part of @p p with xi[axis] <= c (keepBelow) or >= c.
Polygon ClipPolygon(const Polygon& p, int axis, double c, bool keepBelow)
{
  Polygon out;
  const std::size_t n = p.X.size();
  auto inside = [&](std::size_t v) { return keepBelow ? p.Xi[v][axis] <= c : p.Xi[v][axis] >= c; };
  for (std::size_t v = 0; v < n; ++v)
  {
    const std::size_t w = (v + 1) % n;
    if (inside(v))
    {
      out.X.push_back(p.X[v]);
      out.Xi.push_back(p.Xi[v]);
    }
    if (inside(v) != inside(w))
    {
      const double t = (c - p.Xi[v][axis]) / (p.Xi[w][axis] - p.Xi[v][axis]);
      out.X.push_back(p.X[v] + t * (p.X[w] - p.X[v]));
      glm::dvec3 xi = p.Xi[v] + t * (p.Xi[w] - p.Xi[v]);
      xi[axis] = c; // exactly on the seam
      out.Xi.push_back(xi);
    }
  }
  return out;
}
}

void WrapPeriodic(SliceTriangles& t, const double period[3])
{
  if (!(period[0] > 0.0 || period[1] > 0.0 || period[2] > 0.0))
  {
    return;
  }
  SliceTriangles out;
  out.X.reserve(t.X.size());
  out.Xi.reserve(t.Xi.size());
  std::vector<Polygon> pieces, next;
  for (std::size_t k = 0; k + 2 < t.X.size(); k += 3)
  {
    pieces.assign(
      1, Polygon{ { t.X[k], t.X[k + 1], t.X[k + 2] }, { t.Xi[k], t.Xi[k + 1], t.Xi[k + 2] } });
    for (int a = 0; a < 3; ++a)
    {
      const double P = period[a];
      if (!(P > 0.0))
      {
        continue;
      }
      next.clear();
      for (Polygon& poly : pieces)
      {
        double lo = poly.Xi[0][a], hi = lo;
        for (const glm::dvec3& xi : poly.Xi)
        {
          lo = std::min(lo, xi[a]);
          hi = std::max(hi, xi[a]);
        }
        if (!std::isfinite(lo) || !std::isfinite(hi))
        {
          continue;
        }
        // Shift by whole periods so that the piece starts in [0, P), then cut at each
        // multiple of P it crosses.
        const double shift = -std::floor(lo / P) * P;
        for (glm::dvec3& xi : poly.Xi)
        {
          xi[a] += shift;
        }
        hi += shift;
        Polygon rest = poly;
        for (int m = 1; m <= 4 && rest.X.size() >= 3; ++m)
        {
          const bool last = hi <= m * P || m == 4; // (a span of > 3 periods is not a slice)
          Polygon below = last ? rest : ClipPolygon(rest, a, m * P, true);
          for (glm::dvec3& xi : below.Xi)
          {
            xi[a] -= (m - 1) * P;
          }
          if (below.X.size() >= 3)
          {
            next.push_back(below);
          }
          if (last)
          {
            break;
          }
          rest = ClipPolygon(rest, a, m * P, false);
        }
      }
      pieces.swap(next);
    }
    for (const Polygon& poly : pieces)
    {
      for (std::size_t v = 1; v + 1 < poly.X.size(); ++v)
      {
        const glm::dvec3 x[3] = { poly.X[0], poly.X[v], poly.X[v + 1] };
        const glm::dvec3 xi[3] = { poly.Xi[0], poly.Xi[v], poly.Xi[v + 1] };
        EmitTriangle(x, xi, out);
      }
    }
  }
  t.X.swap(out.X);
  t.Xi.swap(out.Xi);
}

void DepthRange(const StructuredGrid& grid, const glm::dvec3& n, double& lo, double& hi)
{
  lo = std::numeric_limits<double>::max();
  hi = -lo;
  for (std::int64_t p = 0; p < grid.NumberOfNodes(); ++p)
  {
    const double f = glm::dot(n, grid.Point(p));
    lo = std::min(lo, f);
    hi = std::max(hi, f);
  }
}

double SliceArea(const SliceTriangles& t)
{
  double a = 0.0;
  for (std::size_t k = 0; k + 2 < t.X.size(); k += 3)
  {
    a += 0.5 * glm::length(glm::cross(t.X[k + 1] - t.X[k], t.X[k + 2] - t.X[k]));
  }
  return a;
}

} // namespace curviflow
