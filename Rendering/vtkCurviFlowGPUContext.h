// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurviFlowGPUContext
 * @brief   an OpenGL context for CurviFlow's GPU work, or a clear reason why there is none
 *
 * GPU stages (texture advection, slicing) run in the context of a VTK render window: the one
 * given with SetRenderWindow (as vtkImageDataLIC2D::SetContext does), or an offscreen window
 * of its own. Initialize() makes the context current and checks what CurviFlow needs (OpenGL
 * >= 3.2 core, 3D textures of MinimumTextureSize texels, float render targets). When no
 * usable context exists it returns false and GetStatusMessage() says why, so callers can fall
 * back to their CPU path and log it. In particular, on X-only VTK builds it refuses to open a
 * window when no X display can be reached, instead of letting VTK abort the process.
 */
#ifndef vtkCurviFlowGPUContext_h
#define vtkCurviFlowGPUContext_h

#include "CurviFlowRenderingModule.h" // for export macro
#include "CurviFlowSetRange.h"        // for curviflowSetRangeMacro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for member
#include "vtkWeakPointer.h"  // for member

#include <string> // for member

class vtkRenderWindow;

class CURVIFLOWRENDERING_EXPORT vtkCurviFlowGPUContext : public vtkObject
{
public:
  static vtkCurviFlowGPUContext* New();
  vtkTypeMacro(vtkCurviFlowGPUContext, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Window whose context is used; nullptr (default) creates an offscreen window. A given
   * window is referred to weakly (it usually owns, through its renderers and props, the
   * stage that owns this context: a strong reference would make a cycle that is never freed).
   */
  void SetRenderWindow(vtkRenderWindow* window);
  vtkRenderWindow* GetRenderWindow();
  ///@}

  ///@{
  /// Smallest acceptable GL_MAX_3D_TEXTURE_SIZE (default 256).
  curviflowSetRangeMacro(MinimumTextureSize, int, 1, 1 << 20, "");
  vtkGetMacro(MinimumTextureSize, int);
  ///@}

  /// Make a usable context current. False, with GetStatusMessage(), when there is none.
  bool Initialize();

  /// True after a successful Initialize().
  bool IsUsable() const { return this->Usable; }

  /// Why the context is (not) usable, and what it is.
  const char* GetStatusMessage() const { return this->Status.c_str(); }

  ///@{
  /// OpenGL version of the context (0 0 before a successful Initialize()).
  int GetOpenGLMajorVersion() const { return this->Major; }
  int GetOpenGLMinorVersion() const { return this->Minor; }
  int GetMaximum3DTextureSize() const { return this->Max3DTextureSize; }
  /// GL_RENDERER ("" before a successful Initialize()).
  const char* GetRendererName() const { return this->Renderer.c_str(); }
  /// True when the renderer rasterises on the CPU's cores (Mesa's llvmpipe, softpipe, swrast;
  /// lavapipe; OpenSWR; Microsoft's GDI renderer), decided from GL_RENDERER.
  bool IsSoftwareRasterizer() const { return IsSoftwareRendererName(this->Renderer); }
  /// The rule of IsSoftwareRasterizer, for a GL_RENDERER string.
  static bool IsSoftwareRendererName(const std::string& renderer);
  ///@}

  /// The kinds of OpenGL object CountGLObjects counts.
  enum GLObjectKind
  {
    GLTextures = 0,
    GLBuffers = 1,
    GLFramebuffers = 2,
    GLPrograms = 3
  };

  /**
   * The OpenGL objects of @p kind (GLObjectKind) live in @p window's context, found by testing
   * the names 1 ... @p maxName (glIsTexture and its kin): for leak tests (the count after a
   * long session against the count after its first frames). Makes the window's context
   * current. -1 when @p window has not rendered yet (no context) or @p kind is unknown.
   */
  static int CountGLObjects(vtkRenderWindow* window, int kind, int maxName = 65536);

  /// Make the context current again (after other windows rendered). False when unusable.
  bool MakeCurrent();

  /// Release the own offscreen window (a window given by the user is only dereferenced).
  void ReleaseGraphicsResources();

  /**
   * On X-only VTK builds: open this process's own connection to the X display (DISPLAY) and
   * keep it until the process ends, trying for up to @p seconds while the server refuses
   * connections. An X server without -noreset resets when its last client leaves and refuses
   * connections meanwhile, and VTK's X render window aborts the process when it cannot
   * connect; while the process holds its connection the server does not reset between its
   * windows. Programs call this before their first render window (Initialize does, before
   * its own window). True when held (or not needed); false, with GetDisplayStatus(), when
   * no display could be reached.
   */
  static bool HoldDisplay(double seconds = 10.0);

  /// What HoldDisplay did, or why it failed.
  static const char* GetDisplayStatus();

protected:
  vtkCurviFlowGPUContext();
  ~vtkCurviFlowGPUContext() override;

  vtkWeakPointer<vtkRenderWindow> Window;     ///< the window in use (own or given)
  vtkSmartPointer<vtkRenderWindow> OwnWindow; ///< holds the own offscreen window
  bool OwnsWindow = false;
  bool Usable = false;
  int Major = 0;
  int Minor = 0;
  int Max3DTextureSize = 0;
  int MinimumTextureSize = 256;
  std::string Status = "not initialized";
  std::string Renderer;

private:
  vtkCurviFlowGPUContext(const vtkCurviFlowGPUContext&) = delete;
  void operator=(const vtkCurviFlowGPUContext&) = delete;
};

#endif
