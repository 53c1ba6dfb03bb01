// SPDX-License-Identifier: BSD-3-Clause
// Fuzz test (issue 14): random grids (dims 1-40 per axis, jittered, folded, collapsed,
// sprinkled with NaN coordinates or velocities) and random property values through
// vtkCToCSpaceResample -> vtkTextureAdvection -> vtkCurvilinearSliceMapper, a fixed number of
// seeded cases: no crash, and every stage that reports success leaves only finite values
// (C-Space velocity, advected texture) and draws; a failed stage is an error, not a success.
#include "CurviFlowFieldContract.h"
#include "CurviFlowImageCompare.h"
#include "CurviFlowSliceScene.h"
#include "CurviFlowTestMacros.h"
#include "vtkCToCSpaceResample.h"
#include "vtkTextureAdvection.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStructuredGrid.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <random>

namespace
{
constexpr int Cases = 40;
constexpr unsigned Seed = 20261215u;
/// Total nodes per case at most (bounded time).
constexpr long long MaximumNodes = 40000;

/// A random grid: a jittered box, maybe folded, collapsed or with NaNs.
vtkSmartPointer<vtkStructuredGrid> RandomGrid(std::mt19937& rng, std::string& what)
{
  std::uniform_int_distribution<int> dim(1, 40);
  int d[3];
  do
  {
    for (int& x : d)
      x = dim(rng);
  } while (static_cast<long long>(d[0]) * d[1] * d[2] > MaximumNodes);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double jitter = 0.6 * (u(rng) + 1.0) / 2.0;
  const int flavour = std::uniform_int_distribution<int>(0, 4)(rng);
  auto g = vtkSmartPointer<vtkStructuredGrid>::New();
  g->SetDimensions(d);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> v;
  v->SetName("Velocity");
  v->SetNumberOfComponents(3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
      {
        double x[3] = { i + jitter * u(rng), j + jitter * u(rng), k + jitter * u(rng) };
        if (flavour == 2 && i == d[0] / 2)
          x[0] = double(d[0] / 2); // a collapsed plane (with the jitter: nearly)
        pts->InsertNextPoint(x);
        double w[3] = { 1.0 + 0.3 * u(rng), 0.5 * std::sin(0.3 * i), 0.2 * u(rng) };
        v->InsertNextTuple(w);
      }
  const vtkIdType n = pts->GetNumberOfPoints();
  std::uniform_int_distribution<vtkIdType> node(0, n - 1);
  if (flavour == 1 && n > 2)
  {
    // Folded: two nodes swapped.
    const vtkIdType a = node(rng), b = node(rng);
    double xa[3], xb[3];
    pts->GetPoint(a, xa);
    pts->GetPoint(b, xb);
    pts->SetPoint(a, xb);
    pts->SetPoint(b, xa);
  }
  if (flavour == 3)
    pts->SetPoint(node(rng), nan, 0.0, 0.0);
  if (flavour == 4)
    v->SetTuple3(node(rng), nan, 1.0, 0.0);
  g->SetPoints(pts);
  g->GetPointData()->SetVectors(v);
  static const char* names[5] = { "jittered", "folded", "collapsed", "NaN point", "NaN velocity" };
  what = std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]) + " " +
    names[flavour];
  return g;
}

bool AllFinite(vtkDataArray* a)
{
  for (vtkIdType t = 0; a && t < a->GetNumberOfTuples(); ++t)
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
      if (!std::isfinite(a->GetComponent(t, c)))
        return false;
  return a != nullptr;
}
} // namespace

int TestFuzzPipeline(int, char*[])
{
  vtkObject::GlobalWarningDisplayOff(); // the errors are expected; outcomes are checked
  std::mt19937 rng(Seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int resampled = 0, advected = 0, drawn = 0;
  for (int c = 0; c < Cases; ++c)
  {
    std::string what;
    vtkSmartPointer<vtkStructuredGrid> grid = RandomGrid(rng, what);
    vtkNew<vtkCToCSpaceResample> cspace;
    cspace->SetInputData(grid);
    cspace->SetSamplingFactor(0.5 + 2.5 * u(rng));
    cspace->SetSanitizeNonFiniteVectors(u(rng) < 0.5);
    cspace->SetSingularityTolerance(std::pow(10.0, -12.0 * u(rng)));
    const bool resampleOk = cspace->GetExecutive()->Update() == 1;
    auto* image = vtkImageData::SafeDownCast(cspace->GetOutputDataObject(0));
    std::cout << "case " << c << ": " << what << ": resample " << (resampleOk ? "ok" : "error");
    if (!resampleOk)
    {
      std::cout << std::endl;
      continue;
    }
    ++resampled;
    CF_CHECK_MSG(
      image && AllFinite(image->GetPointData()->GetArray(curviflow::names::CSpaceVelocity)),
      "case " << c << ": a successful resample with non-finite values");
    vtkNew<vtkTextureAdvection> adv;
    adv->SetInputData(image);
    adv->SetNumberOfSteps(std::uniform_int_distribution<int>(0, 5)(rng));
    adv->SetTimeStep(u(rng) < 0.5 ? 0.0 : 10.0 * u(rng));
    adv->SetScheme(std::uniform_int_distribution<int>(0, 2)(rng));
    adv->SetIntegrator(std::uniform_int_distribution<int>(0, 2)(rng));
    adv->SetInitialTexture(
      u(rng) < 0.5 ? vtkTextureAdvection::WHITE_NOISE : vtkTextureAdvection::SPARSE_NOISE);
    adv->SetAttenuation(0.2 * u(rng));
    const bool advectOk = adv->GetExecutive()->Update() == 1;
    std::cout << ", advection " << (advectOk ? "ok" : "error");
    if (!advectOk)
    {
      std::cout << std::endl;
      continue;
    }
    ++advected;
    vtkDataArray* tex = adv->GetOutput()->GetPointData()->GetArray(curviflow::names::Texture);
    CF_CHECK_MSG(AllFinite(tex), "case " << c << ": a successful advection with non-finite values");
    cftest::SliceScene scene(64);
    scene.Mapper->SetInputDataObject(grid);
    scene.Mapper->SetTextureConnection(adv->GetOutputPort());
    scene.Mapper->SetMaximumNumberOfPlanes(16 + int(64 * u(rng)));
    scene.Mapper->SetMode(std::uniform_int_distribution<int>(0, 2)(rng));
    scene.Render();
    // A flat grid is refused (an error, nothing drawn); any other is drawn.
    int d[3];
    grid->GetDimensions(d);
    const bool flat = d[0] < 2 || d[1] < 2 || d[2] < 2;
    vtkIdType triangles = scene.Mapper->GetLastTriangleCount();
    if (!flat && triangles == 0 && scene.Mapper->GetLastSkippedCells() > 0)
    {
      // Every cell empty (zero opacity): drawn without skipping, the same invisible slices.
      scene.Mapper->EmptySpaceSkippingOff();
      scene.Render();
      triangles = scene.Mapper->GetLastTriangleCount();
      std::cout << ", every cell empty";
    }
    CF_CHECK_MSG(
      flat ? triangles == 0 : triangles > 0, "case " << c << ": " << triangles << " triangles");
    drawn += triangles > 0 ? 1 : 0;
    std::cout << (flat ? ", flat: refused by the mapper" : ", drawn (")
              << (flat ? "" : std::to_string(triangles) + " triangles)") << std::endl;
  }
  std::cout << Cases << " random cases: " << resampled << " resampled, " << advected
            << " advected, " << drawn << " drawn; the rest refused with an error" << std::endl;
  // The generator must reach every stage, and refuse something (the NaN points).
  CF_CHECK(drawn >= Cases / 3 && resampled < Cases);
  return EXIT_SUCCESS;
}
