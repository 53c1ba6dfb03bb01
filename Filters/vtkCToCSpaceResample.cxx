// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCToCSpaceResample.h"

#include "CSpaceTransformKernel.h"

#include "vtkCellData.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

vtkStandardNewMacro(vtkCToCSpaceResample);

namespace
{
// Bytes per texel of the output: 3 + 1 + 1 reals and two uint8 arrays.
double BytesPerTexel(int precision)
{
  return 5.0 * (precision == vtkAlgorithm::DOUBLE_PRECISION ? 8.0 : 4.0) + 2.0;
}

template <typename ArrayT>
vtkSmartPointer<ArrayT> NewArray(const char* name, int components, vtkIdType tuples)
{
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  return a;
}

void AddCount(vtkFieldData* fd, const char* name, vtkIdType value)
{
  vtkNew<vtkIdTypeArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

} // namespace

vtkCToCSpaceResample::vtkCToCSpaceResample()
{
  this->SetBlankingArrayName("IBlank");
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

vtkCToCSpaceResample::~vtkCToCSpaceResample()
{
  this->SetBlankingArrayName(nullptr);
}

int vtkCToCSpaceResample::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkStructuredGrid");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  return 1;
}

int vtkCToCSpaceResample::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataObject");
  return 1;
}

int vtkCToCSpaceResample::RequestDataObject(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  if (!input)
  {
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* output = outInfo->Get(vtkDataObject::DATA_OBJECT());
  if (vtkMultiBlockDataSet::SafeDownCast(input))
  {
    if (!vtkMultiBlockDataSet::SafeDownCast(output))
    {
      vtkNew<vtkMultiBlockDataSet> mb;
      outInfo->Set(vtkDataObject::DATA_OBJECT(), mb);
    }
  }
  else if (!vtkImageData::SafeDownCast(output))
  {
    vtkNew<vtkImageData> image;
    outInfo->Set(vtkDataObject::DATA_OBJECT(), image);
  }
  return 1;
}

void vtkCToCSpaceResample::ComputeTexelCounts(const int nodes[3], int texels[3]) const
{
  for (int a = 0; a < 3; ++a)
  {
    texels[a] = curviflow::TexelCount(
      nodes[a], this->OutputDimensions[a], this->SamplingFactor, this->PowerOfTwo);
  }
}

int vtkCToCSpaceResample::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (!inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return 1; // composite input: one image per block, described in RequestData
  }
  int ext[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), ext);
  const int nodes[3] = { ext[1] - ext[0] + 1, ext[3] - ext[2] + 1, ext[5] - ext[4] + 1 };
  int texels[3];
  this->ComputeTexelCounts(nodes, texels);
  const int outExt[6] = { 0, texels[0] - 1, 0, texels[1] - 1, 0, texels[2] - 1 };
  double spacing[3], origin[3] = { 0, 0, 0 };
  for (int a = 0; a < 3; ++a)
  {
    spacing[a] = texels[a] > 1 ? double(nodes[a] - 1) / (texels[a] - 1) : 1.0;
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), outExt, 6);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  return 1;
}

int vtkCToCSpaceResample::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole grid is needed: the output's texel extent says nothing about node extents.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::EXACT_EXTENT(), 1);
  }
  return 1;
}

int vtkCToCSpaceResample::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkDataObject* output = vtkDataObject::GetData(outputVector, 0);
  if (auto grid = vtkStructuredGrid::SafeDownCast(input))
  {
    auto image = vtkImageData::SafeDownCast(output);
    return this->TransformGrid(grid, image, 0.0, 1.0) ? 1 : 0;
  }
  auto inMB = vtkMultiBlockDataSet::SafeDownCast(input);
  auto outMB = vtkMultiBlockDataSet::SafeDownCast(output);
  if (!inMB || !outMB)
  {
    vtkErrorMacro("Input must be a vtkStructuredGrid or a vtkMultiBlockDataSet of them, not "
      << (input ? input->GetClassName() : "nothing") << ".");
    return 0;
  }
  outMB->CopyStructure(inMB);
  vtkSmartPointer<vtkDataObjectTreeIterator> it;
  it.TakeReference(inMB->NewTreeIterator());
  it->SkipEmptyNodesOn();
  it->VisitOnlyLeavesOn();
  int leaves = 0;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    ++leaves;
  }
  if (leaves == 0)
  {
    vtkErrorMacro("The multiblock input holds no grid.");
    return 0;
  }
  int done = 0;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem(), ++done)
  {
    auto grid = vtkStructuredGrid::SafeDownCast(it->GetCurrentDataObject());
    if (!grid)
    {
      vtkErrorMacro("Block " << it->GetCurrentFlatIndex() << " is a "
                             << it->GetCurrentDataObject()->GetClassName()
                             << ", not a vtkStructuredGrid.");
      return 0;
    }
    vtkNew<vtkImageData> image;
    if (!this->TransformGrid(grid, image, double(done) / leaves, double(done + 1) / leaves))
    {
      vtkErrorMacro("Block " << it->GetCurrentFlatIndex() << " could not be transformed.");
      return 0;
    }
    outMB->SetDataSet(it, image);
  }
  return 1;
}

bool vtkCToCSpaceResample::TransformGrid(
  vtkStructuredGrid* input, vtkImageData* output, double p0, double p1)
{
  using namespace curviflow;
  if (!output)
  {
    vtkErrorMacro("No output image.");
    return false;
  }
  int dims[3];
  input->GetDimensions(dims);
  const vtkIdType numNodes = vtkIdType(dims[0]) * dims[1] * dims[2];
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1 || numNodes == 0 || !input->GetPoints())
  {
    vtkErrorMacro("The structured grid is empty.");
    return false;
  }
  if (dims[0] < 2 && dims[1] < 2 && dims[2] < 2)
  {
    vtkErrorMacro("The structured grid has fewer than 2 nodes along every axis ("
      << dims[0] << "x" << dims[1] << "x" << dims[2] << "): no flow to transform.");
    return false;
  }
  if (input->GetNumberOfPoints() != numNodes)
  {
    vtkErrorMacro("The grid has " << input->GetNumberOfPoints() << " points but dimensions "
                                  << dims[0] << "x" << dims[1] << "x" << dims[2] << ".");
    return false;
  }
  vtkDataArray* vectors = this->GetInputArrayToProcess(0, input);
  if (!vectors)
  {
    vtkErrorMacro("No point vector array to transform: set active vectors or choose one with "
                  "SetInputArrayToProcess.");
    return false;
  }
  if (vectors->GetNumberOfComponents() != 3 || vectors->GetNumberOfTuples() != numNodes)
  {
    vtkErrorMacro("Array '" << (vectors->GetName() ? vectors->GetName() : "(unnamed)")
                            << "' is not a point vector array (" << vectors->GetNumberOfComponents()
                            << " components, " << vectors->GetNumberOfTuples() << " tuples).");
    return false;
  }

  // Size guard before any large allocation.
  int texels[3];
  this->ComputeTexelCounts(dims, texels);
  const double numTexelsD = double(texels[0]) * texels[1] * texels[2];
  const double outBytes = numTexelsD * BytesPerTexel(this->OutputPrecision);
  if (outBytes > this->MaximumOutputMemory * 1048576.0 || numTexelsD > 9.0e18)
  {
    vtkErrorMacro("The C-Space image of " << texels[0] << "x" << texels[1] << "x" << texels[2]
                                          << " texels would need " << outBytes / 1048576.0
                                          << " MiB, more than MaximumOutputMemory ("
                                          << this->MaximumOutputMemory << " MiB).");
    return false;
  }
  const vtkIdType numTexels = vtkIdType(numTexelsD);

  // Coordinates and velocities as doubles; non-finite coordinates are an error.
  std::vector<double> points(3 * numNodes), velocity(3 * numNodes);
  vtkDataArray* coords = input->GetPoints()->GetData();
  for (vtkIdType n = 0; n < numNodes; ++n)
  {
    coords->GetTuple(n, &points[3 * n]);
    vectors->GetTuple(n, &velocity[3 * n]);
  }
  for (vtkIdType n = 0; n < 3 * numNodes; ++n)
  {
    if (!std::isfinite(points[n]))
    {
      vtkErrorMacro("Node " << n / 3 << " has a non-finite coordinate.");
      return false;
    }
  }

  // Node flags: holes from blanking and ghost arrays, non-finite velocities.
  std::vector<std::uint8_t> nodeFlags(numNodes, 0);
  vtkIdType blanked = 0, sanitised = 0, hiddenCells = 0;
  if (this->UseBlanking)
  {
    vtkDataArray* iblank =
      this->BlankingArrayName ? input->GetPointData()->GetArray(this->BlankingArrayName) : nullptr;
    vtkUnsignedCharArray* ghosts = input->GetPointGhostArray();
    for (vtkIdType n = 0; n < numNodes; ++n)
    {
      const bool hole = (iblank && iblank->GetComponent(n, 0) == 0.0) ||
        (ghosts && (ghosts->GetValue(n) & vtkDataSetAttributes::HIDDENPOINT));
      if (hole)
      {
        nodeFlags[n] |= NodeBlanked;
        ++blanked;
      }
    }
  }
  for (vtkIdType n = 0; n < numNodes; ++n)
  {
    const double* v = &velocity[3 * n];
    if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])))
    {
      if (!this->SanitizeNonFiniteVectors)
      {
        vtkErrorMacro("Node " << n
                              << " has a non-finite velocity; enable "
                                 "SanitizeNonFiniteVectors to treat such nodes as holes.");
        return false;
      }
      nodeFlags[n] |= NodeSanitised;
      velocity[3 * n] = velocity[3 * n + 1] = velocity[3 * n + 2] = 0.0;
      ++sanitised;
    }
  }

  StructuredGrid grid;
  std::copy(dims, dims + 3, grid.Dims);
  grid.Points = points.data();
  grid.NodeFlags = nodeFlags.data();
  for (int a = 0; a < 3; ++a)
  {
    grid.Periodic[a] = this->AutoDetectPeriodicity
      ? DetectPeriodicAxis(grid, a, this->PeriodicTolerance)
      : (this->PeriodicAxes[a] != 0 && dims[a] >= 4);
  }
  if (grid.NumberOfFlatAxes() == 1)
  {
    grid.FlatNormal = FlatGridNormal(grid);
  }

  // Stage weights for the progress bar: nodes, cells, texels.
  const vtkIdType numCells = NumberOfCells(grid);
  const double wN = double(numNodes), wC = double(numCells), wT = double(numTexels);
  const double wSum = wN + wC + wT;
  auto stage = [&](vtkIdType count, double from, double to,
                 const std::function<void(vtkIdType, vtkIdType)>& work)
  {
    const vtkIdType chunks = std::max<vtkIdType>(1, std::min<vtkIdType>(count, 20));
    for (vtkIdType c = 0; c < chunks; ++c)
    {
      const vtkIdType b = count * c / chunks, e = count * (c + 1) / chunks;
      vtkSMPTools::For(b, e, [&](vtkIdType bb, vtkIdType ee) { work(bb, ee); });
      this->UpdateProgress(p0 + (p1 - p0) * (from + (to - from) * double(c + 1) / chunks));
      if (this->GetAbortExecute())
      {
        return false;
      }
    }
    return true;
  };

  NodeField nodes;
  nodes.Resize(numNodes);
  const double tol = this->SingularityTolerance;
  if (!stage(numNodes, 0.0, wN / wSum,
        [&](vtkIdType b, vtkIdType e) { TransformNodes(grid, velocity.data(), tol, b, e, nodes); }))
  {
    vtkErrorMacro("Aborted.");
    return false;
  }

  // Cells: scaled corner Jacobians, orientation by majority, classification, hidden cells.
  std::vector<double> minJ(numCells), maxJ(numCells);
  std::vector<std::uint8_t> cellFlags(numCells, 0);
  stage(numCells, wN / wSum, (wN + 0.5 * wC) / wSum,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType c = b; c < e; ++c)
      {
        CellScaledJacobianRange(grid, c, minJ[c], maxJ[c]);
      }
    });
  vtkIdType positive = 0, negative = 0;
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    positive += (minJ[c] + maxJ[c]) > 0.0;
    negative += (minJ[c] + maxJ[c]) < 0.0;
  }
  const int orientation = positive >= negative ? 1 : -1;
  const double ctol = this->DegenerateCellTolerance;
  stage(numCells, (wN + 0.5 * wC) / wSum, (wN + wC) / wSum,
    [&](vtkIdType b, vtkIdType e)
    { ClassifyCells(minJ.data(), maxJ.data(), orientation, ctol, b, e, cellFlags.data()); });
  vtkUnsignedCharArray* cellGhosts = input->GetCellGhostArray();
  if (this->UseBlanking && cellGhosts && cellGhosts->GetNumberOfTuples() == numCells)
  {
    for (vtkIdType c = 0; c < numCells; ++c)
    {
      if (cellGhosts->GetValue(c) & vtkDataSetAttributes::HIDDENCELL)
      {
        cellFlags[c] |= CellHidden;
        ++hiddenCells;
      }
    }
  }
  vtkIdType regularised = 0, folded = 0, degenerate = 0;
  for (vtkIdType n = 0; n < numNodes; ++n)
  {
    regularised += (nodes.Flags[n] & NodeRegularised) ? 1 : 0;
  }
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    folded += (cellFlags[c] & CellFolded) ? 1 : 0;
    degenerate += (cellFlags[c] & CellDegenerate) ? 1 : 0;
  }

  // Resample onto the texture.
  TextureAxis axes[3];
  double spacing[3], scale[3];
  for (int a = 0; a < 3; ++a)
  {
    axes[a].Nodes = dims[a];
    axes[a].Texels = texels[a];
    spacing[a] = texels[a] > 1 ? double(dims[a] - 1) / (texels[a] - 1) : 1.0;
    scale[a] = axes[a].VelocityScale();
  }
  output->Initialize();
  output->SetExtent(0, texels[0] - 1, 0, texels[1] - 1, 0, texels[2] - 1);
  output->SetOrigin(0.0, 0.0, 0.0);
  output->SetSpacing(spacing);

  const bool dbl = this->OutputPrecision == DOUBLE_PRECISION;
  vtkSmartPointer<vtkDataArray> vel, det, rcond;
  if (dbl)
  {
    vel = NewArray<vtkDoubleArray>("CSpaceVelocity", 3, numTexels);
    det = NewArray<vtkDoubleArray>("JacobianDeterminant", 1, numTexels);
    rcond = NewArray<vtkDoubleArray>("ReciprocalCondition", 1, numTexels);
  }
  else
  {
    vel = NewArray<vtkFloatArray>("CSpaceVelocity", 3, numTexels);
    det = NewArray<vtkFloatArray>("JacobianDeterminant", 1, numTexels);
    rcond = NewArray<vtkFloatArray>("ReciprocalCondition", 1, numTexels);
  }
  auto valid = NewArray<vtkUnsignedCharArray>("ValidMask", 1, numTexels);
  auto flags = NewArray<vtkUnsignedCharArray>("QualityFlags", 1, numTexels);
  std::uint8_t* pm = valid->GetPointer(0);
  std::uint8_t* pf = flags->GetPointer(0);
  const std::uint8_t* cf = cellFlags.data();
  const bool ok = stage(numTexels, (wN + wC) / wSum, 1.0,
    [&](vtkIdType b, vtkIdType e)
    {
      if (dbl)
      {
        ResampleTexels<double>(grid, nodes, cf, axes, b, e,
          static_cast<double*>(vel->GetVoidPointer(0)),
          static_cast<double*>(det->GetVoidPointer(0)),
          static_cast<double*>(rcond->GetVoidPointer(0)), pm, pf);
      }
      else
      {
        ResampleTexels<float>(grid, nodes, cf, axes, b, e,
          static_cast<float*>(vel->GetVoidPointer(0)), static_cast<float*>(det->GetVoidPointer(0)),
          static_cast<float*>(rcond->GetVoidPointer(0)), pm, pf);
      }
    });
  if (!ok)
  {
    vtkErrorMacro("Aborted.");
    return false;
  }
  vtkPointData* pd = output->GetPointData();
  pd->SetVectors(vel);
  pd->AddArray(det);
  pd->AddArray(rcond);
  pd->AddArray(valid);
  pd->AddArray(flags);

  vtkFieldData* fd = output->GetFieldData();
  vtkNew<vtkIntArray> periodic;
  periodic->SetName("PeriodicAxes");
  vtkNew<vtkIntArray> gridDims;
  gridDims->SetName("GridDimensions");
  vtkNew<vtkDoubleArray> velScale;
  velScale->SetName("TextureVelocityScale");
  for (int a = 0; a < 3; ++a)
  {
    periodic->InsertNextValue(grid.Periodic[a] ? 1 : 0);
    gridDims->InsertNextValue(dims[a]);
    velScale->InsertNextValue(scale[a]);
  }
  fd->AddArray(periodic);
  fd->AddArray(gridDims);
  fd->AddArray(velScale);
  vtkNew<vtkIntArray> orient;
  orient->SetName("GridOrientation");
  orient->InsertNextValue(orientation);
  fd->AddArray(orient);
  AddCount(fd, "RegularisedNodes", regularised);
  AddCount(fd, "BlankedNodes", blanked);
  AddCount(fd, "SanitisedNodes", sanitised);
  AddCount(fd, "DegenerateCells", degenerate);
  AddCount(fd, "FoldedCells", folded);
  AddCount(fd, "HiddenCells", hiddenCells);
  if (sanitised > 0)
  {
    vtkWarningMacro(<< sanitised << " nodes with non-finite velocity were treated as holes.");
  }
  return true;
}

void vtkCToCSpaceResample::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputDimensions: " << this->OutputDimensions[0] << " "
     << this->OutputDimensions[1] << " " << this->OutputDimensions[2] << "\n";
  os << indent << "SamplingFactor: " << this->SamplingFactor << "\n";
  os << indent << "PowerOfTwo: " << this->PowerOfTwo << "\n";
  os << indent << "SingularityTolerance: " << this->SingularityTolerance << "\n";
  os << indent << "DegenerateCellTolerance: " << this->DegenerateCellTolerance << "\n";
  os << indent << "AutoDetectPeriodicity: " << this->AutoDetectPeriodicity << "\n";
  os << indent << "PeriodicTolerance: " << this->PeriodicTolerance << "\n";
  os << indent << "PeriodicAxes: " << this->PeriodicAxes[0] << " " << this->PeriodicAxes[1] << " "
     << this->PeriodicAxes[2] << "\n";
  os << indent << "UseBlanking: " << this->UseBlanking << "\n";
  os << indent
     << "BlankingArrayName: " << (this->BlankingArrayName ? this->BlankingArrayName : "(none)")
     << "\n";
  os << indent << "SanitizeNonFiniteVectors: " << this->SanitizeNonFiniteVectors << "\n";
  os << indent << "OutputPrecision: " << this->OutputPrecision << "\n";
  os << indent << "MaximumOutputMemory: " << this->MaximumOutputMemory << " MiB\n";
}
