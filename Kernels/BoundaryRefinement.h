// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BoundaryRefinement.h
 * @brief Refinement of the fill of a cross-section of a structured block, with exact C-Space
 * coordinates at the new vertices: the refinement step of BoundarySlicer
 * (BoundarySliceKernel.h).
 *
 * The fill triangles of a cross-section span many cells, and xi is interpolated linearly inside
 * them. BoundaryRefiner::Refine splits, at level l = 1..D, every edge longer than h0 / 2^l in
 * P-Space or longer than k0 / 2^l in C-Space (h0, k0: the longest edge of the fill in each
 * space), and re-triangulates each triangle by its split edges (1 edge: 2 triangles, 2 edges: 3,
 * the quad along its shorter diagonal, 3 edges: 4): long edges halve per level, slivers split
 * across their length first, and a triangle makes at most 4^D triangles.
 *
 * An edge is split at the point that halves its C-Space length (SplitEdge: at most
 * RegulaFalsiSteps regula-falsi steps from the midpoint, kept within [SplitMin, 1 - SplitMin] of
 * the edge): on a grid clustered towards a wall the P-Space midpoint of an edge across the
 * boundary layer would leave most of the cells it crosses on one side. Split points are cached
 * per edge, so both triangles of an edge share them bit-identically (no cracks), and they lie
 * on their edge, so the area is that of the fill at every depth.
 *
 * Every new vertex gets its exact xi by inverting the trilinear map of its cell, found by a
 * short walk from the interpolated xi (else by StructuredCellLocator::Locate) (LocateNear). A
 * point just outside a boundary face (within FaceReach cells: round-off, a curved face bulging
 * between the chords of its triangles) gets the xi of its projection onto the face; a point no
 * cell holds (folded cells) keeps the xi interpolated along its parent edge.
 */
#ifndef BoundaryRefinement_h
#define BoundaryRefinement_h

#include "CSpaceTransformKernel.h"  // for StructuredGrid
#include "CellLocationKernel.h"     // for StructuredCellLocator
#include "CurviFlowKernelsModule.h" // for export macro

#include <glm/glm.hpp>

#include <array>
#include <limits>
#include <vector>

namespace curviflow
{

/// Refine clamps its depth to [0, MaxRefinementDepth].
constexpr int MaxRefinementDepth = 10;

/// SplitEdge's regula falsi: at most this many steps ...
constexpr int RegulaFalsiSteps = 3;
/// ... each kept within [SplitMin, 1 - SplitMin] of the edge ...
constexpr double SplitMin = 0.1;
/// ... and none once the two C-Space halves differ by at most this fraction of the edge.
constexpr double SplitBalance = 0.05;

/// LocateNear projects a point that lies at most this far (in local cell coordinates) outside
/// a boundary face onto the face.
constexpr double FaceReach = 0.1;

/// C-Space coordinates of points of one structured block, and refinement of triangles in it.
class CURVIFLOWKERNELS_EXPORT BoundaryRefiner
{
public:
  /**
   * Prepare for @p grid (points must outlive the refiner; all Dims >= 2): builds a
   * StructuredCellLocator. period[a] > 0 is the period of axis a in node units (Dims[a] - 1), 0
   * for non-periodic axes. False (refiner left empty) when the locator cannot be built.
   */
  bool Build(const StructuredGrid& grid, const double period[3]);

  /// @p v moved by whole periods along the periodic axes to within half a period of @p ref.
  glm::dvec3 Unwrap(glm::dvec3 v, const glm::dvec3& ref) const;

  /**
   * Exact xi of P-Space point @p x, unwrapped towards @p guess: Newton inversion of the
   * trilinear map in the cell of @p guess, walking to neighbouring cells, else
   * StructuredCellLocator::Locate; a point within FaceReach outside a boundary face gets the xi
   * of its projection onto the face. False when no cell holds @p x.
   */
  bool LocateNear(const glm::dvec3& x, const glm::dvec3& guess, glm::dvec3& xi) const;

  /**
   * Split point @p x of the edge (x0, x1) with C-Space ends xi0, xi1 (xi1 unwrapped towards xi0)
   * and its xi: the P-Space midpoint, moved along the edge towards the point that halves the
   * C-Space length. Without a located midpoint, the midpoint with the interpolated xi.
   */
  void SplitEdge(const glm::dvec3& x0, const glm::dvec3& x1, const glm::dvec3& xi0,
    const glm::dvec3& xi1, glm::dvec3& x, glm::dvec3& xi) const;

  /**
   * Refine @p tris (indices into @p X and @p Xi, the P-Space points and their xi) @p depth
   * times (clamped to [0, MaxRefinementDepth]) as described in BoundaryRefinement.h; new points
   * are appended to X and Xi, and @p tris is replaced by the refined triangles, each oriented
   * like its parent. A level that would leave more than @p maxTriangles triangles is not
   * applied (nor any after it; X, Xi and tris stay as the level before). Returns the number of
   * levels left out for that budget (0 when every level asked was applied).
   */
  int Refine(int depth, std::vector<glm::dvec3>& X, std::vector<glm::dvec3>& Xi,
    std::vector<std::array<int, 3>>& tris,
    std::size_t maxTriangles = std::numeric_limits<std::size_t>::max()) const;

private:
  StructuredGrid Grid;
  StructuredCellLocator Locator;
  double Period[3] = { 0.0, 0.0, 0.0 }; ///< node units; 0 for non-periodic axes
};

} // namespace curviflow

#endif
