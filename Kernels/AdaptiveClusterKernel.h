// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AdaptiveClusterKernel.h
 * @brief Error-bounded adaptive clusters for the slice mapper's ADAPTIVE mode: the grid's
 * cells merged into as few hexahedra as keep every grid node within τ pixels on screen of
 * where its hexahedron draws it.
 *
 * A partition is the tensor product of one list of breakpoints per axis (node indices,
 * first 0, last Dims - 1): cluster (a, b, c) spans nodes [I[a], I[a+1]] x [J[b], J[b+1]] x
 * [K[c], K[c+1]] and is sliced as one hexahedron through its eight corner nodes (the Kuhn
 * triangulation of SliceGeometryKernel.h). Two neighbouring clusters share a whole face with
 * the same four corners, so their slices meet without crack or overlap whatever their sizes
 * (a cluster's face is never split by smaller neighbours: the partition is conforming by
 * construction); the price is that a split runs through the whole slab of clusters.
 *
 * The bound. A cluster draws the texture at index position ξ at the piecewise-linear (Kuhn)
 * interpolation of its corners at ξ, whereas per-cell slicing draws a node at the node itself
 * and a point inside a cell by that cell's Kuhn interpolation. The deviation of a point is
 * the screen distance between the two drawings, in pixels (ScreenProjection); a cluster's
 * deviation is the largest over its nodes and two sample points in every cell (in two of its
 * tetrahedra, off the 0-7 diagonal, where nested Kuhn triangulations agree). AdaptiveBreaks
 * refines until every cluster's deviation is at most τ: the texture at every grid node and
 * sample point is drawn within τ pixels of where per-cell slicing draws it (texture coordinates are
 * affine in the index, so this is the texture's displacement as well as the geometry's).
 * Elsewhere the two drawings differ by interpolations of those deviations.
 */
#ifndef AdaptiveClusterKernel_h
#define AdaptiveClusterKernel_h

#include "CSpaceTransformKernel.h"  // for StructuredGrid
#include "CurviFlowKernelsModule.h" // for export macro
#include "SliceGeometryKernel.h"    // for Hexahedron

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace curviflow
{

/// Breakpoints (node indices) per axis of a tensor-product partition into clusters.
struct ClusterBreaks
{
  std::vector<int> Nodes[3];
  std::int64_t NumberOfClusters() const
  {
    return std::int64_t(this->Nodes[0].size() - 1) * std::int64_t(this->Nodes[1].size() - 1) *
      std::int64_t(this->Nodes[2].size() - 1);
  }
};

/// P-Space to screen pixels: a model-to-clip matrix (column-major, GLM's) and the viewport.
struct ScreenProjection
{
  glm::dmat4 ModelToClip = glm::dmat4(1.0);
  double Width = 1.0;  ///< pixels
  double Height = 1.0; ///< pixels
  /// The pixel position of @p x; false when @p x lies behind the eye (w <= 0).
  bool ToPixels(const glm::dvec3& x, glm::dvec2& pixel) const;
};

/// Breaks every @p cluster cells along each axis (the last cluster may be smaller); a flat
/// axis has the single interval [0, 0].
CURVIFLOWKERNELS_EXPORT ClusterBreaks UniformBreaks(
  const StructuredGrid& grid, const int cluster[3]);

/**
 * Largest screen deviation, in pixels, of the nodes and cell samples of the cluster spanning
 * nodes [@p lo, @p hi] between per-cell slicing's drawing and the Kuhn interpolation of the
 * cluster's corners (see the file comment). Points behind the eye are left out.
 */
CURVIFLOWKERNELS_EXPORT double ClusterDeviation(
  const StructuredGrid& grid, const int lo[3], const int hi[3], const ScreenProjection& view);

/// What AdaptiveBreaks found.
struct AdaptiveStatistics
{
  std::int64_t Clusters = 0;
  int Passes = 0;
  double LargestDeviation = 0.0; ///< over the final clusters, pixels (<= τ)
};

/**
 * The coarsest tensor-product partition found by refinement from one cluster per block: while
 * some cluster deviates by more than @p tau pixels (or holds some, but not all, hidden cells:
 * @p hiddenCells, one byte per cell, x fastest, nonzero = hidden), one of its intervals is
 * halved: the one along whose cluster edges the nodes deviate most from a straight edge, else
 * the longest. Ends with every cluster within @p tau (single cells deviate by 0). @p tau must
 * be positive and finite.
 */
CURVIFLOWKERNELS_EXPORT ClusterBreaks AdaptiveBreaks(const StructuredGrid& grid,
  const ScreenProjection& view, double tau, const std::uint8_t* hiddenCells = nullptr,
  AdaptiveStatistics* statistics = nullptr);

/// The hexahedra of @p breaks' clusters (corners at grid nodes, C-Space corners their
/// indices); clusters whose cells are all hidden are left out (as GridHexahedra).
CURVIFLOWKERNELS_EXPORT std::vector<Hexahedron> PartitionHexahedra(const StructuredGrid& grid,
  const ClusterBreaks& breaks, const std::uint8_t* hiddenCells = nullptr);

} // namespace curviflow

#endif
