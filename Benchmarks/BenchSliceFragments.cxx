// SPDX-License-Identifier: BSD-3-Clause
// Benchmark: what the slicer's fragment program costs, snippet by snippet (issue 30). The blunt
// fin (or, without ../shared/data, the synthetic O-grid) at WIDTHxWIDTH under the study's
// parallel view, with dense noise and with sparse noise spots (10 advection steps, one texel
// per node), per cell, in 4x4x4 clusters and in adaptive clusters (tau 1 px): the median frame
// time of the pipeline's default program (pre-integrated, shaded, floating-point
// accumulation), then with its snippets switched off one by one, against the frame of the same
// window with nothing to draw and the physical floor (as many quads as slices, one fetch and a
// blend per fragment: CurviFlowStudyBaselines.h), all in one run. With OUT_DIR each timed
// frame is written there as a PNG (to compare builds pixel for pixel); with MODE only the
// slicings whose label starts with it (PerCell, Clustered, Adaptive: e.g. to profile one).
//
//   xvfb-run -a build/bin/BenchSliceFragments [DATA_DIR [WIDTH [OUT_DIR|"" [MODE]]]]
#include "CurviFlowStudyBaselines.h"
#include "CurviFlowStudyScene.h"
#include "CurviFlowThreads.h"
#include "vtkCurvilinearSliceMapper.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
constexpr int DefaultWidth = 512;
constexpr double OpacityUnitFraction = 0.02; ///< of the bounds' diagonal (as the study)

/// One program: which snippets are on.
struct Variant
{
  const char* Label;
  bool PreIntegration, Shade, FloatBlending;
};
const Variant Variants[] = { { "default (pre-integrated, shaded)", true, true, true },
  { "unshaded", true, false, true }, { "one sample per slice, shaded", false, true, true },
  { "one sample per slice, unshaded", false, false, true },
  { "one sample per slice, unshaded, 8-bit", false, false, false } };

void WritePNG(const std::string& path, const std::vector<unsigned char>& rgb, int width)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, width, 1);
  vtkNew<vtkUnsignedCharArray> pixels;
  pixels->SetNumberOfComponents(3);
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(width) * width);
  std::copy(rgb.begin(), rgb.end(), pixels->GetPointer(0));
  image->GetPointData()->SetScalars(pixels);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path.c_str());
  writer->Write();
}

} // namespace

int main(int argc, char* argv[])
{
  curviflow::UseThreadedSMPBackend();
  const std::string dir = argc > 1 ? argv[1] : CURVIFLOW_DATA_DIR;
  const int width = argc > 2 ? std::atoi(argv[2]) : DefaultWidth;
  const std::string out = argc > 3 ? argv[3] : "";
  const std::string only = argc > 4 ? argv[4] : "";
  if (width < 16 || width > 8192)
  {
    std::fprintf(stderr, "BenchSliceFragments: WIDTH must be 16 to 8192, not %s\n", argv[2]);
    return 1;
  }
  std::string name;
  bool bluntFin = false;
  vtkSmartPointer<vtkStructuredGrid> grid = cfstudy::BluntFinOrOGrid(dir, name, bluntFin);
  cfstudy::Scene scene(width);
  vtkNew<vtkCurvilinearSliceMapper> slicer;
  slicer->SetInputData(grid);
  scene.Volume->SetMapper(slicer);
  scene.Property->SetAmbient(0.35);
  scene.Property->SetDiffuse(0.75);
  scene.Property->SetSpecular(0.25);
  scene.ParallelView(grid->GetBounds(), OpacityUnitFraction);
  std::printf("CurviFlow benchmark: the slice program's snippets, %s, %dx%d, median of %d "
              "frames after a warm-up\n",
    name.c_str(), width, width, cfstudy::TimedFrames);
  std::vector<unsigned char> rgb;
  double coverage = 0.0; // (the grid's share of the pixels: from the dense noise's frames)
  for (const bool sparse : { false, true })
  {
    vtkSmartPointer<vtkImageData> texture = cfstudy::NoiseTexture(grid, sparse);
    slicer->SetTextureData(texture);
    const char* tname = sparse ? "sparse spots" : "dense noise";
    scene.Volume->VisibilityOff();
    const double empty = scene.Time(rgb);
    scene.Volume->VisibilityOn();
    for (const cfstudy::Slicing& s : cfstudy::ThreeSlicings())
    {
      if (std::string(s.Label).rfind(only, 0) != 0)
        continue;
      slicer->SetMode(s.Mode);
      slicer->SetClusterSize(const_cast<int*>(s.Cluster));
      for (const Variant& v : Variants)
      {
        if (sparse && v.PreIntegration != v.Shade)
          continue; // (the sparse texture: the default and the study's classification)
        slicer->SetPreIntegration(v.PreIntegration);
        slicer->SetFloatingPointBlending(v.FloatBlending);
        scene.Property->SetShade(v.Shade);
        const double t = scene.Time(rgb);
        coverage = sparse ? coverage : std::max(coverage, cfstudy::Coverage(rgb));
        std::printf("  %-12s %-18s %-40s %8.4f s/frame  %9lld triangles  (CPU geometry %.3f s)\n",
          tname, s.Label, v.Label, t, static_cast<long long>(slicer->GetLastTriangleCount()),
          slicer->GetLastGeometryTime());
        if (!out.empty())
          WritePNG(out + "/" + std::to_string(&s - cfstudy::ThreeSlicings()) + "-" +
              std::to_string(&v - Variants) + (sparse ? "-sparse" : "-dense") + ".png",
            rgb, width);
      }
    }
    const int planes = slicer->GetLastPlaneCount();
    const double floor = cfstudy::PhysicalFloor(vtkOpenGLRenderWindow::SafeDownCast(scene.Window),
      texture, planes, coverage, cfstudy::TimedFrames);
    std::printf("  %-12s %-59s %8.4f s/frame\n", tname, "the window with nothing to draw", empty);
    std::printf("  %-12s Physical floor (%d quads, 1 fetch, %.0f %% of the pixels) %8.4f s/frame\n",
      tname, planes, 100.0 * coverage, floor);
  }
  return 0;
}
