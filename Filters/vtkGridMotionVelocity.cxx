// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGridMotionVelocity.h"

#include "CurviFlowFieldContract.h"

#include "vtkAlgorithmOutput.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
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

int vtkGridMotionVelocity::StepAt(double time) const
{
  const std::vector<double>& t = this->InputTimes;
  const double slack = curviflow::TimeSlack(t);
  return std::max(
    0, static_cast<int>(std::upper_bound(t.begin(), t.end(), time + slack) - t.begin()) - 1);
}

int vtkGridMotionVelocity::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  curviflow::RequestWholeExtents(inputVector, 1);
  vtkInformation* out = outputVector->GetInformationObject(0);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  if (!this->InputTimes.empty())
  {
    // The stored step at or before the request (the first one before the series).
    const double want = out->Has(SDDP::UPDATE_TIME_STEP()) ? out->Get(SDDP::UPDATE_TIME_STEP())
                                                           : this->InputTimes.front();
    inputVector[0]->GetInformationObject(0)->Set(
      SDDP::UPDATE_TIME_STEP(), this->InputTimes[this->StepAt(want)]);
  }
  return 1;
}

vtkDataObject* vtkGridMotionVelocity::Step(int index)
{
  auto it = this->Cache.find(index);
  if (it != this->Cache.end())
    return it->second;
  vtkDataObject* data = curviflow::UpstreamAt(this, this->InputTimes[index]);
  if (!data)
  {
    vtkErrorMacro(<< "The neighbouring stored step " << index << " (time "
                  << this->InputTimes[index] << ") could not be read.");
    return nullptr;
  }
  return this->Cache[index] = curviflow::OwnCopy(data);
}

int vtkGridMotionVelocity::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkDataObject* output = vtkDataObject::GetData(outputVector, 0);
  const std::vector<double>& t = this->InputTimes;
  const int n = static_cast<int>(t.size());
  const int k = n > 0 ? this->StepAt(input->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP())
                            ? input->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP())
                            : t.front())
                      : 0;
  if (n < 2)
  {
    output->ShallowCopy(input); // (one time: nothing moves)
    return this->Compute({ output }, { n ? t[0] : 0.0 }, 0, output) ? 1 : 0;
  }
  // The step's own copy first (reading a neighbour refills the upstream's output), then the
  // neighbours, the later one last; at most these three stay cached.
  this->Cache.erase(k);
  this->Cache[k] = curviflow::OwnCopy(input);
  std::vector<int> steps;
  for (int j : { k - 1, k, k + 1 })
  {
    if (j >= 0 && j < n)
      steps.push_back(j);
  }
  const bool own = curviflow::LeavesOf(input).size() > 0 &&
    vtkDataSet::SafeDownCast(curviflow::LeavesOf(input)[0])
      ->GetPointData()
      ->GetArray(this->GridVelocityArrayName.c_str());
  std::vector<vtkDataObject*> inputs;
  std::vector<double> times;
  std::size_t c = 0;
  for (int j : steps)
  {
    if (own && j != k)
      continue; // (the data's own grid velocity needs no neighbour)
    vtkDataObject* d = this->Step(j);
    if (!d)
      return 0;
    c = j == k ? inputs.size() : c;
    inputs.push_back(d);
    times.push_back(t[j]);
  }
  for (auto it = this->Cache.begin(); it != this->Cache.end();)
    it = std::abs(it->first - k) > 1 ? this->Cache.erase(it) : std::next(it);
  output->ShallowCopy(this->Cache[k]);
  if (!this->Compute(inputs, times, c, output))
    return 0;
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t[k]);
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

bool vtkGridMotionVelocity::Compute(const std::vector<vtkDataObject*>& inputs,
  const std::vector<double>& times, std::size_t c, vtkDataObject* output)
{
  std::vector<std::vector<vtkStructuredGrid*>> leaves(inputs.size());
  std::string error;
  for (std::size_t s = 0; s < inputs.size(); ++s)
  {
    if (!curviflow::StructuredLeaves(inputs[s], leaves[s], error) ||
      (s > c && leaves[s].size() != leaves[c].size()) ||
      (s < c && curviflow::LeavesOf(inputs[c]).size() != leaves[s].size()))
    {
      vtkErrorMacro(<< "The step at time " << times[s] << ": "
                    << (error.empty() ? "its block count differs from its neighbour's" : error)
                    << ".");
      return false;
    }
  }
  const bool hasBefore = c > 0, hasAfter = c + 1 < inputs.size();
  const double tBefore = times[hasBefore ? c - 1 : c];
  const double tAfter = times[hasAfter ? c + 1 : c];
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
        vtkErrorMacro(<< "Block " << b << " at time " << times[c] << ": " << error << ".");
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
        vtkErrorMacro(<< "Block " << b << " at time " << times[c]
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
  return ok;
}

void vtkGridMotionVelocity::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GridVelocityArrayName: " << this->GridVelocityArrayName << "\n";
  os << indent << "InputTimes: " << this->InputTimes.size() << "\n";
  os << indent << "Cache: " << this->Cache.size() << " steps\n";
  os << indent << "LastMoving: " << this->LastMoving << "\n";
  os << indent << "LastGridSpeed: " << this->LastGridSpeed << "\n";
  os << indent << "LastFromArray: " << this->LastFromArray << "\n";
}
