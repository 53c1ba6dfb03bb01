// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ChimeraDonorKernel.h
 * @brief Overlapping (Chimera) blocks: the donor of every fringe node. In the PLOT3D and
 * OVERFLOW convention a node's IBlank is 1 for a field node, 0 for a hole and negative for a
 * fringe node, whose value the flow solver interpolated from another block (-IBlank names
 * that block, counted from 1). A fringe node's donor is the cell of another block that holds
 * its position (the named block first, then every other block in order) whose eight nodes are
 * no holes; the donor position is that block's C-Space coordinate (node units). Plain C++.
 */
#ifndef ChimeraDonorKernel_h
#define ChimeraDonorKernel_h

#include "CurviFlowKernelsModule.h" // for export macro

#include <array>
#include <cstdint>
#include <vector>

namespace curviflow
{

/// One block: node counts, coordinates (3 doubles per node, i fastest) and IBlank (optional).
struct ChimeraBlock
{
  std::array<int, 3> Dims = { { 1, 1, 1 } };
  const double* Points = nullptr;
  const int* IBlank = nullptr; ///< one per node; nullptr: every node is a field node
};

/// A fringe node and where its value comes from.
struct ChimeraDonor
{
  int Block = 0;
  std::int64_t Node = 0;
  int Donor = 0;
  std::array<double, 3> Xi = { { 0.0, 0.0, 0.0 } }; ///< in the donor block, node units
};

/// What the search found besides the donors.
struct ChimeraReport
{
  std::int64_t FringeNodes = 0; ///< nodes with IBlank < 0
  std::int64_t Orphans = 0;     ///< fringe nodes without a donor cell
};

/**
 * The donors of every fringe node of @p blocks (see the file comment), in block and node
 * order. Blocks that are not 3D (an axis of one node) give no donor cells.
 */
CURVIFLOWKERNELS_EXPORT std::vector<ChimeraDonor> FindChimeraDonors(
  const std::vector<ChimeraBlock>& blocks, ChimeraReport* report);

} // namespace curviflow

#endif
