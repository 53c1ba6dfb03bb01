// SPDX-License-Identifier: BSD-3-Clause
// vtkTextureAdvection: the step and the trails in the flow's own terms (StepRule
// BODY_LENGTHS_PER_STEP, TrailBodyLengths), from the scales of port 2's P-Space grid.
#include "vtkTextureAdvection.h"

#include "CurviFlowFieldContract.h"
#include "CurviFlowFlowScales.h"
#include "FlowScaleKernel.h"
#include "vtkCurvilinearWallFilter.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStructuredGrid.h"

void vtkTextureAdvection::UseFlowTermDefaults()
{
  this->SetStepRule(BODY_LENGTHS_PER_STEP);
  this->SetNumberOfSteps(curviflow::DefaultRunSteps);
  this->SetBodyLengthsPerStep(curviflow::DefaultBodyLengthsPerStep);
  this->SetTrailBodyLengths(curviflow::DefaultTrailBodies);
  this->SetTimeStep(0.0);
}

bool vtkTextureAdvection::PrepareFlowScales(vtkDataObject* grid)
{
  const bool needed = this->StepRule == BODY_LENGTHS_PER_STEP || this->TrailBodyLengths > 0.0;
  if (!needed)
  {
    this->HasScales = false;
    this->LastReferenceSpeed = this->LastBodyLength = 0.0;
    return true;
  }
  if (!grid)
  {
    this->HasScales = false;
    this->LastReferenceSpeed = this->LastBodyLength = 0.0;
    vtkWarningMacro("The step in body lengths and the trail length need the P-Space grid on "
                    "port 2 (SetGridConnection): TexelsPerStep and Attenuation apply instead.");
    return true;
  }
  std::vector<vtkStructuredGrid*> grids;
  std::string error;
  if (!curviflow::StructuredLeaves(grid, grids, error) || grids.empty())
  {
    vtkErrorMacro("The grid on port 2 holds no structured grid"
      << (error.empty() ? std::string() : ": " + error) << ".");
    return false;
  }
  vtkDataArray* velocity = this->GetInputArrayToProcess(1, grids[0]);
  if (!velocity || !velocity->GetName())
  {
    vtkErrorMacro("The grid on port 2 has no named point vectors to measure the flow's scales "
                  "by: choose them with SetInputArrayToProcess(1, 2, 0, points, name);");
    return false;
  }
  const std::string name = velocity->GetName();
  if (this->HasScales && grid == this->ScalesGrid && grid->GetMTime() == this->ScalesTime &&
    name == this->ScalesArray)
  {
    return true; // (the scales of this grid are known)
  }
  vtkNew<vtkCurvilinearWallFilter> walls;
  walls->SetInputDataObject(grid);
  walls->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name.c_str());
  vtkPolyData* surface = walls->GetExecutive()->Update() ? walls->GetOutput() : nullptr;
  curviflow::FlowScales scales;
  if (!curviflow::MeasureFlowScales(grids, name, surface, scales, error))
  {
    vtkErrorMacro("The flow's scales: " << error << ".");
    return false;
  }
  this->LastReferenceSpeed = scales.ReferenceSpeed;
  this->LastBodyLength = scales.BodyLength;
  this->LastBodyFromWalls = scales.FromWalls;
  this->HasScales = true;
  this->ScalesGrid = grid;
  this->ScalesTime = grid->GetMTime();
  this->ScalesArray = name;
  if (!(scales.ReferenceSpeed > 0.0 && scales.BodyLength > 0.0))
  {
    vtkWarningMacro("The flow has no speed or length scale (at rest, or no extent): the step "
                    "is TexelsPerStep texels and Attenuation applies.");
  }
  return true;
}

curviflow::FlowScales vtkTextureAdvection::LastFlowScales() const
{
  curviflow::FlowScales s;
  s.ReferenceSpeed = this->LastReferenceSpeed;
  s.BodyLength = this->LastBodyLength;
  s.FromWalls = this->LastBodyFromWalls;
  return s;
}

double vtkTextureAdvection::BodyStep() const
{
  return this->HasScales && this->StepRule == BODY_LENGTHS_PER_STEP
    ? curviflow::BodyTimeStep(this->LastFlowScales(), this->BodyLengthsPerStep)
    : 0.0;
}

void vtkTextureAdvection::ChooseAttenuation()
{
  this->LastAttenuation = this->Attenuation;
  if (this->HasScales && this->TrailBodyLengths > 0.0)
  {
    const double a = curviflow::TrailAttenuation(
      this->LastFlowScales(), this->LastTimeStep, this->TrailBodyLengths);
    this->LastAttenuation = a > 0.0 ? a : this->Attenuation;
  }
}
