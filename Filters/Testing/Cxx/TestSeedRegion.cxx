// SPDX-License-Identifier: BSD-3-Clause
// vtkTextureAdvection's SeedRegionArrayName: sparse noise spots, dye boxes and their
// re-injection only inside the region, spots at SpotDensity of the region's texels; a missing
// array or an empty region fails the request with an error.
#include "CSpaceTestUtilities.h"
#include "CurviFlowTestFlows.h"
#include "vtkTextureAdvection.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <vector>

namespace
{
/// The C-Space image of the rotating cylinder with a region: the texels with i <= 3.
vtkSmartPointer<vtkImageData> ImageWithRegion(cftest::ResampledFlow& flow, int iMax)
{
  cftest::SetRotatingCylinder(flow, 2.0);
  flow.Resample->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(flow.Resample->GetOutputDataObject(0));
  int d[3];
  image->GetDimensions(d);
  vtkNew<vtkFloatArray> region;
  region->SetName("Region");
  region->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType t = 0; t < image->GetNumberOfPoints(); ++t)
    region->SetValue(t, (t % d[0]) <= iMax ? 1.0f : 0.0f);
  image->GetPointData()->AddArray(region);
  return image;
}

/// Fraction of the texture's sum inside (i <= iMax) and the covered fraction of the region.
void Coverage(vtkTextureAdvection* adv, int iMax, double& insideShare, double& covered)
{
  vtkImageData* out = adv->GetOutput();
  int d[3];
  out->GetDimensions(d);
  vtkDataArray* a = out->GetPointData()->GetArray("AdvectedTexture");
  double in = 0.0, all = 0.0, regionTexels = 0.0;
  for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
  {
    const double v = a->GetTuple1(t);
    const bool inside = (t % d[0]) <= iMax;
    in += inside ? v : 0.0;
    all += v;
    regionTexels += inside;
  }
  insideShare = all > 0.0 ? in / all : 0.0;
  covered = in / regionTexels;
}
}

int TestSeedRegion(int, char*[])
{
  cftest::ResampledFlow flow;
  const int iMax = 3;
  vtkSmartPointer<vtkImageData> image = ImageWithRegion(flow, iMax);
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputData(image);
  adv->SetNumberOfSteps(0);
  adv->SetInitialTexture(vtkTextureAdvection::SPARSE_NOISE);
  adv->SetSpotRadius(1.0);
  adv->SetSpotDensity(0.05);
  adv->SetSeedRegionArrayName("Region");
  adv->Update();
  double share = 0.0, covered = 0.0;
  Coverage(adv, iMax, share, covered);
  CF_CHECK_MSG(share == 1.0, "share inside " << share);
  CF_CHECK_MSG(covered > 0.02 && covered < 0.1, "covered " << covered);
  // A dye box across the region's edge keeps its part inside, also when re-injected while the
  // rotation (along j) moves it: nothing crosses i = iMax.
  adv->SetInitialTexture(vtkTextureAdvection::DYE_BOX);
  adv->SetDyeBox(0.0, 4.0, 0.0, 4.0, 0.0, 2.0);
  adv->ContinuousInjectionOn();
  adv->SetNumberOfSteps(8);
  adv->Update();
  Coverage(adv, iMax, share, covered);
  CF_CHECK_MSG(share > 0.999 && covered > 0.0, "share inside " << share);
  // Bad input: a missing array, an empty region.
  cftest::ErrorCatcher errors(adv);
  adv->SetSeedRegionArrayName("NoSuchArray");
  CF_CHECK(adv->GetExecutive()->Update() == 0 && errors.HasError());
  CF_CHECK(errors.Message().find("NoSuchArray") != std::string::npos);
  errors.Clear();
  image->GetPointData()->GetArray("Region")->Fill(0.0);
  image->Modified();
  adv->SetSeedRegionArrayName("Region");
  CF_CHECK(adv->GetExecutive()->Update() == 0 && errors.HasError());
  CF_CHECK(errors.Message().find("holds no texel") != std::string::npos);
  return EXIT_SUCCESS;
}
