// SPDX-License-Identifier: BSD-3-Clause
// Extremes of grid quality: a singular axis (the paper's cylinder includes r = 0), folded
// cells, a zero-thickness wake (coincident faces), a fully collapsed grid, and a boundary-layer
// grid with wall-cell aspect ratios of 1e3 and 1e5. The output is finite and the flags and
// counts are exactly the expected ones.
#include "CSpaceTestUtilities.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"

#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkStructuredGrid.h"

namespace
{
vtkIdType CountFlag(vtkImageData* img, int bit)
{
  vtkDataArray* flags = img->GetPointData()->GetArray("QualityFlags");
  vtkIdType n = 0;
  for (vtkIdType t = 0; t < flags->GetNumberOfTuples(); ++t)
  {
    n += (static_cast<int>(flags->GetTuple1(t)) & bit) ? 1 : 0;
  }
  return n;
}

/// 1. Singular axis: the paper's 16x16x16 cylinder including r = 0.
int CheckSingularAxis(vtkCurvilinearFlowSource* src, vtkCToCSpaceResample* f)
{
  src->SetCaseToPaperCylinder();
  src->SetDimensions(16, 16, 16);
  f->SetSamplingFactor(2.0);
  f->Update();
  vtkImageData* img = vtkImageData::SafeDownCast(f->GetOutputDataObject(0));
  CF_CHECK(cftest::AllFinite(img));
  CF_CHECK_MSG(cftest::FieldCount(img, "RegularisedNodes") == 16 * 16,
    cftest::FieldCount(img, "RegularisedNodes"));
  CF_CHECK_MSG(cftest::FieldCount(img, "DegenerateCells") == 15 * 15,
    cftest::FieldCount(img, "DegenerateCells"));
  CF_CHECK(cftest::FieldCount(img, "FoldedCells") == 0);
  CF_CHECK(cftest::PeriodicAxis(img, 1) == 1 && cftest::PeriodicAxis(img, 0) == 0);
  // Texels interpolating an axis node: i-texels 0 and 1 of 31 (xi = 0, 0.5), all j, k.
  CF_CHECK_MSG(CountFlag(img, 2) == 2 * 31 * 31, CountFlag(img, 2));
  CF_CHECK(CountFlag(img, 8) == 2 * 31 * 31);
  // Away from the axis the rotation is the discrete exact answer: the central difference of
  // the circle has length r sin(h), so u_theta = omega / sin(h) per index (h = 2 pi / 15).
  vtkDataArray* vel = img->GetPointData()->GetArray("CSpaceVelocity");
  const double s = img->GetFieldData()->GetArray("TextureVelocityScale")->GetTuple1(1);
  const double exact = 1.0 / std::sin(2.0 * 3.14159265358979323846 / 15.0);
  const vtkIdType t = (vtkIdType(10) * 31 + 7) * 31 + 20; // i = 20: r = 2/3 of the radius
  CF_CHECK(std::abs(vel->GetComponent(t, 1) / s - exact) / exact < 1e-6);
  CF_CHECK(std::abs(vel->GetComponent(t, 0)) < 1e-6 && std::abs(vel->GetComponent(t, 2)) < 1e-6);
  f->SetSamplingFactor(1.0);
  return EXIT_SUCCESS;
}

/// 2. Folded cells: one node pushed 1.5 cells through its +i neighbour folds 4 cells.
int CheckFoldedCells(vtkCurvilinearFlowSource* src, vtkCToCSpaceResample* f)
{
  src->SetCaseToFolded();
  src->SetDimensions(9, 9, 9);
  f->Update();
  vtkImageData* img = vtkImageData::SafeDownCast(f->GetOutputDataObject(0));
  CF_CHECK(cftest::AllFinite(img));
  CF_CHECK_MSG(cftest::FieldCount(img, "FoldedCells") == 4, cftest::FieldCount(img, "FoldedCells"));
  CF_CHECK(cftest::FieldCount(img, "DegenerateCells") == 0);
  CF_CHECK(cftest::FieldCount(img, "GridOrientation") == 1);
  // Texels == nodes: a folded cell's 8 corners carry the flag (4 cells sharing 18 nodes).
  CF_CHECK_MSG(CountFlag(img, 4) > 0, CountFlag(img, 4));
  return EXIT_SUCCESS;
}

/// 3. Zero-thickness wake: planes k = 0 and k = 1 coincide for i < 4 (coincident faces).
int CheckZeroThicknessWake(vtkCurvilinearFlowSource* src)
{
  src->SetCaseToAffine();
  src->SetDimensions(9, 5, 6);
  src->Update();
  vtkNew<vtkStructuredGrid> wake;
  wake->DeepCopy(src->GetOutput());
  for (int j = 0; j < 5; ++j)
  {
    for (int i = 0; i < 4; ++i)
    {
      double x[3];
      wake->GetPoints()->GetPoint((vtkIdType(0) * 5 + j) * 9 + i, x);
      wake->GetPoints()->SetPoint((vtkIdType(1) * 5 + j) * 9 + i, x);
    }
  }
  vtkNew<vtkCToCSpaceResample> fw;
  fw->SetInputData(wake);
  fw->Update();
  vtkImageData* img = vtkImageData::SafeDownCast(fw->GetOutputDataObject(0));
  CF_CHECK(cftest::AllFinite(img));
  CF_CHECK_MSG(cftest::FieldCount(img, "DegenerateCells") == 4 * 4,
    cftest::FieldCount(img, "DegenerateCells"));
  CF_CHECK(cftest::FieldCount(img, "FoldedCells") == 0);
  return EXIT_SUCCESS;
}

/// 4. The grid of @p src collapsed to one point: every node is singular, the output is zero
/// and finite.
int CheckCollapsedGrid(vtkCurvilinearFlowSource* src)
{
  vtkNew<vtkStructuredGrid> point;
  point->DeepCopy(src->GetOutput());
  for (vtkIdType n = 0; n < point->GetNumberOfPoints(); ++n)
  {
    point->GetPoints()->SetPoint(n, 1.0, 2.0, 3.0);
  }
  vtkNew<vtkCToCSpaceResample> fw;
  fw->SetInputData(point);
  cftest::ErrorCatcher catcher(fw);
  fw->Update();
  vtkImageData* img = vtkImageData::SafeDownCast(fw->GetOutputDataObject(0));
  CF_CHECK(cftest::AllFinite(img));
  // Said, not silent: no cell of it can be drawn.
  const std::string warning = catcher.Algorithm->GetWarningMessage();
  CF_CHECK_MSG(warning.find("Every one of the") != std::string::npos &&
      warning.find("cells is degenerate") != std::string::npos,
    warning);
  CF_CHECK(cftest::FieldCount(img, "DegenerateCells") == point->GetNumberOfCells());
  CF_CHECK(cftest::FieldCount(img, "RegularisedNodes") == point->GetNumberOfPoints());
  CF_CHECK(img->GetPointData()->GetArray("CSpaceVelocity")->GetRange(-1)[1] == 0.0);
  return EXIT_SUCCESS;
}

/// The largest relative error of the C-Space velocity against the exact one (axes i, j).
double MaximumRelativeError(vtkImageData* img, vtkStructuredGrid* grid)
{
  vtkDataArray* vel = img->GetPointData()->GetArray("CSpaceVelocity");
  vtkDataArray* exact = grid->GetPointData()->GetArray("ExactIndexVelocity");
  vtkDataArray* scale = img->GetFieldData()->GetArray("TextureVelocityScale");
  double worst = 0.0;
  for (vtkIdType n = 0; n < grid->GetNumberOfPoints(); ++n)
  {
    for (int a = 0; a < 2; ++a)
    {
      const double e = exact->GetComponent(n, a);
      if (std::abs(e) > 1e-12)
      {
        worst = std::max(
          worst, std::abs(vel->GetComponent(n, a) / scale->GetTuple1(a) - e) / std::abs(e));
      }
    }
  }
  return worst;
}

/// 5. Boundary-layer grids, wall-cell aspect ratio 1e3 and 1e5: regular, no flags, and the
/// error is the truncation error of the geometric stretching.
int CheckBoundaryLayer(vtkCurvilinearFlowSource* src, vtkCToCSpaceResample* f)
{
  for (double ar : { 1e3, 1e5 })
  {
    src->SetCaseToBoundaryLayer();
    src->SetAspectRatio(ar);
    src->SetDimensions(17, 41, 3);
    f->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    f->Update();
    vtkImageData* img = vtkImageData::SafeDownCast(f->GetOutputDataObject(0));
    vtkStructuredGrid* grid = src->GetOutput();
    double p0[3], p1[3], p2[3], pi[3];
    grid->GetPoint(0, p0);
    grid->GetPoint(17, p1);
    grid->GetPoint(34, p2);
    grid->GetPoint(1, pi);
    const double h0 = p1[1] - p0[1], q = (p2[1] - p1[1]) / h0;
    CF_CHECK_MSG((pi[0] - p0[0]) / h0 >= 0.999 * ar, "aspect " << (pi[0] - p0[0]) / h0);
    CF_CHECK(cftest::AllFinite(img));
    CF_CHECK(cftest::FieldCount(img, "RegularisedNodes") == 0);
    CF_CHECK(cftest::FieldCount(img, "DegenerateCells") == 0);
    CF_CHECK(cftest::FieldCount(img, "FoldedCells") == 0);
    const double central = (q - 1.0 / q) / (2.0 * std::log(q)) - 1.0;
    const double worst = MaximumRelativeError(img, grid);
    std::cout << "boundary layer AR " << ar << ": q " << q << ", max relative error " << worst
              << " (central-difference truncation " << central << ")" << std::endl;
    CF_CHECK_MSG(worst <= 1.5 * central, "error " << worst << " bound " << 1.5 * central);
  }
  return EXIT_SUCCESS;
}
}

int TestCSpaceDegenerate(int, char*[])
{
  vtkNew<vtkCurvilinearFlowSource> src;
  vtkNew<vtkCToCSpaceResample> f;
  f->SetInputConnection(src->GetOutputPort());
  if (CheckSingularAxis(src, f) != EXIT_SUCCESS || CheckFoldedCells(src, f) != EXIT_SUCCESS ||
    CheckZeroThicknessWake(src) != EXIT_SUCCESS || CheckCollapsedGrid(src) != EXIT_SUCCESS ||
    CheckBoundaryLayer(src, f) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
