// SPDX-License-Identifier: BSD-3-Clause
// P-Space seeding: Newton inversion of trilinear cells, the cell locator, and dye seeds given
// in P-Space landing at the right C-Space coordinates (<= 1e-6 relative), for points, a rake
// (line) and the blunt fin.
#include "CSpaceTestUtilities.h"
#include "CellLocationKernel.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkTextureAdvection.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStructuredGrid.h"

#include <vector>

using namespace curviflow;

namespace
{
/// Newton inversion of a distorted hexahedron.
int CheckNewtonInversion()
{
  glm::dvec3 c[8];
  for (int b = 0; b < 8; ++b)
  {
    c[b] = glm::dvec3(b & 1, (b >> 1) & 1, (b >> 2) & 1) +
      0.2 * glm::dvec3(std::sin(1.0 + b), std::cos(2.0 * b), std::sin(0.5 * b * b));
  }
  for (const glm::dvec3 r0 :
    { glm::dvec3(0.3, 0.6, 0.1), glm::dvec3(0.0), glm::dvec3(1.0), glm::dvec3(0.99, 0.01, 0.5) })
  {
    glm::dvec3 r;
    CF_CHECK(InvertTrilinear(c, TrilinearPoint(c, r0), r));
    CF_CHECK(glm::length(r - r0) < 1e-10);
  }
  glm::dvec3 r;
  CF_CHECK(!InvertTrilinear(c, glm::dvec3(5.0, 5.0, 5.0), r));
  return EXIT_SUCCESS;
}

/// Seeds at known P-Space positions of the synthetic cylinder @p grid (9 x 33 x 5 nodes),
/// located by @p adv (texels at half the node spacing).
int CheckPointSeeds(vtkStructuredGrid* grid, vtkTextureAdvection* adv)
{
  const int nd[3] = { 9, 33, 5 };
  auto node = [&](int i, int j, int k)
  {
    double x[3];
    grid->GetPoint((vtkIdType(k) * nd[1] + j) * nd[0] + i, x);
    return glm::dvec3(x[0], x[1], x[2]);
  };
  const std::vector<glm::dvec3> xis = { { 3.25, 7.5, 1.75 }, { 0.0, 0.0, 0.0 }, { 8.0, 31.9, 4.0 },
    { 4.0, 16.0, 2.0 }, { 0.5, 20.25, 3.5 } };
  vtkNew<vtkPoints> pts;
  for (const glm::dvec3& xi : xis)
  {
    glm::dvec3 c[8];
    const int ci = std::min(int(xi.x), nd[0] - 2), cj = std::min(int(xi.y), nd[1] - 2),
              ck = std::min(int(xi.z), nd[2] - 2);
    for (int b = 0; b < 8; ++b)
      c[b] = node(ci + (b & 1), cj + ((b >> 1) & 1), ck + ((b >> 2) & 1));
    const glm::dvec3 x = TrilinearPoint(c, xi - glm::dvec3(ci, cj, ck));
    pts->InsertNextPoint(x.x, x.y, x.z);
  }
  pts->InsertNextPoint(10.0, 0.0, 0.0); // outside the annulus
  // A point on the exact circle r = 1.25, theta = 100 degrees, z = 0.5 (between nodes).
  const double th = 100.0 * 3.14159265358979323846 / 180.0;
  pts->InsertNextPoint(1.25 * std::cos(th), 1.25 * std::sin(th), 0.5);
  vtkNew<vtkPolyData> seeds;
  seeds->SetPoints(pts);

  adv->SetSeedData(seeds);
  adv->SetInitialTexture(vtkTextureAdvection::DYE_SEEDS);
  adv->SetDyeRadius(0.3);
  adv->SetNumberOfSteps(0);
  adv->Update();
  vtkImageData* out = adv->GetOutput();
  vtkDataArray* xiOut = out->GetFieldData()->GetArray("SeedCSpaceCoordinates");
  CF_CHECK(xiOut && xiOut->GetNumberOfTuples() == 7);
  CF_CHECK(cftest::FieldCount(out, "SeedsLocated") == 6);
  CF_CHECK(cftest::FieldCount(out, "SeedsOutside") == 1);
  for (std::size_t s = 0; s < xis.size(); ++s)
  {
    double got[3];
    xiOut->GetTuple(vtkIdType(s), got);
    const double err = glm::length(glm::dvec3(got[0], got[1], got[2]) - xis[s]) / 32.0;
    std::cout << "seed " << s << ": xi error " << err << " (relative)" << std::endl;
    CF_CHECK_MSG(err <= 1e-6, "seed " << s << " error " << err);
  }
  CF_CHECK(xiOut->GetComponent(5, 0) == -1.0);
  {
    // The exact-circle point: r = 1.25 is node i = 3 (r from 0.5 by 0.1875), theta = 100 deg
    // is j = 100/11.25 = 8.889, z = 0.5 is k = 2; off only by the chord sagitta.
    double got[3];
    xiOut->GetTuple(6, got);
    CF_CHECK(std::abs(got[0] - 4.0) < 0.02 && std::abs(got[1] - 100.0 / 11.25) < 1e-3 &&
      std::abs(got[2] - 2.0) < 1e-9);
  }
  // The dye: each located seed lights its texels (spacing 0.5, radius 0.3: the nearest one).
  vtkDataArray* tex = out->GetPointData()->GetArray("AdvectedTexture");
  int td[3];
  out->GetDimensions(td);
  auto texel = [&](double i, double j, double k)
  {
    return tex->GetTuple1(
      (vtkIdType(std::lround(2 * k)) * td[1] + std::lround(2 * j)) * td[0] + std::lround(2 * i));
  };
  CF_CHECK(texel(3.0, 7.5, 2.0) == 0.0 && texel(3.5, 7.5, 1.5) == 0.0);
  CF_CHECK(texel(4.0, 16.0, 2.0) == 1.0 && texel(0.0, 0.0, 0.0) == 1.0);
  CF_CHECK(texel(0.0, 32.0, 0.0) == 1.0); // the seam copy of texel (0, 0, 0)
  return EXIT_SUCCESS;
}

/// A rake: a radial line of the cylinder at theta = 45 degrees, z = 0.25.
vtkSmartPointer<vtkPolyData> RadialRake()
{
  vtkNew<vtkPoints> rp;
  rp->InsertNextPoint(0.6 * std::cos(0.785398), 0.6 * std::sin(0.785398), 0.25);
  rp->InsertNextPoint(1.9 * std::cos(0.785398), 1.9 * std::sin(0.785398), 0.25);
  vtkNew<vtkCellArray> line;
  const vtkIdType ids[2] = { 0, 1 };
  line->InsertNextCell(2, ids);
  auto rake = vtkSmartPointer<vtkPolyData>::New();
  rake->SetPoints(rp);
  rake->SetLines(line);
  return rake;
}

/// The dye of @p rake (seeded by @p adv) is a continuous streak.
int CheckRakeSeeds(vtkTextureAdvection* adv, vtkPolyData* rake)
{
  adv->SetSeedData(rake);
  adv->SetDyeRadius(0.5);
  adv->Update();
  vtkImageData* out = adv->GetOutput();
  vtkDataArray* tex = out->GetPointData()->GetArray("AdvectedTexture");
  int td[3];
  out->GetDimensions(td);
  // theta = 45 deg is j = 4 (texel 8); z = 0.25 is k = 1 (texel 2); r 0.6..1.9 is i 0.53..7.47.
  for (int ti = 2; ti <= 14; ++ti)
    CF_CHECK_MSG(tex->GetTuple1((vtkIdType(2) * td[1] + 8) * td[0] + ti) == 1.0, "texel i " << ti);
  CF_CHECK(tex->GetTuple1((vtkIdType(2) * td[1] + 8) * td[0] + 16) == 0.0);
  return EXIT_SUCCESS;
}

/// Bad input: no grid, wrong grid (@p cs is the C-Space image of the cylinder).
int CheckBadSeeding(vtkCToCSpaceResample* cs, vtkPolyData* rake)
{
  vtkNew<vtkTextureAdvection> bad;
  bad->SetInputConnection(cs->GetOutputPort());
  bad->SetInitialTexture(vtkTextureAdvection::DYE_SEEDS);
  bad->SetSeedData(rake);
  cftest::ErrorCatcher e(bad);
  CF_CHECK(!bad->GetExecutive()->Update() &&
    e.Message().find("needs the P-Space grid") != std::string::npos);
  vtkNew<vtkCurvilinearFlowSource> other;
  other->SetDimensions(5, 5, 5);
  bad->SetGridConnection(other->GetOutputPort());
  e.Clear();
  CF_CHECK(
    !bad->GetExecutive()->Update() && e.Message().find("is not the grid") != std::string::npos);
  return EXIT_SUCCESS;
}

/// The largest distance of the n seeds @p bp from the trilinear map of their C-Space
/// coordinates @p bx in the grid @p bf.
double MaximumRoundTripDistance(vtkStructuredGrid* bf, vtkPoints* bp, vtkDataArray* bx, int n)
{
  int bd[3];
  bf->GetDimensions(bd);
  double worst = 0.0;
  for (int s = 0; s < n; ++s)
  {
    double xi[3], x[3];
    bx->GetTuple(s, xi);
    bp->GetPoint(s, x);
    const int ci = std::min(int(xi[0]), bd[0] - 2), cj = std::min(int(xi[1]), bd[1] - 2),
              ck = std::min(int(xi[2]), bd[2] - 2);
    glm::dvec3 c[8];
    for (int b = 0; b < 8; ++b)
    {
      double p[3];
      bf->GetPoint(
        (vtkIdType(ck + ((b >> 2) & 1)) * bd[1] + cj + ((b >> 1) & 1)) * bd[0] + ci + (b & 1), p);
      c[b] = glm::dvec3(p[0], p[1], p[2]);
    }
    const glm::dvec3 back = TrilinearPoint(c, glm::dvec3(xi[0] - ci, xi[1] - cj, xi[2] - ck));
    worst = std::max(worst, glm::length(back - glm::dvec3(x[0], x[1], x[2])));
  }
  return worst;
}

/// The blunt fin: a rake of particles over the plate in front of the fin (the paper's Fig. 5c).
int CheckBluntFinRake(const std::string& dir)
{
  auto bf = cfdata::ReadPlot3D(dir + "/bluntfin/bluntfinxyz.bin", dir + "/bluntfin/bluntfinq.bin");
  CF_CHECK(bf);
  vtkNew<vtkCToCSpaceResample> bc;
  bc->SetInputData(bf);
  bc->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  vtkNew<vtkPoints> bp;
  vtkNew<vtkCellArray> bl;
  const int n = 20;
  for (int s = 0; s < n; ++s)
    bp->InsertNextPoint(-3.0, 0.2 + 4.0 * s / (n - 1), 0.3);
  std::vector<vtkIdType> bids(n);
  for (int s = 0; s < n; ++s)
    bids[s] = s;
  bl->InsertNextCell(n, bids.data());
  vtkNew<vtkPolyData> brake;
  brake->SetPoints(bp);
  brake->SetLines(bl);
  vtkNew<vtkTextureAdvection> ba;
  ba->SetInputConnection(bc->GetOutputPort());
  ba->SetGridData(bf);
  ba->SetSeedData(brake);
  ba->SetInitialTexture(vtkTextureAdvection::DYE_SEEDS);
  ba->SetDyeRadius(0.75);
  ba->SetNumberOfSteps(0);
  ba->Update();
  CF_CHECK(cftest::FieldCount(ba->GetOutput(), "SeedsLocated") == n);
  // Every located seed maps back (trilinear map of its cell) onto its P-Space position.
  vtkDataArray* bx = ba->GetOutput()->GetFieldData()->GetArray("SeedCSpaceCoordinates");
  const double worst = MaximumRoundTripDistance(bf, bp, bx, n);
  std::cout << "blunt fin rake: 20 seeds located, max round-trip distance " << worst << std::endl;
  CF_CHECK(worst < 1e-6);
  double lit = 0.0;
  vtkDataArray* bt = ba->GetOutput()->GetPointData()->GetArray("AdvectedTexture");
  for (vtkIdType t = 0; t < bt->GetNumberOfTuples(); ++t)
    lit += bt->GetTuple1(t);
  CF_CHECK(lit > 20.0);
  return EXIT_SUCCESS;
}
}

int TestPSpaceSeeding(int, char*[])
{
  if (CheckNewtonInversion() != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  // Seeds in the synthetic cylinder, resampled at twice the node density.
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToCylinder();
  src->SetDimensions(9, 33, 5);
  src->Update();
  vtkNew<vtkCToCSpaceResample> cs;
  cs->SetInputConnection(src->GetOutputPort());
  cs->SetSamplingFactor(2.0);
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputConnection(cs->GetOutputPort());
  adv->SetGridConnection(src->GetOutputPort());
  vtkSmartPointer<vtkPolyData> rake = RadialRake();
  if (CheckPointSeeds(src->GetOutput(), adv) != EXIT_SUCCESS ||
    CheckRakeSeeds(adv, rake) != EXIT_SUCCESS || CheckBadSeeding(cs, rake) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  const std::string dir = cftest::DataDirectory();
  if (!dir.empty() && CheckBluntFinRake(dir) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
