// SPDX-License-Identifier: BSD-3-Clause
// Benchmark: the speed/accuracy trade of the slicing modes (issue 12's study). For the
// synthetic O-grid and, when ../shared/data is there, the blunt fin, the combustor and the LOX
// post, two textures (dense noise, and a sparse release of noise spots) are drawn at
// WIDTHxWIDTH under a parallel camera by every mode, by VTK's projected tetrahedra on the
// tetrahedralized grid (the texture at the grid's nodes) and its ray caster, by
// vtkResampleToImage (64^3, 128^3, 256^3) + vtkSmartVolumeMapper, and by the exact reference
// (vtkCurvilinearSliceMapper's REFERENCE mode, the samples on the same planes): median frame
// time after a warm-up (the reference: one frame), triangles, and the image error against the
// reference (RMSE, max, PSNR in 8-bit levels, the share of pixels off by more than 2 levels).
// Point-sampled, unshaded classification throughout (what the reference computes). The physical
// floor: as many slice fragments with one texture fetch each (CurviFlowStudyBaselines.h). Writes
// study.csv and study.md to OUT_DIR; Utilities/Scripts/plot-slice-study.py draws the plots.
//
//   xvfb-run -a build/bin/BenchSliceStudy [DATA_DIR [OUT_DIR [WIDTH]]]
#include "CurviFlowData.h"
#include "CurviFlowStudyBaselines.h"
#include "CurviFlowStudyScene.h"
#include "CurviFlowThreads.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkTextureAdvection.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkProjectedTetrahedraMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridVolumeRayCastMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace
{
using cfstudy::Scene;
using cfstudy::TimedFrames;
constexpr double OpacityUnitFraction = 0.02; ///< of the bounds' diagonal
constexpr int DefaultWidth = 512;

/// Error of @p a against the reference @p r: RMSE, max, PSNR (8-bit levels), share of pixels
/// with a channel off by more than 2 levels.
struct ImageError
{
  double Rmse = 0, Psnr = 0, Over2 = 0;
  int Max = 0;
};

ImageError Compare(const std::vector<unsigned char>& a, const std::vector<unsigned char>& r)
{
  ImageError e;
  double sum = 0.0;
  std::size_t over = 0;
  for (std::size_t p = 0; p + 2 < a.size() && p + 2 < r.size(); p += 3)
  {
    int worst = 0;
    for (int c = 0; c < 3; ++c)
    {
      const int d = std::abs(int(a[p + c]) - int(r[p + c]));
      sum += double(d) * d;
      worst = std::max(worst, d);
    }
    e.Max = std::max(e.Max, worst);
    over += worst > 2;
  }
  e.Rmse = std::sqrt(sum / std::max<std::size_t>(a.size(), 1));
  e.Psnr = e.Rmse > 0.0 ? 20.0 * std::log10(255.0 / e.Rmse) : 99.0;
  e.Over2 = double(over) / std::max<std::size_t>(a.size() / 3, 1);
  return e;
}

struct Row
{
  std::string Data, Texture, Mode;
  double Seconds = 0;
  long long Triangles = 0;
  ImageError Error;
};

void Print(const Row& r)
{
  if (r.Error.Rmse < 0.0)
  {
    std::printf(
      "%-22s %-13s %-30s %8.3f s\n", r.Data.c_str(), r.Texture.c_str(), r.Mode.c_str(), r.Seconds);
    return;
  }
  std::printf("%-22s %-13s %-30s %8.3f s  RMSE %6.2f  max %3d  PSNR %5.1f dB  >2 levels %5.1f %%\n",
    r.Data.c_str(), r.Texture.c_str(), r.Mode.c_str(), r.Seconds, r.Error.Rmse, r.Error.Max,
    r.Error.Psnr, 100.0 * r.Error.Over2);
}

/**
 * What a VTK user would pick instead, each against the same @p reference: projected tetrahedra
 * and the unstructured-grid ray caster on the tetrahedralized grid (the texture at its nodes),
 * vtkResampleToImage + vtkSmartVolumeMapper; and the physical floor of @p planes slices
 * over @p coverage of the pixels (the grid's: what the slicer rasterises, skipping aside).
 */
void Baselines(Scene& scene, const std::string& data, const std::string& kind,
  vtkStructuredGrid* grid, vtkImageData* texture, const std::vector<unsigned char>& reference,
  int planes, double coverage, std::vector<Row>& rows)
{
  std::vector<unsigned char> pixels;
  // What a ParaView user does instead: the grid tetrahedralized, the texture at its nodes.
  vtkNew<vtkStructuredGrid> withTexture;
  withTexture->ShallowCopy(grid);
  withTexture->GetPointData()->SetScalars(texture->GetPointData()->GetScalars());
  vtkNew<vtkDataSetTriangleFilter> tets;
  tets->SetInputData(withTexture);
  vtkNew<vtkProjectedTetrahedraMapper> pt;
  pt->SetInputConnection(tets->GetOutputPort());
  scene.Volume->SetMapper(pt);
  Row r{ data, kind, "ProjectedTetrahedra (VTK)" };
  r.Seconds = scene.Time(pixels);
  r.Error = Compare(pixels, reference);
  rows.push_back(r);
  Print(r);
  // The tetrahedralized grid ray-cast (one frame: it is slow).
  vtkNew<vtkUnstructuredGridVolumeRayCastMapper> ugrc;
  ugrc->SetInputConnection(tets->GetOutputPort());
  scene.Volume->SetMapper(ugrc);
  Row u{ data, kind, "UnstructuredGridRayCast (VTK)" };
  u.Seconds = scene.Time(pixels, 1);
  u.Error = Compare(pixels, reference);
  rows.push_back(u);
  Print(u);
  // The texture resampled to a box, through the smart volume mapper.
  for (const int n : { 64, 128, 256 })
  {
    vtkSmartPointer<vtkSmartVolumeMapper> box = cfstudy::ResampledMapper(withTexture, n);
    scene.Volume->SetMapper(box);
    Row b{ data, kind, "ResampleToImage " + std::to_string(n) + "^3 + SmartVolumeMapper" };
    b.Seconds = scene.Time(pixels);
    b.Error = Compare(pixels, reference);
    rows.push_back(b);
    Print(b);
  }
  // The physical floor: the slices' fragments (as many planes, the grid's pixel coverage)
  // with one texture fetch and a blend each.
  Row f{ data, kind, "Physical floor (" + std::to_string(planes) + " quads, 1 fetch)" };
  f.Seconds = cfstudy::PhysicalFloor(
    vtkOpenGLRenderWindow::SafeDownCast(scene.Window), texture, planes, coverage, TimedFrames);
  f.Error.Rmse = -1.0; // (no picture)
  rows.push_back(f);
  Print(f);
}

void Study(const std::string& data, vtkStructuredGrid* grid, int width, std::vector<Row>& rows)
{
  int nd[3];
  grid->GetDimensions(nd);
  const int longest = std::max({ nd[0], nd[1], nd[2] }) - 1;
  const int axis = int(std::max_element(nd, nd + 3) - nd);
  double coverage = 1.0; // the grid's share of the pixels: the dense texture's picture's
  for (const bool sparse : { false, true })
  {
    const vtkSmartPointer<vtkImageData> texture = cfstudy::NoiseTexture(grid, sparse);
    const std::string kind = sparse ? "sparse spots" : "dense noise";
    Scene scene(width);
    vtkNew<vtkCurvilinearSliceMapper> slicer;
    slicer->SetInputData(grid);
    slicer->SetTextureData(texture);
    slicer->PreIntegrationOff();
    scene.Volume->SetMapper(slicer);
    double bounds[6];
    slicer->GetBounds(bounds);
    scene.ParallelView(bounds, OpacityUnitFraction);
    std::vector<unsigned char> reference, pixels;
    slicer->SetModeToReference();
    Row ref{ data, kind, "Reference (CPU ray cast)" };
    ref.Seconds = scene.Time(reference, 1); // (one frame: it is slow)
    rows.push_back(ref);
    std::printf(
      "%-22s %-13s %-30s %8.3f s\n", data.c_str(), kind.c_str(), ref.Mode.c_str(), ref.Seconds);
    struct Mode
    {
      std::string Label;
      int M;
      int Cluster[3];
      int Depth;
      double Tau = 1.0;
      bool Skipping = true;
    };
    int paper[3] = { 1, 1, 1 };
    paper[axis] = longest;
    const int C = vtkCurvilinearSliceMapper::CLUSTERED,
              B = vtkCurvilinearSliceMapper::BOUNDARY_SUBDIVISION;
    std::vector<Mode> modes = { { "PerCell", vtkCurvilinearSliceMapper::PER_CELL, { 1, 1, 1 }, 0 },
      { "Clustered 2x2x2", C, { 2, 2, 2 }, 0 }, { "Clustered 4x4x4", C, { 4, 4, 4 }, 0 },
      { "Clustered 8x8x8", C, { 8, 8, 8 }, 0 },
      { "Clustered 1x1xN (longest index)", C, { paper[0], paper[1], paper[2] }, 0 } };
    for (int d = 0; d <= 4; ++d)
      modes.push_back({ "BoundarySubdivision depth " + std::to_string(d), B, { 1, 1, 1 }, d });
    const int A = vtkCurvilinearSliceMapper::ADAPTIVE;
    for (const double tau : { 0.25, 0.5, 1.0, 2.0, 4.0 })
    {
      char label[64];
      std::snprintf(label, sizeof(label), "Adaptive tau %.2g px", tau);
      modes.push_back({ label, A, { 1, 1, 1 }, 0, tau, true });
    }
    modes.push_back({ "Adaptive tau 1 px, no skipping", A, { 1, 1, 1 }, 0, 1.0, false });
    modes.push_back(
      { "PerCell, no skipping", vtkCurvilinearSliceMapper::PER_CELL, { 1, 1, 1 }, 0, 1.0, false });
    int planes = 0;
    for (const Mode& m : modes)
    {
      slicer->SetMode(m.M);
      slicer->SetClusterSize(const_cast<int*>(m.Cluster));
      slicer->SetSubdivisionDepth(m.Depth);
      slicer->SetTau(m.Tau);
      slicer->SetEmptySpaceSkipping(m.Skipping);
      Row r{ data, kind, m.Label };
      r.Seconds = scene.Time(pixels);
      r.Triangles = slicer->GetLastTriangleCount();
      r.Error = Compare(pixels, reference);
      planes = std::max(planes, slicer->GetLastPlaneCount());
      rows.push_back(r);
      std::printf("%-22s %-13s %-30s %8.3f s  %9lld triangles  RMSE %6.2f  max %3d  PSNR %5.1f dB"
                  "  >2 levels %5.1f %%\n",
        data.c_str(), kind.c_str(), m.Label.c_str(), r.Seconds, r.Triangles, r.Error.Rmse,
        r.Error.Max, r.Error.Psnr, 100.0 * r.Error.Over2);
    }
    coverage = sparse ? coverage : cfstudy::Coverage(reference);
    Baselines(scene, data, kind, grid, texture, reference, planes, coverage, rows);
  }
}

bool Write(const std::string& dir, const std::vector<Row>& rows, int width)
{
  vtksys::SystemTools::MakeDirectory(dir);
  std::ofstream csv(dir + "/study.csv"), md(dir + "/study.md");
  csv << "data,texture,mode,frame_s,triangles,rmse,max,psnr_db,over2\n";
  md << "| data | texture | mode | frame (s) | triangles | RMSE | max | PSNR (dB) | > 2 levels |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows)
  {
    const bool ref = r.Mode.rfind("Reference", 0) == 0 || r.Error.Rmse < 0.0;
    csv << r.Data << "," << r.Texture << ",\"" << r.Mode << "\"," << r.Seconds << "," << r.Triangles
        << "," << r.Error.Rmse << "," << r.Error.Max << "," << r.Error.Psnr << "," << r.Error.Over2
        << "\n";
    char line[512];
    std::snprintf(line, sizeof(line), "| %s | %s | %s | %.3f | %lld | %s | %s | %s | %s |\n",
      r.Data.c_str(), r.Texture.c_str(), r.Mode.c_str(), r.Seconds, r.Triangles,
      ref ? "—" : std::to_string(r.Error.Rmse).substr(0, 5).c_str(),
      ref ? "—" : std::to_string(r.Error.Max).c_str(),
      ref ? "—" : std::to_string(r.Error.Psnr).substr(0, 4).c_str(),
      ref ? "—" : (std::to_string(100.0 * r.Error.Over2).substr(0, 4) + " %").c_str());
    md << line;
  }
  md << "\n(" << width << "x" << width << " pixels, parallel camera, median of " << TimedFrames
     << " frames after a warm-up.)\n";
  return bool(csv) && bool(md);
}
}

int main(int argc, char* argv[])
{
  curviflow::UseThreadedSMPBackend(); // (the library's default, reported below)
  const std::string dir = argc > 1 ? argv[1] : CURVIFLOW_DATA_DIR;
  const std::string out = argc > 2 ? argv[2] : "out/study";
  const int width = argc > 3 ? std::max(64, std::atoi(argv[3])) : DefaultWidth;
  std::setvbuf(stdout, nullptr, _IOLBF, 0); // each result as it comes
  std::vector<Row> rows;
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToPotentialCylinder();
  src->SetDimensions(33, 65, 17);
  src->Update();
  Study("synthetic O-grid", src->GetOutput(), width, rows);
  const struct
  {
    const char *Name, *Xyz, *Q;
  } sets[] = { { "blunt fin", "/bluntfin/bluntfinxyz.bin", "/bluntfin/bluntfinq.bin" },
    { "combustor", "/combustor/combxyz.bin", "/combustor/combq.bin" },
    { "LOX post", "/lox_post/postxyz.bin", "/lox_post/postq.bin" } };
  for (const auto& s : sets)
  {
    vtkSmartPointer<vtkStructuredGrid> grid = cfdata::ReadPlot3D(dir + s.Xyz, dir + s.Q);
    if (grid)
      Study(s.Name, grid, width, rows);
    else
      std::printf("%s: not found in %s, skipped\n", s.Name, dir.c_str());
  }
  if (!Write(out, rows, width))
  {
    std::fprintf(stderr, "cannot write %s/study.csv and study.md\n", out.c_str());
    return 1;
  }
  std::printf("wrote %s/study.csv and %s/study.md\n", out.c_str(), out.c_str());
  return 0;
}
