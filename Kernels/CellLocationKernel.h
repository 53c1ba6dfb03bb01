// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CellLocationKernel.h
 * @brief P-Space -> C-Space for points: locate a physical point in a curvilinear grid and
 * invert the trilinear map of its cell by Newton iteration, giving its C-Space coordinate
 * xi = cell + local. Plain C++ (no VTK); used to seed dye given in P-Space.
 */
#ifndef CellLocationKernel_h
#define CellLocationKernel_h

#include "CSpaceTransformKernel.h"  // for StructuredGrid
#include "CurviFlowKernelsModule.h" // for export macro

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace curviflow
{

/// Trilinear map of a hexahedron with corners c[b] (bit a of b = offset along axis a).
CURVIFLOWKERNELS_EXPORT glm::dvec3 TrilinearPoint(const glm::dvec3 c[8], const glm::dvec3& r);

/// Jacobian d TrilinearPoint / d r of a hexahedron with corners c at local coordinate r.
CURVIFLOWKERNELS_EXPORT glm::dmat3 TrilinearJacobian(const glm::dvec3 c[8], const glm::dvec3& r);

/**
 * Newton inversion of the trilinear map: find r with TrilinearPoint(c, r) = x. Converges to
 * |x(r) - x| <= tolerance * (cell diameter). True when converged with r inside the unit cube
 * (within 1e-6); @p r holds the last iterate either way. Works relative to the first corner,
 * so that the tolerance holds far from the origin too.
 */
CURVIFLOWKERNELS_EXPORT bool InvertTrilinear(
  const glm::dvec3 c[8], const glm::dvec3& x, glm::dvec3& r, double tolerance = 1e-12);

/**
 * Locates points in a 3D structured grid: cells are binned by their bounding boxes, and a
 * point is inverted in the candidate cells of its bin (folded or degenerate cells that do not
 * converge are skipped).
 */
class CURVIFLOWKERNELS_EXPORT StructuredCellLocator
{
public:
  /// Build the bins for @p grid (whose points must outlive the locator). 2D and 1D grids are
  /// not supported (Build returns false).
  bool Build(const StructuredGrid& grid);

  /// C-Space coordinate of @p x, or false when @p x lies outside every cell.
  bool Locate(const glm::dvec3& x, glm::dvec3& xi) const;

private:
  void CellCorners(std::int64_t cell, glm::dvec3 c[8]) const;
  StructuredGrid Grid;
  glm::dvec3 Lo = glm::dvec3(0.0), BinSize = glm::dvec3(1.0);
  int Bins[3] = { 1, 1, 1 };
  std::vector<std::int64_t> Offsets; ///< CSR offsets into Cells, per bin
  std::vector<std::int64_t> Cells;
};

} // namespace curviflow

#endif
