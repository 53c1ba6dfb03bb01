// SPDX-License-Identifier: BSD-3-Clause
// Boundary-subdivision slicing kernel (no OpenGL): areas equal to the per-cell slices and to the
// analytic cross-sections, exact C-Space coordinates on affine grids, loop counts and holes on
// annuli (open sector, periodic O-grid, O-grid whose coincident seam faces must cancel), xi
// error falling with the refinement depth, seam unwrapping, degenerate and folded grids, and
// the blunt fin when the shared data are present (without them the synthetic checks still run
// and the test reports skipped, 125).
#include "BoundarySliceKernel.h"
#include "CellLocationKernel.h"
#include "CurviFlowData.h"
#include "CurviFlowTestMacros.h"
#include "SliceGeometryKernel.h"
#include "SyntheticGrids.h"

#include "vtkPoints.h"

#include <chrono>
#include <cmath>
#include <vector>

using namespace curviflow;

namespace
{
StructuredGrid Wrap(const SyntheticGridData& g, bool periodicJ = false)
{
  StructuredGrid s;
  for (int a = 0; a < 3; ++a)
    s.Dims[a] = g.Dims[a];
  s.Points = g.Points.data();
  s.Periodic[1] = periodicJ;
  return s;
}

SyntheticGridData Generate(
  SyntheticCase c, int ni, int nj, int nk, double sector = 360.0, bool axis = false)
{
  SyntheticParameters p;
  p.Case = c;
  p.Dims[0] = ni;
  p.Dims[1] = nj;
  p.Dims[2] = nk;
  p.SectorAngle = sector;
  p.IncludeAxis = axis;
  return GenerateSyntheticGrid(p);
}

double PerCellArea(const StructuredGrid& g, const glm::dvec3& n, double d)
{
  const int one[3] = { 1, 1, 1 };
  std::vector<SliceTriangles> s;
  SliceHexahedra(GridHexahedra(g, one), n, { d }, s);
  return SliceArea(s[0]);
}

double Relative(double a, double b)
{
  return std::abs(a - b) / std::max(std::abs(b), 1e-300);
}

bool Finite(const SliceTriangles& t)
{
  for (std::size_t v = 0; v < t.X.size(); ++v)
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(t.X[v][a]) || !std::isfinite(t.Xi[v][a]))
        return false;
  return t.X.size() == t.Xi.size() && t.X.size() % 3 == 0;
}

bool Same(const SliceTriangles& a, const SliceTriangles& b)
{
  return a.X == b.X && a.Xi == b.Xi;
}

/// Signed area of a closed loop about the unit normal n.
double LoopArea(const std::vector<glm::dvec3>& loop, const glm::dvec3& n)
{
  double a = 0.0;
  for (std::size_t k = 1; k + 1 < loop.size(); ++k)
    a += 0.5 * glm::dot(n, glm::cross(loop[k] - loop[0], loop[k + 1] - loop[0]));
  return a;
}

/// Largest |xi interpolated at a triangle's centroid - xi located there| (max norm, unwrapped
/// along j with period @p period when > 0; their mean in @p mean), and the number of centroids
/// outside the grid; over every triangle, or about @p samples evenly strided ones.
double CentroidXiError(const StructuredCellLocator& loc, const SliceTriangles& t, double period,
  std::size_t& outside, double* mean = nullptr, std::size_t samples = 0)
{
  double err = 0.0, sum = 0.0;
  outside = 0;
  const std::size_t n = t.NumberOfTriangles();
  const std::size_t stride = samples > 0 && n > samples ? (n + samples - 1) / samples : 1;
  std::size_t tested = 0;
  for (std::size_t k = 0; k + 2 < t.X.size(); k += 3 * stride)
  {
    ++tested;
    const glm::dvec3 c = (t.X[k] + t.X[k + 1] + t.X[k + 2]) / 3.0;
    const glm::dvec3 interp = (t.Xi[k] + t.Xi[k + 1] + t.Xi[k + 2]) / 3.0;
    glm::dvec3 xi;
    if (!loc.Locate(c, xi))
    {
      ++outside;
      continue;
    }
    if (period > 0.0)
      xi.y += period * std::round((interp.y - xi.y) / period);
    double e = 0.0;
    for (int a = 0; a < 3; ++a)
      e = std::max(e, std::abs(xi[a] - interp[a]));
    err = std::max(err, e);
    sum += e;
  }
  if (mean)
    *mean = sum / std::max(1.0, double(tested - outside));
  return err;
}

/// Affine and sheared grids: boundary slices equal the per-cell slices and the analytic
/// cross-section (the whole block as one hexahedron), at every depth; every vertex's xi maps
/// back onto its x by the affine map; SliceAll equals plane-by-plane Slice bit for bit.
int CheckAffine(SyntheticCase c)
{
  SyntheticGridData data = Generate(c, 9, 7, 6);
  StructuredGrid g = Wrap(data);
  BoundarySlicer slicer;
  CF_CHECK(slicer.Build(g));
  CF_CHECK(slicer.NumberOfBoundaryTriangles() == 4 * (8 * 6 + 6 * 5 + 8 * 5));
  CF_CHECK(slicer.NumberOfOpenEdges() == 0);
  const glm::dvec3 origin = g.Point(0);
  const glm::dmat3 A(g.Point(g.NodeIndex(1, 0, 0)) - origin, g.Point(g.NodeIndex(0, 1, 0)) - origin,
    g.Point(g.NodeIndex(0, 0, 1)) - origin);
  const int whole[3] = { 8, 6, 5 };
  for (const glm::dvec3& n :
    { glm::dvec3(0.3, -0.5, 0.8), glm::dvec3(1.0, 1.0, 1.0), glm::dvec3(-0.2, 0.9, 0.1) })
  {
    double lo, hi;
    DepthRange(g, n, lo, hi);
    std::vector<double> d;
    for (int k = 1; k < 12; ++k)
      d.push_back(lo + (hi - lo) * k / 12.0);
    std::vector<SliceTriangles> analytic;
    SliceHexahedra(GridHexahedra(g, whole), n, d, analytic);
    for (int depth : { 0, 2 })
    {
      std::vector<SliceTriangles> all;
      const BoundarySliceStatistics stats = slicer.SliceAll(n, d, depth, all);
      CF_CHECK(stats.DroppedLoops == 0 && stats.FailedFills == 0);
      for (std::size_t k = 0; k < d.size(); ++k)
      {
        const double area = SliceArea(all[k]), exact = SliceArea(analytic[k]);
        CF_CHECK_MSG(
          Relative(area, exact) < 1e-12 && Relative(PerCellArea(g, n, d[k]), exact) < 1e-12,
          SyntheticCaseName(c) << " plane " << k << " depth " << depth << ": " << area << " vs "
                               << exact);
        SliceTriangles one;
        slicer.Slice(n, d[k], depth, one);
        CF_CHECK(Same(one, all[k]));
        std::vector<std::vector<glm::dvec3>> loops;
        CF_CHECK(slicer.Contours(n, d[k], loops) == 0 && loops.size() == 1);
        CF_CHECK(LoopArea(loops[0], glm::normalize(n)) > 0.0);
        for (std::size_t v = 0; v < all[k].X.size(); ++v)
          CF_CHECK_MSG(glm::length(A * all[k].Xi[v] + origin - all[k].X[v]) < 1e-12,
            "xi " << all[k].Xi[v].x << " " << all[k].Xi[v].y << " " << all[k].Xi[v].z);
      }
    }
    // Planes missing the block, touching its lowest corner (nothing: f == 0 is positive),
    // and through its highest one.
    SliceTriangles t;
    slicer.Slice(n, lo - 1.0, 2, t);
    slicer.Slice(n, hi + 1.0, 2, t);
    slicer.Slice(n, lo, 2, t);
    CF_CHECK(t.NumberOfTriangles() == 0);
  }
  std::cout << SyntheticCaseName(c) << ": 33 oblique planes x depths 0, 2 equal the analytic "
            << "cross-sections to 1e-12" << std::endl;
  return EXIT_SUCCESS;
}

/// An annulus (or sector of one) of 9 x 33 x 5 nodes, cut by planes z = const.
struct Annulus
{
  const char* Name;
  double Sector;
  bool Periodic;
  std::size_t Loops; // for z = const
};

/// Annuli cut across their axis by z = const (planes through nodes and between them): the
/// per-cell area, the expected loops, no filled hole (every centroid inside the grid).
int CheckAnnulusAcrossAxis(const Annulus& an, const StructuredGrid& g, const BoundarySlicer& slicer,
  const StructuredCellLocator& loc)
{
  const double pi = 3.14159265358979323846;
  const double period = an.Periodic ? 32.0 : 0.0;
  const glm::dvec3 z(0, 0, 1);
  // z = 0 touches the block from outside (nothing: f == 0 is positive), z = 1 is its top face.
  for (double d : { 0.0, 1.0 })
  {
    SliceTriangles t;
    slicer.Slice(z, d, 2, t);
    CF_CHECK_MSG(std::abs(SliceArea(t) - PerCellArea(g, z, d)) <= 1e-10 * PerCellArea(g, z, 0.5),
      an.Name << " z = " << d << ": " << SliceArea(t) << " vs " << PerCellArea(g, z, d));
  }
  for (double d : { 0.25, 0.37, 0.5, 0.99 })
  {
    std::vector<std::vector<glm::dvec3>> loops;
    CF_CHECK(slicer.Contours(z, d, loops) == 0);
    CF_CHECK_MSG(loops.size() == an.Loops, an.Name << ": " << loops.size() << " loops");
    if (an.Loops == 2)
    {
      // Outer circle counter-clockwise, the hole (r = 0.5) clockwise.
      const double a0 = LoopArea(loops[0], z), a1 = LoopArea(loops[1], z);
      CF_CHECK(std::min(a0, a1) < 0.0 && std::max(a0, a1) > 0.0);
      const double hole = -std::min(a0, a1); // inscribed 32-gon of r = 0.5
      CF_CHECK(hole < pi * 0.25 && hole > 0.99 * pi * 0.25);
    }
    for (int depth = 0; depth <= 3; ++depth)
    {
      SliceTriangles t;
      slicer.Slice(z, d, depth, t);
      const double perCell = PerCellArea(g, z, d);
      CF_CHECK_MSG(Relative(SliceArea(t), perCell) < 1e-10,
        an.Name << " z = " << d << " depth " << depth << ": " << SliceArea(t) << " vs " << perCell);
      std::size_t outside;
      CentroidXiError(loc, t, period, outside);
      CF_CHECK_MSG(outside == 0, an.Name << ": " << outside << " centroids outside the grid");
      CF_CHECK(Finite(t));
    }
    // A triangle budget: depth 3 asked with room for depth 1's triangles gives depth 1's
    // slice exactly (the levels beyond are left out whole), and says so; room for all of
    // depth 3 changes nothing.
    SliceTriangles one, three, capped, roomy;
    slicer.Slice(z, d, 1, one);
    slicer.Slice(z, d, 3, three);
    CF_CHECK(slicer.Slice(z, d, 3, capped, one.NumberOfTriangles()).ShallowPlanes == 1);
    CF_CHECK_MSG(capped.X == one.X && capped.Xi == one.Xi,
      an.Name << ": " << capped.NumberOfTriangles() << " vs " << one.NumberOfTriangles());
    CF_CHECK(one.NumberOfTriangles() < three.NumberOfTriangles());
    CF_CHECK(slicer.Slice(z, d, 3, roomy, three.NumberOfTriangles()).ShallowPlanes == 0);
    CF_CHECK(roomy.X == three.X);
  }
  return EXIT_SUCCESS;
}

/// Annuli cut by oblique planes: no dropped loop, the per-cell area, no filled hole.
int CheckAnnulusOblique(const Annulus& an, const StructuredGrid& g, const BoundarySlicer& slicer,
  const StructuredCellLocator& loc)
{
  const double period = an.Periodic ? 32.0 : 0.0;
  for (const glm::dvec3& n :
    { glm::dvec3(0.3, 0.2, 1.0), glm::dvec3(1.0, 0.4, 0.3), glm::dvec3(0.0, 1.0, 0.05) })
  {
    double lo, hi;
    DepthRange(g, n, lo, hi);
    std::vector<double> d;
    for (int k = 0; k < 9; ++k)
      d.push_back(lo + (hi - lo) * (k + 0.5) / 9.0);
    std::vector<SliceTriangles> all;
    CF_CHECK(slicer.SliceAll(n, d, 1, all).DroppedLoops == 0);
    for (std::size_t k = 0; k < d.size(); ++k)
    {
      const double perCell = PerCellArea(g, n, d[k]);
      CF_CHECK_MSG(Relative(SliceArea(all[k]), perCell) < 1e-10,
        an.Name << " oblique plane " << k << ": " << SliceArea(all[k]) << " vs " << perCell);
      std::size_t outside;
      CentroidXiError(loc, all[k], period, outside);
      CF_CHECK(outside == 0);
    }
  }
  return EXIT_SUCCESS;
}

/// Annuli: an open sector, a periodic O-grid, and an O-grid whose seam is not flagged periodic
/// (its coincident seam faces must cancel).
int CheckAnnuli()
{
  for (const Annulus& an : { Annulus{ "open sector 270 deg", 270.0, false, 1 },
         Annulus{ "periodic O-grid", 360.0, true, 2 },
         Annulus{ "O-grid, seam not flagged (coincident faces cancel)", 360.0, false, 2 } })
  {
    SyntheticGridData data = Generate(SyntheticCase::Cylinder, 9, 33, 5, an.Sector);
    StructuredGrid g = Wrap(data, an.Periodic);
    BoundarySlicer slicer;
    CF_CHECK(slicer.Build(g));
    StructuredCellLocator loc;
    CF_CHECK(loc.Build(g));
    CF_CHECK_MSG(slicer.NumberOfOpenEdges() == 0, an.Name << ": " << slicer.NumberOfOpenEdges());
    if (CheckAnnulusAcrossAxis(an, g, slicer, loc) != EXIT_SUCCESS ||
      CheckAnnulusOblique(an, g, slicer, loc) != EXIT_SUCCESS)
      return EXIT_FAILURE;
    std::cout << an.Name << ": " << an.Loops << " loop(s) across the axis, areas = per cell"
              << std::endl;
  }
  return EXIT_SUCCESS;
}

/// Refinement: the xi interpolated at the triangle centroids approaches the located xi. And
/// the seam of the periodic O-grid: xi unwrapped within each triangle.
int CheckRefinementAndSeam()
{
  SyntheticGridData data = Generate(SyntheticCase::Cylinder, 9, 33, 5);
  StructuredGrid g = Wrap(data, true);
  BoundarySlicer slicer;
  CF_CHECK(slicer.Build(g));
  StructuredCellLocator loc;
  CF_CHECK(loc.Build(g));
  const glm::dvec3 n(0.0, 0.0, 1.0);
  double err[5], mean[5];
  std::size_t seamTriangles = 0;
  for (int depth = 0; depth <= 4; ++depth)
  {
    SliceTriangles t;
    slicer.Slice(n, 0.37, depth, t);
    std::size_t outside;
    err[depth] = CentroidXiError(loc, t, 32.0, outside, &mean[depth]);
    CF_CHECK(outside == 0);
    for (std::size_t k = 0; k + 2 < t.X.size(); k += 3)
    {
      // Unwrapped: span < half the period. Wrapped into [0, 32) each vertex on its own, the
      // triangles at the seam would span almost the whole period.
      double jlo = t.Xi[k].y, jhi = jlo, wlo = 32.0, whi = 0.0;
      for (int v = 0; v < 3; ++v)
      {
        const double j = t.Xi[k + v].y, w = j - 32.0 * std::floor(j / 32.0);
        jlo = std::min(jlo, j);
        jhi = std::max(jhi, j);
        wlo = std::min(wlo, w);
        whi = std::max(whi, w);
      }
      CF_CHECK_MSG(jhi - jlo < 16.0, "xi span across the seam: " << jhi - jlo);
      seamTriangles += whi - wlo > 16.0;
    }
    std::cout << "O-grid z = 0.37, depth " << depth << ": " << t.NumberOfTriangles()
              << " triangles (" << seamTriangles << " across the seam so far), centroid xi "
              << "error max " << err[depth] << " mean " << mean[depth] << std::endl;
  }
  CF_CHECK(seamTriangles > 0);
  // The mean error falls by more than 2.5 per level (second order inside the cells); the
  // largest error, at triangles straddling the cells' kinks, falls more slowly.
  for (int depth = 0; depth < 4; ++depth)
    CF_CHECK_MSG(mean[depth + 1] < mean[depth] / 2.5,
      "depth " << depth + 1 << ": " << mean[depth + 1] << " vs " << mean[depth]);
  CF_CHECK(err[4] < err[0] / 5.0 && err[4] < err[2] / 3.0);
  return EXIT_SUCCESS;
}

/// Cylinders with a singular axis (a collapsed face): the cylinder including its axis (one
/// loop, areas = per cell) and the paper's cylinder (finite output).
int CheckSingularAxis()
{
  SyntheticGridData data = Generate(SyntheticCase::Cylinder, 9, 33, 5, 360.0, true);
  StructuredGrid g = Wrap(data, true);
  BoundarySlicer slicer;
  CF_CHECK(slicer.Build(g));
  CF_CHECK(slicer.NumberOfOpenEdges() == 0);
  std::vector<std::vector<glm::dvec3>> loops;
  CF_CHECK(slicer.Contours(glm::dvec3(0, 0, 1), 0.37, loops) == 0 && loops.size() == 1);
  for (const glm::dvec3& n : { glm::dvec3(0, 0, 1), glm::dvec3(0.4, 0.3, 1.0) })
  {
    double lo, hi;
    DepthRange(g, n, lo, hi);
    for (int k = 0; k <= 8; ++k)
    {
      const double d = lo + (hi - lo) * k / 8.0;
      SliceTriangles t;
      slicer.Slice(n, d, 2, t);
      CF_CHECK(Finite(t));
      CF_CHECK_MSG(Relative(SliceArea(t), PerCellArea(g, n, d)) < 1e-10 ||
          std::abs(SliceArea(t) - PerCellArea(g, n, d)) < 1e-12,
        "cylinder with axis, plane " << k << ": " << SliceArea(t) << " vs "
                                     << PerCellArea(g, n, d));
    }
  }
  SyntheticParameters pp;
  pp.Case = SyntheticCase::PaperCylinder;
  SyntheticGridData paper = GenerateSyntheticGrid(pp);
  StructuredGrid pg = Wrap(paper, true);
  CF_CHECK(slicer.Build(pg));
  std::vector<SliceTriangles> all;
  slicer.SliceAll(glm::dvec3(0.2, 0.1, 1.0), { -0.5, 0.0, 0.3, 0.5, 0.77, 1.0, 1.5 }, 2, all);
  for (const auto& t : all)
    CF_CHECK(Finite(t));
  std::cout << "cylinders with a singular axis: one loop, areas = per cell" << std::endl;
  return EXIT_SUCCESS;
}

/// A slicer whose Build failed (a flat copy of @p g): nothing, no crash.
int CheckNotBuilt(const StructuredGrid& g)
{
  BoundarySlicer empty;
  StructuredGrid flat = g;
  flat.Dims[2] = 1;
  CF_CHECK(!empty.Build(flat) && !empty.IsBuilt());
  SliceTriangles t;
  empty.Slice(glm::dvec3(1, 0, 0), 1.0, 2, t);
  CF_CHECK(t.NumberOfTriangles() == 0);
  return EXIT_SUCCESS;
}

/// A folded grid with a collapsed face, then with a folded boundary too: finite output.
int CheckFolded()
{
  SyntheticGridData data = Generate(SyntheticCase::Folded, 9, 9, 9);
  for (int j = 0; j < 9; ++j)
    for (int i = 0; i < 3; ++i)
      for (int a = 0; a < 3; ++a)
        data.Points[3 * ((1 * 9 + j) * 9 + i) + a] = data.Points[3 * ((0 * 9 + j) * 9 + i) + a];
  StructuredGrid g = Wrap(data);
  BoundarySlicer slicer;
  std::vector<double> d;
  for (int k = 0; k <= 16; ++k)
    d.push_back(0.5 * k);
  // Then fold the boundary too: push two boundary nodes through their neighbours, so that
  // contour loops intersect themselves.
  for (int fold = 0; fold < 2; ++fold)
  {
    if (fold)
    {
      data.Points[3 * ((4 * 9 + 0) * 9 + 4)] += 1.5;     // node (4, 0, 4) on face j = 0
      data.Points[3 * ((0 * 9 + 4) * 9 + 6) + 1] -= 2.5; // node (6, 4, 0) on face k = 0
    }
    CF_CHECK(slicer.Build(g));
    long long failed = 0;
    std::size_t count = 0;
    for (const glm::dvec3& n : { glm::normalize(glm::dvec3(1, 0.2, 0.1)), glm::dvec3(1, 0, 0),
           glm::dvec3(0, 1, 0), glm::dvec3(0.1, 0.3, 1.0) })
    {
      std::vector<SliceTriangles> all;
      const BoundarySliceStatistics stats = slicer.SliceAll(n, d, 3, all);
      failed += stats.FailedFills + stats.DroppedLoops;
      for (const auto& t : all)
      {
        CF_CHECK(Finite(t));
        count += t.NumberOfTriangles();
      }
    }
    CF_CHECK(count > 0);
    std::cout << (fold ? "folded boundary" : "folded interior, collapsed face") << ": " << count
              << " triangles, finite; " << failed
              << " fills not covering their loops exactly or dropped loops" << std::endl;
  }
  return CheckNotBuilt(g);
}

/// Blunt fin planes: the expected loops, the per-cell area, no centroid outside the grid, and
/// the xi error at the centroids falling with the depth.
int CheckBluntFinPlanes(
  const StructuredGrid& g, const BoundarySlicer& slicer, const StructuredCellLocator& loc)
{
  struct Plane
  {
    glm::dvec3 N;
    double D;
    std::size_t Loops;
  };
  // A vertical plane y = 0.1 + 0.05 x runs inside the fin (y < 0.5) from its leading edge to
  // x = 8: two separate pieces. z = 1.2 cuts the C-shaped region round the fin in one loop.
  for (const Plane& pl : { Plane{ glm::dvec3(-0.05, 1.0, 0.0), 0.1, 2 },
         Plane{ glm::dvec3(0.0, 0.0, 1.0), 1.2, 1 }, Plane{ glm::dvec3(0.3, 0.5, 1.0), 2.0, 1 } })
  {
    std::vector<std::vector<glm::dvec3>> loops;
    CF_CHECK(slicer.Contours(pl.N, pl.D, loops) == 0);
    CF_CHECK(loops.size() == pl.Loops);
    const double perCell = PerCellArea(g, pl.N, pl.D);
    double maxErr[4], meanErr[4];
    for (int depth = 0; depth <= 3; ++depth)
    {
      SliceTriangles t;
      slicer.Slice(pl.N, pl.D, depth, t);
      CF_CHECK(Finite(t));
      std::size_t outside;
      // Locating every centroid on this clustered grid is slow: 1000 evenly strided samples.
      maxErr[depth] = CentroidXiError(loc, t, 0.0, outside, &meanErr[depth], 1000);
      std::cout << "blunt fin plane (" << pl.N.x << ", " << pl.N.y << ", " << pl.N.z
                << ").x = " << pl.D << ": " << loops.size() << " loop(s), depth " << depth << ": "
                << t.NumberOfTriangles() << " triangles, area " << SliceArea(t) << " (per cell "
                << perCell << "), centroid xi error max " << maxErr[depth] << " mean "
                << meanErr[depth] << ", " << outside << " centroids outside" << std::endl;
      CF_CHECK(outside == 0);
      CF_CHECK_MSG(Relative(SliceArea(t), perCell) < 1e-9, SliceArea(t) << " vs " << perCell);
    }
    // Refinement pays on the clustered grid too: the mean error falls by more than 2.4 per
    // level from depth 1 on, the largest by more than 4 from depth 1 to 3.
    for (int depth = 1; depth < 3; ++depth)
      CF_CHECK(meanErr[depth + 1] < meanErr[depth] / 2.4);
    CF_CHECK(maxErr[3] < maxErr[1] / 4.0);
  }
  return EXIT_SUCCESS;
}

/// 256 view-aligned blunt fin planes at depth 2 (timed): no dropped loop or failed fill, areas
/// equal to the per-cell slices, and equal to single Slice calls.
int CheckBluntFinSliceAll(const StructuredGrid& g, const BoundarySlicer& slicer)
{
  const glm::dvec3 view = glm::normalize(glm::dvec3(1.0, 1.0, 1.0));
  double lo, hi;
  DepthRange(g, view, lo, hi);
  std::vector<double> d;
  for (int k = 0; k < 256; ++k)
    d.push_back(lo + (hi - lo) * (k + 0.5) / 256.0);
  std::vector<SliceTriangles> all;
  const auto t0 = std::chrono::steady_clock::now();
  const BoundarySliceStatistics stats = slicer.SliceAll(view, d, 2, all);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t count = 0;
  for (const auto& t : all)
  {
    CF_CHECK(Finite(t));
    count += t.NumberOfTriangles();
  }
  std::cout << "blunt fin SliceAll: 256 planes, depth 2: " << count << " triangles in " << seconds
            << " s, " << stats.DroppedLoops << " dropped loops, " << stats.FailedFills
            << " failed fills" << std::endl;
  CF_CHECK(stats.DroppedLoops == 0 && stats.FailedFills == 0);
  const int one[3] = { 1, 1, 1 };
  std::vector<SliceTriangles> perCell;
  SliceHexahedra(GridHexahedra(g, one), view, d, perCell);
  double worst = 0.0;
  for (std::size_t k = 0; k < d.size(); ++k)
    worst = std::max(worst, Relative(SliceArea(all[k]), SliceArea(perCell[k])));
  std::cout << "blunt fin: worst relative area difference to the per-cell slices over the 256 "
            << "planes: " << worst << std::endl;
  CF_CHECK(worst < 1e-9);
  for (int k : { 40, 128, 200 })
  {
    SliceTriangles single;
    slicer.Slice(view, d[k], 2, single);
    CF_CHECK(Same(single, all[k]));
  }
  return EXIT_SUCCESS;
}

/// Planes through the blunt fin's extreme faces: x = max (the outflow face i = 39, planar),
/// y = 0 and z = 0 (the symmetry plane and the plate: touched from outside, nothing).
int CheckBluntFinExtremePlanes(const StructuredGrid& g, const BoundarySlicer& slicer)
{
  for (int a = 0; a < 3; ++a)
  {
    glm::dvec3 n(0.0);
    n[a] = 1.0;
    double nlo, nhi;
    DepthRange(g, n, nlo, nhi);
    for (double dd : { nlo, nhi })
    {
      SliceTriangles t;
      slicer.Slice(n, dd, 1, t);
      CF_CHECK(Finite(t));
      const double perCell = PerCellArea(g, n, dd);
      std::cout << "blunt fin plane x[" << a << "] = " << dd << ": area " << SliceArea(t)
                << " (per cell " << perCell << ")" << std::endl;
      CF_CHECK(std::abs(SliceArea(t) - perCell) <= 1e-9 * std::max(perCell, 1.0));
    }
  }
  return EXIT_SUCCESS;
}

/// The blunt fin of the shared data in @p dir: a closed boundary, then the checks above.
int CheckBluntFin(const std::string& dir)
{
  auto sg = cfdata::ReadPlot3D(dir + "/bluntfin/bluntfinxyz.bin", dir + "/bluntfin/bluntfinq.bin");
  CF_CHECK(sg != nullptr);
  std::vector<double> pts(3 * sg->GetNumberOfPoints());
  for (vtkIdType p = 0; p < sg->GetNumberOfPoints(); ++p)
    sg->GetPoint(p, &pts[3 * p]);
  StructuredGrid g;
  sg->GetDimensions(g.Dims);
  g.Points = pts.data();
  BoundarySlicer slicer;
  CF_CHECK(slicer.Build(g));
  StructuredCellLocator loc;
  CF_CHECK(loc.Build(g));
  std::cout << "blunt fin: " << slicer.NumberOfBoundaryTriangles() << " boundary triangles, "
            << slicer.NumberOfBoundaryVertices() << " vertices, " << slicer.NumberOfOpenEdges()
            << " open edges" << std::endl;
  CF_CHECK(slicer.NumberOfOpenEdges() == 0);
  if (CheckBluntFinPlanes(g, slicer, loc) != EXIT_SUCCESS ||
    CheckBluntFinSliceAll(g, slicer) != EXIT_SUCCESS ||
    CheckBluntFinExtremePlanes(g, slicer) != EXIT_SUCCESS)
    return EXIT_FAILURE;
  return EXIT_SUCCESS;
}
}

int TestBoundarySlice(int, char*[])
{
  const int skipped = 125; // VTK_SKIP_RETURN_CODE: the real data is missing
  const auto begin = std::chrono::steady_clock::now();
  auto elapsed = [&]()
  { return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(); };

  for (SyntheticCase c : { SyntheticCase::Affine, SyntheticCase::Sheared })
    if (CheckAffine(c) != EXIT_SUCCESS)
      return EXIT_FAILURE;
  if (CheckAnnuli() != EXIT_SUCCESS || CheckRefinementAndSeam() != EXIT_SUCCESS ||
    CheckSingularAxis() != EXIT_SUCCESS || CheckFolded() != EXIT_SUCCESS)
    return EXIT_FAILURE;

  const std::string dir = cfdata::DataDirectory();
  if (dir.empty())
  {
    std::cout << "shared/data not found: blunt-fin checks skipped" << std::endl;
    return skipped;
  }
  if (CheckBluntFin(dir) != EXIT_SUCCESS)
    return EXIT_FAILURE;
  std::cout << "test time " << elapsed() << " s" << std::endl;
  return EXIT_SUCCESS;
}
