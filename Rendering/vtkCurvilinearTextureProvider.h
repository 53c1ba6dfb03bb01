// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearTextureProvider
 * @brief   interface: an object that hands vtkCurvilinearSliceMapper the C-Space texture to
 *          draw, already on the GPU, frame by frame
 *
 * The mapper asks, once per frame and in this order: PrepareRender(window) before it updates
 * its inputs (a provider that computes on the GPU moves into that window's context),
 * RequestTexture(window, steps) for the texture of this frame (advanced by @p steps where the
 * provider animates), and GetTextureMetaData() for the data whose field data describes the
 * texture ("PeriodicAxes"). The mapper never updates, modifies or releases the object behind
 * the provider; the provider does what its texture needs. ReleaseGraphicsResources(window)
 * tells it that @p window's context goes away (VTK's usual contract for graphics resources).
 *
 * vtkOpenGLTextureAdvection::GetTextureProvider() is the GPU advection's implementation: the
 * animation of vtkCurvilinearSliceMapper::SetAnimation.
 */
#ifndef vtkCurvilinearTextureProvider_h
#define vtkCurvilinearTextureProvider_h

#include "CurviFlowRenderingModule.h" // for export macro
#include "vtkObject.h"

#include <array>  // for the block layout
#include <string> // for the error message
#include <vector> // for the block layout

class vtkDataObject;
class vtkInformationObjectBaseKey;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class CURVIFLOWRENDERING_EXPORT vtkCurvilinearTextureProvider : public vtkObject
{
public:
  vtkTypeMacro(vtkCurvilinearTextureProvider, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// A frame begins in @p window (before the mapper's inputs update).
  virtual void PrepareRender(vtkOpenGLRenderWindow* window) = 0;

  /**
   * The single-channel 3D texture to draw this frame in @p window's context, advanced by
   * @p steps first (0: as it is); nullptr, with GetLastError() saying why, when there is none.
   */
  virtual vtkTextureObject* RequestTexture(vtkOpenGLRenderWindow* window, int steps) = 0;

  /// The data whose field data describes the texture (e.g. "PeriodicAxes"), or nullptr.
  virtual vtkDataObject* GetTextureMetaData() = 0;

  /// Why the last RequestTexture failed.
  virtual const char* GetLastError() = 0;

  /// @p window's context goes away: release what lives in it.
  virtual void ReleaseGraphicsResources(vtkWindow* window) = 0;

  /**
   * The GPU copy of @p data's active point scalars when it lives in @p window's context and
   * still holds exactly those values (nullptr otherwise): an algorithm that computed its output
   * on the GPU puts its provider under TEXTURE_PROVIDER() in the output's information, and the
   * mapper draws that texture instead of uploading the array again.
   */
  virtual vtkTextureObject* GetTextureOf(vtkDataObject* data, vtkOpenGLRenderWindow* window) = 0;

  /**
   * Where the blocks of a multi-block grid lie in RequestTexture's texture when it holds them
   * all (an atlas): each block's first texel and its texels per axis, in the grid's block
   * order. False (the default) when the texture holds one block that fills it.
   */
  virtual bool GetBlockLayout(
    std::vector<std::array<int, 3>>& origin, std::vector<std::array<int, 3>>& texels)
  {
    (void)origin;
    (void)texels;
    return false;
  }

  /**
   * The mapper's request: RequestTexture(window, steps) for a grid of @p blocks blocks, with
   * where each lies in the texture (@p origin, @p texels: GetBlockLayout, or one block filling
   * it). nullptr, with @p error saying why, when there is no texture or it holds another number
   * of blocks.
   */
  vtkTextureObject* RequestBlocks(vtkOpenGLRenderWindow* window, int steps, std::size_t blocks,
    std::vector<std::array<int, 3>>& origin, std::vector<std::array<int, 3>>& texels,
    std::string& error);

  /// The texture holds (or will hold) @p blocks blocks: one, or GetBlockLayout's; else
  /// @p error says why not.
  bool HoldsBlocks(std::size_t blocks, std::string& error);

  /// The key under which a data object's information names the provider of its GPU copy.
  static vtkInformationObjectBaseKey* TEXTURE_PROVIDER();

protected:
  vtkCurvilinearTextureProvider();
  ~vtkCurvilinearTextureProvider() override;

private:
  vtkCurvilinearTextureProvider(const vtkCurvilinearTextureProvider&) = delete;
  void operator=(const vtkCurvilinearTextureProvider&) = delete;
};

#endif
