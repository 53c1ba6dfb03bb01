// SPDX-License-Identifier: BSD-3-Clause
// Synthetic flows resampled to C-Space, shared by the advection tests (CPU and GPU), and the
// values of an advected texture.
#ifndef CurviFlowTestFlows_h
#define CurviFlowTestFlows_h

#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <vector>

namespace cftest
{
/// A synthetic case and its C-Space resample.
struct ResampledFlow
{
  vtkNew<vtkCurvilinearFlowSource> Source;
  vtkNew<vtkCToCSpaceResample> Resample;
  ResampledFlow() { this->Resample->SetInputConnection(this->Source->GetOutputPort()); }
  vtkAlgorithmOutput* Output() { return this->Resample->GetOutputPort(); }
};

/// The synthetic cylinder in solid-body rotation (angular velocity 1) on a 9 x 33 x 3 O-grid,
/// resampled with @p factor: in C-Space a uniform shift along the periodic j axis.
inline void SetRotatingCylinder(ResampledFlow& flow, double factor = 1.0)
{
  flow.Source->SetCaseToCylinder();
  flow.Source->SetDimensions(9, 33, 3);
  flow.Source->SetAngularVelocity(1.0);
  flow.Resample->SetSamplingFactor(factor);
}

/// The boundary-layer channel: through-flow with inflow faces.
inline void SetChannel(ResampledFlow& flow)
{
  flow.Source->SetCaseToBoundaryLayer();
}

/// Component 0 of @p image's active scalars.
inline std::vector<double> ScalarValues(vtkImageData* image)
{
  vtkDataArray* a = image->GetPointData()->GetScalars();
  std::vector<double> v(a->GetNumberOfTuples());
  for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
  {
    v[t] = a->GetComponent(t, 0);
  }
  return v;
}
}

#endif
