// SPDX-License-Identifier: BSD-3-Clause
// The DeltaWingVortex case (issue 25, "test grids of the kind that broke"): a conical grid over
// a delta wing, graded 1e4 (and 1e6) towards the wing, whose i = 0 face collapses to the apex
// line, with a pair of conical leading-edge vortices. (1) The grading and the apex line;
// (2) ExactIndexVelocity against CSpaceTransformKernel's M^-1 v at interior nodes, converging
// at second order; (3) the no-slip wing: zero velocity on j = 0, found by
// vtkCurvilinearWallFilter; (4) an analytic streamline released near the core winds about it;
// (5) vtkCurvilinearFlowSource and vtkCToCSpaceResample on the case.
#include "CSpaceTestUtilities.h"
#include "CSpaceTransformKernel.h"
#include "SyntheticGrids.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkCurvilinearWallFilter.h"

#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStructuredGrid.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

using namespace curviflow;

namespace
{
constexpr double Pi = 3.14159265358979323846;

SyntheticParameters DeltaWing(int ni, int nj, int nk, double ratio)
{
  SyntheticParameters p;
  p.Case = SyntheticCase::DeltaWingVortex;
  p.Dims[0] = ni;
  p.Dims[1] = nj;
  p.Dims[2] = nk;
  p.WallGradingRatio = ratio;
  return p;
}

glm::dvec3 At(const std::vector<double>& a, std::size_t n)
{
  return glm::dvec3(a[3 * n], a[3 * n + 1], a[3 * n + 2]);
}

std::size_t Node(const int dims[3], int i, int j, int k)
{
  return (std::size_t(k) * dims[1] + j) * dims[0] + i;
}

/// Largest / smallest spacing of the nodes' coordinate @p c along axis @p axis through
/// (i, j, k) (the entry of @p axis ignored); false unless the spacings grow monotonically.
bool SpacingRatio(const SyntheticGridData& g, int axis, int c, std::array<int, 3> ijk, double& r)
{
  double previous = 0.0, first = 0.0;
  for (int m = 0; m + 1 < g.Dims[axis]; ++m)
  {
    ijk[axis] = m;
    const double a = At(g.Points, Node(g.Dims, ijk[0], ijk[1], ijk[2]))[c];
    ijk[axis] = m + 1;
    const double h = At(g.Points, Node(g.Dims, ijk[0], ijk[1], ijk[2]))[c] - a;
    if (!(h > previous))
    {
      return false;
    }
    first = m == 0 ? h : first;
    previous = h;
  }
  r = previous / first;
  return true;
}

/// 1. The wall-normal grading ratio on every node line, the chordwise one, and the apex face
/// i = 0 collapsed to a line along y.
int CheckGridGeometry()
{
  for (const double ratio : { 1e4, 1e6 })
  {
    const SyntheticGridData g = GenerateSyntheticGrid(DeltaWing(17, 33, 33, ratio));
    CF_CHECK_MSG(g.Error.empty(), g.Error);
    double lo = std::numeric_limits<double>::max(), hi = 0.0, r = 0.0;
    for (int k = 0; k < 33; ++k)
      for (int i = 0; i < 17; ++i)
      {
        CF_CHECK(SpacingRatio(g, 1, 1, { i, 0, k }, r));
        lo = std::min(lo, r);
        hi = std::max(hi, r);
      }
    std::cout << "wall grading " << ratio << ": largest / smallest y spacing " << lo << " .. " << hi
              << std::endl;
    CF_CHECK_MSG(lo >= ratio * (1.0 - 1e-9) && hi <= ratio * (1.0 + 1e-9), lo << " " << hi);
    CF_CHECK(SpacingRatio(g, 0, 0, { 0, 5, 0 }, r) && std::abs(r - 10.0) < 1e-9);
    // The apex face: every node of a j row on one point of the line x = z = 0.
    double spread = 0.0, nextSpread = std::numeric_limits<double>::max();
    for (int j = 0; j < 33; ++j)
    {
      const glm::dvec3 first = At(g.Points, Node(g.Dims, 0, j, 0));
      CF_CHECK(first.x == 0.0 && first.z == 0.0);
      for (int k = 1; k < 33; ++k)
      {
        spread = std::max(spread, glm::length(At(g.Points, Node(g.Dims, 0, j, k)) - first));
      }
      const double z0 = At(g.Points, Node(g.Dims, 1, j, 0)).z;
      nextSpread = std::min(nextSpread, At(g.Points, Node(g.Dims, 1, j, 32)).z - z0);
    }
    CF_CHECK_MSG(spread == 0.0, spread);
    CF_CHECK_MSG(nextSpread > 1e-3, nextSpread); // i = 1 spans the wing
  }
  SyntheticParameters bad = DeltaWing(17, 2, 33, 1e4);
  CF_CHECK(!GenerateSyntheticGrid(bad).Error.empty());
  bad = DeltaWing(17, 33, 33, 0.5);
  CF_CHECK(!GenerateSyntheticGrid(bad).Error.empty());
  return EXIT_SUCCESS;
}

/// Central-difference truncation of a geometric axis with log-ratio @p l per cell: the
/// difference over two cells is sinh(l) / l times the derivative.
double Truncation(double l)
{
  return std::sinh(l) / l - 1.0;
}

/// The kernel's M^-1 v against ExactIndexVelocity: the largest relative error (vector norm)
/// over the interior nodes i >= 1 (away from the apex line), the count of regularised nodes,
/// and the largest relative k component of the numerical u on the apex line.
struct TransformError
{
  double Interior = 0.0, Bound = 0.0, ApexK = 0.0;
  std::int64_t Regularised = 0;
};

TransformError CompareTransform(int ni, int nj, int nk, double ratio)
{
  const SyntheticGridData g = GenerateSyntheticGrid(DeltaWing(ni, nj, nk, ratio));
  StructuredGrid grid;
  std::copy(g.Dims, g.Dims + 3, grid.Dims);
  grid.Points = g.Points.data();
  NodeField nodes;
  nodes.Resize(grid.NumberOfNodes());
  TransformNodes(grid, g.Velocity.data(), 1e-7, 0, grid.NumberOfNodes(), nodes);
  TransformError e;
  e.Bound = std::max(Truncation(std::log(10.0) / (ni - 2)), Truncation(std::log(ratio) / (nj - 2)));
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i)
      {
        const std::size_t n = Node(g.Dims, i, j, k);
        const glm::dvec3 u = At(nodes.U, n), exact = At(g.ExactIndexVelocity, n);
        e.Regularised += (nodes.Flags[n] & NodeRegularised) ? 1 : 0;
        if (i == 0)
        {
          e.ApexK = std::max(e.ApexK, std::abs(u.z) / std::max(glm::length(u), 1e-300));
        }
        else if (i < ni - 1 && j > 0 && j < nj - 1 && k > 0 && k < nk - 1)
        {
          e.Interior = std::max(e.Interior, glm::length(u - exact) / glm::length(exact));
        }
      }
  return e;
}

/// 2. Second-order convergence of the numerical C-Space velocity to the exact one.
int CheckExactIndexVelocity()
{
  for (const double ratio : { 1e4, 1e6 })
  {
    const TransformError coarse = CompareTransform(9, 17, 17, ratio);
    const TransformError fine = CompareTransform(17, 33, 33, ratio);
    const double order = std::log(coarse.Interior / fine.Interior) / std::log(31.0 / 15.0);
    std::cout << "grading " << ratio << ": max relative |u - exact| " << coarse.Interior
              << " (9x17x17, bound " << coarse.Bound << "), " << fine.Interior
              << " (17x33x33, bound " << fine.Bound << "), order " << order << "; apex |u_k|/|u| "
              << fine.ApexK << std::endl;
    // The differences of the separable map scale M's columns by 1 + truncation exactly.
    for (const TransformError& e : { coarse, fine })
    {
      CF_CHECK_MSG(e.Interior <= e.Bound * (1.0 + 1e-6) && e.Interior >= 0.5 * e.Bound,
        e.Interior << " bound " << e.Bound);
      CF_CHECK(e.ApexK <= 1e-12);
    }
    CF_CHECK_MSG(order >= 1.8, order);
    CF_CHECK_MSG(coarse.Regularised == 17 * 17 && fine.Regularised == 33 * 33, fine.Regularised);
  }
  return EXIT_SUCCESS;
}

/// Wall quads per face found by vtkCurvilinearWallFilter on @p grid.
std::array<long long, 6> WallCounts(vtkStructuredGrid* grid, double tolerance = 1e-3)
{
  vtkNew<vtkCurvilinearWallFilter> walls;
  walls->SetInputData(grid);
  walls->SetRelativeSpeedTolerance(tolerance);
  walls->Update();
  std::array<long long, 6> c{};
  auto a =
    vtkIdTypeArray::SafeDownCast(walls->GetOutput()->GetFieldData()->GetArray("WallQuadsPerFace"));
  for (int f = 0; a && f < 6; ++f)
    c[f] = a->GetTypedComponent(0, f);
  return c;
}

/// 3. The wing is a no-slip wall: zero velocity on j = 0, none elsewhere; the wall filter
/// finds that face alone.
int CheckNoSlipWing()
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToDeltaWingVortex();
  src->SetDimensions(17, 33, 33);
  src->Update();
  vtkDataArray* v = src->GetOutput()->GetPointData()->GetArray("Velocity");
  double slowest = std::numeric_limits<double>::max(), fastest = 0.0;
  for (int k = 0; k < 33; ++k)
    for (int j = 0; j < 33; ++j)
      for (int i = 0; i < 17; ++i)
      {
        double w[3];
        v->GetTuple((vtkIdType(k) * 33 + j) * 17 + i, w);
        const double speed = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
        if (j == 0)
        {
          CF_CHECK(w[0] == 0.0 && w[1] == 0.0 && w[2] == 0.0);
        }
        else
        {
          slowest = std::min(slowest, speed);
        }
        fastest = std::max(fastest, speed);
      }
  std::cout << "speed off the wing " << slowest << " .. " << fastest << std::endl;
  CF_CHECK_MSG(slowest > 1e-3 * fastest && fastest > 1.0, slowest << " " << fastest);
  const std::array<long long, 6> counts = WallCounts(src->GetOutput());
  const std::array<long long, 6> wing{ 0, 0, 16 * 32, 0, 0, 0 };
  CF_CHECK_MSG(
    counts == wing, counts[0] << " " << counts[2] << " " << counts[4] << " " << counts[5]);
  // Graded 1e6, the first row off the wing moves at about 1e-4 of the largest speed: below
  // the filter's default tolerance (1e-3), which then takes the nearest rows of the other faces
  // too; a tolerance below that finds the wing alone.
  src->SetWallGradingRatio(1e6);
  src->Update();
  const std::array<long long, 6> loose = WallCounts(src->GetOutput());
  std::cout << "graded 1e6, default tolerance: wall quads per face";
  for (const long long c : loose)
    std::cout << " " << c;
  std::cout << std::endl;
  CF_CHECK(loose[2] == 16 * 32 && WallCounts(src->GetOutput(), 1e-5) == wing);
  return EXIT_SUCCESS;
}

/// 4. A streamline released a core radius from the starboard core at a tenth of the chord
/// turns about it at least twice before the trailing edge (none without circulation); the
/// port one is its mirror image.
int CheckStreamlineTurns()
{
  SyntheticParameters p = DeltaWing(37, 65, 65, 1e4);
  const double x0 = 0.1;
  const glm::dvec3 seed = DeltaWingCorePoint(p, x0) + glm::dvec3(0.0, p.VortexCoreRadius * x0, 0.0);
  const AnalyticStreamline line = TraceDeltaWingStreamline(p, seed, 1e-4, 200000);
  const AnalyticStreamline half = TraceDeltaWingStreamline(p, seed, 0.5e-4, 400000);
  const double turns = TurnsAboutDeltaWingCore(p, line.Points);
  const double halfTurns = TurnsAboutDeltaWingCore(p, half.Points);
  double farthest = 0.0; // from the core line, in core radii
  for (const glm::dvec3& x : line.Points)
  {
    const glm::dvec3 c = DeltaWingCorePoint(p, x.x), e = glm::normalize(c);
    farthest =
      std::max(farthest, glm::length((x - glm::dot(x, e) * e)) / (p.VortexCoreRadius * x.x));
  }
  std::cout << "streamline from x = " << x0 << ": " << turns << " turns (" << halfTurns
            << " at half the step), length " << line.Length << " (" << half.Length << "), "
            << line.Points.size() - 1 << " steps, at most " << farthest
            << " core radii from the core" << std::endl;
  CF_CHECK(line.LeftDomain && std::abs(line.Points.back().x - 1.0) < 1e-12);
  CF_CHECK_MSG(turns <= -2.0, turns);
  CF_CHECK_MSG(std::abs(turns - halfTurns) < 1e-4 && std::abs(line.Length - half.Length) < 1e-5,
    turns - halfTurns << " " << line.Length - half.Length);
  CF_CHECK(line.Length > 1.0 - x0 && farthest < 2.0);
  glm::dvec3 mirror = seed;
  mirror.z = -mirror.z;
  const double portTurns =
    TurnsAboutDeltaWingCore(p, TraceDeltaWingStreamline(p, mirror, 1e-4, 200000).Points, -1);
  CF_CHECK_MSG(std::abs(portTurns + turns) < 1e-6, portTurns);
  p.VortexCirculation = 0.0;
  const AnalyticStreamline straight = TraceDeltaWingStreamline(p, seed, 1e-4, 200000);
  const double straightTurns = TurnsAboutDeltaWingCore(p, straight.Points);
  CF_CHECK_MSG(std::abs(straightTurns) < 0.5, straightTurns);
  CF_CHECK(std::abs(straight.Length - (1.0 - x0)) < 1e-9);
  return EXIT_SUCCESS;
}

/// 5. The source makes the case; vtkCToCSpaceResample regularises the apex line and is exact
/// to the truncation elsewhere, at the tested size and at the reported one graded 1e6.
int CheckSourceAndResample()
{
  vtkNew<vtkCurvilinearFlowSource> src;
  vtkNew<vtkTest::ErrorObserver> errors;
  src->AddObserver(vtkCommand::ErrorEvent, errors);
  src->SetCase(99); // refused with an error naming it: the case stays
  CF_CHECK(src->GetCase() != 99 && errors->GetError() &&
    errors->GetErrorMessage().find("Case 99 is out of range") != std::string::npos);
  src->SetCaseToDeltaWingVortex();
  CF_CHECK(src->GetCase() == vtkCurvilinearFlowSource::DELTA_WING_VORTEX);
  CF_CHECK(std::string(src->GetCaseAsString()) == "DeltaWingVortex");
  std::ostringstream printed;
  src->Print(printed);
  CF_CHECK(printed.str().find("WallGradingRatio: 10000") != std::string::npos &&
    printed.str().find("LeadingEdgeSweep: 65") != std::string::npos &&
    printed.str().find("VortexCirculation: 0.8") != std::string::npos &&
    printed.str().find("VortexCoreRadius: 0.06") != std::string::npos);
  vtkNew<vtkCToCSpaceResample> f;
  f->SetInputConnection(src->GetOutputPort());
  f->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  const int sizes[2][3] = { { 17, 33, 33 }, { 37, 65, 65 } };
  for (const auto& dims : sizes)
  {
    src->SetDimensions(dims[0], dims[1], dims[2]);
    src->SetWallGradingRatio(dims[0] == 37 ? 1e6 : 1e4);
    cftest::ErrorCatcher catcher(f);
    f->Update();
    CF_CHECK_MSG(!catcher.HasError(), catcher.Message());
    vtkImageData* img = vtkImageData::SafeDownCast(f->GetOutputDataObject(0));
    vtkStructuredGrid* grid = src->GetOutput();
    CF_CHECK(grid->GetNumberOfPoints() == vtkIdType(dims[0]) * dims[1] * dims[2]);
    CF_CHECK(cftest::AllFinite(img));
    const long long apex = (long long)dims[1] * dims[2];
    CF_CHECK_MSG(cftest::FieldCount(img, "RegularisedNodes") == apex,
      cftest::FieldCount(img, "RegularisedNodes"));
    CF_CHECK_MSG(cftest::FieldCount(img, "DegenerateCells") == (dims[1] - 1LL) * (dims[2] - 1),
      cftest::FieldCount(img, "DegenerateCells"));
    CF_CHECK(cftest::FieldCount(img, "FoldedCells") == 0);
    vtkDataArray* vel = img->GetPointData()->GetArray("CSpaceVelocity");
    vtkDataArray* exact = grid->GetPointData()->GetArray("ExactIndexVelocity");
    vtkDataArray* scale = img->GetFieldData()->GetArray("TextureVelocityScale");
    double worst = 0.0, apexK = 0.0;
    for (int k = 1; k + 1 < dims[2]; ++k)
      for (int j = 1; j + 1 < dims[1]; ++j)
        for (int i = 0; i + 1 < dims[0]; ++i)
        {
          const vtkIdType t = (vtkIdType(k) * dims[1] + j) * dims[0] + i;
          glm::dvec3 u, e;
          for (int a = 0; a < 3; ++a)
          {
            u[a] = vel->GetComponent(t, a) / scale->GetTuple1(a);
            e[a] = exact->GetComponent(t, a);
          }
          (i == 0 ? apexK : worst) = std::max(i == 0 ? apexK : worst,
            i == 0 ? std::abs(u.z) / glm::length(u) : glm::length(u - e) / glm::length(e));
        }
    const double bound = std::max(Truncation(std::log(10.0) / (dims[0] - 2)),
      Truncation(std::log(src->GetWallGradingRatio()) / (dims[1] - 2)));
    std::cout << dims[0] << "x" << dims[1] << "x" << dims[2] << " graded "
              << src->GetWallGradingRatio() << ": resampled max relative error " << worst
              << " (bound " << bound << "), apex |u_k|/|u| " << apexK << std::endl;
    CF_CHECK_MSG(worst <= bound * (1.0 + 1e-6), worst << " bound " << bound);
    CF_CHECK(apexK <= 1e-12);
  }
  return EXIT_SUCCESS;
}
}

int TestDeltaWingVortex(int, char*[])
{
  if (CheckGridGeometry() != EXIT_SUCCESS || CheckExactIndexVelocity() != EXIT_SUCCESS ||
    CheckNoSlipWing() != EXIT_SUCCESS || CheckStreamlineTurns() != EXIT_SUCCESS ||
    CheckSourceAndResample() != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
