// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearTextureProvider
 * @brief   interface: an object that hands vtkCurvilinearSliceMapper the C-Space texture to
 *          draw, already on the GPU
 *
 * The mapper only asks. Each frame, after it has updated its own inputs (ports 0 and 1), it
 * calls HoldsBlocks(blocks) and GetTextureMetaData() (the data whose field data describes the
 * texture: "PeriodicAxes"), then RequestTexture(window) (through RequestBlocks) for the
 * texture as it is now. A provider answers from the state it has: it never updates, moves
 * (into another context) or advances the algorithm behind it from inside these calls, and
 * returns nullptr, with GetLastError() saying what the caller must do, when it has no texture
 * in @p window's context. Whatever changes the texture (an update, an animation step) is the
 * caller's, between renders: for the GPU advection, adv->SetRenderWindow(window) before its
 * update, then adv->AdvanceOnGPU(steps) before each window->Render() that shows @p steps more
 * steps. ReleaseGraphicsResources(window) tells the provider that @p window's context goes
 * away (VTK's usual contract for graphics resources: the mapper passes its own release on), so
 * that it releases what lives there.
 *
 * vtkOpenGLTextureAdvection::GetTextureProvider() is the GPU advection's implementation, given
 * to the mapper with vtkCurvilinearSliceMapper::SetTextureProvider; an algorithm's output may
 * also name its provider under TEXTURE_PROVIDER(), for GetTextureOf.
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

  /**
   * The single-channel 3D texture to draw in @p window's context, as it is now (the provider
   * neither updates nor advances anything to make it); nullptr, with GetLastError() saying
   * why and what to do, when there is none or it lives in another context.
   */
  virtual vtkTextureObject* RequestTexture(vtkOpenGLRenderWindow* window) = 0;

  /// The data whose field data describes the texture (e.g. "PeriodicAxes"), or nullptr.
  virtual vtkDataObject* GetTextureMetaData() = 0;

  /// Why the last RequestTexture failed (and what the caller must do).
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
   * The mapper's request: RequestTexture(window) for a grid of @p blocks blocks, with where
   * each lies in the texture (@p origin, @p texels: GetBlockLayout, or one block filling it).
   * nullptr, with @p error saying why, when there is no texture or it holds another number of
   * blocks.
   */
  vtkTextureObject* RequestBlocks(vtkOpenGLRenderWindow* window, std::size_t blocks,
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
