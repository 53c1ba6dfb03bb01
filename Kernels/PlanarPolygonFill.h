// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PlanarPolygonFill.h
 * @brief Triangulation of closed loops in a plane, holes included, without new points: the fill
 * step of BoundarySlicer (BoundarySliceKernel.h).
 *
 * FillPlanarLoops maps loops of 3D points lying in one plane to 2D plane coordinates and
 * triangulates them (FillLoops, DelaunayFlips):
 * - the nesting depth of a loop (how many others contain it) makes it an outer boundary (even
 *   depth) or a hole (odd depth) of the innermost loop around it;
 * - holes are bridged into their outer loop from their rightmost vertex (Eberly, "Triangulation
 *   by Ear Clipping");
 * - each resulting weakly simple polygon is ear-clipped, best-shaped ear first, with exact
 *   orientation tests (Orient);
 * - Lawson flips make the result constrained Delaunay (no new points, loop edges kept).
 * The result is checked against the loops' area: where it misses by more than
 * FillExactTolerance (loops that intersect themselves, as on folded boundaries)
 * vtkContourTriangulator is tried as well and the better cover kept.
 */
#ifndef PlanarPolygonFill_h
#define PlanarPolygonFill_h

#include "CurviFlowKernelsModule.h" // for export macro

#include <glm/glm.hpp>

#include <array>
#include <vector>

namespace curviflow
{

/// A point in plane coordinates.
struct Vec2
{
  double X, Y;
};

/// Exact equality of two points.
inline bool SamePoint(const Vec2& a, const Vec2& b)
{
  return a.X == b.X && a.Y == b.Y;
}

/**
 * Sign of the orientation of (a, b, c): +1 counter-clockwise, -1 clockwise, 0 collinear. A
 * floating-point filter (Shewchuk's error bound) decides almost all cases; the rest are
 * recomputed in 113-bit arithmetic (where available), in which the differences and products of
 * the doubles are exact unless the coordinates differ by more than 2^60 in magnitude.
 */
CURVIFLOWKERNELS_EXPORT int Orient(const Vec2& a, const Vec2& b, const Vec2& c);

/// Twice the signed area of a loop of points @p p (counter-clockwise positive).
CURVIFLOWKERNELS_EXPORT double LoopArea2(const std::vector<int>& loop, const std::vector<Vec2>& p);

/// 1 when q is inside the loop, 0 outside, -1 on its boundary (crossing parity, exact).
CURVIFLOWKERNELS_EXPORT int InsideLoop(
  const Vec2& q, const std::vector<int>& loop, const std::vector<Vec2>& p);

/**
 * Ear clipping of a counter-clockwise, weakly simple polygon @p v (indices into @p p; holes
 * already bridged in, so vertices may repeat), best-shaped ear first; triangles appended to
 * @p tris. An ear is a strictly convex vertex whose triangle holds no other non-convex vertex
 * (closed test, copies of its own corners excepted). Collinear vertices and spikes are dropped
 * when no ear is left. False when it had to clip a vertex that is not an ear (self-intersecting
 * input).
 */
CURVIFLOWKERNELS_EXPORT bool ClipEars(
  const std::vector<int>& v, const std::vector<Vec2>& p, std::vector<std::array<int, 3>>& tris);

/**
 * Triangulation of @p loops (indices into @p p) with holes, triangles appended to @p tris: the
 * nesting depth of each loop makes it an outer boundary or a hole of the innermost loop
 * containing it; outer loops are oriented counter-clockwise, holes clockwise, holes are bridged
 * into their outer loop and each resulting polygon is ear-clipped (ClipEars). Loops of zero
 * area are left out. False when a step failed (a hole with no bridge, a clip that was no ear).
 */
CURVIFLOWKERNELS_EXPORT bool FillLoops(const std::vector<Vec2>& p,
  std::vector<std::vector<int>> loops, std::vector<std::array<int, 3>>& tris);

/**
 * Lawson flips towards the constrained Delaunay triangulation of @p tris (counter-clockwise
 * triangles of points @p p, edges shared by at most two triangles): an edge shared by two
 * triangles is flipped when the opposite vertex lies inside the circumcircle and the quad is
 * strictly convex (exact orientation); edges with one triangle (the loops) are kept. The covered
 * region does not change.
 */
CURVIFLOWKERNELS_EXPORT void DelaunayFlips(
  const std::vector<Vec2>& p, std::vector<std::array<int, 3>>& tris);

/**
 * Twice the signed area of @p loops (indices into @p X, each a closed polygon without repeating
 * its first point) about @p normal, summed over the loops: positive for loops turning
 * counter-clockwise about @p normal (scaled by |normal|).
 */
CURVIFLOWKERNELS_EXPORT double LoopsSignedArea2(const std::vector<glm::dvec3>& X,
  const std::vector<std::vector<int>>& loops, const glm::dvec3& normal);

/// Relative area error (|covered area - loops' area| / loops' area) within which the fill of
/// FillLoops and DelaunayFlips is kept without trying vtkContourTriangulator.
constexpr double FillExactTolerance = 1e-12;

/// Relative area error beyond which FillPlanarLoops reports that it does not cover its loops.
constexpr double FillCoverTolerance = 1e-9;

/// How well the triangles of FillPlanarLoops cover their loops.
enum class FillStatus
{
  Exact,     ///< the ear-clipping fill covers the loops' area to FillExactTolerance
  Covered,   ///< it does not, but the kept fill (see FillPlanarLoops) does to FillCoverTolerance
  NotCovered ///< neither fill covers the loops' area to FillCoverTolerance
};

/**
 * Fill of the closed @p loops (indices into @p X, at least 3 points each, first point not
 * repeated) lying in a plane with unit normal @p unitNormal, the nesting of the loops deciding
 * which are holes (their orientation does not matter). The loops are mapped to coordinates in
 * the plane, filled by FillLoops and refined by DelaunayFlips. When that fill misses the loops'
 * area (|LoopsSignedArea2| / 2) by more than FillExactTolerance relative to it,
 * vtkContourTriangulator fills the loops too and the fill with the smaller area error is kept.
 * @p tris is replaced by the kept fill, indices into @p X (no new points), triangles with a
 * repeated vertex removed; the returned status tells how well it covers the loops.
 */
CURVIFLOWKERNELS_EXPORT FillStatus FillPlanarLoops(const std::vector<glm::dvec3>& X,
  const std::vector<std::vector<int>>& loops, const glm::dvec3& unitNormal,
  std::vector<std::array<int, 3>>& tris);

} // namespace curviflow

#endif
