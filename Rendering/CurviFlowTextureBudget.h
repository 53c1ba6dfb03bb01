// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowTextureBudget.h
 * @brief vtkCurviFlowPipeline's texture size: from the screen (vtkCurvilinearTextureSizer)
 * within a memory budget and a time budget measured on this machine, or an explicit factor
 * checked against the memory budget; the backend that advects faster here.
 */
#ifndef CurviFlowTextureBudget_h
#define CurviFlowTextureBudget_h

#include "CurviFlowRenderingModule.h" // for export macro

#include <string>
#include <vector>

class vtkDataObject;
class vtkImageData;
class vtkOpenGLTextureAdvection;
class vtkRenderer;
class vtkTextureAdvection;

namespace curviflow
{

/// What the sizing chose and why, for the report.
struct CURVIFLOWRENDERING_EXPORT SizingReport
{
  bool FromScreen = false;
  double Factors[3] = { 1.0, 1.0, 1.0 };
  double PixelsPerCell[3] = { 0.0, 0.0, 0.0 };
  double PixelsPerTexel = 1.0;
  long long Texels = 0;
  double MiB = 0.0, BudgetMiB = 0.0;
  bool LimitedByMemory = false, LimitedByTime = false;
  double StepSeconds = 0.0; ///< measured seconds per texel-step (0: not measured)
  double TimeBudget = 0.0;
  std::string Summary() const;
};

/**
 * Seconds per texel and step of @p adv as configured, on its input of @p texels texels: the
 * difference of a short and a longer run, per step and texel (so that set-up costs cancel);
 * negative (with @p error) when a run fails. NumberOfSteps is restored.
 */
double MeasureStepCost(vtkTextureAdvection* adv, long long texels, std::string& error);

/// The budgets and the cost the sizing works with.
struct SizingRequest
{
  double PixelsPerTexel = 1.0;
  double MemoryBudget = 512.0; ///< MiB
  double TimeBudget = 0.0;     ///< seconds of advection; 0: none
  double StepSeconds = 0.0;    ///< seconds per texel-step (with TimeBudget)
  int Steps = 0;               ///< advection steps the run makes (first picture and frames)
};

/**
 * The cost of a step per texel (MeasureStepCost) of the backend @p adv will run, which
 * @p choice picks: "gpu" or "cpu" that one; "auto" measures both for a still picture
 * (@p still) and keeps the faster (an OpenGL that rasterises on the CPU cores, such as Mesa's
 * llvmpipe, is often slower than the CPU path), and the GPU for frames (they continue on the
 * GPU). @p why says what was chosen and why. Negative (with a message) when a run fails.
 */
double ChooseBackend(vtkOpenGLTextureAdvection* adv, long long texels, const std::string& choice,
  bool still, std::string& why, std::string& error);

/**
 * Per-axis sampling factors into @p factors that resolve @p input as @p ren's camera shows
 * it, within @p request's budgets, with @p report; false (with a message) when even one
 * texel per node exceeds the memory budget.
 */
bool FactorsFromScreen(vtkDataObject* input, vtkRenderer* ren, const SizingRequest& request,
  double factors[3], SizingReport& report);

/**
 * The texture sized from the screen, kept from one update to the next (vtkCurviFlowPipeline,
 * the ParaView representation's every render): Size measures the step cost (ChooseBackend,
 * with a time budget) and sizes (FactorsFromScreen); Keep, for the same input (object and
 * modification time), request and backend, keeps those factors while the view's stay within
 * defaults::ResizeRatio of them on every axis, and adopts the view's beyond it without
 * measuring again.
 */
class CURVIFLOWRENDERING_EXPORT ScreenSizing
{
public:
  /// True (with @p factors and, when they changed, @p report) when the last sizing holds.
  bool Keep(vtkDataObject* input, vtkRenderer* ren, const SizingRequest& request,
    const std::string& backend, double factors[3], SizingReport& report);
  /// Measures (on @p adv's input of @p texels texels, @p backend's choice, @p still) and sizes
  /// anew; false (with @p error) when a run fails or nothing fits the memory budget.
  bool Size(vtkDataObject* input, vtkRenderer* ren, SizingRequest request,
    const std::string& backend, vtkOpenGLTextureAdvection* adv, long long texels, bool still,
    double factors[3], SizingReport& report, std::string& chosen, std::string& error);
  /// Forgets the last sizing.
  void Reset() { this->Valid = false; }

private:
  bool Valid = false;
  vtkDataObject* Input = nullptr;
  unsigned long long Time = 0;
  SizingRequest Request;
  std::string Backend;
  double Factors[3] = { 1.0, 1.0, 1.0 };
};

/// True when @p factor texels per cell fit @p memoryBudget MiB; else false with @p error.
bool FactorFits(vtkDataObject* input, double factor, double memoryBudget, SizingReport& report,
  std::string& error);

} // namespace curviflow

#endif
