// SPDX-License-Identifier: BSD-3-Clause
#include "CellLocationKernel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace curviflow
{

glm::dvec3 TrilinearPoint(const glm::dvec3 c[8], const glm::dvec3& r)
{
  glm::dvec3 x(0.0);
  for (int b = 0; b < 8; ++b)
  {
    const double w =
      ((b & 1) ? r.x : 1.0 - r.x) * ((b & 2) ? r.y : 1.0 - r.y) * ((b & 4) ? r.z : 1.0 - r.z);
    x += w * c[b];
  }
  return x;
}

glm::dmat3 TrilinearJacobian(const glm::dvec3 c[8], const glm::dvec3& r)
{
  glm::dmat3 m(0.0);
  for (int b = 0; b < 8; ++b)
  {
    const double wx = (b & 1) ? r.x : 1.0 - r.x, sx = (b & 1) ? 1.0 : -1.0;
    const double wy = (b & 2) ? r.y : 1.0 - r.y, sy = (b & 2) ? 1.0 : -1.0;
    const double wz = (b & 4) ? r.z : 1.0 - r.z, sz = (b & 4) ? 1.0 : -1.0;
    m[0] += sx * wy * wz * c[b];
    m[1] += wx * sy * wz * c[b];
    m[2] += wx * wy * sz * c[b];
  }
  return m;
}

bool InvertTrilinear(
  const glm::dvec3 corners[8], const glm::dvec3& point, glm::dvec3& r, double tolerance)
{
  // Relative to corner 0 (exact subtractions for a nearby point): far from the origin the
  // residual keeps its precision relative to the cell's size.
  glm::dvec3 c[8];
  for (int b = 0; b < 8; ++b)
  {
    c[b] = corners[b] - corners[0];
  }
  const glm::dvec3 x = point - corners[0];
  double diameter = 0.0;
  for (int b = 0; b < 8; ++b)
  {
    diameter = std::max(diameter, glm::length(c[b] - c[7 - b]));
  }
  if (!(diameter > 0.0))
  {
    return false;
  }
  r = glm::dvec3(0.5);
  for (int it = 0; it < 50; ++it)
  {
    const glm::dvec3 f = TrilinearPoint(c, r) - x;
    if (glm::length(f) <= tolerance * diameter)
    {
      const double e = 1e-6;
      return r.x >= -e && r.y >= -e && r.z >= -e && r.x <= 1 + e && r.y <= 1 + e && r.z <= 1 + e;
    }
    const glm::dmat3 j = TrilinearJacobian(c, r);
    const NodeSolution s = SolveRegularised(j, f, 1e-12);
    if (s.Regularised)
    {
      return false;
    }
    r -= s.U;
    // Keep iterates near the cell: far outside, the trilinear map is meaningless.
    r = glm::clamp(r, glm::dvec3(-1.0), glm::dvec3(2.0));
  }
  return false;
}

void StructuredCellLocator::CellCorners(std::int64_t cell, glm::dvec3 c[8]) const
{
  const int cd0 = this->Grid.Dims[0] - 1, cd1 = this->Grid.Dims[1] - 1;
  const int ci = int(cell % cd0), cj = int((cell / cd0) % cd1),
            ck = int(cell / (std::int64_t(cd0) * cd1));
  for (int b = 0; b < 8; ++b)
  {
    c[b] = this->Grid.Point(
      this->Grid.NodeIndex(ci + (b & 1), cj + ((b >> 1) & 1), ck + ((b >> 2) & 1)));
  }
}

bool StructuredCellLocator::Build(const StructuredGrid& grid)
{
  this->Grid = grid;
  if (grid.Dims[0] < 2 || grid.Dims[1] < 2 || grid.Dims[2] < 2)
  {
    return false;
  }
  const std::int64_t ncells = NumberOfCells(grid);
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (std::int64_t n = 0; n < grid.NumberOfNodes(); ++n)
  {
    lo = glm::min(lo, grid.Point(n));
    hi = glm::max(hi, grid.Point(n));
  }
  const glm::dvec3 ext = glm::max(hi - lo, glm::dvec3(1e-300));
  // About one cell per bin on average, distributed like the bounding box.
  const double vol = ext.x * ext.y * ext.z;
  const double side = std::cbrt(vol / double(ncells));
  for (int a = 0; a < 3; ++a)
  {
    this->Bins[a] =
      std::max(1, std::min(256, int(std::ceil(ext[a] / std::max(side, 1e-300 * ext[a])))));
    this->BinSize[a] = ext[a] / this->Bins[a];
  }
  this->Lo = lo;
  const std::int64_t nbins = std::int64_t(this->Bins[0]) * this->Bins[1] * this->Bins[2];
  std::vector<std::int64_t> count(nbins + 1, 0);
  auto binRange = [&](std::int64_t cell, int b0[3], int b1[3])
  {
    glm::dvec3 c[8];
    this->CellCorners(cell, c);
    glm::dvec3 clo = c[0], chi = c[0];
    for (int b = 1; b < 8; ++b)
    {
      clo = glm::min(clo, c[b]);
      chi = glm::max(chi, c[b]);
    }
    for (int a = 0; a < 3; ++a)
    {
      b0[a] = std::max(
        0, std::min(this->Bins[a] - 1, int(std::floor((clo[a] - lo[a]) / this->BinSize[a]))));
      b1[a] = std::max(
        0, std::min(this->Bins[a] - 1, int(std::floor((chi[a] - lo[a]) / this->BinSize[a]))));
    }
  };
  for (int pass = 0; pass < 2; ++pass)
  {
    std::vector<std::int64_t> fill;
    if (pass == 1)
    {
      for (std::int64_t b = 0; b < nbins; ++b)
      {
        count[b + 1] += count[b];
      }
      this->Offsets = count;
      this->Cells.assign(count[nbins], 0);
      fill.assign(count.begin(), count.end() - 1);
    }
    for (std::int64_t cell = 0; cell < ncells; ++cell)
    {
      int b0[3], b1[3];
      binRange(cell, b0, b1);
      for (int k = b0[2]; k <= b1[2]; ++k)
        for (int j = b0[1]; j <= b1[1]; ++j)
          for (int i = b0[0]; i <= b1[0]; ++i)
          {
            const std::int64_t bin = (std::int64_t(k) * this->Bins[1] + j) * this->Bins[0] + i;
            if (pass == 0)
            {
              ++count[bin + 1];
            }
            else
            {
              this->Cells[fill[bin]++] = cell;
            }
          }
    }
  }
  return true;
}

bool StructuredCellLocator::Locate(const glm::dvec3& x, glm::dvec3& xi) const
{
  if (this->Offsets.empty())
  {
    return false;
  }
  int b[3];
  for (int a = 0; a < 3; ++a)
  {
    const double f = (x[a] - this->Lo[a]) / this->BinSize[a];
    if (!(f >= -1e-9 * this->Bins[a] && f <= this->Bins[a] * (1.0 + 1e-9)))
    {
      return false;
    }
    b[a] = std::max(0, std::min(this->Bins[a] - 1, int(std::floor(f))));
  }
  const std::int64_t bin = (std::int64_t(b[2]) * this->Bins[1] + b[1]) * this->Bins[0] + b[0];
  const int cd0 = this->Grid.Dims[0] - 1, cd1 = this->Grid.Dims[1] - 1;
  for (std::int64_t q = this->Offsets[bin]; q < this->Offsets[bin + 1]; ++q)
  {
    const std::int64_t cell = this->Cells[q];
    glm::dvec3 c[8], r;
    this->CellCorners(cell, c);
    if (InvertTrilinear(c, x, r))
    {
      r = glm::clamp(r, glm::dvec3(0.0), glm::dvec3(1.0));
      xi = glm::dvec3(double(cell % cd0), double((cell / cd0) % cd1),
             double(cell / (std::int64_t(cd0) * cd1))) +
        r;
      return true;
    }
  }
  return false;
}

} // namespace curviflow
