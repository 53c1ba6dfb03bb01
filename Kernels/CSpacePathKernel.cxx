// SPDX-License-Identifier: BSD-3-Clause
#include "CSpacePathKernel.h"

#include "CellLocationKernel.h"

#include <algorithm>
#include <cmath>

namespace curviflow
{

bool AdvanceCSpacePath(const AdvectionField& field, glm::dvec3& xi, double t, double maxStep)
{
  if (!(t > 0.0))
  {
    return true;
  }
  const int steps = std::max(1, int(std::ceil(t / std::max(maxStep, 1e-300))));
  const double h = t / steps;
  for (int s = 0; s < steps; ++s)
  {
    const glm::dvec3 k1 = SampleVelocity(field, xi);
    const glm::dvec3 k2 = SampleVelocity(field, xi + 0.5 * h * k1);
    const glm::dvec3 k3 = SampleVelocity(field, xi + 0.5 * h * k2);
    const glm::dvec3 k4 = SampleVelocity(field, xi + h * k3);
    glm::dvec3 next = xi + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    if (!CanonicalPosition(field, next))
    {
      return false;
    }
    xi = next;
  }
  return true;
}

std::int64_t CellOfPosition(const StructuredGrid& grid, const glm::dvec3& xi, double* meanEdge)
{
  int c[3];
  for (int a = 0; a < 3; ++a)
  {
    c[a] = grid.Dims[a] > 1 ? std::min(std::max(int(std::floor(xi[a])), 0), grid.Dims[a] - 2) : 0;
  }
  if (meanEdge)
  {
    double sum = 0.0;
    int count = 0;
    for (int a = 0; a < 3; ++a)
    {
      if (grid.Dims[a] <= 1)
      {
        continue;
      }
      const int b = (a + 1) % 3, d = (a + 2) % 3;
      for (int q = 0; q < 4; ++q)
      {
        int lo[3] = { c[0], c[1], c[2] };
        lo[b] += (grid.Dims[b] > 1) ? (q & 1) : 0;
        lo[d] += (grid.Dims[d] > 1) ? ((q >> 1) & 1) : 0;
        int hi[3] = { lo[0], lo[1], lo[2] };
        hi[a] += 1;
        sum += glm::length(grid.Point(grid.NodeIndex(hi[0], hi[1], hi[2])) -
          grid.Point(grid.NodeIndex(lo[0], lo[1], lo[2])));
        ++count;
      }
    }
    *meanEdge = count ? sum / count : 0.0;
  }
  int cd[3];
  for (int a = 0; a < 3; ++a)
  {
    cd[a] = std::max(grid.Dims[a] - 1, 1);
  }
  return (std::int64_t(c[2]) * cd[1] + c[1]) * cd[0] + c[0];
}

glm::dvec3 CSpaceToPSpace(const StructuredGrid& grid, const glm::dvec3& xi)
{
  int c[3];
  glm::dvec3 r(0.0);
  for (int a = 0; a < 3; ++a)
  {
    c[a] = grid.Dims[a] > 1 ? std::min(std::max(int(std::floor(xi[a])), 0), grid.Dims[a] - 2) : 0;
    r[a] = grid.Dims[a] > 1 ? xi[a] - c[a] : 0.0;
  }
  glm::dvec3 corners[8];
  for (int b = 0; b < 8; ++b)
  {
    int n[3];
    for (int a = 0; a < 3; ++a)
    {
      n[a] = c[a] + (grid.Dims[a] > 1 ? (b >> a) & 1 : 0);
    }
    corners[b] = grid.Point(grid.NodeIndex(n[0], n[1], n[2]));
  }
  return TrilinearPoint(corners, r);
}

std::vector<glm::dvec3> InteriorSeeds(const int dims[3], int count, std::uint64_t seed)
{
  std::vector<glm::dvec3> seeds;
  for (int s = 0; s < count; ++s)
  {
    glm::dvec3 xi;
    for (int a = 0; a < 3; ++a)
    {
      xi[a] = 1.0 + HashUniform(3 * std::uint64_t(s) + a, seed) * (dims[a] - 3);
    }
    seeds.push_back(xi);
  }
  return seeds;
}

SampleSummary SummaryOfSorted(const std::vector<double>& sorted)
{
  SampleSummary summary;
  const std::size_t m = sorted.size();
  if (m > 0)
  {
    summary.Median = sorted[m / 2];
    summary.P90 = sorted[std::min(m - 1, m * 9 / 10)];
    summary.Maximum = sorted.back();
  }
  return summary;
}

} // namespace curviflow
