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

class vtkCurviFlowPipeline;
class vtkRenderWindow;
class vtkRenderWindowInteractor;

namespace cfrender
{

/// Renders @p win and writes its back buffer to the PNG file @p file; false (with a
/// message) when it could not be written.
bool SavePNG(vtkRenderWindow* win, const std::string& file);

/**
 * Writes the picture, or --frames frames of the moving flow: the pipeline advances
 * --steps-per-frame steps between frames (vtkCurviFlowPipeline::Advance: on the GPU the
 * texture stays there; else the advection runs again with more steps). Returns the files
 * written (none, with a message, when one could not be).
 */
/// The time frame @p f of a time series with stored @p times shows (--frames spaced evenly
/// over the interval advected, the last at its end; without frames the end).
double SeriesFrameTime(const std::vector<double>& times, const Options& o, int f);

std::vector<std::string> WriteOutputs(
  vtkRenderWindow* win, vtkCurviFlowPipeline* pipeline, const Options& o);

/**
 * --interactive: the window on the screen, to orbit in with VTK's trackball camera, the flow
 * moving while it is shown (the pipeline advances --steps-per-frame steps per frame on a
 * repeating timer where it animates on the GPU, else a still texture), until the window is
 * closed or --exit-after seconds have passed. @p iren was initialised on @p win before the
 * advection first used the window's context. Returns the frames drawn.
 */
int RunInteractive(vtkRenderWindowInteractor* iren, vtkRenderWindow* win,
  vtkCurviFlowPipeline* pipeline, const Options& o);

} // namespace cfrender

#endif
