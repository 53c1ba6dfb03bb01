// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowPlot3DHeader.h
 * @brief What a PLOT3D grid or solution file's header asks for, read without VTK, so that its
 * sizes are checked against the file's length and the machine's memory before anything is
 * allocated (VTK 9.1's vtkMultiBlockPLOT3DReader allocates what a damaged header says and
 * aborts the process when it cannot).
 *
 * A header is read under every layout PLOT3D files come in: binary (little- or big-endian,
 * with or without Fortran record markers) or ASCII; one grid or a multi-grid count first; 3D
 * or 2D. A layout is consistent when its record markers match and its sizes are positive; it
 * fits a file when the file's length can hold it (Plot3DLayout::Matches).
 */
#ifndef CurviFlowPlot3DHeader_h
#define CurviFlowPlot3DHeader_h

#include <array>
#include <string>
#include <vector>

namespace curviflow
{

/// One consistent reading of a PLOT3D header.
struct Plot3DLayout
{
  bool Ascii = false;
  bool BigEndian = false;
  bool ByteCounts = false; ///< Fortran record markers
  bool MultiGrid = false;
  int Dimensions = 3;
  std::vector<std::array<long long, 3>> Grids; ///< nodes along i, j, k (k = 1 in 2D)
  double HeaderBytes = 0.0;                    ///< the header's own bytes

  /// Nodes of all grids.
  double Nodes() const;
  /// The fewest bytes a file of this layout holds: single precision, no IBlank (a grid file),
  /// or the solution's free-stream record and its Dimensions + 2 variables (@p solution).
  double MinimumBytes(bool solution) const;
  /// The bytes of a binary grid file of this layout at @p precision bytes a coordinate (4 or
  /// 8), with IBlank or without.
  double ExactBytes(int precision, bool blanking) const;
  /// Whether a file of @p size bytes can hold this layout: a binary grid file exactly
  /// (ExactBytes at either precision, with or without IBlank, as VTK's layout detection asks);
  /// ASCII files and solution files (OVERFLOW's hold more) at least (MinimumBytes).
  bool Matches(double size, bool solution) const;
  /// "2 grids of 8 x 12 x 12 nodes and more (Fortran records, little-endian, 3D)".
  std::string Describe() const;
};

/// The consistent layouts of the header of @p bytes (the file's first bytes, at least 4 KiB or
/// all of it).
std::vector<Plot3DLayout> Plot3DLayouts(const std::string& bytes);

/// The consistent layouts of file @p path's header, with the file's @p size in bytes.
std::vector<Plot3DLayout> Plot3DFileLayouts(const std::string& path, double& size);

/// Whether file @p path reads as a PLOT3D grid or solution file: a layout of its header fits
/// its length (Plot3DLayout::Matches).
bool IsPlot3DFile(const std::string& path);

/**
 * Why PLOT3D file @p path (a grid file, or a solution file with @p solution) cannot be read:
 * what its header asks for against what the file holds (naming the file), or that no header
 * reads consistently; "" when a layout fits the file's length (Plot3DLayout::Matches).
 */
std::string ExplainPlot3DFile(const std::string& path, bool solution);

/**
 * False (with @p error) when a layout of @p path that fits the file's length holds more nodes
 * than @p memoryBytes allow at @p bytesPerNode bytes each (the smallest such layout counts);
 * true otherwise (a file no layout fits is left to the reader and ExplainPlot3DFile).
 */
bool Plot3DFitsMemory(const std::string& path, bool solution, double bytesPerNode,
  double memoryBytes, std::string& error);

} // namespace curviflow

#endif
