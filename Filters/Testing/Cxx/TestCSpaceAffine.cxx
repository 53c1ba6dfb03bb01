// SPDX-License-Identifier: BSD-3-Clause
// Affine and sheared grids: the C-Space velocity is exact to round-off (<= 1e-12 relative),
// at the nodes and, for fields linear in index space, at every oversampled texel.
#include "CSpaceTestUtilities.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"

#include "vtkNew.h"

#include <algorithm>

namespace
{
/// Max relative error of the output velocity against the source's exact index velocity,
/// evaluated at the texel positions (the exact field is linear, so interpolate it).
double MaxRelativeError(vtkCurvilinearFlowSource* src, vtkCToCSpaceResample* f)
{
  src->Update();
  f->Update();
  vtkStructuredGrid* grid = src->GetOutput();
  vtkImageData* img = vtkImageData::SafeDownCast(f->GetOutputDataObject(0));
  int nd[3], td[3];
  grid->GetDimensions(nd);
  img->GetDimensions(td);
  vtkDataArray* exact = grid->GetPointData()->GetArray("ExactIndexVelocity");
  vtkDataArray* vel = img->GetPointData()->GetArray("CSpaceVelocity");
  vtkDataArray* scale = img->GetFieldData()->GetArray("TextureVelocityScale");
  double maxErr = 0.0, maxRef = 0.0;
  for (vtkIdType t = 0; t < img->GetNumberOfPoints(); ++t)
  {
    double xi[3];
    img->GetPoint(t, xi); // image coordinates are C-Space coordinates
    // Trilinear interpolation of the exact (linear) field at xi.
    int c[3];
    double w[3];
    for (int a = 0; a < 3; ++a)
    {
      c[a] = nd[a] > 1 ? std::min(int(std::floor(xi[a])), nd[a] - 2) : 0;
      w[a] = nd[a] > 1 ? xi[a] - c[a] : 0.0;
    }
    double ue[3] = { 0, 0, 0 };
    for (int corner = 0; corner < 8; ++corner)
    {
      const int o[3] = { corner & 1, (corner >> 1) & 1, (corner >> 2) & 1 };
      double wt = 1.0;
      bool skip = false;
      for (int a = 0; a < 3; ++a)
      {
        wt *= o[a] ? w[a] : 1.0 - w[a];
        skip = skip || (nd[a] == 1 && o[a]);
      }
      if (skip || wt == 0.0)
        continue;
      const vtkIdType p = (vtkIdType(c[2] + o[2]) * nd[1] + c[1] + o[1]) * nd[0] + c[0] + o[0];
      for (int a = 0; a < 3; ++a)
        ue[a] += wt * exact->GetComponent(p, a);
    }
    for (int a = 0; a < 3; ++a)
    {
      const double s = scale->GetTuple1(a);
      if (s == 0.0)
        continue;
      maxErr = std::max(maxErr, std::abs(vel->GetComponent(t, a) / s - ue[a]));
      maxRef = std::max(maxRef, std::abs(ue[a]));
    }
  }
  return maxErr / maxRef;
}
}

int TestCSpaceAffine(int, char*[])
{
  vtkNew<vtkCurvilinearFlowSource> src;
  vtkNew<vtkCToCSpaceResample> f;
  f->SetInputConnection(src->GetOutputPort());
  f->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  const int cases[2] = { vtkCurvilinearFlowSource::AFFINE, vtkCurvilinearFlowSource::SHEARED };
  for (int c : cases)
  {
    src->SetCase(c);
    for (int linear = 0; linear < 2; ++linear)
    {
      src->SetLinearFlow(linear != 0);
      for (double factor : { 1.0, 2.5 })
      {
        src->SetDimensions(9, 7, 5);
        f->SetSamplingFactor(factor);
        double err = MaxRelativeError(src, f);
        std::cout << src->GetCaseAsString() << (linear ? " linear" : " uniform") << " x" << factor
                  << ": max relative error " << err << std::endl;
        CF_CHECK_MSG(err <= 1e-12, src->GetCaseAsString() << " error " << err);
        vtkImageData* img = vtkImageData::SafeDownCast(f->GetOutputDataObject(0));
        CF_CHECK(cftest::FieldCount(img, "RegularisedNodes") == 0);
        CF_CHECK(cftest::FieldCount(img, "FoldedCells") == 0);
        CF_CHECK(cftest::FieldCount(img, "DegenerateCells") == 0);
        CF_CHECK(cftest::PeriodicAxis(img, 0) == 0 && cftest::PeriodicAxis(img, 1) == 0);
        CF_CHECK(img->GetPointData()->GetArray("ValidMask")->GetRange()[0] == 1.0);
      }
    }
  }
  // Explicit and power-of-two dimensions keep exactness (uniform flow).
  src->SetCase(vtkCurvilinearFlowSource::SHEARED);
  src->SetLinearFlow(true);
  f->SetOutputDimensions(13, 6, 17);
  f->SetPowerOfTwo(true);
  const double err = MaxRelativeError(src, f);
  int td[3];
  vtkImageData::SafeDownCast(f->GetOutputDataObject(0))->GetDimensions(td);
  CF_CHECK(td[0] == 16 && td[1] == 8 && td[2] == 32);
  CF_CHECK_MSG(err <= 1e-12, "power-of-two error " << err);
  return EXIT_SUCCESS;
}
