// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkTextureAdvection
 * @brief   dense texture advection in C-Space (CPU reference backend)
 *
 * Input 0: the C-Space image of vtkCToCSpaceResample ("CSpaceVelocity" in normalised texture
 * units, optional "ValidMask", field data "PeriodicAxes"; read by
 * curviflow::AdvectionFieldFromImage, whose errors fail the request). Optional input 1: an initial
 * texture (point scalars on the same dimensions). Output: the input geometry with the float32
 * point scalar "AdvectedTexture".
 *
 * NumberOfSteps semi-Lagrangian steps of TimeStep, T_{n+1}(s) = T_n(s - dt u(s)), with Euler,
 * RK2 or RK4 back-traces (TextureAdvectionKernel.h). Modes: PROPERTY advects the values (the
 * paper); COORDINATES advects texture coordinates and looks the initial texture up once at the
 * end (Lagrangian-Eulerian: no accumulated numerical diffusion). Attenuation fades the values
 * each step, ContinuousInjection re-injects the initial dye each step (streaklines with a
 * fading trail that shows the flow direction), NoiseBlend mixes fresh noise in each step.
 * Boundaries: holes (ValidMask 0) hold InflowValue, and the texture is padded by one layer
 * of InflowValue texels, so a back-trace that leaves the domain blends into InflowValue over
 * one texel and takes it beyond (TextureAdvectionKernel.h). Periodic axes wrap. TexturePrecision
 * quantises the texture after every step as a float16 or 8-bit texture would store it (to measure
 * the paper-era stagnation of small steps).
 *
 * Built-in initial textures, reproducible from Seed: white noise, sparse noise (spots of
 * SpotRadius texels covering about SpotDensity of the texels), and dye boxes or spheres given
 * in C-Space coordinates xi (node units, the image coordinates of input 0).
 */
#ifndef vtkTextureAdvection_h
#define vtkTextureAdvection_h

#include "CurviFlowFiltersModule.h" // for export macro
#include "CurviFlowSetRange.h"      // for curviflowSetRangeMacro
#include "vtkImageAlgorithm.h"
#include "vtkTextureSeeding.h" // for the seeding defaults

#include <cstddef> // for std::size_t
#include <cstdint> // for std::int64_t
#include <memory>  // for the kept state
#include <string>  // for the scales' array name
#include <vector>  // for the texture buffers

class vtkDataArray;
class vtkFieldData;
class vtkImageData;
class vtkInformationVector;
class vtkMultiBlockDataSet;
class vtkPolyData;
class vtkStructuredGrid;
namespace curviflow
{
class AdvectionState;
class StructuredCellLocator;
struct AdvectionField;
struct BlockInterface;
struct FringeTexel;
struct HaloBlock;
struct HaloPlan;
struct AdvectionStepOptions;
struct SubStepRule;
struct SubStepStatistics;
struct FlowScales;
struct ImageAdvectionField;
struct NoiseSchedule;
}

class CURVIFLOWFILTERS_EXPORT vtkTextureAdvection : public vtkImageAlgorithm
{
public:
  static vtkTextureAdvection* New();
  vtkTypeMacro(vtkTextureAdvection, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum IntegratorType
  {
    EULER = 0,
    RK2 = 1,
    RK4 = 2
  };
  enum ModeType
  {
    PROPERTY = 0,
    COORDINATES = 1
  };
  enum InitialTextureType
  {
    WHITE_NOISE = 0,
    SPARSE_NOISE = 1,
    DYE_BOX = 2,
    DYE_SPHERE = 3,
    INPUT_TEXTURE = 4,
    DYE_SEEDS = 5
  };
  enum SchemeType
  {
    SEMI_LAGRANGIAN = 0,
    MACCORMACK = 1,
    LEVEL_SET = 2
  };
  enum StepRuleType
  {
    TEXELS_PER_STEP = 0,      ///< TimeStep 0: TexelsPerStep at the robust texel speed
    BODY_LENGTHS_PER_STEP = 1 ///< TimeStep 0: BodyLengthsPerStep at the flow's reference speed
  };
  enum PrecisionType
  {
    FLOAT32 = 0,
    FLOAT16 = 1,
    UINT8 = 2
  };

  /// The optional initial texture (port 1).
  void SetInitialTextureConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(1, output);
  }
  void SetInitialTextureData(vtkDataObject* data) { this->SetInputData(1, data); }

  ///@{
  /// For DYE_SEEDS: the P-Space grid the C-Space image was made from (port 2) and seed
  /// geometry in P-Space (port 3: vtkPolyData points and lines, e.g. a rake). Each seed point
  /// is located in the grid (cell bins + Newton inversion of the trilinear cell map) and a
  /// dye sphere of DyeRadius (xi units) is put at its C-Space position; lines are sampled
  /// densely enough that the spheres overlap. The output's field data carries
  /// "SeedCSpaceCoordinates" (xi of each seed point, -1 -1 -1 when outside the grid),
  /// "SeedsLocated" and "SeedsOutside".
  void SetGridConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }
  void SetGridData(vtkDataObject* data) { this->SetInputData(2, data); }
  void SetSeedConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(3, output); }
  void SetSeedData(vtkDataObject* data) { this->SetInputData(3, data); }
  ///@}

  ///@{
  /// Number of advection steps (default 10) and the time step in the data's time units (the
  /// velocity's). TimeStep 0 (default) chooses it from the field: TexelsPerStep (default 1)
  /// texels per step for the 95th-percentile texel speed over the valid texels that are not
  /// regularised (QualityFlags bit 2), so that neither a singular line's regularised nodes nor
  /// stagnant regions set it. A negative or non-finite TimeStep is an error. The step used is
  /// GetLastTimeStep() and the output's field data "TimeStep"; a step that would move nothing
  /// in the whole run, or (without ContinuousInjection or NoiseBlend to renew the texture)
  /// carry most of it out of the domain, gets a warning.
  curviflowSetRangeMacro(NumberOfSteps, int, 0, 1000000, "");
  vtkGetMacro(NumberOfSteps, int);
  vtkSetMacro(TimeStep, double);
  vtkGetMacro(TimeStep, double);
  curviflowSetRangeMacro(TexelsPerStep, double, 1e-6, 1e6, "");
  vtkGetMacro(TexelsPerStep, double);
  vtkGetMacro(LastTimeStep, double);
  ///@}

  ///@{
  /**
   * Continuing the last run. ContinuedSteps (default 0) are steps beyond NumberOfSteps that a
   * run advects when it can continue the last one: the same inputs (data objects and their
   * modification times), PROPERTY mode on the CPU, and since that run only NumberOfSteps or
   * ContinuedSteps changed, towards NumberOfSteps + ContinuedSteps steps at least as many as
   * it showed. It then starts from the last run's texture (CurviFlowAdvectionState.h) and
   * advects only the steps it lacks; the texture equals, bit for bit, that of a run of as many
   * steps from the start. A run that cannot continue advects NumberOfSteps steps from the
   * initial texture. GetLastNumberOfSteps() is the number of steps the output shows,
   * GetLastContinued() whether the last run continued. vtkOpenGLTextureAdvection's GPU backend
   * never continues here (it animates with AdvanceOnGPU).
   */
  curviflowSetRangeMacro(ContinuedSteps, int, 0, 100000000, "");
  vtkGetMacro(ContinuedSteps, int);
  vtkGetMacro(LastNumberOfSteps, int);
  vtkGetMacro(LastContinued, bool);
  /// Whether a run may continue the last one with these settings: PROPERTY mode and, for
  /// vtkOpenGLTextureAdvection, the CPU backend.
  virtual bool ContinuesOnCPU() const { return this->Mode == PROPERTY; }
  ///@}

  /// Any change but of NumberOfSteps or ContinuedSteps also forgets the texture a later run
  /// could continue from.
  void Modified() override;

  ///@{
  /**
   * The step and the trails in the flow's own terms (FlowScaleKernel.h). With StepRule
   * BODY_LENGTHS_PER_STEP and the P-Space grid on port 2 (SetGridConnection), TimeStep 0
   * chooses the step that carries the dye BodyLengthsPerStep body lengths per step at the
   * flow's reference speed (the volume-weighted median speed of the grid's cells; the body:
   * the no-slip walls vtkCurvilinearWallFilter finds, along the mean flow, or the domain where
   * there are none), whatever the grid's grading; the local sub-stepping keeps the fine cells'
   * traces accurate. Without a grid, or for a flow at rest, the step falls back to
   * TEXELS_PER_STEP with a warning. Default TEXELS_PER_STEP, and BodyLengthsPerStep
   * DefaultBodyLengthsPerStep (DefaultRunSteps steps carry the dye DefaultRunBodies body
   * lengths). The grid's velocity is input array 1 (SetInputArrayToProcess(1, 2, 0, points,
   * name); default the active vectors; index 0 is vtkImageAlgorithm's, which copies its
   * attributes to the output).
   *
   * TrailBodyLengths > 0 (default 0: Attenuation as set) replaces Attenuation by the fading that
   * lets a trail last that many body lengths (it fades to 1/e there) at any time step; it needs
   * the flow's scales as above. The fading used is GetLastAttenuation().
   */
  /// The front ends' defaults in the flow's terms, in one place: StepRule BODY_LENGTHS_PER_STEP,
  /// DefaultRunSteps steps of DefaultBodyLengthsPerStep, TrailBodyLengths DefaultTrailBodies
  /// (FlowScaleKernel.h), TimeStep 0. Connect the grid (SetGridConnection) too.
  void UseFlowTermDefaults();
  curviflowSetRangeMacro(StepRule, int, TEXELS_PER_STEP, BODY_LENGTHS_PER_STEP, "");
  vtkGetMacro(StepRule, int);
  void SetStepRuleToBodyLengths() { this->SetStepRule(BODY_LENGTHS_PER_STEP); }
  curviflowSetRangeMacro(BodyLengthsPerStep, double, 1e-9, 1e3, "");
  vtkGetMacro(BodyLengthsPerStep, double);
  curviflowSetRangeMacro(TrailBodyLengths, double, 0.0, 1e6, "");
  vtkGetMacro(TrailBodyLengths, double);
  /// The flow's scales the last run used (0 when it used none) and the fading it applied.
  vtkGetMacro(LastReferenceSpeed, double);
  vtkGetMacro(LastBodyLength, double);
  vtkGetMacro(LastBodyFromWalls, bool);
  vtkGetMacro(LastAttenuation, double);
  ///@}

  ///@{
  /**
   * Local sub-stepping of the back-traces (TextureAdvectionKernel.h, SubStepRule): each texel
   * traces back over the step in sub-steps of at most SubStepTexels texels of its own travel
   * (default 1), at most MaximumSubSteps of them (default 16; 1 turns sub-stepping off: one
   * integrator step of the whole time step, the paper's rule). So the time step can follow the
   * flow while the fast texels of fine cells (graded walls, singular lines) still trace in short
   * steps. The GPU path (vtkOpenGLTextureAdvection) applies the same rule.
   */
  curviflowSetRangeMacro(MaximumSubSteps, int, 1, 1024, "");
  vtkGetMacro(MaximumSubSteps, int);
  curviflowSetRangeMacro(SubStepTexels, double, 0.05, 1e6, "");
  vtkGetMacro(SubStepTexels, double);
  ///@}

  ///@{
  /**
   * Departure points (TextureAdvectionKernel.h, DeparturePoints): on a steady field every step
   * repeats the same back-traces, so with CacheDepartures (default on) a PROPERTY-mode run on the
   * CPU traces each texel once and every step then looks the traces' end points up: one lookup
   * per texel and step instead of a trace of several sub-steps, the same texture bit for bit.
   * The points cost 24 bytes per texel (48 for MACCORMACK and LEVEL_SET), counted in
   * MaximumMemory: where they do not fit, every step traces. A continued run keeps the last
   * run's points. GetLastDeparturesCached() tells whether the last run used them.
   */
  vtkSetMacro(CacheDepartures, bool);
  vtkGetMacro(CacheDepartures, bool);
  vtkBooleanMacro(CacheDepartures, bool);
  vtkGetMacro(LastDeparturesCached, bool);
  ///@}

  ///@{
  /// The sub-steps of the last run's back-traces (one step's traces over the valid texels of
  /// all blocks, MeasureSubSteps): the mean per texel, the most of a texel, and the share of
  /// texels whose trace reached MaximumSubSteps with a longer last sub-step. Also in the
  /// output's field data "SubSteps" (mean, maximum, capped share).
  vtkGetMacro(LastSubStepMean, double);
  vtkGetMacro(LastSubStepMaximum, int);
  vtkGetMacro(LastCappedFraction, double);
  ///@}

  ///@{
  /// Back-trace integrator (default RK4).
  curviflowSetRangeMacro(Integrator, int, EULER, RK4, "");
  vtkGetMacro(Integrator, int);
  ///@}

  ///@{
  /// PROPERTY-mode transport:
  /// - SEMI_LAGRANGIAN (default): one trilinear lookup per step, which diffuses a little every
  ///   step (noise greys out, dye edges spread);
  /// - MACCORMACK: error-compensated and limited (Selle et al. 2008), second order: smooth
  ///   textures keep their contrast, the maximum principle holds; three lookups per step;
  /// - LEVEL_SET: dye without the blur (LevelSetDyeKernel.h): the dye is carried as a signed
  ///   distance to its boundary, renormalised every ReinitializationInterval steps, and shown
  ///   as a ramp of InterfaceWidth texels, so its edges keep their width for any number of
  ///   steps. Needs FLOAT16 or FLOAT32 storage; Attenuation and NoiseBlend do not apply.
  /// COORDINATES mode ignores the scheme.
  curviflowSetRangeMacro(Scheme, int, SEMI_LAGRANGIAN, LEVEL_SET, "");
  vtkGetMacro(Scheme, int);
  void SetSchemeToSemiLagrangian() { this->SetScheme(SEMI_LAGRANGIAN); }
  void SetSchemeToMacCormack() { this->SetScheme(MACCORMACK); }
  void SetSchemeToLevelSet() { this->SetScheme(LEVEL_SET); }
  ///@}

  ///@{
  /// LEVEL_SET: the narrow band the distance is clamped to (texels, default 4), the width of
  /// the shown edge (texels, default 0.75: the dye ramps from 0 to 1 over phi in [-0.75, 0.75]),
  /// and the steps between renormalisations (default 4).
  curviflowSetRangeMacro(LevelSetBand, double, 1.0, 64.0, "");
  vtkGetMacro(LevelSetBand, double);
  curviflowSetRangeMacro(InterfaceWidth, double, 0.25, 16.0, "");
  vtkGetMacro(InterfaceWidth, double);
  curviflowSetRangeMacro(ReinitializationInterval, int, 1, 1000, "");
  vtkGetMacro(ReinitializationInterval, int);
  ///@}

  ///@{
  /// COORDINATES mode with NoiseResetInterval > 0 (steps, at least 2): Lagrangian noise that
  /// never greys out or freezes (LagrangianNoiseKernel.h): two coordinate sets, reset half an
  /// interval apart with fresh noise, blended with the noise's variance kept; fresh noise enters
  /// where traces leave the domain. Default 0: one coordinate set looks up the initial texture.
  curviflowSetRangeMacro(NoiseResetInterval, int, 0, 1000000, "");
  vtkGetMacro(NoiseResetInterval, int);
  ///@}

  ///@{
  /// PROPERTY (default) or COORDINATES advection.
  curviflowSetRangeMacro(Mode, int, PROPERTY, COORDINATES, "");
  vtkGetMacro(Mode, int);
  ///@}

  ///@{
  /// Initial texture (default WHITE_NOISE; INPUT_TEXTURE uses port 1).
  curviflowSetRangeMacro(InitialTexture, int, WHITE_NOISE, DYE_SEEDS, "");
  vtkGetMacro(InitialTexture, int);
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  curviflowSetRangeMacro(SpotRadius, double, 0.0, 1e6, "");
  vtkGetMacro(SpotRadius, double);
  curviflowSetRangeMacro(SpotDensity, double, 0.0, 1.0, "");
  vtkGetMacro(SpotDensity, double);
  vtkSetVector3Macro(DyeCenter, double);
  vtkGetVector3Macro(DyeCenter, double);
  curviflowSetRangeMacro(DyeRadius, double, 0.0, 1e30, "");
  vtkGetMacro(DyeRadius, double);
  vtkSetVector6Macro(DyeBox, double);
  vtkGetVector6Macro(DyeBox, double);
  ///@}

  ///@{
  /**
   * Where seeds may go: the name of a one-component point array of the C-Space input image
   * (default none: everywhere). The initial and injected texture is zero where the array is
   * not positive; sparse noise spots are placed inside the region at SpotDensity of its
   * texels (dye released along walls, at vortex cores), and texels of at least DenseSeedValue
   * (CurviFlowFieldContract.h) are dyed whole (where a vortex starts). A named array that is
   * missing, or a region without a texel, fails the request with an error.
   */
  vtkSetStringMacro(SeedRegionArrayName);
  vtkGetStringMacro(SeedRegionArrayName);
  ///@}

  ///@{
  /// Per-step fading in [0, 1) (default 0), dye re-injection (default off), noise blending
  /// weight in [0, 1] (default 0), value of inflowing texels (default 0).
  curviflowSetRangeMacro(Attenuation, double, 0.0, 1.0, "");
  vtkGetMacro(Attenuation, double);
  vtkSetMacro(ContinuousInjection, bool);
  vtkGetMacro(ContinuousInjection, bool);
  /// Pulsed injection (with ContinuousInjection): inject only in the first InjectionSteps steps
  /// of every InjectionPeriod steps (default 0: every step), so that the dye leaves in bands
  /// that travel along the flow and an animation shows the flow's direction.
  curviflowSetRangeMacro(InjectionPeriod, int, 0, 1000000, "");
  vtkGetMacro(InjectionPeriod, int);
  curviflowSetRangeMacro(InjectionSteps, int, 0, 1000000, "");
  vtkGetMacro(InjectionSteps, int);
  vtkBooleanMacro(ContinuousInjection, bool);
  curviflowSetRangeMacro(NoiseBlend, double, 0.0, 1.0, "");
  vtkGetMacro(NoiseBlend, double);
  vtkSetMacro(InflowValue, double);
  vtkGetMacro(InflowValue, double);
  ///@}

  ///@{
  /// Size guard: the largest working memory of an advection, in MiB (default 4096); a larger
  /// texture is an error before anything is allocated (and running out of memory is one too).
  curviflowSetRangeMacro(MaximumMemory, double, 0.0, 1e12, "");
  vtkGetMacro(MaximumMemory, double);
  ///@}

  ///@{
  /// Storage precision of the texture between steps (default FLOAT32).
  curviflowSetRangeMacro(TexturePrecision, int, FLOAT32, UINT8, "");
  vtkGetMacro(TexturePrecision, int);
  ///@}

  /// The backend that produced the last output: "CPU" or "GPU" (also in the output's field
  /// data as "AdvectionBackend").
  const char* GetLastBackend() const { return this->LastBackend; }

  ///@{
  /**
   * A vtkMultiBlockDataSet of C-Space images (vtkCToCSpaceResample's output for a multi-block
   * grid, with its "BlockInterfaces" field data) gives a multi-block output with the same
   * structure. With BlocksAsOneField (default on) advection runs over all blocks as one field:
   * each block's texture is padded by ghost texels on its interface faces, refreshed from the
   * neighbours after every pass (BlockHaloKernel.h), so dye and noise cross the interfaces.
   * COORDINATES mode does the same with the texture coordinates (BlockCoordinateKernel.h):
   * a texel whose trace crossed interfaces looks the initial texture (or, with
   * NoiseResetInterval, the Lagrangian noise) up in the block its origin lies in; that runs
   * on the CPU (vtkOpenGLTextureAdvection too). Off, each block is advected alone. All blocks take
   * the same time step (the smallest of their automatic ones). The optional inputs may be
   * multi-blocks too, their leaves in the same order: port 1's initial textures, port 2's grids
   * (DYE_SEEDS: the seeds are located in every block, so a rake that crosses blocks seeds in each).
   */
  vtkSetMacro(BlocksAsOneField, bool);
  vtkGetMacro(BlocksAsOneField, bool);
  vtkBooleanMacro(BlocksAsOneField, bool);
  ///@}
  /// Ghost layers of the last multi-block run (texels deep; 0: none) and its ghost texels.
  vtkGetMacro(LastHaloWidth, int);
  vtkGetMacro(LastHaloTexels, vtkIdType);
  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

protected:
  vtkTextureAdvection();
  ~vtkTextureAdvection() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  /// vtkDataObject: RequestDataObject makes an image or a multi-block.
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// RequestData's work (RequestData turns std::bad_alloc into an error).
  int Advect(vtkInformationVector** inputVector, vtkInformationVector* outputVector);
  /// The output's type follows the input's: vtkImageData, or vtkMultiBlockDataSet.
  int RequestDataObject(vtkInformationVector** inputVector, vtkInformationVector* outputVector);

  /// A multi-block run's blocks: inputs, fields, initial textures, outputs.
  struct BlockRun;
  /// Advect's work for a multi-block input (see BlocksAsOneField).
  int AdvectMultiBlock(vtkInformationVector** inputVector, vtkInformationVector* outputVector);
  /// Every block's field, the common time step and initial texture into @p run; @p output
  /// gets the input's structure. False with an error naming the block.
  bool PrepareBlocks(
    vtkInformationVector** inputVector, vtkMultiBlockDataSet* output, BlockRun& run);
  /// PROPERTY-mode advection of the blocks' @p values (initial in, result out) as one field
  /// across @p interfaces and Chimera @p fringe texels (AdvectProperty over all blocks, with
  /// halo exchange).
  bool AdvectBlocks(const std::vector<curviflow::AdvectionField>& fields,
    const std::vector<curviflow::HaloBlock>& blocks,
    const std::vector<curviflow::BlockInterface>& interfaces,
    const std::vector<curviflow::FringeTexel>& fringe, std::vector<std::vector<float>>& values,
    std::vector<std::vector<float>>& working);
  /// COORDINATES-mode advection of the blocks as one field across @p interfaces: texture
  /// coordinates that cross interfaces (BlockCoordinateKernel.h), then @p values (initial
  /// in) looked up once per texel in the block that holds its origin, or the blocks'
  /// Lagrangian noise with NoiseResetInterval. False on failure (aborted).
  bool AdvectBlockCoordinates(const std::vector<curviflow::AdvectionField>& fields,
    const std::vector<curviflow::HaloBlock>& blocks,
    const std::vector<curviflow::BlockInterface>& interfaces,
    const std::vector<curviflow::FringeTexel>& fringe, std::vector<std::vector<float>>& values);
  /// COORDINATES mode ignores the PROPERTY-mode options: warn when one is set.
  void WarnIgnoredByCoordinates();
  /// LEVEL_SET: the extended textures (and injection) as renormalised distances.
  void BlocksToLevelSet(const curviflow::HaloPlan& plan,
    const std::vector<curviflow::AdvectionField>& fields, std::vector<std::vector<float>>& values,
    std::vector<std::vector<float>>& injection);
  /// This run's steps of all blocks' extended textures, ghosts refreshed after each pass
  /// (vtkOpenGLTextureAdvection: on the GPU).
  virtual bool StepBlocks(const curviflow::HaloPlan& plan,
    const std::vector<curviflow::AdvectionField>& fields, std::vector<std::vector<float>>& values,
    const std::vector<std::vector<float>>& injection);
  /**
   * NumberOfSteps coordinate steps of the blocks' coordinate sets @p sets (one; two for the
   * Lagrangian noise: per set, per block its extended coordinates, BlockCoordinateKernel.h):
   * each set reset to the identity where the noise schedule says, its ghosts refreshed after
   * every step (vtkOpenGLTextureAdvection: on the GPU). False on failure (aborted).
   */
  virtual bool StepBlockCoordinates(const curviflow::HaloPlan& plan,
    const std::vector<curviflow::HaloBlock>& blocks,
    const std::vector<curviflow::AdvectionField>& fields,
    std::vector<std::vector<std::vector<float>>>& sets);
  /// The deepest halo: a back-trace that reaches further into a neighbour meets the padding.
  static constexpr int MaximumHaloWidth = 8;
  /// Noise of block b uses the noise sequence shifted by b times this many steps.
  static constexpr int BlockNoiseSeedStride = 1000003;
  bool BlocksAsOneField = true;
  /// Set while ChooseTimeStep looks at a block whose faces pass the texture on to its
  /// neighbours (no "leaves the domain" warning then).
  bool PassesThroughInterfaces = false;
  int LastHaloWidth = 0;
  vtkIdType LastHaloTexels = 0;

  /// What one block's initial texture may come from: port 1's texture, port 2's grid and
  /// port 3's seeds (each nullptr when not connected).
  struct BlockSources
  {
    vtkImageData* Texture;
    vtkStructuredGrid* Grid;
    vtkPolyData* Seeds;
  };
  /**
   * Fill @p initial (one value per texel of @p input, whose dimensions are @p dims) with the
   * texture InitialTexture selects: @p sources' texture, dye at P-Space seeds (whose results
   * go into @p output's field data), or a built-in one. False with an error on bad input.
   */
  bool PrepareInitialTexture(vtkImageData* input, const BlockSources& sources, const int dims[3],
    std::vector<float>& initial, vtkImageData* output);
  /// Copy component 0 of @p texture's point scalars (@p dims texels, finite) into @p initial;
  /// false with an error when it is missing, of other dimensions, or not finite.
  bool ReadInitialTexture(vtkImageData* texture, const int dims[3], std::vector<float>& initial);
  /**
   * PROPERTY mode: holes set to InflowValue, quantised, then AdvectValues; a continued run
   * starts from block @p block's kept values instead. @p working (optional) gets the values
   * after the last step in the steps' form (a level set's distances). False on failure.
   */
  bool AdvectProperty(const curviflow::AdvectionField& field, const std::vector<float>& initial,
    std::vector<float>& result, std::size_t block = 0, std::vector<float>* working = nullptr);
  /// COORDINATES mode: advect texel coordinates, then look @p initial up once per texel.
  void AdvectCoordinates(const curviflow::AdvectionField& field, const std::vector<float>& initial,
    std::vector<float>& result);
  /// Give @p output the texture @p result ("AdvectedTexture") and the field data of @p input,
  /// plus the seeding results already on @p output and "AdvectionBackend".
  void StoreResult(vtkImageData* input, vtkImageData* output, const std::vector<float>& result);
  /**
   * Advance @p values by this run's PROPERTY-mode steps (RunFirstStep to RunEndStep)
   * (@p injection empty when ContinuousInjection is off) of block @p block (its departure
   * points). This is the CPU reference; vtkOpenGLTextureAdvection overrides it with the GPU
   * path. False on failure.
   */
  virtual bool AdvectValues(const curviflow::AdvectionField& field, std::vector<float>& values,
    const std::vector<float>& injection, std::size_t block);

  /// Noise mixed in at step @p step when NoiseBlend > 0 (reproducible from Seed).
  void StepNoise(int step, float* noise, vtkIdType n) const;

  /// The time step of this run (TimeStep, or the automatic one) into LastTimeStep, with the
  /// warnings and errors documented at TimeStep. False on error.
  bool ChooseTimeStep(vtkImageData* input, const curviflow::ImageAdvectionField& field);
  /// False with an error when a floating-point property (besides TimeStep, which
  /// ChooseTimeStep checks) is not finite (VTK's clamp macros let NaN through), or when
  /// @p texels texels would need more than MaximumMemory.
  bool CheckProperties(vtkIdType texels);

  /// COORDINATES mode with NoiseResetInterval: the blended Lagrangian noise into @p result
  /// (vtkOpenGLTextureAdvection runs it on the GPU). False on failure.
  virtual bool AdvectLagrangianNoise(
    const curviflow::AdvectionField& field, std::vector<float>& result);
  /// The schedule of the Lagrangian noise from NoiseResetInterval and Seed.
  curviflow::NoiseSchedule LagrangianNoiseSchedule() const;

  /**
   * The flow's scales of port 2's grid (@p grid; cached while it is unchanged) into the Last*
   * scale members, for StepRule BODY_LENGTHS_PER_STEP or TrailBodyLengths; false with an error
   * when they cannot be measured (a missing velocity array).
   */
  bool PrepareFlowScales(vtkDataObject* grid);
  /// The time step of the flow's scales (0: none), and the fading for the step LastTimeStep.
  double BodyStep() const;
  /// The scales the last PrepareFlowScales measured (LastReferenceSpeed, LastBodyLength).
  curviflow::FlowScales LastFlowScales() const;
  void ChooseAttenuation();
  vtkDataObject* ScalesGrid = nullptr; ///< (not referenced: compared only)
  vtkMTimeType ScalesTime = 0;
  std::string ScalesArray;
  bool HasScales = false;

  /// The sub-step rule of the back-traces (MaximumSubSteps, SubStepTexels).
  curviflow::SubStepRule SubStepRuleInUse() const;
  /// The sub-step statistics of one step of LastTimeStep over @p fields into the Last*
  /// members and the field data @p fd ("SubSteps"); a continued run keeps the last run's (the
  /// same field and step).
  void MeasureSubSteps(
    const std::vector<const curviflow::AdvectionField*>& fields, vtkFieldData* fd);
  /// The sub-step statistics of one step of LastTimeStep over @p field (on vtkSMPTools' threads).
  curviflow::SubStepStatistics MeasureBlockSubSteps(const curviflow::AdvectionField& field) const;

  /// The options of one step from the properties (the level set's inflow as phi).
  curviflow::AdvectionStepOptions StepOptions() const;
  /// LEVEL_SET is possible with these properties (an error otherwise; warnings for ignored ones).
  bool CheckLevelSet();

  /// One MACCORMACK step of @p values into @p next (predictor, reverse predictor, corrector).
  void MacCormackStep(const curviflow::AdvectionField& field, const std::vector<float>& values,
    std::vector<float>& next, const curviflow::AdvectionStepOptions& options);
  std::vector<float> Predictor, Reverse; ///< MACCORMACK scratch textures

  /**
   * Hand block @p block's departure points to the steps of @p o on @p field (traced now unless
   * the kept state holds them for these options), when CacheDepartures is on, the field is
   * steady and the points of the run's @p runTexels texels fit in MaximumMemory; sets
   * LastDeparturesCached.
   */
  void AttachDepartures(const curviflow::AdvectionField& field, curviflow::AdvectionStepOptions& o,
    std::size_t block, std::int64_t runTexels);
  /// The working memory of the CPU path per texel (without departure points).
  static constexpr double WorkingBytesPerTexel = 48.0;

  /// Quantise values as the TexturePrecision storage would.
  void Quantise(std::vector<float>& values) const;

  const char* LastBackend = "CPU";

  /// The run about to start: the first step and the end from the kept state of @p inputs (the
  /// state cleared when it cannot be continued); RunFirstStep, RunEndStep, LastContinued.
  void PlanRun(vtkInformationVector** inputVector);
  /// Keep @p values (per block, the steps' working form) as the end of this run.
  void KeepState(vtkInformationVector** inputVector, std::vector<std::vector<float>> values);
  /// Block @p b's kept values when this run continues (nullptr otherwise).
  const std::vector<float>* ContinuedValues(std::size_t b) const;
  /// The progress after step @p step of this run, in [0, 1].
  double RunProgress(int step) const
  {
    const int n = this->RunEndStep - this->RunFirstStep;
    return n > 0 ? double(step + 1 - this->RunFirstStep) / n : 1.0;
  }
  std::unique_ptr<curviflow::AdvectionState> State;
  int RunFirstStep = 0; ///< the steps of this run: [RunFirstStep, RunEndStep)
  int RunEndStep = 0;
  int TrackedSteps[2] = { -1, -1 }; ///< NumberOfSteps, ContinuedSteps at the last Modified()
  int ContinuedSteps = 0;
  int LastNumberOfSteps = 0;
  bool LastContinued = false;
  bool CacheDepartures = true;
  bool LastDeparturesCached = false;

  int NumberOfSteps = 10;
  double TimeStep = 0.0;
  int Integrator = RK4;
  int Scheme = SEMI_LAGRANGIAN;
  double TexelsPerStep = 1.0;
  int StepRule = TEXELS_PER_STEP;
  double BodyLengthsPerStep;
  double TrailBodyLengths = 0.0;
  double LastReferenceSpeed = 0.0;
  double LastBodyLength = 0.0;
  bool LastBodyFromWalls = false;
  double LastAttenuation = 0.0;
  int MaximumSubSteps;
  double SubStepTexels;
  double LastSubStepMean = 0.0;
  int LastSubStepMaximum = 0;
  double LastCappedFraction = 0.0;
  int InjectionPeriod = 0;
  int InjectionSteps = 0;
  int NoiseResetInterval = 0;
  double LastTimeStep = 0.0;
  double LevelSetBand = 4.0;
  double InterfaceWidth = 0.75;
  int ReinitializationInterval = 4;
  int Mode = PROPERTY;
  int InitialTexture = WHITE_NOISE;
  int Seed = 0;
  double SpotRadius = vtkTextureSeeding::DefaultSpotRadius;
  char* SeedRegionArrayName = nullptr;
  double SpotDensity = vtkTextureSeeding::DefaultSpotDensity;
  double DyeCenter[3] = { 0, 0, 0 };
  double DyeRadius = vtkTextureSeeding::DefaultDyeRadius;
  double DyeBox[6] = { 0, 1, 0, 1, 0, 1 };
  double Attenuation = 0.0;
  bool ContinuousInjection = false;
  double NoiseBlend = 0.0;
  double InflowValue = 0.0;
  double MaximumMemory = 4096.0;
  int TexturePrecision = FLOAT32;

private:
  vtkTextureAdvection(const vtkTextureAdvection&) = delete;
  void operator=(const vtkTextureAdvection&) = delete;
};

#endif
