// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BlockHaloKernel.h
 * @brief Texture advection over a multi-block grid as one field: each block's texture is
 * padded by ghost texels on its interface faces, refreshed from the neighbours after every
 * pass through the interfaces' index maps (BlockConnectivityKernel.h).
 *
 * Layout: block b's texture of Texels[a] texels per axis becomes an extended texture with
 * Lower[a] ghost layers below texel 0 and Upper[a] above texel T-1 along every axis that has
 * an interface face (i fastest, as the block's own). A ghost texel at texel position p of
 * block A (p outside [0, T-1] along the face's axis) sits at C-Space xi = p (N-1)/(T-1); the
 * interface maps xi to block B's xi (the same affine signed permutation as the nodes), and
 * the ghost takes B's texture there by trilinear interpolation of B's interior texels. When
 * the two blocks' texels line up (one texel per node, or the same spacing) the weights are
 * 0 and 1 and a ghost is an exact copy, so the blocks advect exactly as one grid would
 * (within float round-off of the trace positions).
 *
 * Ghost texels no interface covers (the rest of a partly matched face, and the edges and
 * corners between two interface faces) are holes: they hold the inflow value and the
 * velocity of the nearest interior texel, which is exactly the padding of a block face
 * (TextureAdvectionKernel.h). A back-trace that goes deeper than the halo meets that padding.
 *
 * The plan is a list of gathers (target texel <- weighted source texels of one block), so
 * the same exchange serves blocks of one process and, with the gathers of a remote source
 * turned into send and receive lists, pieces on different MPI ranks.
 */
#ifndef BlockHaloKernel_h
#define BlockHaloKernel_h

#include "BlockConnectivityKernel.h"
#include "CurviFlowKernelsModule.h" // for export macro
#include "TextureAdvectionKernel.h"

#include <array>
#include <cstdint>
#include <vector>

namespace curviflow
{

/// One block of the multi-block texture: texels and grid nodes per axis, periodic axes.
struct HaloBlock
{
  std::array<int, 3> Texels = { { 1, 1, 1 } };
  std::array<int, 3> Nodes = { { 1, 1, 1 } };
  std::array<bool, 3> Periodic = { { false, false, false } };
};

/// A block's texture with its ghost layers.
struct HaloLayout
{
  std::array<int, 3> Texels = { { 1, 1, 1 } };
  std::array<int, 3> Lower = { { 0, 0, 0 } };
  std::array<int, 3> Upper = { { 0, 0, 0 } };

  int Dim(int a) const { return this->Texels[a] + this->Lower[a] + this->Upper[a]; }
  std::int64_t NumberOfTexels() const
  {
    return std::int64_t(this->Dim(0)) * this->Dim(1) * this->Dim(2);
  }
  /// Extended index of the block's texel (i, j, k); ghosts have indices outside [0, T).
  std::int64_t Index(int i, int j, int k) const
  {
    return (std::int64_t(k + this->Lower[2]) * this->Dim(1) + (j + this->Lower[1])) * this->Dim(0) +
      (i + this->Lower[0]);
  }
  bool HasGhosts() const
  {
    return this->Lower[0] + this->Lower[1] + this->Lower[2] + this->Upper[0] + this->Upper[1] +
      this->Upper[2] >
      0;
  }
};

/// A texel of a block that takes its value from another block (a Chimera fringe point).
struct FringeTexel
{
  int Block = 0;
  std::array<int, 3> Texel = { { 0, 0, 0 } };
  int Donor = 0;
  std::array<double, 3> DonorXi = { { 0.0, 0.0, 0.0 } }; ///< in the donor block, node units
};

/// One ghost texel's value: the weighted texels of its source block (extended indices).
struct HaloGather
{
  std::int64_t Target = 0;
  int Source = 0;
  int Frame = 0; ///< index into HaloPlan::Frames (how vectors turn from source to target)
  std::array<std::int64_t, 8> Corner = { { 0, 0, 0, 0, 0, 0, 0, 0 } };
  std::array<float, 8> Weight = { { 0, 0, 0, 0, 0, 0, 0, 0 } };
  int Corners = 0;
};

/// Everything an exchange needs.
struct HaloPlan
{
  int Width = 0;
  std::vector<HaloLayout> Layouts;
  std::vector<std::vector<HaloGather>> Gathers; ///< per target block
  /// Row-major 3x3 maps of "CSpaceVelocity" (normalised texture units) from a source block's
  /// frame to a target's, one per interface side.
  std::vector<std::array<float, 9>> Frames;
  /// Per frame, the interface it belongs to as seen from the target (the target is BlockA).
  std::vector<BlockInterface> Sides;
  /// Per target block, the gathers of its Chimera fringe texels (interior texels that take
  /// their donor block's values; Frame unused).
  std::vector<std::vector<HaloGather>> Fringe;

  std::int64_t NumberOfGathers() const;
};

/// The interface seen from block B: B's patch, A's index of B's nodes.
CURVIFLOWKERNELS_EXPORT BlockInterface InverseInterface(const BlockInterface& i);

/**
 * Block B's texel position of block A's texel position @p pA through interface @p i (whose
 * BlockA is @p a, BlockB @p b): the interface's affine index map, beyond the patch as well.
 */
CURVIFLOWKERNELS_EXPORT std::array<double, 3> MapTexelPosition(
  const BlockInterface& i, const HaloBlock& a, const HaloBlock& b, const std::array<double, 3>& pA);

/**
 * The plan for @p blocks joined by @p interfaces with ghost layers @p width texels deep on
 * every interface face (not along periodic or flat axes).
 */
CURVIFLOWKERNELS_EXPORT HaloPlan BuildHaloPlan(
  const std::vector<HaloBlock>& blocks, const std::vector<BlockInterface>& interfaces, int width);

/**
 * Add @p fringe to @p plan (BuildHaloPlan's, for the same @p blocks): after every exchange
 * each fringe texel holds its donor's texture, trilinear at the donor position (fringe
 * texels outside their donor's texels are left out).
 */
CURVIFLOWKERNELS_EXPORT void AddFringeGathers(
  const std::vector<HaloBlock>& blocks, const std::vector<FringeTexel>& fringe, HaloPlan& plan);

/// Block @p layout's interior values (@p components per texel) into the extended @p ext;
/// ghosts get @p fill.
CURVIFLOWKERNELS_EXPORT void ToExtended(
  const HaloLayout& layout, const float* interior, int components, float fill, float* ext);

/// The interior of the extended @p ext back into @p interior.
CURVIFLOWKERNELS_EXPORT void FromExtended(
  const HaloLayout& layout, const float* ext, int components, float* interior);

/// Refresh every ghost texel of every block's extended scalar texture @p values[b], then
/// every fringe texel (all fringe texels from the values before their own refresh).
CURVIFLOWKERNELS_EXPORT void ExchangeHalo(const HaloPlan& plan, const std::vector<float*>& values);

/**
 * The extended advection fields of all blocks: @p velocity[b] and @p valid[b] are resized to
 * the extended layout and filled from @p fields[b] (the blocks' own): interior copied, ghost
 * texels an interface covers take the source block's velocity turned into the target's frame
 * and are valid where all their weighted source texels are; the other ghosts are holes with
 * the nearest interior texel's velocity; the velocity is rescaled to the extended texture's
 * normalised units (the same texels per time). The returned fields point into the vectors.
 */
CURVIFLOWKERNELS_EXPORT std::vector<AdvectionField> ExtendFields(const HaloPlan& plan,
  const std::vector<AdvectionField>& fields, std::vector<std::vector<float>>& velocity,
  std::vector<std::vector<std::uint8_t>>& valid);

/**
 * Ghost layers wide enough for one step of @p dt with any of @p fields' back-traces near an
 * interface face: ceil of the largest texel displacement |u_p| dt over the texels within
 * @p maximum layers of a face, plus one for the interpolation stencil, in [1, @p maximum].
 */
CURVIFLOWKERNELS_EXPORT int HaloWidthFor(
  const std::vector<AdvectionField>& fields, double dt, int maximum);

} // namespace curviflow

#endif
