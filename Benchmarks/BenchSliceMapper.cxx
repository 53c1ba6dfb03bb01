// SPDX-License-Identifier: BSD-3-Clause
// Benchmark: frame time of vtkCurvilinearSliceMapper per mode on the blunt fin at 512x512
// (median of 7 frames after a warm-up, the camera turning 3 degrees per frame so that the
// slices are recomputed), against VTK's vtkProjectedTetrahedraMapper on the tetrahedralized
// grid (what a ParaView user's "Volume" representation does), in the same run.
//
//   xvfb-run -a build/bin/BenchSliceMapper [DATA_DIR]
#include "CurviFlowData.h"
#include "CurviFlowStudyScene.h"
#include "CurviFlowThreads.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkTextureAdvection.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkProjectedTetrahedraMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
double Median(std::vector<double> t)
{
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

/// Median frame time over 7 views; with @p slicer, also the median CPU geometry time.
double MedianFrame(vtkRenderWindow* win, vtkRenderer* ren,
  vtkCurvilinearSliceMapper* slicer = nullptr, double* geometry = nullptr)
{
  win->Render(); // warm-up: textures, shaders, geometry
  std::vector<double> t, g;
  for (int f = 0; f < 7; ++f)
  {
    ren->GetActiveCamera()->Azimuth(3.0);
    const auto t0 = std::chrono::steady_clock::now();
    win->Render();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (slicer)
      g.push_back(slicer->GetLastGeometryTime());
  }
  ren->GetActiveCamera()->Azimuth(-21.0); // every mode sees the same 7 views
  if (geometry)
    *geometry = g.empty() ? 0.0 : Median(g);
  return Median(t);
}

/// The slicing modes timed, in order.
struct Mode
{
  const char* label;
  int mode;
  int cluster[3];
  int depth;
  bool floatBlending;
  bool preIntegrate = true;
  bool shade = false;
};
constexpr int B = vtkCurvilinearSliceMapper::BOUNDARY_SUBDIVISION;
constexpr int P = vtkCurvilinearSliceMapper::PER_CELL;
const Mode modes[] = { { "PerCell", P, { 1, 1, 1 }, 0, true },
  { "PerCell, one sample per slice", P, { 1, 1, 1 }, 0, true, false },
  { "PerCell, shaded", P, { 1, 1, 1 }, 0, true, true, true },
  { "PerCell, 8-bit blending", vtkCurvilinearSliceMapper::PER_CELL, { 1, 1, 1 }, 0, false },
  { "Clustered 2x2x2", vtkCurvilinearSliceMapper::CLUSTERED, { 2, 2, 2 }, 0, true },
  { "Clustered 4x4x4", vtkCurvilinearSliceMapper::CLUSTERED, { 4, 4, 4 }, 0, true },
  { "Clustered 4x4x4, 8-bit blending", vtkCurvilinearSliceMapper::CLUSTERED, { 4, 4, 4 }, 0,
    false },
  { "Clustered 1x1x31 (paper)", vtkCurvilinearSliceMapper::CLUSTERED, { 1, 1, 31 }, 0, true },
  { "Adaptive tau 1 px", vtkCurvilinearSliceMapper::ADAPTIVE, { 1, 1, 1 }, 0, true },
  { "BoundarySubdivision depth 1", B, { 1, 1, 1 }, 1, true },
  { "BoundarySubdivision depth 2", B, { 1, 1, 1 }, 2, true },
  { "BoundarySubdivision depth 3", B, { 1, 1, 1 }, 3, true } };

/// A dye release (a box of dye, zero elsewhere): the frame time with empty-space skipping
/// and without, per cell, in 4x4x4 clusters and in adaptive clusters (tau 1 px).
void DyeRelease(vtkRenderWindow* win, vtkRenderer* ren, vtkCurvilinearSliceMapper* slicer,
  vtkTextureAdvection* adv)
{
  adv->SetInitialTexture(vtkTextureAdvection::DYE_BOX);
  adv->SetDyeBox(12.0, 20.0, 10.0, 18.0, 0.0, 10.0); // node units, by the wall
  adv->Update();
  slicer->SetPreIntegration(true);
  slicer->SetFloatingPointBlending(true);
  for (const cfstudy::Slicing& m : cfstudy::ThreeSlicings())
  {
    slicer->SetMode(m.Mode);
    slicer->SetClusterSize(const_cast<int*>(m.Cluster));
    double t[2];
    vtkIdType triangles[2], skipped = 0;
    for (int on = 1; on >= 0; --on)
    {
      slicer->SetEmptySpaceSkipping(on == 1);
      t[on] = MedianFrame(win, ren, slicer);
      triangles[on] = slicer->GetLastTriangleCount();
      skipped = on ? slicer->GetLastSkippedCells() : skipped;
    }
    std::printf("  dye release, %-21s %8.4f s/frame with empty-space skipping (%lld cells "
                "skipped, %lld triangles), %8.4f without (%lld): %.2fx\n",
      m.Label, t[1], static_cast<long long>(skipped), static_cast<long long>(triangles[1]), t[0],
      static_cast<long long>(triangles[0]), t[0] / t[1]);
  }
  slicer->EmptySpaceSkippingOn();
}

} // namespace

int main(int argc, char* argv[])
{
  curviflow::UseThreadedSMPBackend(); // (the library's default, reported below)
  const std::string dir = argc > 1 ? argv[1] : CURVIFLOW_DATA_DIR;
  std::string name;
  bool bluntFin = false;
  vtkSmartPointer<vtkStructuredGrid> grid = cfstudy::BluntFinOrOGrid(dir, name, bluntFin);
  if (bluntFin)
  {
    grid->GetPointData()->SetActiveScalars("Density");
  }
  vtkNew<vtkCToCSpaceResample> cs;
  cs->SetInputData(grid);
  cs->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputConnection(cs->GetOutputPort());
  adv->SetInitialTexture(vtkTextureAdvection::SPARSE_NOISE);
  adv->SetNumberOfSteps(10);
  adv->SetTimeStep(0.01);
  adv->Update();

  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.2, 0.3, 0.8);
  color->AddRGBPoint(1.0, 1.0, 0.9, 0.3);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(1.0, 0.6);
  vtkNew<vtkVolumeProperty> prop;
  prop->SetColor(color);
  prop->SetScalarOpacity(opacity);
  prop->SetInterpolationTypeToLinear();
  vtkNew<vtkVolume> volume;
  volume->SetProperty(prop);
  vtkNew<vtkRenderer> ren;
  ren->AddVolume(volume);
  vtkNew<vtkRenderWindow> win;
  win->SetSize(512, 512);
  win->AddRenderer(ren);

  std::printf("CurviFlow benchmark: frame time at 512x512, %s, median of 7 frames\n", name.c_str());
  vtkNew<vtkCurvilinearSliceMapper> slicer;
  slicer->SetInputData(grid);
  slicer->SetTextureConnection(adv->GetOutputPort());
  volume->SetMapper(slicer);
  ren->ResetCamera();
  ren->GetActiveCamera()->Elevation(30.0);
  std::vector<double> times;
  for (const Mode& m : modes)
  {
    slicer->SetMode(m.mode);
    slicer->SetClusterSize(const_cast<int*>(m.cluster));
    slicer->SetSubdivisionDepth(m.depth);
    slicer->SetFloatingPointBlending(m.floatBlending);
    slicer->SetPreIntegration(m.preIntegrate);
    prop->SetShade(m.shade);
    double geometry = 0.0;
    const double t = MedianFrame(win, ren, slicer, &geometry);
    times.push_back(t);
    std::printf("  %-34s %8.4f s/frame  %9lld triangles  (CPU slice geometry %.3f s)\n", m.label, t,
      static_cast<long long>(slicer->GetLastTriangleCount()), geometry);
  }
  prop->ShadeOff();
  std::printf("  pre-integration costs %.2fx one sample per slice; shading %.2fx unshaded\n",
    times[0] / times[1], times[2] / times[0]);

  DyeRelease(win, ren, slicer, adv);
  vtkNew<vtkDataSetTriangleFilter> tets;
  tets->SetInputData(grid);
  vtkNew<vtkProjectedTetrahedraMapper> pt;
  pt->SetInputConnection(tets->GetOutputPort());
  volume->SetMapper(pt);
  double range[2];
  grid->GetPointData()->GetScalars()->GetRange(range);
  color->RemoveAllPoints();
  color->AddRGBPoint(range[0], 0.2, 0.3, 0.8);
  color->AddRGBPoint(range[1], 1.0, 0.9, 0.3);
  opacity->RemoveAllPoints();
  opacity->AddPoint(range[0], 0.0);
  opacity->AddPoint(range[1], 0.6);
  const double tPT = MedianFrame(win, ren);
  std::printf("  %-34s %8.4f s/frame  (tetrahedralized: %lld tetrahedra)\n",
    "ProjectedTetrahedra (VTK)", tPT,
    static_cast<long long>(tets->GetOutput()->GetNumberOfCells()));
  for (std::size_t i = 0; i < times.size(); ++i)
  {
    std::printf(
      "  %-34s %6.2fx the projected-tetrahedra frame time\n", modes[i].label, times[i] / tPT);
  }
  return 0;
}
