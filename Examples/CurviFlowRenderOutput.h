// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowRenderOutput.h
 * @brief curviflow-render's outputs: a PNG, a PNG sequence of the moving flow, an Ogg Theora
 * movie of it.
 */
#ifndef CurviFlowRenderOutput_h
#define CurviFlowRenderOutput_h

#include "CurviFlowRenderOptions.h"

#include <string>
#include <vector>

class vtkCurvilinearSliceMapper;
class vtkOpenGLTextureAdvection;
class vtkRenderWindow;
class vtkRenderWindowInteractor;

namespace cfrender
{

/// Renders @p win and writes its back buffer to the PNG file @p file; false (with a
/// message) when it could not be written.
bool SavePNG(vtkRenderWindow* win, const std::string& file);

/**
 * Writes the picture, or --frames frames of the moving flow: the mapper advances the GPU
 * advection --steps-per-frame steps per frame (the texture stays on the GPU); on the CPU
 * backend every frame re-runs the advection with more steps. (The mapper animates single
 * grids; blocks re-run their advection per frame.) Returns the files written (none, with a
 * message, when one could not be).
 */
std::vector<std::string> WriteOutputs(vtkRenderWindow* win, vtkCurvilinearSliceMapper* mapper,
  vtkOpenGLTextureAdvection* adv, const Options& o, bool multiblock);

/**
 * --interactive: the window on the screen, to orbit in with VTK's trackball camera, the flow
 * moving while it is shown (the mapper advances the GPU advection --steps-per-frame steps per
 * frame, on a repeating timer; single grids on the GPU backend, else a still texture), until
 * the window is closed or --exit-after seconds have passed. @p iren was initialised on
 * @p win before the advection first used the window's context. Returns the frames drawn.
 */
int RunInteractive(vtkRenderWindowInteractor* iren, vtkRenderWindow* win,
  vtkCurvilinearSliceMapper* mapper, vtkOpenGLTextureAdvection* adv, const Options& o,
  bool multiblock);

} // namespace cfrender

#endif
