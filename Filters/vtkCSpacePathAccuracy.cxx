// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCSpacePathAccuracy.h"

#include "CurviFlowGridPoints.h"
#include "CurviFlowThreads.h"

#include "CSpacePathKernel.h"
#include "CellLocationKernel.h"
#include "CurviFlowFieldContract.h"
#include "vtkCToCSpaceResample.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamTracer.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkCSpacePathAccuracy);

namespace
{
using curviflow::StructuredGrid;

/// Offset added to Seed for the hash of the built-in seed positions.
constexpr std::uint64_t SeedHashOffset = 99;
///@{
/// The P-Space reference: RK45 steps in cell lengths, and its step and speed limits.
constexpr double TracerInitialStep = 0.1;
constexpr double TracerMinimumStep = 1e-3;
constexpr double TracerMaximumStep = 0.25;
constexpr vtkIdType TracerMaximumSteps = 100000;
constexpr double TracerTerminalSpeed = 1e-12;
///@}
/// Largest C-Space RK4 step, in xi units travelled at the local speed.
constexpr double CSpaceStepLength = 0.02;
/// Guards the divisions by a speed or a cell size.
constexpr double Tiny = 1e-300;

/// C-Space positions of the points of @p seeds that lie inside @p grid, in order.
std::vector<glm::dvec3> LocateSeeds(const StructuredGrid& grid, vtkPointSet* seeds)
{
  std::vector<glm::dvec3> seedXi;
  curviflow::StructuredCellLocator locator;
  locator.Build(grid);
  for (vtkIdType s = 0; s < seeds->GetNumberOfPoints(); ++s)
  {
    double x[3];
    seeds->GetPoint(s, x);
    glm::dvec3 xi;
    if (locator.Locate(glm::dvec3(x[0], x[1], x[2]), xi))
    {
      seedXi.push_back(xi);
    }
  }
  return seedXi;
}

/// The P-Space points of @p seedXi into @p points; returns the median cell size at them.
double SeedPoints(
  const StructuredGrid& grid, const std::vector<glm::dvec3>& seedXi, vtkPoints* points)
{
  std::vector<double> seedSize;
  for (const glm::dvec3& xi : seedXi)
  {
    const glm::dvec3 x = curviflow::CSpaceToPSpace(grid, xi);
    points->InsertNextPoint(x.x, x.y, x.z);
    double size;
    curviflow::CellOfPosition(grid, xi, &size);
    seedSize.push_back(size);
  }
  std::sort(seedSize.begin(), seedSize.end());
  return seedSize[seedSize.size() / 2];
}

/// What the comparison along the streamlines found.
struct PathComparison
{
  std::vector<double> Samples; ///< every deviation sampled, in cells
  vtkIdType Paths = 0;
  vtkIdType WorstCell = -1;
  double Worst = -1.0;
};

/**
 * Follow the C-Space path of streamline @p ids (of seed @p start) to each of its points'
 * integration times and record its deviation from the point (in local cell sizes) in
 * @p result and, as the largest per cell, in @p deviation.
 */
void ComparePath(const curviflow::AdvectionField& field, const StructuredGrid& grid, glm::dvec3 xi,
  vtkPolyData* lines, vtkDataArray* times, vtkIdType npts, const vtkIdType* ids,
  vtkDoubleArray* deviation, PathComparison& result)
{
  double t = 0.0;
  for (vtkIdType q = 1; q < npts; ++q)
  {
    const double tq = times->GetTuple1(ids[q]);
    const glm::dvec3 uNow = curviflow::SampleVelocity(field, xi);
    const double speed = std::max(glm::length(uNow), Tiny);
    if (!curviflow::AdvanceCSpacePath(field, xi, tq - t, CSpaceStepLength / speed))
    {
      break;
    }
    t = tq;
    double size;
    const vtkIdType cell = curviflow::CellOfPosition(grid, xi, &size);
    double xs[3];
    lines->GetPoint(ids[q], xs);
    const glm::dvec3 xc = curviflow::CSpaceToPSpace(grid, xi);
    const double d = glm::length(xc - glm::dvec3(xs[0], xs[1], xs[2])) / std::max(size, Tiny);
    result.Samples.push_back(d);
    if (d > result.Worst)
    {
      result.Worst = d;
      result.WorstCell = cell;
    }
    deviation->SetValue(cell, std::max(deviation->GetValue(cell), d));
  }
}

/// Compare every streamline of @p lines with the C-Space path from its seed; sorted samples.
PathComparison ComparePaths(const curviflow::AdvectionField& field, const StructuredGrid& grid,
  const std::vector<glm::dvec3>& seedXi, vtkPolyData* lines, vtkDoubleArray* deviation)
{
  PathComparison result;
  vtkDataArray* times = lines->GetPointData()->GetArray("IntegrationTime");
  vtkDataArray* seedIds = lines->GetCellData()->GetArray("SeedIds");
  if (times && seedIds)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    vtkIdType line = 0;
    vtkCellArray* cells = lines->GetLines();
    for (cells->InitTraversal(); cells->GetNextCell(npts, ids); ++line)
    {
      const vtkIdType s = static_cast<vtkIdType>(seedIds->GetTuple1(line));
      if (s < 0 || s >= vtkIdType(seedXi.size()) || npts < 2)
      {
        continue;
      }
      ++result.Paths;
      ComparePath(field, grid, seedXi[s], lines, times, npts, ids, deviation, result);
    }
  }
  std::sort(result.Samples.begin(), result.Samples.end());
  return result;
}

/// The summary field data of the output (see the class documentation).
void AddStatistics(vtkFieldData* fd, const PathComparison& c, const int dims[3])
{
  auto add = [&](const char* name, double v)
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(v);
    fd->AddArray(a);
  };
  const curviflow::SampleSummary summary = curviflow::SummaryOfSorted(c.Samples);
  add("MedianDeviation", summary.Median);
  add("P90Deviation", summary.P90);
  add("MaximumDeviation", summary.Maximum);
  add("NumberOfSamples", double(c.Samples.size()));
  add("NumberOfPaths", double(c.Paths));
  vtkNew<vtkIntArray> where;
  where->SetName("MaximumDeviationCell");
  where->SetNumberOfComponents(3);
  const int cd0 = dims[0] - 1, cd1 = dims[1] - 1;
  const vtkIdType worstCell = c.WorstCell;
  where->InsertNextTuple3(worstCell < 0 ? -1 : worstCell % cd0,
    worstCell < 0 ? -1 : (worstCell / cd0) % cd1,
    worstCell < 0 ? -1 : worstCell / (vtkIdType(cd0) * cd1));
  fd->AddArray(where);
}
}

vtkCSpacePathAccuracy::vtkCSpacePathAccuracy()
{
  curviflow::UseThreadedSMPBackend(); // (its loops on threads: CurviFlowThreads.h)
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

int vtkCSpacePathAccuracy::RequestInformation(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  if (vtkCompositeDataSet::SafeDownCast(input) && curviflow::LeavesOf(input).empty())
  {
    vtkErrorMacro("The input multi-block holds no structured grid: nothing to trace.");
    return 0;
  }
  return this->Superclass::RequestInformation(request, inputVector, outputVector);
}

int vtkCSpacePathAccuracy::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkStructuredGrid");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

bool vtkCSpacePathAccuracy::TransformToCSpace(
  vtkStructuredGrid* grid, curviflow::ImageAdvectionField& field)
{
  // One texel per node: texel space == xi space.
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputData(grid);
  cspace->SetOutputPrecision(DOUBLE_PRECISION);
  cspace->Update();
  vtkImageData* image = vtkImageData::SafeDownCast(cspace->GetOutputDataObject(0));
  if (!image || image->GetNumberOfPoints() != grid->GetNumberOfPoints())
  {
    vtkErrorMacro("The C-Space transformation failed.");
    return false;
  }
  std::string error;
  if (!curviflow::AdvectionFieldFromImage(image, field, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  return true;
}

void vtkCSpacePathAccuracy::TraceReference(vtkStructuredGrid* grid, vtkDataArray* vectors,
  vtkPolyData* seeds, double length, vtkPolyData* lines)
{
  vtkNew<vtkStreamTracer> tracer;
  tracer->SetInputData(grid);
  tracer->SetSourceData(seeds);
  tracer->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vectors->GetName() ? vectors->GetName() : "");
  tracer->SetIntegratorTypeToRungeKutta45();
  tracer->SetIntegrationDirectionToForward();
  tracer->SetIntegrationStepUnit(vtkStreamTracer::CELL_LENGTH_UNIT);
  tracer->SetInitialIntegrationStep(TracerInitialStep);
  tracer->SetMinimumIntegrationStep(TracerMinimumStep);
  tracer->SetMaximumIntegrationStep(TracerMaximumStep);
  tracer->SetMaximumError(this->MaximumError);
  tracer->SetMaximumNumberOfSteps(TracerMaximumSteps);
  tracer->SetMaximumPropagation(length);
  tracer->SetTerminalSpeed(TracerTerminalSpeed);
  tracer->SetComputeVorticity(false);
  tracer->Update();
  lines->ShallowCopy(tracer->GetOutput());
}

int vtkCSpacePathAccuracy::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkStructuredGrid* input = vtkStructuredGrid::GetData(inputVector[0], 0);
  vtkStructuredGrid* output = vtkStructuredGrid::GetData(outputVector, 0);
  vtkPointSet* userSeeds = vtkPointSet::GetData(inputVector[1], 0);
  vtkDataArray* vectors = this->GetInputArrayToProcess(0, input);
  int dims[3];
  input->GetDimensions(dims);
  if (!vectors || vectors->GetNumberOfComponents() != 3)
  {
    vtkErrorMacro("No point vector array to trace.");
    return 0;
  }
  if (dims[0] < 3 || dims[1] < 3 || dims[2] < 3)
  {
    vtkErrorMacro("The accuracy study needs a 3D grid with at least 3 nodes per axis.");
    return 0;
  }

  // C-Space field of the grid with the traced vectors active.
  vtkNew<vtkStructuredGrid> copy;
  copy->ShallowCopy(input);
  copy->GetPointData()->SetVectors(vectors);
  curviflow::ImageAdvectionField field;
  if (!this->TransformToCSpace(copy, field))
  {
    return 0;
  }
  const curviflow::GridPoints gridPoints(input);
  const StructuredGrid& grid = gridPoints.View;

  // Seeds: C-Space positions and their P-Space points.
  const std::vector<glm::dvec3> seedXi = userSeeds
    ? LocateSeeds(grid, userSeeds)
    : curviflow::InteriorSeeds(
        dims, this->NumberOfSeeds, std::uint64_t(this->Seed) + SeedHashOffset);
  if (seedXi.empty())
  {
    vtkErrorMacro("No seed lies inside the grid.");
    return 0;
  }
  vtkNew<vtkPoints> seedPoints;
  const double medianSize = SeedPoints(grid, seedXi, seedPoints);

  // P-Space reference: RK45 streamlines over PathLength median cells.
  vtkNew<vtkPolyData> seeds;
  seeds->SetPoints(seedPoints);
  vtkNew<vtkPolyData> lines;
  this->TraceReference(copy, vectors, seeds, this->PathLength * medianSize, lines);
  this->UpdateProgress(0.5);

  // Compare along each streamline.
  vtkNew<vtkDoubleArray> deviation;
  deviation->SetName("CSpacePathDeviation");
  deviation->SetNumberOfTuples(input->GetNumberOfCells());
  deviation->FillValue(-1.0);
  const PathComparison comparison = ComparePaths(field.Field, grid, seedXi, lines, deviation);
  output->ShallowCopy(input);
  output->GetCellData()->AddArray(deviation);
  AddStatistics(output->GetFieldData(), comparison, dims);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCSpacePathAccuracy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSeeds: " << this->NumberOfSeeds << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "PathLength: " << this->PathLength << "\n";
  os << indent << "MaximumError: " << this->MaximumError << "\n";
}
