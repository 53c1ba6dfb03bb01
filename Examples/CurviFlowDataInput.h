// SPDX-License-Identifier: BSD-3-Clause
// The data files the example programs read besides PLOT3D: structured grids in VTK's XML
// formats (.vts, .pvts, .vtm of structured grids) and CGNS (every structured zone of every
// base, through VTK's vtkCGNSReader), with the velocity array chosen and, where it is cell
// data, moved to the points.
#ifndef CurviFlowDataInput_h
#define CurviFlowDataInput_h

#include "vtkMultiBlockDataSet.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"

#include <string>
#include <vector>

namespace cfexample
{
/// One structured grid (Multi null), or several as a flat multi-block (Grid: the first).
struct DataInput
{
  vtkSmartPointer<vtkStructuredGrid> Grid;
  vtkSmartPointer<vtkMultiBlockDataSet> Multi;
};

/**
 * Read @p path by its extension (.vts, .pvts, .vtm, .cgns; case-insensitive). The structured
 * grids of the file, in traversal order, become the blocks; @p blocks keeps only those
 * indices (empty: all). @p vectors names the velocity ("" for "Velocity", else the active
 * point vectors): a point array, or a cell array moved to the points (vtkCellDataToPointData,
 * the average of the cells around each node); it becomes the active vectors "Velocity" is
 * looked up as. False with @p error naming the problem: an unknown extension, an unreadable
 * file, a block that is not a structured grid or has no cell, a missing or non-3-component
 * velocity, a block index out of range.
 */
bool ReadDataFile(const std::string& path, const std::vector<int>& blocks,
  const std::string& vectors, DataInput& out, std::string& error);

/// ReadDataFile's work on the data object @p data read from @p path.
bool SelectBlocks(vtkDataObject* data, const std::string& path, const std::vector<int>& blocks,
  const std::string& vectors, DataInput& out, std::string& error);

/// The block indices of a comma-separated list ("0,2,3"); false for anything else.
bool ParseBlockList(const std::string& text, std::vector<int>& blocks);
} // namespace cfexample

#endif
