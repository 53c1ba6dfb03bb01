// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowTextureBudget.h"

#include "CurviFlowFieldContract.h"
#include "CurviFlowPipelineDefaults.h"
#include "vtkCallbackCommand.h"
#include "vtkCurvilinearTextureSizer.h"
#include "vtkDataObject.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLTextureAdvection.h"
#include "vtkTextureAdvection.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace curviflow
{
namespace
{
/// Steps of the short probe run; the long one makes LongProbeFactor times as many.
constexpr int ProbeSteps = 2;
constexpr int LongProbeFactor = 5;
/// The long run repeats with LongProbeFactor times more steps until it takes this much longer
/// than the short one, or makes MaximumProbeSteps.
constexpr double MinimumProbeSeconds = 0.1;
constexpr int MaximumProbeSteps = 1250;
/// The share of the time budget the sizing plans for: a larger texture costs more per texel
/// than the small one measured (its textures leave the caches).
constexpr double TimeBudgetShare = 0.6;

/// Seconds of one Update of @p adv at @p steps steps (its warnings, e.g. that so few steps
/// hardly move the texture, are not the user's concern); negative when it fails.
double TimeRun(vtkTextureAdvection* adv, int steps)
{
  vtkNew<vtkCallbackCommand> quiet; // (an observer stops vtkWarningMacro's display)
  const unsigned long tag = adv->AddObserver(vtkCommand::WarningEvent, quiet);
  adv->SetNumberOfSteps(steps);
  vtkNew<vtkTimerLog> clock;
  clock->StartTimer();
  const bool ok = adv->GetExecutive()->Update() != 0;
  clock->StopTimer();
  adv->RemoveObserver(tag);
  return ok ? clock->GetElapsedTime() : -1.0;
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
  if (this->LimitedByTime)
    s << ", scaled down to the time budget (" << this->TimeBudget << " s at a measured "
      << this->StepSeconds * 1e9 << " ns per texel-step)";
  return s.str();
}

double MeasureStepCost(vtkTextureAdvection* adv, long long texels, std::string& error)
{
  const int steps = adv->GetNumberOfSteps();
  const double shortRun = TimeRun(adv, ProbeSteps);
  // The long run grows until it takes measurably longer than the short one (small textures
  // step in microseconds).
  int longSteps = LongProbeFactor * ProbeSteps;
  double longRun = shortRun < 0.0 ? -1.0 : TimeRun(adv, longSteps);
  while (
    longRun >= 0.0 && longRun - shortRun < MinimumProbeSeconds && longSteps < MaximumProbeSteps)
  {
    longSteps *= LongProbeFactor;
    longRun = TimeRun(adv, longSteps);
  }
  adv->SetNumberOfSteps(steps);
  if (longRun < 0.0)
  {
    error = "the texture advection failed (measuring the cost of a step)";
    return -1.0;
  }
  const double perStep = (longRun - shortRun) / (longSteps - ProbeSteps);
  // A run shorter than the clock resolves still costs something: at least 1 ns per texel-step.
  constexpr double FloorSeconds = 1e-9;
  return std::max(perStep / std::max(texels, 1LL), FloorSeconds);
}

double ChooseBackend(vtkOpenGLTextureAdvection* adv, long long texels, const std::string& choice,
  bool still, std::string& why, std::string& error)
{
  if (choice != "auto" || !still)
  {
    adv->SetBackend(
      choice == "cpu" ? vtkOpenGLTextureAdvection::CPU : vtkOpenGLTextureAdvection::GPU);
    why = choice == "auto" ? " (auto: frames continue on the GPU)" : "";
    return MeasureStepCost(adv, texels, error);
  }
  adv->SetBackend(vtkOpenGLTextureAdvection::GPU);
  const double gpu = MeasureStepCost(adv, texels, error);
  const bool ranOnGPU = std::string(adv->GetLastBackend()) == "GPU";
  adv->SetBackend(vtkOpenGLTextureAdvection::CPU);
  const double cpu = MeasureStepCost(adv, texels, error);
  if (gpu < 0.0 || cpu < 0.0)
  {
    return -1.0;
  }
  std::ostringstream s;
  s << " (auto: measured " << cpu * 1e9 << " ns per texel-step on the CPU, ";
  if (!ranOnGPU)
  {
    s << "no usable GPU)";
  }
  else
  {
    s << gpu * 1e9 << " on the GPU)";
  }
  why = s.str();
  if (ranOnGPU && gpu < cpu)
  {
    adv->SetBackend(vtkOpenGLTextureAdvection::GPU);
    return gpu;
  }
  return cpu;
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
  long long timeTexels = 0;
  if (request.TimeBudget > 0.0 && request.StepSeconds > 0.0 && request.Steps > 0)
  {
    timeTexels = static_cast<long long>(TimeBudgetShare * request.TimeBudget /
      (request.StepSeconds * static_cast<double>(request.Steps)));
  }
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
    request.StepSeconds = ChooseBackend(adv, texels, backend, still, chosen, error);
    if (request.StepSeconds < 0.0)
      return false;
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
  std::copy(factors, factors + 3, this->Factors);
  return true;
}

} // namespace curviflow
