// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BlockAtlasKernel.h
 * @brief The blocks of a multi-block texture (their extended layouts, BlockHaloKernel.h) in
 * one 3D texture, side by side along one axis, and the halo exchange expressed in that
 * texture's texels:
 * the data of the GPU advection over all blocks (vtkGPUTextureAdvector::SetBlocks), with a CPU
 * twin of its exchange pass.
 *
 * Block b occupies texels Origin[b] + [0, Dim_b(a)) along every axis a: the blocks follow one
 * another along StackAxis (Origin[b][StackAxis] grows with b, the other components are 0),
 * and the atlas is as large as the largest block along the other two axes; the rest (beside
 * a smaller block) is a gap that no block reads. LayOutBlockAtlas stacks along the axis that
 * gives the fewest k-layers (the GPU draws one quad per layer and pass) within a size limit.
 *
 * The exchange: each ghost texel of the atlas has a gather (its entry in Index is the gather's
 * number + 1; 0 for every other texel), and gather g's eight corners are the RGBA texels
 * (8 (g % PerRow) + c, g / PerRow) of Table: the corner's atlas texel (x, y, z) and its
 * weight (0 for unused corners). A ghost takes the weighted sum of its corners' values; every
 * other texel keeps its value. Corners are interior texels of the source block, so all
 * gathers read values no gather writes.
 */
#ifndef BlockAtlasKernel_h
#define BlockAtlasKernel_h

#include "BlockHaloKernel.h"
#include "CurviFlowKernelsModule.h" // for export macro

#include <array>
#include <cstdint>
#include <vector>

namespace curviflow
{

/// Where the blocks' extended textures lie in the atlas.
struct BlockAtlas
{
  std::array<int, 3> Dims = { { 0, 0, 0 } };
  std::vector<HaloLayout> Layouts;
  int StackAxis = 2;
  std::vector<std::array<int, 3>> Origin; ///< per block: its first texel

  std::int64_t NumberOfTexels() const
  {
    return std::int64_t(this->Dims[0]) * this->Dims[1] * this->Dims[2];
  }
  /// The atlas index of block @p b's extended texel index @p e.
  std::int64_t AtlasIndex(std::size_t b, std::int64_t e) const;
};

/// The halo exchange in atlas texels (see the file comment).
struct AtlasGathers
{
  static constexpr int Corners = 8;
  int PerRow = 1;
  int Rows = 0;
  std::vector<float> Index; ///< per atlas texel: gather + 1, or 0
  /// Per atlas texel: the frame + 1 (HaloPlan::Frames) of its ghost gather, 0 elsewhere
  /// (fringe texels included): the coordinate exchange maps coordinates through that frame.
  std::vector<float> Frame;
  std::vector<float> Table; ///< RGBA per corner, Corners * PerRow texels per row
};

/// The atlas of @p plan's layouts stacked along @p axis.
CURVIFLOWKERNELS_EXPORT BlockAtlas StackBlocks(const HaloPlan& plan, int axis);

/// The atlas of @p plan's layouts with the fewest k-layers (then the fewest texels) whose
/// sides are all at most @p maximumSide texels; StackAxis -1 when no stacking fits.
CURVIFLOWKERNELS_EXPORT BlockAtlas LayOutBlockAtlas(const HaloPlan& plan, int maximumSide);

/// Block @p b's extended texture @p ext (@p components per texel) into @p atlas.
CURVIFLOWKERNELS_EXPORT void PackBlock(
  const BlockAtlas& atlas, std::size_t b, const float* ext, int components, float* out);

/// Block @p b's extended texture out of @p atlas into @p ext.
CURVIFLOWKERNELS_EXPORT void UnpackBlock(
  const BlockAtlas& atlas, std::size_t b, const float* in, int components, float* ext);

/// @p plan's gathers in atlas texels, @p perRow gathers per row of the table.
CURVIFLOWKERNELS_EXPORT AtlasGathers AtlasGatherTable(
  const BlockAtlas& atlas, const HaloPlan& plan, int perRow);

/// The CPU twin of the GPU exchange pass: @p in's ghosts refreshed into @p out (both of the
/// atlas's size; every other texel copied).
CURVIFLOWKERNELS_EXPORT void ExchangeAtlas(
  const BlockAtlas& atlas, const AtlasGathers& gathers, const float* in, float* out);

} // namespace curviflow

#endif
