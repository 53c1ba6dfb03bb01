// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowTextureBudget.h"

#include "CurviFlowFieldContract.h"
#include "CurviFlowPipelineDefaults.h"
#include "vtkCallbackCommand.h"
#include "vtkCurvilinearTextureSizer.h"
#include "vtkDataObject.h"
#include "vtkExecutive.h"
#include "vtkGPUTextureAdvector.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLTextureAdvection.h"
#include "vtkSMPTools.h"
#include "vtkTextureAdvection.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace curviflow
{
namespace
{
/// The share of the time budget the sizing plans for (the rest: the model's error).
constexpr double TimeBudgetShare = 0.8;

/// The nominal costs of one sub-step of one back-trace of one texel on one thread, of a
/// step's fixed work, and of one pass of departure-point lookups over a texel (the CPU path's;
/// NominalStepCost), per CostBackend. Calibrated with BenchStepCost on the reference machine
/// (docs/curviflow-render.md); the hardware GPU's are an assumption.
struct BackendCost
{
  double SubStepSeconds;
  double PassSeconds;
  double LookupSeconds;
  const char* Name;
};
constexpr BackendCost Costs[] = {
  { 300e-9, 0.0, 20e-9, "the CPU path" },
  { 700e-9, 30e-3, 0.0, "a software rasteriser" },
  { 1e-9, 1e-4, 0.0, "a GPU" },
};

/// The texels the time budget allows are found to this relative precision.
constexpr double TexelPrecision = 1e-3;

/// One Update of @p adv at @p steps steps (its warnings, e.g. that so few steps hardly move the
/// texture, are not the user's concern); false when it fails.
bool QuietRun(vtkTextureAdvection* adv, int steps)
{
  vtkNew<vtkCallbackCommand> quiet; // (an observer stops vtkWarningMacro's display)
  const unsigned long tag = adv->AddObserver(vtkCommand::WarningEvent, quiet);
  adv->SetNumberOfSteps(steps);
  const bool ok = adv->GetExecutive()->Update() != 0;
  adv->RemoveObserver(tag);
  return ok;
}
} // namespace

std::string SizingReport::Summary() const
{
  std::ostringstream s;
  s << "factors " << this->Factors[0] << " x " << this->Factors[1] << " x " << this->Factors[2]
    << " texels per cell, " << this->MiB << " MiB of textures (budget " << this->BudgetMiB
    << " MiB)";
  if (!this->FromScreen)
  {
    s << ", as the sampling factor says";
    return s.str();
  }
  s << "; from the screen: cells of " << this->PixelsPerCell[0] << " x " << this->PixelsPerCell[1]
    << " x " << this->PixelsPerCell[2] << " px (90th percentile of the edges), "
    << this->PixelsPerTexel << " px per texel";
  if (this->LimitedByMemory)
    s << ", scaled down to the memory budget";
  if (this->Costed)
  {
    const StepCost& c = this->Cost;
    s << (this->LimitedByTime ? ", scaled down to" : ", within") << " the time budget ("
      << this->TimeBudget << " s at a nominal " << c.PerTexelStep(this->Steps) * 1e9
      << " ns per texel-step over " << this->Steps << " steps";
    if (c.PassSeconds > 0.0)
      s << " and " << c.PassSeconds * 1e3 << " ms a step";
    s << ": " << c.Rule << "; at the probe's " << c.ProbeTexels
      << " texels, the traces growing with the factor up to x" << c.MaximumGrowth << ")";
  }
  return s.str();
}

double StepCost::Growth(double texels) const
{
  const double probe = static_cast<double>(std::max(this->ProbeTexels, 1LL));
  return texels > probe ? std::min(std::cbrt(texels / probe), std::max(this->MaximumGrowth, 1.0))
                        : 1.0;
}

double StepCost::RunSeconds(double texels, int steps, bool setup) const
{
  const double once = setup ? this->SetupSeconds : 0.0;
  const double grown = this->Growth(texels) * (once + steps * this->TexelSeconds);
  return steps * this->PassSeconds + texels * (grown + steps * this->LookupSeconds);
}

double StepCost::PerTexelStep(int steps) const
{
  steps = std::max(steps, 1);
  return this->SetupSeconds / steps + this->TexelSeconds + this->LookupSeconds;
}

StepCost NominalStepCost(
  CostBackend backend, int threads, double subSteps, int tracesPerStep, bool departures)
{
  const BackendCost& c = Costs[static_cast<int>(backend)];
  threads = backend == CostBackend::HardwareGPU ? 1 : std::max(threads, 1);
  subSteps = std::max(subSteps, 1.0);
  tracesPerStep = std::max(tracesPerStep, 1);
  departures = departures && backend == CostBackend::CPU;
  StepCost cost;
  const double trace = c.SubStepSeconds * subSteps / threads;
  std::ostringstream s;
  s << subSteps << " sub-steps per texel x " << tracesPerStep << " back-trace"
    << (tracesPerStep > 1 ? "s" : "") << " x " << c.SubStepSeconds * 1e9 << " ns on " << c.Name;
  if (departures)
  {
    // Traced once (and once more for the sub-step statistics); a lookup pass per trace and
    // step, and one more for MacCormack's limiter.
    const int passes = tracesPerStep > 1 ? tracesPerStep + 1 : 1;
    cost.SetupSeconds = trace * (tracesPerStep + 1);
    cost.LookupSeconds = c.LookupSeconds * passes / threads;
    s << ", traced once (the departure points, and the sub-step statistics), then " << passes
      << " lookup pass" << (passes > 1 ? "es" : "") << " x " << c.LookupSeconds * 1e9
      << " ns a step";
  }
  else
  {
    cost.TexelSeconds = trace * tracesPerStep;
  }
  cost.PassSeconds = c.PassSeconds;
  if (backend != CostBackend::HardwareGPU)
    s << " / " << threads << " thread" << (threads > 1 ? "s" : "");
  if (backend == CostBackend::CPU)
    s << " (" << vtkSMPTools::GetBackend() << ")";
  cost.Rule = s.str();
  return cost;
}

namespace
{
/**
 * The most texels whose nominal @p steps steps (StepCost::RunSeconds, with the run's setup or
 * not) take less than @p seconds; at least one texel: a budget that the steps' fixed costs
 * exhaust takes the smallest texture. The seconds grow with the texels: bisected between a
 * texture that fits and one that does not (found by doubling).
 */
long long TexelsWithin(const StepCost& cost, double seconds, int steps, bool setup)
{
  auto fits = [&](double texels) { return cost.RunSeconds(texels, steps, setup) < seconds; };
  if (!fits(1.0))
    return 1;
  double lo = 1.0, hi = 2.0;
  while (fits(hi) && hi < 1e18)
  {
    lo = hi;
    hi *= 2.0;
  }
  while (hi - lo > TexelPrecision * lo)
  {
    const double mid = 0.5 * (lo + hi);
    (fits(mid) ? lo : hi) = mid;
  }
  return std::max(1LL, static_cast<long long>(lo));
}

/**
 * The most texels @p request's time budget allows (0: no limit): the largest texture whose
 * nominal run takes at most the budget's planned share, and with FrameSeconds whose frame of
 * FrameSteps steps (continuing the run) takes at most that share of it.
 */
long long TimeTexels(const SizingRequest& request)
{
  if (request.TimeBudget <= 0.0 || !request.Costed || request.Steps <= 0)
    return 0;
  long long texels =
    TexelsWithin(request.Cost, TimeBudgetShare * request.TimeBudget, request.Steps, true);
  if (request.FrameSeconds > 0.0 && request.FrameSteps > 0)
    texels = std::min(texels,
      TexelsWithin(
        request.Cost, TimeBudgetShare * request.FrameSeconds, request.FrameSteps, false));
  return texels;
}
} // namespace

int CostThreads(CostBackend backend)
{
  if (backend == CostBackend::HardwareGPU)
    return 1;
  if (backend == CostBackend::CPU)
    return vtkSMPTools::GetEstimatedNumberOfThreads();
  const char* env = std::getenv("LP_NUM_THREADS");
  const int given = env ? std::atoi(env) : 0;
  return given > 0 ? given : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

int BackTracesPerStep(vtkTextureAdvection* adv)
{
  return adv->GetScheme() == vtkTextureAdvection::SEMI_LAGRANGIAN ? 1 : 2;
}

bool LooksUpDepartures(vtkTextureAdvection* adv)
{
  return adv->GetCacheDepartures() && adv->GetMode() == vtkTextureAdvection::PROPERTY;
}

bool ChooseBackend(vtkOpenGLTextureAdvection* adv, long long texels, const std::string& choice,
  bool still, StepCost& cost, std::string& why, std::string& error)
{
  // The probe: one step on the backend asked for (auto: the GPU, where it is usable).
  adv->SetBackend(
    choice == "cpu" ? vtkOpenGLTextureAdvection::CPU : vtkOpenGLTextureAdvection::GPU);
  const int steps = adv->GetNumberOfSteps();
  const bool ran = QuietRun(adv, 1);
  adv->SetNumberOfSteps(steps);
  if (!ran)
  {
    error = "the texture advection failed (its one-step probe)";
    return false;
  }
  const double subSteps = std::max(adv->GetLastSubStepMean(), 1.0);
  const int traces = BackTracesPerStep(adv);
  const bool onGPU = std::string(adv->GetLastBackend()) == "GPU";
  const bool software = onGPU && adv->GetAdvector()->IsSoftwareRasterizer();
  const CostBackend device = software ? CostBackend::SoftwareGPU : CostBackend::HardwareGPU;
  StepCost cpu = NominalStepCost(
    CostBackend::CPU, CostThreads(CostBackend::CPU), subSteps, traces, LooksUpDepartures(adv));
  StepCost gpu = NominalStepCost(device, CostThreads(device), subSteps, traces);
  why.clear();
  for (StepCost* c : { &cpu, &gpu })
  {
    c->MaximumGrowth = std::max(adv->GetMaximumSubSteps() / subSteps, 1.0);
    c->ProbeTexels = std::max(texels, 1LL);
  }
  // (Frames continue on the CPU too, but in COORDINATES mode, which advects again.)
  const bool continues = still || adv->GetMode() == vtkTextureAdvection::PROPERTY;
  if (choice != "auto" || !continues)
  {
    cost = onGPU ? gpu : cpu;
    why = choice == "auto" ? " (auto: frames continue on the GPU)" : "";
    return true;
  }
  // The nominally faster, compared on the probe's texels over 100 steps.
  constexpr int CompareSteps = 100;
  const double n = static_cast<double>(std::max(texels, 1LL));
  const bool gpuFaster = onGPU && gpu.RunSeconds(n, CompareSteps) < cpu.RunSeconds(n, CompareSteps);
  std::ostringstream s;
  s << " (auto: nominally " << cpu.PerTexelStep(CompareSteps) * 1e9 << " ns per texel-step over "
    << CompareSteps << " steps on the CPU, ";
  if (!onGPU)
    s << "no usable GPU: " << adv->GetAdvector()->GetLastError() << ")";
  else
    s << gpu.PerTexelStep(CompareSteps) * 1e9 << " ns and " << gpu.PassSeconds * 1e3
      << " ms a step on " << (software ? "the software rasteriser " : "the GPU ")
      << adv->GetAdvector()->GetRendererName() << ")";
  why = s.str();
  adv->SetBackend(gpuFaster ? vtkOpenGLTextureAdvection::GPU : vtkOpenGLTextureAdvection::CPU);
  cost = gpuFaster ? gpu : cpu;
  return true;
}

bool FactorsFromScreen(vtkDataObject* input, vtkRenderer* ren, const SizingRequest& request,
  double factors[3], SizingReport& report)
{
  vtkNew<vtkCurvilinearTextureSizer> sizer;
  sizer->SetPixelsPerTexel(request.PixelsPerTexel);
  sizer->SetMemoryBudget(request.MemoryBudget);
  // Without the time limit first: what the memory budget alone would allow.
  if (!sizer->Compute(input, ren))
  {
    return false;
  }
  const bool byMemory = sizer->GetBudgetLimited();
  const long long memoryTexels = sizer->GetTexelCount();
  const long long timeTexels = TimeTexels(request);
  report.LimitedByTime = false;
  if (timeTexels > 0 && timeTexels < memoryTexels)
  {
    sizer->SetMaximumTexels(timeTexels);
    sizer->Compute(input, ren); // (one texel per node may exceed the time: then it is taken)
    report.LimitedByTime = sizer->GetBudgetLimited();
  }
  sizer->GetAxisSamplingFactors(factors);
  sizer->GetAxisSamplingFactors(report.Factors);
  sizer->GetPixelsPerCell(report.PixelsPerCell);
  report.FromScreen = true;
  report.PixelsPerTexel = request.PixelsPerTexel;
  report.Texels = sizer->GetTexelCount();
  report.MiB = sizer->MemoryOf(sizer->GetTexelCount());
  report.BudgetMiB = request.MemoryBudget;
  report.LimitedByMemory = byMemory && !report.LimitedByTime;
  report.Costed = request.Costed && request.TimeBudget > 0.0;
  report.Cost = request.Cost;
  report.Steps = request.Steps;
  report.TimeBudget = request.TimeBudget;
  return true;
}

bool FactorFits(vtkDataObject* input, double factor, double memoryBudget, SizingReport& report,
  std::string& error)
{
  vtkNew<vtkCurvilinearTextureSizer> sizer;
  sizer->SetMemoryBudget(memoryBudget);
  report.FromScreen = false;
  std::fill(report.Factors, report.Factors + 3, factor);
  report.BudgetMiB = memoryBudget;
  const bool fits = sizer->CheckBudget(input, factor);
  report.Texels = sizer->GetTexelCount();
  report.MiB = sizer->MemoryOf(sizer->GetTexelCount());
  if (!fits)
  {
    std::ostringstream m;
    m << "a sampling factor of " << factor
      << " exceeds the memory budget: lower the factor, or raise the budget";
    error = m.str();
    return false;
  }
  return true;
}

bool ScreenSizing::Keep(vtkDataObject* input, vtkRenderer* ren, const SizingRequest& request,
  const std::string& backend, double factors[3], SizingReport& report)
{
  const SizingRequest& k = this->Request;
  if (!this->Valid || this->FactorGiven || input != this->Input ||
    input->GetMTime() != this->Time || backend != this->Backend ||
    request.PixelsPerTexel != k.PixelsPerTexel || request.MemoryBudget != k.MemoryBudget ||
    request.TimeBudget != k.TimeBudget || request.Steps != k.Steps ||
    request.FrameSeconds != k.FrameSeconds || request.FrameSteps != k.FrameSteps)
  {
    return false;
  }
  double view[3];
  SizingReport fresh;
  if (!FactorsFromScreen(input, ren, this->Request, view, fresh))
  {
    return false;
  }
  bool within = true;
  for (int a = 0; a < 3; ++a)
  {
    within = within && view[a] <= this->Factors[a] * defaults::ResizeRatio &&
      view[a] * defaults::ResizeRatio >= this->Factors[a];
  }
  if (!within)
  {
    std::copy(view, view + 3, this->Factors);
    report = fresh;
  }
  std::copy(this->Factors, this->Factors + 3, factors);
  return true;
}

bool ScreenSizing::Size(vtkDataObject* input, vtkRenderer* ren, SizingRequest request,
  const std::string& backend, vtkOpenGLTextureAdvection* adv, long long texels, bool still,
  double factors[3], SizingReport& report, std::string& chosen, std::string& error)
{
  this->Valid = false;
  // (The backend is chosen without a time budget too; only the budget needs its cost.)
  StepCost cost;
  if (!ChooseBackend(adv, texels, backend, still, cost, chosen, error))
    return false;
  request.Costed = request.TimeBudget > 0.0;
  request.Cost = cost;
  if (!FactorsFromScreen(input, ren, request, factors, report))
  {
    error = "The texture does not fit the memory budget (see the sizer's message).";
    return false;
  }
  this->Remember(input, backend, adv, still, false);
  this->Request = request;
  std::copy(factors, factors + 3, this->Factors);
  return true;
}

void ScreenSizing::Remember(vtkDataObject* input, const std::string& backend,
  vtkOpenGLTextureAdvection* adv, bool still, bool factorGiven)
{
  this->Valid = true;
  this->FactorGiven = factorGiven;
  this->Input = input;
  this->Time = input->GetMTime();
  this->Backend = backend;
  this->Still = still;
  this->Chosen = adv->GetBackend();
}

bool ScreenSizing::Choose(vtkDataObject* input, const std::string& backend,
  vtkOpenGLTextureAdvection* adv, long long texels, bool still, std::string& chosen,
  std::string& error)
{
  if (this->Valid && this->FactorGiven && input == this->Input && input->GetMTime() == this->Time &&
    backend == this->Backend && still == this->Still)
  {
    return true; // (ConfigureAdvection gave the advection the kept choice)
  }
  if (backend != "auto")
  {
    this->Valid = false;
    return true; // (ConfigureAdvection gave the advection the backend asked for: no probe)
  }
  this->Valid = false;
  StepCost cost;
  if (!ChooseBackend(adv, texels, backend, still, cost, chosen, error))
    return false;
  this->Remember(input, backend, adv, still, true);
  return true;
}

} // namespace curviflow
