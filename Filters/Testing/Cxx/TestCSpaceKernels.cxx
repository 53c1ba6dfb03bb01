// SPDX-License-Identifier: BSD-3-Clause
// Kernel-level checks of CSpaceTransformKernel (and CSpacePathKernel's seeds and sample
// summary), without any pipeline.
#include "CSpacePathKernel.h"
#include "CSpaceTestUtilities.h"
#include "CSpaceTransformKernel.h"

#include <cmath>
#include <vector>

using namespace curviflow;

namespace
{
StructuredGrid MakeGrid(
  const int dims[3], std::vector<double>& pts, glm::dvec3 (*map)(double, double, double))
{
  pts.resize(3 * std::size_t(dims[0]) * dims[1] * dims[2]);
  std::size_t n = 0;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i, ++n)
      {
        const glm::dvec3 x = map(i, j, k);
        pts[3 * n] = x.x;
        pts[3 * n + 1] = x.y;
        pts[3 * n + 2] = x.z;
      }
  StructuredGrid g;
  for (int a = 0; a < 3; ++a)
    g.Dims[a] = dims[a];
  g.Points = pts.data();
  return g;
}
glm::dvec3 Quadratic(double i, double j, double k)
{
  return glm::dvec3(0.5 * i * i + i, 2.0 * j + 0.1 * j * j, k);
}

int CheckSolidCellRanges()
{
  // The shared-edge path for solid grids equals the per-cell one, also on a skewed, twisted
  // grid with a collapsed edge (scaled Jacobian 0) and a folded node.
  const int wdims[3] = { 6, 5, 4 };
  std::vector<double> wpts;
  StructuredGrid warped = MakeGrid(wdims, wpts,
    [](double i, double j, double k)
    {
      const double t = 0.3 * k;
      return glm::dvec3((i + 0.4 * j) * std::cos(t) - j * std::sin(t),
        (i + 0.4 * j) * std::sin(t) + j * std::cos(t), k + 0.1 * i * j);
    });
  wpts[3 * 7] = wpts[3 * 8]; // node 7 onto node 8: a zero-length i edge
  wpts[3 * 7 + 1] = wpts[3 * 8 + 1];
  wpts[3 * 7 + 2] = wpts[3 * 8 + 2];
  wpts[3 * 40 + 0] += 3.0; // node 40 pushed past its +i neighbour: folded cells
  const std::int64_t numCells = NumberOfCells(warped);
  std::vector<EdgeReal> edges(9 * warped.NumberOfNodes());
  std::vector<double> minJ(numCells), maxJ(numCells), exactMin(numCells), exactMax(numCells);
  UnitEdges(warped, 0, warped.NumberOfNodes(), edges.data());
  int collapsed = 0, negative = 0;
  for (std::int64_t c = 0; c < numCells; ++c)
  {
    CellScaledJacobianRange(warped, c, exactMin[c], exactMax[c]);
    collapsed += exactMin[c] == 0.0;
    negative += exactMin[c] < 0.0;
  }
  // Single-precision edges: within the stated error everywhere, exact where a decision is
  // close (a tolerance equal to one cell's exact minimum puts that cell on the threshold),
  // and the classification the same as from the exact ranges.
  for (const double tolerance : { 1e-6, exactMin[numCells / 2], 0.3 })
  {
    SolidCellScaledJacobianRanges(
      warped, edges.data(), tolerance, 0, numCells, minJ.data(), maxJ.data());
    std::vector<std::uint8_t> flags(numCells, 0), exactFlags(numCells, 0);
    ClassifyCells(minJ.data(), maxJ.data(), 1, tolerance, 0, numCells, flags.data());
    ClassifyCells(exactMin.data(), exactMax.data(), 1, tolerance, 0, numCells, exactFlags.data());
    for (std::int64_t c = 0; c < numCells; ++c)
    {
      CF_CHECK(std::abs(exactMin[c] - minJ[c]) <= ScaledJacobianFloatError &&
        std::abs(exactMax[c] - maxJ[c]) <= ScaledJacobianFloatError);
      const bool near =
        std::abs(std::abs(exactMin[c]) - tolerance) < 1e-6 || std::abs(exactMin[c]) < 1e-6;
      CF_CHECK(!near || std::abs(exactMin[c] - minJ[c]) < 1e-12);
      CF_CHECK(flags[c] == exactFlags[c]);
      CF_CHECK((minJ[c] + maxJ[c] > 0.0) == (exactMin[c] + exactMax[c] > 0.0));
    }
    // Ranges that start and end inside rows of cells give the same values.
    std::vector<double> splitMin(numCells), splitMax(numCells);
    const std::int64_t cuts[] = { 0, 3, 4, 17, numCells - 2, numCells };
    for (int r = 0; r + 1 < 6; ++r)
    {
      SolidCellScaledJacobianRanges(
        warped, edges.data(), tolerance, cuts[r], cuts[r + 1], splitMin.data(), splitMax.data());
    }
    CF_CHECK(splitMin == minJ && splitMax == maxJ);
  }
  CF_CHECK(collapsed >= 1 && negative >= 1);
  return EXIT_SUCCESS;
}
}

namespace
{
/// CSpacePathKernel's helpers of the path studies: the seeds and the sample summary.
int CheckPathStudyHelpers()
{
  // The path studies' seeds: reproducible, at least one node inside every face.
  const int sdims[3] = { 5, 9, 40 };
  const std::vector<glm::dvec3> seeds = InteriorSeeds(sdims, 500, 7);
  CF_CHECK(seeds.size() == 500 && InteriorSeeds(sdims, 500, 7) == seeds);
  CF_CHECK(InteriorSeeds(sdims, 500, 8) != seeds);
  for (const glm::dvec3& xi : seeds)
    for (int a = 0; a < 3; ++a)
      CF_CHECK(xi[a] >= 1.0 && xi[a] <= sdims[a] - 2.0);
  // The sample summary: median, 90th percentile (index floor(0.9 m)) and maximum.
  const SampleSummary ten = SummaryOfSorted({ 1, 2, 3, 4, 5, 6, 7, 8, 9, 11 });
  CF_CHECK(ten.Median == 6 && ten.P90 == 11 && ten.Maximum == 11);
  const SampleSummary one = SummaryOfSorted({ 0.25 });
  CF_CHECK(one.Median == 0.25 && one.P90 == 0.25 && one.Maximum == 0.25);
  const SampleSummary none = SummaryOfSorted({});
  CF_CHECK(none.Median == 0 && none.P90 == 0 && none.Maximum == 0);
  return EXIT_SUCCESS;
}

}

int TestCSpaceKernels(int, char*[])
{
  // Texel counts: explicit, oversampled, power of two, flat axes.
  CF_CHECK(TexelCount(40, 0, 1.0, false) == 40);
  CF_CHECK(TexelCount(40, 0, 1.0, true) == 64);
  CF_CHECK(TexelCount(30, 0, 1.0, true) == 32);
  CF_CHECK(TexelCount(16, 0, 2.0, false) == 31);
  CF_CHECK(TexelCount(16, 20, 1.0, false) == 20);
  CF_CHECK(TexelCount(1, 0, 4.0, true) == 1);

  // Texel convention: first and last texel centres on the first and last nodes.
  TextureAxis ax;
  ax.Nodes = 40;
  ax.Texels = 64;
  CF_CHECK(ax.XiOfTexel(0) == 0.0 && std::abs(ax.XiOfTexel(63) - 39.0) < 1e-12);
  CF_CHECK(std::abs(ax.VelocityScale() - 63.0 / (39.0 * 64.0)) < 1e-15);

  // Second-order differences are exact for quadratics, at boundaries too.
  const int dims[3] = { 6, 5, 4 };
  std::vector<double> pts;
  StructuredGrid g = MakeGrid(dims, pts, Quadratic);
  for (int i = 0; i < dims[0]; ++i)
  {
    const glm::dvec3 d = AxisDerivative(g, i, 2, 1, 0);
    CF_CHECK_MSG(std::abs(d.x - (i + 1.0)) < 1e-12, "i=" << i << " d=" << d.x);
  }
  for (int j = 0; j < dims[1]; ++j)
  {
    const glm::dvec3 d = AxisDerivative(g, 1, j, 1, 1);
    CF_CHECK(std::abs(d.y - (2.0 + 0.2 * j)) < 1e-12);
  }
  // Next to a hole the stencil becomes one-sided: second order (exact for quadratics) where
  // two valid nodes remain on one side, first order where only one does.
  std::vector<std::uint8_t> flags(pts.size() / 3, 0);
  flags[g.NodeIndex(2, 2, 1)] = NodeBlanked;
  g.NodeFlags = flags.data();
  CF_CHECK(std::abs(AxisDerivative(g, 3, 2, 1, 0).x - 4.0) < 1e-12);
  CF_CHECK(std::abs(AxisDerivative(g, 1, 2, 1, 0).x - 1.5) < 1e-12); // x1 - x0
  flags[g.NodeIndex(0, 2, 1)] = NodeBlanked;
  CF_CHECK(AxisDerivative(g, 1, 2, 1, 0) == glm::dvec3(0.0)); // no valid neighbour
  g.NodeFlags = nullptr;

  // Exact solve for a regular matrix; regularised solve stays finite for singular ones.
  const glm::dmat3 m(glm::dvec3(2, 0.1, 0), glm::dvec3(0.3, 1, 0.2), glm::dvec3(0, 0.4, 3));
  const glm::dvec3 v(1, -2, 0.5);
  NodeSolution s = SolveRegularised(m, v, 1e-7);
  CF_CHECK(!s.Regularised);
  CF_CHECK(glm::length(m * s.U - v) < 1e-14);
  CF_CHECK(std::abs(s.Det - glm::determinant(m)) < 1e-14);
  CF_CHECK(std::abs(SolveRegularised(glm::dmat3(1.0), v, 1e-7).RCond - 1.0) < 1e-15);

  const glm::dmat3 zero(0.0);
  s = SolveRegularised(zero, v, 1e-7);
  CF_CHECK(s.Regularised && s.U == glm::dvec3(0.0) && s.RCond == 0.0);
  // Rank 2 (collapsed column): the solution is the minimum-norm least-squares one.
  const glm::dmat3 rank2(glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 0), glm::dvec3(0, 0, 2));
  s = SolveRegularised(rank2, glm::dvec3(3, 5, 4), 1e-7);
  CF_CHECK(s.Regularised);
  CF_CHECK(std::abs(s.U.x - 3.0) < 1e-9 && s.U.y == 0.0 && std::abs(s.U.z - 2.0) < 1e-9);
  // Rank 1 with huge and tiny scales: finite.
  const glm::dmat3 rank1(glm::dvec3(1e150, 1e150, 0), glm::dvec3(2e150, 2e150, 0), glm::dvec3(0.0));
  s = SolveRegularised(rank1, glm::dvec3(1, 1, 1), 1e-7);
  CF_CHECK(std::isfinite(s.U.x) && std::isfinite(s.U.y) && std::isfinite(s.U.z));
  const glm::dmat3 tiny = 1e-200 * m;
  s = SolveRegularised(tiny, 1e-200 * v, 1e-7);
  CF_CHECK(!s.Regularised && glm::length(m * s.U - v) < 1e-12);

  // Jacobi eigen-decomposition.
  const glm::dmat3 sym(glm::dvec3(4, 1, 0.5), glm::dvec3(1, 3, 0.2), glm::dvec3(0.5, 0.2, 1));
  glm::dvec3 lam;
  glm::dmat3 vec;
  SymmetricEigen(sym, lam, vec);
  for (int i = 0; i < 3; ++i)
  {
    CF_CHECK(glm::length(sym * vec[i] - lam[i] * vec[i]) < 1e-12);
  }

  // Periodic detection: a closed ring along j, not along i or k.
  const int rdims[3] = { 4, 9, 4 };
  std::vector<double> rpts;
  StructuredGrid ring = MakeGrid(rdims, rpts,
    [](double i, double j, double k)
    {
      const double th = j * 2.0 * 3.14159265358979323846 / 8.0;
      return glm::dvec3((1 + i) * std::cos(th), (1 + i) * std::sin(th), k);
    });
  CF_CHECK(!DetectPeriodicAxis(ring, 0, 1e-6));
  CF_CHECK(DetectPeriodicAxis(ring, 1, 1e-6));
  CF_CHECK(!DetectPeriodicAxis(ring, 2, 1e-6));
  // Across the seam the central difference wraps: derivative at j = 0 equals the one at j = 8.
  ring.Periodic[1] = true;
  const glm::dvec3 d0 = AxisDerivative(ring, 1, 0, 1, 1), d8 = AxisDerivative(ring, 1, 8, 1, 1);
  CF_CHECK(glm::length(d0 - d8) < 1e-14);
  CF_CHECK(std::abs(d0.x) < 1e-14 && d0.y > 0.0);

  // Cell classification: a left-handed grid is not folded.
  const int cdims[3] = { 3, 3, 3 };
  std::vector<double> cpts;
  StructuredGrid mirror =
    MakeGrid(cdims, cpts, [](double i, double j, double k) { return glm::dvec3(-i, j, k); });
  double lo, hi;
  CellScaledJacobianRange(mirror, 0, lo, hi);
  CF_CHECK(std::abs(lo + 1.0) < 1e-15 && std::abs(hi + 1.0) < 1e-15);
  std::uint8_t cf = 0;
  ClassifyCells(&lo, &hi, -1, 1e-6, 0, 1, &cf);
  CF_CHECK(cf == 0);
  ClassifyCells(&lo, &hi, +1, 1e-6, 0, 1, &cf);
  CF_CHECK(cf == CellFolded);

  if (CheckPathStudyHelpers() != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }

  return CheckSolidCellRanges();
}
