// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurviFlowReader.h"

#include "CurviFlowFieldContract.h"

#include "vtkCGNSReader.h"
#include "vtkCellData.h"
#include "vtkCellDataToPointData.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiBlockPLOT3DReader.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStructuredGrid.h"
#include "vtkXMLMultiBlockDataReader.h"
#include "vtkXMLPStructuredGridReader.h"
#include "vtkXMLStructuredGridReader.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <sstream>

vtkStandardNewMacro(vtkCurviFlowReader);

namespace
{
std::string LowerExtension(const std::string& path)
{
  std::string ext = vtksys::SystemTools::GetFilenameLastExtension(path);
  std::transform(
    ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

/// A reader of the XML class @p R for @p path.
template <class R>
vtkSmartPointer<vtkAlgorithm> XMLReader(const std::string& path)
{
  auto r = vtkSmartPointer<R>::New();
  r->SetFileName(path.c_str());
  return r;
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
              : "no point or cell array '" + wanted + "' (name the velocity: --array, VectorsName)";
    return nullptr;
  }
  copy->GetPointData()->SetVectors(v);
  return copy;
}

/// Why block @p b (@p leaf) of @p path cannot be advected ("" when it can).
std::string BlockProblem(vtkDataObject* leaf, int b, const std::string& path)
{
  const std::string block = "block " + std::to_string(b) + " of " + path;
  auto* grid = vtkStructuredGrid::SafeDownCast(leaf);
  if (!grid)
  {
    return block + " is a " + (leaf ? leaf->GetClassName() : std::string("null block")) +
      ", not a structured grid";
  }
  int d[3];
  grid->GetDimensions(d);
  if (grid->GetNumberOfPoints() == 0 || (d[0] < 2 && d[1] < 2 && d[2] < 2))
  {
    return block + " has no cell (" + std::to_string(d[0]) + " x " + std::to_string(d[1]) + " x " +
      std::to_string(d[2]) + " nodes)";
  }
  return std::string();
}
} // namespace

vtkCurviFlowReader::vtkCurviFlowReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkCurviFlowReader::~vtkCurviFlowReader() = default;

void vtkCurviFlowReader::SetBlocks(const std::vector<int>& blocks)
{
  if (blocks != this->Blocks)
  {
    this->Blocks = blocks;
    this->Modified();
  }
}

bool vtkCurviFlowReader::SetBlockList(const std::string& text)
{
  std::vector<int> blocks;
  std::stringstream in(text);
  std::string item;
  while (text != "all" && std::getline(in, item, ','))
  {
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || v < 0 || v > 1000000)
    {
      return false;
    }
    blocks.push_back(int(v));
  }
  this->SetBlocks(blocks);
  return true;
}

int vtkCurviFlowReader::Fail(const std::string& error)
{
  this->LastError = error;
  vtkErrorMacro(<< error);
  return 0;
}

vtkSmartPointer<vtkDataObject> vtkCurviFlowReader::ReadFile()
{
  const std::string& path = this->FileName;
  const std::string missing = !vtksys::SystemTools::FileExists(path, true) ? path
    : !this->QFileName.empty() && !vtksys::SystemTools::FileExists(this->QFileName, true)
    ? this->QFileName
    : std::string();
  if (path.empty() || !missing.empty())
  {
    this->Fail("no such file: " + missing);
    return nullptr;
  }
  const std::string ext = LowerExtension(path);
  if (this->QFileName.empty() && ext != ".vts" && ext != ".pvts" && ext != ".vtm" && ext != ".cgns")
  {
    this->Fail("unknown data file type '" + ext +
      "' (.vts, .pvts, .vtm, .cgns; PLOT3D: a grid file with its solution file, --xyz and --q)");
    return nullptr;
  }
  vtkSmartPointer<vtkAlgorithm> reader;
  if (!this->QFileName.empty())
  {
    auto r = vtkSmartPointer<vtkMultiBlockPLOT3DReader>::New();
    r->SetXYZFileName(path.c_str());
    r->SetQFileName(this->QFileName.c_str());
    r->AutoDetectFormatOn();
    r->SetVectorFunctionNumber(200); // velocity = momentum / density
    reader = r;
  }
  else if (ext == ".vts")
    reader = XMLReader<vtkXMLStructuredGridReader>(path);
  else if (ext == ".pvts")
    reader = XMLReader<vtkXMLPStructuredGridReader>(path);
  else if (ext == ".vtm")
    reader = XMLReader<vtkXMLMultiBlockDataReader>(path);
  else
  {
    auto r = vtkSmartPointer<vtkCGNSReader>::New();
    r->SetFileName(path.c_str());
    r->UpdateInformation();
    r->EnableAllBases();
    r->EnableAllPointArrays();
    r->EnableAllCellArrays();
    reader = r;
  }
  reader->Update();
  vtkDataObject* data = reader->GetOutputDataObject(0);
  if (!data || reader->GetErrorCode() != 0)
  {
    this->Fail("cannot read " + path);
    return nullptr;
  }
  return data;
}

int vtkCurviFlowReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->LastError.clear();
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  const vtkSmartPointer<vtkDataObject> data = this->ReadFile();
  if (!data || !output)
  {
    return 0;
  }
  const std::vector<vtkDataObject*> leaves = curviflow::LeavesOf(data);
  std::vector<int> keep = this->Blocks;
  if (keep.empty())
  {
    for (int b = 0; b < int(leaves.size()); ++b)
      keep.push_back(b);
  }
  for (const int b : keep)
  {
    if (b < 0 || b >= int(leaves.size()))
    {
      return this->Fail("block " + std::to_string(b) + " does not exist (" + this->FileName +
        " has " + std::to_string(leaves.size()) + ")");
    }
    std::string why = BlockProblem(leaves[b], b, this->FileName);
    vtkSmartPointer<vtkStructuredGrid> g = why.empty()
      ? WithVelocity(vtkStructuredGrid::SafeDownCast(leaves[b]), this->VectorsName, why)
      : nullptr;
    if (!g)
    {
      return this->Fail(why.rfind("block ", 0) == 0
          ? why
          : "block " + std::to_string(b) + " of " + this->FileName + ": " + why);
    }
    output->SetBlock(output->GetNumberOfBlocks(), g);
  }
  if (output->GetNumberOfBlocks() == 0)
  {
    return this->Fail(this->FileName + " holds no structured grid");
  }
  return 1;
}

void vtkCurviFlowReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "QFileName: " << this->QFileName << "\n";
  os << indent << "VectorsName: " << this->VectorsName << "\n";
  os << indent << "Blocks:";
  for (const int b : this->Blocks)
    os << " " << b;
  os << (this->Blocks.empty() ? " (all)\n" : "\n");
  os << indent << "LastError: " << this->LastError << "\n";
}
