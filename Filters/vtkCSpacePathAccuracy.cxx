// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCSpacePathAccuracy.h"

#include "CSpacePathKernel.h"
#include "CellLocationKernel.h"
#include "vtkCToCSpaceResample.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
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
#include "vtkStreamTracer.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkCSpacePathAccuracy);

vtkCSpacePathAccuracy::vtkCSpacePathAccuracy()
{
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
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

int vtkCSpacePathAccuracy::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using namespace curviflow;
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

  // C-Space field, one texel per node: texel space == xi space.
  vtkNew<vtkStructuredGrid> copy;
  copy->ShallowCopy(input);
  copy->GetPointData()->SetVectors(vectors);
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputData(copy);
  cspace->SetOutputPrecision(DOUBLE_PRECISION);
  cspace->Update();
  vtkImageData* image = vtkImageData::SafeDownCast(cspace->GetOutputDataObject(0));
  if (!image || image->GetNumberOfPoints() != input->GetNumberOfPoints())
  {
    vtkErrorMacro("The C-Space transformation failed.");
    return 0;
  }
  const vtkIdType n = image->GetNumberOfPoints();
  std::vector<float> vel(3 * n);
  std::vector<std::uint8_t> valid(n);
  vtkDataArray* u = image->GetPointData()->GetArray("CSpaceVelocity");
  vtkDataArray* mask = image->GetPointData()->GetArray("ValidMask");
  for (vtkIdType t = 0; t < n; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      vel[3 * t + c] = static_cast<float>(u->GetComponent(t, c));
    }
    valid[t] = mask->GetTuple1(t) != 0.0;
  }
  AdvectionField field;
  std::copy(dims, dims + 3, field.Dims);
  field.Velocity = vel.data();
  field.Valid = valid.data();
  vtkDataArray* per = image->GetFieldData()->GetArray("PeriodicAxes");
  for (int a = 0; a < 3; ++a)
  {
    field.Periodic[a] = per && per->GetTuple1(a) != 0.0;
  }
  std::vector<double> pts(3 * n);
  for (vtkIdType t = 0; t < n; ++t)
  {
    input->GetPoint(t, &pts[3 * t]);
  }
  StructuredGrid grid;
  std::copy(dims, dims + 3, grid.Dims);
  grid.Points = pts.data();

  // Seeds: C-Space positions and their P-Space points.
  std::vector<glm::dvec3> seedXi;
  if (userSeeds)
  {
    StructuredCellLocator locator;
    locator.Build(grid);
    for (vtkIdType s = 0; s < userSeeds->GetNumberOfPoints(); ++s)
    {
      double x[3];
      userSeeds->GetPoint(s, x);
      glm::dvec3 xi;
      if (locator.Locate(glm::dvec3(x[0], x[1], x[2]), xi))
      {
        seedXi.push_back(xi);
      }
    }
  }
  else
  {
    for (int s = 0; s < this->NumberOfSeeds; ++s)
    {
      glm::dvec3 xi;
      for (int a = 0; a < 3; ++a)
      {
        xi[a] = 1.0 + HashUniform(3 * s + a, std::uint64_t(this->Seed) + 99) * (dims[a] - 3);
      }
      seedXi.push_back(xi);
    }
  }
  vtkNew<vtkPoints> seedPoints;
  std::vector<double> seedSize;
  for (const glm::dvec3& xi : seedXi)
  {
    const glm::dvec3 x = CSpaceToPSpace(grid, xi);
    seedPoints->InsertNextPoint(x.x, x.y, x.z);
    double size;
    CellOfPosition(grid, xi, &size);
    seedSize.push_back(size);
  }
  if (seedXi.empty())
  {
    vtkErrorMacro("No seed lies inside the grid.");
    return 0;
  }
  std::vector<double> sorted = seedSize;
  std::sort(sorted.begin(), sorted.end());
  const double medianSize = sorted[sorted.size() / 2];

  // P-Space reference: RK45 streamlines.
  vtkNew<vtkPolyData> seeds;
  seeds->SetPoints(seedPoints);
  vtkNew<vtkStreamTracer> tracer;
  tracer->SetInputData(copy);
  tracer->SetSourceData(seeds);
  tracer->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vectors->GetName() ? vectors->GetName() : "");
  tracer->SetIntegratorTypeToRungeKutta45();
  tracer->SetIntegrationDirectionToForward();
  tracer->SetIntegrationStepUnit(vtkStreamTracer::CELL_LENGTH_UNIT);
  tracer->SetInitialIntegrationStep(0.1);
  tracer->SetMinimumIntegrationStep(1e-3);
  tracer->SetMaximumIntegrationStep(0.25);
  tracer->SetMaximumError(this->MaximumError);
  tracer->SetMaximumNumberOfSteps(100000);
  tracer->SetMaximumPropagation(this->PathLength * medianSize);
  tracer->SetTerminalSpeed(1e-12);
  tracer->SetComputeVorticity(false);
  tracer->Update();
  this->UpdateProgress(0.5);
  vtkPolyData* lines = tracer->GetOutput();
  vtkDataArray* times = lines->GetPointData()->GetArray("IntegrationTime");
  vtkDataArray* seedIds = lines->GetCellData()->GetArray("SeedIds");

  // Compare along each streamline.
  const vtkIdType ncells = input->GetNumberOfCells();
  vtkNew<vtkDoubleArray> deviation;
  deviation->SetName("CSpacePathDeviation");
  deviation->SetNumberOfTuples(ncells);
  deviation->FillValue(-1.0);
  std::vector<double> samples;
  vtkIdType paths = 0, worstCell = -1;
  double worst = -1.0;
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
      ++paths;
      glm::dvec3 xi = seedXi[s];
      double t = 0.0;
      for (vtkIdType q = 1; q < npts; ++q)
      {
        const double tq = times->GetTuple1(ids[q]);
        const glm::dvec3 uNow = SampleVelocity(field, xi);
        const double speed = std::max(glm::length(uNow), 1e-300);
        if (!AdvanceCSpacePath(field, xi, tq - t, 0.02 / speed))
        {
          break;
        }
        t = tq;
        double size;
        const vtkIdType cell = CellOfPosition(grid, xi, &size);
        double xs[3];
        lines->GetPoint(ids[q], xs);
        const glm::dvec3 xc = CSpaceToPSpace(grid, xi);
        const double d = glm::length(xc - glm::dvec3(xs[0], xs[1], xs[2])) / std::max(size, 1e-300);
        samples.push_back(d);
        if (d > worst)
        {
          worst = d;
          worstCell = cell;
        }
        deviation->SetValue(cell, std::max(deviation->GetValue(cell), d));
      }
    }
  }
  output->ShallowCopy(input);
  output->GetCellData()->AddArray(deviation);
  std::sort(samples.begin(), samples.end());
  auto add = [&](const char* name, double v)
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(v);
    output->GetFieldData()->AddArray(a);
  };
  const std::size_t m = samples.size();
  add("MedianDeviation", m ? samples[m / 2] : 0.0);
  add("P90Deviation", m ? samples[std::min(m - 1, m * 9 / 10)] : 0.0);
  add("MaximumDeviation", m ? samples.back() : 0.0);
  add("NumberOfSamples", double(m));
  add("NumberOfPaths", double(paths));
  vtkNew<vtkIntArray> where;
  where->SetName("MaximumDeviationCell");
  where->SetNumberOfComponents(3);
  const int cd0 = dims[0] - 1, cd1 = dims[1] - 1;
  where->InsertNextTuple3(worstCell < 0 ? -1 : worstCell % cd0,
    worstCell < 0 ? -1 : (worstCell / cd0) % cd1,
    worstCell < 0 ? -1 : worstCell / (vtkIdType(cd0) * cd1));
  output->GetFieldData()->AddArray(where);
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
