// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ReferenceRayCastKernel.h
 * @brief The exact reference picture of a C-Space texture on a curvilinear grid: a ray caster
 * in P-Space that does not approximate the grid (issue 12's reference for every slicing mode).
 *
 * Each pixel's ray is sampled where it crosses the slicer's planes (n.x = d for every plane
 * offset d), so under a parallel camera its samples lie on the same planes as the slices and
 * an image difference isolates a slicing mode's geometric approximation. At every sample the
 * containing cell is found by walking from the previous sample's cell (a Newton inversion of
 * the cell's trilinear map says which neighbour to step to), with a StructuredCellLocator as
 * the fall-back, and the trilinear map is inverted by Newton's method (CellLocationKernel.h)
 * for the exact C-Space coordinate xi. The texture is sampled trilinearly at texel position
 * xi (T - 1) / (N - 1) per axis (clamped to its texels, as the GPU's linear filter; a colour
 * array at the nodes, when given, at xi and classified over its own range for the colour),
 * classified through the slicer's transfer table (TableSize RGBA entries over the scalar range,
 * opacity already corrected for the plane spacing) with the same perspective correction (1 - (1 -
 * a)^(1 / cos theta), theta the ray's angle to the view axis), and composited front to back into
 * premultiplied RGBA. Samples outside every block contribute nothing, so rays that leave and
 * re-enter a non-convex grid, holes and folded cells (which do not invert) are handled sample by
 * sample.
 */
#ifndef ReferenceRayCastKernel_h
#define ReferenceRayCastKernel_h

#include "CSpaceTransformKernel.h"  // for StructuredGrid
#include "CellLocationKernel.h"     // for StructuredCellLocator
#include "CurviFlowKernelsModule.h" // for export macro

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace curviflow
{

/// One block: its grid and the C-Space texture drawn on it.
struct ReferenceBlock
{
  StructuredGrid Grid;
  const float* Texture = nullptr;
  std::array<int, 3> TexDims = { { 1, 1, 1 } };
  /// Optional colour array at the grid's nodes (the slicer's ColorArrayName): the colour comes
  /// from it, the opacity from the texture.
  const float* Color = nullptr;
};

/// The camera and the planes of one picture (model coordinates).
struct ReferenceView
{
  int Width = 0, Height = 0;
  /// Normalised device coordinates (x, y, z in [-1, 1]) to model coordinates relative to
  /// Origin (a point near the grid: far from the model's origin, a matrix with the grid's
  /// large coordinates in it would lose their precision when inverted).
  glm::dmat4 DeviceToModel = glm::dmat4(1.0);
  glm::dvec3 Origin = glm::dvec3(0.0);
  glm::dvec3 Normal = glm::dvec3(0.0, 0.0, 1.0);    ///< of the planes
  std::vector<double> Planes;                       ///< offsets n.x of the planes
  glm::dvec3 ViewAxis = glm::dvec3(0.0, 0.0, -1.0); ///< unit, model coordinates
  bool Perspective = false;
  /// Per pixel (row-major from the bottom), the normalised device depth in [-1, 1] where an
  /// opaque surface ends the ray (nullptr: none).
  const float* Depth = nullptr;
};

/// The classification: TableSize RGBA entries over [Lo, Hi] of the texture's values.
struct ReferenceTransfer
{
  const float* Table = nullptr;
  int TableSize = 0;
  double Lo = 0.0, Hi = 1.0;
  /// The colour's range when the blocks carry a colour array (the table's colours span it).
  double ColorLo = 0.0, ColorHi = 1.0;
};

/// What a picture cost.
struct ReferenceStatistics
{
  std::int64_t Samples = 0;  ///< inside a cell
  std::int64_t Walks = 0;    ///< found by walking from the previous sample
  std::int64_t Searches = 0; ///< found by the locator
};

/// The blocks with their locators, built once per grid.
class CURVIFLOWKERNELS_EXPORT ReferenceRayCaster
{
public:
  /// False when a block is not a 3D grid with a texture of at least one texel per axis.
  bool SetBlocks(const std::vector<ReferenceBlock>& blocks);

  /**
   * The premultiplied RGBA picture (4 floats per pixel, row-major from the bottom) of @p view
   * classified by @p transfer.
   */
  ReferenceStatistics Render(
    const ReferenceView& view, const ReferenceTransfer& transfer, std::vector<float>& rgba) const;

  /// The C-Space coordinate of model point @p x in block @p block, walking from @p cell (the
  /// lower corner of the cell of the last sample, updated), else searching every block.
  /// False outside every block. @p walked says how it was found.
  bool Locate(
    const glm::dvec3& x, int& block, std::array<int, 3>& cell, glm::dvec3& xi, bool& walked) const;

  /// Trilinear sample of block @p b's texture (or, with @p color, its colour array) at C-Space
  /// coordinate @p xi.
  float Sample(std::size_t b, const glm::dvec3& xi, bool color = false) const;

private:
  bool Walk(const glm::dvec3& x, std::size_t b, std::array<int, 3>& cell, glm::dvec3& xi) const;
  std::vector<ReferenceBlock> Blocks;
  std::vector<std::unique_ptr<StructuredCellLocator>> Locators;
  std::vector<std::array<glm::dvec3, 2>> Bounds;
};

} // namespace curviflow

#endif
