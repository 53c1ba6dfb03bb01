// SPDX-License-Identifier: BSD-3-Clause
// vtkCurvilinearWallFilter: no-slip walls found exactly, on a synthetic O-grid cylinder whose
// surface is at rest and on the real data sets of ../shared/data (the blunt fin's fin and
// plate, the combustor's end walls, the LOX post and its floor); forced and excluded faces, a
// field at rest, bad input. The real-data part reports skipped when the data is absent.
#include "CSpaceTestUtilities.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkCurvilinearWallFilter.h"

#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStructuredGrid.h"

#include <array>
#include <cmath>

namespace
{
using FaceCounts = std::array<long long, 6>;

FaceCounts CountsOf(vtkPolyData* walls, vtkIdType block = 0)
{
  FaceCounts c{};
  auto a = vtkIdTypeArray::SafeDownCast(walls->GetFieldData()->GetArray("WallQuadsPerFace"));
  for (int f = 0; a && f < 6 && block < a->GetNumberOfTuples(); ++f)
    c[f] = a->GetTypedComponent(block, f);
  return c;
}

/// The potential-flow cylinder with its surface (i = 0) at rest: the wall is that face alone.
int CheckCylinder()
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToPotentialCylinder();
  src->SetInnerRadius(0.5);
  src->SetOuterRadius(2.5);
  src->SetDimensions(9, 17, 5);
  src->Update();
  vtkNew<vtkStructuredGrid> grid;
  grid->DeepCopy(src->GetOutput());
  vtkDataArray* v = grid->GetPointData()->GetArray("Velocity");
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 17; ++j)
      v->SetTuple3((k * 17 + j) * 9, 0.0, 0.0, 0.0);
  vtkNew<vtkCurvilinearWallFilter> walls;
  walls->SetInputData(grid);
  walls->Update();
  vtkPolyData* out = walls->GetOutput();
  // The seam faces of the periodic j axis are no walls; i = 0 has 16 x 4 quads.
  CF_CHECK_MSG(
    (CountsOf(out) == FaceCounts{ 64, 0, 0, 0, 0, 0 }), "cells " << out->GetNumberOfCells());
  CF_CHECK(out->GetNumberOfCells() == 64 && out->GetNumberOfPoints() == 17 * 5);
  CF_CHECK(out->GetPointData()->GetArray("Velocity") && out->GetCellData()->GetArray("WallFace"));
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    double x[3];
    out->GetPoint(p, x);
    CF_CHECK(std::abs(std::hypot(x[0], x[1]) - 0.5) < 1e-12);
  }
  // Quad normals point out of the block: into the body, towards the axis.
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    double p0[3], p1[3], p3[3];
    vtkCell* cell = out->GetCell(c);
    out->GetPoint(cell->GetPointId(0), p0);
    out->GetPoint(cell->GetPointId(1), p1);
    out->GetPoint(cell->GetPointId(3), p3);
    const double a[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
    const double b[3] = { p3[0] - p0[0], p3[1] - p0[1], p3[2] - p0[2] };
    const double n[2] = { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2] };
    CF_CHECK(n[0] * p0[0] + n[1] * p0[1] < 0.0);
  }
  // Forced and excluded faces.
  walls->SetForcedFaces(vtkCurvilinearWallFilter::K_MIN);
  walls->SetDetectedFaces(vtkCurvilinearWallFilter::ALL_FACES & ~vtkCurvilinearWallFilter::I_MIN);
  walls->Update();
  CF_CHECK((CountsOf(walls->GetOutput()) == FaceCounts{ 0, 0, 0, 0, 8 * 16, 0 }));
  // Nothing at rest without the zeroed face: no walls, and no error.
  walls->SetForcedFaces(0);
  walls->SetDetectedFaces(vtkCurvilinearWallFilter::ALL_FACES);
  walls->SetInputConnection(src->GetOutputPort());
  walls->Update();
  CF_CHECK(walls->GetOutput()->GetNumberOfCells() == 0);
  return EXIT_SUCCESS;
}

/// A field at rest everywhere tells no wall; a scalar array is not a vector array.
int CheckBadInput()
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToSheared();
  src->SetDimensions(5, 4, 3);
  src->Update();
  vtkNew<vtkStructuredGrid> grid;
  grid->DeepCopy(src->GetOutput());
  grid->GetPointData()->GetArray("Velocity")->Fill(0.0);
  vtkNew<vtkCurvilinearWallFilter> walls;
  walls->SetInputData(grid);
  walls->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  walls->Update();
  CF_CHECK(walls->GetOutput()->GetNumberOfCells() == 0);
  vtkNew<vtkDoubleArray> scalar;
  scalar->SetName("Scalar");
  scalar->SetNumberOfTuples(grid->GetNumberOfPoints());
  scalar->Fill(0.0);
  grid->GetPointData()->AddArray(scalar);
  walls->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Scalar");
  cftest::ErrorCatcher errors(walls);
  CF_CHECK(walls->GetExecutive()->Update() == 0 && errors.HasError());
  CF_CHECK(errors.Message().find("not a point vector array") != std::string::npos);
  return EXIT_SUCCESS;
}

int CheckRealData(const std::string& dir)
{
  struct Case
  {
    const char* Xyz;
    const char* Q;
    FaceCounts Expected;
  };
  // Blunt fin: fin j = 0 and plate k = 0 (39 x 31 quads each, all nodes at rest). Combustor:
  // the k = 0 and k = 24 end walls (56 x 32 quads) less their inlet slots, and the solid ring
  // of the i = 0 face around its inlet (the quads whose 4 nodes are at rest, counted from a
  // map of the file's zero-speed nodes). LOX post: the post i = 0 and the floor k = 0
  // (75 x 37 each; j is the periodic seam) and 6 quads of the top k = 37 at rest.
  const Case cases[] = {
    { "bluntfin/bluntfinxyz.bin", "bluntfin/bluntfinq.bin", { 0, 0, 1209, 0, 1209, 0 } },
    { "combustor/combxyz.bin", "combustor/combq.bin", { 281, 0, 0, 0, 1136, 1052 } },
    { "lox_post/postxyz.bin", "lox_post/postq.bin", { 2775, 0, 0, 0, 2775, 6 } },
  };
  for (const Case& c : cases)
  {
    vtkSmartPointer<vtkStructuredGrid> grid =
      cfdata::ReadPlot3D(dir + "/" + c.Xyz, dir + "/" + c.Q);
    CF_CHECK(grid);
    vtkNew<vtkCurvilinearWallFilter> walls;
    walls->SetInputData(grid);
    walls->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
    walls->Update();
    FaceCounts got = CountsOf(walls->GetOutput());
    for (int f = 0; f < 6; ++f)
    {
      CF_CHECK_MSG(got[f] == c.Expected[f], c.Xyz << " face " << f << ": " << got[f] << " quads");
    }
  }
  return EXIT_SUCCESS;
}
}

int TestWallFilter(int, char*[])
{
  if (CheckCylinder() != EXIT_SUCCESS || CheckBadInput() != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  const std::string dir = cftest::DataDirectory();
  if (dir.empty())
  {
    std::cout << "shared/data not found: skipping the real-data checks." << std::endl;
    return 125;
  }
  return CheckRealData(dir);
}
