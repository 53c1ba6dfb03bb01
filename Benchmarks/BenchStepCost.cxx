// SPDX-License-Identifier: BSD-3-Clause
// Benchmark: the time budget's rule (CurviFlowTextureBudget.h) against the clock, on this
// machine, in one run.
// 1. The nominal cost of the advection (NominalStepCost: the run's sub-steps per texel, the
//    scheme's back-traces, the backend's threads) against its measured time, through
//    vtkCurviFlowPipeline at one and two texels per cell, on the CPU path and on the GPU (the
//    rule names it a software rasteriser or a GPU from GL_RENDERER), on synthetic grids:
//    measured / nominal near 1 means the rule's constants hold here.
// 2. The texture sized from a 640 x 480 view within a time budget of B seconds: the
//    advection's measured seconds against B (the rule plans for a share of it).
//
//   build/bin/BenchStepCost [--steps S] [--budget B]   (defaults 30 and 5)
#include "CurviFlowPipelineReport.h"
#include "CurviFlowTextureBudget.h"
#include "CurviFlowThreads.h"
#include "vtkCurviFlowPipeline.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkGPUTextureAdvector.h"
#include "vtkOpenGLTextureAdvection.h"

#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
struct Case
{
  const char* Name;
  int Type;
  int Dims[3];
};

constexpr Case Cases[] = {
  { "potential cylinder", vtkCurvilinearFlowSource::POTENTIAL_CYLINDER, { 33, 97, 9 } },
  { "delta wing (1e4:1)", vtkCurvilinearFlowSource::DELTA_WING_VORTEX, { 21, 33, 33 } },
  { "boundary layer", vtkCurvilinearFlowSource::BOUNDARY_LAYER, { 41, 41, 21 } },
};

vtkSmartPointer<vtkStructuredGrid> Grid(const Case& c)
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCase(c.Type);
  src->SetDimensions(c.Dims[0], c.Dims[1], c.Dims[2]);
  src->Update();
  return src->GetOutput();
}

/// One row of part 1: @p grid at @p factor texels per cell on @p backend for @p steps steps.
bool CostRow(const Case& c, vtkStructuredGrid* grid, double factor, int backend, int steps)
{
  vtkNew<vtkCurviFlowPipeline> p;
  p->SetInputData(grid);
  p->SetSamplingFactor(factor);
  p->SetBackend(backend);
  p->SetNumberOfSteps(steps);
  if (!p->Update())
  {
    std::printf("%s: %s\n", c.Name, p->GetLastError());
    return false;
  }
  const curviflow::PipelineReport& r = p->GetReport();
  vtkOpenGLTextureAdvection* adv = p->GetAdvection();
  const bool onGPU = r.Backend == "GPU";
  const bool software = onGPU && adv->GetAdvector()->IsSoftwareRasterizer();
  const curviflow::CostBackend where = !onGPU ? curviflow::CostBackend::CPU
    : software                                ? curviflow::CostBackend::SoftwareGPU
                                              : curviflow::CostBackend::HardwareGPU;
  curviflow::StepCost cost = curviflow::NominalStepCost(where, curviflow::CostThreads(where),
    r.SubStepMean, curviflow::BackTracesPerStep(adv), curviflow::LooksUpDepartures(adv));
  const double texels = double(r.TextureDims[0]) * r.TextureDims[1] * r.TextureDims[2];
  cost.ProbeTexels = static_cast<long long>(texels); // (this run's sub-steps: no growth)
  const double nominal = cost.RunSeconds(texels, steps);
  std::printf("%-20s %4.1f %-4s %9.0f %6.2f %9.3f %9.3f %6.2f\n", c.Name, factor, r.Backend.c_str(),
    texels, r.SubStepMean, r.AdvectionSeconds, nominal, r.AdvectionSeconds / nominal);
  return true;
}

/// One row of part 2: @p grid sized from a 640 x 480 view within @p budget seconds.
bool BudgetRow(const Case& c, vtkStructuredGrid* grid, int backend, int steps, double budget)
{
  vtkNew<vtkRenderWindow> window; // (the sizing needs the view, not a context)
  window->SetSize(640, 480);
  vtkNew<vtkRenderer> ren;
  window->AddRenderer(ren);
  ren->ResetCamera(grid->GetBounds());
  vtkNew<vtkCurviFlowPipeline> p;
  p->SetInputData(grid);
  p->SetBackend(backend);
  p->SetNumberOfSteps(steps);
  p->SetTimeBudget(budget);
  p->SetRenderer(ren);
  if (!p->Update())
  {
    std::printf("%s: %s\n", c.Name, p->GetLastError());
    return false;
  }
  const curviflow::PipelineReport& r = p->GetReport();
  std::printf("%-20s %-4s %9lld %6.2f %9.3f %9.3f %s\n", c.Name, r.Backend.c_str(), r.Sizing.Texels,
    r.SubStepMean, r.AdvectionSeconds, budget,
    r.Sizing.LimitedByTime ? "(limited by the time)" : "(not limited by the time)");
  return true;
}
} // namespace

int main(int argc, char* argv[])
{
  curviflow::UseThreadedSMPBackend(); // (the library's default, reported below)
  int steps = 30;
  double budget = 5.0;
  for (int a = 1; a + 1 < argc; a += 2)
  {
    if (!std::strcmp(argv[a], "--steps"))
      steps = std::atoi(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--budget"))
      budget = std::atof(argv[a + 1]);
  }
  if (steps < 1 || !(budget > 0.0))
  {
    std::fprintf(stderr, "usage: BenchStepCost [--steps S >= 1] [--budget B > 0]\n");
    return EXIT_FAILURE;
  }
  std::printf("CurviFlow benchmark: the time budget's nominal step cost, %d steps, %d CPU "
              "threads (%s)\n\n",
    steps, vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend());
  std::printf("%-20s %4s %-4s %9s %6s %9s %9s %6s\n", "grid", "f", "ran", "texels", "subst",
    "measured", "nominal", "ratio");
  bool ok = true;
  for (const Case& c : Cases)
  {
    vtkSmartPointer<vtkStructuredGrid> grid = Grid(c);
    for (double factor : { 1.0, 2.0 })
      for (int backend : { vtkCurviFlowPipeline::CPU, vtkCurviFlowPipeline::GPU })
        ok = CostRow(c, grid, factor, backend, steps) && ok;
  }
  std::printf(
    "\nsized from a 640 x 480 view within a time budget of %g s (%d steps)\n", budget, steps);
  std::printf(
    "%-20s %-4s %9s %6s %9s %9s\n", "grid", "ran", "texels", "subst", "measured", "budget");
  for (const Case& c : Cases)
  {
    vtkSmartPointer<vtkStructuredGrid> grid = Grid(c);
    for (int backend : { vtkCurviFlowPipeline::CPU, vtkCurviFlowPipeline::GPU })
      ok = BudgetRow(c, grid, backend, steps, budget) && ok;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
