// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SliceGeometryKernel.h
 * @brief Slice geometry of curvilinear grids for viewport-aligned slicing (no OpenGL).
 *
 * A plane n.x = d cuts a curvilinear cell along the zero set of f = n.x(xi) - d. Each
 * hexahedron (a cell, or a cluster of a x b x c cells that keeps only its corners) is split
 * into the 6 tetrahedra of the Kuhn (Freudenthal) triangulation along its 0-7 diagonal; that
 * triangulation is conforming across neighbouring hexahedra of a structured grid, so the slice
 * triangles of neighbours share their edge points exactly: no cracks, no overlaps. Every
 * vertex carries its P-Space position and its C-Space coordinate xi, interpolated with the
 * same edge parameter; on cell edges both are exact, and for affine grids the whole slice is
 * exact. Folded and degenerate cells give finite (possibly degenerate) triangles.
 */
#ifndef SliceGeometryKernel_h
#define SliceGeometryKernel_h

#include "CSpaceTransformKernel.h"  // for StructuredGrid
#include "CurviFlowKernelsModule.h" // for export macro

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace curviflow
{

/// A hexahedron: corner b has offset bit a of b along axis a.
struct Hexahedron
{
  glm::dvec3 X[8];  ///< P-Space corners
  glm::dvec3 Xi[8]; ///< C-Space corners
};

/// Triangles of one slice: 3 vertices each, position and C-Space coordinate per vertex.
struct SliceTriangles
{
  std::vector<glm::dvec3> X;
  std::vector<glm::dvec3> Xi;
  std::size_t NumberOfTriangles() const { return X.size() / 3; }
  void Clear()
  {
    X.clear();
    Xi.clear();
  }
};

/// Append the slice of @p hex by the plane n.x = d (n need not be normalised).
CURVIFLOWKERNELS_EXPORT void SliceHexahedron(
  const Hexahedron& hex, const glm::dvec3& n, double d, SliceTriangles& out);

/**
 * The hexahedra of @p grid for clusters of @p cluster cells per axis (1 1 1: every cell).
 * Cluster corners are grid nodes; the last cluster along an axis may be smaller. A flat axis
 * (one node) gives hexahedra of zero thickness along it. With @p hiddenCells (one byte per
 * cell, x fastest, nonzero = hidden: blanked or ghost), hidden cells are left out; a cluster
 * is left out when all its cells are hidden.
 */
CURVIFLOWKERNELS_EXPORT std::vector<Hexahedron> GridHexahedra(
  const StructuredGrid& grid, const int cluster[3], const std::uint8_t* hiddenCells = nullptr);

/**
 * Slices of a set of hexahedra by the planes n.x = d[k]: out[k] gets the triangles of plane k.
 * Each hexahedron is sliced only by the planes inside its depth range; hexahedra with a
 * non-zero @p skip flag (optional, one per hexahedron) are left out.
 */
CURVIFLOWKERNELS_EXPORT void SliceHexahedra(const std::vector<Hexahedron>& hexes,
  const glm::dvec3& n, const std::vector<double>& d, std::vector<SliceTriangles>& out,
  const std::uint8_t* skip = nullptr);

/**
 * Bring the C-Space coordinates of triangles into the texture's range along periodic axes:
 * @p period[a] > 0 is the period of axis a in node units (Dims - 1), 0 for a non-periodic
 * axis. A triangle whose coordinates were unwrapped across the seam (spanning
 * xi = m period) is cut there, both x and xi linearly, and each piece is shifted by whole
 * periods into [0, period]. The triangles' union and areas are unchanged.
 */
CURVIFLOWKERNELS_EXPORT void WrapPeriodic(SliceTriangles& t, const double period[3]);

/// Range of n.x over the grid's nodes.
CURVIFLOWKERNELS_EXPORT void DepthRange(
  const StructuredGrid& grid, const glm::dvec3& n, double& lo, double& hi);

/// Sum of the triangles' areas.
CURVIFLOWKERNELS_EXPORT double SliceArea(const SliceTriangles& t);

} // namespace curviflow

#endif
