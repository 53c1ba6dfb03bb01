// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SliceCullingKernel.h
 * @brief What a frame of slicing can leave out: hexahedra (cells or clusters) outside the
 * view frustum, and hexahedra whose texture values the opacity transfer function maps to zero
 * (empty-space skipping). Both are conservative: a hexahedron is left out only when none of
 * its fragments can be visible. Plain C++.
 */
#ifndef SliceCullingKernel_h
#define SliceCullingKernel_h

#include "CurviFlowKernelsModule.h" // for export macro
#include "SliceGeometryKernel.h"    // for Hexahedron

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace curviflow
{

/// True when all eight corners of @p hex lie outside one of the @p planes (a, b, c, d each,
/// a x + b y + c z + d >= 0 inside; model coordinates).
CURVIFLOWKERNELS_EXPORT bool OutsidePlanes(
  const Hexahedron& hex, const std::vector<std::array<double, 4>>& planes);

/// Minimum and maximum of a block's texture over bricks of BrickTexels^3 texels.
class CURVIFLOWKERNELS_EXPORT ValueBricks
{
public:
  static constexpr int BrickTexels = 4;
  /// Build from @p values (one per texel of @p dims texels, i fastest); non-finite values
  /// make their brick's range infinite (never skipped).
  void Build(const float* values, const std::array<int, 3>& dims);
  /// The range over texels lo..hi (inclusive, clamped to the texture).
  void Range(
    const std::array<int, 3>& lo, const std::array<int, 3>& hi, double& min, double& max) const;
  const std::array<int, 3>& TexelDims() const { return this->Dims; }

private:
  std::array<int, 3> Dims = { { 0, 0, 0 } };
  std::array<int, 3> Bricks = { { 0, 0, 0 } };
  std::vector<float> Min, Max;
};

/**
 * The texels the fragments of @p hex sample: the box of its corners' C-Space coordinates
 * (node units of a block of @p nodes nodes and @p texels texels per axis) in texels,
 * widened by @p margin texels (1 for the trilinear stencil, more when samples lie beyond the
 * slice, as pre-integration's back sample does).
 */
CURVIFLOWKERNELS_EXPORT void TexelBox(const Hexahedron& hex, const std::array<int, 3>& nodes,
  const std::array<int, 3>& texels, int margin, std::array<int, 3>& lo, std::array<int, 3>& hi);

/// The most texels per unit of P-Space length along any of @p hex's twelve edges (a block of
/// @p nodes nodes and @p texels texels per axis).
CURVIFLOWKERNELS_EXPORT double TexelsPerLength(
  const Hexahedron& hex, const std::array<int, 3>& nodes, const std::array<int, 3>& texels);

/**
 * The most texel steps along any texture axis per unit of P-Space length along the unit
 * direction @p n within @p hex (a block of @p nodes nodes and @p texels texels per axis), from
 * the Jacobian of its corner 0 (its three edges there): max_a |(J^-1 n)_a| in texels. Infinity
 * for a degenerate corner. Slices spaced by 1 / (2 times the largest over a grid) sample every
 * texel along the view twice: more cannot show more of the texture.
 */
CURVIFLOWKERNELS_EXPORT double TexelsPerDepth(const Hexahedron& hex, const glm::dvec3& n,
  const std::array<int, 3>& nodes, const std::array<int, 3>& texels);

/**
 * Whether the piecewise-linear function through @p points ((x, y), x ascending) is zero on
 * all of [a, b]; outside its points it takes the end values when @p clamping, else 0 (as
 * vtkPiecewiseFunction does).
 */
CURVIFLOWKERNELS_EXPORT bool ZeroOver(
  const std::vector<std::pair<double, double>>& points, bool clamping, double a, double b);

} // namespace curviflow

#endif
