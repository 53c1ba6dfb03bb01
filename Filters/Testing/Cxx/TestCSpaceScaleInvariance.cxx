// SPDX-License-Identifier: BSD-3-Clause
// The grid and velocity scaled by 1e-30, 1e-6, 1e6 and 1e30 give the same C-Space field (relative
// difference <= 1e-9), flags and periodicity, for every synthetic case, singular ones included.
#include "CSpaceTestUtilities.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"

#include "vtkNew.h"

int TestCSpaceScaleInvariance(int, char*[])
{
  for (int c = vtkCurvilinearFlowSource::AFFINE; c <= vtkCurvilinearFlowSource::DELTA_WING_VORTEX;
       ++c)
  {
    vtkNew<vtkCurvilinearFlowSource> src;
    src->SetCase(c);
    src->SetDimensions(12, 17, 6);
    src->SetLinearFlow(true);
    vtkNew<vtkCToCSpaceResample> f;
    f->SetInputConnection(src->GetOutputPort());
    f->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    f->SetSamplingFactor(1.5);
    src->SetScale(1.0);
    f->Update();
    vtkNew<vtkImageData> ref;
    ref->DeepCopy(f->GetOutputDataObject(0));
    vtkDataArray* rv = ref->GetPointData()->GetArray("CSpaceVelocity");
    const double vmax = std::max(std::abs(rv->GetRange(-1)[1]), 1e-300);
    for (double scale : { 1e-30, 1e-6, 1e6, 1e30 })
    {
      src->SetScale(scale);
      f->Update();
      vtkImageData* img = vtkImageData::SafeDownCast(f->GetOutputDataObject(0));
      vtkDataArray* v = img->GetPointData()->GetArray("CSpaceVelocity");
      double worst = 0.0;
      for (vtkIdType t = 0; t < v->GetNumberOfTuples(); ++t)
      {
        for (int a = 0; a < 3; ++a)
        {
          worst = std::max(worst, std::abs(v->GetComponent(t, a) - rv->GetComponent(t, a)));
        }
      }
      worst /= vmax;
      std::cout << src->GetCaseAsString() << " scale " << scale << ": relative difference " << worst
                << std::endl;
      CF_CHECK_MSG(worst <= 1e-9, src->GetCaseAsString() << " scale " << scale << ": " << worst);
      for (const char* name : { "QualityFlags", "ValidMask" })
      {
        vtkDataArray* a = img->GetPointData()->GetArray(name);
        vtkDataArray* b = ref->GetPointData()->GetArray(name);
        for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
        {
          CF_CHECK_MSG(a->GetTuple1(t) == b->GetTuple1(t), name << " differs at " << t);
        }
      }
      for (const char* name : { "RegularisedNodes", "FoldedCells", "DegenerateCells" })
      {
        CF_CHECK(cftest::FieldCount(img, name) == cftest::FieldCount(ref, name));
      }
      for (int a = 0; a < 3; ++a)
      {
        CF_CHECK(cftest::PeriodicAxis(img, a) == cftest::PeriodicAxis(ref, a));
      }
    }
  }
  return EXIT_SUCCESS;
}
