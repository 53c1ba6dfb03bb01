// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ShadingBasisKernel.h
 * @brief What gradient shading of a C-Space texture needs to light it right in P-Space: the
 * P-Space gradient of each C-Space coordinate, grad_x xi_a (the rows of M^-1, M = dx/dxi).
 *
 * A texture value f(xi) has the P-Space gradient grad_x f = sum_a (df/dxi_a) grad_x xi_a
 * (M^-T grad_xi f), so a shader that differences the texture along its three axes and weighs
 * the differences by these rows lights stretched and sheared cells correctly. Plain C++ over
 * arrays (x fastest); the rows are regularised where M is singular (SolveRegularised).
 */
#ifndef ShadingBasisKernel_h
#define ShadingBasisKernel_h

#include "CSpaceTransformKernel.h"
#include "CurviFlowKernelsModule.h" // for export macro

#include <cstdint>

namespace curviflow
{

/// Rows a = 0..2 of M^-1 at nodes [begin, end): 9 doubles per node (row 0, row 1, row 2).
CURVIFLOWKERNELS_EXPORT void NodeInverseJacobianRows(
  const StructuredGrid& grid, double tolerance, std::int64_t begin, std::int64_t end, double* rows);

/**
 * The rows of every node (NodeInverseJacobianRows, @p rows) at texels [begin, end) of a
 * texture with @p axes, trilinear in index space, row a scaled by @p rowScale[a]: 9 floats
 * per texel into @p out (texel t at out + 9 t).
 */
CURVIFLOWKERNELS_EXPORT void TexelInverseJacobianRows(const StructuredGrid& grid,
  const double* rows, const TextureAxis axes[3], const double rowScale[3], std::int64_t begin,
  std::int64_t end, float* out);

/**
 * The texture @p values (@p dims texels, x fastest) beside their one-texel differences, four
 * floats per texel t in [begin, end) into @p rgba + 4 t: (v, v[i+1] - v[i-1], v[j+1] - v[j-1],
 * v[k+1] - v[k-1]), a neighbour beyond the lattice taken as the edge texel. A linear (or
 * nearest) sample of the differences at a point p within the box of the texel centres equals
 * the difference of the samples at p one texel either way, taken by a sampler clamped to its
 * edges (the weights are the same, shifted by a whole texel): a shader's central differences
 * in one fetch.
 */
CURVIFLOWKERNELS_EXPORT void PackValueAndDifferences(
  const float* values, const int dims[3], std::int64_t begin, std::int64_t end, float* rgba);

} // namespace curviflow

#endif
