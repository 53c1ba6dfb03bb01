// SPDX-License-Identifier: BSD-3-Clause
#include "SliceGeometryKernel.h"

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

std::vector<Hexahedron> GridHexahedra(const StructuredGrid& grid, const int cluster[3])
{
  int count[3], step[3];
  for (int a = 0; a < 3; ++a)
  {
    step[a] = std::max(cluster[a], 1);
    const int cells = std::max(grid.Dims[a] - 1, 1);
    count[a] = (cells + step[a] - 1) / step[a];
  }
  std::vector<Hexahedron> hexes;
  hexes.reserve(std::size_t(count[0]) * count[1] * count[2]);
  for (int k = 0; k < count[2]; ++k)
    for (int j = 0; j < count[1]; ++j)
      for (int i = 0; i < count[0]; ++i)
      {
        Hexahedron h;
        const int c[3] = { i, j, k };
        for (int b = 0; b < 8; ++b)
        {
          int node[3];
          for (int a = 0; a < 3; ++a)
          {
            const int lo = c[a] * step[a];
            node[a] = std::min(lo + ((b >> a) & 1) * step[a], grid.Dims[a] - 1);
          }
          h.X[b] = grid.Point(grid.NodeIndex(node[0], node[1], node[2]));
          h.Xi[b] = glm::dvec3(node[0], node[1], node[2]);
        }
        hexes.push_back(h);
      }
  return hexes;
}

void SliceHexahedra(const std::vector<Hexahedron>& hexes, const glm::dvec3& n,
  const std::vector<double>& d, std::vector<SliceTriangles>& out)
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
  for (const Hexahedron& h : hexes)
  {
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (const glm::dvec3& x : h.X)
    {
      const double f = glm::dot(n, x);
      lo = std::min(lo, f);
      hi = std::max(hi, f);
    }
    auto first = std::lower_bound(sorted.begin(), sorted.end(), lo);
    for (auto it = first; it != sorted.end() && *it <= hi; ++it)
    {
      SliceHexahedron(h, n, *it, out[order[it - sorted.begin()]]);
    }
  }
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
