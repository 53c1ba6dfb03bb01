// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkOpenGLTextureAdvection
 * @brief   vtkTextureAdvection with a GPU (OpenGL) backend and automatic CPU fall-back
 *
 * Backend GPU (default) runs PROPERTY-mode advection with vtkGPUTextureAdvector in the
 * context of the render window given with SetRenderWindow, or an offscreen window of its own;
 * when no usable context exists (no display, OpenGL < 3.2, texture too large, a shader or
 * framebuffer failure) it logs a warning saying why and runs the CPU reference instead.
 * Backend CPU always runs the CPU reference. COORDINATES mode runs on the CPU, except the
 * Lagrangian noise of one block and the coordinate steps of blocks advected as one field
 * (their origins are then looked up on the CPU). The output's
 * field data "AdvectionBackend" (and GetLastBackend()) says which backend ran.
 */
#ifndef vtkOpenGLTextureAdvection_h
#define vtkOpenGLTextureAdvection_h

#include "CurviFlowRenderingModule.h" // for export macro
#include "CurviFlowSetRange.h"        // for curviflowSetRangeMacro
#include "vtkSmartPointer.h"          // for member
#include "vtkTextureAdvection.h"

#include <array>  // for the block layout
#include <string> // for the error message
#include <vector> // for the block layout

namespace curviflow
{
struct AdvectionStepOptions;
}
class vtkCurvilinearTextureProvider;
class vtkGPUTextureAdvector;
class vtkRenderWindow;
class vtkWindow;

class CURVIFLOWRENDERING_EXPORT vtkOpenGLTextureAdvection : public vtkTextureAdvection
{
public:
  static vtkOpenGLTextureAdvection* New();
  vtkTypeMacro(vtkOpenGLTextureAdvection, vtkTextureAdvection);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  /// The CPU backend continues a run (ContinuedSteps); the GPU animates with AdvanceOnGPU.
  bool ContinuesOnCPU() const override
  {
    return this->Backend == CPU && this->Superclass::ContinuesOnCPU();
  }

  enum BackendType
  {
    CPU = 0,
    GPU = 1
  };

  ///@{
  /// GPU (default, falls back to CPU with a warning) or CPU.
  curviflowSetRangeMacro(Backend, int, CPU, GPU, "");
  vtkGetMacro(Backend, int);
  ///@}

  ///@{
  /// GPU lookups through the texture unit's filter instead of exact fp32 trilinear
  /// interpolation in the shader (default off).
  vtkSetMacro(HardwareInterpolation, bool);
  vtkGetMacro(HardwareInterpolation, bool);
  vtkBooleanMacro(HardwareInterpolation, bool);
  ///@}

  ///@{
  /// Render window whose OpenGL context is used (nullptr: an offscreen window of its own).
  /// A slice mapper draws the GPU texture only in that window: set it to the mapper's window
  /// before the update. Another window releases the GPU state and modifies this filter; the
  /// same window again changes nothing.
  void SetRenderWindow(vtkRenderWindow* window);
  vtkRenderWindow* GetRenderWindow();
  ///@}

  /// The GPU advector (its textures stay on the GPU after an update with the GPU backend).
  vtkGPUTextureAdvector* GetAdvector();

  /**
   * Continue the last update's GPU run by @p steps more steps with the current settings,
   * leaving the result on the GPU (GetAdvector()->GetCurrentTexture()). Noise steps continue
   * the sequence. False (see GetGPUError()) when the last update did not run on the GPU. The
   * animation: call it between renders (adv->AdvanceOnGPU(steps), then window->Render()); the
   * slice mapper draws what it left. It does not modify this filter (the output keeps the
   * update's values; a new update starts again from NumberOfSteps).
   */
  bool AdvanceOnGPU(int steps);
  /// Steps advanced by AdvanceOnGPU since the last update.
  vtkGetMacro(AnimationSteps, int);
  /// Why the last GPU call failed.
  const char* GetGPUError() const;

  /// Release the GPU textures, framebuffer and shader.
  void ReleaseGraphicsResources(vtkWindow* window);

  /**
   * This advection as the slice mapper's texture provider
   * (vtkCurvilinearSliceMapper::SetTextureProvider): asked for a texture, it hands over the
   * current GPU texture (the last update's, advanced by AnimationSteps) when this filter's
   * render window is the mapper's; else nullptr, and its GetLastError() says to call
   * SetRenderWindow(<the mapper's render window>) on this filter before updating it (or to
   * update it with the GPU backend when there is no GPU run). It never sets the window,
   * updates or advances this filter: the caller does, between renders. Its metadata is this
   * filter's output (PeriodicAxes); told that this filter's window goes away
   * (ReleaseGraphicsResources), it releases the GPU state. The provider refers to this filter
   * weakly (no reference cycle).
   */
  vtkCurvilinearTextureProvider* GetTextureProvider();

  /// True when the last update ran on the GPU and its values (advanced by AnimationSteps) are
  /// there: AdvanceOnGPU continues them and the texture provider hands them over.
  bool RanOnGPU() const;

  /// True when the GPU texture holds exactly the last output's values (the last update ran
  /// on the GPU and AdvanceOnGPU has not moved it since).
  bool HoldsOutputOnGPU() const;

  /// True when the last update advected a multi-block input's blocks as one field on the GPU:
  /// the GPU texture is their atlas, AdvanceOnGPU continues all of them, and the texture
  /// provider says where each block lies (GetBlockLayout).
  bool HoldsBlocksOnGPU() const;

  /// The blocks' first interior texels and texels per axis in the atlas (false unless
  /// HoldsBlocksOnGPU()).
  bool GetBlockLayout(
    std::vector<std::array<int, 3>>& origin, std::vector<std::array<int, 3>>& texels) const;

protected:
  vtkOpenGLTextureAdvection();
  ~vtkOpenGLTextureAdvection() override;

  int RequestData(
    vtkInformation* request, vtkInformationVector** inputs, vtkInformationVector* outputs) override;
  bool AdvectValues(const curviflow::AdvectionField& field, std::vector<float>& values,
    const std::vector<float>& injection, std::size_t block) override;
  bool AdvectLagrangianNoise(
    const curviflow::AdvectionField& field, std::vector<float>& result) override;
  /// Blocks as one field on the GPU (vtkGPUTextureAdvector::SetBlocks); the CPU reference when
  /// the GPU cannot (with a warning saying why). The result is read back: the slice mapper
  /// draws it from the output, and AdvanceOnGPU does not continue it.
  bool StepBlocks(const curviflow::HaloPlan& plan,
    const std::vector<curviflow::AdvectionField>& fields, std::vector<std::vector<float>>& values,
    const std::vector<std::vector<float>>& injection) override;
  /// COORDINATES mode over blocks: the coordinate steps and exchanges on the GPU (the sets
  /// are read back; the final lookup of every texel's origin runs on the CPU, and
  /// AdvanceOnGPU does not continue it); the CPU reference when the GPU cannot (warned).
  bool StepBlockCoordinates(const curviflow::HaloPlan& plan,
    const std::vector<curviflow::HaloBlock>& blocks,
    const std::vector<curviflow::AdvectionField>& fields,
    std::vector<std::vector<std::vector<float>>>& sets) override;
  bool NoiseOnGPU = false;  ///< the last GPU run was Lagrangian noise
  bool BlocksOnGPU = false; ///< the last GPU run was all blocks as one field (StepBlocks)
  struct BlockNoiseSource;
  /// Advance's noise callbacks: one texture (@p user: a NoiseSource), the blocks' atlas
  /// (@p user: a BlockNoiseSource).
  static void FillNoise(int step, float* out, void* user);
  static void FillBlockNoise(int step, float* out, void* user);

  int Backend = GPU;
  bool HardwareInterpolation = false;
  int AnimationSteps = 0;
  std::string GPUError;
  vtkIdType GPUValueCount = 0; ///< texels of the last GPU run (0: it did not run on the GPU)
  vtkSmartPointer<vtkGPUTextureAdvector> Advector;
  vtkSmartPointer<vtkCurvilinearTextureProvider> TextureProvider;

private:
  vtkOpenGLTextureAdvection(const vtkOpenGLTextureAdvection&) = delete;
  void operator=(const vtkOpenGLTextureAdvection&) = delete;
};

#endif
