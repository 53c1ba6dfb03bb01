// SPDX-License-Identifier: BSD-3-Clause
/**
 * Texture sizes from the screen: how many C-Space texels per cell the image can show.
 *
 * A cell whose edge along index axis a covers p pixels on the screen shows at most p
 * texels along a; the C-Space texture therefore needs about p / PixelsPerTexel texels per
 * cell along a (a sampling factor f_a), never fewer than one per node. All blocks of a
 * scene share one memory budget: when the textures asked for exceed it, the factors are
 * scaled down together (each kept >= 1) until they fit.
 */
#ifndef TextureSizeKernel_h
#define TextureSizeKernel_h

#include "CurviFlowKernelsModule.h" // for export macro

#include <array>
#include <cstdint>
#include <vector>

namespace curviflow
{

/// A view: P-Space to normalised device coordinates (a row-major 4x4 matrix, as
/// vtkCamera::GetCompositeProjectionTransformMatrix gives) and the viewport in pixels.
struct ScreenView
{
  double WorldToDevice[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  int Width = 0;
  int Height = 0;
};

/// Projected edge lengths of a set of grids, per index axis, in pixels.
struct ProjectedEdges
{
  std::array<std::vector<float>, 3> Pixels;

  /**
   * Adds the edges of a grid of @p dims nodes (@p xyz: 3 doubles per node, i fastest) whose
   * both ends lie in front of the camera and inside the viewport; edges of axes one node
   * thick do not exist.
   */
  CURVIFLOWKERNELS_EXPORT void Add(const double* xyz, const int dims[3], const ScreenView& view);

  /// The @p fraction quantile (in [0, 1]) of the lengths along each axis; 0 for an axis
  /// with no visible edge.
  CURVIFLOWKERNELS_EXPORT std::array<double, 3> Quantile(double fraction) const;
};

/// What a texture size costs and why it was chosen.
struct TextureSizing
{
  std::array<double, 3> Factors = { { 1.0, 1.0, 1.0 } }; ///< texels per cell, per axis
  std::int64_t Texels = 0;                               ///< over all blocks
  bool Limited = false; ///< the factors the screen asks for were scaled down to fit
};

/// Texels of a grid of @p nodes at @p factors: prod_a (round(f_a (N_a - 1)) + 1).
CURVIFLOWKERNELS_EXPORT std::int64_t TexelsAt(
  const std::array<int, 3>& nodes, const std::array<double, 3>& factors);

/**
 * Sampling factors for blocks of @p nodes each, from the screen's pixels per cell
 * @p pixelsPerCell: f_a = clamp(pixelsPerCell_a / pixelsPerTexel, 1, maxFactor) (1 on an
 * axis with no visible edge), then, while the blocks together would hold more than
 * @p maxTexels texels, f_a <- max(1, s f_a) with the largest s in (0, 1] that fits (to
 * within a thousandth). Factors stay 1 when even one texel per node exceeds @p maxTexels;
 * the caller compares Texels against its limit to refuse that.
 */
CURVIFLOWKERNELS_EXPORT TextureSizing SizeTextures(const std::vector<std::array<int, 3>>& nodes,
  const std::array<double, 3>& pixelsPerCell, double pixelsPerTexel, double maxFactor,
  std::int64_t maxTexels);

} // namespace curviflow

#endif
