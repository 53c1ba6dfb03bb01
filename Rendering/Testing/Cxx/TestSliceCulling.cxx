// SPDX-License-Identifier: BSD-3-Clause
// SliceCullingKernel alone: ZeroOver against dense sampling of the piecewise-linear function
// (clamped and not, ranges inside, across and beyond its points, a point inside a zero
// stretch); ValueBricks' ranges equal the brute-force range over random boxes of random
// values (a NaN makes its brick unbounded); OutsidePlanes on a unit cube against the planes
// of a box around it and beside it; TexelBox, TexelsPerLength and TexelsPerDepth on a
// stretched cell (and a flat one).
#include "CurviFlowTestMacros.h"
#include "SliceCullingKernel.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <random>

using namespace curviflow;

namespace
{
/// The function through @p points at @p x, as vtkPiecewiseFunction evaluates it.
double Evaluate(const std::vector<std::pair<double, double>>& points, bool clamping, double x)
{
  if (x < points.front().first)
    return clamping ? points.front().second : 0.0;
  if (x > points.back().first)
    return clamping ? points.back().second : 0.0;
  for (std::size_t p = 0; p + 1 < points.size(); ++p)
  {
    const auto& a = points[p];
    const auto& b = points[p + 1];
    if (x >= a.first && x <= b.first)
      return b.first > a.first
        ? a.second + (b.second - a.second) * (x - a.first) / (b.first - a.first)
        : std::max(a.second, b.second);
  }
  return points.back().second;
}

int CheckZeroOver()
{
  const std::vector<std::vector<std::pair<double, double>>> functions = {
    { { 0.0, 0.0 }, { 1.0, 0.8 } },
    { { 0.0, 0.0 }, { 0.3, 0.0 }, { 0.5, 0.7 }, { 0.8, 0.0 }, { 1.0, 0.0 } },
    { { 0.2, 0.5 }, { 0.6, 0.0 }, { 0.9, 0.0 } },
  };
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  int disagreements = 0, zero = 0, checked = 0;
  for (const auto& f : functions)
    for (const bool clamping : { true, false })
      for (int t = 0; t < 400; ++t)
      {
        double a = u(rng), b = u(rng);
        if (a > b)
          std::swap(a, b);
        bool dense = true;
        for (int s = 0; s <= 2000 && dense; ++s)
          dense = Evaluate(f, clamping, a + (b - a) * s / 2000.0) == 0.0;
        const bool kernel = ZeroOver(f, clamping, a, b);
        // Dense sampling can miss a sliver but never see opacity the kernel rules out.
        disagreements += kernel && !dense ? 1 : 0;
        zero += kernel ? 1 : 0;
        ++checked;
      }
  std::cout << "ZeroOver: " << zero << " of " << checked << " random ranges zero, " << disagreements
            << " where sampling finds opacity" << std::endl;
  CF_CHECK(disagreements == 0 && zero > 100);
  // Exact cases: the zero stretch of function 1, its edges, and a NaN range.
  CF_CHECK(ZeroOver(functions[1], true, 0.0, 0.3) && !ZeroOver(functions[1], true, 0.0, 0.31));
  CF_CHECK(ZeroOver(functions[1], true, 0.8, 5.0) && !ZeroOver(functions[2], true, -1.0, 0.1));
  CF_CHECK(ZeroOver(functions[2], false, -1.0, 0.1) && !ZeroOver(functions[0], true, 0.0, 1e-9));
  CF_CHECK(!ZeroOver(functions[0], true, std::nan(""), 0.0));
  return EXIT_SUCCESS;
}

int CheckBricks()
{
  const std::array<int, 3> dims{ { 13, 7, 9 } };
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> v(std::size_t(dims[0]) * dims[1] * dims[2]);
  for (float& x : v)
    x = u(rng);
  ValueBricks bricks;
  bricks.Build(v.data(), dims);
  int wrong = 0;
  for (int t = 0; t < 200; ++t)
  {
    std::array<int, 3> lo, hi;
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::uniform_int_distribution<int>(0, dims[a] - 1)(rng);
      hi[a] = std::uniform_int_distribution<int>(lo[a], dims[a] - 1)(rng);
    }
    double min, max, bmin = 2.0, bmax = -1.0;
    bricks.Range(lo, hi, min, max);
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i)
        {
          bmin = std::min(bmin, double(v[(std::size_t(k) * dims[1] + j) * dims[0] + i]));
          bmax = std::max(bmax, double(v[(std::size_t(k) * dims[1] + j) * dims[0] + i]));
        }
    // Bricks cover whole 4^3 blocks: their range holds the box's.
    wrong += (min <= bmin && max >= bmax) ? 0 : 1;
  }
  v[5] = std::numeric_limits<float>::quiet_NaN();
  bricks.Build(v.data(), dims);
  double min, max;
  bricks.Range({ { 5, 0, 0 } }, { { 5, 0, 0 } }, min, max);
  std::cout << "ValueBricks: " << wrong << " of 200 boxes outside their bricks' range; a NaN "
            << "texel's brick: [" << min << ", " << max << "]" << std::endl;
  CF_CHECK(wrong == 0 && std::isinf(min) && std::isinf(max));
  return EXIT_SUCCESS;
}

int CheckGeometry()
{
  Hexahedron cube;
  for (int c = 0; c < 8; ++c)
  {
    cube.X[c] = glm::dvec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
    cube.Xi[c] = glm::dvec3(3.0 + (c & 1), 2.0 + ((c >> 1) & 1), (c >> 2) & 1);
  }
  // A box [-1, 2]^3 around the cube, then one beside it (x in [1.5, 3]).
  std::vector<std::array<double, 4>> around = { { { 1, 0, 0, 1 } }, { { -1, 0, 0, 2 } },
    { { 0, 1, 0, 1 } }, { { 0, -1, 0, 2 } }, { { 0, 0, 1, 1 } }, { { 0, 0, -1, 2 } } };
  std::vector<std::array<double, 4>> beside = around;
  beside[0] = { { 1, 0, 0, -1.5 } };
  std::vector<std::array<double, 4>> touching = around;
  touching[0] = { { 1, 0, 0, -0.5 } }; // x >= 0.5 cuts the cube
  CF_CHECK(!OutsidePlanes(cube, around) && OutsidePlanes(cube, beside));
  CF_CHECK(!OutsidePlanes(cube, touching));
  // A block of 10 x 5 x 2 nodes sampled at 19 x 5 x 2 texels; the cell stretched 4x along x.
  Hexahedron cell = cube;
  for (int c = 0; c < 8; ++c)
    cell.X[c].x *= 4.0;
  std::array<int, 3> lo, hi;
  TexelBox(cell, { { 10, 5, 2 } }, { { 19, 5, 2 } }, 1, lo, hi);
  const double perLength = TexelsPerLength(cell, { { 10, 5, 2 } }, { { 19, 5, 2 } });
  std::cout << "TexelBox: " << lo[0] << ".." << hi[0] << ", " << lo[1] << ".." << hi[1] << ", "
            << lo[2] << ".." << hi[2] << "; texels per length " << perLength << std::endl;
  CF_CHECK(lo[0] == 5 && hi[0] == 9 && lo[1] == 1 && hi[1] == 4 && lo[2] == 0 && hi[2] == 1);
  CF_CHECK(std::abs(perLength - 1.0) < 1e-12); // (2 texels over 4 along x, 1 over 1 along y)
  // Texel steps per length along a direction: x 2 texels over 4 (0.5), y 1 over 1, z 1 over 1;
  // along (1, 1, 0)/sqrt 2 the larger of 0.5 and 1 times 1/sqrt 2; a flat cell: infinity.
  const double alongX = TexelsPerDepth(cell, { 1, 0, 0 }, { { 10, 5, 2 } }, { { 19, 5, 2 } });
  const double alongY = TexelsPerDepth(cell, { 0, 1, 0 }, { { 10, 5, 2 } }, { { 19, 5, 2 } });
  const double diagonal =
    TexelsPerDepth(cell, glm::normalize(glm::dvec3(1, 1, 0)), { { 10, 5, 2 } }, { { 19, 5, 2 } });
  Hexahedron flat = cell;
  for (int c = 0; c < 8; ++c)
    flat.X[c].z = 0.0;
  const double degenerate = TexelsPerDepth(flat, { 0, 0, 1 }, { { 10, 5, 2 } }, { { 19, 5, 2 } });
  std::cout << "texels per depth: along x " << alongX << ", y " << alongY << ", diagonal "
            << diagonal << ", flat cell " << degenerate << std::endl;
  CF_CHECK(std::abs(alongX - 0.5) < 1e-12 && std::abs(alongY - 1.0) < 1e-12);
  CF_CHECK(std::abs(diagonal - 1.0 / std::sqrt(2.0)) < 1e-12 && std::isinf(degenerate));
  return EXIT_SUCCESS;
}
} // namespace

int TestSliceCulling(int, char*[])
{
  if (CheckZeroOver() != EXIT_SUCCESS || CheckBricks() != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return CheckGeometry();
}
