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

BodyView ChooseBodyView(const std::vector<std::vector<glm::dvec3>>& faces, const glm::dvec3& flowIn,
  const glm::dvec3& toFluid)
{
  const glm::dvec3 flow =
    glm::length(flowIn) > 0.0 ? glm::normalize(flowIn) : glm::dvec3(1.0, 0.0, 0.0);
  glm::dvec3 e1, e2;
  Perpendiculars(flow, e1, e2);
  const int steps = static_cast<int>(180.0 / BodyViewStepDegrees); // (P(d) = P(-d))
  std::vector<glm::dvec3> circle, all;
  for (int s = 0; s < steps; ++s)
  {
    const double t = Pi * s / steps;
    circle.push_back(std::cos(t) * e1 + std::sin(t) * e2);
  }
  std::vector<double> areas;
  double total = 0.0;
  for (const auto& face : faces)
  {
    all.insert(all.end(), face.begin(), face.end());
    areas.push_back(0.0);
    for (const glm::dvec3& a : face)
      areas.back() += glm::length(a);
    total += areas.back();
  }
  // Each face's projected areas round the flow, and whether it counts.
  std::vector<std::vector<double>> seen;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    const std::vector<glm::dvec3>& face = faces[f];
    const double area = areas[f];
    std::vector<double> p;
    double most = 0.0;
    for (const glm::dvec3& d : circle)
    {
      p.push_back(ProjectedArea(face, d));
      most = std::max(most, p.back());
    }
    if (area >= BodyViewFaceShare * total && most > BodyViewFaceShare * area)
    {
      for (double& v : p)
        v /= most;
      seen.push_back(p);
    }
  }
  std::vector<double> score(circle.size());
  const int counted = static_cast<int>(seen.size());
  double best = 0.0;
  for (std::size_t s = 0; s < circle.size(); ++s)
  {
    score[s] = seen.empty() ? ProjectedArea(all, circle[s]) : 1.0;
    for (const auto& p : seen)
      score[s] = std::min(score[s], p[s]);
    best = std::max(best, score[s]);
  }
  // Among the (nearly) best, the one that looks most from the fluid's side.
  BodyView view;
  view.Direction = e1;
  double facing = -1.0;
  for (std::size_t s = 0; s < circle.size(); ++s)
  {
    const double f = std::abs(glm::dot(circle[s], toFluid));
    if (score[s] >= (1.0 - BodyViewTieShare) * best && f > facing)
    {
      facing = f;
      view.Direction = circle[s];
    }
  }
  if (glm::dot(view.Direction, toFluid) < 0.0)
  {
    view.Direction = -view.Direction;
  }
  view.Up = glm::normalize(glm::cross(view.Direction, flow));
  view.Faces = counted;
  // The largest face (a floor) below: up along its normal towards the fluid where it has one.
  glm::dvec3 floor(0.0);
  double floorArea = 0.0;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    if (areas[f] > floorArea)
    {
      glm::dvec3 n(0.0);
      for (const glm::dvec3& a : faces[f])
        n += a;
      floorArea = areas[f];
      floor = glm::dot(n, toFluid) < 0.0 ? -n : n;
    }
  }
  if (glm::dot(view.Up, floor) < -1e-6 * glm::length(floor))
  {
    view.Up = -view.Up;
  }
  for (int s = 0; s < SphereSamples; ++s)
  {
    const double z = 1.0 - (2.0 * s + 1.0) / SphereSamples;
    const double r = std::sqrt(1.0 - z * z), phi = s * Pi * (3.0 - std::sqrt(5.0));
    view.Largest = std::max(
      view.Largest, ProjectedArea(all, glm::dvec3(r * std::cos(phi), r * std::sin(phi), z)));
  }
  for (const glm::dvec3& d : circle)
    view.Largest = std::max(view.Largest, ProjectedArea(all, d));
  return view;
}

} // namespace curviflow
