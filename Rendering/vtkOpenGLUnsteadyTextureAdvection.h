// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkOpenGLUnsteadyTextureAdvection
 * @brief   vtkUnsteadyTextureAdvection with a GPU (OpenGL) backend and a CPU fall-back
 *
 * Backend GPU (default) runs the PROPERTY mode (semi-Lagrangian or MacCormack, fading,
 * continuous and pulsed injection) with vtkGPUTextureAdvector in the context of the render
 * window given with SetRenderWindow, or an offscreen window of its own. The two stored steps
 * that bracket the advected time are two velocity textures and the fragment program
 * interpolates between them in time at every stage of every back-trace, as the CPU reference
 * (vtkUnsteadyTextureAdvection) does; at most three stored steps are resident on the GPU
 * (CurviFlowGPUVelocitySlots.h), each uploaded once through a pixel buffer object, and the
 * values stay on the GPU from step to step and from update to update (continuation) and are read
 * back once per update for the output.
 *
 * When the GPU cannot start a run (no usable context, a texture too large, a shader or
 * framebuffer failure) a warning says why and the run goes on with the CPU reference; a GPU
 * failure in the middle of a run fails the request with an error (the next update starts
 * again). The COORDINATES mode and Backend CPU run the CPU reference. The output's
 * "AdvectionBackend" says which ran.
 */
#ifndef vtkOpenGLUnsteadyTextureAdvection_h
#define vtkOpenGLUnsteadyTextureAdvection_h

#include "CurviFlowRenderingModule.h" // for export macro
#include "vtkSmartPointer.h"          // for member
#include "vtkUnsteadyTextureAdvection.h"

class vtkGPUTextureAdvector;
class vtkRenderWindow;
class vtkWindow;

class CURVIFLOWRENDERING_EXPORT vtkOpenGLUnsteadyTextureAdvection
  : public vtkUnsteadyTextureAdvection
{
public:
  static vtkOpenGLUnsteadyTextureAdvection* New();
  vtkTypeMacro(vtkOpenGLUnsteadyTextureAdvection, vtkUnsteadyTextureAdvection);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum BackendType
  {
    CPU = 0,
    GPU = 1
  };

  ///@{
  /// GPU (default, falls back to the CPU with a warning when a run cannot start there) or CPU.
  /// A change takes effect when a run starts (RestartAdvection()).
  curviflowSetRangeMacro(Backend, int, CPU, GPU, "Advection Backend");
  vtkGetMacro(Backend, int);
  ///@}

  ///@{
  /// Render window whose OpenGL context is used (nullptr: an offscreen window of its own).
  /// Another window releases the GPU state and restarts the run.
  void SetRenderWindow(vtkRenderWindow* window);
  vtkRenderWindow* GetRenderWindow();
  ///@}

  /// "GPU" when the last update's values are on the GPU, else "CPU" (the output says it too).
  const char* GetLastBackend() const { return this->BackendName(); }

  /// The GPU advector.
  vtkGPUTextureAdvector* GetAdvector();

  ///@{
  /// The last update on the GPU: the stored steps' velocities resident there (at most 3), and
  /// the uploads since the run started (one per stored step read).
  vtkGetMacro(LastResidentTextures, int);
  vtkGetMacro(LastVelocityUploads, long long);
  ///@}

  /// Release the GPU textures, framebuffer and shader (the run starts again).
  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkOpenGLUnsteadyTextureAdvection();
  ~vtkOpenGLUnsteadyTextureAdvection() override;

  bool StepValues(const Interval& interval, const curviflow::AdvectionStepOptions& o,
    std::vector<float>& values) override;
  bool SyncValues(std::vector<float>& values) override;
  void StartRun() override;
  const char* BackendName() const override;

private:
  vtkOpenGLUnsteadyTextureAdvection(const vtkOpenGLUnsteadyTextureAdvection&) = delete;
  void operator=(const vtkOpenGLUnsteadyTextureAdvection&) = delete;

  /// The interval's steps resident and bound, and (first step of a run) the values uploaded.
  bool PrepareGPU(const Interval& interval, const curviflow::AdvectionStepOptions& o,
    const std::vector<float>& values);

  int Backend = GPU;
  bool ValuesOnGPU = false; ///< this run's values are on the GPU (StepValues ran there)
  bool RunOnCPU = false;    ///< this run fell back to (or chose) the CPU
  int LastResidentTextures = 0;
  long long LastVelocityUploads = 0;
  vtkSmartPointer<vtkGPUTextureAdvector> Advector;
};

#endif
