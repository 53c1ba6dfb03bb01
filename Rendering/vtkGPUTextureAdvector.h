// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGPUTextureAdvector
 * @brief   texture advection on the GPU, keeping its textures on the GPU
 *
 * The OpenGL path of CurviFlow's texture advection (the CPU reference is
 * TextureAdvectionKernel.h, which this class matches to float precision). The C-Space
 * velocity and validity live in one RGBA32F 3D texture; the advected values ping-pong between
 * two 3D textures: each step renders every slice of the destination texture through a
 * framebuffer object with a fragment shader that traces back (Euler, RK2 or RK4), wraps
 * periodic axes, takes the inflow value outside the domain or on holes, and applies fading,
 * dye injection and noise blending exactly as the CPU kernel does.
 *
 * Lookups are either exact fp32 trilinear interpolations written in the shader (default) or
 * the texture unit's hardware-filtered lookups (HardwareInterpolation), whose filter weights
 * are quantised (commonly to 8 bits): the difference is measurable, see the tests.
 *
 * The textures stay on the GPU between calls: a renderer can Advance() a few steps per frame
 * and draw GetCurrentTexture() without reading back. GL resources are released by
 * ReleaseGraphicsResources() and the destructor.
 */
#ifndef vtkGPUTextureAdvector_h
#define vtkGPUTextureAdvector_h

#include "CurviFlowRenderingModule.h" // for export macro
#include "CurviFlowSetRange.h"        // for curviflowSetRangeMacro
#include "vtkObject.h"
#include "vtkSmartPointer.h"     // for members
#include "vtkTextureAdvection.h" // for PrecisionType

#include <array>  // for the blocks' periodic axes
#include <memory> // for the quad helper and the atlas
#include <string> // for the error message
#include <vector> // for the blocks

namespace curviflow
{
struct AdvectionField;
struct AdvectionStepOptions;
struct BlockAtlas;
class GPUVelocitySlots;
struct HaloBlock;
struct HaloPlan;
struct NoiseSchedule;
}
class vtkCurviFlowGPUContext;
class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

class CURVIFLOWRENDERING_EXPORT vtkGPUTextureAdvector : public vtkObject
{
public:
  static vtkGPUTextureAdvector* New();
  vtkTypeMacro(vtkGPUTextureAdvector, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The context to work in: a user's render window (as vtkImageDataLIC2D::SetContext), or
  /// nullptr (default) for an offscreen window of its own.
  void SetRenderWindow(vtkRenderWindow* window);
  vtkRenderWindow* GetRenderWindow();
  ///@}

  ///@{
  /// Hardware-filtered lookups instead of exact fp32 trilinear interpolation (default off).
  vtkSetMacro(HardwareInterpolation, bool);
  vtkGetMacro(HardwareInterpolation, bool);
  vtkBooleanMacro(HardwareInterpolation, bool);
  ///@}

  ///@{
  /// Storage of the advected texture, a vtkTextureAdvection::PrecisionType: FLOAT32 (default),
  /// FLOAT16 or UINT8 (unorm).
  curviflowSetRangeMacro(
    TexturePrecision, int, vtkTextureAdvection::FLOAT32, vtkTextureAdvection::UINT8, "");
  vtkGetMacro(TexturePrecision, int);
  ///@}

  /// Make the context current and check it. False, with GetLastError(), when unusable.
  bool Initialize();

  /// Upload the velocity field (and validity). False on failure (see GetLastError()).
  bool SetField(const curviflow::AdvectionField& field);

  /**
   * Upload the velocity fields of several blocks advected as one field (BlockHaloKernel.h):
   * @p fields are the blocks' extended fields (curviflow::ExtendFields with @p plan). The
   * blocks (at most 64) share one texture, an atlas (BlockAtlasKernel.h, GetAtlas()), in
   * which SetValues,
   * SetInjection, Advance's noise and Download address the texels; after every pass the ghost
   * texels are refreshed from their neighbours on the GPU (the exchange pass). Lookups are
   * always exact fp32 (HardwareInterpolation would filter across blocks). False on failure.
   */
  bool SetBlocks(
    const curviflow::HaloPlan& plan, const std::vector<curviflow::AdvectionField>& fields);
  /// The blocks' atlas after SetBlocks (nullptr after SetField).
  const curviflow::BlockAtlas* GetAtlas() const { return this->Atlas.get(); }

  ///@{
  /**
   * Unsteady flow, the twin of an AdvectionField with LaterVelocity. UploadStoredVelocity makes
   * stored step @p key's velocity and validity (@p field's Velocity and its own Valid mask)
   * resident on the GPU, through a pixel buffer object, at most three steps at once
   * (CurviFlowGPUVelocitySlots.h), never taking the slots of the two steps @p keep (-1: none).
   * The first upload, or one of other dimensions or periodic axes, starts a new field as
   * SetField does. BindInterval makes the resident steps @p earlier (at @p earlierTime) and
   * @p later (at @p laterTime > @p earlierTime) the field that Advance works in, the values
   * kept: every back-trace starts at its step's EndTime and every stage samples the velocity
   * interpolated linearly in time (BackTraceFrom), a texel valid where both steps hold it.
   * Steady lookups come back with SetField or SetBlocks.
   */
  bool UploadStoredVelocity(
    long long key, const curviflow::AdvectionField& field, const long long keep[2]);
  bool BindInterval(long long earlier, double earlierTime, long long later, double laterTime);
  /// Forget the stored steps (the next upload starts a new field).
  void ForgetStoredVelocities() { this->ForgetStored(); }
  /// The stored steps' velocities resident on the GPU now, and the uploads since the field began.
  int GetResidentStoredVelocities() const;
  long long GetStoredVelocityUploads() const;
  ///@}

  /// Upload the values to advect (one float per texel of the field). @p inflow is the value of
  /// the padding layer (the textures' border colour); Advance must use the same InflowValue.
  bool SetValues(const float* values, float inflow = 0.0f);

  /// Upload the dye source re-injected at every step (nullptr: none).
  bool SetInjection(const float* values);

  /**
   * Advance @p steps steps with @p options (its Injection and Blend pointers are ignored: the
   * injection comes from SetInjection, and @p blendNoise, when given, is called with the step
   * index to fill the noise of that step, which is then uploaded).
   */
  bool Advance(int steps, const curviflow::AdvectionStepOptions& options,
    void (*blendNoise)(int step, float* noise, void* user) = nullptr, void* user = nullptr);

  /// Read the current values back (one float per texel).
  bool Download(float* values);

  ///@{
  /// Lagrangian noise on the GPU (LagrangianNoiseKernel.h, the twin of vtkTextureAdvection's
  /// COORDINATES mode with NoiseResetInterval): StartLagrangianNoise puts both coordinate sets
  /// at the identity (after SetField); AdvanceLagrangianNoise advances them @p steps steps from
  /// the schedule's step @p firstStep (resetting each set with its next cycle's noise as the
  /// schedule says) and blends the shown noise into GetCurrentTexture(); DownloadNoise reads
  /// the shown noise back.
  bool StartLagrangianNoise(const curviflow::NoiseSchedule& schedule);
  bool AdvanceLagrangianNoise(int steps, int firstStep, const curviflow::AdvectionStepOptions& o);
  bool DownloadNoise(float* values);
  ///@}

  ///@{
  /**
   * COORDINATES mode over blocks (BlockCoordinateKernel.h, after SetBlocks): coordinate set
   * @p set (0 or 1) of every block, 3 floats per extended texel in the block's own frame.
   * SetBlockCoordinates uploads @p coords (per block, @p plan's layouts; the first call also
   * uploads the interfaces' affine maps from @p plan and @p blocks);
   * StepBlockCoordinates advances the set one step (AdvectBlockCoordinateStep on every block,
   * then ExchangeCoordinateHalo's twin: ghosts mapped into their block's frame; fringe texels
   * keep their own); DownloadBlockCoordinates reads the set back per block.
   */
  bool SetBlockCoordinates(int set, const curviflow::HaloPlan& plan,
    const std::vector<curviflow::HaloBlock>& blocks, const std::vector<const float*>& coords);
  bool StepBlockCoordinates(int set, const curviflow::AdvectionStepOptions& o);
  bool DownloadBlockCoordinates(int set, const std::vector<float*>& coords);
  ///@}

  /// The texture holding the current values, for a level set the dye it shows (valid until
  /// the next Advance or release). Download() reads the values themselves.
  vtkTextureObject* GetCurrentTexture();

  /// Why the last call failed.
  const char* GetLastError() const { return this->LastError.c_str(); }

  /// GL_RENDERER of the context after a successful Initialize() (else ""), and whether it
  /// rasterises on the CPU's cores (vtkCurviFlowGPUContext::IsSoftwareRasterizer).
  const char* GetRendererName() const;
  bool IsSoftwareRasterizer() const;

  /// Release textures, framebuffer and shader.
  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkGPUTextureAdvector();
  ~vtkGPUTextureAdvector() override;

  bool Fail(const std::string& why);
  vtkOpenGLRenderWindow* Context();
  vtkSmartPointer<vtkTextureObject> NewTexture(int components, unsigned int internalFormat,
    const void* data, int vtkType, float border = 0.0f);
  /// The advection shader and the framebuffer, ready; nullptr (with the reason) on failure.
  vtkShaderProgram* ReadyProgram();
  /// The uniforms of a back-trace: texture dimensions, periodic axes, step, integrator, lookups.
  void SetTraceUniforms(vtkShaderProgram* prog, const curviflow::AdvectionStepOptions& o);
  /// Draws every slice of @p dst with @p prog (its uniforms set).
  bool DrawSlices(vtkShaderProgram* prog, vtkTextureObject* dst);
  /// Lagrangian noise: set @p set back to the identity with the noise of its @p cycle.
  bool ResetNoiseSet(int set, int cycle);
  /// Lagrangian noise: the coordinate step of both sets, or (@p blend) the shown noise.
  bool DrawNoisePass(vtkShaderProgram* prog, const curviflow::AdvectionStepOptions& o, int set,
    bool blend, int steps);

  /// The field's velocity and validity as RGBA texels (SetField, SetBlocks' blocks).
  static std::vector<float> VelocityRGBA(const curviflow::AdvectionField& field);
  /// A new field: the value, injection, noise, predictor and display textures go.
  void ForgetValues();
  /// A steady field: the stored steps' textures go.
  void ForgetStored();
  /// A new field of @p field's dimensions and periodic axes (checked): nothing kept.
  bool TakeShape(const curviflow::AdvectionField& field);
  /// The MacCormack predictor textures (float32, created once per field).
  bool PreparePredictors();
  /// SetBlocks: the exchange's textures (ghost index, gather table, float32 spare).
  bool UploadGathers(const curviflow::HaloPlan& plan);
  /// Blocks: @p tex's ghosts refreshed (the exchange pass into @p spare, then the two swapped).
  bool RefreshHalo(vtkShaderProgram* prog, vtkSmartPointer<vtkTextureObject>& tex,
    vtkSmartPointer<vtkTextureObject>& spare);
  /// Blocks: the current values' ghosts refreshed (into the other value texture); true
  /// without blocks.
  bool RefreshValues(vtkShaderProgram* prog);
  /// The blocks' uniforms (origins, dimensions, periodic axes, the stacking axis).
  void SetBlockUniforms(vtkShaderProgram* prog);
  /// The passes of the advection shader (its "pass" uniform).
  enum class Pass
  {
    Advect = 0,      ///< a semi-Lagrangian step (or a MacCormack predictor)
    Correction = 1,  ///< the MacCormack corrector, reading the predictors
    Renormalise = 2, ///< level set: back to a signed distance
    ToDye = 3        ///< level set: the dye shown
  };
  /// One pass over every slice: @p src into @p dst with @p options; @p inject and @p blend:
  /// the dye source and the noise enter (the last pass of a step only).
  bool DrawPass(vtkShaderProgram* prog, vtkTextureObject* src, vtkTextureObject* dst,
    const curviflow::AdvectionStepOptions& options, bool inject, bool blend, Pass pass);

  vtkSmartPointer<vtkCurviFlowGPUContext> GPU;
  vtkSmartPointer<vtkTextureObject> Velocity;
  vtkSmartPointer<vtkTextureObject> Later;             ///< unsteady: the later step (BindInterval)
  std::unique_ptr<curviflow::GPUVelocitySlots> Stored; ///< unsteady: the resident steps
  double IntervalStart = 0.0;                          ///< unsteady: the earlier step's time
  double IntervalLength = 0.0; ///< unsteady: the later step's time minus the earlier's
  vtkSmartPointer<vtkTextureObject> Values[2];
  vtkSmartPointer<vtkTextureObject> Injection;
  vtkSmartPointer<vtkTextureObject> Noise;
  vtkSmartPointer<vtkTextureObject> Predictors[2]; ///< MacCormack: forward and reverse
  vtkSmartPointer<vtkTextureObject> Display;       ///< level set: the dye shown
  bool LevelSet = false;   ///< the values are a level set (GetCurrentTexture() is Display)
  bool Lagrangian = false; ///< Lagrangian noise runs (GetCurrentTexture() is Display)
  vtkSmartPointer<vtkTextureObject> Coords[2][2]; ///< per set: ping-pong coordinates
  int CoordsCurrent[2] = { 0, 0 };
  vtkSmartPointer<vtkTextureObject> SetNoise[2]; ///< per set: the noise of its cycle
  int NoisePeriod = 0; ///< the Lagrangian noise's schedule (curviflow::NoiseSchedule)
  unsigned long long NoiseSeed = 0;
  std::unique_ptr<curviflow::BlockAtlas> Atlas; ///< blocks (SetBlocks), else nullptr
  std::vector<std::array<bool, 3>> BlockPeriodic;
  vtkSmartPointer<vtkTextureObject> HaloIndex; ///< blocks: gather + 1 per texel
  vtkSmartPointer<vtkTextureObject> Gathers;   ///< blocks: the gather table (one layer)
  vtkSmartPointer<vtkTextureObject> HaloSpare; ///< blocks: float32 target of an exchange
  vtkSmartPointer<vtkTextureObject> HaloFrame; ///< blocks: frame + 1 of a ghost's gather
  vtkSmartPointer<vtkTextureObject> FrameMaps; ///< blocks: per frame its affine texel map
  int GathersPerRow = 1;
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  int Current = 0;
  float Inflow = 0.0f;
  int Dims[3] = { 0, 0, 0 };
  bool Periodic[3] = { false, false, false };
  bool HardwareInterpolation = false;
  int TexturePrecision = vtkTextureAdvection::FLOAT32;
  std::string LastError;

private:
  vtkGPUTextureAdvector(const vtkGPUTextureAdvector&) = delete;
  void operator=(const vtkGPUTextureAdvector&) = delete;
};

#endif
