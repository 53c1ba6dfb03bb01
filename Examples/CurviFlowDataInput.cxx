// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowDataInput.h"

#include "CurviFlowFieldContract.h"

#include "vtkCGNSReader.h"
#include "vtkCellData.h"
#include "vtkCellDataToPointData.h"
#include "vtkDataArray.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkXMLMultiBlockDataReader.h"
#include "vtkXMLPStructuredGridReader.h"
#include "vtkXMLStructuredGridReader.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <sstream>

namespace cfexample
{
namespace
{
std::string LowerExtension(const std::string& path)
{
  std::string ext = vtksys::SystemTools::GetFilenameLastExtension(path);
  std::transform(
    ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

/// The data object of @p path, or nullptr with @p error.
vtkSmartPointer<vtkDataObject> ReadFile(const std::string& path, std::string& error)
{
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    error = "no such file: " + path;
    return nullptr;
  }
  const std::string ext = LowerExtension(path);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == ".vts")
  {
    auto r = vtkSmartPointer<vtkXMLStructuredGridReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == ".pvts")
  {
    auto r = vtkSmartPointer<vtkXMLPStructuredGridReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == ".vtm")
  {
    auto r = vtkSmartPointer<vtkXMLMultiBlockDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == ".cgns")
  {
    auto r = vtkSmartPointer<vtkCGNSReader>::New();
    r->SetFileName(path.c_str());
    r->UpdateInformation();
    r->EnableAllBases();
    r->EnableAllPointArrays();
    r->EnableAllCellArrays();
    reader = r;
  }
  else
  {
    error = "unknown data file type '" + ext + "' (.vts, .pvts, .vtm, .cgns; PLOT3D with --xyz)";
    return nullptr;
  }
  reader->Update();
  vtkDataObject* data = reader->GetOutputDataObject(0);
  if (!data || reader->GetErrorCode() != 0)
  {
    error = "cannot read " + path;
    return nullptr;
  }
  return data;
}

/**
 * A copy of @p grid whose point data holds the velocity @p name ("" for "Velocity" or the
 * active vectors) as the active vectors, moved from the cells when it is cell data.
 */
vtkSmartPointer<vtkStructuredGrid> WithVelocity(
  vtkStructuredGrid* grid, const std::string& name, std::string& error)
{
  auto copy = vtkSmartPointer<vtkStructuredGrid>::New();
  copy->ShallowCopy(grid);
  const std::string wanted = name.empty() ? "Velocity" : name;
  vtkDataArray* v = copy->GetPointData()->GetArray(wanted.c_str());
  if (!v && name.empty())
  {
    v = copy->GetPointData()->GetVectors();
  }
  if (!v && copy->GetCellData()->GetArray(wanted.c_str()))
  {
    vtkNew<vtkCellDataToPointData> toPoints;
    toPoints->SetInputData(copy);
    toPoints->ProcessAllArraysOff();
    toPoints->AddCellDataArray(wanted.c_str());
    toPoints->PassCellDataOn();
    toPoints->Update();
    copy->ShallowCopy(toPoints->GetOutput());
    v = copy->GetPointData()->GetArray(wanted.c_str());
  }
  if (!v || v->GetNumberOfComponents() != 3)
  {
    error = v ? "the array '" + wanted + "' has " + std::to_string(v->GetNumberOfComponents()) +
        " components, not 3"
              : "no point or cell array '" + wanted + "' (choose one with --array)";
    return nullptr;
  }
  copy->GetPointData()->SetVectors(v);
  return copy;
}
} // namespace

bool ReadDataFile(const std::string& path, const std::vector<int>& blocks,
  const std::string& vectors, DataInput& out, std::string& error)
{
  const vtkSmartPointer<vtkDataObject> data = ReadFile(path, error);
  return data && SelectBlocks(data, path, blocks, vectors, out, error);
}

bool SelectBlocks(vtkDataObject* data, const std::string& path, const std::vector<int>& blocks,
  const std::string& vectors, DataInput& out, std::string& error)
{
  const std::vector<vtkDataObject*> leaves = curviflow::LeavesOf(data);
  std::vector<int> keep = blocks;
  if (keep.empty())
  {
    for (int b = 0; b < int(leaves.size()); ++b)
      keep.push_back(b);
  }
  auto multi = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  for (const int b : keep)
  {
    if (b < 0 || b >= int(leaves.size()))
    {
      error = "block " + std::to_string(b) + " does not exist (" + path + " has " +
        std::to_string(leaves.size()) + ")";
      return false;
    }
    auto* grid = vtkStructuredGrid::SafeDownCast(leaves[b]);
    if (!grid)
    {
      error = "block " + std::to_string(b) + " of " + path + " is a " +
        (leaves[b] ? leaves[b]->GetClassName() : std::string("null block")) +
        ", not a structured grid";
      return false;
    }
    int d[3];
    grid->GetDimensions(d);
    if (grid->GetNumberOfPoints() == 0 || (d[0] < 2 && d[1] < 2 && d[2] < 2))
    {
      error = "block " + std::to_string(b) + " of " + path + " has no cell (" +
        std::to_string(d[0]) + " x " + std::to_string(d[1]) + " x " + std::to_string(d[2]) +
        " nodes)";
      return false;
    }
    std::string why;
    vtkSmartPointer<vtkStructuredGrid> g = WithVelocity(grid, vectors, why);
    if (!g)
    {
      error = "block " + std::to_string(b) + " of " + path + ": " + why;
      return false;
    }
    multi->SetBlock(multi->GetNumberOfBlocks(), g);
  }
  if (multi->GetNumberOfBlocks() == 0)
  {
    error = path + " holds no structured grid";
    return false;
  }
  out.Grid = vtkStructuredGrid::SafeDownCast(multi->GetBlock(0));
  out.Multi = multi->GetNumberOfBlocks() > 1 ? multi : nullptr;
  return true;
}

bool ParseBlockList(const std::string& text, std::vector<int>& blocks)
{
  blocks.clear();
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
  {
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || v < 0 || v > 1000000)
    {
      return false;
    }
    blocks.push_back(int(v));
  }
  return !blocks.empty();
}
} // namespace cfexample
