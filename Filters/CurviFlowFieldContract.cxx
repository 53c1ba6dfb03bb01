// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowFieldContract.h"

#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDataObjectTree.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkDataSet.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>

namespace curviflow
{
namespace
{
/// Copies a 3-component velocity array into floats; the first non-finite tuple ends it.
struct CopyVelocity
{
  vtkIdType BadTuple = -1;
  double MaximumTexelSpeed = 0.0;

  template <typename ArrayT>
  void operator()(ArrayT* array, float* out, const int dims[3])
  {
    const auto tuples = vtk::DataArrayTupleRange<3>(array);
    vtkIdType t = 0;
    for (const auto tuple : tuples)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double v = static_cast<double>(tuple[c]);
        if (!std::isfinite(v))
        {
          this->BadTuple = t;
          return;
        }
        out[3 * t + c] = static_cast<float>(v);
        this->MaximumTexelSpeed = std::max(this->MaximumTexelSpeed, std::abs(v) * dims[c]);
      }
      ++t;
    }
  }
};

/// Copies component 0 of a one-value-per-texel mask as 0/1.
struct CopyMask
{
  template <typename ArrayT>
  void operator()(ArrayT* array, std::uint8_t* out)
  {
    const auto values = vtk::DataArrayValueRange<1>(array);
    std::transform(values.cbegin(), values.cend(), out,
      [](const auto v) { return static_cast<std::uint8_t>(v != 0 ? 1 : 0); });
  }
};
}

ImageAdvectionField::ImageAdvectionField(ImageAdvectionField&& other) noexcept
{
  *this = std::move(other);
}

ImageAdvectionField& ImageAdvectionField::operator=(ImageAdvectionField&& other) noexcept
{
  this->Field = other.Field;
  this->Velocity = std::move(other.Velocity);
  this->Valid = std::move(other.Valid);
  this->MaximumTexelSpeed = other.MaximumTexelSpeed;
  this->Field.Velocity = this->Velocity.empty() ? nullptr : this->Velocity.data();
  this->Field.Valid = this->Valid.empty() ? nullptr : this->Valid.data();
  other.Field = AdvectionField();
  return *this;
}

bool PeriodicAxes(vtkDataObject* data, const int dims[3], bool periodic[3])
{
  std::fill(periodic, periodic + 3, false);
  vtkFieldData* fd = data ? data->GetFieldData() : nullptr;
  vtkDataArray* axes = fd ? fd->GetArray(names::PeriodicAxes) : nullptr;
  if (!axes || axes->GetNumberOfComponents() * axes->GetNumberOfTuples() < 3)
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    const double v =
      axes->GetNumberOfComponents() == 3 ? axes->GetComponent(0, a) : axes->GetComponent(a, 0);
    periodic[a] = v != 0.0 && dims[a] > 2;
  }
  return true;
}

bool AdvectionFieldFromImage(vtkImageData* image, ImageAdvectionField& out, std::string& error)
{
  out = ImageAdvectionField();
  if (!image || image->GetNumberOfPoints() == 0)
  {
    error = "The C-Space image is empty.";
    return false;
  }
  vtkDataArray* vel = image->GetPointData()->GetArray(names::CSpaceVelocity);
  if (!vel)
  {
    vel = image->GetPointData()->GetVectors();
  }
  const vtkIdType n = image->GetNumberOfPoints();
  if (!vel || vel->GetNumberOfComponents() != 3)
  {
    error = "The C-Space image has no 3-component velocity (\"CSpaceVelocity\" or active "
            "vectors): connect the output of vtkCToCSpaceResample.";
    return false;
  }
  if (vel->GetNumberOfTuples() != n)
  {
    error = std::string("The velocity array '") + (vel->GetName() ? vel->GetName() : "") +
      "' has " + std::to_string(vel->GetNumberOfTuples()) + " tuples for " + std::to_string(n) +
      " texels.";
    return false;
  }
  AdvectionField& f = out.Field;
  image->GetDimensions(f.Dims);
  out.Velocity.resize(3 * static_cast<std::size_t>(n));
  CopyVelocity copy;
  if (!vtkArrayDispatch::Dispatch::Execute(vel, copy, out.Velocity.data(), f.Dims))
  {
    copy(vel, out.Velocity.data(), f.Dims);
  }
  if (copy.BadTuple >= 0)
  {
    error = "Texel " + std::to_string(copy.BadTuple) + " has a non-finite velocity.";
    out = ImageAdvectionField();
    return false;
  }
  out.MaximumTexelSpeed = copy.MaximumTexelSpeed;
  f.Velocity = out.Velocity.data();
  if (vtkDataArray* mask = image->GetPointData()->GetArray(names::ValidMask))
  {
    if (mask->GetNumberOfTuples() != n || mask->GetNumberOfComponents() != 1)
    {
      error = "The ValidMask array does not hold one value per texel.";
      out = ImageAdvectionField();
      return false;
    }
    out.Valid.resize(static_cast<std::size_t>(n));
    CopyMask copyMask;
    if (!vtkArrayDispatch::Dispatch::Execute(mask, copyMask, out.Valid.data()))
    {
      copyMask(mask, out.Valid.data());
    }
    f.Valid = out.Valid.data();
  }
  PeriodicAxes(image, f.Dims, f.Periodic);
  return true;
}

double RobustTexelSpeed(vtkImageData* image, const ImageAdvectionField& field)
{
  std::vector<std::uint8_t> excluded;
  vtkDataArray* flags = image ? image->GetPointData()->GetArray(names::QualityFlags) : nullptr;
  if (flags && flags->GetNumberOfTuples() == field.Field.NumberOfTexels())
  {
    excluded.resize(static_cast<std::size_t>(flags->GetNumberOfTuples()));
    for (vtkIdType t = 0; t < flags->GetNumberOfTuples(); ++t)
    {
      excluded[t] = (static_cast<int>(flags->GetComponent(t, 0)) & RegularisedNodeFlag) ? 1 : 0;
    }
  }
  const double robust = TexelSpeedQuantile(
    field.Field, excluded.empty() ? nullptr : excluded.data(), RobustSpeedQuantile);
  return robust > 0.0 ? robust : field.MaximumTexelSpeed;
}

vtkDataObject* UpstreamAt(vtkAlgorithm* algorithm, double time)
{
  vtkAlgorithm* upstream = algorithm->GetInputAlgorithm(0, 0);
  const int port = algorithm->GetInputConnection(0, 0)->GetIndex();
  auto* executive = vtkStreamingDemandDrivenPipeline::SafeDownCast(upstream->GetExecutive());
  upstream->GetOutputInformation(port)->Set(
    vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), time);
  return executive && executive->Update(port) ? upstream->GetOutputDataObject(port) : nullptr;
}

double TimeSlack(const std::vector<double>& times)
{
  return times.empty() ? 0.0 : 1e-9 * std::max(1.0, std::abs(times.back() - times.front()));
}

vtkSmartPointer<vtkDataObject> OwnCopy(vtkDataObject* data)
{
  vtkSmartPointer<vtkDataObject> copy;
  if (data)
  {
    copy.TakeReference(data->NewInstance());
    copy->ShallowCopy(data);
  }
  return copy;
}

void RequestWholeExtents(vtkInformationVector** inputs, int ports)
{
  for (int port = 0; port < ports; ++port)
  {
    vtkInformation* info = inputs[port]->GetInformationObject(0);
    if (info && info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
        info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    }
  }
}

bool StructuredLeaves(
  vtkDataObject* data, std::vector<vtkStructuredGrid*>& grids, std::string& error)
{
  grids.clear();
  if (auto grid = vtkStructuredGrid::SafeDownCast(data))
  {
    grids.push_back(grid);
    return true;
  }
  auto mb = vtkMultiBlockDataSet::SafeDownCast(data);
  if (!mb)
  {
    error = std::string("the input is a ") + (data ? data->GetClassName() : "null object") +
      ", not a vtkStructuredGrid or a vtkMultiBlockDataSet of them";
    return false;
  }
  vtkSmartPointer<vtkDataObjectTreeIterator> it;
  it.TakeReference(mb->NewTreeIterator());
  it->SkipEmptyNodesOn();
  it->VisitOnlyLeavesOn();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto grid = vtkStructuredGrid::SafeDownCast(it->GetCurrentDataObject());
    if (!grid)
    {
      error = "Block " + std::to_string(it->GetCurrentFlatIndex()) + " is a " +
        it->GetCurrentDataObject()->GetClassName() + ", not a vtkStructuredGrid.";
      return false;
    }
    grids.push_back(grid);
  }
  return true;
}

bool ForEachLeafCopy(
  vtkDataObject* output, const std::function<bool(vtkDataSet*, std::size_t)>& visit)
{
  auto* tree = vtkDataObjectTree::SafeDownCast(output);
  if (!tree)
  {
    auto* ds = vtkDataSet::SafeDownCast(output);
    return !ds || visit(ds, 0);
  }
  vtkSmartPointer<vtkDataObjectTreeIterator> it;
  it.TakeReference(tree->NewTreeIterator());
  it->SkipEmptyNodesOn();
  it->VisitOnlyLeavesOn();
  std::size_t index = 0;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem(), ++index)
  {
    auto* leaf = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
    if (!leaf)
      continue;
    vtkSmartPointer<vtkDataSet> copy;
    copy.TakeReference(leaf->NewInstance());
    copy->ShallowCopy(leaf);
    tree->SetDataSet(it, copy);
    if (!visit(copy, index))
      return false;
  }
  return true;
}

std::vector<vtkDataObject*> LeavesOf(vtkDataObject* data, bool keepEmpty)
{
  std::vector<vtkDataObject*> leaves;
  auto* tree = vtkDataObjectTree::SafeDownCast(data);
  if (!tree)
  {
    if (data)
      leaves.push_back(data);
    return leaves;
  }
  vtkSmartPointer<vtkDataObjectTreeIterator> it;
  it.TakeReference(tree->NewTreeIterator());
  it->SetSkipEmptyNodes(!keepEmpty);
  it->VisitOnlyLeavesOn();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    leaves.push_back(it->GetCurrentDataObject());
  }
  return leaves;
}

std::string VolumeGridProblem(
  const std::vector<vtkStructuredGrid*>& grids, const std::string& vectors)
{
  for (std::size_t b = 0; b < grids.size(); ++b)
  {
    int d[3];
    grids[b]->GetDimensions(d);
    if (std::min({ d[0], d[1], d[2] }) < 2)
    {
      return "Grid " + std::to_string(b) + " is 2D (" + std::to_string(d[0]) + " x " +
        std::to_string(d[1]) + " x " + std::to_string(d[2]) +
        " nodes): the texture is sliced through cells with volume; show a 2D grid as a surface "
        "(e.g. ParaView's Surface LIC).";
    }
  }
  vtkPointData* pd = grids.empty() ? nullptr : grids[0]->GetPointData();
  vtkDataArray* v = !pd ? nullptr
    : vectors.empty()   ? pd->GetVectors()
                        : pd->GetArray(vectors.c_str());
  if (!v || v->GetNumberOfComponents() != 3)
  {
    return "The grid has no point vectors" +
      (vectors.empty() ? std::string() : " '" + vectors + "'") +
      " of 3 components to advect (choose them: the pipeline's VectorsName, ParaView's Advection "
      "Vectors, curviflow-render's --array).";
  }
  return std::string();
}
}
