// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurviFlowOpacityFocus.h"

#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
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

#include <cmath>

vtkStandardNewMacro(vtkCurviFlowOpacityFocus);

namespace
{
/// Adds the opacity array to @p ds when it has the point array @p name; false when not.
bool AddOpacity(vtkDataSet* ds, const std::string& name, vtkPiecewiseFunction* function)
{
  vtkDataArray* values = ds->GetPointData()->GetArray(name.c_str());
  if (!values)
  {
    return false;
  }
  const int components = values->GetNumberOfComponents();
  vtkNew<vtkFloatArray> opacity;
  opacity->SetName(vtkCurviFlowOpacityFocus::OutputArrayName);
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

void vtkCurviFlowOpacityFocus::SetArrayName(const std::string& name)
{
  if (name != this->ArrayName)
  {
    this->ArrayName = name;
    this->Modified();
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

int vtkCurviFlowOpacityFocus::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkDataObject* output = vtkDataObject::GetData(outputVector, 0);
  if (!input || !output)
  {
    return 0;
  }
  output->ShallowCopy(input); // (arrays are shared; the opacity array is added to the copy)
  if (!this->IsActive())
  {
    return 1;
  }
  bool any = false;
  if (auto* ds = vtkDataSet::SafeDownCast(output))
  {
    any = AddOpacity(ds, this->ArrayName, this->Function);
  }
  else if (auto* cds = vtkCompositeDataSet::SafeDownCast(output))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cds->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* leaf = vtkDataSet::SafeDownCast(it->GetCurrentDataObject()))
      {
        // (a leaf's point data is shared with the input's: copy it before adding)
        vtkSmartPointer<vtkDataSet> copy;
        copy.TakeReference(leaf->NewInstance());
        copy->ShallowCopy(leaf);
        any = AddOpacity(copy, this->ArrayName, this->Function) || any;
        cds->SetDataSet(it, copy);
      }
    }
  }
  if (!any)
  {
    vtkWarningMacro("Opacity focus: no point array '" << this->ArrayName
                                                      << "' on the grid; the texture's opacity");
  }
  return 1;
}

void vtkCurviFlowOpacityFocus::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ArrayName: " << (this->ArrayName.empty() ? "(none)" : this->ArrayName) << "\n";
  os << indent << "Function: " << this->Function.Get() << "\n";
}
