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

/// The nominal costs of one sub-step of one back-trace of one texel on one thread, and of a
/// step's fixed work (NominalStepCost), per CostBackend. Calibrated with BenchStepCost on the
/// reference machine (docs/curviflow-render.md); the hardware GPU's are an assumption.
struct BackendCost
{
  double SubStepSeconds;
  double PassSeconds;
  const char* Name;
};
constexpr BackendCost Costs[] = {
  { 300e-9, 0.0, "the CPU path" },
  { 700e-9, 30e-3, "a software rasteriser" },
  { 1e-9, 1e-4, "a GPU" },
};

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
  if (this->StepSeconds > 0.0)
  {
    s << (this->LimitedByTime ? ", scaled down to" : ", within") << " the time budget ("
      << this->TimeBudget << " s at a nominal " << this->StepSeconds * 1e9 << " ns per texel-step";
    if (this->PassSeconds > 0.0)
      s << " and " << this->PassSeconds * 1e3 << " ms a step";
    s << ": " << this->CostRule << "; at the probe's " << this->ProbeTexels
      << " texels, growing with the factor up to x" << this->MaximumGrowth << ")";
  }
  return s.str();
}

StepCost NominalStepCost(CostBackend backend, int threads, double subSteps, int tracesPerStep)
{
  const BackendCost& c = Costs[static_cast<int>(backend)];
  threads = backend == CostBackend::HardwareGPU ? 1 : std::max(threads, 1);
  subSteps = std::max(subSteps, 1.0);
  tracesPerStep = std::max(tracesPerStep, 1);
  StepCost cost;
  cost.TexelSeconds = c.SubStepSeconds * subSteps * tracesPerStep / threads;
  cost.PassSeconds = c.PassSeconds;
  std::ostringstream s;
  s << subSteps << " sub-steps per texel x " << tracesPerStep << " back-trace"
    << (tracesPerStep > 1 ? "s" : "") << " x " << c.SubStepSeconds * 1e9 << " ns on " << c.Name;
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
 * The most texels @p request's time budget allows (0: no limit). The cost of a texel-step
 * grows with the texture: a texel's sub-steps count its travel in texels, so they grow with
 * the factor of the texture over the probe's, (texels / probe texels)^(1/3), up to the
 * request's MaximumGrowth (the sub-step cap). At least one texel: a budget that the steps'
 * fixed costs exhaust takes the smallest texture.
 */
long long TimeTexels(const SizingRequest& request)
{
  if (request.TimeBudget <= 0.0 || request.StepSeconds <= 0.0 || request.Steps <= 0)
    return 0;
  const double perStep = TimeBudgetShare * request.TimeBudget / request.Steps;
  const double flat = std::max(perStep - request.PassSeconds, 0.0) / request.StepSeconds;
  const double probe = static_cast<double>(std::max(request.ProbeTexels, 1LL));
  double texels = flat;
  if (flat > probe)
  {
    // texels * (texels / probe)^(1/3) = flat, unless the growth reaches its cap first.
    texels = std::pow(flat, 0.75) * std::pow(probe, 0.25);
    const double growth = std::cbrt(texels / probe);
    if (growth > request.MaximumGrowth)
      texels = flat / request.MaximumGrowth;
  }
  return std::max(1LL, static_cast<long long>(texels));
}

/// Seconds of a whole run of @p steps steps on @p texels texels at @p cost.
double RunSeconds(const StepCost& cost, double texels, int steps)
{
  return steps * (cost.PassSeconds + texels * cost.TexelSeconds);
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
  return adv->GetScheme() == vtkTextureAdvection::MACCORMACK ? 2 : 1;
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
  const StepCost cpu =
    NominalStepCost(CostBackend::CPU, CostThreads(CostBackend::CPU), subSteps, traces);
  const StepCost gpu = NominalStepCost(device, CostThreads(device), subSteps, traces);
  why.clear();
  const double growth = std::max(adv->GetMaximumSubSteps() / subSteps, 1.0);
  // (Frames continue on the CPU too, but in COORDINATES mode, which advects again.)
  const bool continues = still || adv->GetMode() == vtkTextureAdvection::PROPERTY;
  if (choice != "auto" || !continues)
  {
    cost = onGPU ? gpu : cpu;
    cost.MaximumGrowth = growth;
    why = choice == "auto" ? " (auto: frames continue on the GPU)" : "";
    return true;
  }
  // The nominally faster, compared on the probe's texels over 100 steps.
  constexpr int CompareSteps = 100;
  const double n = static_cast<double>(std::max(texels, 1LL));
  const bool gpuFaster =
    onGPU && RunSeconds(gpu, n, CompareSteps) < RunSeconds(cpu, n, CompareSteps);
  std::ostringstream s;
  s << " (auto: nominally " << cpu.TexelSeconds * 1e9 << " ns per texel-step on the CPU, ";
  if (!onGPU)
    s << "no usable GPU: " << adv->GetAdvector()->GetLastError() << ")";
  else
    s << gpu.TexelSeconds * 1e9 << " ns and " << gpu.PassSeconds * 1e3 << " ms a step on "
      << (software ? "the software rasteriser " : "the GPU ")
      << adv->GetAdvector()->GetRendererName() << ")";
  why = s.str();
  adv->SetBackend(gpuFaster ? vtkOpenGLTextureAdvection::GPU : vtkOpenGLTextureAdvection::CPU);
  cost = gpuFaster ? gpu : cpu;
  cost.MaximumGrowth = growth;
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
  report.StepSeconds = request.StepSeconds;
  report.PassSeconds = request.PassSeconds;
  report.CostRule = request.CostRule;
  report.ProbeTexels = request.ProbeTexels;
  report.MaximumGrowth = request.MaximumGrowth;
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
  if (!this->Valid || input != this->Input || input->GetMTime() != this->Time ||
    backend != this->Backend || request.PixelsPerTexel != k.PixelsPerTexel ||
    request.MemoryBudget != k.MemoryBudget || request.TimeBudget != k.TimeBudget ||
    request.Steps != k.Steps)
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
  if (request.TimeBudget > 0.0)
  {
    StepCost cost;
    if (!ChooseBackend(adv, texels, backend, still, cost, chosen, error))
      return false;
    request.StepSeconds = cost.TexelSeconds;
    request.PassSeconds = cost.PassSeconds;
    request.CostRule = cost.Rule;
    request.ProbeTexels = texels;
    request.MaximumGrowth = cost.MaximumGrowth;
  }
  if (!FactorsFromScreen(input, ren, request, factors, report))
  {
    error = "The texture does not fit the memory budget (see the sizer's message).";
    return false;
  }
  this->Valid = true;
  this->Input = input;
  this->Time = input->GetMTime();
  this->Request = request;
  this->Backend = backend;
  this->Chosen = adv->GetBackend();
  std::copy(factors, factors + 3, this->Factors);
  return true;
}

} // namespace curviflow
