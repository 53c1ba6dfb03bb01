// SPDX-License-Identifier: BSD-3-Clause
// Small helpers shared by the CurviFlow::Filters tests.
#ifndef CSpaceTestUtilities_h
#define CSpaceTestUtilities_h

#include "CurviFlowData.h"
#include "CurviFlowTestMacros.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace cftest
{
/// Integer count stored by vtkCToCSpaceResample in the output's field data.
inline long long FieldCount(vtkDataObject* image, const char* name)
{
  vtkDataArray* a = image->GetFieldData()->GetArray(name);
  return (a && a->GetNumberOfTuples() > 0) ? std::llround(a->GetTuple1(0)) : -1;
}

inline int PeriodicAxis(vtkDataObject* image, int axis)
{
  vtkDataArray* a = image->GetFieldData()->GetArray("PeriodicAxes");
  return a ? static_cast<int>(a->GetTuple1(axis)) : -1;
}

/// True when every component of every array of the image's point data is finite.
inline bool AllFinite(vtkImageData* image)
{
  vtkPointData* pd = image->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = pd->GetArray(i);
    for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
    {
      for (int c = 0; c < a->GetNumberOfComponents(); ++c)
      {
        if (!std::isfinite(a->GetComponent(t, c)))
        {
          return false;
        }
      }
    }
  }
  return true;
}

/// Observes errors of an algorithm and of its executive, so expected errors stay quiet.
struct ErrorCatcher
{
  vtkNew<vtkTest::ErrorObserver> Algorithm;
  vtkNew<vtkTest::ErrorObserver> Executive;
  explicit ErrorCatcher(vtkAlgorithm* alg)
  {
    alg->AddObserver(vtkCommand::ErrorEvent, this->Algorithm);
    alg->AddObserver(vtkCommand::WarningEvent, this->Algorithm);
    alg->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Executive);
  }
  bool HasError() const { return this->Algorithm->GetError(); }
  std::string Message() const { return this->Algorithm->GetErrorMessage(); }
  void Clear()
  {
    this->Algorithm->Clear();
    this->Executive->Clear();
  }
};

/// Folder of the real CFD data sets, or "" when it is not there.
inline std::string DataDirectory()
{
  return cfdata::DataDirectory();
}
} // namespace cftest

#endif
