// SPDX-License-Identifier: BSD-3-Clause
#include "BodyViewKernel.h"

#include <cmath>

namespace curviflow
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
/// Directions of the sphere sampled for the largest projected area (a Fibonacci lattice).
constexpr int SphereSamples = 2000;

/// Two unit vectors perpendicular to @p f (unit) and to each other.
void Perpendiculars(const glm::dvec3& f, glm::dvec3& e1, glm::dvec3& e2)
{
  const glm::dvec3 helper = std::abs(f.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  e1 = glm::normalize(glm::cross(f, helper));
  e2 = glm::cross(f, e1);
}
}

double ProjectedArea(const std::vector<glm::dvec3>& areas, const glm::dvec3& direction)
{
  double sum = 0.0;
  for (const glm::dvec3& a : areas)
  {
    sum += std::abs(glm::dot(a, direction));
  }
  return sum;
}

BodyView ChooseBodyView(
  const std::vector<glm::dvec3>& areas, const glm::dvec3& flowIn, const glm::dvec3& toFluid)
{
  const glm::dvec3 flow =
    glm::length(flowIn) > 0.0 ? glm::normalize(flowIn) : glm::dvec3(1.0, 0.0, 0.0);
  glm::dvec3 e1, e2;
  Perpendiculars(flow, e1, e2);
  BodyView view;
  view.Direction = e1;
  double best = -1.0;
  const int steps = static_cast<int>(180.0 / BodyViewStepDegrees); // (P(d) = P(-d))
  for (int s = 0; s < steps; ++s)
  {
    const double t = Pi * s / steps;
    const glm::dvec3 d = std::cos(t) * e1 + std::sin(t) * e2;
    const double p = ProjectedArea(areas, d);
    if (p > best * (1.0 + 1e-9))
    {
      best = p;
      view.Direction = d;
    }
  }
  if (glm::dot(view.Direction, toFluid) < 0.0)
  {
    view.Direction = -view.Direction;
  }
  view.Up = glm::normalize(glm::cross(view.Direction, flow));
  for (int s = 0; s < SphereSamples; ++s)
  {
    const double z = 1.0 - (2.0 * s + 1.0) / SphereSamples;
    const double r = std::sqrt(1.0 - z * z), phi = s * Pi * (3.0 - std::sqrt(5.0));
    view.Largest = std::max(
      view.Largest, ProjectedArea(areas, glm::dvec3(r * std::cos(phi), r * std::sin(phi), z)));
  }
  view.Largest = std::max(view.Largest, best);
  return view;
}

} // namespace curviflow
