// SPDX-License-Identifier: BSD-3-Clause
// Error-bounded adaptive clusters (issue 12; AdaptiveClusterKernel and the slice mapper's
// ADAPTIVE mode). The kernel: a grid whose centre node alone is moved by δ deviates, as one
// cluster, by exactly δ in pixels; an affine grid is one cluster for any τ; on the cylinder
// O-grid every node lies within τ of its cluster's drawing for τ = 0.25 … 4 px (checked node by
// node), τ = 4 has fewer clusters than 0.25, τ → 0 gives the cells (merged only where the
// cells are drawn exactly alike) and τ → ∞ one cluster; neighbouring
// clusters share their faces' corners (no crack, no overlap); partly hidden clusters are split
// until no drawn cluster holds a hidden cell; nodes behind the eye are ignored. The mapper:
// τ → 0 draws PER_CELL's picture (but for a few edge pixels) and τ → ∞ that of one CLUSTERED
// hexahedron per block, pixel for pixel; τ = 1 draws fewer triangles, its largest deviation at most
// 1 px; a bad τ is an error that keeps the last one.
#include "AdaptiveClusterKernel.h"
#include "CurviFlowImageCompare.h"
#include "CurviFlowScalarCylinder.h"
#include "CurviFlowTestMacros.h"
#include "SyntheticGrids.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

using namespace curviflow;

namespace
{
constexpr int Size = 160;

/// A parallel view of [-2.5, 2.5]^2 (x, y) on 500 x 500 pixels: 100 pixels per unit.
ScreenProjection TopView()
{
  ScreenProjection view;
  view.ModelToClip = glm::ortho(-2.5, 2.5, -2.5, 2.5, -10.0, 10.0);
  view.Width = view.Height = 500.0;
  return view;
}

StructuredGrid KernelGrid(const SyntheticGridData& data)
{
  StructuredGrid g;
  std::copy(data.Dims, data.Dims + 3, g.Dims);
  g.Points = data.Points.data();
  return g;
}

/// The cluster (lo, hi) of node n along each axis of @p breaks.
void ClusterOf(const ClusterBreaks& breaks, const int n[3], int lo[3], int hi[3])
{
  for (int a = 0; a < 3; ++a)
  {
    const std::vector<int>& b = breaks.Nodes[a];
    std::size_t i = 0;
    while (i + 2 < b.size() && b[i + 1] <= n[a])
      ++i;
    lo[a] = b[i];
    hi[a] = b[i + 1];
  }
}

int CheckAnalytic()
{
  // 3 x 3 x 3 unit-spaced nodes, the centre moved by 0.02 along x: 2 pixels.
  std::vector<double> points;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
      {
        points.insert(points.end(), { i * 0.5, j * 0.5, k * 0.5 });
        if (i == 1 && j == 1 && k == 1)
          points[points.size() - 3] += 0.02;
      }
  StructuredGrid g;
  g.Dims[0] = g.Dims[1] = g.Dims[2] = 3;
  g.Points = points.data();
  const int lo[3] = { 0, 0, 0 }, hi[3] = { 2, 2, 2 };
  const double dev = ClusterDeviation(g, lo, hi, TopView());
  std::cout << "centre node moved by 2 px: one cluster deviates by " << dev << " px" << std::endl;
  CF_CHECK(std::abs(dev - 2.0) < 1e-9);
  AdaptiveStatistics s;
  CF_CHECK(AdaptiveBreaks(g, TopView(), 2.5, nullptr, &s).NumberOfClusters() == 1);
  CF_CHECK(AdaptiveBreaks(g, TopView(), 1.5, nullptr, &s).NumberOfClusters() > 1);
  // An affine grid is one cluster at any τ.
  SyntheticParameters p;
  p.Case = SyntheticCase::Affine;
  p.Dims[0] = 9, p.Dims[1] = 7, p.Dims[2] = 5;
  const SyntheticGridData affine = GenerateSyntheticGrid(p);
  const ClusterBreaks one = AdaptiveBreaks(KernelGrid(affine), TopView(), 1e-6, nullptr, &s);
  std::cout << "affine grid at tau 1e-6: " << one.NumberOfClusters() << " cluster(s), deviation "
            << s.LargestDeviation << std::endl;
  CF_CHECK(one.NumberOfClusters() == 1 && s.LargestDeviation < 1e-6);
  return EXIT_SUCCESS;
}

int CheckCylinderBound()
{
  SyntheticParameters p;
  p.Case = SyntheticCase::Cylinder;
  p.Dims[0] = 17, p.Dims[1] = 65, p.Dims[2] = 9;
  const SyntheticGridData data = GenerateSyntheticGrid(p);
  const StructuredGrid g = KernelGrid(data);
  const ScreenProjection view = TopView();
  const std::int64_t cells = std::int64_t(16) * 64 * 8;
  // τ → 0: every cell of the curved (r, θ) plane its own, merged only along the straight,
  // evenly spaced z (where a cluster draws nodes and cell centres as the cells do).
  AdaptiveStatistics zero;
  const ClusterBreaks finest = AdaptiveBreaks(g, view, 1e-12, nullptr, &zero);
  std::cout << "cylinder, tau 1e-12: " << zero.Clusters << " clusters, breaks "
            << finest.Nodes[0].size() - 1 << " x " << finest.Nodes[1].size() - 1 << " x "
            << finest.Nodes[2].size() - 1 << std::endl;
  CF_CHECK(
    finest.Nodes[0].size() == 17 && finest.Nodes[1].size() == 65 && zero.LargestDeviation <= 1e-12);
  CF_CHECK(AdaptiveBreaks(g, view, 1e30).NumberOfClusters() == 1);
  std::int64_t previous = 0; // the clusters at τ = 0.25
  for (const double tau : { 0.25, 0.5, 1.0, 2.0, 4.0 })
  {
    AdaptiveStatistics s;
    const ClusterBreaks breaks = AdaptiveBreaks(g, view, tau, nullptr, &s);
    // Node by node: its cluster's largest deviation within τ.
    double worst = 0.0;
    for (int k = 0; k < g.Dims[2]; ++k)
      for (int j = 0; j < g.Dims[1]; ++j)
        for (int i = 0; i < g.Dims[0]; ++i)
        {
          const int n[3] = { i, j, k };
          int lo[3], hi[3];
          ClusterOf(breaks, n, lo, hi);
          worst = std::max(worst, ClusterDeviation(g, lo, hi, view));
        }
    std::cout << "cylinder, tau " << tau << " px: " << s.Clusters << " clusters (of " << cells
              << " cells) in " << s.Passes << " passes, largest node deviation " << worst << " px"
              << std::endl;
    CF_CHECK(worst <= tau && std::abs(worst - s.LargestDeviation) < 1e-12);
    CF_CHECK(s.Clusters < cells);
    // (Halving is greedy: a larger τ need not give fewer clusters at every step.)
    previous = tau == 0.25 ? s.Clusters : previous;
    CF_CHECK(tau < 4.0 || s.Clusters < previous);
    // Conforming: the hexahedra of neighbouring clusters share their faces' corners.
    const std::vector<Hexahedron> hexes = PartitionHexahedra(g, breaks);
    const int n0 = int(breaks.Nodes[0].size()) - 1;
    int shared = 0;
    for (std::size_t h = 0; h + 1 < hexes.size(); ++h)
    {
      if (int(h % n0) == n0 - 1)
        continue;
      const Hexahedron& a = hexes[h];
      const Hexahedron& b = hexes[h + 1];
      for (int c = 0; c < 8; c += 2)
        CF_CHECK(a.X[c + 1] == b.X[c] && a.Xi[c + 1] == b.Xi[c]);
      ++shared;
    }
    CF_CHECK(shared > 0);
  }
  return EXIT_SUCCESS;
}

int CheckHiddenAndBehind()
{
  SyntheticParameters p;
  p.Case = SyntheticCase::Affine;
  p.Dims[0] = p.Dims[1] = p.Dims[2] = 9;
  const SyntheticGridData data = GenerateSyntheticGrid(p);
  const StructuredGrid g = KernelGrid(data);
  std::vector<std::uint8_t> hidden(8 * 8 * 8, 0);
  hidden[(3 * 8 + 4) * 8 + 5] = 1; // one hidden cell (5, 4, 3)
  const ClusterBreaks breaks = AdaptiveBreaks(g, TopView(), 1.0, hidden.data());
  const std::vector<Hexahedron> hexes = PartitionHexahedra(g, breaks, hidden.data());
  int holding = 0;
  for (const Hexahedron& h : hexes)
  {
    const glm::dvec3 lo = h.Xi[0], hi = h.Xi[7];
    holding += (lo.x <= 5 && hi.x >= 6 && lo.y <= 4 && hi.y >= 5 && lo.z <= 3 && hi.z >= 4) ? 1 : 0;
  }
  std::cout << "affine grid with one hidden cell: " << breaks.NumberOfClusters() << " clusters, "
            << hexes.size() << " drawn, " << holding << " holding the hidden cell" << std::endl;
  CF_CHECK(holding == 0 && hexes.size() + 1 == std::size_t(breaks.NumberOfClusters()));
  // A perspective eye inside the grid: the nodes behind it are left out, all finite.
  ScreenProjection eye;
  eye.ModelToClip = glm::perspective(1.0, 1.0, 0.01, 100.0) *
    glm::lookAt(glm::dvec3(0.5, 0.5, 0.5), glm::dvec3(0.5, 0.5, 2.0), glm::dvec3(0, 1, 0));
  eye.Width = eye.Height = 400;
  AdaptiveStatistics s;
  AdaptiveBreaks(g, eye, 1.0, nullptr, &s);
  std::cout << "eye inside the grid: " << s.Clusters << " clusters, deviation "
            << s.LargestDeviation << std::endl;
  CF_CHECK(std::isfinite(s.LargestDeviation) && s.LargestDeviation <= 1.0);
  return EXIT_SUCCESS;
}

struct ErrorCounter : vtkCommand
{
  int Errors = 0;
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Errors; }
};

/**
 * InteractiveLevelOfDetail: a window that asks for 1e9 frames a second draws PER_CELL as
 * adaptive clusters coarsened frame by frame to the largest τ, then a quarter of the slices,
 * with no warning; a still one
 * (VTK's default rate) draws per cell again, the same picture to the bit; off, per cell always.
 */
int CheckInteractive(
  cftest::ScalarScene& s, const std::vector<unsigned char>& perCell, vtkIdType perCellTriangles)
{
  vtkNew<ErrorCounter> warnings;
  s.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
  s.Mapper->SetModeToPerCell();
  const double still = s.Window->GetDesiredUpdateRate();
  s.Window->SetDesiredUpdateRate(1e9);
  const int stillPlanes = s.Mapper->GetLastPlaneCount();
  constexpr int Frames = 14 + 4; // enough coarser steps between 0.25 and 64, then 1, 4, plain
  for (int f = 0; f < Frames; ++f)
    s.Window->Render();
  const double tau = s.Mapper->GetLastTau();
  const int planes = s.Mapper->GetLastPlaneCount();
  const vtkIdType triangles = s.Mapper->GetLastTriangleCount();
  const bool plain = s.Mapper->GetLastPlain();
  CF_CHECK(
    s.Mapper->GetLastInteractive() && s.Mapper->GetMode() == vtkCurvilinearSliceMapper::PER_CELL);
  s.Window->SetDesiredUpdateRate(still);
  s.Window->Render();
  const std::vector<unsigned char> again = cftest::Capture(s.Window);
  CF_CHECK(!s.Mapper->GetLastInteractive() && !s.Mapper->GetLastPlain() &&
    s.Mapper->GetLastTriangleCount() == perCellTriangles &&
    s.Mapper->GetLastPlaneCount() == stillPlanes);
  s.Mapper->InteractiveLevelOfDetailOff();
  s.Window->SetDesiredUpdateRate(1e9);
  s.Window->Render();
  const vtkIdType off = s.Mapper->GetLastTriangleCount();
  s.Window->SetDesiredUpdateRate(still);
  s.Mapper->InteractiveLevelOfDetailOn();
  std::cout << "interactive (1e9 frames a second asked): tau " << tau << " px, " << triangles
            << " triangles (per cell " << perCellTriangles << "), " << planes << " slices (still "
            << stillPlanes << "), plain " << plain << ", " << warnings->Errors
            << " warnings; still again: per cell, the same picture " << (again == perCell)
            << "; level of detail off: " << off << " triangles" << std::endl;
  CF_CHECK(tau == vtkCurvilinearSliceMapper::MaximumTargetTau && triangles < perCellTriangles &&
    plain &&
    std::abs(planes * vtkCurvilinearSliceMapper::MaximumInteractiveSpacing - stillPlanes) <=
      vtkCurvilinearSliceMapper::MaximumInteractiveSpacing &&
    warnings->Errors == 0 && again == perCell && off == perCellTriangles);
  return EXIT_SUCCESS;
}

int CheckMapper()
{
  auto grid = cftest::ScalarCylinder({ { 12, 49, 8 } }, 1.0, { { 0.0, 0.0, 0.0 } });
  cftest::ScalarScene s(grid, "s", 0.1, Size);
  vtkCamera* cam = s.Renderer->GetActiveCamera();
  cam->SetFocalPoint(0.0, 0.0, 0.3);
  cam->SetPosition(2.0, -4.0, 3.0);
  cam->SetViewUp(0, 0, 1);
  s.Renderer->ResetCamera();
  auto render = [&]
  {
    s.Window->Render();
    return cftest::Capture(s.Window);
  };
  s.Mapper->SetModeToPerCell();
  const std::vector<unsigned char> perCell = render();
  const vtkIdType perCellTriangles = s.Mapper->GetLastTriangleCount();
  s.Mapper->SetModeToAdaptive();
  s.Mapper->SetTau(1e-9);
  const std::vector<unsigned char> fine = render();
  s.Mapper->SetTau(1e30);
  const std::vector<unsigned char> coarse = render();
  const vtkIdType coarseClusters = s.Mapper->GetLastAdaptiveClusters();
  s.Mapper->SetTau(1.0);
  const std::vector<unsigned char> one = render();
  const vtkIdType oneTriangles = s.Mapper->GetLastTriangleCount();
  const double oneDeviation = s.Mapper->GetLastAdaptiveDeviation();
  const vtkIdType oneClusters = s.Mapper->GetLastAdaptiveClusters();
  s.Mapper->SetModeToClustered();
  s.Mapper->SetClusterSize(11, 48, 7);
  const std::vector<unsigned char> single = render();
  double mean[3];
  int max[3];
  cftest::Difference(perCell, fine, mean[0], max[0]);
  cftest::Difference(single, coarse, mean[1], max[1]);
  cftest::Difference(perCell, one, mean[2], max[2]);
  std::cout << "mapper: tau 1e-9 vs per cell: mean " << mean[0] << " max " << max[0]
            << "; tau 1e30 (" << coarseClusters << " cluster) vs one 11x48x7 cluster: mean "
            << mean[1] << " max " << max[1] << "; tau 1: " << oneClusters << " clusters, "
            << oneTriangles << " triangles (per cell " << perCellTriangles << "), deviation "
            << oneDeviation << " px, vs per cell mean " << mean[2] << " max " << max[2]
            << " (covered " << cftest::Covered(perCell) << ")" << std::endl;
  // τ → 0 merges cells only where they are drawn alike: the same picture but for a few
  // pixels at triangle edges that round-off puts on the other side.
  CF_CHECK(
    cftest::Covered(perCell) > 1000 && mean[0] < 0.005 && max[1] == 0 && coarseClusters == 1);
  CF_CHECK(oneTriangles < perCellTriangles && oneDeviation <= 1.0 && oneClusters > 1);
  CF_CHECK(mean[2] < 2.0);
  // A bad τ: an error, the last τ kept.
  vtkNew<ErrorCounter> errors;
  s.Mapper->AddObserver(vtkCommand::ErrorEvent, errors);
  s.Mapper->SetTau(0.0);
  s.Mapper->SetTau(-1.0);
  s.Mapper->SetTau(std::numeric_limits<double>::quiet_NaN());
  s.Mapper->SetTau(std::numeric_limits<double>::infinity());
  std::cout << "bad tau: " << errors->Errors << " errors, tau " << s.Mapper->GetTau() << std::endl;
  CF_CHECK(errors->Errors == 4 && s.Mapper->GetTau() == 1.0);
  // The frame-time target: one nanosecond coarsens τ frame by frame to its largest, a
  // thousand seconds refines it to its smallest; a bad target is an error.
  constexpr int Frames = 14; // enough factors of 1.5 between 0.25 and 64
  s.Mapper->SetModeToAdaptive();
  s.Mapper->SetFrameTimeTarget(1e-9);
  for (int f = 0; f < Frames; ++f)
    s.Window->Render();
  const double coarsest = s.Mapper->GetLastTau();
  const vtkIdType coarsestClusters = s.Mapper->GetLastAdaptiveClusters();
  s.Mapper->SetFrameTimeTarget(1000.0);
  for (int f = 0; f < Frames; ++f)
    s.Window->Render();
  const double finest = s.Mapper->GetLastTau();
  std::cout << "frame-time target 1 ns: tau " << coarsest << " px (" << coarsestClusters
            << " clusters, last frame " << s.Mapper->GetLastFrameTime()
            << " s at the finest); 1000 s: tau " << finest << " px" << std::endl;
  CF_CHECK(coarsest == vtkCurvilinearSliceMapper::MaximumTargetTau &&
    coarsestClusters < oneClusters && finest == vtkCurvilinearSliceMapper::MinimumTargetTau);
  s.Mapper->SetFrameTimeTarget(-1.0);
  s.Mapper->SetFrameTimeTarget(std::numeric_limits<double>::quiet_NaN());
  CF_CHECK(errors->Errors == 6 && s.Mapper->GetFrameTimeTarget() == 1000.0);
  s.Mapper->SetFrameTimeTarget(0.0);
  return CheckInteractive(s, perCell, perCellTriangles);
}
}

int TestAdaptiveClusters(int, char*[])
{
  if (CheckAnalytic() != EXIT_SUCCESS || CheckCylinderBound() != EXIT_SUCCESS ||
    CheckHiddenAndBehind() != EXIT_SUCCESS)
    return EXIT_FAILURE;
  return CheckMapper();
}
