// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file UnsteadyFlows.h
 * @brief Analytic unsteady flows on curvilinear grids, static or moving (issue 27): the time
 * series the time-interpolated advection is tested on. Plain C++ and GLM, no VTK.
 *
 * Every case is a continuous map X(xi, t) from index space (xi = (i, j, k) in node units; the
 * grid's nodes at integer xi) to P-Space, and a lab-frame P-Space velocity v(x, t). The exact
 * C-Space velocity of a node is u = M^-1 (v - dX/dt), M = dX/dxi the analytic Jacobian: for a
 * moving grid the index-space motion is the fluid's motion relative to the grid.
 *
 * The cases (z is an extrusion in all three: the velocity has no z component):
 *
 * - **DoubleGyre** (Shadden, Lekien and Marsden 2005), on [0, 2] x [0, 1] x [0, 0.2]:
 *   psi = A sin(pi f(x, t)) sin(pi y), f = eps sin(w t) x^2 + (1 - 2 eps sin(w t)) x,
 *   v = (-dpsi/dy, dpsi/dx, 0) = (-pi A sin(pi f) cos(pi y), pi A cos(pi f) sin(pi y) df/dx, 0):
 *   divergence-free, no flow through the walls x = 0, x = 2, y = 0, y = 1, period 2 pi / w.
 *   A static grid stretched toward the walls along x and y (TwoSidedStretching), uniform in z.
 * - **RotatingGrid**: an annulus O-grid, i radial (r uniform in [RotatingGridRadii]), j the
 *   angle theta_j = 2 pi j / (nj - 1) + Omega t (360 degrees, the first and last j planes
 *   coincide: a duplicated periodic seam, as SyntheticCase::Cylinder), k uniform in z in
 *   [0, 1]; the grid turns rigidly about z at Omega while the fluid is at rest, v = 0. The grid
 *   velocity is dX/dt = Omega e_z x X; the index velocity is (0, -Omega / dtheta, 0) everywhere.
 *   Period 2 pi / Omega (the map X repeats).
 * - **VortexStreet**: a kinematic Karman street past a cylinder of radius a
 *   (VortexStreetCylinderRadius) on a static O-grid, i radial from r = a to R
 *   (VortexStreetOuterRadius), geometric with a largest / smallest spacing of Grading, smallest
 *   at the wall; j the angle 2 pi j / (nj - 1) from the +x axis (duplicated seam); k uniform in
 *   z in [0, 1]. With U = FreeStream, T = SheddingPeriod, c = ConvectionSpeed, r = |(x, y)|:
 *
 *       v = U_pot(x) + g(r) sum_n Gamma_n(t) K(x - x_n(t)),          v = 0 for r < a (the body)
 *       U_pot = U (1 - a^2 (x^2 - y^2) / r^4, -2 a^2 x y / r^4)     (potential flow)
 *       x_n(t) = (x_s + c (t - n T / 2), (-1)^n h)                   (vortex n, n any integer)
 *       Gamma_n(t) = -(-1)^n Gamma E(x-coordinate of x_n(t))         (upper row clockwise)
 *       K(d) = (1 - exp(-|d|^2 / r_c^2)) / (2 pi |d|^2) (-d_y, d_x)  (Lamb-Oseen)
 *       E(s) = S((s - x_s) / (c T / 2)) S((x_e - s) / 2),  g(r) = S((r - a) / a) S((R - r) / 1)
 *
 *   with Gamma = VortexCirculation, r_c = VortexCoreRadius, h = VortexRowOffset, x_s = 2 a
 *   (where a vortex is born, with zero strength), x_e = R - 1 (where it has faded out), and
 *   S the C-infinity step S(s) = e^(-1/s) / (e^(-1/s) + e^(-1/(1-s))), 0 for s <= 0, 1 for
 *   s >= 1. Vortex n is born at t = n T / 2 and lives while x_s < its x < x_e (finitely many at
 *   any time). Shifting t by T shifts n by 2 (same row, same sign): the field is exactly
 *   periodic with period T. g makes the field the potential flow within a of the wall
 *   (tangential there) and at the outer boundary. The field is smooth (C-infinity) for r > a,
 *   not divergence-free where g or E vary.
 */
#ifndef UnsteadyFlows_h
#define UnsteadyFlows_h

#include "CurviFlowKernelsModule.h" // for export macro
#include "SyntheticGrids.h"         // for SyntheticGridData

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace curviflow
{

enum class UnsteadyCase
{
  DoubleGyre = 0,   ///< Shadden et al.'s time-periodic double gyre, static graded grid
  RotatingGrid = 1, ///< annulus O-grid turning rigidly about z, the fluid at rest
  VortexStreet = 2  ///< kinematic Karman vortex street past a cylinder, static graded O-grid
};

/// Radii of the RotatingGrid annulus.
constexpr double RotatingGridRadii[2] = { 0.5, 2.0 };
/// VortexStreet's cylinder radius a and the O-grid's outer radius R.
constexpr double VortexStreetCylinderRadius = 0.5;
constexpr double VortexStreetOuterRadius = 8.0;

struct UnsteadyParameters
{
  UnsteadyCase Case = UnsteadyCase::DoubleGyre;
  /// Nodes along i, j, k; every entry >= 2 (O-grids: >= 3 along j).
  int Dims[3] = { 41, 21, 5 };
  double Amplitude = 0.1; ///< DoubleGyre: A
  double Epsilon = 0.25;  ///< DoubleGyre: eps
  /// DoubleGyre: w; RotatingGrid: the rotation rate (rad per time unit, counter-clockwise).
  double Omega = 2.0 * 3.14159265358979323846 / 10.0;
  /// Largest / smallest spacing along each stretched axis (DoubleGyre: x and y, toward both
  /// walls; VortexStreet: radial, toward the cylinder); >= 1; RotatingGrid is uniform.
  double Grading = 100.0;
  double FreeStream = 1.0;        ///< VortexStreet: U
  double SheddingPeriod = 5.0;    ///< VortexStreet: T, the exact period (two vortices per T)
  double ConvectionSpeed = 0.8;   ///< VortexStreet: c, the vortices' speed along +x
  double VortexCirculation = 1.5; ///< VortexStreet: Gamma, each grown vortex's |circulation|
  double VortexCoreRadius = 0.3;  ///< VortexStreet: r_c
  double VortexRowOffset = 0.6;   ///< VortexStreet: h, distance of each row from y = 0
  /// GenerateUnsteadyStep fills GridVelocity for a moving grid (RotatingGrid).
  bool WriteGridVelocity = true;
};

/// The parameters of case @p c on @p ni x @p nj x @p nk nodes, the others at their defaults.
CURVIFLOWKERNELS_EXPORT UnsteadyParameters UnsteadyParametersFor(
  UnsteadyCase c, int ni, int nj, int nk);

/// "double-gyre", "rotating-grid", "vortex-street" (nullptr for a value out of range).
CURVIFLOWKERNELS_EXPORT const char* UnsteadyCaseName(UnsteadyCase c);

/// The flow's time period: 2 pi / |w| (DoubleGyre; 0 when eps or w is 0: steady),
/// 2 pi / |Omega| (RotatingGrid; 0 when Omega is 0), SheddingPeriod (VortexStreet).
CURVIFLOWKERNELS_EXPORT double UnsteadyPeriod(const UnsteadyParameters& p);

/// The lab-frame P-Space velocity at @p x and time @p t (defined everywhere; see the cases).
CURVIFLOWKERNELS_EXPORT glm::dvec3 UnsteadyVelocity(
  const UnsteadyParameters& p, const glm::dvec3& x, double t);

/// The P-Space position X(xi, t) of the index-space point @p xi = (i, j, k) in node units
/// (continuous; node (i, j, k) at integer xi) at time @p t. @p p must be valid (see
/// GenerateUnsteadyStep's Error).
CURVIFLOWKERNELS_EXPORT glm::dvec3 UnsteadyGridPoint(
  const UnsteadyParameters& p, const glm::dvec3& xi, double t);

/// The grid velocity dX/dt at fixed @p xi (0 for static grids).
CURVIFLOWKERNELS_EXPORT glm::dvec3 UnsteadyGridVelocity(
  const UnsteadyParameters& p, const glm::dvec3& xi, double t);

/// The analytic Jacobian M = dX/dxi at @p xi, time @p t (columns: d/di, d/dj, d/dk).
CURVIFLOWKERNELS_EXPORT glm::dmat3 UnsteadyJacobian(
  const UnsteadyParameters& p, const glm::dvec3& xi, double t);

/// Empty when @p p describes a grid, else why not.
CURVIFLOWKERNELS_EXPORT std::string ValidateUnsteadyParameters(const UnsteadyParameters& p);

/// One time step of a case.
struct UnsteadyStepData
{
  double Time = 0.0;
  /// Nodes at integer xi (i fastest); Velocity the lab-frame v; ExactIndexVelocity
  /// M^-1 (v - dX/dt) with the analytic Jacobian; Error set (arrays empty) on bad parameters.
  SyntheticGridData Grid;
  /// dX/dt, 3 per node; empty for static grids or without WriteGridVelocity.
  std::vector<double> GridVelocity;
};

/// The grid and fields of @p p at time @p t.
CURVIFLOWKERNELS_EXPORT UnsteadyStepData GenerateUnsteadyStep(
  const UnsteadyParameters& p, double t);

/// The pathline from @p x0 at @p t0 to time @p t1 (t1 < t0: backward): classical RK4 in
/// P-Space of UnsteadyVelocity with @p steps equal steps (x0 itself for steps < 1); no
/// boundary handling (the velocity is defined everywhere).
CURVIFLOWKERNELS_EXPORT glm::dvec3 TraceUnsteadyPathline(
  const UnsteadyParameters& p, const glm::dvec3& x0, double t0, double t1, int steps);

/**
 * DoubleGyre's two-sided stretching of an axis of @p cells cells over [0, @p length]: node
 * m (continuous) at length (1 + tanh(beta (m / cells - 1/2)) / tanh(beta / 2)) / 2, beta >= 0
 * chosen (bisection) so that the largest cell (the middle one) over the smallest (the first
 * and the last) is exactly @p grading; uniform for grading 1 and for fewer than 3 cells.
 */
class CURVIFLOWKERNELS_EXPORT TwoSidedStretching
{
public:
  TwoSidedStretching(double length, int cells, double grading);
  double At(double m) const;         ///< position of index m
  double Derivative(double m) const; ///< d position / dm
  double Beta() const { return this->BetaValue; }

private:
  double Length;
  int Cells;
  double BetaValue = 0.0;
};

} // namespace curviflow

#endif
