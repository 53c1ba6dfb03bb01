// SPDX-License-Identifier: BSD-3-Clause
// The resampling stage of CSpaceTransformKernel.h: node fields onto texels.
#include "CSpaceTransformKernel.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace curviflow
{

namespace
{
/// One texel per node along every axis: texel n is node n.
bool IsIdentity(const StructuredGrid& grid, const TextureAxis axes[3])
{
  return axes[0].Texels == grid.Dims[0] && axes[1].Texels == grid.Dims[1] &&
    axes[2].Texels == grid.Dims[2];
}

/// The texel's flags from its node's and its cell's.
inline std::uint8_t TexelFlags(std::uint8_t nodeFlags, std::uint8_t cellFlags)
{
  std::uint8_t fl = 0;
  fl |= (nodeFlags & NodeBlanked) ? TexelBlanked : 0;
  fl |= (nodeFlags & NodeRegularised) ? TexelRegularised : 0;
  fl |= (nodeFlags & NodeSanitised) ? TexelSanitised : 0;
  fl |= (cellFlags & CellFolded) ? TexelFolded : 0;
  fl |= (cellFlags & CellDegenerate) ? TexelDegenerate : 0;
  fl |= (cellFlags & CellHidden) ? TexelBlanked : 0;
  return fl;
}

/**
 * ResampleTexels for the identity (IsIdentity): the trilinear weights are 1 at the texel's
 * node and 0 elsewhere, so each texel copies its node; its cell is the one the general path
 * takes (the cell starting at the node, the last one on the upper faces).
 */
template <typename Real>
void CopyNodesToTexels(const StructuredGrid& grid, const NodeField& nodes,
  const std::uint8_t* cellFlags, const double scale[3], std::int64_t begin, std::int64_t end,
  Real* velocity, Real* det, Real* rcond, std::uint8_t* valid, std::uint8_t* flags)
{
  const int nx = grid.Dims[0], ny = grid.Dims[1];
  int cd[3], lastCell[3];
  for (int a = 0; a < 3; ++a)
  {
    cd[a] = std::max(grid.Dims[a] - 1, 1);
    lastCell[a] = std::max(grid.Dims[a] - 2, 0);
  }
  int i = int(begin % nx), j = int((begin / nx) % ny), k = int(begin / (std::int64_t(nx) * ny));
  for (std::int64_t n = begin; n < end; ++n)
  {
    const std::int64_t cell =
      (std::int64_t(std::min(k, lastCell[2])) * cd[1] + std::min(j, lastCell[1])) * cd[0] +
      std::min(i, lastCell[0]);
    const std::uint8_t fl = TexelFlags(nodes.Flags[n], cellFlags ? cellFlags[cell] : 0);
    const bool ok = !(fl & (TexelBlanked | TexelSanitised));
    for (int a = 0; a < 3; ++a)
    {
      velocity[3 * n + a] = ok ? Real(nodes.U[3 * n + a] * scale[a]) : Real(0);
    }
    det[n] = Real(nodes.Det[n]);
    rcond[n] = Real(std::min(1.0, nodes.RCond[n]));
    valid[n] = ok ? 1 : 0;
    flags[n] = fl;
    if (++i == nx)
    {
      i = 0;
      if (++j == ny)
      {
        j = 0;
        ++k;
      }
    }
  }
}
/// A node column of a texel row, interpolated bilinearly in (j, k).
struct RowNode
{
  glm::dvec3 U{ 0.0 };
  double Det = 0.0;
  double RCond = 1.0;
  std::uint8_t Flags = 0;
};

/// Fill @p row: for each i, the nodes at i + @p base + @p off[q] weighted by @p w[q].
void InterpolateRow(const NodeField& nodes, std::int64_t base, const double w[4],
  const std::int64_t off[4], std::vector<RowNode>& row)
{
  for (std::size_t i = 0; i < row.size(); ++i)
  {
    RowNode r;
    for (int q = 0; q < 4; ++q)
    {
      const std::int64_t p = base + std::int64_t(i) + off[q];
      r.U += w[q] * glm::dvec3(nodes.U[3 * p], nodes.U[3 * p + 1], nodes.U[3 * p + 2]);
      r.Det += w[q] * nodes.Det[p];
      r.RCond = w[q] != 0.0 ? std::min(r.RCond, nodes.RCond[p]) : r.RCond;
      r.Flags |= w[q] != 0.0 ? nodes.Flags[p] : std::uint8_t(0);
    }
    row[i] = r;
  }
}
} // namespace

template <typename Real>
void ResampleTexels(const StructuredGrid& grid, const NodeField& nodes,
  const std::uint8_t* cellFlags, const TextureAxis axes[3], std::int64_t begin, std::int64_t end,
  Real* velocity, Real* det, Real* rcond, std::uint8_t* valid, std::uint8_t* flags)
{
  const int t0 = axes[0].Texels, t1 = axes[1].Texels;
  int cd[3];
  double scale[3];
  for (int a = 0; a < 3; ++a)
  {
    cd[a] = std::max(grid.Dims[a] - 1, 1);
    scale[a] = axes[a].VelocityScale();
  }
  if (IsIdentity(grid, axes))
  {
    CopyNodesToTexels(
      grid, nodes, cellFlags, scale, begin, end, velocity, det, rcond, valid, flags);
    return;
  }
  // Per axis, each texel's cell and fraction (the same for every row).
  std::vector<int> cellOf[3];
  std::vector<double> fracOf[3];
  for (int a = 0; a < 3; ++a)
  {
    cellOf[a].assign(axes[a].Texels, 0);
    fracOf[a].assign(axes[a].Texels, 0.0);
    for (int t = 0; grid.Dims[a] > 1 && t < axes[a].Texels; ++t)
    {
      const double xi = axes[a].XiOfTexel(t);
      cellOf[a][t] = std::min(std::max(int(std::floor(xi)), 0), grid.Dims[a] - 2);
      fracOf[a][t] = std::min(std::max(xi - cellOf[a][t], 0.0), 1.0);
    }
  }
  // The texels of one row share their (j, k) cell and fractions: each row first interpolates
  // the node columns i = 0 .. Dims[0]-1 bilinearly in (j, k), then each texel linearly in i.
  // Corners of weight 0 neither bound the condition nor pass on their flags.
  const std::int64_t sy = grid.Dims[0], sz = std::int64_t(grid.Dims[0]) * grid.Dims[1];
  const std::int64_t stepY = grid.Dims[1] > 1 ? sy : 0, stepZ = grid.Dims[2] > 1 ? sz : 0;
  const int stepX = grid.Dims[0] > 1 ? 1 : 0;
  std::vector<RowNode> row(grid.Dims[0]);
  int rowOf[2] = { -1, -1 };
  int t[3] = { int(begin % t0), int((begin / t0) % t1), int(begin / (std::int64_t(t0) * t1)) };
  for (std::int64_t n = begin; n < end; ++n)
  {
    const int c[3] = { cellOf[0][t[0]], cellOf[1][t[1]], cellOf[2][t[2]] };
    const double f0 = fracOf[0][t[0]];
    if (t[1] != rowOf[0] || t[2] != rowOf[1])
    {
      rowOf[0] = t[1];
      rowOf[1] = t[2];
      const double f1 = fracOf[1][t[1]], f2 = fracOf[2][t[2]];
      const double w[4] = { (1.0 - f1) * (1.0 - f2), f1 * (1.0 - f2), (1.0 - f1) * f2, f1 * f2 };
      const std::int64_t off[4] = { 0, stepY, stepZ, stepY + stepZ };
      InterpolateRow(nodes, c[1] * sy + c[2] * sz, w, off, row);
    }
    if (++t[0] == t0)
    {
      t[0] = 0;
      if (++t[1] == t1)
      {
        t[1] = 0;
        ++t[2];
      }
    }
    const RowNode& a = row[c[0]];
    const RowNode& b = row[c[0] + stepX];
    const double wa = 1.0 - f0, wb = f0;
    const glm::dvec3 u = wa * a.U + wb * b.U;
    const double d = wa * a.Det + wb * b.Det;
    const double rc = std::min(wa != 0.0 ? a.RCond : 1.0, wb != 0.0 ? b.RCond : 1.0);
    const std::uint8_t nodeFlags = (wa != 0.0 ? a.Flags : 0) | (wb != 0.0 ? b.Flags : 0);
    const std::uint8_t fl = TexelFlags(
      nodeFlags, cellFlags ? cellFlags[(std::int64_t(c[2]) * cd[1] + c[1]) * cd[0] + c[0]] : 0);
    const bool ok = !(fl & (TexelBlanked | TexelSanitised));
    for (int a = 0; a < 3; ++a)
    {
      velocity[3 * n + a] = ok ? Real(u[a] * scale[a]) : Real(0);
    }
    det[n] = Real(d);
    rcond[n] = Real(rc);
    valid[n] = ok ? 1 : 0;
    flags[n] = fl;
  }
}

template CURVIFLOWKERNELS_EXPORT void ResampleTexels<float>(const StructuredGrid&, const NodeField&,
  const std::uint8_t*, const TextureAxis[3], std::int64_t, std::int64_t, float*, float*, float*,
  std::uint8_t*, std::uint8_t*);
template CURVIFLOWKERNELS_EXPORT void ResampleTexels<double>(const StructuredGrid&,
  const NodeField&, const std::uint8_t*, const TextureAxis[3], std::int64_t, std::int64_t, double*,
  double*, double*, std::uint8_t*, std::uint8_t*);

} // namespace curviflow
