// SPDX-License-Identifier: BSD-3-Clause
#include "FlowScaleKernel.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace curviflow
{
namespace
{
/// The measure of a cell with mean edge vectors @p e (zero for a flat axis): its volume, or
/// its area or length where the block is flat along one or two axes.
double CellMeasure(const glm::dvec3 e[3], const bool flat[3])
{
  std::vector<glm::dvec3> edges;
  for (int a = 0; a < 3; ++a)
  {
    if (!flat[a])
    {
      edges.push_back(e[a]);
    }
  }
  switch (edges.size())
  {
    case 3:
      return std::abs(glm::determinant(glm::dmat3(edges[0], edges[1], edges[2])));
    case 2:
      return glm::length(glm::cross(edges[0], edges[1]));
    case 1:
      return glm::length(edges[0]);
    default:
      return 0.0;
  }
}
}

void FlowScaleAccumulator::AddBlock(const int dims[3], const double* points, const double* velocity)
{
  const std::int64_t n0 = dims[0], n1 = dims[1];
  auto node = [&](std::int64_t i, std::int64_t j, std::int64_t k) { return (k * n1 + j) * n0 + i; };
  const std::int64_t nodes = n0 * n1 * dims[2];
  for (std::int64_t t = 0; t < nodes; ++t)
  {
    for (int a = 0; a < 3; ++a)
    {
      const double x = points[3 * t + a];
      const bool first = !this->HasBounds;
      this->Bounds[2 * a] = first ? x : std::min(this->Bounds[2 * a], x);
      this->Bounds[2 * a + 1] = first ? x : std::max(this->Bounds[2 * a + 1], x);
    }
    this->HasBounds = true;
  }
  bool flat[3];
  int cells[3];
  for (int a = 0; a < 3; ++a)
  {
    flat[a] = dims[a] <= 1;
    cells[a] = flat[a] ? 1 : dims[a] - 1;
  }
  for (int k = 0; k < cells[2]; ++k)
    for (int j = 0; j < cells[1]; ++j)
      for (int i = 0; i < cells[0]; ++i)
      {
        glm::dvec3 v(0.0), e[3] = { glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0) };
        int corners = 0;
        for (int c = 0; c < 8; ++c)
        {
          const int o[3] = { c & 1, (c >> 1) & 1, (c >> 2) & 1 };
          if ((flat[0] && o[0]) || (flat[1] && o[1]) || (flat[2] && o[2]))
          {
            continue;
          }
          const std::int64_t t = node(i + o[0], j + o[1], k + o[2]);
          const glm::dvec3 x(points[3 * t], points[3 * t + 1], points[3 * t + 2]);
          v += glm::dvec3(velocity[3 * t], velocity[3 * t + 1], velocity[3 * t + 2]);
          ++corners;
          for (int a = 0; a < 3; ++a)
          {
            e[a] += flat[a] ? glm::dvec3(0.0) : (o[a] ? x : -x);
          }
        }
        const double share = 2.0 / corners; // each axis sums corners/2 edges
        for (auto& edge : e)
        {
          edge *= share;
        }
        v /= double(corners);
        const double measure = CellMeasure(e, flat);
        if (!(measure > 0.0) || !std::isfinite(v.x + v.y + v.z))
        {
          continue;
        }
        this->SpeedAndVolume.emplace_back(glm::length(v), measure);
        for (int a = 0; a < 3; ++a)
        {
          this->Flow[a] += measure * v[a];
        }
      }
}

void FlowScaleAccumulator::AddWallPoints(const double* points, std::int64_t count)
{
  this->Walls.insert(this->Walls.end(), points, points + 3 * count);
}

FlowScales FlowScaleAccumulator::Finish() const
{
  FlowScales s;
  s.Cells = static_cast<std::int64_t>(this->SpeedAndVolume.size());
  const glm::dvec3 flow(this->Flow[0], this->Flow[1], this->Flow[2]);
  if (glm::length(flow) > 0.0)
  {
    const glm::dvec3 d = glm::normalize(flow);
    s.MeanFlow[0] = d.x;
    s.MeanFlow[1] = d.y;
    s.MeanFlow[2] = d.z;
  }
  std::vector<std::pair<double, double>> sorted = this->SpeedAndVolume;
  std::sort(sorted.begin(), sorted.end());
  double total = 0.0;
  for (const auto& c : sorted)
  {
    total += c.second;
  }
  double below = 0.0;
  for (const auto& c : sorted)
  {
    below += c.second;
    if (below >= 0.5 * total)
    {
      s.ReferenceSpeed = c.first;
      break;
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    const double extent = this->HasBounds ? this->Bounds[2 * a + 1] - this->Bounds[2 * a] : 0.0;
    s.DomainLength += std::abs(s.MeanFlow[a]) * extent;
  }
  s.BodyLength = s.DomainLength;
  if (!this->Walls.empty())
  {
    double lo = 0.0, hi = 0.0;
    for (std::size_t p = 0; p < this->Walls.size(); p += 3)
    {
      const double along = s.MeanFlow[0] * this->Walls[p] + s.MeanFlow[1] * this->Walls[p + 1] +
        s.MeanFlow[2] * this->Walls[p + 2];
      lo = p == 0 ? along : std::min(lo, along);
      hi = p == 0 ? along : std::max(hi, along);
    }
    s.WallLength = hi - lo;
    if (s.WallLength > 0.0 && s.WallLength >= MinimumBodyFraction * s.DomainLength)
    {
      s.BodyLength = s.WallLength;
      s.FromWalls = true;
    }
  }
  return s;
}

double BodyTimeStep(const FlowScales& scales, double bodyLengthsPerStep)
{
  const double V = scales.ReferenceSpeed, L = scales.BodyLength;
  return V > 0.0 && L > 0.0 && bodyLengthsPerStep > 0.0 ? bodyLengthsPerStep * L / V : 0.0;
}

double TrailAttenuation(const FlowScales& scales, double dt, double trailBodyLengths)
{
  const double V = scales.ReferenceSpeed, L = scales.BodyLength;
  if (!(V > 0.0) || !(L > 0.0) || !(trailBodyLengths > 0.0) || !(dt > 0.0))
  {
    return 0.0;
  }
  return 1.0 - std::exp(-dt * V / (trailBodyLengths * L));
}

} // namespace curviflow
