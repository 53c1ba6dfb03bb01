// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SyntheticGrids.h
 * @brief Analytic curvilinear grids with analytic velocity fields, and their exact C-Space
 * velocity, for tests, benchmarks and the embedded default case. Plain C++, no VTK.
 */
#ifndef SyntheticGrids_h
#define SyntheticGrids_h

#include "CurviFlowKernelsModule.h" // for export macro

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace curviflow
{

enum class SyntheticCase
{
  Affine = 0,            ///< x = A xi + b (general matrix); uniform or linear flow
  Sheared = 1,           ///< strongly sheared, anisotropic affine grid; uniform or linear flow
  Cylinder = 2,          ///< annulus / cylinder O-grid (r, theta, z), rigid rotation
  PaperCylinder = 3,     ///< the paper's cylinder: O-grid including the axis r = 0, closed seam
  PotentialCylinder = 4, ///< potential flow around a circular cylinder on an O-grid
  BoundaryLayer = 5,     ///< flat-plate boundary-layer grid, geometric wall stretching
  Folded = 6,            ///< uniform grid with one node pushed through its neighbour
  DeltaWingVortex = 7    ///< conical grid over a delta wing, apex line, leading-edge vortices
};

CURVIFLOWKERNELS_EXPORT const char* SyntheticCaseName(SyntheticCase c);

struct SyntheticParameters
{
  SyntheticCase Case = SyntheticCase::Cylinder;
  int Dims[3] = { 16, 16, 16 };
  bool LinearFlow = false;       ///< Affine/Sheared: v = L x + c instead of a uniform v = c
  double InnerRadius = 0.5;      ///< Cylinder/PotentialCylinder (ignored with IncludeAxis)
  double OuterRadius = 2.0;      ///< Cylinder/PotentialCylinder
  double Height = 1.0;           ///< extent along z (Cylinder, PotentialCylinder, BoundaryLayer)
  bool IncludeAxis = false;      ///< Cylinder: radial lines start on the axis r = 0
  double SectorAngle = 360.0;    ///< degrees; 360 closes the O-grid with a duplicated seam plane
  double AngularVelocity = 1.0;  ///< rigid rotation rate (rad per time unit)
  double FreeStream = 1.0;       ///< PotentialCylinder / BoundaryLayer free-stream speed
  double AspectRatio = 1000.0;   ///< BoundaryLayer: dx / (first wall-normal spacing)
  double FoldDisplacement = 1.5; ///< Folded: displacement of the centre node, in cells along +i
  double Scale = 1.0;            ///< multiplies coordinates and velocities (scale studies)
  // DeltaWingVortex (see DeltaWingVelocity; Height is the wall-normal extent, FreeStream U):
  double LeadingEdgeSweep = 65.0; ///< degrees; the wing's half apex angle is 90 - sweep
  double WallGradingRatio = 1e4;  ///< largest / smallest wall-normal (j) spacing
  double VortexCirculation = 0.8; ///< circulation at the trailing edge x = 1, in U x chord
  double VortexCoreRadius = 0.06; ///< Lamb-Oseen core radius per unit x: r_c = a x
};

struct SyntheticGridData
{
  int Dims[3] = { 0, 0, 0 };
  std::vector<double> Points;             ///< 3 per node, x fastest
  std::vector<double> Velocity;           ///< P-Space velocity, 3 per node
  std::vector<double> ExactIndexVelocity; ///< exact C-Space velocity d(xi)/dt, 3 per node
  std::string Error;                      ///< non-empty when the parameters are invalid
};

/**
 * An axis of @p cells cells over [0, @p length] whose spacings grow geometrically from the
 * first to the last by @p ratio: node m at length expm1(m ln q) / expm1(n ln q), with
 * q = ratio^(1 / (n - 1)) (uniform for a ratio of 1 or a single cell).
 */
class CURVIFLOWKERNELS_EXPORT GeometricAxis
{
public:
  GeometricAxis(double length, int cells, double ratio);
  double At(double m) const;         ///< position of index m
  double Derivative(double m) const; ///< d position / dm

private:
  double Length;
  int Cells;
  double LogQ;
};

/// Generate the grid. On invalid parameters, returns empty arrays and sets Error.
CURVIFLOWKERNELS_EXPORT SyntheticGridData GenerateSyntheticGrid(const SyntheticParameters& p);

/**
 * @name DeltaWingVortex: the analytic flow over a delta wing at incidence
 *
 * The grid (chord 1, then times Scale): node (i, j, k) at x = X(i), y = Y(j),
 * z = S(k) X(i) tan(90 deg - LeadingEdgeSweep), with X in [0, 1] geometric with a largest /
 * smallest spacing of DeltaWingChordwiseGrading, smallest at the apex; Y in [0, Height]
 * geometric with WallGradingRatio, smallest at the wall; S in [-1, 1] uniform. The j = 0 face
 * is the wing itself (the triangle y = 0, |z| <= x tan(90 - sweep)); the k faces are the planes
 * through its leading edges; the i = 0 face collapses to the apex line x = z = 0 along y.
 * Default size for the reported failing case: DeltaWingDimensions.
 *
 * The flow: g(y) (U e_x + v_s + v_p), g(y) = 1 - exp(-y / DeltaWingWallLayer), exactly zero
 * on the wall; a symmetric pair of conical Lamb-Oseen vortices with cores on the rays
 * (x, h t x, +-w t x), t = tan(90 - sweep) (h = DeltaWingCoreHeight, w = DeltaWingCoreSpan:
 * fractions of the local semispan t x), core radius r_c = a x (a = VortexCoreRadius) and
 * circulation Gamma(x) = VortexCirculation U x. The starboard vortex (z > 0) turns the flow up
 * outboard of its core, the port one is its mirror image: with e the unit core direction,
 * d the point's offset from the core line and r = |d|,
 * v_s,p = -+ Gamma / (2 pi r^2) (1 - exp(-r^2 / r_c^2)) e x d; both vanish at x = 0. The
 * largest swirl, at r = 1.12 r_c, is 0.638 VortexCirculation U / (2 pi a) (1.35 U).
 *
 * ExactIndexVelocity is M^-1 v with the analytic Jacobian M of the map above. On the apex line
 * (i = 0) M is singular (its k column vanishes): as PaperCylinder does on its axis, the nodes
 * carry the limit of the exact value along their grid line i -> 0 where it is finite, u_i =
 * v_x / X'(0) and u_j = v_y / Y'(j) (= 0: the vortices vanish at x = 0); u_k, whose limit
 * diverges like 1/X wherever S(k) != 0 (a motion along k moves nothing there), is 0, the
 * minimum-norm choice that the regularised inverse makes too.
 *
 * Turns: a particle released at x0 a core radius r_c(x0) from the starboard core circles it,
 * ignoring the cross-flow of U e_x to the tilted core, N = Gamma_1 / (8 pi^2 U a^2)
 * [S^2 (1 - e^(-1/S^2)) + E1(1/S^2) - (1 - e^-1) - E1(1)] times before x = 1 (S = 1 / x0):
 * 11.8 for the defaults and x0 = 0.1; TraceDeltaWingStreamline measures 8.6.
 */
///@{
constexpr int DeltaWingDimensions[3] = { 37, 65, 65 };
/// Largest / smallest chordwise (i) spacing.
constexpr double DeltaWingChordwiseGrading = 10.0;
/// Thickness of the no-slip wall layer g(y), in chords.
constexpr double DeltaWingWallLayer = 0.002;
/// Height and spanwise position of the vortex cores, in local semispans.
constexpr double DeltaWingCoreHeight = 0.3;
constexpr double DeltaWingCoreSpan = 0.65;

/// The P-Space velocity at @p x (the case's coordinates, Scale included).
CURVIFLOWKERNELS_EXPORT glm::dvec3 DeltaWingVelocity(
  const SyntheticParameters& p, const glm::dvec3& x);

/// The point of the starboard (@p side +1, z > 0) or port (-1) vortex core at abscissa @p x.
CURVIFLOWKERNELS_EXPORT glm::dvec3 DeltaWingCorePoint(
  const SyntheticParameters& p, double x, int side = +1);

/// A streamline of the analytic flow.
struct AnalyticStreamline
{
  std::vector<glm::dvec3> Points; ///< the seed, then one point per step
  double Length = 0.0;            ///< arc length of the polyline
  bool LeftDomain = false;        ///< ended on the grid's boundary (else after the last step)
};

/**
 * Classical RK4 streamline of DeltaWingVelocity from @p seed, fixed time step @p dt, at most
 * @p maxSteps steps; the step that leaves the grid's wedge 0 <= x <= Scale, 0 <= y <= Height
 * Scale, |z| <= x tan(90 - sweep) is cut where it crosses the boundary.
 */
CURVIFLOWKERNELS_EXPORT AnalyticStreamline TraceDeltaWingStreamline(
  const SyntheticParameters& p, const glm::dvec3& seed, double dt, int maxSteps);

/**
 * Signed turns of @p points about the core line of vortex @p side: the angle of each point's
 * offset from the core line, unwrapped (consecutive points less than half a turn apart), over
 * 2 pi; positive counter-clockwise about the core direction (the starboard vortex turns
 * clockwise: negative turns).
 */
CURVIFLOWKERNELS_EXPORT double TurnsAboutDeltaWingCore(
  const SyntheticParameters& p, const std::vector<glm::dvec3>& points, int side = +1);
///@}

} // namespace curviflow

#endif
