// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BoundarySliceKernel.h
 * @brief "BoundarySubdivision" slicing (no OpenGL): cross-sections of a structured block from
 * its boundary surface only, filled and refined, with exact C-Space coordinates inside.
 *
 * Instead of cutting every cell (SliceGeometryKernel), a plane n.x = d cuts only the boundary
 * surface of the block:
 *
 * 1. Boundary mesh (Build). The 6 faces of the block (the two faces of a periodic axis are a
 *    seam, not a boundary, and are skipped); each face quad is split along the diagonal from
 *    its lowest to its highest (i,j,k) corner, the diagonal the Kuhn triangulation of
 *    SliceGeometryKernel uses, so the contour of a plane equals the outline of the per-cell
 *    slices. Coincident nodes are merged (the seam plane of a periodic axis is identified with
 *    plane 0; nodes closer than 1e-10 of the bounding-box diagonal are one vertex: collapsed
 *    edges, singular axes, cuts). Triangles with a repeated vertex (collapsed) are dropped, and
 *    coincident faces (a C-grid wake cut, an O-grid seam not flagged periodic) cancel in pairs,
 *    so they leave no slit. Triangles of zero area with distinct vertices are kept: they keep
 *    the mesh closed.
 * 2. Contour (per plane). Boundary triangles whose depth range contains d (min < d <= max) are
 *    cut like SliceHexahedron cuts tetrahedra (f = n.x - d, f == 0 counts as positive); a cut
 *    point is named by its boundary edge (or by its vertex when that vertex lies on the plane),
 *    so the segments chain exactly into closed loops. x and xi are interpolated with the same
 *    edge parameter (xi exact on the edges, as in the per-cell slices). Chains that do not
 *    close (open or non-manifold boundary) are dropped and counted (DroppedLoops).
 * 3. Fill. The loops are triangulated in plane coordinates with holes: the nesting depth of a
 *    loop (how many others contain it) makes it an outer boundary or a hole of the innermost
 *    loop around it (the fin of the blunt fin, the core of an annulus); holes are bridged into
 *    their outer loop (Eberly), the polygons ear-clipped best-shaped ear first with exact
 *    orientation tests, and Lawson flips make the result constrained Delaunay (no new points,
 *    loop edges kept). The fill covers exactly the loops' area (checked; to 1e-14 on the blunt
 *    fin, combustor and LOX post data). Where it does not (loops that intersect themselves:
 *    folded boundaries) vtkContourTriangulator is tried too and the better cover kept;
 *    FailedFills counts planes where neither covers the loops to 1e-9.
 * 4. Refinement to depth D. Fill triangles span many cells, and xi is interpolated linearly
 *    inside them. Level l = 1..D splits every edge longer than h0 / 2^l in P-Space or longer
 *    than k0 / 2^l in C-Space (h0, k0: the longest edge of the fill in each space), and
 *    re-triangulates each triangle by its split edges (1 edge: 2 triangles, 2 edges: 3, the
 *    quad along its shorter diagonal, 3 edges: 4): long edges halve per level,
 *    slivers split across their length first, and a triangle makes at most 4^D triangles. An
 *    edge is split at the point that halves its C-Space length (at most 3 regula-falsi steps
 *    from the midpoint, kept within [0.1, 0.9] of the edge): on a grid clustered towards a wall
 *    the P-Space midpoint of an edge across the boundary layer would leave most cells on one
 *    side (on the blunt fin, at depth 3 the largest centroid xi error falls from 7-9 cells to
 *    1.1-1.8 for 10-60 % more triangles).
 *    Split points are cached per edge, so both triangles of an edge share them bit-identically
 *    (no cracks), and they lie on their edge, so the area is that of the fill at every depth.
 *    Every new vertex gets its exact xi by inverting the trilinear map of its cell, found by a
 *    short walk from the interpolated xi (else by StructuredCellLocator::Locate). A point just
 *    outside a boundary face (within 0.1 cell: round-off, a curved face bulging between the
 *    chords of its triangles) gets the xi of its projection onto the face; a point no cell
 *    holds (folded cells) keeps the xi interpolated along its parent edge.
 * 5. Periodic axes. Within each output triangle xi is unwrapped along periodic axes (period
 *    Dims[a] - 1 node units) so that its vertices differ by less than half a period; values may
 *    fall outside [0, Dims[a] - 1], and the renderer wraps them (repeat along that axis).
 *
 * Degenerate, folded and collapsed cells, planes through nodes or missing the block, and depth 0
 * give finite (possibly empty) output. Blanked nodes (StructuredGrid::NodeFlags) are not holes
 * here: the boundary is that of the index box.
 */
#ifndef BoundarySliceKernel_h
#define BoundarySliceKernel_h

#include "CSpaceTransformKernel.h"    // for StructuredGrid
#include "CellLocationKernel.h"       // for StructuredCellLocator
#include "CurviFlowKernelsModule.h" // for export macro
#include "SliceGeometryKernel.h"      // for SliceTriangles

#include <glm/glm.hpp>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace curviflow
{

/// Cross-sections of one 3D structured block by planes, from its boundary surface only.
class CURVIFLOWKERNELS_EXPORT BoundarySlicer
{
public:
  /**
   * Prepare for @p grid (points must outlive the slicer; all Dims >= 2). Faces on axes with
   * grid.Periodic[a] set (and Dims[a] >= 3) are interior (seam) and skipped. Builds the boundary
   * triangle mesh and a StructuredCellLocator. Returns false (with nothing built) for grids it
   * cannot handle (null points, a flat axis).
   */
  bool Build(const StructuredGrid& grid);

  /// True after a successful Build.
  bool IsBuilt() const { return this->Built; }

  /**
   * Triangles of the cross-section by plane n.x = d (n need not be normalised) appended to
   * @p out: the boundary contour loops of the block in that plane, filled (inner loops are
   * holes), then refined @p depth times (clamped to [0, 10]); every vertex carries its P-Space
   * point and its C-Space coordinate xi (unwrapped per triangle along periodic axes). Thread-safe;
   * adds its dropped loops to the DroppedLoops() counter.
   */
  void Slice(const glm::dvec3& n, double d, int depth, SliceTriangles& out) const;

  /**
   * All planes; out[k] gets plane k (out is resized to d.size() and cleared). Parallel over the
   * planes with vtkSMPTools; each boundary triangle is tested only by the planes inside its
   * depth range. Resets the counters first. The result equals plane-by-plane Slice calls.
   */
  void SliceAll(const glm::dvec3& n, const std::vector<double>& d, int depth,
    std::vector<SliceTriangles>& out) const;

  /// Contour loops that could not be closed and were dropped, summed over the last SliceAll
  /// (plus any Slice calls since).
  long long DroppedLoops() const { return this->Dropped.Value.load(); }

  /// Planes whose fill does not cover their loops' area to 1e-9 (self-intersecting loops of
  /// folded boundaries), counted like DroppedLoops.
  long long FailedFills() const { return this->Failed.Value.load(); }

  /**
   * The closed contour loops of plane n.x = d (P-Space points in order, without repeating the
   * first), oriented so that outer loops turn counter-clockwise about n and holes clockwise
   * (for a consistently oriented boundary). Returns the number of dropped (unclosed) chains.
   * Loops of fewer than 3 points (zero area) are left out.
   */
  int Contours(const glm::dvec3& n, double d, std::vector<std::vector<glm::dvec3>>& loops) const;

  /// Triangles and (merged) vertices of the boundary mesh.
  std::size_t NumberOfBoundaryTriangles() const { return this->Tris.size(); }
  std::size_t NumberOfBoundaryVertices() const { return this->VX.size(); }
  /// Edges of the boundary mesh not shared by exactly two oppositely oriented triangles: 0 for
  /// a closed, consistently oriented surface.
  std::size_t NumberOfOpenEdges() const { return this->OpenEdges; }

private:
  struct BoundaryTriangle
  {
    std::uint32_t V[3]; ///< merged boundary vertices, oriented outward (right-handed grids)
    glm::dvec3 Xi[3];   ///< C-Space coordinates of the corners (their own grid nodes)
  };
  struct Contour; // per-plane work, defined in the .cxx
  struct Counter
  {
    std::atomic<long long> Value{ 0 };
    Counter() = default;
    Counter(const Counter& o)
      : Value(o.Value.load())
    {
    }
    Counter& operator=(const Counter& o)
    {
      this->Value = o.Value.load();
      return *this;
    }
  };

  void Depths(const glm::dvec3& n, std::vector<double>& g) const;
  void BuildContour(double d, const std::vector<double>& g, const std::uint32_t* candidates,
    std::size_t count, Contour& c) const;
  void SliceWith(const glm::dvec3& n, double d, int depth, const std::vector<double>& g,
    const std::uint32_t* candidates, std::size_t count, SliceTriangles& out) const;
  void SplitEdge(const glm::dvec3& x0, const glm::dvec3& x1, const glm::dvec3& xi0,
    const glm::dvec3& xi1, glm::dvec3& x, glm::dvec3& xi) const;
  bool LocateNear(const glm::dvec3& x, const glm::dvec3& guess, glm::dvec3& xi) const;
  glm::dvec3 Unwrap(glm::dvec3 v, const glm::dvec3& ref) const;

  bool Built = false;
  StructuredGrid Grid;
  StructuredCellLocator Locator;
  double Period[3] = { 0.0, 0.0, 0.0 }; ///< node units; 0 for non-periodic axes
  std::vector<glm::dvec3> VX;           ///< merged boundary vertices
  std::vector<BoundaryTriangle> Tris;
  std::size_t OpenEdges = 0;
  mutable Counter Dropped, Failed;
};

} // namespace curviflow

#endif
