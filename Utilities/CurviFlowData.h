// SPDX-License-Identifier: BSD-3-Clause
// Header-only helpers shared by CurviFlow's tests, benchmarks and example programs: where the
// real CFD data sets are, and reading one of their grids. Needs VTK::IOParallel.
#ifndef CurviFlowData_h
#define CurviFlowData_h

#include "vtkMultiBlockDataSet.h"
#include "vtkMultiBlockPLOT3DReader.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"

#include <cstdlib>
#include <string>
#include <sys/stat.h>

namespace cfdata
{
inline bool FileExists(const std::string& path)
{
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

/**
 * Folder of the real data sets: @p preferred when given, else $CURVIFLOW_DATA_DIR, else the
 * CURVIFLOW_DATA_DIR the target was compiled with (../shared/data beside the source); "" when
 * that folder does not hold the blunt fin.
 */
inline std::string DataDirectory(const std::string& preferred = std::string())
{
  std::string dir = preferred;
  const char* env = std::getenv("CURVIFLOW_DATA_DIR");
  if (dir.empty() && env && *env)
  {
    dir = env;
  }
#ifdef CURVIFLOW_DATA_DIR
  if (dir.empty())
  {
    dir = CURVIFLOW_DATA_DIR;
  }
#endif
  return FileExists(dir + "/bluntfin/bluntfinxyz.bin") ? dir : std::string();
}

/**
 * All blocks of a PLOT3D xyz + q pair, formats auto-detected, with the point vectors
 * "Velocity" (function 200, momentum / density); nullptr when a file is missing or unreadable.
 */
inline vtkSmartPointer<vtkMultiBlockDataSet> ReadPlot3DBlocks(
  const std::string& xyz, const std::string& q)
{
  if (!FileExists(xyz) || !FileExists(q))
  {
    return nullptr;
  }
  vtkNew<vtkMultiBlockPLOT3DReader> reader;
  reader->SetXYZFileName(xyz.c_str());
  reader->SetQFileName(q.c_str());
  reader->AutoDetectFormatOn();
  reader->SetVectorFunctionNumber(200);
  reader->Update();
  return reader->GetOutput();
}

/// Block @p block of ReadPlot3DBlocks(xyz, q); nullptr when missing.
inline vtkSmartPointer<vtkStructuredGrid> ReadPlot3D(
  const std::string& xyz, const std::string& q, int block = 0)
{
  vtkSmartPointer<vtkMultiBlockDataSet> mb = ReadPlot3DBlocks(xyz, q);
  return mb && block >= 0 && block < int(mb->GetNumberOfBlocks())
    ? vtkSmartPointer<vtkStructuredGrid>(vtkStructuredGrid::SafeDownCast(mb->GetBlock(block)))
    : nullptr;
}
} // namespace cfdata

#endif
