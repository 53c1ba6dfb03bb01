// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearSliceCompositor
 * @brief   internal helper of vtkCurvilinearSliceMapper: floating-point accumulation of the
 *          slices and their composite over the scene
 *
 * Begin() binds an RGBA32F target (a texture, or a multisampled renderbuffer with the scene's
 * sample count, resolved into the texture) that shares the scene's depth buffer, so opaque
 * geometry occludes the slices, and clears it inside the viewport. End() resolves it and draws
 * it over the scene with a full-screen quad, pixel for pixel: premultiplied RGBA (composite) or
 * the extreme normalised scalar classified through the transfer table (intensity projections).
 * Begin() returns false where the scene is not drawn into a framebuffer object whose depth
 * buffer can be shared; the caller then blends into the scene directly.
 */
#ifndef vtkCurvilinearSliceCompositor_h
#define vtkCurvilinearSliceCompositor_h

#include "vtkSmartPointer.h" // for members

#include <memory>

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkRenderbuffer;
class vtkTextureObject;
class vtkWindow;

class vtkCurvilinearSliceCompositor
{
public:
  vtkCurvilinearSliceCompositor();
  ~vtkCurvilinearSliceCompositor();
  vtkCurvilinearSliceCompositor(const vtkCurvilinearSliceCompositor&) = delete;
  vtkCurvilinearSliceCompositor& operator=(const vtkCurvilinearSliceCompositor&) = delete;

  /// Bind and clear the accumulation target (the scene's bindings are pushed); false: not
  /// possible here, nothing changed.
  bool Begin(vtkOpenGLRenderWindow* window);

  /**
   * Resolve, restore the scene's bindings and composite: @p projection 0 composite, 1 maximum,
   * 2 minimum intensity (classified through @p transferTable). False when the composite
   * shader does not compile.
   */
  bool End(vtkOpenGLRenderWindow* window, int projection, vtkTextureObject* transferTable);

  /**
   * Composite a premultiplied RGBA picture computed elsewhere (the reference renderer's) over
   * the scene: @p rgba has 4 floats per pixel of @p viewport (x, y, width, height), row-major
   * from the bottom. False when the texture cannot be made or the shader does not compile.
   */
  bool DrawImage(vtkOpenGLRenderWindow* window, const int viewport[4], const float* rgba,
    vtkTextureObject* transferTable);

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  bool PrepareTarget(vtkOpenGLRenderWindow* window, int width, int height, int samples);
  /// The float RGBA texture at @p width x @p height (re-made, and the target reset, on a change).
  bool SizeTexture(vtkOpenGLRenderWindow* window, int width, int height);
  /// Draw Texture over the scene (the composite quad, premultiplied blending set by the caller).
  bool DrawComposite(
    vtkOpenGLRenderWindow* window, int projection, vtkTextureObject* transferTable);
  void ShareDepth(unsigned int type, unsigned int name, int samples);

  vtkSmartPointer<vtkOpenGLFramebufferObject> Accumulation, Resolve;
  vtkSmartPointer<vtkTextureObject> Texture;
  vtkSmartPointer<vtkRenderbuffer> Multisampled;
  std::unique_ptr<vtkOpenGLQuadHelper> Composite;
  unsigned int SharedDepth = 0;     ///< GL name of the scene's depth buffer attached
  unsigned int SharedDepthType = 0; ///< GL_RENDERBUFFER or GL_TEXTURE
  int Samples = -1;                 ///< of the colour target (-1: not set up)
  int Viewport[4] = { 0, 0, 0, 0 };
};

#endif
