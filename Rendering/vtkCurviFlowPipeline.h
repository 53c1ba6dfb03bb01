// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurviFlowPipeline
 * @brief   the whole CurviFlow pipeline behind every front end: grid -> C-Space resample ->
 *          seeding -> texture advection -> slice mapper, with the project's defaults
 *
 * Owns the stages and wires them: vtkCToCSpaceResample (the texture's size given by
 * SamplingFactor, or from the renderer's screen within MemoryBudget and TimeBudget),
 * vtkCurviFlowSeedRegionStage (where noise spots go: along the no-slip walls and at the vortex
 * cores), vtkTextureSeeding (the initial texture, on the advection's initial-texture port),
 * vtkOpenGLTextureAdvection (in the renderer's OpenGL context; the backend measured on this
 * machine when automatic; the step and the trails in the flow's own terms) and
 * vtkCurvilinearSliceMapper with a vtkVolume and its property (colours, the texture's opacity,
 * the shading material). Every default lives here or in CurviFlowPipelineDefaults.h;
 * curviflow-render, the Python example and the ParaView representation map their options or
 * properties onto this object and add nothing of their own to the picture.
 *
 * Use: SetInputData or SetInputConnection (a vtkStructuredGrid or a multi-block of them),
 * SetRenderer, the settings, Update() (false, with an error, when a stage fails), then
 * GetVolume() into the renderer. Advance(steps) moves the flow on between renders (on the GPU
 * where the last update ran there, else by continuing the CPU advection); the mapper only draws the
 * texture it is handed. GetReport() says what was chosen and found. AddContext, AddLegend and
 * FrameCamera are the separate calls that put the body's walls, the outline, the axes, a
 * legend and a camera that sees the body into a renderer.
 *
 * The advanced settings of a stage are set on it directly (GetResample(), GetAdvection(),
 * GetMapper(), GetVolumeProperty()); Update() sets only what this object owns (the list in
 * PrintSelf), so a stage's other settings stay as the caller left them.
 *
 * Time and ranks: the stages are connected through the VTK pipeline from the input connection,
 * so an UPDATE_TIME_STEP request set on the input (vtkStreamingDemandDrivenPipeline's time
 * keys) travels to the reader, and a time series re-executes the resample and the advection
 * for the requested time; the advection's texture is carried from one time to the next by the
 * advection itself (it keeps its own state), not by this object. Under MPI (Controller with
 * more than one rank) Update gathers every rank's piece of the grid (and of the seeds) to
 * rank 0, which makes and draws the one texture; the other ranks' Update, Advance and props
 * do nothing, so the ranks' images composite to rank 0's picture, the one a single process
 * makes (CurviFlowPipelineInput.h). Update is then collective: call it on every rank. A time
 * series is read piece by piece on the ranks and gathered step by step as rank 0's advection
 * asks for it (CurviFlowUnsteadyStage.h): Update, Advance and AdvanceTo are then collective
 * too, and AnimatesOnGPU is false on every rank (the advection follows AdvectionTime).
 */
#ifndef vtkCurviFlowPipeline_h
#define vtkCurviFlowPipeline_h

#include "CurviFlowPipelineDefaults.h" // for the limits
#include "CurviFlowRenderingModule.h"  // for export macro
#include "CurviFlowSetRange.h"         // for the setters that refuse
#include "vtkNew.h"                    // for members
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for members

#include <memory> // for the report
#include <string> // for names
#include <vector> // for the time steps

class vtkActor;
class vtkAlgorithmOutput;
class vtkColorTransferFunction;
class vtkCToCSpaceResample;
class vtkCurviFlowOpacityFocus;
class vtkCurviFlowSeedRegionStage;
class vtkTextureSeeding;
class vtkCurvilinearSliceMapper;
class vtkDataObject;
class vtkMultiProcessController;
class vtkOpenGLTextureAdvection;
class vtkPiecewiseFunction;
class vtkRenderer;
class vtkRenderWindow;
class vtkTrivialProducer;
class vtkVolume;
class vtkVolumeProperty;

namespace curviflow
{
struct CameraOptions;
struct ContextOptions;
struct ContextReport;
struct PipelineReport;
struct SizingRequest;
}

class CURVIFLOWRENDERING_EXPORT vtkCurviFlowPipeline : public vtkObject
{
public:
  static vtkCurviFlowPipeline* New();
  vtkTypeMacro(vtkCurviFlowPipeline, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum BackendType
  {
    CPU = 0,
    GPU = 1,
    AUTOMATIC = 2 ///< the nominally faster here (frames of COORDINATES mode: the GPU)
  };
  enum FocusType
  {
    NO_FOCUS = 0,
    Q_CRITERION = 1,   ///< opacity times the Q-criterion (where positive), over its 95th percentile
    VORTICITY = 2,     ///< opacity times |vorticity|, over its 95th percentile
    ARRAY_FUNCTION = 3 ///< opacity times FocusFunction of the point array FocusArrayName
  };

  ///@{
  /// The grid: a vtkStructuredGrid or a multi-block of them (blocks advected as one field; a
  /// multi-block of one grid is that grid).
  void SetInputConnection(vtkAlgorithmOutput* output);
  void SetInputData(vtkDataObject* data);
  ///@}

  ///@{
  /// P-Space dye seeds (points and lines, vtkPolyData) for the DYE_SEEDS texture.
  void SetSeedConnection(vtkAlgorithmOutput* output);
  void SetSeedData(vtkDataObject* data);
  ///@}

  ///@{
  /// The grid's point vectors (empty, the default: "Velocity" where the grid has it, else its
  /// active vectors).
  vtkSetMacro(VectorsName, std::string);
  const std::string& GetVectorsName() const { return this->VectorsName; }
  ///@}

  ///@{
  /// The MPI ranks (default vtkMultiProcessController::GetGlobalController(); nullptr or one
  /// rank: this process alone).
  void SetController(vtkMultiProcessController* controller);
  vtkMultiProcessController* GetController();
  ///@}
  /// The renderer: its window's context runs the GPU advection, its camera sizes the texture.
  /// Held weakly (the renderer holds the volume; no reference cycle).
  void SetRenderer(vtkRenderer* renderer);
  vtkRenderer* GetRenderer();

  ///@{
  /// The initial texture (vtkTextureAdvection::InitialTextureType; default SPARSE_NOISE),
  /// re-injected every step (or in pulses when animated).
  curviflowSetRangeMacro(InitialTexture, int, 0, 5, "Advected Texture");
  vtkGetMacro(InitialTexture, int);
  ///@}
  ///@{
  /// Noise spots along the no-slip walls and at the vortex cores (default on); off: in the
  /// whole grid. (Dye textures ignore it.)
  vtkSetMacro(SeedRegion, bool);
  vtkGetMacro(SeedRegion, bool);
  vtkBooleanMacro(SeedRegion, bool);
  ///@}
  ///@{
  /// The noise spots' density and the dye's radius (texels) and C-Space box.
  curviflowSetRangeMacro(SpotDensity, double, 0.0, 1.0, "Spot Density");
  vtkGetMacro(SpotDensity, double);
  curviflowSetRangeMacro(DyeRadius, double, 0.0, curviflow::limits::MaximumDyeRadius, "Dye Radius");
  vtkGetMacro(DyeRadius, double);
  vtkSetVector6Macro(DyeBox, double);
  vtkGetVector6Macro(DyeBox, double);
  ///@}

  ///@{
  /// Steps of the first picture (default curviflow::DefaultRunSteps).
  curviflowSetRangeMacro(NumberOfSteps, int, 0, curviflow::limits::MaximumSteps, "Advection Steps");
  vtkGetMacro(NumberOfSteps, int);
  ///@}
  ///@{
  /// The step in body lengths per step at the reference speed (0, the default: the run of
  /// NumberOfSteps carries the dye curviflow::DefaultRunBodies body lengths) and the trails'
  /// length in body lengths (default curviflow::DefaultTrailBodies; 0: no fading; a level set
  /// never fades).
  curviflowSetRangeMacro(BodyLengthsPerStep, double, 0.0,
    curviflow::limits::MaximumBodyLengthsPerStep, "Body Lengths Per Step");
  vtkGetMacro(BodyLengthsPerStep, double);
  curviflowSetRangeMacro(
    TrailBodyLengths, double, 0.0, curviflow::limits::MaximumTrailBodyLengths, "Trail Length");
  vtkGetMacro(TrailBodyLengths, double);
  ///@}
  ///@{
  /// The step in the velocity's time units instead (0, the default: in body lengths).
  curviflowSetRangeMacro(TimeStep, double, 0.0, 1e30, "Time Step (dt)");
  vtkGetMacro(TimeStep, double);
  ///@}
  ///@{
  /// Re-inject the texture every step (or pulse; default on); off: only the first.
  vtkSetMacro(ContinuousInjection, bool);
  vtkGetMacro(ContinuousInjection, bool);
  ///@}
  ///@{
  /// The transport (vtkTextureAdvection::SchemeType; -1, the default: the level set for a dye
  /// box, whose edges stay sharp, MacCormack for spots and seeds, which a level set thins).
  curviflowSetRangeMacro(Scheme, int, -1, 2, "Advection Scheme");
  vtkGetMacro(Scheme, int);
  ///@}
  ///@{
  /// Steps of an injection pulse (0: every step; -1, the default: AnimationPulse when
  /// Animated, else every step).
  curviflowSetRangeMacro(InjectionPulse, int, -1, 1000000, "");
  vtkGetMacro(InjectionPulse, int);
  ///@}
  ///@{
  /// Frames follow the first picture (Advance): the injection pulses, and AUTOMATIC picks
  /// the backend that continues them nominally faster. Default off.
  vtkSetMacro(Animated, bool);
  vtkGetMacro(Animated, bool);
  vtkBooleanMacro(Animated, bool);
  ///@}
  ///@{
  /**
   * Time series: an input whose producer publishes two or more TIME_STEPS (e.g.
   * vtkCurviFlowReader on a .pvd) is advected through physical time (CurviFlowUnsteadyStage.h,
   * vtkUnsteadyTextureAdvection; on the CPU) from the start of the interval (UseSeriesTimeRange,
   * the default: the whole series, else TimeRange) to AdvectionTime (clamped to the interval;
   * default its end), with the velocity relative to a moving grid (vtkGridMotionVelocity). The
   * steady stages see the grid at the interval's start; the step is the flow-term step there;
   * NumberOfSteps does not apply. Advance(steps) moves AdvectionTime on by that many steps.
   * GetTimeSteps() gives the stored times after Update (empty: no series).
   */
  vtkSetMacro(UseSeriesTimeRange, bool);
  vtkGetMacro(UseSeriesTimeRange, bool);
  vtkBooleanMacro(UseSeriesTimeRange, bool);
  vtkSetVector2Macro(TimeRange, double);
  vtkGetVector2Macro(TimeRange, double);
  curviflowSetRangeMacro(AdvectionTime, double, -1e300, 1e300, "Advection Time");
  vtkGetMacro(AdvectionTime, double);
  const std::vector<double>& GetTimeSteps() const;
  ///@}

  ///@{
  /// CPU, GPU (with a CPU fall-back) or AUTOMATIC (default).
  curviflowSetRangeMacro(Backend, int, CPU, AUTOMATIC, "Advection Backend");
  vtkGetMacro(Backend, int);
  ///@}

  ///@{
  /// Texels per cell along every axis (0, the default: from the renderer's screen within the
  /// budgets; without a renderer, 1).
  curviflowSetRangeMacro(SamplingFactor, double, 0.0, curviflow::limits::MaximumSamplingFactor,
    "Texture Sampling Factor");
  vtkGetMacro(SamplingFactor, double);
  curviflowSetRangeMacro(PixelsPerTexel, double, 1e-3, 1e3, "");
  vtkGetMacro(PixelsPerTexel, double);
  /// MiB of all textures.
  curviflowSetRangeMacro(MemoryBudget, double, 1.0, 1e7, "");
  vtkGetMacro(MemoryBudget, double);
  /// Seconds of advection, for NumberOfSteps plus PlannedFrameSteps (0: no time budget).
  curviflowSetRangeMacro(TimeBudget, double, 0.0, 1e7, "");
  vtkGetMacro(TimeBudget, double);
  /// Steps the frames after the first picture will add (for the time budget).
  curviflowSetRangeMacro(PlannedFrameSteps, int, 0, 100000000, "");
  vtkGetMacro(PlannedFrameSteps, int);
  /// Seconds of advection a frame of FrameSteps steps (Advance) may take, nominally, within the
  /// time budget (0, the default: no limit): an interactive window's texture is sized so that
  /// its frames keep their rate. FrameSteps defaults to defaults::StepsPerFrame.
  curviflowSetRangeMacro(FrameTimeBudget, double, 0.0, 1e7, "");
  vtkGetMacro(FrameTimeBudget, double);
  curviflowSetRangeMacro(FrameSteps, int, 1, 100000000, "");
  vtkGetMacro(FrameSteps, int);
  ///@}

  ///@{
  /// The look: colour by a point array's magnitude (empty: by the texture's value), the
  /// slices per diagonal (the mapper's sample distance; 0: the mapper's own), shading and
  /// pre-integration (both off in the mapper's REFERENCE mode), the texture's opacity ramp.
  vtkSetMacro(ColorArrayName, std::string);
  const std::string& GetColorArrayName() const { return this->ColorArrayName; }
  curviflowSetRangeMacro(
    SlicesPerDiagonal, int, 0, curviflow::limits::MaximumSlicesPerDiagonal, "");
  vtkGetMacro(SlicesPerDiagonal, int);
  /// The slice mapper's mode (vtkCurvilinearSliceMapper::ModeType; default its own) and
  /// cells per cluster (CLUSTERED).
  curviflowSetRangeMacro(SliceMode, int, 0, 4, "Slice Mode");
  vtkGetMacro(SliceMode, int);
  curviflowSetVector3RangeMacro(
    ClusterSize, int, 1, curviflow::limits::MaximumClusterSize, "Cluster Size");
  vtkGetVector3Macro(ClusterSize, int);
  /// The distance between slices instead (0, the default: from SlicesPerDiagonal).
  curviflowSetRangeMacro(SampleDistance, double, 0.0, 1e30, "Slice Sample Distance");
  vtkGetMacro(SampleDistance, double);
  vtkSetMacro(Shade, bool);
  vtkGetMacro(Shade, bool);
  vtkSetMacro(PreIntegration, bool);
  vtkGetMacro(PreIntegration, bool);
  curviflowSetRangeMacro(TextureOpacity, double, 0.0, 1.0, "Texture Opacity");
  vtkGetMacro(TextureOpacity, double);
  curviflowSetRangeMacro(OpacityThreshold, double, 0.0, 0.99, "Opacity Threshold");
  vtkGetMacro(OpacityThreshold, double);
  ///@}
  ///@{
  /// Colour and opacity functions to use instead of the pipeline's (nullptr: its own: a
  /// saturated rainbow over ColorArrayName's range or the dye's colours, and the opacity ramp).
  void SetColorFunction(vtkColorTransferFunction* colors);
  void SetOpacityFunction(vtkPiecewiseFunction* opacity);
  /// Colour and opacity as @p property colours the point array @p pointArray (empty: none),
  /// the way ParaView colours a volume (curviflow::ColoringOf): sets ColorArrayName, the
  /// colour and opacity functions, the focus (ARRAY_FUNCTION with the array's opacity function,
  /// or NO_FOCUS) and the opacity unit distance.
  void ColorLike(vtkVolumeProperty* property, const std::string& pointArray);
  /// The opacity unit distance (0, the default: OpacityUnitFraction of the diagonal).
  curviflowSetRangeMacro(OpacityUnitDistance, double, 0.0, 1e30, "Scalar Opacity Unit Distance");
  vtkGetMacro(OpacityUnitDistance, double);
  ///@}
  ///@{
  /// Opacity modulated by a feature of the flow or by a function of an array (FocusType;
  /// vtkCurviFlowOpacityFocus): focus and context.
  curviflowSetRangeMacro(Focus, int, NO_FOCUS, ARRAY_FUNCTION, "");
  vtkGetMacro(Focus, int);
  vtkSetMacro(FocusArrayName, std::string);
  const std::string& GetFocusArrayName() const { return this->FocusArrayName; }
  void SetFocusFunction(vtkPiecewiseFunction* function);
  ///@}

  /**
   * Resample, size, seed and advect as set; the mapper and its property are configured. False,
   * with an error (GetLastError()), when a stage fails or nothing could be drawn. Re-executes
   * only the stages whose inputs or settings changed.
   */
  bool Update();
  /// Why the last Update or Advance failed ("" when it did not).
  const char* GetLastError() { return this->LastError.c_str(); }

  /**
   * The flow @p steps steps further, for the next render: on the GPU where the last update's
   * texture is there (the mapper then draws it from the GPU), or by continuing the CPU
   * advection's run for that many steps, at once (vtkTextureAdvection's ContinuedSteps; where
   * Animates is false, COORDINATES mode, it advects again from the start at the next render).
   * Never collective for a steady input. False (with an error) when it cannot.
   */
  bool Advance(int steps);
  /// A time series: advect on to @p time (continuing forward, from the start for an earlier
  /// time; AdvectionTime). False (with an error) for an input that is no series.
  bool AdvanceTo(double time);
  /// True when Advance continues on the GPU (the last update ran there, as one field).
  bool AnimatesOnGPU();
  /// True when Advance continues the texture at the cost of its new steps only: on the GPU
  /// (AnimatesOnGPU) or on the CPU backend in PROPERTY mode; false for a time series (its
  /// advection follows AdvectionTime).
  bool Animates();
  /// Steps advanced since the last update.
  vtkGetMacro(AdvancedSteps, int);

  /// The volume to add to the renderer (its mapper and property are the pipeline's).
  vtkVolume* GetVolume();

  ///@{
  /// The body: the input's no-slip walls (vtkCurvilinearWallFilter) drawn opaque and lit by
  /// GetWalls() in WallColor (default the "paraview" palette's), when ShowWalls is on (default
  /// off: programs draw the walls with AddContext; ParaView's representation shows them).
  vtkSetMacro(ShowWalls, bool);
  vtkGetMacro(ShowWalls, bool);
  vtkBooleanMacro(ShowWalls, bool);
  curviflowSetVector3RangeMacro(WallColor, double, 0.0, 1.0, "Wall Color");
  vtkGetVector3Macro(WallColor, double);
  vtkActor* GetWalls();
  ///@}
  ///@{
  /// The props (the volume, the walls) into or out of @p renderer, and shown or hidden.
  void AddProps(vtkRenderer* renderer);
  void RemoveProps(vtkRenderer* renderer);
  void SetVisibility(bool visible);
  ///@}

  ///@{
  /// The stages, for their advanced settings (GetSeeding: the initial texture).
  vtkCToCSpaceResample* GetResample();
  vtkCurviFlowSeedRegionStage* GetSeedRegionStage();
  vtkTextureSeeding* GetSeeding();
  vtkOpenGLTextureAdvection* GetAdvection();
  vtkCurvilinearSliceMapper* GetMapper();
  vtkVolumeProperty* GetVolumeProperty();
  ///@}

  /// The ADAPTIVE mode with a frame-time target: renders @p window until the mapper's tau
  /// settles (at most MaximumTrialFrames frames); the frames rendered.
  int SettleFrameTime(vtkRenderWindow* window);
  static constexpr int MaximumTrialFrames = 16;

  ///@{
  /**
   * The context: the input's no-slip walls (lit), its outline and orientation axes in
   * @p renderer, with the palette's background ("paraview", "white", "dark"); then a camera
   * that sees the body across the mean flow (FrameCamera, with the options' angles). False
   * (with an error) when the wall search fails. The C++ overloads take all options.
   */
  bool AddContext(vtkRenderer* renderer);
  bool AddContext(
    vtkRenderer* renderer, const curviflow::ContextOptions& options, curviflow::ContextReport& r);
  /// Returns the walls' projected area in the final view as a share of their largest.
  double FrameCamera(vtkRenderer* renderer);
  double FrameCamera(
    vtkRenderer* renderer, const curviflow::ContextReport& r, const curviflow::CameraOptions& c);
  /// A colour legend of the colour array (nothing when colouring by the texture).
  void AddLegend(vtkRenderer* renderer);
  vtkSetMacro(Palette, std::string);
  const std::string& GetPalette() const { return this->Palette; }
  ///@}

  /// What the last update chose and found, with the last frame's slicing statistics.
  const curviflow::PipelineReport& GetReport();
  /// GetReport() as the report's lines.
  std::string GetReportText();

protected:
  vtkCurviFlowPipeline();
  ~vtkCurviFlowPipeline() override;

  vtkDataObject* UpdateInput();
  /// Update's stages (Update adds the ranks' end of a series' gathers).
  bool UpdateStages();
  bool Resample(vtkDataObject* input);
  void ConfigureAdvection(vtkDataObject* input);
  /// The texture's size from the screen, and the backend (AUTOMATIC: by its probe); with the
  /// factor given (@p fromScreen false) the backend alone.
  bool SizeTexture(vtkDataObject* input, bool fromScreen);
  /// The budgets of a sizing from the screen.
  curviflow::SizingRequest SizingRequest() const;
  /// "cpu", "gpu" or "auto" (Backend).
  const char* BackendChoice() const
  {
    return this->Backend == CPU ? "cpu" : this->Backend == GPU ? "gpu" : "auto";
  }
  bool CheckSeeds();
  /// The advection through a time series and the mapper's texture and grid from it.
  bool UpdateSeries();
  bool ConfigureLook();
  bool ConfigureFocus();
  /// The walls shown when visible, ShowWalls is on and the wall search has its input.
  void UpdateWallsVisibility();
  void FillReport();
  bool Fail(const std::string& error);
  /// VectorsName, or "Velocity" where the first grid has it, else its active vectors' name.
  std::string ResolvedVectors() const;

  std::string VectorsName;
  int InitialTexture;
  bool SeedRegion = true;
  double SpotDensity;
  double DyeRadius;
  double DyeBox[6] = { 0, 0, 0, 0, 0, 0 };
  int NumberOfSteps;
  double BodyLengthsPerStep = 0.0;
  double TrailBodyLengths;
  double TimeStep = 0.0;
  bool ContinuousInjection = true;
  int Scheme = -1;
  int InjectionPulse = -1;
  bool Animated = false;
  int Backend = AUTOMATIC;
  double SamplingFactor = 0.0;
  double PixelsPerTexel;
  double MemoryBudget;
  double TimeBudget;
  int PlannedFrameSteps = 0;
  double FrameTimeBudget = 0.0;
  int FrameSteps;
  std::string ColorArrayName;
  int SlicesPerDiagonal;
  double SampleDistance = 0.0;
  int SliceMode;
  int ClusterSize[3];
  bool Shade = true;
  bool PreIntegration = true;
  double TextureOpacity;
  double OpacityThreshold;
  double OpacityUnitDistance = 0.0;
  int Focus = NO_FOCUS;
  bool ShowWalls = false;
  double WallColor[3];
  bool Visibility = true;
  std::string FocusArrayName;
  vtkSmartPointer<vtkPiecewiseFunction> FocusFunction;
  std::string Palette = "paraview";
  int AdvancedSteps = 0;
  bool UseSeriesTimeRange = true;
  double TimeRange[2] = { 0.0, 0.0 };
  double AdvectionTime = 1e300;
  std::string LastError;

  vtkSmartPointer<vtkAlgorithmOutput> Input;
  vtkNew<vtkTrivialProducer> InputProducer;
  vtkAlgorithmOutput* GridPort = nullptr; ///< what the stages read (CurviFlowPipelineInput.h)
  vtkNew<vtkCToCSpaceResample> CSpace;
  vtkNew<vtkCurviFlowSeedRegionStage> SeedRegionStage;
  vtkNew<vtkTextureSeeding> Seeding;
  vtkNew<vtkOpenGLTextureAdvection> Advection;
  vtkNew<vtkCurvilinearSliceMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;
  vtkSmartPointer<vtkColorTransferFunction> UserColors;
  vtkSmartPointer<vtkPiecewiseFunction> UserOpacity;
  vtkNew<vtkCurviFlowOpacityFocus> FocusStage;
  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;

private:
  vtkCurviFlowPipeline(const vtkCurviFlowPipeline&) = delete;
  void operator=(const vtkCurviFlowPipeline&) = delete;
};

#endif
