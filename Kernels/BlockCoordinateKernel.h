// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BlockCoordinateKernel.h
 * @brief Coordinate (Lagrangian-Eulerian) advection over a multi-block grid as one field:
 * the texture coordinates that COORDINATES mode and the Lagrangian noise advect cross block
 * interfaces as the values of PROPERTY mode do (BlockHaloKernel.h).
 *
 * Every block's coordinates are texel positions in that block's own frame, on its extended
 * layout (ghost texels included). A ghost texel's coordinates come from its source block's
 * through the interface's index map, which is affine and so holds beyond the patch as well:
 * a coordinate outside [0, T-1] names a point of a neighbouring block (or of the neighbour's
 * neighbour) in the block's own frame, and interpolating coordinates gives what the whole
 * grid's interpolation gives. Where a trace ends, ResolveBlockCoordinate follows the
 * interfaces the coordinate lies beyond until it lies inside a block.
 *
 * Lost traces (that left the grid or met a hole) carry LostCoordinate in all components.
 */
#ifndef BlockCoordinateKernel_h
#define BlockCoordinateKernel_h

#include "BlockHaloKernel.h"
#include "CurviFlowKernelsModule.h" // for export macro
#include "LagrangianNoiseKernel.h"
#include "TextureAdvectionKernel.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace curviflow
{

/// The coordinate of a lost trace; any coordinate below LostCoordinateBelow is lost.
constexpr float LostCoordinate = -1e30f;
constexpr float LostCoordinateBelow = -1e29f;

/// Identity coordinates on extended texels [begin, end) of @p layout: each texel's own
/// position in its block's frame (ghost texels outside [0, T-1]).
CURVIFLOWKERNELS_EXPORT void ResetBlockCoordinates(
  const HaloLayout& layout, float* coords, std::int64_t begin, std::int64_t end);

/**
 * One step on a block's extended field @p f (ExtendFields): out(p) = in(backtrace(p)),
 * trilinear over the eight texels around the trace's foot (unwrapped across periodic seams
 * relative to the first corner, and wrapped back into [0, period)). Lost where the trace
 * leaves the extended texture, meets a hole, or touches a lost texel.
 */
CURVIFLOWKERNELS_EXPORT void AdvectBlockCoordinateStep(const AdvectionField& f, const float* in,
  float* out, double dt, Integrator method, std::int64_t begin, std::int64_t end,
  const SubStepRule& rule = SubStepRule());

/**
 * Refresh every ghost texel of every block's extended coordinates @p coords[b]: the gather's
 * source coordinates, interpolated in the source block's frame, mapped into the target's
 * frame through the interface (HaloPlan::Sides). Lost if a weighted source texel is.
 */
CURVIFLOWKERNELS_EXPORT void ExchangeCoordinateHalo(
  const HaloPlan& plan, const std::vector<HaloBlock>& blocks, const std::vector<float*>& coords);

/// Row-major 3x4 affine map [M | o] (x' = M x + o) of a texel position.
using AffineTexelMap = std::array<float, 12>;

/**
 * Per frame of @p plan (HaloPlan::Frames), the affine map ExchangeCoordinateHalo applies to a
 * gather's coordinates: the source block's texel positions to the target's (the inverse of
 * HaloPlan::Sides[frame], MapTexelPosition), for the GPU's coordinate exchange.
 */
CURVIFLOWKERNELS_EXPORT std::vector<AffineTexelMap> CoordinateFrameMaps(
  const HaloPlan& plan, const std::vector<HaloBlock>& blocks);

/**
 * The block that holds coordinate @p c of block @p block's frame, and @p c in that block's
 * frame: while @p c lies beyond a face (by more than round-off; the axis of the largest
 * excursion first), it crosses the interface of that face whose patch holds it, at most
 * once per block and side. Periodic axes are wrapped. False when no interface leads there
 * (the trace's origin lies outside the grid).
 */
CURVIFLOWKERNELS_EXPORT bool ResolveBlockCoordinate(
  const HaloPlan& plan, const std::vector<HaloBlock>& blocks, int& block, glm::dvec3& c);

/**
 * Lagrangian noise over blocks as one field: the shown noise of block @p block's interior
 * texels after @p steps steps from its two coordinate sets (extended layout), each resolved
 * to the block that holds its origin; noise is hashed by the texel's index in all blocks
 * (@p offsets[b] + the block's texel index), so every block has noise of its own. Lost
 * traces show the fresh noise of the texel itself. @p out has the block's interior texels.
 */
CURVIFLOWKERNELS_EXPORT void BlendBlockLagrangianNoise(const HaloPlan& plan,
  const std::vector<HaloBlock>& blocks, const std::vector<std::int64_t>& offsets, int block,
  const NoiseSchedule& schedule, int steps, const float* coords0, const float* coords1, float* out);

} // namespace curviflow

#endif
