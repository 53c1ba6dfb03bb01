// SPDX-License-Identifier: BSD-3-Clause
/**
 * Block-to-block interfaces of a multi-block structured grid, found from the geometry.
 *
 * Two blocks meet where a patch of one block's boundary face coincides node by node with a
 * patch of another's (within a tolerance relative to the blocks' bounding-box diagonal). The
 * index map between them is affine with a signed permutation, as CGNS GridConnectivity1to1's
 * Transform: node p of block A's patch is node OriginB + T (p - BeginA) of block B, where
 * Transform[a] = +-(b + 1) says that A's axis a runs along B's axis b, forwards or backwards.
 * A face may be split between several neighbours (one interface each); blocks that touch
 * along an edge or a corner only, and faces that touch without matching nodes, are no
 * interface. A block's own periodic seams are not looked for here.
 */
#ifndef BlockConnectivityKernel_h
#define BlockConnectivityKernel_h

#include "CurviFlowKernelsModule.h" // for export macro

#include <array>
#include <cstdint>
#include <vector>

namespace curviflow
{

/// One block: its node counts and coordinates (3 doubles per node, i fastest).
struct BlockNodes
{
  std::array<int, 3> Dims = { { 1, 1, 1 } };
  const double* Points = nullptr;
};

/// A matched patch between two blocks.
struct BlockInterface
{
  int BlockA = 0, BlockB = 0;
  int FaceA = 0, FaceB = 0; ///< 0..5: imin, imax, jmin, jmax, kmin, kmax
  /// The patch's node index box on each block (inclusive): lo i, j, k then hi i, j, k.
  std::array<int, 6> RangeA = { { 0, 0, 0, 0, 0, 0 } };
  std::array<int, 6> RangeB = { { 0, 0, 0, 0, 0, 0 } };
  std::array<int, 3> Transform = { { 1, 2, 3 } };
  /// Block B's node of RangeA's low corner.
  std::array<int, 3> OriginB = { { 0, 0, 0 } };
  std::int64_t Nodes = 0; ///< matched node pairs

  /// Block B's node index of block A's node @p ijkA (which must lie in RangeA).
  CURVIFLOWKERNELS_EXPORT std::array<int, 3> MapToB(const std::array<int, 3>& ijkA) const;
};

/// What the search found besides the interfaces.
struct ConnectivityReport
{
  /// Pairs of faces that share nodes but whose shared nodes form no node-by-node patch with
  /// an index map (touching but non-matching faces, or patches thinner than one cell).
  int RejectedContacts = 0;
  /// Boundary faces (of axes with more than one node) with no interface at all.
  int UnmatchedFaces = 0;
};

/**
 * The interfaces between @p blocks: nodes coincide within @p relativeTolerance times the
 * diagonal of all blocks' bounding box. Each interface is listed once (BlockA < BlockB, or
 * the lower face first within one block). Runs in time linear in the boundary nodes.
 */
CURVIFLOWKERNELS_EXPORT std::vector<BlockInterface> FindBlockInterfaces(
  const std::vector<BlockNodes>& blocks, double relativeTolerance, ConnectivityReport* report);

/// Per block, the ghost layers of its six faces in StructuredGrid::Ghost's layout (empty for
/// a face without an interface; NaN at face nodes no interface covers).
using GhostLayers = std::array<std::vector<double>, 6>;

/**
 * The ghost layers of @p blocks across @p interfaces: at every patch node of either side the
 * partner block's node one step beyond the face (into the partner).
 */
CURVIFLOWKERNELS_EXPORT std::vector<GhostLayers> InterfaceGhostLayers(
  const std::vector<BlockNodes>& blocks, const std::vector<BlockInterface>& interfaces);

} // namespace curviflow

#endif
