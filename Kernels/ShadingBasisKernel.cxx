// SPDX-License-Identifier: BSD-3-Clause
#include "ShadingBasisKernel.h"

#include <algorithm>
#include <cmath>

namespace curviflow
{

void NodeInverseJacobianRows(
  const StructuredGrid& grid, double tolerance, std::int64_t begin, std::int64_t end, double* rows)
{
  const int nx = grid.Dims[0], ny = grid.Dims[1];
  for (std::int64_t n = begin; n < end; ++n)
  {
    const int i = int(n % nx), j = int((n / nx) % ny), k = int(n / (std::int64_t(nx) * ny));
    const glm::dmat3 m = NodeJacobian(grid, i, j, k);
    // Column c of M^-1 solves M u = e_c; row a of M^-1 is (u_0[a], u_1[a], u_2[a]).
    for (int c = 0; c < 3; ++c)
    {
      glm::dvec3 e(0.0);
      e[c] = 1.0;
      const glm::dvec3 u = SolveRegularised(m, e, tolerance).U;
      for (int a = 0; a < 3; ++a)
      {
        rows[9 * n + 3 * a + c] = u[a];
      }
    }
  }
}

void TexelInverseJacobianRows(const StructuredGrid& grid, const double* rows,
  const TextureAxis axes[3], const double rowScale[3], std::int64_t begin, std::int64_t end,
  float* out)
{
  const int t0 = axes[0].Texels, t1 = axes[1].Texels;
  for (std::int64_t n = begin; n < end; ++n)
  {
    const int t[3] = { int(n % t0), int((n / t0) % t1), int(n / (std::int64_t(t0) * t1)) };
    int c[3];
    double f[3];
    for (int a = 0; a < 3; ++a)
    {
      const double xi = axes[a].XiOfTexel(t[a]);
      c[a] = grid.Dims[a] > 1 ? std::min(std::max(int(std::floor(xi)), 0), grid.Dims[a] - 2) : 0;
      f[a] = grid.Dims[a] > 1 ? std::min(std::max(xi - c[a], 0.0), 1.0) : 0.0;
    }
    double sum[9] = {};
    for (int corner = 0; corner < 8; ++corner)
    {
      const int o[3] = { corner & 1, (corner >> 1) & 1, corner >> 2 };
      double w = 1.0;
      for (int a = 0; a < 3; ++a)
      {
        w *= o[a] ? f[a] : 1.0 - f[a];
      }
      if (w == 0.0)
      {
        continue;
      }
      const double* r = rows + 9 * grid.NodeIndex(c[0] + o[0], c[1] + o[1], c[2] + o[2]);
      for (int v = 0; v < 9; ++v)
      {
        sum[v] += w * r[v];
      }
    }
    for (int v = 0; v < 9; ++v)
    {
      out[9 * n + v] = static_cast<float>(sum[v] * rowScale[v / 3]);
    }
  }
}

void PackValueAndDifferences(
  const float* values, const int dims[3], std::int64_t begin, std::int64_t end, float* rgba)
{
  const std::int64_t nx = dims[0], ny = dims[1], nxy = nx * ny;
  const std::int64_t stride[3] = { 1, nx, nxy };
  for (std::int64_t n = begin; n < end; ++n)
  {
    const std::int64_t c[3] = { n % nx, (n / nx) % ny, n / nxy };
    float* out = rgba + 4 * n;
    out[0] = values[n];
    for (int a = 0; a < 3; ++a)
    {
      const std::int64_t up = c[a] + 1 < dims[a] ? n + stride[a] : n;
      const std::int64_t down = c[a] > 0 ? n - stride[a] : n;
      out[1 + a] = values[up] - values[down];
    }
  }
}

} // namespace curviflow
