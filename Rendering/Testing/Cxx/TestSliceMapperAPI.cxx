// SPDX-License-Identifier: BSD-3-Clause
// vtkCurvilinearSliceMapper through the standard VTK calls (SetInputConnection(port, ...),
// SetInputDataObject(port, data), SetInputDataObject(data), SetInputData, SetTextureData): all
// give the same picture. And the periodic axes come from the texture's field data: the same
// O-grid and texture, recorded periodic or (a user's override) not, give different boundary
// subdivision pictures, and only the periodic one matches the per-cell picture. A GPU
// advection's texture reaches the mapper on the GPU when both share a context.
#include "CurviFlowSliceScene.h"
#include "CurviFlowTestMacros.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkOpenGLTextureAdvection.h"
#include "vtkTextureAdvection.h"

#include "vtkColorTransferFunction.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstring>
#include <vector>

namespace
{
constexpr double Pi = 3.14159265358979323846;

/// The shared scene with a brighter map and opacity, and a finer slicing.
struct Scene : cftest::SliceScene
{
  Scene()
    : cftest::SliceScene(96)
  {
    this->Color->AddRGBPoint(1.0, 1, 1, 0);
    this->Opacity->AddPoint(0.0, 0.2);
    this->Opacity->AddPoint(1.0, 0.8);
    this->Property->SetScalarOpacityUnitDistance(0.1);
    this->Mapper->SetSampleDistance(0.02);
  }
};

/// A texture over the grid's nodes that varies once around the periodic axis j, with its
/// periodic axes recorded as @p periodicJ says.
vtkSmartPointer<vtkImageData> AroundTexture(vtkStructuredGrid* grid, bool periodicJ)
{
  int d[3];
  grid->GetDimensions(d);
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(d);
  vtkNew<vtkFloatArray> s;
  s->SetName("Texture");
  s->SetNumberOfTuples(img->GetNumberOfPoints());
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
        s->SetValue((vtkIdType(k) * d[1] + j) * d[0] + i,
          float(0.5 + 0.5 * std::sin(2.0 * Pi * j / (d[1] - 1))));
  img->GetPointData()->SetScalars(s);
  vtkNew<vtkIntArray> axes;
  axes->SetName("PeriodicAxes");
  axes->SetNumberOfTuples(3);
  axes->SetValue(0, 0);
  axes->SetValue(1, periodicJ ? 1 : 0);
  axes->SetValue(2, 0);
  img->GetFieldData()->AddArray(axes);
  return img;
}

int TestStandardCalls(vtkCurvilinearFlowSource* src)
{
  vtkNew<vtkCToCSpaceResample> resample;
  resample->SetInputConnection(src->GetOutputPort());
  vtkNew<vtkTextureAdvection> cspace; // the advected noise texture (CPU), as a texture source
  cspace->SetInputConnection(resample->GetOutputPort());
  cspace->SetNumberOfSteps(2);
  cspace->Update();
  auto* grid = vtkStructuredGrid::SafeDownCast(src->GetOutputDataObject(0));
  vtkImageData* texture = vtkImageData::SafeDownCast(cspace->GetOutputDataObject(0));
  CF_CHECK(grid && texture);

  Scene s;
  s.Mapper->SetInputConnection(0, src->GetOutputPort());
  s.Mapper->SetInputConnection(1, cspace->GetOutputPort());
  const auto reference = s.Render();
  CF_CHECK(s.Mapper->GetLastTriangleCount() > 0);
  CF_CHECK(cftest::Covered(reference) > 1000);
  double mean;
  int max;

  vtkNew<vtkCurvilinearSliceMapper> byPort; // SetInputDataObject(port, data)
  byPort->SetInputDataObject(0, grid);
  byPort->SetInputDataObject(1, texture);
  byPort->SetSampleDistance(0.02);
  s.Volume->SetMapper(byPort);
  cftest::Difference(reference, s.Render(), mean, max);
  CF_CHECK_MSG(max == 0, "SetInputDataObject(port, data): max difference " << max);

  vtkNew<vtkCurvilinearSliceMapper> byData; // SetInputDataObject(data), SetTextureData
  byData->SetInputDataObject(grid);
  byData->SetTextureData(texture);
  byData->SetSampleDistance(0.02);
  s.Volume->SetMapper(byData);
  cftest::Difference(reference, s.Render(), mean, max);
  CF_CHECK_MSG(max == 0, "SetInputDataObject(data): max difference " << max);

  vtkNew<vtkCurvilinearSliceMapper> byDataSet; // vtkVolumeMapper::SetInputData(vtkDataSet*)
  byDataSet->SetInputData(static_cast<vtkDataSet*>(grid));
  byDataSet->SetInputConnection(1, cspace->GetOutputPort());
  byDataSet->SetSampleDistance(0.02);
  s.Volume->SetMapper(byDataSet);
  cftest::Difference(reference, s.Render(), mean, max);
  CF_CHECK_MSG(max == 0, "SetInputData(vtkDataSet*): max difference " << max);
  return EXIT_SUCCESS;
}

int TestPeriodicAxesFromTexture(vtkCurvilinearFlowSource* src)
{
  src->Update();
  auto* grid = vtkStructuredGrid::SafeDownCast(src->GetOutputDataObject(0));
  Scene s;
  s.Mapper->SetInputDataObject(0, grid);
  s.Mapper->SetInputDataObject(1, AroundTexture(grid, true));
  const auto perCell = s.Render();
  s.Mapper->SetModeToBoundarySubdivision();
  s.Mapper->SetSubdivisionDepth(3);
  const auto periodic = s.Render();
  s.Mapper->SetInputDataObject(1, AroundTexture(grid, false)); // the user's override
  const auto notPeriodic = s.Render();
  double meanP, meanN, meanPN;
  int maxP, maxN, maxPN;
  cftest::Difference(perCell, periodic, meanP, maxP);
  cftest::Difference(perCell, notPeriodic, meanN, maxN);
  cftest::Difference(periodic, notPeriodic, meanPN, maxPN);
  std::cout << "boundary vs per cell: periodic mean " << meanP << " max " << maxP
            << "; recorded not periodic mean " << meanN << " max " << maxN << "\n";
  // Recorded periodic: the seam's fill triangles wrap, the picture follows the per-cell one.
  // Recorded not periodic: they interpolate across the whole j range, a visible smear.
  CF_CHECK(meanP < 0.1 && maxP <= 2);
  CF_CHECK(maxN > 32 && maxPN > 32);
  CF_CHECK(meanN > 2.0 * meanP);
  return EXIT_SUCCESS;
}
/// A GPU advection in the mapper's context hands its texture over on the GPU (no upload): the
/// picture equals that of the same values uploaded from a copy of the output.
int TestTextureOnGPU(vtkCurvilinearFlowSource* src)
{
  Scene s;
  vtkNew<vtkCToCSpaceResample> resample;
  resample->SetInputConnection(src->GetOutputPort());
  vtkNew<vtkOpenGLTextureAdvection> adv;
  adv->SetInputConnection(resample->GetOutputPort());
  adv->SetNumberOfSteps(4);
  adv->SetRenderWindow(s.Window);
  s.Mapper->SetInputConnection(0, src->GetOutputPort());
  s.Mapper->SetInputConnection(1, adv->GetOutputPort());
  const auto onGPU = s.Render();
  const bool gpu = std::strcmp(adv->GetLastBackend(), "GPU") == 0;
  std::cout << "advection backend " << adv->GetLastBackend() << ", texture from the GPU "
            << s.Mapper->GetLastTextureFromGPU() << "\n";
  CF_CHECK(s.Mapper->GetLastTextureFromGPU() == gpu);
  CF_CHECK(s.Mapper->GetLastTriangleCount() > 0);

  vtkNew<vtkImageData> copy; // the same values, without the producer's GPU copy
  copy->DeepCopy(adv->GetOutputDataObject(0));
  vtkNew<vtkCurvilinearSliceMapper> uploaded;
  uploaded->SetInputDataObject(0, src->GetOutputDataObject(0));
  uploaded->SetInputDataObject(1, copy);
  uploaded->SetSampleDistance(0.02);
  s.Volume->SetMapper(uploaded);
  double mean;
  int max;
  cftest::Difference(onGPU, s.Render(), mean, max);
  std::cout << "GPU texture vs uploaded copy: mean " << mean << " max " << max << "\n";
  CF_CHECK(!uploaded->GetLastTextureFromGPU());
  CF_CHECK(max <= 1);

  // Advanced on the GPU since the update: the GPU texture no longer equals the output, so
  // the output's values are uploaded.
  if (gpu)
  {
    s.Volume->SetMapper(s.Mapper);
    CF_CHECK(adv->AdvanceOnGPU(2));
    s.Render();
    CF_CHECK(!s.Mapper->GetLastTextureFromGPU());
  }
  return EXIT_SUCCESS;
}
}

int TestSliceMapperAPI(int, char*[])
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToCylinder();
  src->SetInnerRadius(0.4);
  src->SetOuterRadius(1.0);
  src->SetHeight(0.4);
  src->SetDimensions(12, 41, 6);
  if (TestStandardCalls(src) != EXIT_SUCCESS || TestPeriodicAxesFromTexture(src) != EXIT_SUCCESS ||
    TestTextureOnGPU(src) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  std::cout << "standard VTK calls and recorded periodic axes: ok\n";
  return EXIT_SUCCESS;
}
