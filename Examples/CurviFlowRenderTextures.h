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
class vtkImageData;
class vtkStructuredGrid;

namespace cfrender
{
/**
 * Writes into the folder @p dir (made if missing) the advected C-Space textures of
 * @p advected (an image or a multi-block of images: the advection's output) as
 * "textures.vtm" with one .vti per block in the input's block order, and the grid blocks of
 * @p grids with the texture sampled at their nodes (trilinear in texel space, texel
 * p = xi (T - 1) / (N - 1)) as the active point scalars "AdvectedTexture", as
 * "grid-textures.vtm" with one .vts per block. Returns the two files, or nothing (with a
 * message) when a block is missing or a file could not be written.
 */
std::vector<std::string> SaveTextures(
  vtkDataObject* advected, vtkDataObject* grids, const std::string& dir);

} // namespace cfrender

#endif
