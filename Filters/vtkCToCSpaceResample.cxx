// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCToCSpaceResample.h"

#include "CurviFlowBlockConnectivity.h"
#include "CurviFlowCSpaceArrays.h"
#include "CurviFlowChimera.h"
#include "CurviFlowProgressStages.h"
#include "CurviFlowThreads.h"

#include "CSpaceTransformKernel.h"
#include "CurviFlowFieldContract.h"

#include "vtkArrayDispatch.h"
#include "vtkCellData.h"
#include "vtkDataArrayRange.h"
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
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkCToCSpaceResample);

using curviflow::ProgressStages;
using curviflow::TextureArrays;

namespace
{
// Bytes per texel of the output: 3 + 1 + 1 reals and two uint8 arrays.
double BytesPerTexel(int precision)
{
  return 5.0 * (precision == vtkAlgorithm::DOUBLE_PRECISION ? 8.0 : 4.0) + 2.0;
}

void AddCount(vtkFieldData* fd, const char* name, vtkIdType value)
{
  vtkNew<vtkIdTypeArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

constexpr double BytesPerMiB = 1048576.0;
/// Texel counts beyond this do not fit a vtkIdType (with margin).
constexpr double MaximumTexelCount = 9.0e18;
/// The counts of the output's field data.
struct QualityCounts
{
  vtkIdType Blanked = 0;
  vtkIdType Sanitised = 0;
  vtkIdType HiddenCells = 0;
  vtkIdType Regularised = 0;
  vtkIdType Folded = 0;
  vtkIdType Degenerate = 0;
};

/**
 * Cells: scaled corner Jacobians (progress @p from to @p mid), the grid's orientation by
 * majority (returned, +1 or -1), and each cell's classification into @p cellFlags (progress
 * @p mid to @p to). @p minJ and @p maxJ are scratch; @p unitEdges holds UnitEdges of every node
 * of a solid grid (no flat axis). An abort shows at the next stage.
 */
int ClassifyGridCells(const curviflow::StructuredGrid& grid, double tolerance,
  const ProgressStages& stages, double from, double mid, double to,
  std::vector<std::uint8_t>& cellFlags, std::vector<double>& minJ, std::vector<double>& maxJ,
  const std::vector<curviflow::EdgeReal>& unitEdges)
{
  const vtkIdType numCells = static_cast<vtkIdType>(cellFlags.size());
  minJ.resize(numCells);
  maxJ.resize(numCells);
  // The cells' orientation votes are counted where their ranges are computed.
  std::atomic<vtkIdType> positive{ 0 }, negative{ 0 };
  auto vote = [&](vtkIdType b, vtkIdType e)
  {
    vtkIdType p = 0, n = 0;
    for (vtkIdType c = b; c < e; ++c)
    {
      p += (minJ[c] + maxJ[c]) > 0.0;
      n += (minJ[c] + maxJ[c]) < 0.0;
    }
    positive += p;
    negative += n;
  };
  if (grid.NumberOfFlatAxes() == 0)
  {
    stages.Run(numCells, from, mid,
      [&](vtkIdType b, vtkIdType e)
      {
        curviflow::SolidCellScaledJacobianRanges(
          grid, unitEdges.data(), tolerance, b, e, minJ.data(), maxJ.data());
        vote(b, e);
      });
  }
  else
  {
    stages.Run(numCells, from, mid,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType c = b; c < e; ++c)
        {
          curviflow::CellScaledJacobianRange(grid, c, minJ[c], maxJ[c]);
        }
        vote(b, e);
      });
  }
  const int orientation = positive >= negative ? 1 : -1;
  stages.Run(numCells, mid, to,
    [&](vtkIdType b, vtkIdType e)
    {
      curviflow::ClassifyCells(
        minJ.data(), maxJ.data(), orientation, tolerance, b, e, cellFlags.data());
    });
  return orientation;
}

/// What CopyTuples saw: whether every value is finite and, when asked, the tuples' bounds.
struct TupleScan
{
  bool Finite = true;
  glm::dvec3 Lo{ std::numeric_limits<double>::max() };
  glm::dvec3 Hi{ -std::numeric_limits<double>::max() };
};

/// Copies the 3-component tuples of @p array into @p out as doubles, in parallel (the
/// value types VTK's readers produce are dispatched without virtual calls per value), and
/// scans them in the same pass.
struct CopyTuplesWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, double* out, bool bounds, TupleScan& scan) const
  {
    const auto values = vtk::DataArrayValueRange<3>(array);
    std::mutex merge;
    vtkSMPTools::For(0, values.size() / 3,
      [&](vtkIdType b, vtkIdType e)
      {
        TupleScan local;
        bool finite = true;
        for (vtkIdType t = b; t < e; ++t)
        {
          const glm::dvec3 x(static_cast<double>(values[3 * t]),
            static_cast<double>(values[3 * t + 1]), static_cast<double>(values[3 * t + 2]));
          out[3 * t] = x.x;
          out[3 * t + 1] = x.y;
          out[3 * t + 2] = x.z;
          const glm::dvec3 zero = x - x; // 0 exactly when finite, NaN otherwise
          finite = finite && zero.x == 0.0 && zero.y == 0.0 && zero.z == 0.0;
          if (bounds)
          {
            local.Lo = glm::min(local.Lo, x);
            local.Hi = glm::max(local.Hi, x);
          }
        }
        const std::lock_guard<std::mutex> lock(merge);
        scan.Finite = scan.Finite && finite;
        scan.Lo = glm::min(scan.Lo, local.Lo);
        scan.Hi = glm::max(scan.Hi, local.Hi);
      });
  }
};

TupleScan CopyTuples(vtkDataArray* array, double* out, bool bounds)
{
  using Dispatcher = vtkArrayDispatch::DispatchByValueType<vtkArrayDispatch::Reals>;
  CopyTuplesWorker worker;
  TupleScan scan;
  if (!Dispatcher::Execute(array, worker, out, bounds, scan))
  {
    worker(array, out, bounds, scan);
  }
  return scan;
}

/// Add the regularised nodes and the folded and degenerate cells to @p counts.
void CountQuality(const curviflow::NodeField& nodes, vtkIdType numNodes,
  const std::vector<std::uint8_t>& cellFlags, QualityCounts& counts)
{
  for (vtkIdType n = 0; n < numNodes; ++n)
  {
    counts.Regularised += (nodes.Flags[n] & curviflow::NodeRegularised) ? 1 : 0;
  }
  for (const std::uint8_t flags : cellFlags)
  {
    counts.Folded += (flags & curviflow::CellFolded) ? 1 : 0;
    counts.Degenerate += (flags & curviflow::CellDegenerate) ? 1 : 0;
  }
}

/// What the user must hear of @p counts: sanitised nodes, a grid without volume.
std::vector<std::string> QualityWarnings(const QualityCounts& counts, vtkIdType numCells)
{
  std::vector<std::string> out;
  if (counts.Sanitised > 0)
  {
    out.push_back(
      std::to_string(counts.Sanitised) + " nodes with non-finite velocity were treated as holes.");
  }
  if (numCells > 0 && counts.Degenerate == numCells)
  {
    out.push_back("Every one of the " + std::to_string(numCells) +
      " cells is degenerate (no volume: the points coincide, lie in one plane or collapse): "
      "the C-Space velocity is regularised everywhere and no cell can be drawn.");
  }
  return out;
}

/// The field data of the C-Space image (see the class documentation).
void AddFieldData(vtkFieldData* fd, const bool periodicAxes[3], const int dims[3],
  const double velocityScale[3], int orientation, const QualityCounts& counts)
{
  namespace names = curviflow::names;
  vtkNew<vtkIntArray> periodic;
  periodic->SetName(names::PeriodicAxes);
  vtkNew<vtkIntArray> gridDims;
  gridDims->SetName(names::GridDimensions);
  vtkNew<vtkDoubleArray> velScale;
  velScale->SetName(names::TextureVelocityScale);
  for (int a = 0; a < 3; ++a)
  {
    periodic->InsertNextValue(periodicAxes[a] ? 1 : 0);
    gridDims->InsertNextValue(dims[a]);
    velScale->InsertNextValue(velocityScale[a]);
  }
  fd->AddArray(periodic);
  fd->AddArray(gridDims);
  fd->AddArray(velScale);
  vtkNew<vtkIntArray> orient;
  orient->SetName(names::GridOrientation);
  orient->InsertNextValue(orientation);
  fd->AddArray(orient);
  AddCount(fd, names::RegularisedNodes, counts.Regularised);
  AddCount(fd, names::BlankedNodes, counts.Blanked);
  AddCount(fd, names::SanitisedNodes, counts.Sanitised);
  AddCount(fd, names::DegenerateCells, counts.Degenerate);
  AddCount(fd, names::FoldedCells, counts.Folded);
  AddCount(fd, names::HiddenCells, counts.HiddenCells);
}

} // namespace

/// TransformGrid's scratch arrays; resized (never shrunk) per execution.
struct vtkCToCSpaceResample::Workspace
{
  std::vector<double> Points, Velocity, MinJ, MaxJ;
  std::vector<curviflow::EdgeReal> UnitEdges;
  double Diagonal = 0.0;      ///< of the points' bounding box
  bool VelocityFinite = true; ///< every velocity component is finite
  std::vector<std::uint8_t> NodeFlags, CellFlags;
  curviflow::NodeField Nodes;
  /// The output arrays of the last execution (refilled when nobody else holds them).
  vtkNew<vtkPointData> LastArrays;
  /// The last multiblock input's interfaces (searched again when its blocks change).
  curviflow::ConnectivityCache Connectivity;
};

vtkCToCSpaceResample::vtkCToCSpaceResample()
  : Scratch(new Workspace)
{
  curviflow::UseThreadedSMPBackend(); // (its loops on threads: CurviFlowThreads.h)
  this->SetBlankingArrayName("IBlank");
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

vtkCToCSpaceResample::~vtkCToCSpaceResample()
{
  this->SetBlankingArrayName(nullptr);
  delete this->Scratch;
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

bool vtkCToCSpaceResample::CheckProperties()
{
  const double* f = this->AxisSamplingFactors;
  if (const char* bad = curviflow::FirstNonFinite({ { "SamplingFactor", this->SamplingFactor },
        { "AxisSamplingFactors", f[0] }, { "AxisSamplingFactors", f[1] },
        { "AxisSamplingFactors", f[2] }, { "SingularityTolerance", this->SingularityTolerance },
        { "DegenerateCellTolerance", this->DegenerateCellTolerance },
        { "PeriodicTolerance", this->PeriodicTolerance },
        { "MaximumOutputMemory", this->MaximumOutputMemory } }))
  {
    vtkErrorMacro("The property " << bad << " is not a finite number.");
    return false;
  }
  if (!(f[0] > 0.0 && f[1] > 0.0 && f[2] > 0.0))
  {
    vtkErrorMacro(
      "AxisSamplingFactors must be positive (" << f[0] << " " << f[1] << " " << f[2] << ").");
    return false;
  }
  return true;
}

void vtkCToCSpaceResample::ComputeTexelCounts(const int nodes[3], int texels[3]) const
{
  for (int a = 0; a < 3; ++a)
  {
    texels[a] = curviflow::TexelCount(nodes[a], this->OutputDimensions[a],
      this->SamplingFactor * this->AxisSamplingFactors[a], this->PowerOfTwo);
  }
}

int vtkCToCSpaceResample::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (!this->CheckProperties())
  {
    return 0;
  }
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
  // Without KeepWorkspace the scratch memory goes when the request ends, however it ends.
  struct ReleaseScratch
  {
    vtkCToCSpaceResample* Self;
    ~ReleaseScratch()
    {
      if (!this->Self->KeepWorkspace)
      {
        delete this->Self->Scratch;
        this->Self->Scratch = new Workspace;
      }
    }
  } release{ this };
  if (!this->CheckProperties())
  {
    return 0;
  }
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
  // The grids, then their interfaces (whose ghost layers give central differences across
  // them), then each grid's transform.
  std::vector<vtkStructuredGrid*> grids;
  std::string error;
  if (!curviflow::StructuredLeaves(inMB, grids, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const int leaves = static_cast<int>(grids.size());
  if (leaves == 0)
  {
    vtkErrorMacro("The multiblock input holds no grid.");
    return 0;
  }
  curviflow::ConnectivityReport connectivity;
  std::vector<curviflow::GhostLayers> ghosts;
  curviflow::AddBlockConnectivity(grids, this->PeriodicTolerance, outMB->GetFieldData(),
    connectivity, &ghosts, &this->Scratch->Connectivity);
  if (connectivity.RejectedContacts > 0)
  {
    vtkWarningMacro(<< connectivity.RejectedContacts
                    << " pairs of block faces touch without matching node by node: they are "
                       "not connected.");
  }
  const curviflow::ChimeraReport chimera = curviflow::AddChimeraDonors(
    grids, this->UseBlanking ? this->BlankingArrayName : nullptr, outMB->GetFieldData());
  if (chimera.Orphans > 0)
  {
    vtkWarningMacro(<< chimera.Orphans << " of the " << chimera.FringeNodes
                    << " fringe nodes (IBlank < 0) lie in no cell of another block without "
                       "holes: they keep their own values.");
  }
  int done = 0;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem(), ++done)
  {
    vtkNew<vtkImageData> image;
    if (!this->TransformGrid(grids[done], image, double(done) / leaves, double(done + 1) / leaves,
          std::size_t(done) < ghosts.size() ? &ghosts[done] : nullptr))
    {
      vtkErrorMacro("Block " << it->GetCurrentFlatIndex() << " could not be transformed.");
      return 0;
    }
    outMB->SetDataSet(it, image);
  }
  return 1;
}

vtkDataArray* vtkCToCSpaceResample::CheckGrid(vtkStructuredGrid* input, int dims[3])
{
  input->GetDimensions(dims);
  const vtkIdType numNodes = vtkIdType(dims[0]) * dims[1] * dims[2];
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1 || numNodes == 0 || !input->GetPoints())
  {
    vtkErrorMacro("The structured grid is empty.");
    return nullptr;
  }
  if (dims[0] < 2 && dims[1] < 2 && dims[2] < 2)
  {
    vtkErrorMacro("The structured grid has fewer than 2 nodes along every axis ("
      << dims[0] << "x" << dims[1] << "x" << dims[2] << "): no flow to transform.");
    return nullptr;
  }
  if (input->GetNumberOfPoints() != numNodes)
  {
    vtkErrorMacro("The grid has " << input->GetNumberOfPoints() << " points but dimensions "
                                  << dims[0] << "x" << dims[1] << "x" << dims[2] << ".");
    return nullptr;
  }
  vtkDataArray* vectors = this->GetInputArrayToProcess(0, input);
  if (!vectors)
  {
    vtkErrorMacro("No point vector array to transform: set active vectors or choose one with "
                  "SetInputArrayToProcess.");
    return nullptr;
  }
  if (vectors->GetNumberOfComponents() != 3 || vectors->GetNumberOfTuples() != numNodes)
  {
    vtkErrorMacro("Array '" << (vectors->GetName() ? vectors->GetName() : "(unnamed)")
                            << "' is not a point vector array (" << vectors->GetNumberOfComponents()
                            << " components, " << vectors->GetNumberOfTuples() << " tuples).");
    return nullptr;
  }
  return vectors;
}

bool vtkCToCSpaceResample::CheckOutputSize(const int dims[3], int texels[3])
{
  this->ComputeTexelCounts(dims, texels);
  const double numTexels = double(texels[0]) * texels[1] * texels[2];
  const double outBytes = numTexels * BytesPerTexel(this->OutputPrecision);
  if (outBytes > this->MaximumOutputMemory * BytesPerMiB || numTexels > MaximumTexelCount)
  {
    vtkErrorMacro("The C-Space image of " << texels[0] << "x" << texels[1] << "x" << texels[2]
                                          << " texels would need " << outBytes / BytesPerMiB
                                          << " MiB, more than MaximumOutputMemory ("
                                          << this->MaximumOutputMemory << " MiB).");
    return false;
  }
  return true;
}

bool vtkCToCSpaceResample::ReadNodes(vtkStructuredGrid* input, vtkDataArray* vectors, Workspace& ws)
{
  const vtkIdType numNodes = input->GetNumberOfPoints();
  ws.Points.resize(3 * numNodes);
  ws.Velocity.resize(3 * numNodes);
  const TupleScan points = CopyTuples(input->GetPoints()->GetData(), ws.Points.data(), true);
  ws.VelocityFinite = CopyTuples(vectors, ws.Velocity.data(), false).Finite;
  if (!points.Finite)
  {
    const auto bad =
      std::find_if(ws.Points.begin(), ws.Points.end(), [](double x) { return !std::isfinite(x); });
    vtkErrorMacro("Node " << (bad - ws.Points.begin()) / 3 << " has a non-finite coordinate.");
    return false;
  }
  ws.Diagonal = numNodes > 0 ? glm::length(points.Hi - points.Lo) : 0.0;
  return true;
}

bool vtkCToCSpaceResample::FlagNodes(vtkStructuredGrid* input, std::vector<double>& velocity,
  bool velocityFinite, std::vector<std::uint8_t>& nodeFlags, vtkIdType& blanked,
  vtkIdType& sanitised)
{
  using namespace curviflow;
  const vtkIdType numNodes = input->GetNumberOfPoints();
  nodeFlags.assign(numNodes, 0);
  blanked = sanitised = 0;
  vtkDataArray* iblank = this->UseBlanking && this->BlankingArrayName
    ? input->GetPointData()->GetArray(this->BlankingArrayName)
    : nullptr;
  vtkUnsignedCharArray* ghosts = this->UseBlanking ? input->GetPointGhostArray() : nullptr;
  for (vtkDataArray* a : { iblank, static_cast<vtkDataArray*>(ghosts) })
  {
    if (a && a->GetNumberOfTuples() != numNodes)
    {
      vtkErrorMacro("The blanking array '" << (a->GetName() ? a->GetName() : "(unnamed)")
                                           << "' has " << a->GetNumberOfTuples() << " values for "
                                           << numNodes << " points.");
      return false;
    }
  }
  if (iblank || ghosts)
  {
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
  // (ReadNodes scanned the velocities: the nodes are visited only when one is not finite.)
  for (vtkIdType n = 0; !velocityFinite && n < numNodes; ++n)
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
  return true;
}

vtkIdType vtkCToCSpaceResample::FlagHiddenCells(
  vtkStructuredGrid* input, std::vector<std::uint8_t>& cellFlags) const
{
  vtkIdType hidden = 0;
  const vtkIdType numCells = static_cast<vtkIdType>(cellFlags.size());
  vtkUnsignedCharArray* cellGhosts = input->GetCellGhostArray();
  if (this->UseBlanking && cellGhosts && cellGhosts->GetNumberOfTuples() == numCells)
  {
    for (vtkIdType c = 0; c < numCells; ++c)
    {
      if (cellGhosts->GetValue(c) & vtkDataSetAttributes::HIDDENCELL)
      {
        cellFlags[c] |= curviflow::CellHidden;
        ++hidden;
      }
    }
  }
  return hidden;
}

bool vtkCToCSpaceResample::TransformGrid(vtkStructuredGrid* input, vtkImageData* output, double p0,
  double p1, const curviflow::GhostLayers* ghosts)
{
  using namespace curviflow;
  if (!output)
  {
    vtkErrorMacro("No output image.");
    return false;
  }
  int dims[3], texels[3];
  vtkDataArray* vectors = this->CheckGrid(input, dims);
  if (!vectors || !this->CheckOutputSize(dims, texels)) // size guard before any allocation
  {
    return false;
  }
  const vtkIdType numNodes = vtkIdType(dims[0]) * dims[1] * dims[2];
  const vtkIdType numTexels = vtkIdType(double(texels[0]) * texels[1] * texels[2]);

  // Coordinates and velocities as doubles; node flags: holes from blanking and ghost arrays,
  // non-finite velocities.
  Workspace& ws = *this->Scratch;
  QualityCounts counts;
  if (!this->ReadNodes(input, vectors, ws) ||
    !this->FlagNodes(
      input, ws.Velocity, ws.VelocityFinite, ws.NodeFlags, counts.Blanked, counts.Sanitised))
  {
    return false;
  }

  StructuredGrid grid;
  std::copy(dims, dims + 3, grid.Dims);
  grid.Points = ws.Points.data();
  grid.NodeFlags = ws.NodeFlags.data();
  for (int f = 0; ghosts && f < 6; ++f)
  {
    grid.Ghost[f] = (*ghosts)[f].empty() ? nullptr : (*ghosts)[f].data();
  }
  const double diagonal = ws.Diagonal;
  for (int a = 0; a < 3; ++a)
  {
    grid.Periodic[a] = this->AutoDetectPeriodicity
      ? DetectPeriodicAxis(grid, a, this->PeriodicTolerance, diagonal)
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
  const ProgressStages stages(this, p0, p1);

  NodeField& nodes = ws.Nodes;
  nodes.Resize(numNodes);
  const double tol = this->SingularityTolerance;
  // (The unit edges of the cell stage are taken with the nodes: one pass over the points.)
  const bool solid = grid.NumberOfFlatAxes() == 0;
  ws.UnitEdges.resize(solid ? 9 * numNodes : 0);
  if (!stages.Run(numNodes, 0.0, wN / wSum,
        [&](vtkIdType b, vtkIdType e)
        {
          TransformNodes(
            grid, ws.Velocity.data(), tol, b, e, nodes, solid ? ws.UnitEdges.data() : nullptr);
        }))
  {
    vtkErrorMacro("Aborted.");
    return false;
  }

  // Cells: scaled corner Jacobians, orientation by majority, classification, hidden cells.
  std::vector<std::uint8_t>& cellFlags = ws.CellFlags;
  cellFlags.assign(numCells, 0);
  const int orientation = ClassifyGridCells(grid, this->DegenerateCellTolerance, stages, wN / wSum,
    (wN + 0.5 * wC) / wSum, (wN + wC) / wSum, cellFlags, ws.MinJ, ws.MaxJ, ws.UnitEdges);
  counts.HiddenCells = this->FlagHiddenCells(input, cellFlags);
  CountQuality(nodes, numNodes, cellFlags, counts);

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
  // The executive has cleared the output; the workspace holds the last execution's arrays.
  vtkNew<vtkPointData> previous;
  previous->ShallowCopy(ws.LastArrays);
  ws.LastArrays->Initialize();
  output->Initialize();
  output->SetExtent(0, texels[0] - 1, 0, texels[1] - 1, 0, texels[2] - 1);
  output->SetOrigin(0.0, 0.0, 0.0);
  output->SetSpacing(spacing);

  TextureArrays arrays(
    this->OutputPrecision == DOUBLE_PRECISION, numTexels, previous, this->KeepWorkspace);
  previous->Initialize();
  if (!stages.Run(numTexels, (wN + wC) / wSum, 1.0,
        [&](vtkIdType b, vtkIdType e)
        { arrays.Resample(grid, nodes, cellFlags.data(), axes, b, e); }))
  {
    vtkErrorMacro("Aborted.");
    return false;
  }
  arrays.AddTo(output->GetPointData());
  if (this->KeepWorkspace && output->GetPointData()->GetNumberOfArrays() > 0)
  {
    ws.LastArrays->ShallowCopy(output->GetPointData());
  }
  AddFieldData(output->GetFieldData(), grid.Periodic, dims, scale, orientation, counts);
  for (const std::string& warning : QualityWarnings(counts, numCells))
  {
    vtkWarningMacro(<< warning);
  }
  return true;
}

void vtkCToCSpaceResample::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputDimensions: " << this->OutputDimensions[0] << " "
     << this->OutputDimensions[1] << " " << this->OutputDimensions[2] << "\n";
  os << indent << "SamplingFactor: " << this->SamplingFactor << "\n";
  os << indent << "AxisSamplingFactors: " << this->AxisSamplingFactors[0] << " "
     << this->AxisSamplingFactors[1] << " " << this->AxisSamplingFactors[2] << "\n";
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
  os << indent << "OutputPrecision: "
     << (this->OutputPrecision == DOUBLE_PRECISION ? "DoublePrecision" : "SinglePrecision") << "\n";
  os << indent << "MaximumOutputMemory: " << this->MaximumOutputMemory << " MiB\n";
  os << indent << "KeepWorkspace: " << this->KeepWorkspace << "\n";
}
