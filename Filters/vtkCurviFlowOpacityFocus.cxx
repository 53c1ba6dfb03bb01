// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurviFlowOpacityFocus.h"

#include "CurviFlowFieldContract.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"

#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"
#include <sstream>

#include "CurviFlowSeedRegion.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkCurviFlowOpacityFocus);

namespace
{
/// Adds the function's opacities of @p ds's point array @p name; false when it has none.
bool AddOpacity(vtkDataSet* ds, const std::string& name, vtkPiecewiseFunction* function)
{
  vtkDataArray* values = ds->GetPointData()->GetArray(name.c_str());
  if (!values)
  {
    return false;
  }
  const int components = values->GetNumberOfComponents();
  vtkNew<vtkFloatArray> opacity;
  opacity->SetName(curviflow::FocusArrayName);
  opacity->SetNumberOfTuples(values->GetNumberOfTuples());
  for (vtkIdType p = 0; p < values->GetNumberOfTuples(); ++p)
  {
    double v = 0.0;
    if (components == 1)
    {
      v = values->GetComponent(p, 0);
    }
    else
    {
      for (int c = 0; c < components; ++c)
      {
        v += values->GetComponent(p, c) * values->GetComponent(p, c);
      }
      v = std::sqrt(v);
    }
    const double o = std::isfinite(v) ? function->GetValue(v) : 0.0;
    opacity->SetValue(p, static_cast<float>(vtkMath::ClampValue(o, 0.0, 1.0)));
  }
  ds->GetPointData()->AddArray(opacity);
  return true;
}
}

void vtkCurviFlowOpacityFocus::SetFunction(vtkPiecewiseFunction* function)
{
  if (function != this->Function)
  {
    this->Function = function;
    this->Modified();
  }
}

vtkPiecewiseFunction* vtkCurviFlowOpacityFocus::GetFunction()
{
  return this->Function;
}

vtkMTimeType vtkCurviFlowOpacityFocus::GetMTime()
{
  const vtkMTimeType t = this->Superclass::GetMTime();
  return this->Function ? std::max(t, this->Function->GetMTime()) : t;
}

int vtkCurviFlowOpacityFocus::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  return 1;
}

bool vtkCurviFlowOpacityFocus::AddFocus(vtkDataSet* ds)
{
  if (this->Feature == ARRAY_FUNCTION)
  {
    this->Top = 1.0;
    return AddOpacity(ds, this->ArrayName, this->Function);
  }
  auto* grid = vtkStructuredGrid::SafeDownCast(ds);
  if (!grid)
  {
    this->LastError = "the focus on a feature needs structured grids";
    return false;
  }
  const std::string kind = this->Feature == Q_CRITERION ? "q" : "vorticity";
  const double top = curviflow::AddFocusArray(grid, this->VectorsName, kind, this->LastError);
  this->Top = std::max(this->Top, top);
  return top >= 0.0;
}

int vtkCurviFlowOpacityFocus::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkDataObject* output = vtkDataObject::GetData(outputVector, 0);
  this->Active = false;
  this->Top = 0.0;
  this->LastError.clear();
  if (!input || !output)
  {
    return 0;
  }
  output->ShallowCopy(input); // (arrays are shared; the focus array is added to copies)
  const bool byArray = this->Feature == ARRAY_FUNCTION;
  if (this->Feature == NO_FOCUS || (byArray && (!this->Function || this->ArrayName.empty())))
  {
    return 1;
  }
  bool any = false;
  curviflow::ForEachLeafCopy(output,
    [&](vtkDataSet* leaf, std::size_t)
    {
      any = this->AddFocus(leaf) || any;
      return true;
    });
  if (!this->LastError.empty())
  {
    vtkErrorMacro("Opacity focus: " << this->LastError);
    return 0;
  }
  if (!any)
  {
    vtkWarningMacro("Opacity focus: no point array '" << this->ArrayName
                                                      << "' on the grid; the texture's opacity");
  }
  this->Active = any && this->Top > 0.0;
  return 1;
}

std::string vtkCurviFlowOpacityFocus::Describe() const
{
  std::ostringstream s;
  if (this->Feature == NO_FOCUS)
    return "";
  if (this->Feature == ARRAY_FUNCTION)
    s << "opacity times the opacity function of '" << this->ArrayName << "'"
      << (this->Active ? "" : " (no such point array: the texture as it is)");
  else if (!(this->Top > 0.0))
    s << "the " << (this->Feature == Q_CRITERION ? "q" : "vorticity")
      << " feature is zero everywhere: no focus, the texture as it is";
  else
    s << "opacity times " << (this->Feature == Q_CRITERION ? "the Q-criterion" : "|vorticity|")
      << " / " << this->Top << " (its 95th percentile), clamped to 1";
  return s.str();
}

void vtkCurviFlowOpacityFocus::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Feature: " << this->Feature << "\n";
  os << indent << "VectorsName: " << this->VectorsName << "\n";
  os << indent << "ArrayName: " << (this->ArrayName.empty() ? "(none)" : this->ArrayName) << "\n";
  os << indent << "Active: " << this->Active << "\n";
  os << indent << "Top: " << this->Top << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
  os << indent << "Function: " << this->Function.Get() << "\n";
}
