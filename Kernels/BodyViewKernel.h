// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BodyViewKernel.h
 * @brief A view that sees the body: the direction from which the walls (given as the area
 * vectors of their quads) are largest on the screen while the mean flow runs across it, on
 * the side of the walls where the fluid is. Plain C++ and GLM.
 */
#ifndef BodyViewKernel_h
#define BodyViewKernel_h

#include "CurviFlowKernelsModule.h" // for export macro

#include <glm/glm.hpp>

#include <vector>

namespace curviflow
{

/// The walls' projected area along @p direction (unit): the sum of |a . d| over the quads'
/// area vectors @p areas (twice the silhouette of a closed body, the area of a plate seen
/// along its normal).
CURVIFLOWKERNELS_EXPORT double ProjectedArea(
  const std::vector<glm::dvec3>& areas, const glm::dvec3& direction);

struct BodyView
{
  glm::dvec3 Direction{ 0.0, 0.0, 1.0 }; ///< from the focal point to the camera (unit)
  glm::dvec3 Up{ 0.0, 1.0, 0.0 };        ///< unit, perpendicular to Direction and the flow
  double Largest = 0.0;                  ///< the walls' largest projected area, any direction
};

/**
 * The direction perpendicular to the mean flow @p flow along which the walls' projected area
 * is largest (sampled every BodyViewStepDegrees round the flow), turned to the side of
 * @p toFluid (from the walls towards the fluid), with the view-up perpendicular to it and to the
 * flow, so that the flow runs across the screen; Largest over all directions (a sphere of
 * samples). A zero flow counts as +x; no walls give +z.
 */
CURVIFLOWKERNELS_EXPORT BodyView ChooseBodyView(
  const std::vector<glm::dvec3>& areas, const glm::dvec3& flow, const glm::dvec3& toFluid);

/// The angular step of the search round the flow.
constexpr double BodyViewStepDegrees = 2.0;

} // namespace curviflow

#endif
