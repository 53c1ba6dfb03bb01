// SPDX-License-Identifier: BSD-3-Clause
// Unsteady advection of analytic series through the whole filter chain, time-aware source ->
// vtkGridMotionVelocity -> vtkCToCSpaceResample -> vtkUnsteadyTextureAdvection (COORDINATES):
// - a rotating O-grid with the fluid at rest: with the data's grid velocity every texel's origin
//   is where the texel is up to the Jacobian's second-order error in the angular spacing; with
//   the velocity estimated from the coordinates the further error falls as the steps' spacing
//   squared;
// - the double gyre on a 100:1 graded grid: C-Space pathlines against analytic pathlines
//   (median and largest error in cells), the error falling with the texture's resolution;
// - the same pathlines against VTK's vtkParticleTracer on the same source, seeded at the texels'
//   origins: where the tracer's particles end against the texels, beside its own analytic error.
#include "CurviFlowTestMacros.h"
#include "UnsteadyFlows.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkGridMotionVelocity.h"
#include "vtkUnsteadyTextureAdvection.h"

#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkParticleTracer.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

using namespace curviflow;

namespace
{
/// The chain on a source case; the texture's texels per cell (factor) along every axis.
struct Chain
{
  vtkNew<vtkCurvilinearFlowSource> Source;
  vtkNew<vtkGridMotionVelocity> Motion;
  vtkNew<vtkCToCSpaceResample> CSpace;
  vtkNew<vtkUnsteadyTextureAdvection> Advection;
  vtkNew<vtkImageData> Initial;
  Chain(int caseType, const int dims[3], int steps, double spacing, double factor)
  {
    this->Source->SetCase(caseType);
    this->Source->SetDimensions(dims[0], dims[1], dims[2]);
    this->Source->SetNumberOfTimeSteps(steps);
    this->Source->SetTimeStepSpacing(spacing);
    this->Motion->SetInputConnection(this->Source->GetOutputPort());
    this->CSpace->SetInputConnection(this->Motion->GetOutputPort());
    this->CSpace->SetSamplingFactor(factor);
    this->Advection->SetInputConnection(this->CSpace->GetOutputPort());
    this->Advection->SetMode(vtkUnsteadyTextureAdvection::COORDINATES);
  }
  /// Run to the series' end; the texture's dimensions into @p t.
  bool Run(int t[3])
  {
    this->Source->UpdateTimeStep(0.0);
    this->CSpace->UpdateTimeStep(0.0);
    vtkImageData* image = vtkImageData::SafeDownCast(this->CSpace->GetOutputDataObject(0));
    if (!image)
      return false;
    image->GetDimensions(t);
    this->Initial->SetDimensions(t);
    vtkNew<vtkFloatArray> zero;
    zero->SetNumberOfTuples(image->GetNumberOfPoints());
    zero->FillValue(0.0f);
    this->Initial->GetPointData()->SetScalars(zero);
    this->Advection->SetInitialTextureData(this->Initial);
    return this->Advection->GetExecutive()->Update() != 0;
  }
  vtkDataArray* Coordinates()
  {
    return this->Advection->GetOutput()->GetPointData()->GetArray("TextureCoordinates");
  }
};

UnsteadyParameters Parameters(UnsteadyCase c, const int dims[3], bool gridVelocity)
{
  UnsteadyParameters p = UnsteadyParametersFor(c, dims[0], dims[1], dims[2]);
  p.WriteGridVelocity = gridVelocity;
  return p;
}

/// Node-space position of texel position @p q (texel space) of a texture of @p t texels.
glm::dvec3 NodeSpace(const double* q, const int t[3], const int n[3])
{
  glm::dvec3 xi;
  for (int a = 0; a < 3; ++a)
    xi[a] = t[a] > 1 ? q[a] * (n[a] - 1) / double(t[a] - 1) : 0.0;
  return xi;
}

/// A quarter turn of the rotating O-grid of @p cells cells around, the fluid at rest, with the
/// data's grid velocity or without (estimated from the coordinates); stored steps @p spacing
/// apart. The texels' origins (texel space) into @p origins; the largest P-Space distance of
/// a texel at the end from its origin at the start, in cells along the angle, into @p rest.
bool QuarterTurn(
  int cells, bool gridVelocity, double spacing, std::vector<double>& origins, double& rest)
{
  const int dims[3] = { 9, cells + 1, 3 };
  const int steps = int(std::lround(2.5 / spacing)) + 1;
  Chain c(vtkCurvilinearFlowSource::ROTATING_GRID, dims, steps, spacing, 1.0);
  c.Source->SetWriteGridVelocity(gridVelocity);
  c.Advection->SetTimeStep(spacing / 2.0);
  int t[3];
  if (!c.Run(t) || !c.Coordinates() || !c.Motion->GetLastMoving() ||
    c.Motion->GetLastFromArray() != gridVelocity)
    return false;
  const UnsteadyParameters p = Parameters(UnsteadyCase::RotatingGrid, dims, gridVelocity);
  const double end = (steps - 1) * spacing;
  vtkDataArray* q = c.Coordinates();
  rest = 0.0;
  origins.clear();
  for (vtkIdType n = 0; n < q->GetNumberOfTuples(); ++n)
  {
    const double* o = q->GetTuple3(n);
    origins.insert(origins.end(), o, o + 3);
    if (o[0] < 0.0)
      return false; // (at rest, nothing leaves)
    const double here[3] = { double(n % t[0]), double((n / t[0]) % t[1]),
      double(n / (t[0] * t[1])) };
    const glm::dvec3 xEnd = UnsteadyGridPoint(p, NodeSpace(here, t, dims), end);
    const glm::dvec3 xStart = UnsteadyGridPoint(p, NodeSpace(o, t, dims), 0.0);
    const double cell = glm::length(UnsteadyJacobian(p, NodeSpace(here, t, dims), end)[1]);
    rest = std::max(rest, glm::length(xEnd - xStart) / cell);
  }
  return true;
}

/// The largest relative difference between the C-Space velocity at the interior time 1.25 of
/// the rotating grid with its grid velocity estimated from coordinates @p spacing apart and
/// with the data's grid velocity.
double EstimatedVelocityError(double spacing)
{
  const int dims[3] = { 9, 49, 3 };
  const int steps = int(std::lround(2.5 / spacing)) + 1;
  vtkDataArray* u[2];
  Chain estimated(vtkCurvilinearFlowSource::ROTATING_GRID, dims, steps, spacing, 1.0);
  Chain given(vtkCurvilinearFlowSource::ROTATING_GRID, dims, steps, spacing, 1.0);
  estimated.Source->SetWriteGridVelocity(false);
  Chain* chains[2] = { &estimated, &given };
  for (int c = 0; c < 2; ++c)
  {
    chains[c]->CSpace->UpdateTimeStep(1.25);
    vtkImageData* image = vtkImageData::SafeDownCast(chains[c]->CSpace->GetOutputDataObject(0));
    u[c] = image ? image->GetPointData()->GetArray("CSpaceVelocity") : nullptr;
    if (!u[c])
      return 1e30;
  }
  double worst = 0.0, largest = 0.0;
  for (vtkIdType n = 0; n < u[0]->GetNumberOfTuples(); ++n)
  {
    const double* a = u[0]->GetTuple3(n);
    const glm::dvec3 e(a[0], a[1], a[2]);
    const double* b = u[1]->GetTuple3(n);
    const glm::dvec3 g(b[0], b[1], b[2]);
    worst = std::max(worst, glm::length(e - g));
    largest = std::max(largest, glm::length(g));
  }
  return worst / largest;
}

int CheckFluidAtRest()
{
  // With the data's grid velocity the dye stays where it is up to the central-difference
  // Jacobian's chord error, (dtheta)^2 / 6 of the turn: second order in the angular spacing.
  std::vector<double> exact48, exact96;
  double rest48, rest96;
  CF_CHECK(
    QuarterTurn(48, true, 0.25, exact48, rest48) && QuarterTurn(96, true, 0.25, exact96, rest96));
  const double spaceOrder = std::log2(2.0 * rest48 / rest96); // (of the distance; cells halve)
  // The grid velocity estimated from the coordinates (central differences in time) adds the
  // chord's error, (omega dt)^2 / 6: second order in the stored steps' spacing.
  const double coarse = EstimatedVelocityError(0.25), fine = EstimatedVelocityError(0.125);
  const double timeOrder = std::log2(coarse / fine);
  std::cout << "fluid at rest on a rotating grid, a quarter turn: " << rest48 << " cells (48 "
            << "cells around), " << rest96 << " (96): order " << spaceOrder << " in distance"
            << "; the C-Space velocity with the grid velocity estimated from the coordinates "
               "differs by "
            << coarse << " of its largest (spacing 0.25), " << fine << " (0.125), order "
            << timeOrder << "\n";
  CF_CHECK_MSG(rest48 < 0.05 && spaceOrder > 1.8 && spaceOrder < 2.2,
    rest48 << " / " << rest96 << ", order " << spaceOrder);
  CF_CHECK_MSG(coarse < 0.01 && timeOrder > 1.8 && timeOrder < 2.2,
    coarse << " / " << fine << ", order " << timeOrder);
  return EXIT_SUCCESS;
}

/// The continuous index of position @p x along a stretched axis of @p cells cells (bisection;
/// the stretching increases).
double Index(const TwoSidedStretching& axis, int cells, double x)
{
  double lo = -1.0, hi = cells + 1.0;
  for (int k = 0; k < 80; ++k)
  {
    const double m = 0.5 * (lo + hi);
    (axis.At(m) < x ? lo : hi) = m;
  }
  return 0.5 * (lo + hi);
}

/// Median and largest pathline error (cells) of the double gyre over half a period, at
/// @p factor texels per cell, the stored steps @p spacing apart.
bool GyreErrors(double factor, double spacing, double& median, double& largest)
{
  const int dims[3] = { 41, 21, 3 };
  const int steps = int(std::lround(5.0 / spacing)) + 1;
  const double end = (steps - 1) * spacing;
  Chain c(vtkCurvilinearFlowSource::DOUBLE_GYRE, dims, steps, spacing, factor);
  int t[3];
  if (!c.Run(t) || !c.Coordinates())
    return false;
  const UnsteadyParameters p = Parameters(UnsteadyCase::DoubleGyre, dims, true);
  const TwoSidedStretching x_(2.0, dims[0] - 1, p.Grading), y_(1.0, dims[1] - 1, p.Grading);
  vtkDataArray* q = c.Coordinates();
  std::vector<double> errors;
  for (vtkIdType n = 0; n < q->GetNumberOfTuples(); ++n)
  {
    const double* o = q->GetTuple3(n);
    const double here[3] = { double(n % t[0]), double((n / t[0]) % t[1]), 0.0 };
    const glm::dvec3 xi = NodeSpace(here, t, dims);
    if (o[0] < 0.0 || xi.x < 2.0 || xi.x > dims[0] - 3.0 || xi.y < 2.0 || xi.y > dims[1] - 3.0)
      continue; // (the texels that came in, and the wall layers)
    const glm::dvec3 x = UnsteadyGridPoint(p, xi, end);
    const glm::dvec3 exact = TraceUnsteadyPathline(p, x, end, 0.0, 2000);
    // The error in cells: in index space, the grid's stretching inverted axis by axis.
    const glm::dvec3 origin = NodeSpace(o, t, dims);
    const double di = Index(x_, dims[0] - 1, exact.x) - origin.x,
                 dj = Index(y_, dims[1] - 1, exact.y) - origin.y;
    errors.push_back(std::hypot(di, dj));
  }
  if (errors.size() < 100)
    return false;
  std::sort(errors.begin(), errors.end());
  median = errors[errors.size() / 2];
  largest = errors.back();
  return true;
}

int CheckGyrePathlines()
{
  // The double gyre mixes: errors grow along the separatrix, so the median is the measure.
  double m1, x1, m2, x2, m3, x3;
  CF_CHECK(
    GyreErrors(1.0, 0.5, m1, x1) && GyreErrors(2.0, 0.5, m2, x2) && GyreErrors(1.0, 0.25, m3, x3));
  std::cout << "double gyre pathlines over half a period, stored steps 0.5 apart: median " << m1
            << ", largest " << x1 << " cells at one texel per cell; median " << m2 << ", largest "
            << x2 << " at two; stored steps 0.25 apart, one texel per cell: "
            << "median " << m3 << ", largest " << x3 << "\n";
  CF_CHECK_MSG(m1 < 1.0 && m2 < 0.8 * m1, "medians " << m1 << " and " << m2);
  CF_CHECK_MSG(std::abs(m3 - m1) < 0.1 * m1, "the time spacing's share: " << m1 << " vs " << m3);
  return EXIT_SUCCESS;
}
/// The median of @p v (sorted in place).
double Median(std::vector<double>& v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

int CheckParticleTracer()
{
  // Half a period of the double gyre, stored steps 0.5 apart, one texel per node.
  const int dims[3] = { 41, 21, 3 };
  const double spacing = 0.5, end = 5.0;
  Chain c(vtkCurvilinearFlowSource::DOUBLE_GYRE, dims, 11, spacing, 1.0);
  int t[3];
  CF_CHECK(c.Run(t) && c.Coordinates());
  const UnsteadyParameters p = Parameters(UnsteadyCase::DoubleGyre, dims, true);
  const TwoSidedStretching x_(2.0, dims[0] - 1, p.Grading), y_(1.0, dims[1] - 1, p.Grading);
  // Seeds: the texture's origins at the start, for the interior texels of the middle layer.
  vtkDataArray* q = c.Coordinates();
  vtkNew<vtkPoints> seeds;
  std::vector<glm::dvec3> targets; // (node space at the end)
  for (vtkIdType n = 0; n < q->GetNumberOfTuples(); ++n)
  {
    const double* o = q->GetTuple3(n);
    const double here[3] = { double(n % t[0]), double((n / t[0]) % t[1]),
      double(n / (t[0] * t[1])) };
    if (o[0] < 0.0 || here[2] != 1.0 || here[0] < 2.0 || here[0] > dims[0] - 3.0 || here[1] < 2.0 ||
      here[1] > dims[1] - 3.0)
      continue;
    const glm::dvec3 x0 = UnsteadyGridPoint(p, NodeSpace(o, t, dims), 0.0);
    seeds->InsertNextPoint(x0.x, x0.y, x0.z);
    targets.push_back(NodeSpace(here, t, dims));
  }
  vtkNew<vtkPolyData> seedData;
  seedData->SetPoints(seeds);
  vtkNew<vtkParticleTracer> tracer;
  tracer->SetInputConnection(0, c.Source->GetOutputPort());
  tracer->SetInputData(1, seedData);
  tracer->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  tracer->SetStartTime(0.0);
  tracer->SetTerminationTime(end);
  tracer->SetStaticSeeds(1);
  tracer->SetMeshOverTimeToStatic();
  tracer->SetIntegratorType(1); // (RK4)
  tracer->SetComputeVorticity(false);
  // (The point-locator interpolator, the same particles here: with the cell locator,
  // vtkStaticCellLocator::FindCell inside ParaView 5.11's VTK crashes, SIGSEGV, every time in
  // the sanitizer build of this test.)
  tracer->SetInterpolatorTypeToDataSetPointLocator();
  tracer->Update();
  vtkPolyData* out = tracer->GetOutput();
  vtkDataArray* ids = out->GetPointData()->GetArray("InjectedPointId");
  CF_CHECK(ids && out->GetNumberOfPoints() > 0);
  std::vector<double> versusTracer, tracerVersusExact, versusExact;
  for (vtkIdType n = 0; n < out->GetNumberOfPoints(); ++n)
  {
    const vtkIdType seed = static_cast<vtkIdType>(ids->GetTuple1(n));
    if (seed < 0 || seed >= static_cast<vtkIdType>(targets.size()))
      continue;
    const double* x = out->GetPoint(n);
    const glm::dvec3& target = targets[seed];
    versusTracer.push_back(
      std::hypot(Index(x_, dims[0] - 1, x[0]) - target.x, Index(y_, dims[1] - 1, x[1]) - target.y));
    const double* s0 = seeds->GetPoint(seed);
    const glm::dvec3 exact =
      TraceUnsteadyPathline(p, glm::dvec3(s0[0], s0[1], s0[2]), 0.0, end, 2000);
    auto cells = [&](const double* a, const glm::dvec3& b)
    {
      return std::hypot(Index(x_, dims[0] - 1, a[0]) - Index(x_, dims[0] - 1, b.x),
        Index(y_, dims[1] - 1, a[1]) - Index(y_, dims[1] - 1, b.y));
    };
    tracerVersusExact.push_back(cells(x, exact));
    const glm::dvec3 here = UnsteadyGridPoint(p, target, end);
    const double hereP[3] = { here.x, here.y, here.z };
    versusExact.push_back(cells(hereP, exact));
  }
  const std::size_t reached = versusTracer.size();
  const double median = Median(versusTracer), tracerOwn = Median(tracerVersusExact),
               ownForward = Median(versusExact);
  std::cout << "double gyre, half a period: vtkParticleTracer from " << targets.size()
            << " texels' origins, " << reached << " particles at the end; the texels lie a median "
            << median << " cells (largest " << versusTracer.back()
            << ") from the tracer's particles; the tracer's own median error against the "
               "analytic pathlines "
            << tracerOwn
            << " cells, the texels' against the analytic particles from the same "
               "seeds "
            << ownForward << " cells\n";
  // The tracer integrates in P-Space with its own steps: it is the more accurate here, and the
  // texture's distance to it is the texture's own error (the origin's error carried forward
  // through the gyre's stretching) within the tracer's.
  CF_CHECK_MSG(reached > 0.9 * targets.size(), reached << " of " << targets.size());
  CF_CHECK_MSG(tracerOwn < 0.5 && median < 1.5, tracerOwn << ", " << median);
  CF_CHECK_MSG(std::abs(median - ownForward) <= tracerOwn, median << " vs " << ownForward);
  return EXIT_SUCCESS;
}
} // namespace

int TestUnsteadySeries(int, char*[])
{
  if (CheckFluidAtRest() || CheckGyrePathlines() || CheckParticleTracer())
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
