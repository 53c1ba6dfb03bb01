// SPDX-License-Identifier: BSD-3-Clause
// Accuracy of C-Space paths against P-Space RK45 streamlines (vtkCSpacePathAccuracy): exact on
// affine grids, small on the smooth cylinder, and on the real data a median within a quarter
// cell (the maxima reported).
// Without the real data (../shared/data) the synthetic checks run and the test reports
// skipped (SkipReturnCode).
#include "CSpaceTestUtilities.h"
#include "vtkCSpacePathAccuracy.h"
#include "vtkCurvilinearFlowSource.h"

#include "vtkCellData.h"
#include "vtkNew.h"
#include "vtkStructuredGrid.h"

namespace
{
/// ctest's SKIP_RETURN_CODE for this test (VTK_SKIP_RETURN_CODE of vtkTesting.h).
constexpr int SkipReturnCode = 125;

double Field(vtkDataObject* d, const char* name)
{
  return d->GetFieldData()->GetArray(name)->GetTuple1(0);
}

void Report(const char* name, vtkDataObject* out)
{
  std::cout << name << ": " << Field(out, "NumberOfPaths") << " paths, "
            << Field(out, "NumberOfSamples") << " samples; deviation of C-Space paths from "
            << "P-Space RK45 in cells: median " << Field(out, "MedianDeviation")
            << ", 90th percentile " << Field(out, "P90Deviation") << ", max "
            << Field(out, "MaximumDeviation");
  vtkDataArray* w = out->GetFieldData()->GetArray("MaximumDeviationCell");
  std::cout << " in cell (" << w->GetComponent(0, 0) << "," << w->GetComponent(0, 1) << ","
            << w->GetComponent(0, 2) << ")" << std::endl;
}

/// Affine grid, uniform flow: both integrations are exact.
int CheckAffine(vtkCurvilinearFlowSource* src, vtkCSpacePathAccuracy* acc)
{
  src->SetCaseToAffine();
  src->SetDimensions(12, 10, 9);
  acc->SetPathLength(5.0);
  acc->Update();
  Report("affine", acc->GetOutput());
  CF_CHECK(Field(acc->GetOutput(), "NumberOfSamples") > 50);
  // Exact but for rounding: float32 velocities (relative 6e-8) over paths of length 5 come to
  // about 1e-6 cells (9.3e-7 measured); 1e-5 leaves ten times that.
  CF_CHECK(Field(acc->GetOutput(), "MaximumDeviation") <= 1e-5);
  return EXIT_SUCCESS;
}

/// Cylinder rotation: the C-Space path carries the second-order Jacobian error only.
int CheckCylinder(vtkCurvilinearFlowSource* src, vtkCSpacePathAccuracy* acc)
{
  src->SetCaseToCylinder();
  src->SetDimensions(9, 65, 5);
  acc->SetPathLength(10.0);
  acc->Update();
  Report("cylinder", acc->GetOutput());
  CF_CHECK(Field(acc->GetOutput(), "NumberOfSamples") > 100);
  CF_CHECK(Field(acc->GetOutput(), "MedianDeviation") <= 0.05);
  vtkDataArray* map = acc->GetOutput()->GetCellData()->GetArray("CSpacePathDeviation");
  CF_CHECK(map && map->GetNumberOfTuples() == acc->GetOutput()->GetNumberOfCells());
  CF_CHECK(map->GetRange()[1] == Field(acc->GetOutput(), "MaximumDeviation"));
  return EXIT_SUCCESS;
}

/// Real data in @p dir: where and how much (the median bounded; the figures go to the README).
int CheckRealData(const std::string& dir)
{
  const char* sets[3][3] = { { "blunt fin", "/bluntfin/bluntfinxyz.bin",
                               "/bluntfin/bluntfinq.bin" },
    { "combustor", "/combustor/combxyz.bin", "/combustor/combq.bin" },
    { "LOX post", "/lox_post/postxyz.bin", "/lox_post/postq.bin" } };
  for (const auto& set : sets)
  {
    auto grid = cfdata::ReadPlot3D(dir + set[1], dir + set[2]);
    CF_CHECK(grid);
    vtkNew<vtkCSpacePathAccuracy> real;
    real->SetInputData(grid);
    real->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
    real->SetNumberOfSeeds(32);
    real->Update();
    Report(set[0], real->GetOutput());
    CF_CHECK(Field(real->GetOutput(), "NumberOfSamples") > 50);
    CF_CHECK(std::isfinite(Field(real->GetOutput(), "MaximumDeviation")));
    // The median path stays within a quarter cell of the P-Space streamline (measured: 0.059
    // blunt fin, 0.043 combustor, 0.085 LOX post); the maxima, near walls and in the LOX
    // post's recirculation, are only reported.
    CF_CHECK(Field(real->GetOutput(), "MedianDeviation") <= 0.25);
  }
  return EXIT_SUCCESS;
}
}

int TestCSpaceAccuracy(int, char*[])
{
  vtkNew<vtkCurvilinearFlowSource> src;
  vtkNew<vtkCSpacePathAccuracy> acc;
  acc->SetInputConnection(src->GetOutputPort());
  acc->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  acc->SetNumberOfSeeds(16);
  if (CheckAffine(src, acc) != EXIT_SUCCESS || CheckCylinder(src, acc) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  const std::string dir = cftest::DataDirectory();
  if (dir.empty())
  {
    std::cout << "shared/data not found: synthetic checks passed, real-data accuracy skipped"
              << std::endl;
    return SkipReturnCode;
  }
  return CheckRealData(dir);
}
