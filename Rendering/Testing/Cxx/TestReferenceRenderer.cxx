// SPDX-License-Identifier: BSD-3-Clause
// The exact reference renderer (ReferenceRayCastKernel, the slice mapper's REFERENCE mode).
// Kernel: a box of constant value under a parallel view gives the opacity law exactly
// (1 - (1 - a)^m over the m planes inside, premultiplied colour), nothing outside; points of a
// curved grid are located back to their C-Space coordinates (walking and searching). Mapper:
// on an affine grid per-cell slicing equals the reference to round-off (the texture unit's
// quantised filter weights); on a curved grid and
// on the blunt fin (a non-convex grid: rays leave and re-enter it) the per-cell picture is
// closer to the reference than adaptive clusters (τ = 1 px), and they than 4x4x4 clusters, also
// coloured by another array; an animation is refused (skipped, 125, without
// ../shared/data after the synthetic checks).
#include "CurviFlowData.h"
#include "CurviFlowImageCompare.h"
#include "CurviFlowSliceScene.h"
#include "CurviFlowTestMacros.h"
#include "ReferenceRayCastKernel.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkOpenGLTextureAdvection.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStructuredGrid.h"

#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace
{
/// Constant box [0, 1]^3 (3 x 3 x 3 nodes), 10 of 40 planes z = -1.95 + 0.1 k inside: the
/// opacity law exactly.
int CheckConstantBox()
{
  std::vector<double> points;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        points.insert(points.end(), { 0.5 * i, 0.5 * j, 0.5 * k });
  std::vector<float> texture(27, 0.5f);
  curviflow::ReferenceBlock block;
  block.Grid.Dims[0] = block.Grid.Dims[1] = block.Grid.Dims[2] = 3;
  block.Grid.Points = points.data();
  block.Texture = texture.data();
  block.TexDims = { { 3, 3, 3 } };
  curviflow::ReferenceRayCaster caster;
  CF_CHECK(caster.SetBlocks({ block }));
  std::vector<float> table;
  for (int e = 0; e < 256; ++e)
    table.insert(table.end(), { 1.0f, 0.5f, 0.25f, 0.1f });
  curviflow::ReferenceTransfer tf;
  tf.Table = table.data();
  tf.TableSize = 256;
  curviflow::ReferenceView view;
  view.Width = view.Height = 8;
  // Device x, y in [-1, 1] -> model [-0.5, 1.5]; device z -1 (near) -> z = 2, 1 -> z = -2.
  view.DeviceToModel = glm::dmat4(1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, -2.0, 0, 0.5, 0.5, 0, 1);
  for (int k = 0; k < 40; ++k)
    view.Planes.push_back(-1.95 + 0.1 * k);
  std::vector<float> rgba;
  const curviflow::ReferenceStatistics stats = caster.Render(view, tf, rgba);
  const double inside = 1.0 - std::pow(0.9, 10);
  double worst = 0.0;
  int covered = 0;
  for (int py = 0; py < 8; ++py)
    for (int px = 0; px < 8; ++px)
    {
      const double x = -0.5 + 2.0 * (px + 0.5) / 8, y = -0.5 + 2.0 * (py + 0.5) / 8;
      const bool in = x > 0 && x < 1 && y > 0 && y < 1;
      const float* p = &rgba[4 * (py * 8 + px)];
      const double expected[4] = { in ? inside : 0.0, in ? 0.5 * inside : 0.0,
        in ? 0.25 * inside : 0.0, in ? inside : 0.0 };
      covered += in;
      for (int c = 0; c < 4; ++c)
        worst = std::max(worst, std::abs(p[c] - expected[c]));
    }
  std::cout << "constant box: " << covered << " pixels inside, opacity law to " << worst << ", "
            << stats.Samples << " samples (" << stats.Walks << " walked)" << std::endl;
  CF_CHECK(covered == 16 && worst < 1e-6 && stats.Samples == 16 * 10);
  return EXIT_SUCCESS;
}

/// Points of the synthetic cylinder at random C-Space coordinates come back to them.
int CheckLocation(vtkStructuredGrid* grid)
{
  int d[3];
  grid->GetDimensions(d);
  std::vector<double> points(3 * grid->GetNumberOfPoints());
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
    grid->GetPoint(p, &points[3 * p]);
  std::vector<float> texture(grid->GetNumberOfPoints(), 0.0f);
  curviflow::ReferenceBlock block;
  std::copy(d, d + 3, block.Grid.Dims);
  block.Grid.Points = points.data();
  block.Texture = texture.data();
  block.TexDims = { { d[0], d[1], d[2] } };
  curviflow::ReferenceRayCaster caster;
  CF_CHECK(caster.SetBlocks({ block }));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.02, 0.98);
  double worst = 0.0;
  int walked = 0, found = 0, b = -1;
  std::array<int, 3> cell = { { 0, 0, 0 } };
  for (int n = 0; n < 400; ++n)
  {
    const glm::dvec3 xi(u(rng) * (d[0] - 1), u(rng) * (d[1] - 1), u(rng) * (d[2] - 1));
    const std::array<int, 3> c = { { int(xi.x), int(xi.y), int(xi.z) } };
    glm::dvec3 corners[8];
    for (int q = 0; q < 8; ++q)
      corners[q] = block.Grid.Point(
        block.Grid.NodeIndex(c[0] + (q & 1), c[1] + ((q >> 1) & 1), c[2] + ((q >> 2) & 1)));
    const glm::dvec3 x = curviflow::TrilinearPoint(corners, xi - glm::dvec3(c[0], c[1], c[2]));
    glm::dvec3 back;
    bool byWalk = false;
    if (!caster.Locate(x, b, cell, back, byWalk))
      continue;
    ++found;
    walked += byWalk;
    // (Cells sharing a face give the same point: compare the points, and the xi where unique.)
    worst = std::max(worst, glm::length(back - xi));
  }
  std::cout << "location on the cylinder: " << found << " of 400 found (" << walked
            << " by walking), largest C-Space error " << worst << std::endl;
  CF_CHECK(found == 400 && worst < 1e-8 && walked > 0);
  return EXIT_SUCCESS;
}

/// Mean absolute difference (levels) of @p scene's picture in @p mode from its reference.
double ErrorAgainstReference(cftest::SliceScene& scene, int mode, const int cluster[3],
  std::vector<unsigned char>* reference = nullptr, int* max = nullptr)
{
  scene.Mapper->SetModeToReference();
  scene.Window->Render();
  const std::vector<unsigned char> exact = cftest::Capture(scene.Window);
  scene.Mapper->SetMode(mode);
  scene.Mapper->SetClusterSize(const_cast<int*>(cluster));
  scene.Window->Render();
  const std::vector<unsigned char> sliced = cftest::Capture(scene.Window);
  double mean = 0.0;
  int worst = 0;
  cftest::Difference(exact, sliced, mean, worst);
  if (reference)
    *reference = exact;
  if (max)
    *max = worst;
  return mean;
}

/// A scene of @p grid's point scalars under a parallel camera from @p view, pre-integration off.
void SetUp(cftest::SliceScene& scene, vtkStructuredGrid* grid, const double view[3], double unit)
{
  scene.Mapper->SetInputData(grid);
  scene.Mapper->PreIntegrationOff();
  scene.Property->SetScalarOpacityUnitDistance(unit);
  vtkCamera* cam = scene.Renderer->GetActiveCamera();
  cam->ParallelProjectionOn();
  cam->SetFocalPoint(0, 0, 0);
  cam->SetPosition(view);
  cam->SetViewUp(0, 0, 1);
  scene.Renderer->ResetCamera();
}

/// Point scalars "s" in [0, 1] on @p grid (a smooth function of the position).
void AddScalars(vtkStructuredGrid* grid, double scale)
{
  vtkNew<vtkFloatArray> s;
  s->SetName("s");
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
  {
    double x[3];
    grid->GetPoint(p, x);
    s->InsertNextValue(
      float(0.5 + 0.5 * std::sin(scale * x[0]) * std::cos(scale * (0.7 * x[1] + 0.4 * x[2]))));
  }
  grid->GetPointData()->SetScalars(s);
}

int CheckMapper(vtkStructuredGrid* cylinder)
{
  const int one[3] = { 1, 1, 1 }, four[3] = { 4, 4, 4 };
  {
    // An affine grid: the slices are exact, so only round-off separates the pictures.
    vtkNew<vtkStructuredGrid> box;
    box->SetDimensions(9, 7, 5);
    vtkNew<vtkPoints> p;
    for (int k = 0; k < 5; ++k)
      for (int j = 0; j < 7; ++j)
        for (int i = 0; i < 9; ++i)
          p->InsertNextPoint(-1.0 + 0.25 * i + 0.1 * j, -0.9 + 0.3 * j, -0.6 + 0.3 * k + 0.05 * i);
    box->SetPoints(p);
    AddScalars(box, 2.0);
    cftest::SliceScene scene(200);
    const double view[3] = { 1.0, -2.0, 1.5 };
    SetUp(scene, box, view, 0.2);
    std::vector<unsigned char> exact;
    int max = 0;
    const double mean = ErrorAgainstReference(scene, 0, one, &exact, &max);
    std::cout << "affine grid: per cell against the reference, mean " << mean << " max " << max
              << " levels, covered " << cftest::Covered(exact) << " pixels, "
              << scene.Mapper->GetLastReferenceSamples() << " samples" << std::endl;
    // (Round-off: the slicer's texture unit filters the texture and the transfer table with
    // quantised weights, 8 bits on llvmpipe, where the reference interpolates in double.)
    CF_CHECK(cftest::Covered(exact) > 10000 && mean < 0.15 && max <= 6);
  }
  AddScalars(cylinder, 3.0);
  cftest::SliceScene scene(200);
  const double view[3] = { 1.0, -2.0, 1.5 };
  SetUp(scene, cylinder, view, 0.1);
  const double perCell = ErrorAgainstReference(scene, 0, one);
  const double clustered = ErrorAgainstReference(scene, 1, four);
  const double adaptive = ErrorAgainstReference(scene, vtkCurvilinearSliceMapper::ADAPTIVE, one);
  std::cout << "curved grid (cylinder): mean error against the reference, per cell " << perCell
            << ", adaptive tau 1 px " << adaptive << ", clusters of 4x4x4 " << clustered
            << " levels" << std::endl;
  CF_CHECK(perCell < clustered && perCell < 1.0);
  CF_CHECK(perCell <= adaptive && adaptive < clustered);
  // Coloured by another array (the colour from it, the opacity from the scalar).
  vtkNew<vtkFloatArray> c;
  c->SetName("c");
  for (vtkIdType p = 0; p < cylinder->GetNumberOfPoints(); ++p)
    c->InsertNextValue(float(cylinder->GetPoint(p)[0]));
  cylinder->GetPointData()->AddArray(c);
  scene.Mapper->SetColorArrayName("c");
  int max = 0;
  std::vector<unsigned char> exact;
  const double coloured = ErrorAgainstReference(scene, 0, one, &exact, &max);
  scene.Mapper->SetModeToReference();
  scene.Mapper->SetColorArrayName(nullptr);
  scene.Window->Render();
  double changed = 0.0;
  cftest::Difference(exact, cftest::Capture(scene.Window), changed, max);
  std::cout << "coloured by another array: per cell against the reference " << coloured
            << " levels (the colour array changes the reference by " << changed << ")" << std::endl;
  CF_CHECK(coloured < 1.0 && changed > 5.0 * coloured);
  // A texture provider (the GPU advection's, in this window's context) is refused in
  // REFERENCE mode.
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputData(cylinder);
  vtkNew<vtkOpenGLTextureAdvection> adv;
  adv->SetInputConnection(cspace->GetOutputPort());
  adv->SetNumberOfSteps(2);
  adv->SetRenderWindow(scene.Window);
  adv->Update();
  CF_CHECK(adv->RanOnGPU());
  scene.Mapper->SetTextureProvider(adv->GetTextureProvider());
  scene.Mapper->SetModeToReference();
  int errors = 0;
  vtkNew<vtkCallbackCommand> count;
  count->SetClientData(&errors);
  count->SetCallback(
    [](vtkObject*, unsigned long, void* n, void* message)
    {
      if (std::string(static_cast<const char*>(message)).find("REFERENCE mode draws") !=
        std::string::npos)
        ++*static_cast<int*>(n);
    });
  scene.Mapper->AddObserver(vtkCommand::ErrorEvent, count);
  scene.Window->Render();
  scene.Mapper->SetTextureProvider(nullptr);
  CF_CHECK(errors == 1);
  return EXIT_SUCCESS;
}

/// The blunt fin (a hole in the grid: rays leave and re-enter): the same ordering.
int CheckBluntFin()
{
  const std::string dir = cfdata::DataDirectory();
  vtkSmartPointer<vtkStructuredGrid> fin = dir.empty()
    ? nullptr
    : cfdata::ReadPlot3D(dir + "/bluntfin/bluntfinxyz.bin", dir + "/bluntfin/bluntfinq.bin");
  if (!fin)
  {
    std::cout << "blunt fin not found: skipped" << std::endl;
    return 125;
  }
  AddScalars(fin, 0.6);
  cftest::SliceScene scene(200);
  const double view[3] = { -1.0, -2.0, 1.2 };
  SetUp(scene, fin, view, 0.5);
  const int one[3] = { 1, 1, 1 }, four[3] = { 4, 4, 4 };
  std::vector<unsigned char> exact;
  const double perCell = ErrorAgainstReference(scene, 0, one, &exact);
  const double clustered = ErrorAgainstReference(scene, 1, four);
  const double adaptive = ErrorAgainstReference(scene, vtkCurvilinearSliceMapper::ADAPTIVE, one);
  std::cout << "blunt fin: covered " << cftest::Covered(exact)
            << " pixels; mean error against the reference, per cell " << perCell
            << ", adaptive tau 1 px " << adaptive << " (" << scene.Mapper->GetLastAdaptiveClusters()
            << " clusters), clusters of 4x4x4 " << clustered << " levels" << std::endl;
  CF_CHECK(cftest::Covered(exact) > 5000 && perCell < clustered);
  CF_CHECK(perCell <= adaptive && adaptive < clustered);
  return EXIT_SUCCESS;
}
}

int TestReferenceRenderer(int, char*[])
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToCylinder();
  src->SetInnerRadius(0.4);
  src->SetOuterRadius(1.0);
  src->SetHeight(0.6);
  src->SetDimensions(12, 49, 8);
  src->Update();
  if (CheckConstantBox() != EXIT_SUCCESS || CheckLocation(src->GetOutput()) != EXIT_SUCCESS ||
    CheckMapper(src->GetOutput()) != EXIT_SUCCESS)
    return EXIT_FAILURE;
  return CheckBluntFin();
}
