// SPDX-License-Identifier: BSD-3-Clause
// vtkTextureAdvection's SeedRegionArrayName: sparse noise spots, dye boxes and their
// re-injection only inside the region, spots at SpotDensity of the region's texels, texels of
// DenseSeedValue dyed whole; a missing array or an empty region fails the request with an error.
// curviflow::AddSeedRegion on the synthetic delta wing: the wall layer, and dye dyed whole at the
// start of its two leading-edge vortex cores (near the analytic core lines, upstream).
#include "CSpaceTestUtilities.h"
#include "CurviFlowFieldContract.h"
#include "CurviFlowSeedRegion.h"
#include "CurviFlowTestFlows.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkStructuredGrid.h"
#include "vtkTextureAdvection.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <cmath>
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

/// AddSeedRegion on the delta wing: walls, and the starts of both cores dyed whole.
int CheckCoreStarts()
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToDeltaWingVortex();
  src->SetDimensions(21, 33, 33);
  vtkNew<vtkCToCSpaceResample> cs;
  cs->SetInputConnection(src->GetOutputPort());
  cs->Update();
  vtkStructuredGrid* grid = src->GetOutput();
  vtkImageData* image = vtkImageData::SafeDownCast(cs->GetOutputDataObject(0));
  curviflow::SeedReport report;
  std::string error;
  CF_CHECK(curviflow::AddSeedRegion(grid, image, curviflow::SeedOptions(), report, error));
  std::cout << report.Summary() << "\n";
  CF_CHECK(report.WallTexels > 0 && report.CoreStarts >= 2 && report.StartTexels > 0);
  // Every texel dyed whole lies near one of the analytic core lines (x, h t x, +-w t x), within
  // a few core radii (0.06 x) and in the upstream half of the chord.
  const double t = std::tan(25.0 * 3.14159265358979323846 / 180.0);
  vtkDataArray* region = image->GetPointData()->GetArray(curviflow::SeedRegionName);
  int dims[3];
  grid->GetDimensions(dims);
  long long dense = 0, near[2] = { 0, 0 }; // (per side, within the bound)
  for (vtkIdType n = 0; n < image->GetNumberOfPoints(); ++n)
  {
    if (region->GetTuple1(n) < curviflow::DenseSeedValue)
      continue;
    ++dense;
    double x[3];
    grid->GetPoint(n, x);                 // (one texel per node)
    const int side = x[2] >= 0.0 ? 0 : 1; // (starboard core at +z, port at -z)
    const double dy = x[1] - 0.3 * t * x[0], dz = x[2] - (side ? -1.0 : 1.0) * 0.65 * t * x[0];
    near[side] += (std::hypot(dy, dz) <= 3.0 * 0.06 * x[0] + 0.01 && x[0] <= 0.5) ? 1 : 0;
  }
  std::cout << dense << " texels dyed whole, " << near[0] << " and " << near[1]
            << " near the two cores' starts\n";
  CF_CHECK(dense == report.StartTexels && near[0] > 0 && near[1] > 0);
  CF_CHECK_MSG(near[0] + near[1] >= 0.9 * dense, "only " << near[0] + near[1] << " of " << dense);
  return EXIT_SUCCESS;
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
  // Texels of DenseSeedValue are dyed whole, the others of the region take spots.
  vtkDataArray* marks = image->GetPointData()->GetArray("Region");
  for (vtkIdType t : { 0, 1 })
    marks->SetTuple1(t, curviflow::DenseSeedValue); // (i = 0, 1: inside)
  image->Modified();
  adv->Update();
  vtkDataArray* tex = adv->GetOutput()->GetPointData()->GetArray("AdvectedTexture");
  CF_CHECK(tex->GetTuple1(0) == 1.0 && tex->GetTuple1(1) == 1.0);
  Coverage(adv, iMax, share, covered);
  CF_CHECK_MSG(share == 1.0, "share inside " << share);
  for (vtkIdType t : { 0, 1 })
    marks->SetTuple1(t, 1.0);
  image->Modified();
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
  return CheckCoreStarts();
}
