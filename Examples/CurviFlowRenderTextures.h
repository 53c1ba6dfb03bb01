// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowRenderTextures.h
 * @brief curviflow-render's --save-textures: the C-Space textures a user opens in ParaView
 * next to the picture.
 */
#ifndef CurviFlowRenderTextures_h
#define CurviFlowRenderTextures_h

#include <string>
#include <vector>

class vtkDataObject;

namespace cfrender
{
/**
 * Writes into the folder @p dir (made if missing): the advected C-Space textures of
 * @p advected (the advection's output: an image or a multi-block of images) as
 * "textures.vtm", one .vti per block in the input's block order; the grid blocks of @p grids
 * with the texture at their nodes as the active point scalars "AdvectedTexture"
 * (vtkTextureToGrid) as "grid-textures.vtm", one .vts per block; and the C-Space
 * transformation @p cspace (the resample's output: the velocity the texture moves in, the
 * quality flags) as "cspace.vtm". Returns the three files, or nothing (with a message) when a
 * block is missing or a file could not be written. The files are written in a staging folder
 * in @p dir and moved in when all are whole (a failed or interrupted write leaves no final
 * .vtm).
 */
std::vector<std::string> SaveTextures(
  vtkDataObject* cspace, vtkDataObject* advected, vtkDataObject* grids, const std::string& dir);

} // namespace cfrender

#endif
