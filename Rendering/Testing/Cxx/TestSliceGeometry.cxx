// SPDX-License-Identifier: BSD-3-Clause
// Slice geometry kernel (no OpenGL): analytic cross-section areas on affine grids, exact C-Space
// coordinates at the vertices, no gaps (every interior edge shared by exactly two triangles),
// clustered slices equal to per-cell ones on affine grids, curved-grid convergence, and finite
// geometry for folded and degenerate cells.
#include "CurviFlowTestMacros.h"
#include "SliceGeometryKernel.h"
#include "SyntheticGrids.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

using namespace curviflow;

namespace
{
StructuredGrid Wrap(const SyntheticGridData& g)
{
  StructuredGrid s;
  for (int a = 0; a < 3; ++a)
    s.Dims[a] = g.Dims[a];
  s.Points = g.Points.data();
  return s;
}

/// Unit-cube lattice [0,1]^3 with n^3 nodes.
SyntheticGridData Cube(int n)
{
  SyntheticGridData g;
  g.Dims[0] = g.Dims[1] = g.Dims[2] = n;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (double c : { double(i), double(j), double(k) })
          g.Points.push_back(c / (n - 1));
  return g;
}

/// The synthetic cylinder (annulus r 0.5..2) with ni x nj x nk nodes.
SyntheticGridData Cylinder(int ni, int nj, int nk)
{
  SyntheticParameters p;
  p.Case = SyntheticCase::Cylinder;
  p.Dims[0] = ni;
  p.Dims[1] = nj;
  p.Dims[2] = nk;
  return GenerateSyntheticGrid(p);
}

double TotalArea(const std::vector<SliceTriangles>& s)
{
  double a = 0.0;
  for (const auto& t : s)
    a += SliceArea(t);
  return a;
}

/// Edges used by exactly one triangle: their count, and whether all lie on the unit cube's faces.
int OpenEdges(const SliceTriangles& t, bool& onBoundary)
{
  auto key = [](const glm::dvec3& p)
  {
    return std::make_tuple(
      std::llround(p.x * 1e9), std::llround(p.y * 1e9), std::llround(p.z * 1e9));
  };
  std::map<std::pair<std::tuple<long long, long long, long long>,
             std::tuple<long long, long long, long long>>,
    int>
    edges;
  std::map<std::tuple<long long, long long, long long>, glm::dvec3> where;
  for (std::size_t k = 0; k + 2 < t.X.size(); k += 3)
  {
    if (glm::length(glm::cross(t.X[k + 1] - t.X[k], t.X[k + 2] - t.X[k])) < 1e-14)
      continue; // degenerate sliver (plane through a vertex)
    for (int e = 0; e < 3; ++e)
    {
      auto a = key(t.X[k + e]), b = key(t.X[k + (e + 1) % 3]);
      where[a] = t.X[k + e];
      where[b] = t.X[k + (e + 1) % 3];
      if (b < a)
        std::swap(a, b);
      ++edges[{ a, b }];
    }
  }
  int open = 0;
  onBoundary = true;
  auto onFace = [](const glm::dvec3& p)
  {
    for (int a = 0; a < 3; ++a)
      if (std::abs(p[a]) < 1e-9 || std::abs(p[a] - 1.0) < 1e-9)
        return true;
    return false;
  };
  for (const auto& e : edges)
  {
    if (e.second == 1)
    {
      ++open;
      onBoundary = onBoundary && onFace(where[e.first.first]) && onFace(where[e.first.second]);
    }
    else if (e.second != 2)
    {
      onBoundary = false; // an edge shared by more than two triangles: overlap
    }
  }
  return open;
}

/// Cells one by one (clusters of 1 x 1 x 1).
const int one[3] = { 1, 1, 1 };

/// Unit cube, 5^3 nodes, oblique plane through the centre: a regular hexagon of side
/// sqrt(2)/2, area 3 sqrt(3) / 4.
int TestUnitCubeHexagon()
{
  SyntheticGridData cube = Cube(5);
  StructuredGrid g = Wrap(cube);
  const glm::dvec3 n = glm::normalize(glm::dvec3(1, 1, 1));
  std::vector<SliceTriangles> s;
  SliceHexahedra(GridHexahedra(g, one), n, { glm::dot(n, glm::dvec3(0.5)) }, s);
  const double area = SliceArea(s[0]), exact = 3.0 * std::sqrt(3.0) / 4.0;
  std::cout << "unit cube hexagon: area " << area << " (exact " << exact << "), "
            << s[0].NumberOfTriangles() << " triangles" << std::endl;
  CF_CHECK(std::abs(area - exact) < 1e-12);
  bool onBoundary;
  const int open = OpenEdges(s[0], onBoundary);
  CF_CHECK(open > 0 && onBoundary); // only the hexagon's outline is open: no gaps, no overlaps
  // Texture coordinates are exact: x = xi / 4 on this lattice.
  for (std::size_t v = 0; v < s[0].X.size(); ++v)
    CF_CHECK(glm::length(s[0].X[v] - s[0].Xi[v] / 4.0) < 1e-14);
  // Axis-aligned planes through nodes and between them: area 1.
  std::vector<double> d = { 0.0, 0.1, 0.25, 0.5, 0.9, 1.0 };
  SliceHexahedra(GridHexahedra(g, one), glm::dvec3(0, 0, 1), d, s);
  for (std::size_t k = 1; k + 1 < d.size(); ++k)
    CF_CHECK_MSG(
      std::abs(SliceArea(s[k]) - 1.0) < 1e-12, "z = " << d[k] << ": " << SliceArea(s[k]));
  return EXIT_SUCCESS;
}

/// Affine and sheared grids: per-cell slices equal the analytic ones (the whole domain as one
/// hexahedron, exact for an affine map), and clusters of any size equal the per-cell ones.
int TestAffineGrid(SyntheticCase c)
{
  SyntheticParameters p;
  p.Case = c;
  p.Dims[0] = 9;
  p.Dims[1] = 7;
  p.Dims[2] = 6;
  SyntheticGridData data = GenerateSyntheticGrid(p);
  StructuredGrid g = Wrap(data);
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, -0.5, 0.8));
  double lo, hi;
  DepthRange(g, n, lo, hi);
  std::vector<double> d;
  for (int k = 1; k < 12; ++k)
    d.push_back(lo + (hi - lo) * k / 12.0);
  const int whole[3] = { 8, 6, 5 };
  std::vector<SliceTriangles> perCell, analytic;
  SliceHexahedra(GridHexahedra(g, one), n, d, perCell);
  SliceHexahedra(GridHexahedra(g, whole), n, d, analytic);
  for (std::size_t k = 0; k < d.size(); ++k)
    CF_CHECK_MSG(
      std::abs(SliceArea(perCell[k]) - SliceArea(analytic[k])) <= 1e-12 * SliceArea(analytic[k]),
      "plane " << k << ": " << SliceArea(perCell[k]) << " vs " << SliceArea(analytic[k]));
  for (const auto& cl : { std::array<int, 3>{ 2, 2, 2 }, std::array<int, 3>{ 4, 4, 4 },
         std::array<int, 3>{ 1, 1, 5 }, std::array<int, 3>{ 3, 2, 1 } })
  {
    std::vector<SliceTriangles> clustered;
    SliceHexahedra(GridHexahedra(g, cl.data()), n, d, clustered);
    for (std::size_t k = 0; k < d.size(); ++k)
      CF_CHECK(
        std::abs(SliceArea(clustered[k]) - SliceArea(perCell[k])) <= 1e-12 * SliceArea(perCell[k]));
  }
  // C-Space coordinates at the vertices map back onto the vertices: x = A xi + b exactly.
  for (const auto& t : perCell)
    for (std::size_t v = 0; v < t.X.size(); ++v)
    {
      const glm::dvec3 xi = t.Xi[v];
      const int ci = std::min(int(xi.x), 7), cj = std::min(int(xi.y), 5),
                ck = std::min(int(xi.z), 4);
      // Trilinear (= affine) map of the cell.
      glm::dvec3 x(0.0);
      for (int b = 0; b < 8; ++b)
      {
        const double w = ((b & 1) ? xi.x - ci : 1 - (xi.x - ci)) *
          ((b & 2) ? xi.y - cj : 1 - (xi.y - cj)) * ((b & 4) ? xi.z - ck : 1 - (xi.z - ck));
        x += w * g.Point(g.NodeIndex(ci + (b & 1), cj + ((b >> 1) & 1), ck + ((b >> 2) & 1)));
      }
      CF_CHECK(glm::length(x - t.X[v]) < 1e-12);
    }
  return EXIT_SUCCESS;
}

/// A curved grid: clusters approximate the cylinder with chords, per-cell slices converge.
int TestCurvedGrid()
{
  SyntheticGridData data = Cylinder(5, 65, 5);
  StructuredGrid g = Wrap(data);
  std::vector<SliceTriangles> s;
  SliceHexahedra(GridHexahedra(g, one), glm::dvec3(0, 0, 1), { 0.5 }, s);
  const double exact = 3.14159265358979323846 * (2.0 * 2.0 - 0.5 * 0.5);
  const double perCell = SliceArea(s[0]);
  const int cl[3] = { 4, 16, 4 };
  SliceHexahedra(GridHexahedra(g, cl), glm::dvec3(0, 0, 1), { 0.5 }, s);
  const double clustered = SliceArea(s[0]);
  std::cout << "annulus cross-section: per cell " << perCell << ", clusters 4x16x4 " << clustered
            << ", exact " << exact << std::endl;
  // Inscribed polygons: 64 chords (relative error ~ (2 pi / 64)^2 / 6), clusters of 16 cells: 4.
  CF_CHECK(perCell < exact && (exact - perCell) / exact < 2e-3);
  CF_CHECK(std::abs(clustered - 2.0 * (4.0 - 0.25)) < 1e-9); // 4 chords of 90 deg: squares
  return EXIT_SUCCESS;
}

/// The sweep (edge set-up shared by the planes of a depth interval, parallel over chunks of
/// hexahedra) equals slicing every hexahedron by every plane one at a time: same triangle
/// count and area per plane, on a curved grid with planes through nodes included.
int TestSweepEqualsDirect()
{
  SyntheticGridData data = Cylinder(9, 41, 7);
  StructuredGrid g = Wrap(data);
  const std::vector<Hexahedron> hexes = GridHexahedra(g, one);
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, -0.5, 0.8));
  double lo, hi;
  DepthRange(g, n, lo, hi);
  std::vector<double> d;
  for (int k = 0; k < 97; ++k)
    d.push_back(hi - (k + 0.5) * (hi - lo) / 97);
  d.push_back(glm::dot(n, g.Point(g.NodeIndex(4, 20, 3)))); // exactly through a node
  std::vector<SliceTriangles> swept;
  SliceHexahedra(hexes, n, d, swept);
  for (std::size_t k = 0; k < d.size(); ++k)
  {
    SliceTriangles direct;
    for (const Hexahedron& h : hexes)
      SliceHexahedron(h, n, d[k], direct);
    CF_CHECK_MSG(direct.NumberOfTriangles() == swept[k].NumberOfTriangles(),
      "plane " << k << ": " << direct.NumberOfTriangles() << " vs "
               << swept[k].NumberOfTriangles());
    CF_CHECK(std::abs(SliceArea(direct) - SliceArea(swept[k])) <= 1e-12 * SliceArea(direct));
  }
  return EXIT_SUCCESS;
}

/// Hidden cells are left out: on the unit-cube lattice, hiding the cells with i = 1 removes
/// exactly a quarter of the cross-section z = 0.5 (4 x 4 x 4 cells); clusters keep what has
/// any visible cell.
int TestHiddenCells()
{
  SyntheticGridData data = Cube(5);
  StructuredGrid g = Wrap(data);
  std::vector<std::uint8_t> hidden(64, 0);
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      hidden[(k * 4 + j) * 4 + 1] = 1;
  std::vector<SliceTriangles> all, some, clusters;
  SliceHexahedra(GridHexahedra(g, one), glm::dvec3(0, 0, 1), { 0.5 }, all);
  SliceHexahedra(GridHexahedra(g, one, hidden.data()), glm::dvec3(0, 0, 1), { 0.5 }, some);
  const int two[3] = { 2, 2, 2 };
  SliceHexahedra(GridHexahedra(g, two, hidden.data()), glm::dvec3(0, 0, 1), { 0.5 }, clusters);
  CF_CHECK(GridHexahedra(g, one, hidden.data()).size() == 48);
  CF_CHECK(std::abs(SliceArea(some[0]) - 0.75 * SliceArea(all[0])) < 1e-12);
  CF_CHECK(std::abs(SliceArea(clusters[0]) - SliceArea(all[0])) < 1e-12);
  return EXIT_SUCCESS;
}

/// Periodic wrapping: triangles unwrapped across the seam xi_j = P are cut there, x and xi
/// linearly, and shifted into [0, P]; the union (area) is unchanged and x stays the linear
/// image of xi on every piece.
int TestPeriodicWrap()
{
  const double P = 10.0, period[3] = { 0.0, P, 0.0 };
  SliceTriangles t;
  // x = (xi_i, xi_j, 0) for the unwrapped coordinates: spans j 9.2 .. 11.5 (one seam),
  // -0.5 .. 0.5 (one seam, below 0) and 3 .. 4 (none).
  const glm::dvec3 tris[3][3] = { { { 0, 9.2, 0 }, { 1, 11.5, 0 }, { 0.5, 10.4, 0 } },
    { { 2, -0.5, 0 }, { 3, 0.5, 0 }, { 2, 0.25, 0 } }, { { 4, 3, 0 }, { 5, 4, 0 }, { 4, 4, 0 } } };
  for (const auto& tri : tris)
    for (const glm::dvec3& xi : tri)
    {
      t.X.push_back(glm::dvec3(xi.x, xi.y, 0.0));
      t.Xi.push_back(xi);
    }
  const double area = SliceArea(t);
  WrapPeriodic(t, period);
  std::cout << "periodic wrap: 3 triangles -> " << t.NumberOfTriangles() << std::endl;
  CF_CHECK(std::abs(SliceArea(t) - area) < 1e-12 * area);
  CF_CHECK(t.NumberOfTriangles() >= 5);
  for (std::size_t v = 0; v < t.X.size(); ++v)
  {
    CF_CHECK(t.Xi[v].y >= 0.0 && t.Xi[v].y <= P);
    // x_j = xi_j up to whole periods, within the piece's own shift.
    const double shift = t.X[v].y - t.Xi[v].y;
    CF_CHECK(std::abs(shift - P * std::round(shift / P)) < 1e-12);
    CF_CHECK(t.X[v].x == t.Xi[v].x);
  }
  return EXIT_SUCCESS;
}

/// Folded and degenerate cells: finite geometry, no crash.
int TestFoldedAndDegenerate()
{
  SyntheticParameters p;
  p.Case = SyntheticCase::Folded;
  p.Dims[0] = p.Dims[1] = p.Dims[2] = 9;
  SyntheticGridData data = GenerateSyntheticGrid(p);
  // Collapse a face too (coincident points): plane k = 1 onto k = 0 for i < 3.
  for (int j = 0; j < 9; ++j)
    for (int i = 0; i < 3; ++i)
      for (int a = 0; a < 3; ++a)
        data.Points[3 * ((1 * 9 + j) * 9 + i) + a] = data.Points[3 * ((0 * 9 + j) * 9 + i) + a];
  StructuredGrid g = Wrap(data);
  std::vector<double> d;
  for (int k = 0; k <= 16; ++k)
    d.push_back(0.5 * k);
  std::vector<SliceTriangles> s;
  SliceHexahedra(GridHexahedra(g, one), glm::normalize(glm::dvec3(1, 0.2, 0.1)), d, s);
  std::size_t tris = 0;
  for (const auto& t : s)
  {
    tris += t.NumberOfTriangles();
    for (std::size_t v = 0; v < t.X.size(); ++v)
      for (int a = 0; a < 3; ++a)
        CF_CHECK(std::isfinite(t.X[v][a]) && std::isfinite(t.Xi[v][a]));
  }
  CF_CHECK(tris > 0);
  CF_CHECK(std::isfinite(TotalArea(s)));
  return EXIT_SUCCESS;
}
}

int TestSliceGeometry(int, char*[])
{
  if (TestUnitCubeHexagon() != EXIT_SUCCESS)
    return EXIT_FAILURE;
  for (SyntheticCase c : { SyntheticCase::Affine, SyntheticCase::Sheared })
    if (TestAffineGrid(c) != EXIT_SUCCESS)
      return EXIT_FAILURE;
  for (int (*test)() : { TestCurvedGrid, TestSweepEqualsDirect, TestHiddenCells, TestPeriodicWrap,
         TestFoldedAndDegenerate })
    if (test() != EXIT_SUCCESS)
      return EXIT_FAILURE;
  return EXIT_SUCCESS;
}
