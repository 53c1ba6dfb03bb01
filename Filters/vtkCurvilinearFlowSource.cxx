// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearFlowSource.h"

#include "SyntheticGrids.h"
#include "UnsteadyFlows.h"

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
#include <cmath>
#include <cstring>
#include <vector>

vtkStandardNewMacro(vtkCurvilinearFlowSource);

vtkCurvilinearFlowSource::vtkCurvilinearFlowSource()
{
  this->SetNumberOfInputPorts(0);
}

const char* vtkCurvilinearFlowSource::GetCaseAsString()
{
  switch (this->Case)
  {
    case DOUBLE_GYRE:
      return "DoubleGyre";
    case ROTATING_GRID:
      return "RotatingGrid";
    case VORTEX_STREET:
      return "VortexStreet";
    default:
      return curviflow::SyntheticCaseName(static_cast<curviflow::SyntheticCase>(this->Case));
  }
}

int vtkCurvilinearFlowSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6] = { 0, std::max(this->Dimensions[0], 1) - 1, 0,
    std::max(this->Dimensions[1], 1) - 1, 0, std::max(this->Dimensions[2], 1) - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(CAN_PRODUCE_SUB_EXTENT(), 1);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  if (this->IsUnsteadyCase())
  {
    std::vector<double> times(static_cast<std::size_t>(this->NumberOfTimeSteps));
    for (std::size_t k = 0; k < times.size(); ++k)
    {
      times[k] = this->StartTime + double(k) * this->TimeStepSpacing;
    }
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), int(times.size()));
    const double range[2] = { times.front(), times.back() };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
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

int vtkCurvilinearFlowSource::RequestUnsteadyData(
  vtkInformation* outInfo, vtkStructuredGrid* output)
{
  curviflow::UnsteadyParameters p;
  p.Case = static_cast<curviflow::UnsteadyCase>(this->Case - DOUBLE_GYRE);
  std::copy(this->Dimensions, this->Dimensions + 3, p.Dims);
  p.Amplitude = this->Amplitude;
  p.Epsilon = this->Epsilon;
  p.Omega = this->Omega;
  p.Grading = this->Grading;
  p.FreeStream = this->FreeStream;
  p.WriteGridVelocity = this->WriteGridVelocity;
  // The last step at or below the requested time (a millionth of the spacing's slack),
  // clamped to the range: the very values RequestInformation published.
  const double requested = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    : this->StartTime;
  const double steps = std::floor((requested - this->StartTime) / this->TimeStepSpacing + 1e-6);
  const int k = std::isfinite(steps)
    ? int(std::min(std::max(steps, 0.0), double(this->NumberOfTimeSteps - 1)))
    : 0;
  const double t = this->StartTime + double(k) * this->TimeStepSpacing;
  const curviflow::UnsteadyStepData step = curviflow::GenerateUnsteadyStep(p, t);
  if (!step.Grid.Error.empty())
  {
    vtkErrorMacro(
      "Cannot generate the " << this->GetCaseAsString() << " case: " << step.Grid.Error);
    return 0;
  }
  vtkNew<vtkDoubleArray> coords;
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(static_cast<vtkIdType>(step.Grid.Points.size() / 3));
  std::copy(step.Grid.Points.begin(), step.Grid.Points.end(), coords->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(coords);
  output->SetDimensions(step.Grid.Dims[0], step.Grid.Dims[1], step.Grid.Dims[2]);
  output->SetPoints(points);
  output->GetPointData()->SetVectors(MakeVectors("Velocity", step.Grid.Velocity));
  output->GetPointData()->AddArray(MakeVectors("ExactIndexVelocity", step.Grid.ExactIndexVelocity));
  if (!step.GridVelocity.empty())
  {
    output->GetPointData()->AddArray(MakeVectors("GridVelocity", step.GridVelocity));
  }
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
  return 1;
}

int vtkCurvilinearFlowSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkStructuredGrid* output = vtkStructuredGrid::GetData(outputVector, 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (!(this->IsUnsteadyCase() ? this->RequestUnsteadyData(outInfo, output)
                               : this->RequestSteadyData(output)))
  {
    return 0;
  }
  // A piece: the requested sub-extent of the whole grid.
  using SDDP = vtkStreamingDemandDrivenPipeline;
  if (outInfo->Has(SDDP::UPDATE_EXTENT()))
  {
    int piece[6], whole[6];
    outInfo->Get(SDDP::UPDATE_EXTENT(), piece);
    output->GetExtent(whole);
    if (!std::equal(piece, piece + 6, whole))
    {
      output->Crop(piece);
    }
  }
  return 1;
}

int vtkCurvilinearFlowSource::RequestSteadyData(vtkStructuredGrid* output)
{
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
  os << indent << "NumberOfTimeSteps: " << this->NumberOfTimeSteps << "\n";
  os << indent << "TimeStepSpacing: " << this->TimeStepSpacing << "\n";
  os << indent << "StartTime: " << this->StartTime << "\n";
  os << indent << "Amplitude: " << this->Amplitude << "\n";
  os << indent << "Epsilon: " << this->Epsilon << "\n";
  os << indent << "Omega: " << this->Omega << "\n";
  os << indent << "Grading: " << this->Grading << "\n";
  os << indent << "WriteGridVelocity: " << this->WriteGridVelocity << "\n";
}
