// SPDX-License-Identifier: BSD-3-Clause
// Second-order convergence of the C-Space velocity on curved grids: rigid rotation on
// cylinder O-grids (closed periodic seam, open sector with one-sided boundary differences,
// 2D), and potential flow around a circular cylinder. Observed order >= 1.8 over three
// refinements.
#include "CSpaceTestUtilities.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"

#include "vtkNew.h"

#include <vector>

namespace
{
/// Max |u - u_exact| / max |u_exact| at the nodes (texels == nodes), skipping singular nodes.
double NodeError(vtkCurvilinearFlowSource* src, vtkCToCSpaceResample* f, int* periodicOut)
{
  f->SetInputConnection(src->GetOutputPort());
  f->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  f->Update();
  vtkStructuredGrid* grid = src->GetOutput();
  vtkImageData* img = vtkImageData::SafeDownCast(f->GetOutputDataObject(0));
  vtkDataArray* exact = grid->GetPointData()->GetArray("ExactIndexVelocity");
  vtkDataArray* vel = img->GetPointData()->GetArray("CSpaceVelocity");
  vtkDataArray* scale = img->GetFieldData()->GetArray("TextureVelocityScale");
  vtkDataArray* flags = img->GetPointData()->GetArray("QualityFlags");
  if (img->GetNumberOfPoints() != grid->GetNumberOfPoints())
  {
    return -1.0;
  }
  for (int a = 0; a < 3; ++a)
  {
    periodicOut[a] = cftest::PeriodicAxis(img, a);
  }
  double err = 0.0, ref = 0.0;
  for (vtkIdType n = 0; n < img->GetNumberOfPoints(); ++n)
  {
    if (static_cast<int>(flags->GetTuple1(n)) & 2)
      continue;
    for (int a = 0; a < 3; ++a)
    {
      const double s = scale->GetTuple1(a);
      if (s == 0.0)
        continue;
      err = std::max(err, std::abs(vel->GetComponent(n, a) / s - exact->GetComponent(n, a)));
      ref = std::max(ref, std::abs(exact->GetComponent(n, a)));
    }
  }
  return err / ref;
}

int CheckOrder(const char* label, const std::vector<double>& e)
{
  for (std::size_t i = 0; i + 1 < e.size(); ++i)
  {
    const double order = std::log2(e[i] / e[i + 1]);
    std::cout << label << ": error " << e[i] << " -> " << e[i + 1] << ", observed order " << order
              << std::endl;
    CF_CHECK_MSG(order >= 1.8 && order <= 2.3, label << " order " << order);
  }
  return EXIT_SUCCESS;
}
}

int TestCSpaceConvergence(int, char*[])
{
  vtkNew<vtkCurvilinearFlowSource> src;
  vtkNew<vtkCToCSpaceResample> f;
  int periodic[3];

  // Closed O-grid (periodic theta seam), 3D and 2D.
  for (int nz : { 5, 1 })
  {
    std::vector<double> e;
    for (int nt : { 17, 33, 65, 129 })
    {
      src->SetCaseToCylinder();
      src->SetSectorAngle(360.0);
      src->SetDimensions(6, nt, nz);
      e.push_back(NodeError(src, f, periodic));
      CF_CHECK(periodic[0] == 0 && periodic[1] == 1 && periodic[2] == 0);
    }
    CF_CHECK(e.back() < 1e-3);
    if (CheckOrder(nz == 1 ? "cylinder 2D" : "cylinder", e) != EXIT_SUCCESS)
      return EXIT_FAILURE;
  }

  // Open 120-degree sector: one-sided second-order differences at both theta boundaries.
  {
    std::vector<double> e;
    for (int nt : { 9, 17, 33, 65 })
    {
      src->SetCaseToCylinder();
      src->SetSectorAngle(120.0);
      src->SetDimensions(5, nt, 3);
      e.push_back(NodeError(src, f, periodic));
      CF_CHECK(periodic[1] == 0);
    }
    if (CheckOrder("sector", e) != EXIT_SUCCESS)
      return EXIT_FAILURE;
  }

  // Potential flow around a cylinder, refining r and theta together.
  {
    std::vector<double> e;
    for (int n : { 8, 16, 32, 64 })
    {
      src->SetCaseToPotentialCylinder();
      src->SetSectorAngle(360.0);
      src->SetInnerRadius(0.5);
      src->SetOuterRadius(3.0);
      src->SetDimensions(n + 1, 4 * n + 1, 2);
      e.push_back(NodeError(src, f, periodic));
      CF_CHECK(periodic[1] == 1);
    }
    if (CheckOrder("potential cylinder", e) != EXIT_SUCCESS)
      return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
