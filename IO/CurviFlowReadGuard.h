// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowReadGuard.h
 * @brief vtkCurviFlowReader's checks before a VTK reader allocates what a file's header asks
 * for: VTK 9.1's readers allocate the sizes a damaged header states and abort the process
 * when the allocation fails (PLOT3D grids, XML extents), so the sizes are checked first,
 * against the file's length where the format allows (CurviFlowPlot3DHeader.h) and against
 * the machine's memory always.
 */
#ifndef CurviFlowReadGuard_h
#define CurviFlowReadGuard_h

#include <string>

class vtkAlgorithm;

namespace curviflow
{

/// The machine's physical memory in bytes.
double MachineMemoryBytes();

/**
 * Whether VTK's reader @p reader of data file @p path (with PLOT3D solution file @p q, else
 * "") can read without allocating what a damaged header asks for; its error messages are
 * collected into @p messages.
 * - PLOT3D: both files' nodes fit the memory (Plot3DFitsMemory), a layout of each header fits
 *   the file's length (else the error names what the header asks for: ExplainPlot3DFile),
 *   and the reader's layout detection (its RequestInformation: the layout whose sizes match
 *   the file's length) succeeds (VTK 9.1 reads on after a failed detection).
 * - XML structured grids (.vts, .pvts, and those a .vtm lists): the whole extent of each,
 *   from its header (RequestInformation), fits the memory.
 * - A PLOT3D meta file (.p3d): every grid and solution file it lists has a header that a
 *   layout fits, with nodes that fit the memory (as above; @p reader is not used).
 * - CGNS: the nodes of its zones, from the zones' headers, fit the memory, and no zone has a
 *   size below 1 (@p reader is not used).
 * False with @p error otherwise.
 */
bool ReadableSizes(vtkAlgorithm* reader, const std::string& messages, const std::string& path,
  const std::string& q, std::string& error);

/// The last extension of @p path in lower case, with its dot (".vts"; "" when none).
std::string LowerExtension(const std::string& path);

/// Whether @p path is of a type vtkCurviFlowReader reads, by its extension (.vts, .pvts, .vtm,
/// .cgns, .pvd, .p3d, .xyz, .q; case-insensitive), or for any other a file whose header reads
/// as PLOT3D (IsPlot3DFile). Its content is not checked further.
bool IsReadableFileType(const std::string& path);

} // namespace curviflow

#endif
