// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowTextureBudget.h
 * @brief vtkCurviFlowPipeline's texture size: from the screen (vtkCurvilinearTextureSizer)
 * within a memory budget and a time budget, or an explicit factor checked against the memory
 * budget; and the backend. The time budget is turned into texels by a nominal cost of a step
 * (NominalStepCost, RunSeconds), never by a timing, so that the same command on the same
 * machine gives the same texture and the same picture whatever the load.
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

/**
 * The nominal cost of an advection run (RunSeconds): per texel and step TexelSeconds (the
 * back-traces, growing with a finer texture's sub-steps) and LookupSeconds (the departure
 * points' lookups, not growing), per texel once SetupSeconds (tracing the departure points and
 * the sub-step statistics, growing), and per step PassSeconds.
 */
struct CURVIFLOWRENDERING_EXPORT StepCost
{
  double TexelSeconds = 0.0;  ///< per texel and step, growing with the factor
  double LookupSeconds = 0.0; ///< per texel and step
  double SetupSeconds = 0.0;  ///< per texel and run, growing with the factor
  double PassSeconds = 0.0;   ///< per step, whatever the texels (a GPU pass's fixed cost)
  std::string Rule;           ///< the rule's terms, for the report
  double MaximumGrowth = 1.0; ///< the most the growing terms grow by on a finer texture
  long long ProbeTexels = 0;  ///< the texels the costs hold for (finer ones cost more)

  /// The growth of the growing terms at @p texels: their sub-steps count a texel's travel in
  /// texels, so they grow with the factor over the probe's, (texels / ProbeTexels)^(1/3), up
  /// to MaximumGrowth (the sub-step cap); 1 up to the probe's texels.
  double Growth(double texels) const;
  /// The nominal seconds of a run of @p steps steps on @p texels texels (without the run's
  /// setup: of @p steps steps continuing a run).
  double RunSeconds(double texels, int steps, bool setup = true) const;
  /// The nominal seconds per texel-step over a run of @p steps steps on the probe's texels
  /// (for the report).
  double PerTexelStep(int steps) const;
};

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
  bool Costed = false; ///< whether a time budget sized it (with Cost)
  StepCost Cost;       ///< the nominal cost the time budget worked with
  int Steps = 0;       ///< the steps it was planned for
  double TimeBudget = 0.0;
  std::string Summary() const;
};

/// Where an advection runs, for its nominal cost.
enum class CostBackend
{
  CPU,         ///< the CPU path (vtkSMPTools' threads)
  SoftwareGPU, ///< OpenGL rasterised on the CPU's cores (Mesa's llvmpipe and the like)
  HardwareGPU  ///< OpenGL on a graphics processor
};

/**
 * The nominal cost of a run on @p backend with @p threads threads (the CPU's SMP threads, a
 * software rasteriser's; a hardware GPU's are ignored) at @p subSteps sub-steps per texel (the
 * mean; at least 1) and @p tracesPerStep back-traces per texel and step (the scheme's): a cost
 * per sub-step and thread per backend, calibrated on a reference machine
 * (docs/curviflow-render.md), so the same run always gets the same cost. With @p departures
 * (the CPU path's departure points, vtkTextureAdvection::CacheDepartures) the CPU traces once
 * per run and looks the points up every step.
 */
CURVIFLOWRENDERING_EXPORT StepCost NominalStepCost(
  CostBackend backend, int threads, double subSteps, int tracesPerStep, bool departures = false);

/// The threads NominalStepCost gives @p backend here: vtkSMPTools' for the CPU path, a software
/// rasteriser's (Mesa's LP_NUM_THREADS, else the CPU's cores), 1 for a hardware GPU.
CURVIFLOWRENDERING_EXPORT int CostThreads(CostBackend backend);

/// Back-traces per texel and step of @p adv's scheme (MacCormack traces forward and back).
CURVIFLOWRENDERING_EXPORT int BackTracesPerStep(vtkTextureAdvection* adv);
/// Whether @p adv's CPU path looks departure points up (CacheDepartures in PROPERTY mode).
CURVIFLOWRENDERING_EXPORT bool LooksUpDepartures(vtkTextureAdvection* adv);

/// The budgets and the cost the sizing works with.
struct SizingRequest
{
  double PixelsPerTexel = 1.0;
  double MemoryBudget = 512.0; ///< MiB
  double TimeBudget = 0.0;     ///< seconds of advection; 0: none
  bool Costed = false;         ///< whether Cost holds (with TimeBudget)
  StepCost Cost;               ///< the nominal cost of the run's advection
  int Steps = 0;               ///< advection steps the run makes (first picture and frames)
  double FrameSeconds = 0.0;   ///< seconds of advection a frame may take; 0: no limit
  int FrameSteps = 0;          ///< the steps of a frame (with FrameSeconds)
};

/**
 * The nominal cost of a step (NominalStepCost) of the backend @p adv will run, which
 * @p choice picks: "gpu" or "cpu" that one; "auto" the nominally faster of the two on @p adv's
 * input of @p texels texels (an OpenGL that rasterises on the CPU's cores, such as Mesa's
 * llvmpipe, may be slower than the CPU path), for a still picture (@p still) and for frames in
 * PROPERTY mode (both backends continue them), the GPU for frames in COORDINATES mode (the CPU
 * would advect again from the start). A one-step probe run of @p adv gives the sub-steps per texel
 * and whether the GPU is usable and in hardware. @p why says what was chosen and why. False (with a
 * message) when the probe fails.
 */
bool ChooseBackend(vtkOpenGLTextureAdvection* adv, long long texels, const std::string& choice,
  bool still, StepCost& cost, std::string& why, std::string& error);

/**
 * Per-axis sampling factors into @p factors that resolve @p input as @p ren's camera shows
 * it, within @p request's budgets, with @p report; false (with a message) when even one
 * texel per node exceeds the memory budget.
 */
bool FactorsFromScreen(vtkDataObject* input, vtkRenderer* ren, const SizingRequest& request,
  double factors[3], SizingReport& report);

/**
 * The texture sized from the screen, kept from one update to the next (vtkCurviFlowPipeline,
 * the ParaView representation's every render): Size takes the step cost (ChooseBackend,
 * with a time budget) and sizes (FactorsFromScreen); Keep, for the same input (object and
 * modification time), request and backend, keeps those factors while the view's stay within
 * defaults::ResizeRatio of them on every axis, and adopts the view's beyond it without
 * another probe.
 */
class CURVIFLOWRENDERING_EXPORT ScreenSizing
{
public:
  /// True (with @p factors and, when they changed, @p report) when the last sizing holds.
  bool Keep(vtkDataObject* input, vtkRenderer* ren, const SizingRequest& request,
    const std::string& backend, double factors[3], SizingReport& report);
  /// Chooses the backend and its cost (@p adv, @p backend's choice, @p still) and sizes
  /// anew; false (with @p error) when the probe fails or nothing fits the memory budget.
  bool Size(vtkDataObject* input, vtkRenderer* ren, SizingRequest request,
    const std::string& backend, vtkOpenGLTextureAdvection* adv, long long texels, bool still,
    double factors[3], SizingReport& report, std::string& chosen, std::string& error);
  /**
   * A texture of a given factor: chooses the backend alone (ChooseBackend's probe on @p adv),
   * kept while @p input (object and modification time), @p backend's choice and @p still stay
   * the same. False (with @p error) when the probe fails.
   */
  bool Choose(vtkDataObject* input, const std::string& backend, vtkOpenGLTextureAdvection* adv,
    long long texels, bool still, std::string& chosen, std::string& error);
  /// Forgets the last sizing.
  void Reset() { this->Valid = false; }
  /// The backend (vtkOpenGLTextureAdvection::BackendType) the last Size chose; -1 when none
  /// holds. An automatic choice keeps it for the updates that keep the sizing.
  int GetChosenBackend() const { return this->Valid ? this->Chosen : -1; }

private:
  /// Keep the choice of @p adv's backend for @p input, @p backend and @p still.
  void Remember(vtkDataObject* input, const std::string& backend, vtkOpenGLTextureAdvection* adv,
    bool still, bool factorGiven);
  bool Valid = false;
  vtkDataObject* Input = nullptr;
  unsigned long long Time = 0;
  SizingRequest Request;
  std::string Backend;
  double Factors[3] = { 1.0, 1.0, 1.0 };
  int Chosen = -1;
  bool Still = true;
  bool FactorGiven = false; ///< the last was Choose's (no factors)
};

/// True when @p factor texels per cell fit @p memoryBudget MiB; else false with @p error.
bool FactorFits(vtkDataObject* input, double factor, double memoryBudget, SizingReport& report,
  std::string& error);

} // namespace curviflow

#endif
