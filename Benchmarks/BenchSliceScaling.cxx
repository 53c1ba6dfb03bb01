// SPDX-License-Identifier: BSD-3-Clause
// Benchmark: how the slicer's frame time grows with the grid. The synthetic O-grid (potential
// flow past a cylinder) at n^3 cells for n = 16 ... 256 (one texel per node, white noise), drawn
// at WIDTHxWIDTH under a parallel camera by PerCell, Clustered 4x4x4, Adaptive tau = 1 px and
// BoundarySubdivision depth 1, and by VTK's projected tetrahedra on the tetrahedralized grid:
// the first frame (which builds what the view does not change: hexahedra, clusters, the
// texture's upload) and the median of the next frames, with triangles and CPU slice geometry.
// PerCell stops at MaxPerCellCells and projected tetrahedra at MaxTetrahedraCells (their memory
// grows with the cells: 6 tetrahedra or 384 bytes of corners per cell, plus every frame's
// triangles). Writes OUT_DIR/scaling.csv and scaling.md; Utilities/Scripts/plot-slice-scaling.py
// draws the plot.
//
//   xvfb-run -a build/bin/BenchSliceScaling [OUT_DIR [WIDTH [LARGEST_N]]]
#include "CurviFlowStudyScene.h"
#include "CurviFlowThreads.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkTextureAdvection.h"

#include "vtkCamera.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkProjectedTetrahedraMapper.h"
#include "vtkStructuredGrid.h"
#include "vtksys/SystemTools.hxx"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace
{
constexpr int DefaultWidth = 512;
constexpr int DefaultLargest = 256;
constexpr long long MaxPerCellCells = 128LL * 128 * 128;
constexpr long long MaxTetrahedraCells = 64LL * 64 * 64;
constexpr double OpacityUnitFraction = 0.02; ///< of the bounds' diagonal

struct Row
{
  int N = 0;
  std::string Mode;
  double First = 0.0, Median = 0.0, Geometry = 0.0;
  long long Triangles = 0, Clusters = 0;
};

/// Seconds of one render.
double Frame(cfstudy::Scene& scene)
{
  const auto t0 = std::chrono::steady_clock::now();
  scene.Window->Render();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The first frame's seconds and the median of the @p frames after it into @p r.
void TimeFrames(cfstudy::Scene& scene, int frames, Row& r)
{
  r.First = Frame(scene);
  std::vector<double> t;
  for (int f = 0; f < frames; ++f)
    t.push_back(Frame(scene));
  std::sort(t.begin(), t.end());
  r.Median = t[t.size() / 2];
}

void Print(const Row& r)
{
  std::printf("%4d^3 %-24s first %8.3f s  median %8.3f s  geometry %7.3f s  %10lld triangles"
              "  %8lld clusters\n",
    r.N, r.Mode.c_str(), r.First, r.Median, r.Geometry, r.Triangles, r.Clusters);
}

void Measure(int n, int width, std::vector<Row>& rows)
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToPotentialCylinder();
  src->SetDimensions(n + 1, n + 1, n + 1);
  vtkNew<vtkCToCSpaceResample> cs;
  cs->SetInputConnection(src->GetOutputPort());
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputConnection(cs->GetOutputPort());
  adv->SetInitialTexture(vtkTextureAdvection::WHITE_NOISE);
  adv->SetNumberOfSteps(0);
  adv->Update();
  vtkStructuredGrid* grid = src->GetOutput();
  cfstudy::Scene scene(width);
  vtkNew<vtkCurvilinearSliceMapper> slicer;
  slicer->SetInputData(grid);
  slicer->SetTextureData(adv->GetOutput());
  slicer->PreIntegrationOff();
  scene.Volume->SetMapper(slicer);
  scene.ParallelView(grid->GetBounds(), OpacityUnitFraction);
  const long long cells = grid->GetNumberOfCells();
  const int frames = n >= 128 ? 2 : cfstudy::TimedFrames;
  struct Mode
  {
    const char* Label;
    int M, Cluster, Depth;
  };
  const Mode modes[] = { { "PerCell", vtkCurvilinearSliceMapper::PER_CELL, 1, 0 },
    { "Clustered 4x4x4", vtkCurvilinearSliceMapper::CLUSTERED, 4, 0 },
    { "Adaptive tau 1 px", vtkCurvilinearSliceMapper::ADAPTIVE, 1, 0 },
    { "BoundarySubdivision 1", vtkCurvilinearSliceMapper::BOUNDARY_SUBDIVISION, 1, 1 } };
  for (const Mode& m : modes)
  {
    if (m.M == vtkCurvilinearSliceMapper::PER_CELL && cells > MaxPerCellCells)
      continue;
    slicer->SetMode(m.M);
    slicer->SetClusterSize(m.Cluster, m.Cluster, m.Cluster);
    slicer->SetSubdivisionDepth(m.Depth);
    slicer->SetTau(1.0);
    Row r{ n, m.Label };
    TimeFrames(scene, frames, r);
    r.Geometry = slicer->GetLastGeometryTime();
    r.Triangles = slicer->GetLastTriangleCount();
    r.Clusters = m.M == vtkCurvilinearSliceMapper::ADAPTIVE ? slicer->GetLastAdaptiveClusters() : 0;
    rows.push_back(r);
    Print(r);
  }
  if (cells <= MaxTetrahedraCells)
  {
    vtkNew<vtkStructuredGrid> withTexture;
    withTexture->ShallowCopy(grid);
    withTexture->GetPointData()->SetScalars(adv->GetOutput()->GetPointData()->GetScalars());
    vtkNew<vtkDataSetTriangleFilter> tets;
    tets->SetInputData(withTexture);
    vtkNew<vtkProjectedTetrahedraMapper> pt;
    pt->SetInputConnection(tets->GetOutputPort());
    scene.Volume->SetMapper(pt);
    Row r{ n, "ProjectedTetrahedra (VTK)" };
    TimeFrames(scene, frames, r);
    rows.push_back(r);
    Print(r);
  }
}

bool Write(const std::string& dir, const std::vector<Row>& rows, int width)
{
  vtksys::SystemTools::MakeDirectory(dir);
  std::ofstream csv(dir + "/scaling.csv"), md(dir + "/scaling.md");
  csv << "cells_per_axis,mode,first_s,median_s,geometry_s,triangles,clusters\n";
  md << "| cells | mode | first frame (s) | frame (s) | CPU slice geometry (s) | triangles | "
        "adaptive clusters |\n|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows)
  {
    csv << r.N << ",\"" << r.Mode << "\"," << r.First << "," << r.Median << "," << r.Geometry << ","
        << r.Triangles << "," << r.Clusters << "\n";
    char line[256];
    std::snprintf(line, sizeof(line), "| %d³ | %s | %.3f | %.3f | %.3f | %lld | %s |\n", r.N,
      r.Mode.c_str(), r.First, r.Median, r.Geometry, r.Triangles,
      r.Clusters ? std::to_string(r.Clusters).c_str() : "");
    md << line;
  }
  md << "\n(" << width << "x" << width << " pixels, parallel camera.)\n";
  return bool(csv) && bool(md);
}
}

int main(int argc, char* argv[])
{
  curviflow::UseThreadedSMPBackend(); // (the library's default, reported below)
  const std::string out = argc > 1 ? argv[1] : "out/scaling";
  const int width = argc > 2 ? std::max(64, std::atoi(argv[2])) : DefaultWidth;
  const int largest = argc > 3 ? std::max(16, std::atoi(argv[3])) : DefaultLargest;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  std::vector<Row> rows;
  for (int n = 16; n <= largest; n *= 2)
    Measure(n, width, rows);
  if (!Write(out, rows, width))
  {
    std::fprintf(stderr, "cannot write %s/scaling.csv and scaling.md\n", out.c_str());
    return 1;
  }
  std::printf("wrote %s/scaling.csv and %s/scaling.md\n", out.c_str(), out.c_str());
  return 0;
}
