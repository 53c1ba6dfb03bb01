// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BoundarySliceKernel.h
 * @brief "BoundarySubdivision" slicing (no OpenGL): cross-sections of a structured block from
 * its boundary surface only, filled and refined, with exact C-Space coordinates inside.
 *
 * Instead of cutting every cell (SliceGeometryKernel), a plane n.x = d cuts only the boundary
 * surface of the block:
 *
 * 1. Boundary mesh (Build; BoundaryMesh.h). The faces of the block (not the two seam faces of a
 *    periodic axis) as triangles along the diagonals of the Kuhn triangulation of
 *    SliceGeometryKernel, so that the contour of a plane equals the outline of the per-cell
 *    slices; coincident nodes are merged, collapsed triangles dropped, and coincident faces (a
 *    C-grid wake cut, an O-grid seam not flagged periodic) cancel in pairs, so they leave no slit.
 * 2. Contour (per plane). Boundary triangles whose depth range contains d (min < d <= max) are
 *    cut like SliceHexahedron cuts tetrahedra (f = n.x - d, f == 0 counts as positive); a cut
 *    point is named by its boundary edge (or by its vertex when that vertex lies on the plane),
 *    so the segments chain exactly into closed loops. x and xi are interpolated with the same
 *    edge parameter (xi exact on the edges, as in the per-cell slices). Chains that do not
 *    close (open or non-manifold boundary) are dropped and counted
 *    (BoundarySliceStatistics::DroppedLoops).
 * 3. Fill (FillPlanarLoops, PlanarPolygonFill.h). The loops are triangulated in plane
 *    coordinates without new points: the nesting of the loops makes holes (the fin of the blunt
 *    fin, the core of an annulus), holes are bridged into their outer loop, the polygons
 *    ear-clipped with exact orientation tests and made constrained Delaunay. Where that fill
 *    does not cover the loops' area to FillExactTolerance (loops that intersect themselves:
 *    folded boundaries), vtkContourTriangulator is tried too and the better cover kept;
 *    BoundarySliceStatistics::FailedFills counts the planes where neither covers the loops to
 *    FillCoverTolerance.
 * 4. Refinement to depth D (BoundaryRefiner::Refine, BoundaryRefinement.h). Fill triangles span
 *    many cells, and xi is interpolated linearly inside them: each level halves the edges longer
 *    than the fill's longest edge / 2^level in P-Space or in C-Space, splitting them where their
 *    C-Space length halves, and every new vertex gets its exact xi by inverting the trilinear
 *    map of its cell. Split points are shared by both triangles of an edge (no cracks) and lie
 *    on it, so the area is that of the fill at every depth.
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

#include "BoundaryMesh.h"           // for BoundaryMesh
#include "BoundaryRefinement.h"     // for BoundaryRefiner
#include "CSpaceTransformKernel.h"  // for StructuredGrid
#include "CurviFlowKernelsModule.h" // for export macro
#include "SliceGeometryKernel.h"    // for SliceTriangles

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace curviflow
{

/// What the slices of BoundarySlicer::Slice or SliceAll left out, summed over their planes.
struct BoundarySliceStatistics
{
  /// Contour chains that did not close (open or non-manifold boundary) and were dropped.
  long long DroppedLoops = 0;
  /// Planes whose fill does not cover their loops' area to FillCoverTolerance
  /// (PlanarPolygonFill.h; self-intersecting loops of folded boundaries).
  long long FailedFills = 0;
  /// Planes refined fewer times than asked: their next level would have exceeded the
  /// per-plane triangle budget.
  long long ShallowPlanes = 0;

  BoundarySliceStatistics& operator+=(const BoundarySliceStatistics& o)
  {
    this->DroppedLoops += o.DroppedLoops;
    this->FailedFills += o.FailedFills;
    this->ShallowPlanes += o.ShallowPlanes;
    return *this;
  }
};

/// Cross-sections of one 3D structured block by planes, from its boundary surface only. The
/// const methods change nothing (statistics are returned): concurrent calls on one slicer are
/// safe.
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
   * holes), then refined @p depth times (clamped to [0, MaxRefinementDepth]); every vertex
   * carries its P-Space point and its C-Space coordinate xi (unwrapped per triangle along
   * periodic axes). The refinement stops at the last level that leaves at most
   * @p maxTriangles triangles (BoundaryRefiner::Refine). Returns the plane's dropped loops,
   * failed fill and shallow refinement (all 0 when not built).
   */
  BoundarySliceStatistics Slice(const glm::dvec3& n, double d, int depth, SliceTriangles& out,
    std::size_t maxTriangles = std::numeric_limits<std::size_t>::max()) const;

  /**
   * All planes; out[k] gets plane k (out is resized to d.size() and cleared). Parallel over the
   * planes with vtkSMPTools; each boundary triangle is tested only by the planes inside its
   * depth range. The result equals plane-by-plane Slice calls, and so do the returned
   * statistics, summed over the planes.
   */
  BoundarySliceStatistics SliceAll(const glm::dvec3& n, const std::vector<double>& d, int depth,
    std::vector<SliceTriangles>& out,
    std::size_t maxTriangles = std::numeric_limits<std::size_t>::max()) const;

  /**
   * The closed contour loops of plane n.x = d (P-Space points in order, without repeating the
   * first), oriented so that outer loops turn counter-clockwise about n and holes clockwise
   * (for a consistently oriented boundary). Returns the number of dropped (unclosed) chains.
   * Loops of fewer than 3 points (zero area) are left out.
   */
  int Contours(const glm::dvec3& n, double d, std::vector<std::vector<glm::dvec3>>& loops) const;

  /// Triangles and (merged) vertices of the boundary mesh.
  std::size_t NumberOfBoundaryTriangles() const { return this->Mesh.Tris.size(); }
  std::size_t NumberOfBoundaryVertices() const { return this->Mesh.VX.size(); }
  /// Edges of the boundary mesh not shared by exactly two oppositely oriented triangles: 0 for
  /// a closed, consistently oriented surface.
  std::size_t NumberOfOpenEdges() const { return this->Mesh.OpenEdges; }

private:
  void Depths(const glm::dvec3& n, std::vector<double>& g) const;
  BoundarySliceStatistics SliceWith(const glm::dvec3& n, double d, int depth,
    const std::vector<double>& g, const std::uint32_t* candidates, std::size_t count,
    SliceTriangles& out, std::size_t maxTriangles) const;

  bool Built = false;
  BoundaryMesh Mesh;
  BoundaryRefiner Refiner;
};

} // namespace curviflow

#endif
