// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurviFlowSeedRegionStage.h"

#include "CurviFlowFieldContract.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"

#include <utility>
#include <vector>

vtkStandardNewMacro(vtkCurviFlowSeedRegionStage);

vtkCurviFlowSeedRegionStage::vtkCurviFlowSeedRegionStage()
{
  this->SetNumberOfInputPorts(2);
}

void vtkCurviFlowSeedRegionStage::SetVelocityArray(const std::string& name)
{
  if (name != this->VelocityArray)
  {
    this->VelocityArray = name;
    this->Modified();
  }
}

int vtkCurviFlowSeedRegionStage::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkStructuredGrid");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  return 1;
}

int vtkCurviFlowSeedRegionStage::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  curviflow::RequestWholeExtents(inputVector, 2);
  return 1;
}

int vtkCurviFlowSeedRegionStage::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* images = vtkDataObject::GetData(inputVector[0], 0);
  vtkDataObject* grids = vtkDataObject::GetData(inputVector[1], 0);
  vtkDataObject* output = vtkDataObject::GetData(outputVector, 0);
  if (!images || !output)
  {
    return 0;
  }
  output->ShallowCopy(images);
  this->LastReport = curviflow::SeedReport();
  if (!this->Enabled || !grids)
  {
    return 1;
  }
  // The (grid, image) pairs: the blocks of the same index (each image copied before an array
  // is added: the input's point data must stay as it is).
  std::vector<std::pair<vtkStructuredGrid*, vtkSmartPointer<vtkImageData>>> pairs;
  auto copyOf = [](vtkImageData* image)
  {
    auto copy = vtkSmartPointer<vtkImageData>::New();
    copy->ShallowCopy(image);
    return copy;
  };
  if (auto* image = vtkImageData::SafeDownCast(output))
  {
    auto* grid = vtkStructuredGrid::SafeDownCast(grids);
    auto* mb = vtkMultiBlockDataSet::SafeDownCast(grids);
    if (!grid && mb && mb->GetNumberOfBlocks() == 1)
    {
      grid = vtkStructuredGrid::SafeDownCast(mb->GetBlock(0));
    }
    if (grid)
    {
      pairs.emplace_back(grid, image); // (the output is already a copy)
    }
  }
  else if (auto* out = vtkMultiBlockDataSet::SafeDownCast(output))
  {
    auto* mb = vtkMultiBlockDataSet::SafeDownCast(grids);
    for (unsigned int b = 0; mb && b < out->GetNumberOfBlocks(); ++b)
    {
      auto* image = vtkImageData::SafeDownCast(out->GetBlock(b));
      auto* grid =
        b < mb->GetNumberOfBlocks() ? vtkStructuredGrid::SafeDownCast(mb->GetBlock(b)) : nullptr;
      if (image && grid)
      {
        pairs.emplace_back(grid, copyOf(image));
        out->SetBlock(b, pairs.back().second);
      }
    }
  }
  curviflow::SeedOptions options;
  curviflow::SeedReport report;
  for (auto& pair : pairs)
  {
    vtkStructuredGrid* grid = pair.first;
    vtkDataArray* v = this->VelocityArray.empty()
      ? grid->GetPointData()->GetVectors()
      : grid->GetPointData()->GetArray(this->VelocityArray.c_str());
    options.VelocityArray = v && v->GetName() ? v->GetName() : this->VelocityArray;
    std::string error;
    if (!curviflow::AddSeedRegion(grid, pair.second, options, report, error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
  }
  if (report.WallTexels + report.CoreTexels == 0)
  {
    // No wall and no vortex core in any block: seeds everywhere.
    for (auto& pair : pairs)
    {
      vtkDataArray* region = pair.second->GetPointData()->GetArray(curviflow::SeedRegionName);
      region->Fill(1.0);
    }
  }
  this->LastReport = report;
  return 1;
}

void vtkCurviFlowSeedRegionStage::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Enabled: " << this->Enabled << "\n";
  os << indent
     << "VelocityArray: " << (this->VelocityArray.empty() ? "(active)" : this->VelocityArray)
     << "\n";
}
