// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkUnsteadyTextureAdvection
 * @brief   dense texture advection in C-Space through the physical time of a time series
 *
 * Input 0: the C-Space images of a time series (vtkCToCSpaceResample's output, one grid or a
 * multi-block of one, with
 * the upstream's vtkStreamingDemandDrivenPipeline::TIME_STEPS()). Input 1: the initial texture
 * (active point scalars on the same dimensions, e.g. vtkTextureSeeding's output at the start
 * time), given as data. Output: input 0's geometry at the time reached, with the float32 point
 * scalars "AdvectedTexture" (names::Texture), field data "TimeStep" (the step used),
 * "AdvectedTime" (start and end), "StoredStepsRead" and "AdvectionBackend" ("CPU"), and
 * DATA_TIME_STEP() the time reached.
 *
 * The advection integrates from StartTime to EndTime (UseSeriesTimeRange, the default: the whole
 * series) through the stored steps t_0 < t_1 < ...: for a step that ends at time t in
 * [t_k, t_k+1], every stage of every back-trace samples the velocity interpolated linearly in
 * time between the two bracketing stored steps (TextureAdvectionKernel.h, AdvectionField), with
 * the local sub-stepping of the steady advection. Each stored interval is split into equal steps
 * no longer than TimeStep (0, the default: TexelsPerStep texels at the robust texel speed of the
 * first stored step, RobustTexelSpeed), so the stored times are step ends. The first stored step
 * needed comes through the request's UPDATE_TIME_STEP, the next ones by executing the upstream
 * for each stored time in turn (its output's UPDATE_TIME_STEP) during RequestData, so that a step
 * that fails upstream fails this request (VTK's CONTINUE_EXECUTING loop would repeat it forever):
 * at most two C-Space velocity fields are held here, whatever the series' length.
 *
 * Continuation: a request whose EndTime lies at or after the time reached, with the same
 * settings, the same initial texture and the same stored times, continues from there (frames of
 * an animation cost only their own steps). Any other request (an earlier EndTime, a change of a
 * setting, RestartAdvection()) restarts from StartTime: the documented policy for a jump back.
 *
 * Modes: PROPERTY advects the values (semi-Lagrangian or MacCormack; with Attenuation,
 * ContinuousInjection of the initial texture = streaklines, and pulsed injection
 * (InjectionPeriod, InjectionSteps) = timelines); COORDINATES advects the texel-space texture
 * coordinates and looks the initial texture up once at the time reached (Lagrangian-Eulerian:
 * a space-time coherent noise with no accumulated diffusion); the coordinates are also output
 * as "TextureCoordinates" (texel space, -1 where the trace left the domain).
 *
 * Bad input fails the request with an error: no initial texture or one of other dimensions, a
 * stored step whose dimensions or periodicity differ from the first's, times that do not
 * increase, a stored step that the upstream did not deliver at its time, a multi-block C-Space
 * input of several blocks, a time range outside the series, too many steps
 * (curviflow::limits::MaximumSteps).
 */
#ifndef vtkUnsteadyTextureAdvection_h
#define vtkUnsteadyTextureAdvection_h

#include "CurviFlowFiltersModule.h" // for export macro
#include "CurviFlowSetRange.h"      // for the setters that refuse
#include "vtkImageAlgorithm.h"

#include <memory> // for the run state
#include <vector> // for the stored times

namespace curviflow
{
struct AdvectionField;
struct AdvectionStepOptions;
}

class CURVIFLOWFILTERS_EXPORT vtkUnsteadyTextureAdvection : public vtkImageAlgorithm
{
public:
  static vtkUnsteadyTextureAdvection* New();
  vtkTypeMacro(vtkUnsteadyTextureAdvection, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ModeType
  {
    PROPERTY = 0,
    COORDINATES = 1
  };
  enum SchemeType
  {
    SEMI_LAGRANGIAN = 0,
    MACCORMACK = 1
  };

  /// The initial texture (port 1), as data: it is read at the start of a run only.
  void SetInitialTextureData(vtkDataObject* data) { this->SetInputData(1, data); }

  ///@{
  /// The interval advected. UseSeriesTimeRange (default on): from the first to the last stored
  /// time of the input, else [StartTime, EndTime] (inside the series' range).
  vtkSetMacro(UseSeriesTimeRange, bool);
  vtkGetMacro(UseSeriesTimeRange, bool);
  vtkBooleanMacro(UseSeriesTimeRange, bool);
  curviflowSetRangeMacro(StartTime, double, -1e300, 1e300, "Start Time");
  vtkGetMacro(StartTime, double);
  curviflowSetRangeMacro(EndTime, double, -1e300, 1e300, "End Time");
  vtkGetMacro(EndTime, double);
  ///@}

  ///@{
  /// The longest step (the data's time units; 0, the default: TexelsPerStep texels at the robust
  /// texel speed of the first stored step) and that travel (default 1).
  curviflowSetRangeMacro(TimeStep, double, 0.0, 1e300, "Time Step");
  vtkGetMacro(TimeStep, double);
  curviflowSetRangeMacro(TexelsPerStep, double, 1e-6, 1e6, "Texels Per Step");
  vtkGetMacro(TexelsPerStep, double);
  ///@}

  ///@{
  /// What is advected and how (see the class comment). Integrator: 0 Euler, 1 RK2, 2 RK4
  /// (default).
  curviflowSetRangeMacro(Mode, int, PROPERTY, COORDINATES, "Mode");
  vtkGetMacro(Mode, int);
  curviflowSetRangeMacro(Scheme, int, SEMI_LAGRANGIAN, MACCORMACK, "Advection Scheme");
  vtkGetMacro(Scheme, int);
  curviflowSetRangeMacro(Integrator, int, 0, 2, "Integrator");
  vtkGetMacro(Integrator, int);
  ///@}

  ///@{
  /// The look of the trails (PROPERTY mode): per-step fading, the initial texture injected
  /// every step (streaklines), only in the first InjectionSteps of every InjectionPeriod steps
  /// (timelines; InjectionPeriod 0: every step), the value taken where a trace leaves.
  curviflowSetRangeMacro(Attenuation, double, 0.0, 1.0, "Fading");
  vtkGetMacro(Attenuation, double);
  vtkSetMacro(ContinuousInjection, bool);
  vtkGetMacro(ContinuousInjection, bool);
  vtkBooleanMacro(ContinuousInjection, bool);
  curviflowSetRangeMacro(InjectionPeriod, int, 0, 1000000, "Injection Period");
  vtkGetMacro(InjectionPeriod, int);
  curviflowSetRangeMacro(InjectionSteps, int, 0, 1000000, "Injection Steps");
  vtkGetMacro(InjectionSteps, int);
  curviflowSetRangeMacro(InflowValue, double, -1e30, 1e30, "Inflow Value");
  vtkGetMacro(InflowValue, double);
  ///@}

  ///@{
  /// Local sub-stepping of the back-traces (TextureAdvectionKernel.h, SubStepRule).
  curviflowSetRangeMacro(MaximumSubSteps, int, 1, 1024, "Maximum Sub-Steps");
  vtkGetMacro(MaximumSubSteps, int);
  curviflowSetRangeMacro(SubStepTexels, double, 0.05, 1e6, "Sub-Step Texels");
  vtkGetMacro(SubStepTexels, double);
  ///@}

  /// Forget the advected state: the next update starts from StartTime.
  void RestartAdvection();

  ///@{
  /// What the last update did: the step used, the steps it took (this update only), the steps
  /// since StartTime, the time reached, the stored steps it read, and whether it continued.
  vtkGetMacro(LastTimeStep, double);
  vtkGetMacro(LastStepsTaken, int);
  vtkGetMacro(LastTotalSteps, int);
  vtkGetMacro(LastTime, double);
  vtkGetMacro(LastStoredStepsRead, int);
  vtkGetMacro(LastContinued, bool);
  /// The most C-Space velocity fields held at once in the last update (at most 2).
  vtkGetMacro(LastResidentFields, int);
  ///@}

  /// The stored times of the input (after UpdateInformation).
  const std::vector<double>& GetInputTimeSteps() const { return this->InputTimes; }

protected:
  vtkUnsteadyTextureAdvection();
  ~vtkUnsteadyTextureAdvection() override;

  /// One stored interval of a PROPERTY-mode run, for StepValues.
  struct Interval
  {
    const curviflow::AdvectionField* Field = nullptr;   ///< the bracket (Valid: in both steps)
    const curviflow::AdvectionField* Earlier = nullptr; ///< the earlier stored step (own mask)
    const curviflow::AdvectionField* Later = nullptr;   ///< the later stored step (own mask)
    int EarlierIndex = -1;                              ///< the stored steps' indices
    int LaterIndex = -1;
    const float* Initial = nullptr; ///< the run's initial texture (the injected dye)
  };
  /**
   * Advance @p values by the one step @p o (its TimeStep, EndTime, FirstStep and Injection set)
   * in @p interval: here the CPU kernels (AdvectScalarStep, MacCormackStep). A subclass may
   * advance values it keeps elsewhere (the GPU) and bring them back in SyncValues. False (with
   * an error) on failure.
   */
  virtual bool StepValues(
    const Interval& interval, const curviflow::AdvectionStepOptions& o, std::vector<float>& values);
  /// Bring the values StepValues advanced into @p values before the output is made (here they
  /// are there). False (with an error) on failure.
  virtual bool SyncValues(std::vector<float>& values);
  /// A run starts from StartTime: what a subclass kept of the last run is stale.
  virtual void StartRun() {}
  /// The output's "AdvectionBackend" ("CPU" here).
  virtual const char* BackendName() const { return "CPU"; }

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkUnsteadyTextureAdvection(const vtkUnsteadyTextureAdvection&) = delete;
  void operator=(const vtkUnsteadyTextureAdvection&) = delete;

  struct Run;
  /// The first iteration of an update: continue the state or start a run (false on error).
  bool BeginUpdate(vtkInformationVector** inputs);
  /// Store the step @p data delivered for the time @p requested (false on error).
  bool TakeStoredStep(vtkDataObject* data, double requested);
  /// Execute the upstream for stored step @p index and store it (false on error).
  bool ReadStoredStep(int index);
  /// Advance the state through the stored fields held, as far as the target; Next the step to
  /// read when they do not reach it. False when aborted.
  bool AdvanceHeld();
  /// The output at the time reached.
  void FillOutput(vtkImageData* output);

  bool UseSeriesTimeRange = true;
  double StartTime = 0.0;
  double EndTime = 0.0;
  double TimeStep = 0.0;
  double TexelsPerStep = 1.0;
  int Mode = PROPERTY;
  int Scheme = SEMI_LAGRANGIAN;
  int Integrator = 2;
  double Attenuation = 0.0;
  bool ContinuousInjection = false;
  int InjectionPeriod = 0;
  int InjectionSteps = 0;
  double InflowValue = 0.0;
  int MaximumSubSteps;
  double SubStepTexels;

  double LastTimeStep = 0.0;
  int LastStepsTaken = 0;
  int LastTotalSteps = 0;
  double LastTime = 0.0;
  int LastStoredStepsRead = 0;
  bool LastContinued = false;
  int LastResidentFields = 0;

  std::vector<double> InputTimes;
  std::unique_ptr<Run> State;
};

#endif
