// SPDX-License-Identifier: BSD-3-Clause
// Every kind of bad input gives a vtkErrorMacro and a failed request: never a crash, a hang,
// NaN output or silently wrong data.
#include "CSpaceTestUtilities.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStructuredGrid.h"

#include <cmath>
#include <limits>

namespace
{
/// Runs the filter on @p input; true when it reported an error containing @p expected.
/// True when @p configure's setter call on a new filter is refused with @p expected.
bool Refuses(void (*configure)(vtkCToCSpaceResample*), const std::string& expected)
{
  vtkNew<vtkCToCSpaceResample> f;
  cftest::ErrorCatcher errors(f);
  configure(f);
  const bool matched = errors.HasError() && errors.Message().find(expected) != std::string::npos;
  if (!matched)
    std::cerr << "expected '" << expected << "', got '" << errors.Message() << "'" << std::endl;
  return matched;
}

bool FailsWith(vtkDataObject* input, const std::string& expected,
  void (*configure)(vtkCToCSpaceResample*) = nullptr)
{
  vtkNew<vtkCToCSpaceResample> f;
  if (configure)
  {
    configure(f);
  }
  cftest::ErrorCatcher errors(f);
  f->SetInputDataObject(input);
  const int ok = f->GetExecutive()->Update();
  const bool matched = errors.HasError() && errors.Message().find(expected) != std::string::npos;
  if (ok || !matched)
  {
    std::cerr << "expected failure with '" << expected << "', got update=" << ok << " message='"
              << errors.Message() << "'" << std::endl;
  }
  return !ok && matched;
}

vtkSmartPointer<vtkStructuredGrid> Grid()
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToAffine();
  src->SetDimensions(5, 4, 3);
  src->Update();
  auto g = vtkSmartPointer<vtkStructuredGrid>::New();
  g->DeepCopy(src->GetOutput());
  return g;
}
}

/// Arrays shorter than the points and non-finite properties.
int CheckArraysAndProperties()
{
  vtkSmartPointer<vtkStructuredGrid> g;
  // A blanking array shorter than the points (it was read past its end).
  g = Grid();
  vtkNew<vtkIntArray> iblank;
  iblank->SetName("IBlank");
  iblank->SetNumberOfTuples(g->GetNumberOfPoints() - 3);
  iblank->FillValue(1);
  g->GetPointData()->AddArray(iblank);
  CF_CHECK(FailsWith(g, "The blanking array 'IBlank' has 57 values for 60 points"));
  g = Grid();
  // NaN and values out of range: the setters refuse them with an error naming the property
  // (the value stays; VTK's clamp macros let NaN through, which gave int(NaN) texels).
  CF_CHECK(Refuses([](vtkCToCSpaceResample* f) { f->SetSamplingFactor(std::nan("")); },
    "SamplingFactor nan is out of range"));
  CF_CHECK(Refuses([](vtkCToCSpaceResample* f) { f->SetMaximumOutputMemory(std::nan("")); },
    "MaximumOutputMemory nan is out of range"));
  CF_CHECK(Refuses([](vtkCToCSpaceResample* f) { f->SetPeriodicTolerance(std::nan("")); },
    "PeriodicTolerance nan is out of range"));
  CF_CHECK(
    Refuses([](vtkCToCSpaceResample* f) { f->SetAxisSamplingFactors(1.0, std::nan(""), 1.0); },
      "AxisSamplingFactors (1, nan, 1) is out of range"));
  CF_CHECK(Refuses([](vtkCToCSpaceResample* f) { f->SetAxisSamplingFactors(1.0, 0.0, 1.0); },
    "AxisSamplingFactors (1, 0, 1) is out of range"));
  return EXIT_SUCCESS;
}

int TestCSpaceBadInput(int, char*[])
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();

  // Not a structured grid.
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 4, 4);
  {
    vtkNew<vtkCToCSpaceResample> f;
    cftest::ErrorCatcher errors(f);
    f->SetInputData(image);
    CF_CHECK(!f->GetExecutive()->Update());
    CF_CHECK(errors.HasError() || errors.Executive->GetError());
  }
  // A multiblock with a non-structured block.
  vtkNew<vtkMultiBlockDataSet> mb;
  mb->SetBlock(0, Grid());
  mb->SetBlock(1, image);
  CF_CHECK(FailsWith(mb, "not a vtkStructuredGrid"));
  // An empty multiblock.
  vtkNew<vtkMultiBlockDataSet> emptyMB;
  CF_CHECK(FailsWith(emptyMB, "holds no grid"));

  // No vector array.
  auto g = Grid();
  g->GetPointData()->Initialize();
  CF_CHECK(FailsWith(g, "No point vector array"));
  // A named array that does not exist.
  g = Grid();
  CF_CHECK(FailsWith(g, "No point vector array",
    [](vtkCToCSpaceResample* f)
    { f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Missing"); }));
  // A scalar array where vectors are needed.
  g = Grid();
  vtkNew<vtkFloatArray> scalar;
  scalar->SetName("Pressure");
  scalar->SetNumberOfTuples(g->GetNumberOfPoints());
  scalar->FillValue(1.0f);
  g->GetPointData()->AddArray(scalar);
  CF_CHECK(FailsWith(g, "is not a point vector array",
    [](vtkCToCSpaceResample* f)
    { f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Pressure"); }));

  // Fewer than two nodes along every axis; an empty grid.
  vtkNew<vtkStructuredGrid> single;
  {
    vtkNew<vtkPoints> p;
    p->InsertNextPoint(0, 0, 0);
    single->SetDimensions(1, 1, 1);
    single->SetPoints(p);
    vtkNew<vtkDoubleArray> v;
    v->SetNumberOfComponents(3);
    v->InsertNextTuple3(1, 0, 0);
    single->GetPointData()->SetVectors(v);
  }
  CF_CHECK(FailsWith(single, "fewer than 2 nodes along every axis"));
  vtkNew<vtkStructuredGrid> empty;
  CF_CHECK(FailsWith(empty, "empty"));

  // Non-finite coordinates: always an error.
  g = Grid();
  g->GetPoints()->SetPoint(7, nan, 0, 0);
  CF_CHECK(FailsWith(g, "non-finite coordinate"));
  g = Grid();
  g->GetPoints()->SetPoint(3, 0, inf, 0);
  CF_CHECK(FailsWith(g, "non-finite coordinate"));

  // Non-finite vectors: an error by default ...
  g = Grid();
  g->GetPointData()->GetVectors()->SetTuple3(11, nan, 0, 0);
  g->GetPointData()->GetVectors()->SetTuple3(12, 0, -inf, 0);
  CF_CHECK(FailsWith(g, "non-finite velocity"));
  // ... or, with SanitizeNonFiniteVectors, counted holes with finite output and a warning.
  {
    vtkNew<vtkCToCSpaceResample> f;
    cftest::ErrorCatcher errors(f);
    f->SanitizeNonFiniteVectorsOn();
    f->SetInputData(g);
    CF_CHECK(f->GetExecutive()->Update() == 1);
    CF_CHECK(errors.Algorithm->GetWarning());
    vtkImageData* out = vtkImageData::SafeDownCast(f->GetOutputDataObject(0));
    CF_CHECK(cftest::FieldCount(out, "SanitisedNodes") == 2);
    CF_CHECK(cftest::AllFinite(out));
    CF_CHECK(out->GetPointData()->GetArray("ValidMask")->GetTuple1(11) == 0.0);
    CF_CHECK(out->GetPointData()->GetArray("ValidMask")->GetTuple1(0) == 1.0);
    CF_CHECK((int(out->GetPointData()->GetArray("QualityFlags")->GetTuple1(12)) & 16) != 0);
  }

  // An output that would not fit: a size guard with a clear message, before allocating.
  g = Grid();
  CF_CHECK(FailsWith(g, "more than MaximumOutputMemory",
    [](vtkCToCSpaceResample* f) { f->SetOutputDimensions(60000, 60000, 60000); }));
  CF_CHECK(FailsWith(g, "more than MaximumOutputMemory",
    [](vtkCToCSpaceResample* f)
    {
      f->SetSamplingFactor(1000.0);
      f->SetMaximumOutputMemory(1.0);
    }));
  return CheckArraysAndProperties();
}
