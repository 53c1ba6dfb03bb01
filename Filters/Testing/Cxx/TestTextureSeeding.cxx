// SPDX-License-Identifier: BSD-3-Clause
// vtkTextureSeeding, the initial texture as its own algorithm:
// - on the advection's initial-texture port (INPUT_TEXTURE) it gives the advected texture of
//   the advection's built-in kind with the same settings, exactly (max |difference| 0), for
//   white noise, sparse noise within a seed region, a dye box, a dye sphere and dye at
//   P-Space seeds, on one grid and on a two-block multi-block;
// - its output texture is in [0, 1], zero outside the region, the dye box's texels exactly the
//   box's (off the periodic seam), and DYE_SEEDS records where each seed lies
//   ("SeedCSpaceCoordinates");
// - bad input fails with a message: DYE_SEEDS without a grid, a seed region that is missing.
#include "CurviFlowTestMacros.h"
#include "CurviFlowTextureCompare.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkTextureAdvection.h"
#include "vtkTextureSeeding.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{
constexpr int Steps = 6;

/// A seed region on @p image: the texels with i below the middle.
void AddRegion(vtkImageData* image)
{
  int d[3];
  image->GetDimensions(d);
  vtkNew<vtkFloatArray> region;
  region->SetName("Region");
  region->SetNumberOfValues(image->GetNumberOfPoints());
  for (vtkIdType t = 0; t < image->GetNumberOfPoints(); ++t)
    region->SetValue(t, (t % d[0]) < d[0] / 2 ? 1.0f : 0.0f);
  image->GetPointData()->AddArray(region);
}

/// The same texture twice: the advection's built-in kind, and vtkTextureSeeding on its
/// initial-texture port; the largest difference of the advected textures.
double BuiltInAgainstSeeding(vtkDataObject* cspace, vtkDataObject* grid, vtkPolyData* seeds,
  int kind, bool region, vtkTextureSeeding* seeding)
{
  vtkNew<vtkTextureAdvection> builtIn;
  builtIn->SetInputData(cspace);
  builtIn->SetGridData(grid);
  builtIn->SetSeedData(seeds);
  builtIn->SetInitialTexture(kind);
  builtIn->SetSpotDensity(0.05);
  builtIn->SetDyeRadius(1.5);
  builtIn->SetDyeCenter(4.0, 8.0, 2.0);
  builtIn->SetDyeBox(2.0, 6.0, 0.0, 5.0, 1.0, 3.0);
  builtIn->SetSeedRegionArrayName(region ? "Region" : nullptr);
  builtIn->SetNumberOfSteps(Steps);
  builtIn->ContinuousInjectionOn();
  builtIn->Update();
  seeding->SetInputData(cspace);
  seeding->SetGridData(grid);
  seeding->SetSeedData(seeds);
  seeding->SetTexture(kind);
  seeding->SetSpotDensity(0.05);
  seeding->SetDyeRadius(1.5);
  seeding->SetDyeCenter(4.0, 8.0, 2.0);
  seeding->SetDyeBox(2.0, 6.0, 0.0, 5.0, 1.0, 3.0);
  seeding->SetSeedRegionArrayName(region ? "Region" : nullptr);
  vtkNew<vtkTextureAdvection> fed;
  fed->SetInputData(cspace);
  fed->SetInitialTextureConnection(seeding->GetOutputPort());
  fed->SetInitialTexture(vtkTextureAdvection::INPUT_TEXTURE);
  fed->SetNumberOfSteps(Steps);
  fed->ContinuousInjectionOn();
  fed->Update();
  return cftest::MaxTextureDifference(builtIn->GetOutputDataObject(0), fed->GetOutputDataObject(0));
}
} // namespace

int TestTextureSeeding(int, char*[])
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToPotentialCylinder();
  src->SetDimensions(13, 25, 5);
  src->Update();
  vtkStructuredGrid* grid = src->GetOutput();
  vtkNew<vtkCToCSpaceResample> resample;
  resample->SetInputData(grid);
  resample->Update();
  vtkNew<vtkImageData> cspace;
  cspace->ShallowCopy(resample->GetOutput());
  AddRegion(cspace);
  vtkNew<vtkPolyData> seeds;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(-1.2, 0.3, 0.5);
  points->InsertNextPoint(1.0, -1.1, 0.5);
  points->InsertNextPoint(40.0, 40.0, 40.0); // (outside the grid)
  vtkNew<vtkCellArray> verts;
  for (vtkIdType id = 0; id < 3; ++id)
    verts->InsertNextCell(1, &id);
  seeds->SetPoints(points);
  seeds->SetVerts(verts);

  struct Case
  {
    int Kind;
    bool Region;
    const char* Name;
  };
  const Case cases[] = { { vtkTextureSeeding::WHITE_NOISE, false, "white noise" },
    { vtkTextureSeeding::SPARSE_NOISE, true, "sparse noise in a region" },
    { vtkTextureSeeding::DYE_BOX, false, "dye box" },
    { vtkTextureSeeding::DYE_SPHERE, false, "dye sphere" },
    { vtkTextureSeeding::DYE_SEEDS, false, "dye at P-Space seeds" } };
  for (const Case& c : cases)
  {
    vtkNew<vtkTextureSeeding> seeding;
    const double diff = BuiltInAgainstSeeding(cspace, grid, seeds, c.Kind, c.Region, seeding);
    std::cout << c.Name << ": max |built-in - seeding| = " << diff << "\n";
    CF_CHECK_MSG(diff == 0.0, c.Name << " differs by " << diff);
    auto* out = vtkImageData::SafeDownCast(seeding->GetOutputDataObject(0));
    vtkDataArray* tex = out->GetPointData()->GetArray(vtkTextureSeeding::OutputArrayName);
    CF_CHECK(tex && out->GetPointData()->GetScalars() == tex);
    double range[2];
    tex->GetRange(range);
    CF_CHECK_MSG(range[0] >= 0.0 && range[1] <= 1.0 && range[1] > 0.0, c.Name);
    int d[3];
    out->GetDimensions(d);
    for (vtkIdType t = 0; c.Region && t < tex->GetNumberOfTuples(); ++t)
      CF_CHECK_MSG((t % d[0]) < d[0] / 2 || tex->GetTuple1(t) == 0.0, "spot outside the region");
    if (c.Kind == vtkTextureSeeding::DYE_BOX)
    {
      for (vtkIdType t = 0; t < tex->GetNumberOfTuples(); ++t)
      {
        if ((t / d[0]) % d[1] == d[1] - 1)
          continue; // (the periodic seam's duplicate texels take the seam's values)
        double xi[3];
        out->GetPoint(t, xi);
        const bool inside = xi[0] >= 2.0 && xi[0] <= 6.0 && xi[1] >= 0.0 && xi[1] <= 5.0 &&
          xi[2] >= 1.0 && xi[2] <= 3.0;
        CF_CHECK_MSG(tex->GetTuple1(t) == (inside ? 1.0 : 0.0), "the dye box at texel " << t);
      }
    }
    if (c.Kind == vtkTextureSeeding::DYE_SEEDS)
    {
      vtkDataArray* xi = out->GetFieldData()->GetArray("SeedCSpaceCoordinates");
      CF_CHECK(xi && xi->GetNumberOfTuples() == 3);
      CF_CHECK(xi->GetComponent(0, 0) >= 0.0 && xi->GetComponent(1, 0) >= 0.0);
      CF_CHECK(xi->GetComponent(2, 0) == -1.0); // (outside)
    }
  }

  // Two blocks: each block seeded in its own grid.
  vtkNew<vtkMultiBlockDataSet> images, grids;
  images->SetBlock(0, cspace);
  images->SetBlock(1, cspace);
  grids->SetBlock(0, grid);
  grids->SetBlock(1, grid);
  for (int kind : { int(vtkTextureSeeding::SPARSE_NOISE), int(vtkTextureSeeding::DYE_SEEDS) })
  {
    vtkNew<vtkTextureSeeding> seeding;
    const double diff = BuiltInAgainstSeeding(images, grids, seeds, kind, false, seeding);
    std::cout << "two blocks, texture " << kind << ": max |built-in - seeding| = " << diff << "\n";
    CF_CHECK_MSG(diff == 0.0, "two blocks differ by " << diff);
  }

  // Bad input.
  vtkObject::GlobalWarningDisplayOff();
  vtkNew<vtkTextureSeeding> noGrid;
  noGrid->SetInputData(cspace);
  noGrid->SetTexture(vtkTextureSeeding::DYE_SEEDS);
  noGrid->SetSeedData(seeds);
  noGrid->Update();
  CF_CHECK(noGrid->GetLastError().find("DYE_SEEDS needs the P-Space grid") != std::string::npos);
  vtkNew<vtkTextureSeeding> noRegion;
  noRegion->SetInputData(cspace);
  noRegion->SetSeedRegionArrayName("NoSuchRegion");
  noRegion->Update();
  CF_CHECK(noRegion->GetLastError().find("The seed region 'NoSuchRegion'") != std::string::npos);
  return EXIT_SUCCESS;
}
