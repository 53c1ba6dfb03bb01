// SPDX-License-Identifier: BSD-3-Clause
// The advection in the flow's own terms: local sub-stepping of the back-traces (the count
// rule, its cap, exactness in uniform flow, second-order convergence in a rigid rotation,
// reversibility, no hang on NaN), the flow's scales (the volume-weighted median speed that a
// grid's grading does not bias, the mean flow, the body length from the walls or the domain),
// vtkTextureAdvection's StepRule BODY_LENGTHS_PER_STEP and TrailBodyLengths, and the view that
// sees the body (BodyViewKernel: a wing from above, a floor and a fin both obliquely).
#include "BodyViewKernel.h"
#include "CSpaceTestUtilities.h"
#include "CurviFlowFlowScales.h"
#include "FlowScaleKernel.h"
#include "TextureAdvectionKernel.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkTextureAdvection.h"

#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStructuredGrid.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <limits>
#include <vector>

using namespace curviflow;

namespace
{
/// A texel-space velocity field u_p(p) on a T0 x T1 x 1 texture (u_s = u_p / T).
struct Field
{
  AdvectionField F;
  std::vector<float> Velocity;
  template <typename U>
  Field(int t0, int t1, U&& up)
  {
    F.Dims[0] = t0;
    F.Dims[1] = t1;
    F.Dims[2] = 1;
    Velocity.resize(3 * F.NumberOfTexels());
    for (int j = 0; j < t1; ++j)
      for (int i = 0; i < t0; ++i)
      {
        const glm::dvec3 u = up(glm::dvec3(i, j, 0));
        const std::int64_t n = F.Index(i, j, 0);
        Velocity[3 * n] = float(u.x / t0);
        Velocity[3 * n + 1] = float(u.y / t1);
        Velocity[3 * n + 2] = 0.0f;
      }
    F.Velocity = Velocity.data();
  }
};

int CheckSubStepCount()
{
  // Uniform 5.5 texels per unit time: ceil(5.5) = 6 sub-steps, exact in a uniform field.
  Field f(40, 8, [](glm::dvec3) { return glm::dvec3(5.5, 0.0, 0.0); });
  SubStepRule rule;
  rule.MaximumSubSteps = 16;
  glm::dvec3 p(30.0, 3.0, 0.0);
  bool capped = true;
  CF_CHECK(BackTrace(f.F, p, 1.0, Integrator::RK2, rule, &capped) == 6 && !capped);
  CF_CHECK(std::abs(p.x - 24.5) < 1e-5 && std::abs(p.y - 3.0) < 1e-12);
  // The cap: 4 sub-steps, the last takes the remaining time (still exact here), counted.
  rule.MaximumSubSteps = 4;
  p = glm::dvec3(30.0, 3.0, 0.0);
  CF_CHECK(BackTrace(f.F, p, 1.0, Integrator::RK2, rule, &capped) == 4 && capped);
  CF_CHECK(std::abs(p.x - 24.5) < 1e-5);
  const SubStepStatistics s = MeasureSubSteps(f.F, 1.0, Integrator::RK2, rule);
  CF_CHECK(s.Texels == 320 && s.Maximum == 4 && s.Capped == 320 && s.Mean == 4.0);
  // One sub-step (the paper's rule) is one integrator step of the whole time.
  rule.MaximumSubSteps = 1;
  p = glm::dvec3(30.0, 3.0, 0.0);
  CF_CHECK(BackTrace(f.F, p, 1.0, Integrator::Euler, rule, &capped) == 1 && capped);
  // A field slow in one half and fast in the other: only the fast texels sub-step.
  Field g(64, 8, [](glm::dvec3 q) { return glm::dvec3(q.y < 4.0 ? 0.25 : 7.9, 0.0, 0.0); });
  rule.MaximumSubSteps = 16;
  const SubStepStatistics h = MeasureSubSteps(g.F, 1.0, Integrator::RK4, rule);
  CF_CHECK_MSG(h.Histogram[0] == 256 && h.Histogram[3] == 256 && h.Maximum == 8 && h.Capped == 0 &&
      std::abs(h.Mean - 4.5) < 1e-12,
    h.Histogram[0] << " " << h.Histogram[3] << " " << h.Maximum << " " << h.Mean);
  // A zero or NaN velocity ends the trace at once.
  Field z(8, 8, [](glm::dvec3) { return glm::dvec3(std::numeric_limits<double>::quiet_NaN()); });
  p = glm::dvec3(3.0, 3.0, 0.0);
  CF_CHECK(BackTrace(z.F, p, 1e6, Integrator::RK4, rule) == 1);
  return EXIT_SUCCESS;
}

/// Distance of the back-trace of (c + r, c) through the rotation by @p omega over dt = 1
/// from the exact foot, with sub-steps of @p texels (0: one step).
double RotationError(Integrator m, double texels, bool reverse = false)
{
  const double c = 31.5, omega = 0.8, r = 10.0; // 8 texels of travel, 0.8 rad
  // (A linear field: trilinear interpolation reproduces it exactly.)
  Field f(
    64, 64, [&](glm::dvec3 q) { return glm::dvec3(-omega * (q.y - c), omega * (q.x - c), 0.0); });
  SubStepRule rule;
  rule.MaximumSubSteps = texels > 0.0 ? 1024 : 1;
  rule.MaximumTexels = texels > 0.0 ? texels : 1.0;
  glm::dvec3 p(c + r, c, 0.0);
  BackTrace(f.F, p, 1.0, m, rule);
  if (reverse)
  {
    BackTrace(f.F, p, -1.0, m, rule); // the forward trace: back to the start
    return glm::length(p - glm::dvec3(c + r, c, 0.0));
  }
  const glm::dvec3 exact(c + r * std::cos(-omega), c + r * std::sin(-omega), 0.0);
  return glm::length(p - exact);
}

int CheckRotationAccuracy()
{
  const double one = RotationError(Integrator::RK2, 0.0);
  const double e1 = RotationError(Integrator::RK2, 1.0);
  const double e05 = RotationError(Integrator::RK2, 0.5);
  std::cout << "rotation, RK2: one step " << one << " texels, sub-steps of 1 texel " << e1
            << ", of 0.5 texel " << e05 << " (ratio " << e1 / e05 << ")\n";
  CF_CHECK(one > 0.5);                        // 8 texels in one RK2 step: far off
  CF_CHECK(e1 < 0.02);                        // r (h omega)^3 / 6 per sub-step, 8 sub-steps
  CF_CHECK(e1 / e05 > 3.5 && e1 / e05 < 4.5); // second order
  CF_CHECK(RotationError(Integrator::RK4, 1.0) < 1e-4);
  CF_CHECK(RotationError(Integrator::RK4, 1.0, true) < 1e-4); // negative dt: the forward trace
  return EXIT_SUCCESS;
}

/// Nodes of a box [0, lx] x [0, 1] x [0, 1] graded geometrically in y by @p ratio (largest
/// over smallest spacing), with velocity @p v(x).
struct Box
{
  int Dims[3] = { 9, 161, 3 };
  std::vector<double> Points, Velocity;
  template <typename V>
  Box(double lx, double ratio, V&& v)
  {
    const int nj = Dims[1];
    const double q = std::pow(ratio, 1.0 / (nj - 2));
    double total = 0.0;
    for (int j = 0; j < nj - 1; ++j)
      total += std::pow(q, j);
    for (int k = 0; k < Dims[2]; ++k)
      for (int j = 0; j < nj; ++j)
        for (int i = 0; i < Dims[0]; ++i)
        {
          double y = 0.0;
          for (int s = 0; s < j; ++s)
            y += std::pow(q, s) / total;
          const glm::dvec3 x(lx * i / (Dims[0] - 1.0), y, k / (Dims[2] - 1.0));
          const glm::dvec3 u = v(x);
          Points.insert(Points.end(), { x.x, x.y, x.z });
          Velocity.insert(Velocity.end(), { u.x, u.y, u.z });
        }
  }
};

int CheckFlowScales()
{
  // A linear profile u = (2 y, 0, 0) on a grid graded 1e4 : 1 towards y = 0: the volume-
  // weighted median speed is 1 whatever the grading; the nodes' median would be ~0.
  Box box(3.0, 1e4, [](glm::dvec3 x) { return glm::dvec3(2.0 * x.y, 0.0, 0.0); });
  FlowScaleAccumulator acc;
  acc.AddBlock(box.Dims, box.Points.data(), box.Velocity.data());
  FlowScales s = acc.Finish();
  std::cout << "graded box: reference speed " << s.ReferenceSpeed << ", body length "
            << s.BodyLength << ", " << s.Cells << " cells\n";
  CF_CHECK(s.Cells == 8 * 160 * 2);
  CF_CHECK(std::abs(s.ReferenceSpeed - 1.0) < 0.07); // (the median cell is 0.06 high)
  CF_CHECK(std::abs(s.MeanFlow[0] - 1.0) < 1e-12 && !s.FromWalls);
  CF_CHECK(std::abs(s.BodyLength - 3.0) < 1e-12 && s.DomainLength == s.BodyLength);
  std::vector<double> nodeSpeeds;
  for (std::size_t t = 0; t < box.Velocity.size(); t += 3)
    nodeSpeeds.push_back(box.Velocity[t]);
  std::nth_element(
    nodeSpeeds.begin(), nodeSpeeds.begin() + nodeSpeeds.size() / 2, nodeSpeeds.end());
  CF_CHECK(nodeSpeeds[nodeSpeeds.size() / 2] < 0.05); // what a node count would take
  // Walls from x = 0.5 to 2 (oblique points): the body length along the mean flow is 1.5.
  const double walls[9] = { 0.5, 0.0, 0.0, 2.0, 0.0, 1.0, 1.0, 0.0, 0.5 };
  acc.AddWallPoints(walls, 3);
  s = acc.Finish();
  CF_CHECK(s.FromWalls && std::abs(s.BodyLength - 1.5) < 1e-12);
  // Walls shorter than MinimumBodyFraction of the domain (a slip wall's stagnation quads) do
  // not set the body: the domain does.
  FlowScaleAccumulator stagnation;
  stagnation.AddBlock(box.Dims, box.Points.data(), box.Velocity.data());
  const double spot[6] = { 1.0, 0.0, 0.0, 1.0 + 0.9 * MinimumBodyFraction * 3.0, 0.0, 0.1 };
  stagnation.AddWallPoints(spot, 2);
  const FlowScales ignored = stagnation.Finish();
  CF_CHECK(
    !ignored.FromWalls && ignored.BodyLength == ignored.DomainLength && ignored.WallLength > 0.0);
  // The run's step and fading.
  CF_CHECK(std::abs(BodyTimeStep(s, 0.1) - 0.1 * 1.5 / s.ReferenceSpeed) < 1e-15);
  CF_CHECK(
    std::abs(TrailAttenuation(s, BodyTimeStep(s, 0.1), 2.0) - (1.0 - std::exp(-0.05))) < 1e-15);
  CF_CHECK(TrailAttenuation(s, 1.0, 0.0) == 0.0);
  // A flow at rest has no scale; a NaN velocity does not count.
  Box rest(1.0, 10.0, [](glm::dvec3) { return glm::dvec3(0.0); });
  rest.Velocity[0] = std::numeric_limits<double>::quiet_NaN();
  FlowScaleAccumulator still;
  still.AddBlock(rest.Dims, rest.Points.data(), rest.Velocity.data());
  s = still.Finish();
  CF_CHECK(s.ReferenceSpeed == 0.0 && BodyTimeStep(s, 0.1) == 0.0 && s.Cells == 8 * 160 * 2 - 1);
  return EXIT_SUCCESS;
}

/// A plate of @p n x @p n quads of unit area with normal @p normal.
std::vector<glm::dvec3> Plate(const glm::dvec3& normal, int n)
{
  return std::vector<glm::dvec3>(static_cast<std::size_t>(n * n), normal);
}

int CheckBodyView()
{
  const glm::dvec3 flow(1.0, 0.0, 0.0);
  // A wing in the plane z = 0 with the fluid above: seen from above, the flow across the screen.
  BodyView v = ChooseBodyView({ Plate(glm::dvec3(0, 0, -1), 4) }, flow, glm::dvec3(0, 0, 1));
  CF_CHECK_MSG(glm::length(v.Direction - glm::dvec3(0, 0, 1)) < 1e-9, v.Direction.z);
  CF_CHECK(std::abs(glm::dot(v.Up, flow)) < 1e-12 && std::abs(glm::dot(v.Up, v.Direction)) < 1e-12);
  CF_CHECK(std::abs(v.Largest - 16.0) < 1e-9);
  CF_CHECK(std::abs(ProjectedArea(Plate(glm::dvec3(0, 0, -1), 4), v.Direction) - 16.0) < 1e-9);
  // A floor (z) and a fin (y) four times smaller: both seen at 45 degrees, the floor below.
  v = ChooseBodyView(
    { Plate(glm::dvec3(0, 0, -1), 4), Plate(glm::dvec3(0, -1, 0), 2) }, flow, glm::dvec3(0, 1, 1));
  std::cout << "floor and fin: view (" << v.Direction.x << ", " << v.Direction.y << ", "
            << v.Direction.z << "), up (" << v.Up.x << ", " << v.Up.y << ", " << v.Up.z << ")\n";
  CF_CHECK(std::abs(v.Direction.y - std::sqrt(0.5)) < 0.03 &&
    std::abs(v.Direction.z - std::sqrt(0.5)) < 0.03);
  CF_CHECK(v.Up.z > 0.5); // (the floor's normal into the fluid is +z)
  // A face seen only along the flow (an inlet) does not count; a zero flow counts as +x.
  v = ChooseBodyView({ Plate(glm::dvec3(0, 0, -1), 4), Plate(glm::dvec3(-1, 0, 0), 4) },
    glm::dvec3(0.0), glm::dvec3(0, 0, 1));
  CF_CHECK(std::abs(v.Direction.z - 1.0) < 1e-9);
  return EXIT_SUCCESS;
}

/// A flow at rest but for one node: no scale (a warning), the texel rule's step, a finite texture.
int CheckAtRestButOneNode(vtkCurvilinearFlowSource* src)
{
  vtkNew<vtkStructuredGrid> grid;
  grid->DeepCopy(src->GetOutput());
  vtkDataArray* v = grid->GetPointData()->GetArray("Velocity");
  for (vtkIdType t = 0; t < v->GetNumberOfTuples(); ++t)
    v->SetTuple3(t, 0.0, 0.0, 0.0);
  int d[3];
  grid->GetDimensions(d);
  v->SetTuple3((vtkIdType(d[2] / 2) * d[1] + d[1] / 2) * d[0] + d[0] / 2, 1.0, 0.0, 0.0);
  vtkNew<vtkCToCSpaceResample> cs;
  cs->SetInputData(grid);
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputConnection(cs->GetOutputPort());
  adv->SetGridData(grid);
  adv->UseFlowTermDefaults();
  adv->SetNumberOfSteps(4);
  vtkNew<vtkTest::ErrorObserver> warnings;
  adv->AddObserver(vtkCommand::WarningEvent, warnings);
  adv->AddObserver(vtkCommand::ErrorEvent, warnings);
  CF_CHECK(adv->GetExecutive()->Update() == 1 && !warnings->GetError());
  std::cout << "at rest but one node: " << warnings->GetWarningMessage() << "\n";
  CF_CHECK(warnings->GetWarningMessage().find("no speed or length scale") != std::string::npos);
  CF_CHECK(adv->GetLastReferenceSpeed() == 0.0 && adv->GetLastTimeStep() > 0.0);
  vtkDataArray* tex = adv->GetOutput()->GetPointData()->GetArray("AdvectedTexture");
  for (vtkIdType t = 0; t < tex->GetNumberOfTuples(); ++t)
    CF_CHECK(std::isfinite(tex->GetTuple1(t)));
  return EXIT_SUCCESS;
}

int CheckFilterStepRule()
{
  // The boundary-layer grid (walls at j = 0, graded 1000 : 1): the step in body lengths.
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCase(vtkCurvilinearFlowSource::BOUNDARY_LAYER);
  src->SetDimensions(17, 33, 3);
  vtkNew<vtkCToCSpaceResample> cs;
  cs->SetInputConnection(src->GetOutputPort());
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputConnection(cs->GetOutputPort());
  adv->SetGridConnection(src->GetOutputPort());
  adv->SetNumberOfSteps(3);
  adv->SetStepRuleToBodyLengths();
  adv->SetBodyLengthsPerStep(0.05);
  adv->SetTrailBodyLengths(0.5);
  adv->Update();
  const double V = adv->GetLastReferenceSpeed(), L = adv->GetLastBodyLength();
  std::cout << "boundary layer: V " << V << ", L " << L
            << (adv->GetLastBodyFromWalls() ? " (walls)" : "") << ", dt " << adv->GetLastTimeStep()
            << ", sub-steps mean " << adv->GetLastSubStepMean() << ", most "
            << adv->GetLastSubStepMaximum() << "\n";
  CF_CHECK(V > 0.0 && adv->GetLastBodyFromWalls() && std::abs(L - 1.0) < 1e-6); // (float points)
  CF_CHECK(std::abs(adv->GetLastTimeStep() - 0.05 * L / V) < 1e-12 * adv->GetLastTimeStep());
  CF_CHECK(std::abs(adv->GetLastAttenuation() - (1.0 - std::exp(-0.1))) < 1e-12);
  vtkDataArray* sub = adv->GetOutput()->GetFieldData()->GetArray("SubSteps");
  CF_CHECK(sub && sub->GetNumberOfTuples() == 3 && sub->GetTuple1(0) == adv->GetLastSubStepMean());
  CF_CHECK(adv->GetLastSubStepMean() >= 1.0 && adv->GetLastSubStepMaximum() <= 16);
  // Without the grid: a warning, and the step of TexelsPerStep.
  vtkNew<vtkTextureAdvection> alone;
  alone->SetInputConnection(cs->GetOutputPort());
  alone->SetStepRuleToBodyLengths();
  alone->SetNumberOfSteps(1);
  vtkNew<vtkTest::ErrorObserver> warnings;
  alone->AddObserver(vtkCommand::WarningEvent, warnings);
  alone->Update();
  CF_CHECK(warnings->GetWarning() &&
    warnings->GetWarningMessage().find("need the P-Space grid on port 2") != std::string::npos);
  CF_CHECK(alone->GetLastTimeStep() > 0.0 && alone->GetLastReferenceSpeed() == 0.0);
  return CheckAtRestButOneNode(src);
}
}

int TestFlowTerms(int, char*[])
{
  if (CheckSubStepCount() != EXIT_SUCCESS || CheckRotationAccuracy() != EXIT_SUCCESS ||
    CheckFlowScales() != EXIT_SUCCESS || CheckBodyView() != EXIT_SUCCESS ||
    CheckFilterStepRule() != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
