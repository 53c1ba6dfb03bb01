// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CSpaceTransformKernel.h
 * @brief Plain numerical kernels of the P-Space -> C-Space transformation.
 *
 * Everything here works on flat arrays (x fastest, then y, then z, as VTK stores structured
 * data) and GLM types; nothing depends on the VTK pipeline, so the kernels are tested alone
 * and reused by the CPU and GPU paths. Work is split into index ranges [begin, end) so that a
 * caller can run them in parallel (vtkCToCSpaceResample uses vtkSMPTools).
 *
 * Conventions (see README "C-Space conventions"):
 * - C-Space coordinate xi = (i, j, k) in node-index units; M = dx/dxi, columns = derivatives
 *   along i, j, k; C-Space velocity u = M^-1 v (index units per time unit).
 * - Texture of T texels along an axis of N nodes: texel t sits at xi = t (N-1)/(T-1), so node
 *   0 is the first texel centre and node N-1 the last. Normalised texture coordinate
 *   s = (xi (T-1)/(N-1) + 0.5) / T and velocity in texture units = u (T-1) / ((N-1) T).
 *   A periodic axis keeps the duplicated seam texel (texel T-1 == texel 0), exactly as the
 *   grid keeps its duplicated seam plane; its period is T-1 texels.
 * - Flat axes (N == 1, 2D flows) have T == 1, xi == 0, and zero texture velocity.
 */
#ifndef CSpaceTransformKernel_h
#define CSpaceTransformKernel_h

#include "CurviFlowKernelsModule.h" // for export macro

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace curviflow
{

/// Per-node flags (bits), produced by the node transform.
enum NodeFlag : std::uint8_t
{
  NodeBlanked = 1,     ///< hole (IBlank 0 or hidden point): no valid data
  NodeRegularised = 2, ///< singular Jacobian: regularised inverse used
  NodeSanitised = 4    ///< non-finite velocity replaced (node treated as a hole)
};

/// Per-cell flags (bits), produced by the cell classification.
enum CellFlag : std::uint8_t
{
  CellFolded = 1,     ///< a corner Jacobian has the opposite sign of the grid's orientation
  CellDegenerate = 2, ///< a corner Jacobian vanishes (zero-length edge, collapsed face)
  CellHidden = 4      ///< hidden by a ghost array (vtkGhostType HIDDENCELL)
};

/// Per-texel quality flags (bits) of the output image.
enum TexelFlag : std::uint8_t
{
  TexelBlanked = 1,     ///< touches a hole node or lies in a hidden cell: invalid
  TexelRegularised = 2, ///< interpolates a regularised (singular) node
  TexelFolded = 4,      ///< lies in a folded cell
  TexelDegenerate = 8,  ///< lies in a degenerate cell
  TexelSanitised = 16   ///< touches a node whose non-finite velocity was replaced: invalid
};

/// A structured grid of nodes: dimensions and node coordinates (3 doubles per node).
struct StructuredGrid
{
  int Dims[3] = { 0, 0, 0 };
  const double* Points = nullptr;
  /// Optional per-node flags (NodeFlag); nodes with NodeBlanked|NodeSanitised are skipped by
  /// the finite differences.
  const std::uint8_t* NodeFlags = nullptr;
  /// Axes that wrap (first and last planes coincide).
  bool Periodic[3] = { false, false, false };
  /// Unit normal used as the Jacobian column of a flat axis when exactly one axis is flat.
  glm::dvec3 FlatNormal = glm::dvec3(0.0, 0.0, 1.0);
  /**
   * Optional ghost layers beyond the faces (imin, imax, jmin, ...; nullptr: none): for face f
   * of axis a, 3 coordinates per node of the face, at FaceIndex(a, i, j, k), of the node one
   * step beyond it (a neighbouring block's, across an interface); non-finite where there is
   * none. A face node with a ghost takes the central difference along a.
   */
  const double* Ghost[6] = { nullptr, nullptr, nullptr, nullptr, nullptr, nullptr };
  std::int64_t FaceIndex(int axis, const int ijk[3]) const
  {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    return ijk[u] + static_cast<std::int64_t>(Dims[u]) * ijk[v];
  }

  std::int64_t NumberOfNodes() const
  {
    return static_cast<std::int64_t>(Dims[0]) * Dims[1] * Dims[2];
  }
  std::int64_t NodeIndex(int i, int j, int k) const
  {
    return (static_cast<std::int64_t>(k) * Dims[1] + j) * Dims[0] + i;
  }
  glm::dvec3 Point(std::int64_t n) const
  {
    return glm::dvec3(Points[3 * n], Points[3 * n + 1], Points[3 * n + 2]);
  }
  int NumberOfFlatAxes() const { return (Dims[0] == 1) + (Dims[1] == 1) + (Dims[2] == 1); }
};

/// Result of solving M u = v at one node.
struct NodeSolution
{
  glm::dvec3 U = glm::dvec3(0.0);
  double Det = 0.0;
  /// Reciprocal Frobenius condition number 3/(|M|_F |M^-1|_F) in [0, 1]: 1 for an orthogonal
  /// frame with equal edge lengths, 0 for a singular one.
  double RCond = 0.0;
  bool Regularised = false;
};

/// Precision of UnitEdges' output and of SolidCellScaledJacobianRanges' arithmetic: single,
/// for memory bandwidth and vector width (SolidCellScaledJacobianRanges recomputes in double
/// where single precision could change a decision).
using EdgeReal = float;
/// Bound on the error of a scaled Jacobian from EdgeReal unit edges in EdgeReal arithmetic:
/// the rounded edges (each component within 2^-24 of its double value) give at most
/// 3 sqrt(3) 2^-24 ~ 3.1e-7, the single-precision triple product of unit vectors at most
/// 15.2 2^-24 ~ 9.1e-7 more.
constexpr double ScaledJacobianFloatError = 1.3e-6;
/// SolidCellScaledJacobianRanges recomputes a cell exactly when a value is within this of a
/// threshold (more than 20 times ScaledJacobianFloatError).
constexpr double ScaledJacobianRefineMargin = 3e-5;
/// Per-node output of the transform stage.
struct NodeField
{
  std::vector<double> U;           ///< 3 per node, index units per time unit
  std::vector<double> Det;         ///< det M
  std::vector<double> RCond;       ///< reciprocal condition number
  std::vector<std::uint8_t> Flags; ///< NodeFlag bits
  /// Room for @p n nodes; existing values are kept (TransformNodes writes every node).
  void Resize(std::int64_t n)
  {
    U.resize(3 * n);
    Det.resize(n);
    RCond.resize(n);
    Flags.resize(n);
  }
};

/**
 * Axis of a texture: maps texel indices to C-Space coordinates and index velocity to
 * texture-unit velocity (see the file comment for the convention).
 */
struct TextureAxis
{
  int Nodes = 1;
  int Texels = 1;
  double XiOfTexel(int t) const
  {
    return (Nodes > 1 && Texels > 1) ? t * double(Nodes - 1) / double(Texels - 1) : 0.0;
  }
  /// Factor from C-Space velocity (index units) to normalised texture units.
  double VelocityScale() const
  {
    return (Nodes > 1 && Texels > 1) ? double(Texels - 1) / (double(Nodes - 1) * Texels) : 0.0;
  }
};

/**
 * Texel count for an axis of @p nodes nodes: @p requested when > 0, else
 * round(factor (nodes - 1)) + 1, optionally rounded up to a power of two; 1 for flat axes.
 */
CURVIFLOWKERNELS_EXPORT int TexelCount(int nodes, int requested, double factor, bool powerOfTwo);

/**
 * Derivative dx/dxi along @p axis at node (i, j, k): central differences in the interior,
 * second-order one-sided at boundaries and next to holes, first order where only one
 * neighbour is valid, wrapping across the seam of periodic axes. Zero when no neighbour is
 * valid. Must not be called for a flat axis.
 */
CURVIFLOWKERNELS_EXPORT glm::dvec3 AxisDerivative(
  const StructuredGrid& grid, int i, int j, int k, int axis);

/**
 * Jacobian M = dx/dxi at a node. Columns of flat axes are substituted by unit vectors normal
 * to the grid, scaled by the geometric mean of the other column lengths, so that 2D and 1D
 * grids give a regular 3x3 system whose out-of-grid velocity component is ignored.
 */
CURVIFLOWKERNELS_EXPORT glm::dmat3 NodeJacobian(const StructuredGrid& grid, int i, int j, int k);

/**
 * Solve M u = v. Exact (adjugate / determinant) when RCond >= @p tolerance; otherwise the
 * Tikhonov-regularised inverse u = sum_i V_i (M V_i . v) / (s_i^2 + (tol s_max)^2) from the
 * eigen-decomposition M^T M = V diag(s_i^2) V^T, which is finite for any M (u = 0 for
 * M = 0). Never returns NaN or Inf for finite input.
 */
CURVIFLOWKERNELS_EXPORT NodeSolution SolveRegularised(
  const glm::dmat3& m, const glm::dvec3& v, double tolerance);

/// Eigen-decomposition of a symmetric 3x3 matrix by cyclic Jacobi rotations.
CURVIFLOWKERNELS_EXPORT void SymmetricEigen(
  const glm::dmat3& a, glm::dvec3& eigenvalues, glm::dmat3& eigenvectors);

/**
 * Transform nodes [begin, end): Jacobian, solve, flags. @p velocity holds 3 doubles per node.
 * Blanked/sanitised nodes (grid.NodeFlags) get u = 0 and keep their flags. With @p unitEdges
 * (UnitEdges' 9 planes over the whole grid), the nodes' UnitEdges are written in the same pass.
 */
CURVIFLOWKERNELS_EXPORT void TransformNodes(const StructuredGrid& grid, const double* velocity,
  double tolerance, std::int64_t begin, std::int64_t end, NodeField& out,
  EdgeReal* unitEdges = nullptr);

/**
 * True when plane 0 and plane N-1 of @p axis coincide within @p relativeTolerance times the
 * grid's bounding-box diagonal, and the axis has at least 4 nodes and is not itself collapsed.
 */
CURVIFLOWKERNELS_EXPORT bool DetectPeriodicAxis(
  const StructuredGrid& grid, int axis, double relativeTolerance);
/// DetectPeriodicAxis with the grid's bounding-box diagonal (BoundingBoxDiagonal) given.
CURVIFLOWKERNELS_EXPORT bool DetectPeriodicAxis(
  const StructuredGrid& grid, int axis, double relativeTolerance, double diagonal);

/// Length of the diagonal of the grid's axis-aligned bounding box (0 for no nodes).
CURVIFLOWKERNELS_EXPORT double BoundingBoxDiagonal(const StructuredGrid& grid);

/// Unit normal of a grid with one flat axis (area-weighted over its cells); +z if undefined.
CURVIFLOWKERNELS_EXPORT glm::dvec3 FlatGridNormal(const StructuredGrid& grid);

/// Number of cells of the grid (a flat axis counts as one cell layer).
CURVIFLOWKERNELS_EXPORT std::int64_t NumberOfCells(const StructuredGrid& grid);

/**
 * Minimum and maximum scaled corner Jacobian det(e_i, e_j, e_k) / (|e_i| |e_j| |e_k|) over the
 * 8 corners of cell @p cell (edges oriented along +i, +j, +k); a zero-length edge gives 0.
 */
CURVIFLOWKERNELS_EXPORT void CellScaledJacobianRange(
  const StructuredGrid& grid, std::int64_t cell, double& minJ, double& maxJ);

/**
 * Unit vectors along the +i, +j and +k edges leaving nodes [begin, end), normalised in double
 * and stored as EdgeReal in 9 planes of grid.NumberOfNodes() values each (plane 3 a + c:
 * component c of the edge along axis a); zero where the edge has zero length or would leave
 * the grid.
 */
CURVIFLOWKERNELS_EXPORT void UnitEdges(
  const StructuredGrid& grid, std::int64_t begin, std::int64_t end, EdgeReal* out);

/**
 * CellScaledJacobianRange of cells [begin, end) of a grid with no flat axis, from the
 * UnitEdges of all its nodes (each edge normalised once for the up to 4 cells that share it):
 * within ScaledJacobianFloatError of CellScaledJacobianRange, and equal to it (up to double
 * rounding) for every cell where a bound is within ScaledJacobianRefineMargin of 0 or of
 * +-@p tolerance, or where minJ + maxJ is within it of 0. So ClassifyCells with @p tolerance
 * and the orientation vote (the sign of minJ + maxJ) decide as in double precision.
 */
CURVIFLOWKERNELS_EXPORT void SolidCellScaledJacobianRanges(const StructuredGrid& grid,
  const EdgeReal* unitEdges, double tolerance, std::int64_t begin, std::int64_t end, double* minJ,
  double* maxJ);

/**
 * Classify cells [begin, end) from their scaled corner Jacobian ranges @p minJ / @p maxJ and
 * the grid's orientation (+1 right-handed, -1 left-handed): folded when a corner has the
 * opposite sign beyond @p tolerance, degenerate when one is within @p tolerance of zero.
 * ORs CellFlag bits into @p cellFlags.
 */
CURVIFLOWKERNELS_EXPORT void ClassifyCells(const double* minJ, const double* maxJ, int orientation,
  double tolerance, std::int64_t begin, std::int64_t end, std::uint8_t* cellFlags);

/**
 * Resample the node field onto texels [begin, end) of a texture with axes @p axes, trilinear
 * in index space. Writes 3 velocity components in texture units, det M, reciprocal condition
 * (minimum over the contributing nodes), validity (1/0) and TexelFlag bits. Invalid texels get
 * zero velocity. @p cellFlags may be null.
 */
template <typename Real>
void ResampleTexels(const StructuredGrid& grid, const NodeField& nodes,
  const std::uint8_t* cellFlags, const TextureAxis axes[3], std::int64_t begin, std::int64_t end,
  Real* velocity, Real* det, Real* rcond, std::uint8_t* valid, std::uint8_t* flags);

extern template CURVIFLOWKERNELS_EXPORT void ResampleTexels<float>(const StructuredGrid&,
  const NodeField&, const std::uint8_t*, const TextureAxis[3], std::int64_t, std::int64_t, float*,
  float*, float*, std::uint8_t*, std::uint8_t*);
extern template CURVIFLOWKERNELS_EXPORT void ResampleTexels<double>(const StructuredGrid&,
  const NodeField&, const std::uint8_t*, const TextureAxis[3], std::int64_t, std::int64_t, double*,
  double*, double*, std::uint8_t*, std::uint8_t*);

} // namespace curviflow

#endif
