// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BodyViewKernel.h
 * @brief A view that sees the body: the direction from which every wall face (the area vectors
 * of its quads) is large on the screen while the mean flow runs across it, on the side of the
 * walls where the fluid is. Plain C++ and GLM.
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
  int Faces = 0;                         ///< the faces that counted (balanced when >= 2)
};

/**
 * The direction perpendicular to the mean flow @p flow (sampled every BodyViewStepDegrees round
 * it) from which the wall face seen worst is seen best: each face of @p faces (the area vectors
 * of its quads) counts with its projected area as a share of its largest round the flow, the
 * faces that matter being those of at least BodyViewFaceShare of the walls' area that can be
 * seen across the flow at all (a floor and a fin are both seen obliquely, a single wing from
 * above). Turned to the side of @p toFluid (from the walls towards the fluid), with the
 * view-up perpendicular to it and to the flow, so that the flow runs across the screen, and
 * pointing away from the largest face (a floor stays below) where that decides;
 * Largest: the walls' largest projected area over all directions (a sphere of samples). A zero
 * flow counts as +x.
 */
CURVIFLOWKERNELS_EXPORT BodyView ChooseBodyView(const std::vector<std::vector<glm::dvec3>>& faces,
  const glm::dvec3& flow, const glm::dvec3& toFluid);

/// The smallest share of the walls' area a face needs to count in ChooseBodyView.
constexpr double BodyViewFaceShare = 0.01;
/// Directions whose worst face is seen within this share of the best tie; of those the one most
/// along the direction to the fluid is taken.
constexpr double BodyViewTieShare = 0.02;

/// The angular step of the search round the flow.
constexpr double BodyViewStepDegrees = 2.0;

} // namespace curviflow

#endif
