// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearWallFilter.h"

#include "CurviFlowFieldContract.h"

#include "CSpaceTransformKernel.h"
#include "WallFaceKernel.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkCurvilinearWallFilter);

namespace
{
/// Relative tolerance of the periodic-seam test (as vtkCToCSpaceResample's default).
constexpr double SeamTolerance = 1e-6;

/// The speed of every node of @p vectors (3 components).
/// Node speeds of @p vectors, 0 where the velocity is not finite (counted in @p nonFinite).
std::vector<double> Speeds(vtkDataArray* vectors, vtkIdType& nonFinite)
{
  std::vector<double> speed(vectors->GetNumberOfTuples());
  nonFinite = 0;
  const auto tuples = vtk::DataArrayTupleRange<3>(vectors);
  vtkIdType n = 0;
  for (const auto t : tuples)
  {
    const double s = std::sqrt(double(t[0]) * t[0] + double(t[1]) * t[1] + double(t[2]) * t[2]);
    nonFinite += std::isfinite(s) ? 0 : 1;
    speed[n++] = std::isfinite(s) ? s : 0.0;
  }
  return speed;
}

/// Axes of @p grid whose first and last planes coincide (bit per axis).
unsigned PeriodicAxes(vtkStructuredGrid* grid, const int dims[3])
{
  std::vector<double> points(3 * grid->GetNumberOfPoints());
  for (vtkIdType n = 0; n < grid->GetNumberOfPoints(); ++n)
  {
    grid->GetPoint(n, &points[3 * n]);
  }
  curviflow::StructuredGrid g;
  std::copy(dims, dims + 3, g.Dims);
  g.Points = points.data();
  const double diagonal = curviflow::BoundingBoxDiagonal(g);
  unsigned axes = 0;
  for (int a = 0; a < 3; ++a)
  {
    axes |= curviflow::DetectPeriodicAxis(g, a, SeamTolerance, diagonal) ? (1u << a) : 0u;
  }
  return axes;
}
} // namespace

vtkCurvilinearWallFilter::vtkCurvilinearWallFilter()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

int vtkCurvilinearWallFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkStructuredGrid");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  return 1;
}

bool vtkCurvilinearWallFilter::BlockSpeeds(vtkStructuredGrid* grid, std::vector<double>& speed)
{
  speed.clear();
  vtkDataArray* vectors = this->GetInputArrayToProcess(0, grid);
  if (!vectors && this->ForcedFaces == 0)
  {
    vtkErrorMacro("No point vector array to find the walls at rest by: set active vectors, "
                  "choose one with SetInputArrayToProcess, or give ForcedFaces.");
    return false;
  }
  if (vectors &&
    (vectors->GetNumberOfComponents() != 3 ||
      vectors->GetNumberOfTuples() != grid->GetNumberOfPoints()))
  {
    vtkErrorMacro("Array '" << (vectors->GetName() ? vectors->GetName() : "(unnamed)")
                            << "' is not a point vector array (" << vectors->GetNumberOfComponents()
                            << " components, " << vectors->GetNumberOfTuples() << " tuples).");
    return false;
  }
  if (vectors)
  {
    vtkIdType bad = 0;
    speed = Speeds(vectors, bad);
    if (bad > 0)
      vtkWarningMacro(<< bad << " of " << speed.size() << " nodes have a non-finite velocity in '"
                      << (vectors->GetName() ? vectors->GetName() : "(unnamed)")
                      << "': they count as at rest");
  }
  int dims[3];
  grid->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
    vtkWarningMacro("A grid of " << dims[0] << " x " << dims[1] << " x " << dims[2]
                                 << " nodes has no cells along every axis: no wall faces");
  return true;
}

void vtkCurvilinearWallFilter::AddBlock(vtkStructuredGrid* grid, int block,
  const std::vector<double>& speed, double threshold, vtkPolyData* output, vtkIdTypeArray* perFace)
{
  int dims[3];
  grid->GetDimensions(dims);
  const std::vector<curviflow::WallQuad> quads =
    curviflow::FindWallQuads(dims, speed.empty() ? nullptr : speed.data(), threshold,
      unsigned(this->DetectedFaces), unsigned(this->ForcedFaces), PeriodicAxes(grid, dims));
  const std::vector<std::int64_t> counts = curviflow::CountWallQuadsPerFace(quads);
  vtkIdType row[curviflow::NumberOfIndexFaces];
  std::copy(counts.begin(), counts.end(), row);
  perFace->InsertNextTypedTuple(row);

  // The used nodes, numbered in order of first use.
  std::unordered_map<std::int64_t, vtkIdType> local;
  vtkNew<vtkIdList> used;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> face, blockIndex;
  face->SetName("WallFace");
  blockIndex->SetName("BlockIndex");
  for (const curviflow::WallQuad& q : quads)
  {
    vtkIdType ids[4];
    for (int c = 0; c < 4; ++c)
    {
      const auto found = local.emplace(q.Nodes[c], used->GetNumberOfIds());
      if (found.second)
      {
        used->InsertNextId(q.Nodes[c]);
      }
      ids[c] = found.first->second;
    }
    polys->InsertNextCell(4, ids);
    face->InsertNextValue(q.Face);
    blockIndex->InsertNextValue(block);
  }
  vtkNew<vtkPoints> points;
  points->SetDataType(grid->GetPoints()->GetDataType());
  grid->GetPoints()->GetPoints(used, points);
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetPointData()->CopyAllocate(grid->GetPointData(), used->GetNumberOfIds());
  for (vtkIdType n = 0; n < used->GetNumberOfIds(); ++n)
  {
    output->GetPointData()->CopyData(grid->GetPointData(), used->GetId(n), n);
  }
  output->GetCellData()->AddArray(face);
  output->GetCellData()->AddArray(blockIndex);
}

int vtkCurvilinearWallFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  std::vector<vtkStructuredGrid*> grids;
  std::string error;
  if (!curviflow::StructuredLeaves(input, grids, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  // Each block's node speeds (computed once), and the largest over all blocks.
  std::vector<std::vector<double>> speeds(grids.size());
  double maximum = 0.0;
  for (std::size_t b = 0; b < grids.size(); ++b)
  {
    if (!this->BlockSpeeds(grids[b], speeds[b]))
    {
      return 0;
    }
    for (const double v : speeds[b])
    {
      maximum = std::max(maximum, v);
    }
  }
  // A field at rest everywhere has no walls to tell from the flow.
  const double threshold = maximum > 0.0 ? this->RelativeSpeedTolerance * maximum : -1.0;
  vtkNew<vtkIdTypeArray> perFace;
  perFace->SetName("WallQuadsPerFace");
  perFace->SetNumberOfComponents(curviflow::NumberOfIndexFaces);
  vtkNew<vtkAppendPolyData> append;
  for (std::size_t b = 0; b < grids.size(); ++b)
  {
    vtkNew<vtkPolyData> piece;
    this->AddBlock(grids[b], int(b), speeds[b], threshold, piece, perFace);
    this->UpdateProgress(double(b + 1) / double(grids.size()));
    append->AddInputData(piece);
  }
  if (grids.empty())
    vtkWarningMacro("The input holds no structured grid: no walls.");
  else
  {
    append->Update();
    output->ShallowCopy(append->GetOutput());
  }
  output->GetFieldData()->AddArray(perFace);
  return 1;
}

void vtkCurvilinearWallFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RelativeSpeedTolerance: " << this->RelativeSpeedTolerance << "\n";
  os << indent << "DetectedFaces: " << this->DetectedFaces << "\n";
  os << indent << "ForcedFaces: " << this->ForcedFaces << "\n";
}
