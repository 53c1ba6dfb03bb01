// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGridMotionVelocity.h"

#include "CurviFlowFieldContract.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkGridMotionVelocity);

vtkGridMotionVelocity::vtkGridMotionVelocity()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
  this->CacheData = true;
  this->NumberOfCacheEntries = 3;
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

vtkGridMotionVelocity::~vtkGridMotionVelocity() = default;

int vtkGridMotionVelocity::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkStructuredGrid");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  return 1;
}

int vtkGridMotionVelocity::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataObject");
  return 1;
}

int vtkGridMotionVelocity::RequestDataObject(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* output = outInfo->Get(vtkDataObject::DATA_OBJECT());
  if (!input)
  {
    return 0;
  }
  if (!output || !output->IsA(input->GetClassName()))
  {
    vtkDataObject* made = input->NewInstance();
    outInfo->Set(vtkDataObject::DATA_OBJECT(), made);
    made->Delete();
  }
  return 1;
}

int vtkGridMotionVelocity::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  vtkInformation* out = outputVector->GetInformationObject(0);
  this->InputTimes.clear();
  using SDDP = vtkStreamingDemandDrivenPipeline;
  if (in->Has(SDDP::TIME_STEPS()))
  {
    const double* t = in->Get(SDDP::TIME_STEPS());
    this->InputTimes.assign(t, t + in->Length(SDDP::TIME_STEPS()));
    out->Set(SDDP::TIME_STEPS(), t, in->Length(SDDP::TIME_STEPS()));
  }
  if (in->Has(SDDP::TIME_RANGE()))
  {
    out->Set(SDDP::TIME_RANGE(), in->Get(SDDP::TIME_RANGE()), 2);
  }
  if (in->Has(SDDP::WHOLE_EXTENT()))
  {
    out->Set(SDDP::WHOLE_EXTENT(), in->Get(SDDP::WHOLE_EXTENT()), 6);
  }
  return 1;
}

int vtkGridMotionVelocity::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  curviflow::RequestWholeExtents(inputVector, 1);
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  vtkInformation* out = outputVector->GetInformationObject(0);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  const std::vector<double>& t = this->InputTimes;
  this->RequestedTimes.clear();
  if (t.empty())
  {
    this->RequestedTimes.push_back(
      out->Has(SDDP::UPDATE_TIME_STEP()) ? out->Get(SDDP::UPDATE_TIME_STEP()) : 0.0);
    this->RequestedIndex = 0;
  }
  else
  {
    const double want =
      out->Has(SDDP::UPDATE_TIME_STEP()) ? out->Get(SDDP::UPDATE_TIME_STEP()) : t[0];
    // The stored step at or before the request (the first one before the series).
    const double slack = 1e-9 * std::max(1.0, std::abs(t.back() - t.front()));
    const int n = static_cast<int>(t.size());
    const int k = std::max(
      0, static_cast<int>(std::upper_bound(t.begin(), t.end(), want + slack) - t.begin()) - 1);
    for (int j = std::max(0, k - 1); j <= std::min(n - 1, k + 1); ++j)
    {
      this->RequestedTimes.push_back(t[j]);
    }
    this->RequestedIndex = k > 0 ? 1 : 0;
  }
  in->Set(vtkMultiTimeStepAlgorithm::UPDATE_TIME_STEPS(), this->RequestedTimes.data(),
    static_cast<int>(this->RequestedTimes.size()));
  return 1;
}

namespace
{
/// The grid velocity of @p grid from its array, or estimated from the bracketing grids
/// (nullptr where absent); empty when @p grid does not move. False, with @p error, on bad input.
bool GridVelocityOf(vtkStructuredGrid* grid, vtkStructuredGrid* before, double tBefore,
  vtkStructuredGrid* after, double tAfter, const std::string& name, std::vector<double>& gv,
  bool& fromArray, std::string& error)
{
  const vtkIdType n = grid->GetNumberOfPoints();
  gv.clear();
  fromArray = false;
  if (vtkDataArray* a = grid->GetPointData()->GetArray(name.c_str()))
  {
    if (a->GetNumberOfComponents() != 3)
    {
      error = "its grid velocity '" + name + "' has " + std::to_string(a->GetNumberOfComponents()) +
        " components, not 3";
      return false;
    }
    gv.resize(3 * static_cast<std::size_t>(n));
    for (vtkIdType p = 0; p < n; ++p)
      for (int c = 0; c < 3; ++c)
        gv[3 * p + c] = a->GetComponent(p, c);
    fromArray = true;
    return true;
  }
  vtkStructuredGrid* lo = before ? before : grid;
  vtkStructuredGrid* hi = after ? after : grid;
  if (lo == hi || tAfter <= tBefore)
  {
    return true; // one step: nothing to difference
  }
  if (lo->GetNumberOfPoints() != n || hi->GetNumberOfPoints() != n)
  {
    error = "its node count differs from the neighbouring step's";
    return false;
  }
  bool moves = false;
  gv.resize(3 * static_cast<std::size_t>(n));
  for (vtkIdType p = 0; p < n; ++p)
  {
    double a[3], b[3];
    lo->GetPoint(p, a);
    hi->GetPoint(p, b);
    for (int c = 0; c < 3; ++c)
    {
      gv[3 * p + c] = (b[c] - a[c]) / (tAfter - tBefore);
      moves = moves || b[c] != a[c];
    }
  }
  if (!moves)
  {
    gv.clear();
  }
  return true;
}
}

int vtkGridMotionVelocity::Execute(vtkInformation*,
  const std::vector<vtkSmartPointer<vtkDataObject>>& inputs, vtkInformationVector* outputVector)
{
  const std::size_t c = static_cast<std::size_t>(this->RequestedIndex);
  if (inputs.size() != this->RequestedTimes.size() || c >= inputs.size())
  {
    vtkErrorMacro(<< "The upstream delivered " << inputs.size() << " steps for "
                  << this->RequestedTimes.size() << " requested.");
    return 0;
  }
  std::vector<std::vector<vtkStructuredGrid*>> leaves(inputs.size());
  std::string error;
  for (std::size_t s = 0; s < inputs.size(); ++s)
  {
    if (!curviflow::StructuredLeaves(inputs[s], leaves[s], error) ||
      (s > c && leaves[s].size() != leaves[c].size()) ||
      (s < c && curviflow::LeavesOf(inputs[c]).size() != leaves[s].size()))
    {
      vtkErrorMacro(<< "The step at time " << this->RequestedTimes[s] << ": "
                    << (error.empty() ? "its block count differs from its neighbour's" : error)
                    << ".");
      return 0;
    }
  }
  vtkDataObject* output = vtkDataObject::GetData(outputVector, 0);
  output->ShallowCopy(inputs[c]);
  const bool hasBefore = c > 0, hasAfter = c + 1 < inputs.size();
  const double tBefore = this->RequestedTimes[hasBefore ? c - 1 : c];
  const double tAfter = this->RequestedTimes[hasAfter ? c + 1 : c];
  this->LastMoving = this->LastFromArray = false;
  this->LastGridSpeed = 0.0;
  const bool ok = curviflow::ForEachLeafCopy(output,
    [&](vtkDataSet* leaf, std::size_t b)
    {
      vtkStructuredGrid* grid = vtkStructuredGrid::SafeDownCast(leaf);
      std::vector<double> gv;
      bool fromArray = false;
      if (!GridVelocityOf(grid, hasBefore ? leaves[c - 1][b] : nullptr, tBefore,
            hasAfter ? leaves[c + 1][b] : nullptr, tAfter, this->GridVelocityArrayName, gv,
            fromArray, error))
      {
        vtkErrorMacro(<< "Block " << b << " at time " << this->RequestedTimes[c] << ": " << error
                      << ".");
        return false;
      }
      vtkDataArray* v = this->GetInputArrayToProcess(0, grid);
      if (gv.empty())
      {
        if (v && v->GetName())
        {
          grid->GetPointData()->SetActiveVectors(v->GetName()); // (the resample's vectors)
        }
        return true;
      }
      if (!v || v->GetNumberOfComponents() != 3)
      {
        vtkErrorMacro(<< "Block " << b << " at time " << this->RequestedTimes[c]
                      << " has no point velocity of 3 components.");
        return false;
      }
      vtkNew<vtkFloatArray> relative;
      relative->SetName("RelativeVelocity");
      relative->SetNumberOfComponents(3);
      relative->SetNumberOfTuples(grid->GetNumberOfPoints());
      double speed = 0.0;
      for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
      {
        const double* g = &gv[3 * p];
        for (int k = 0; k < 3; ++k)
          relative->SetComponent(p, k, v->GetComponent(p, k) - g[k]);
        speed = std::max(speed, std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]));
      }
      grid->GetPointData()->AddArray(relative);
      grid->GetPointData()->SetActiveVectors("RelativeVelocity");
      vtkNew<vtkDoubleArray> motion;
      motion->SetName("GridMotion");
      motion->InsertNextValue(speed);
      motion->InsertNextValue(fromArray ? 1.0 : 0.0);
      grid->GetFieldData()->AddArray(motion);
      this->LastMoving = true;
      this->LastFromArray = this->LastFromArray || fromArray;
      this->LastGridSpeed = std::max(this->LastGridSpeed, speed);
      return true;
    });
  if (ok)
  {
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), this->RequestedTimes[c]);
  }
  return ok ? 1 : 0;
}

void vtkGridMotionVelocity::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GridVelocityArrayName: " << this->GridVelocityArrayName << "\n";
  os << indent << "InputTimes: " << this->InputTimes.size() << "\n";
  os << indent << "RequestedTimes: " << this->RequestedTimes.size() << "\n";
  os << indent << "RequestedIndex: " << this->RequestedIndex << "\n";
  os << indent << "LastMoving: " << this->LastMoving << "\n";
  os << indent << "LastGridSpeed: " << this->LastGridSpeed << "\n";
  os << indent << "LastFromArray: " << this->LastFromArray << "\n";
}
