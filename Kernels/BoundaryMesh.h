// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BoundaryMesh.h
 * @brief The boundary surface of a 3D structured block as a triangle mesh with merged vertices:
 * the surface that BoundarySlicer (BoundarySliceKernel.h) contours.
 *
 * BoundaryMesh::Build takes the 6 faces of the block (the two faces of a periodic axis are a
 * seam, not a boundary, and are skipped) and splits each face quad along the diagonal from its
 * lowest to its highest (i,j,k) corner, the diagonal the Kuhn triangulation of
 * SliceGeometryKernel uses, so that the contour of a plane equals the outline of the per-cell
 * slices. Coincident nodes are merged: the seam plane of a periodic axis is identified with
 * plane 0, and nodes closer than BoundaryMergeTolerance times the bounding-box diagonal are one
 * vertex (collapsed edges, singular axes, cuts). Coincident quads (4 distinct merged vertices,
 * e.g. both sides of a C-grid wake cut or of an O-grid seam not flagged periodic) cancel in
 * pairs, so they leave no slit; triangles with a repeated vertex (collapsed) are dropped, and
 * coincident triangles of opposite orientation cancel in pairs. Triangles of zero area with
 * distinct vertices are kept: they keep the mesh closed.
 */
#ifndef BoundaryMesh_h
#define BoundaryMesh_h

#include "CSpaceTransformKernel.h"  // for StructuredGrid
#include "CurviFlowKernelsModule.h" // for export macro

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace curviflow
{

/// Name of an undirected edge (a, b) with a != b, or of a vertex (a == b): the ids packed,
/// smaller first.
inline std::uint64_t EdgeKey(std::uint32_t a, std::uint32_t b)
{
  if (b < a)
  {
    std::swap(a, b);
  }
  return (std::uint64_t(a) << 32) | b;
}

/// Nodes closer than this times the diagonal of the boundary's bounding box are merged.
constexpr double BoundaryMergeTolerance = 1e-10;

/// A triangle of the boundary mesh.
struct BoundaryTriangle
{
  std::uint32_t V[3]; ///< merged boundary vertices, oriented outward (right-handed grids)
  glm::dvec3 Xi[3];   ///< C-Space coordinates of the corners (their own grid nodes)
};

/// The boundary triangle mesh of one structured block.
struct CURVIFLOWKERNELS_EXPORT BoundaryMesh
{
  std::vector<glm::dvec3> VX;         ///< merged boundary vertices (P-Space)
  std::vector<BoundaryTriangle> Tris; ///< by face axis, side, then row-major quads of the face
  /// Edges not shared by exactly two oppositely oriented triangles: 0 for a closed,
  /// consistently oriented surface.
  std::size_t OpenEdges = 0;

  /**
   * Replace the mesh by the boundary of @p grid. period[a] > 0 makes axis a periodic (it must
   * then be Dims[a] - 1, in node units): its two faces are skipped and its last node plane is
   * identified with plane 0. The Xi of the triangle corners are the indices of their nodes
   * before that identification. False (mesh left empty) for null points or an axis with fewer
   * than 2 nodes.
   */
  bool Build(const StructuredGrid& grid, const double period[3]);
};

} // namespace curviflow

#endif
