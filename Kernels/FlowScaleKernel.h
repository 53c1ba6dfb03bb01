// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowScaleKernel.h
 * @brief The flow's own scales, in which the default run is set: the volume-weighted median
 * speed, the mean flow direction and the body length (the no-slip walls' extent along the
 * mean flow; the domain's where there are no walls), and the run they give -- a run time that
 * carries the dye a number of body lengths and a fading per step that keeps a trail of a
 * given length in body lengths -- whatever the grid's grading. Plain C++, no VTK.
 */
#ifndef FlowScaleKernel_h
#define FlowScaleKernel_h

#include "CurviFlowKernelsModule.h" // for export macro

#include <cstdint>
#include <utility>
#include <vector>

namespace curviflow
{

/// The front ends' default run: DefaultRunSteps steps that carry the dye DefaultRunBodies body
/// lengths at the reference speed, with trails that fade to 1/e over DefaultTrailBodies.
constexpr int DefaultRunSteps = 120;
constexpr double DefaultRunBodies = 2.0;
constexpr double DefaultBodyLengthsPerStep = DefaultRunBodies / DefaultRunSteps;
constexpr double DefaultTrailBodies = 1.0;
/// Walls whose extent along the mean flow is below this fraction of the domain's do not set
/// the body length (the domain's does): a few quads found as no-slip at a slip wall's
/// stagnation points, or a probe, are not the body, and a step set by them would take the run
/// orders of magnitude more steps.
constexpr double MinimumBodyFraction = 0.01;

/// The scales of a flow (FlowScaleAccumulator::Finish).
struct FlowScales
{
  double MeanFlow[3] = { 1.0, 0.0, 0.0 }; ///< unit direction of the volume-weighted mean velocity
  double ReferenceSpeed = 0.0;            ///< the volume-weighted median of the cells' speeds
  double BodyLength = 0.0;                ///< the walls' extent along MeanFlow, or DomainLength
  double WallLength = 0.0;                ///< the walls' extent along MeanFlow (0: no walls)
  double DomainLength = 0.0;              ///< the domain's bounding box's width along MeanFlow
  bool FromWalls = false;                 ///< BodyLength is the walls' (not the domain's)
  std::int64_t Cells = 0;                 ///< cells that counted (finite velocity, non-zero volume)
};

/**
 * Collects the cells of structured blocks (node coordinates and P-Space velocities, 3 doubles
 * per node, i fastest) and wall points, then gives the FlowScales. A cell's speed is that of
 * the mean of its corners' velocities, its weight its volume (the determinant of its mean edge
 * vectors; area or length for flat blocks), so that a grid's grading does not bias the
 * statistics towards its finest cells. Cells with a non-finite velocity do not count.
 */
class CURVIFLOWKERNELS_EXPORT FlowScaleAccumulator
{
public:
  void AddBlock(const int dims[3], const double* points, const double* velocity);
  void AddWallPoints(const double* points, std::int64_t count);
  FlowScales Finish() const;

private:
  std::vector<std::pair<double, double>> SpeedAndVolume;
  double Flow[3] = { 0.0, 0.0, 0.0 };
  double Bounds[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
  bool HasBounds = false;
  std::vector<double> Walls;
};

/**
 * The time step that carries the dye @p bodyLengthsPerStep body lengths per step at the
 * reference speed; 0 when the flow has no scale (at rest, or no extent).
 */
CURVIFLOWKERNELS_EXPORT double BodyTimeStep(const FlowScales& scales, double bodyLengthsPerStep);

/**
 * The per-step fading for steps of @p dt that lets a trail last @p trailBodyLengths body
 * lengths of travel at the reference speed (it fades to 1/e there):
 * 1 - exp(-dt V / (trailBodyLengths L)); 0 without a trail length or a scale.
 */
CURVIFLOWKERNELS_EXPORT double TrailAttenuation(
  const FlowScales& scales, double dt, double trailBodyLengths);

} // namespace curviflow

#endif
