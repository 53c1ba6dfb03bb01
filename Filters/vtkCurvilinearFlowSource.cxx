// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearFlowSource.h"

#include "SyntheticGrids.h"

#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cstring>

vtkStandardNewMacro(vtkCurvilinearFlowSource);

vtkCurvilinearFlowSource::vtkCurvilinearFlowSource()
{
  this->SetNumberOfInputPorts(0);
}

const char* vtkCurvilinearFlowSource::GetCaseAsString()
{
  return curviflow::SyntheticCaseName(static_cast<curviflow::SyntheticCase>(this->Case));
}

int vtkCurvilinearFlowSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6] = { 0, std::max(this->Dimensions[0], 1) - 1, 0,
    std::max(this->Dimensions[1], 1) - 1, 0, std::max(this->Dimensions[2], 1) - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  return 1;
}

namespace
{
vtkNew<vtkDoubleArray> MakeVectors(const char* name, const std::vector<double>& values)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size() / 3));
  std::copy(values.begin(), values.end(), a->GetPointer(0));
  return a;
}
}

int vtkCurvilinearFlowSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkStructuredGrid* output = vtkStructuredGrid::GetData(outputVector, 0);
  curviflow::SyntheticParameters p;
  p.Case = static_cast<curviflow::SyntheticCase>(this->Case);
  std::copy(this->Dimensions, this->Dimensions + 3, p.Dims);
  p.LinearFlow = this->LinearFlow;
  p.InnerRadius = this->InnerRadius;
  p.OuterRadius = this->OuterRadius;
  p.Height = this->Height;
  p.IncludeAxis = this->IncludeAxis;
  p.SectorAngle = this->SectorAngle;
  p.AngularVelocity = this->AngularVelocity;
  p.FreeStream = this->FreeStream;
  p.AspectRatio = this->AspectRatio;
  p.FoldDisplacement = this->FoldDisplacement;
  p.Scale = this->Scale;
  p.LeadingEdgeSweep = this->LeadingEdgeSweep;
  p.WallGradingRatio = this->WallGradingRatio;
  p.VortexCirculation = this->VortexCirculation;
  p.VortexCoreRadius = this->VortexCoreRadius;
  const curviflow::SyntheticGridData g = curviflow::GenerateSyntheticGrid(p);
  if (!g.Error.empty())
  {
    vtkErrorMacro("Cannot generate the " << this->GetCaseAsString() << " case: " << g.Error);
    return 0;
  }
  vtkNew<vtkDoubleArray> coords;
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(static_cast<vtkIdType>(g.Points.size() / 3));
  std::copy(g.Points.begin(), g.Points.end(), coords->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(coords);
  output->SetDimensions(g.Dims[0], g.Dims[1], g.Dims[2]);
  output->SetPoints(points);
  output->GetPointData()->SetVectors(MakeVectors("Velocity", g.Velocity));
  output->GetPointData()->AddArray(MakeVectors("ExactIndexVelocity", g.ExactIndexVelocity));
  return 1;
}

void vtkCurvilinearFlowSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Case: " << this->GetCaseAsString() << "\n";
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << "\n";
  os << indent << "LinearFlow: " << this->LinearFlow << "\n";
  os << indent << "InnerRadius: " << this->InnerRadius << "\n";
  os << indent << "OuterRadius: " << this->OuterRadius << "\n";
  os << indent << "Height: " << this->Height << "\n";
  os << indent << "IncludeAxis: " << this->IncludeAxis << "\n";
  os << indent << "SectorAngle: " << this->SectorAngle << "\n";
  os << indent << "AngularVelocity: " << this->AngularVelocity << "\n";
  os << indent << "FreeStream: " << this->FreeStream << "\n";
  os << indent << "AspectRatio: " << this->AspectRatio << "\n";
  os << indent << "FoldDisplacement: " << this->FoldDisplacement << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "LeadingEdgeSweep: " << this->LeadingEdgeSweep << "\n";
  os << indent << "WallGradingRatio: " << this->WallGradingRatio << "\n";
  os << indent << "VortexCirculation: " << this->VortexCirculation << "\n";
  os << indent << "VortexCoreRadius: " << this->VortexCoreRadius << "\n";
}
