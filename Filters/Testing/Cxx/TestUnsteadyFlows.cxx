// SPDX-License-Identifier: BSD-3-Clause
// The analytic unsteady flows of Kernels/UnsteadyFlows (issue 27), without a pipeline: the
// exact C-Space velocity M^-1 (v - dX/dt) against central differences of the grid map, the
// rotating grid's velocity against time differences of its nodes, the double gyre
// divergence-free with no flow through its walls, the stretchings' grading, exact periodicity,
// the vortex street tangential at its wall, the RK4 pathline's order 4 (forward and back), and
// bad parameters refused with a reason; vtkCurvilinearFlowSource's unsteady cases: TIME_STEPS
// and TIME_RANGE, the step at UPDATE_TIME_STEP equal to the kernel's, DATA_TIME_STEP, no time
// for the steady cases.
#include "CurviFlowTestMacros.h"
#include "UnsteadyFlows.h"
#include "vtkCurvilinearFlowSource.h"

#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

using namespace curviflow;

namespace
{
glm::dvec3 At(const std::vector<double>& a, std::size_t n)
{
  return glm::dvec3(a[3 * n], a[3 * n + 1], a[3 * n + 2]);
}

/// The three cases at sizes that exercise their grading.
std::vector<UnsteadyParameters> AllCases()
{
  return { UnsteadyParametersFor(UnsteadyCase::DoubleGyre, 41, 21, 5),
    UnsteadyParametersFor(UnsteadyCase::RotatingGrid, 9, 33, 3),
    UnsteadyParametersFor(UnsteadyCase::VortexStreet, 33, 65, 3) };
}

/// Sample points of the flow's domain (r >= a for the O-grids).
std::vector<glm::dvec3> SamplePoints(const UnsteadyParameters& p)
{
  std::vector<glm::dvec3> x;
  for (int a = 0; a < 12; ++a)
    for (int b = 0; b < 9; ++b)
    {
      const double s = (a + 0.37) / 12.0, q = (b + 0.61) / 9.0;
      if (p.Case == UnsteadyCase::DoubleGyre)
        x.emplace_back(2.0 * s, q, 0.1);
      else
        x.emplace_back(1.0 + 6.5 * s, 4.0 * q - 2.0, 0.5);
    }
  return x;
}

int CheckIndexVelocity()
{
  // u = M^-1 (v - dX/dt) against the central-difference Jacobian and grid velocity: the
  // differences' error is O(h^2) ~ 1e-10 of the field.
  const double h = 1e-5;
  for (const UnsteadyParameters& p : AllCases())
    for (const double t : { 0.0, 1.3, 7.9 })
    {
      const UnsteadyStepData s = GenerateUnsteadyStep(p, t);
      CF_CHECK_MSG(s.Grid.Error.empty(), s.Grid.Error);
      CF_CHECK(s.Time == t && s.Grid.Dims[0] == p.Dims[0] && s.Grid.Dims[2] == p.Dims[2]);
      double worst = 0.0, scale = 0.0, pointError = 0.0;
      std::size_t n = 0;
      for (int k = 0; k < p.Dims[2]; ++k)
        for (int j = 0; j < p.Dims[1]; ++j)
          for (int i = 0; i < p.Dims[0]; ++i, ++n)
          {
            const glm::dvec3 xi(i, j, k);
            glm::dmat3 m;
            for (int c = 0; c < 3; ++c)
            {
              glm::dvec3 e(0.0);
              e[c] = h;
              m[c] = (UnsteadyGridPoint(p, xi + e, t) - UnsteadyGridPoint(p, xi - e, t)) / (2 * h);
            }
            const glm::dvec3 w =
              (UnsteadyGridPoint(p, xi, t + h) - UnsteadyGridPoint(p, xi, t - h)) / (2 * h);
            const glm::dvec3 v = At(s.Grid.Velocity, n);
            const glm::dvec3 u = glm::inverse(m) * (v - w);
            const glm::dvec3 exact = At(s.Grid.ExactIndexVelocity, n);
            worst = std::max(worst, glm::length(u - exact));
            scale = std::max(scale, glm::length(exact));
            pointError = std::max(pointError,
              glm::length(At(s.Grid.Points, n) - UnsteadyGridPoint(p, xi, t)) +
                glm::length(v - UnsteadyVelocity(p, At(s.Grid.Points, n), t)));
          }
      std::cout << UnsteadyCaseName(p.Case) << " t " << t << ": index velocity vs differences "
                << worst / scale << " of max |u| " << scale << std::endl;
      CF_CHECK(scale > 0.0 && worst <= 1e-7 * scale && pointError == 0.0);
    }
  // The rotating grid: the fluid at rest moves at -Omega / dtheta along j in index space.
  const UnsteadyParameters rot = UnsteadyParametersFor(UnsteadyCase::RotatingGrid, 9, 33, 3);
  const UnsteadyStepData s = GenerateUnsteadyStep(rot, 2.0);
  const double uj = -rot.Omega * 32 / (2.0 * 3.14159265358979323846);
  for (std::size_t n = 0; n < s.Grid.Velocity.size() / 3; ++n)
    CF_CHECK(glm::length(At(s.Grid.Velocity, n)) == 0.0 &&
      glm::length(At(s.Grid.ExactIndexVelocity, n) - glm::dvec3(0, uj, 0)) < 1e-12 * -uj);
  return EXIT_SUCCESS;
}

int CheckGridVelocity()
{
  // Omega e_z x X against time differences of the nodes; static grids have none.
  const double h = 1e-5;
  UnsteadyParameters p = UnsteadyParametersFor(UnsteadyCase::RotatingGrid, 9, 33, 3);
  p.Omega = 0.9;
  double worst = 0.0;
  for (const double t : { 0.0, 0.7, 5.0 })
  {
    const UnsteadyStepData s = GenerateUnsteadyStep(p, t);
    CF_CHECK(s.GridVelocity.size() == s.Grid.Points.size());
    std::size_t n = 0;
    for (int k = 0; k < p.Dims[2]; ++k)
      for (int j = 0; j < p.Dims[1]; ++j)
        for (int i = 0; i < p.Dims[0]; ++i, ++n)
        {
          const glm::dvec3 xi(i, j, k), x = At(s.Grid.Points, n);
          const glm::dvec3 fd =
            (UnsteadyGridPoint(p, xi, t + h) - UnsteadyGridPoint(p, xi, t - h)) / (2 * h);
          const glm::dvec3 w = At(s.GridVelocity, n);
          CF_CHECK(glm::length(w - UnsteadyGridVelocity(p, xi, t)) == 0.0);
          CF_CHECK(std::abs(glm::length(w) - p.Omega * std::hypot(x.x, x.y)) < 1e-12);
          worst = std::max(worst, glm::length(w - fd) / glm::length(w));
        }
  }
  std::cout << "rotating grid: grid velocity vs time differences " << worst << std::endl;
  CF_CHECK(worst < 1e-8);
  p.WriteGridVelocity = false;
  CF_CHECK(GenerateUnsteadyStep(p, 1.0).GridVelocity.empty());
  for (const UnsteadyParameters& q : { AllCases()[0], AllCases()[2] })
    CF_CHECK(GenerateUnsteadyStep(q, 1.0).GridVelocity.empty() &&
      glm::length(UnsteadyGridVelocity(q, glm::dvec3(3, 4, 1), 1.0)) == 0.0);
  return EXIT_SUCCESS;
}

/// Largest over smallest spacing of the nodes' coordinate @p c along index axis @p axis.
double NodeGrading(const UnsteadyStepData& s, int axis, bool radial)
{
  double lo = 1e300, hi = 0.0;
  const int n = s.Grid.Dims[axis];
  const std::size_t stride = axis == 0 ? 1 : std::size_t(s.Grid.Dims[0]);
  for (int m = 0; m + 1 < n; ++m)
  {
    const glm::dvec3 a = At(s.Grid.Points, m * stride), b = At(s.Grid.Points, (m + 1) * stride);
    const double d = radial ? std::hypot(b.x, b.y) - std::hypot(a.x, a.y) : glm::length(b - a);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return hi / lo;
}

int CheckDoubleGyre()
{
  const UnsteadyParameters p = AllCases()[0];
  // The grading along x and y, and the radial one of the vortex street.
  const UnsteadyStepData s = GenerateUnsteadyStep(p, 0.0);
  const double gx = NodeGrading(s, 0, false), gy = NodeGrading(s, 1, false);
  const double gr = NodeGrading(GenerateUnsteadyStep(AllCases()[2], 0.0), 0, true);
  std::cout << "grading: double gyre x " << gx << ", y " << gy << "; vortex street radial " << gr
            << std::endl;
  CF_CHECK(
    std::abs(gx - 100.0) < 1e-6 && std::abs(gy - 100.0) < 1e-6 && std::abs(gr - 100.0) < 1e-6);
  const glm::dvec3 last = At(s.Grid.Points, s.Grid.Points.size() / 3 - 1);
  CF_CHECK(glm::length(last - glm::dvec3(2.0, 1.0, 0.2)) < 1e-14);
  // Divergence-free (central differences, O(h^2)), and no flow through the walls.
  const double h = 1e-5;
  double div = 0.0, wall = 0.0, grad = 0.0;
  for (const double t : { 0.0, 2.5, 7.0 })
  {
    for (const glm::dvec3& x : SamplePoints(p))
    {
      const glm::dvec3 ex(h, 0, 0), ey(0, h, 0);
      const double dudx =
        (UnsteadyVelocity(p, x + ex, t).x - UnsteadyVelocity(p, x - ex, t).x) / (2 * h);
      const double dvdy =
        (UnsteadyVelocity(p, x + ey, t).y - UnsteadyVelocity(p, x - ey, t).y) / (2 * h);
      div = std::max(div, std::abs(dudx + dvdy));
      grad = std::max(grad, std::abs(dudx));
    }
    for (int m = 0; m <= 20; ++m)
    {
      const double q = m / 20.0;
      wall = std::max({ wall, std::abs(UnsteadyVelocity(p, glm::dvec3(0, q, 0), t).x),
        std::abs(UnsteadyVelocity(p, glm::dvec3(2, q, 0), t).x),
        std::abs(UnsteadyVelocity(p, glm::dvec3(2 * q, 0, 0), t).y),
        std::abs(UnsteadyVelocity(p, glm::dvec3(2 * q, 1, 0), t).y) });
    }
  }
  std::cout << "double gyre: |div v| <= " << div << " (|du/dx| up to " << grad
            << "), wall-normal velocity <= " << wall << std::endl;
  CF_CHECK(grad > 0.1 && div < 1e-8 && wall < 1e-15);
  return EXIT_SUCCESS;
}

int CheckPeriodicity()
{
  for (const UnsteadyParameters& p : AllCases())
  {
    const double period = UnsteadyPeriod(p);
    double same = 0.0, half = 0.0, scale = 0.0;
    for (const double t : { 0.0, 1.1, 3.7 })
    {
      for (const glm::dvec3& x : SamplePoints(p))
      {
        const glm::dvec3 v = UnsteadyVelocity(p, x, t);
        same = std::max(same, glm::length(UnsteadyVelocity(p, x, t + period) - v));
        same = std::max(same, glm::length(UnsteadyVelocity(p, x, t - 3 * period) - v));
        half = std::max(half, glm::length(UnsteadyVelocity(p, x, t + 0.5 * period) - v));
        scale = std::max(scale, glm::length(v));
      }
      const glm::dvec3 xi(2.5, 7.25, 1.0);
      same = std::max(
        same, glm::length(UnsteadyGridPoint(p, xi, t + period) - UnsteadyGridPoint(p, xi, t)));
    }
    std::cout << UnsteadyCaseName(p.Case) << ": period " << period
              << ", v(t + P) - v(t) <= " << same << ", v(t + P/2) - v(t) up to " << half
              << std::endl;
    const double expected = p.Case == UnsteadyCase::DoubleGyre ? 10.0
      : p.Case == UnsteadyCase::RotatingGrid                   ? 10.0
                                                               : 5.0;
    CF_CHECK(std::abs(period - expected) < 1e-12 && same < 1e-11 * std::max(scale, 1.0));
    CF_CHECK(p.Case == UnsteadyCase::RotatingGrid || half > 0.05 * scale);
  }
  UnsteadyParameters steady = AllCases()[0];
  steady.Epsilon = 0.0;
  CF_CHECK(UnsteadyPeriod(steady) == 0.0);
  return EXIT_SUCCESS;
}

int CheckVortexStreet()
{
  // Tangential at the wall (the street faded out there), the potential flow at the outer
  // boundary, and vortices passing the wake's centre line.
  const UnsteadyParameters p = AllCases()[2];
  const double a = VortexStreetCylinderRadius, R = VortexStreetOuterRadius, U = p.FreeStream;
  double normal = 0.0, outer = 0.0, swing = 0.0;
  for (int m = 0; m < 64; ++m)
  {
    const double th = 2.0 * 3.14159265358979323846 * (m + 0.3) / 64.0;
    const glm::dvec3 er(std::cos(th), std::sin(th), 0.0);
    for (const double t : { 0.0, 1.7, 4.1 })
    {
      normal = std::max(normal, std::abs(glm::dot(UnsteadyVelocity(p, a * er, t), er)));
      const glm::dvec3 pot(
        U * (1 - a * a * std::cos(2 * th) / (R * R)), -U * a * a * std::sin(2 * th) / (R * R), 0.0);
      outer = std::max(outer, glm::length(UnsteadyVelocity(p, R * er, t) - pot));
    }
  }
  for (int m = 0; m < 50; ++m)
    swing = std::max(swing, std::abs(UnsteadyVelocity(p, glm::dvec3(4, 0, 0), m * 0.1).y));
  std::cout << "vortex street: wall-normal velocity <= " << normal
            << ", outer boundary - potential <= " << outer
            << ", cross-flow on the wake's axis up to " << swing << std::endl;
  CF_CHECK(normal < 1e-14 && outer < 1e-14 && swing > 0.2);
  return EXIT_SUCCESS;
}

int CheckPathlineOrder()
{
  // Classical RK4: halving the step divides the error by ~16.
  struct Trial
  {
    UnsteadyParameters P;
    glm::dvec3 X0;
    double T1;
    int Steps; ///< the coarsest of 4 step counts
  };
  const Trial trials[2] = { { AllCases()[0], glm::dvec3(0.6, 0.4, 0.1), 10.0, 100 },
    { AllCases()[2], glm::dvec3(1.5, 0.8, 0.5), 3.0, 50 } };
  for (const Trial& trial : trials)
  {
    const glm::dvec3 ref = TraceUnsteadyPathline(trial.P, trial.X0, 0.0, trial.T1, 12800);
    std::vector<double> errors;
    for (int steps = trial.Steps; steps <= 8 * trial.Steps; steps *= 2)
      errors.push_back(
        glm::length(TraceUnsteadyPathline(trial.P, trial.X0, 0.0, trial.T1, steps) - ref));
    std::cout << UnsteadyCaseName(trial.P.Case) << " pathline to " << ref.x << " " << ref.y
              << ", errors";
    for (const double e : errors)
      std::cout << " " << e;
    std::cout << ", orders";
    for (std::size_t m = 0; m + 1 < errors.size(); ++m)
    {
      const double order = std::log2(errors[m] / errors[m + 1]);
      std::cout << " " << order;
      CF_CHECK(order > 3.6 && order < 4.4);
    }
    std::cout << std::endl;
    CF_CHECK(glm::length(ref - trial.X0) > 0.1);
    // Backward from the end returns to the start.
    const glm::dvec3 back = TraceUnsteadyPathline(trial.P, ref, trial.T1, 0.0, 12800);
    CF_CHECK(glm::length(back - trial.X0) < 1e-10);
  }
  const UnsteadyParameters rot = AllCases()[1];
  CF_CHECK(
    TraceUnsteadyPathline(rot, glm::dvec3(1, 0.5, 0.2), 0.0, 4.0, 10) == glm::dvec3(1, 0.5, 0.2));
  CF_CHECK(
    TraceUnsteadyPathline(AllCases()[0], glm::dvec3(1, 0.5, 0), 0, 1, 0) == glm::dvec3(1, 0.5, 0));
  return EXIT_SUCCESS;
}

int CheckBadParameters()
{
  auto refused = [](UnsteadyParameters p, double t, const std::string& says)
  {
    const UnsteadyStepData s = GenerateUnsteadyStep(p, t);
    std::cout << "refused: " << s.Grid.Error << std::endl;
    return s.Grid.Error.find(says) != std::string::npos && s.Grid.Points.empty() &&
      s.Grid.Velocity.empty() && s.GridVelocity.empty();
  };
  UnsteadyParameters p = AllCases()[0];
  p.Dims[0] = 1;
  CF_CHECK(refused(p, 0.0, "at least 2 nodes along every axis, not 1 x 21 x 5"));
  p = AllCases()[1];
  p.Dims[1] = 2;
  CF_CHECK(refused(p, 0.0, "3 along j"));
  p = AllCases()[0];
  p.Grading = 0.5;
  CF_CHECK(refused(p, 0.0, "Grading must be in [1, 1e12]"));
  p.Grading = 100.0;
  CF_CHECK(refused(p, std::nan(""), "the time is not finite"));
  p.Amplitude = std::nan("");
  CF_CHECK(refused(p, 0.0, "must be finite"));
  p = AllCases()[2];
  p.SheddingPeriod = 0.0;
  CF_CHECK(refused(p, 0.0, "SheddingPeriod"));
  p.Case = static_cast<UnsteadyCase>(7);
  CF_CHECK(refused(p, 0.0, "unknown unsteady case 7"));
  CF_CHECK(std::string(UnsteadyCaseName(UnsteadyCase::VortexStreet)) == "vortex-street");
  return EXIT_SUCCESS;
}
/// Largest difference of @p g's arrays from the kernel's step @p s (1e300 when one is missing).
double SourceDifference(vtkStructuredGrid* g, const UnsteadyStepData& s)
{
  vtkDataArray* v = g->GetPointData()->GetVectors();
  vtkDataArray* u = g->GetPointData()->GetArray("ExactIndexVelocity");
  vtkDataArray* w = g->GetPointData()->GetArray("GridVelocity");
  if (!v || std::string(v->GetName()) != "Velocity" || !u ||
    g->GetNumberOfPoints() != vtkIdType(s.Grid.Points.size() / 3) ||
    (w == nullptr) != s.GridVelocity.empty())
    return 1e300;
  double worst = 0.0;
  for (vtkIdType n = 0; n < g->GetNumberOfPoints(); ++n)
    for (int c = 0; c < 3; ++c)
    {
      const std::size_t q = 3 * std::size_t(n) + c;
      worst = std::max({ worst, std::abs(g->GetPoint(n)[c] - s.Grid.Points[q]),
        std::abs(v->GetComponent(n, c) - s.Grid.Velocity[q]),
        std::abs(u->GetComponent(n, c) - s.Grid.ExactIndexVelocity[q]),
        w ? std::abs(w->GetComponent(n, c) - s.GridVelocity[q]) : 0.0 });
    }
  return worst;
}

int CheckSource()
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToDoubleGyre();
  src->SetDimensions(41, 21, 5);
  CF_CHECK(src->GetExecutive()->UpdateInformation() == 1);
  vtkInformation* info = src->GetOutputInformation(0);
  const double* times = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  const double* range = info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  CF_CHECK(times && info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) == 21);
  for (int k = 0; k < 21; ++k)
    CF_CHECK(times[k] == 0.5 * k);
  CF_CHECK(range && range[0] == 0.0 && range[1] == 10.0);
  // The step at a time: the last at or below it, clamped to the range.
  const double requests[][2] = { { -3.0, 0.0 }, { 0.0, 0.0 }, { 2.4, 2.0 }, { 2.5, 2.5 },
    { 2.5 - 1e-9, 2.5 }, { 7.0, 7.0 }, { 100.0, 10.0 } };
  UnsteadyParameters p = UnsteadyParametersFor(UnsteadyCase::DoubleGyre, 41, 21, 5);
  for (const auto& rq : requests)
  {
    CF_CHECK(src->UpdateTimeStep(rq[0]) == 1);
    vtkStructuredGrid* out = src->GetOutput();
    CF_CHECK(out->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()));
    const double t = out->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP());
    const double d = SourceDifference(out, GenerateUnsteadyStep(p, rq[1]));
    std::cout << "source: t = " << rq[0] << " gives the step at " << t << ", " << d
              << " from the kernel's" << std::endl;
    CF_CHECK(t == rq[1] && d == 0.0);
  }
  // The rotating grid with its grid velocity, its own steps, and without it.
  src->SetCaseToRotatingGrid();
  src->SetDimensions(9, 33, 3);
  src->SetNumberOfTimeSteps(5);
  src->SetTimeStepSpacing(0.25);
  src->SetStartTime(1.0);
  CF_CHECK(src->UpdateTimeStep(1.6) == 1);
  p = UnsteadyParametersFor(UnsteadyCase::RotatingGrid, 9, 33, 3);
  CF_CHECK(src->GetOutput()->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()) == 1.5);
  CF_CHECK(SourceDifference(src->GetOutput(), GenerateUnsteadyStep(p, 1.5)) == 0.0);
  CF_CHECK(info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE())[1] == 2.0);
  src->WriteGridVelocityOff();
  p.WriteGridVelocity = false;
  CF_CHECK(src->UpdateTimeStep(1.0) == 1);
  CF_CHECK(SourceDifference(src->GetOutput(), GenerateUnsteadyStep(p, 1.0)) == 0.0);
  std::string errors;
  vtkNew<vtkCallbackCommand> catcher;
  catcher->SetClientData(&errors);
  catcher->SetCallback([](vtkObject*, unsigned long, void* data, void* text)
    { *static_cast<std::string*>(data) += static_cast<const char*>(text); });
  src->AddObserver(vtkCommand::ErrorEvent, catcher);
  src->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, catcher);
  // A case out of range: refused with an error naming it, the case stays.
  const int before = src->GetCase();
  src->SetCase(99);
  CF_CHECK(src->GetCase() == before &&
    errors.find("Case 99 is out of range [0, 10]") != std::string::npos);
  errors.clear();
  // Bad dimensions: a failed request with the reason.
  src->SetCaseToVortexStreet();
  src->SetDimensions(9, 33, 1);
  CF_CHECK(src->UpdateTimeStep(1.0) == 0);
  CF_CHECK(errors.find("Cannot generate the VortexStreet case: vortex-street needs at least 2 "
                       "nodes along every axis") != std::string::npos);
  // A steady case publishes no time.
  src->SetCaseToCylinder();
  src->SetDimensions(8, 9, 3);
  CF_CHECK(src->GetExecutive()->Update() == 1);
  CF_CHECK(!info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) &&
    !info->Has(vtkStreamingDemandDrivenPipeline::TIME_RANGE()));
  return EXIT_SUCCESS;
}
} // namespace

int TestUnsteadyFlows(int, char*[])
{
  if (CheckIndexVelocity() != EXIT_SUCCESS || CheckGridVelocity() != EXIT_SUCCESS ||
    CheckDoubleGyre() != EXIT_SUCCESS || CheckPeriodicity() != EXIT_SUCCESS ||
    CheckVortexStreet() != EXIT_SUCCESS || CheckPathlineOrder() != EXIT_SUCCESS ||
    CheckBadParameters() != EXIT_SUCCESS || CheckSource() != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
