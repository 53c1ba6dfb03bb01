// SPDX-License-Identifier: BSD-3-Clause
// curviflow-render: the main job. Reads a curvilinear data set (PLOT3D xyz + q with
// auto-detection, or a .vts file) -- or, with no data argument, the embedded synthetic case --
// and runs P-Space -> C-Space resampling, texture advection and viewport-aligned slicing
// offscreen, writing a PNG (or, with --frames, a PNG sequence of the moving flow) and a report.
#include "CurviFlowExampleIO.h"
#include "CurviFlowPipelineDefaults.h"
#include "CurviFlowPipelineReport.h"
#include "CurviFlowRenderOptions.h"
#include "CurviFlowRenderOutput.h"
#include "CurviFlowRenderTextures.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurviFlowGPUContext.h"
#include "vtkCurviFlowPipeline.h"
#include "vtkCurviFlowReader.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkOpenGLTextureAdvection.h"

#include "vtkCellArray.h"
#include "vtkExecutive.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using cfrender::Options;

/// What is rendered: one grid, or several blocks of a PLOT3D file.
struct Input
{
  std::string Label;
  /// The grid (with several blocks: the first, for the defaults).
  vtkSmartPointer<vtkStructuredGrid> Grid;
  /// Several blocks go to the mapper together (global planes, one picture); they are
  /// resampled with central differences across their interfaces and advected as one field
  /// (vtkTextureAdvection's BlocksAsOneField); a rake seeds in every block it crosses.
  /// nullptr for one grid.
  vtkSmartPointer<vtkMultiBlockDataSet> Multi;
  /// The reader of a time series (two or more steps), whose connection the pipeline takes so
  /// that it can request each stored time; nullptr otherwise.
  vtkSmartPointer<vtkCurviFlowReader> Series;

  vtkDataObject* DataObject() const
  {
    return this->Multi ? static_cast<vtkDataObject*>(this->Multi) : this->Grid.GetPointer();
  }
};

/// The embedded default: potential flow around a circular cylinder on a 33x97x9 O-grid.
vtkSmartPointer<vtkStructuredGrid> EmbeddedGrid()
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToPotentialCylinder();
  src->SetInnerRadius(0.5);
  src->SetOuterRadius(2.5);
  src->SetHeight(1.0);
  src->SetDimensions(33, 97, 9);
  src->Update();
  return src->GetOutput();
}

/**
 * Reads the data the options name, or the embedded default (which brings a default rake into
 * @p o unless a rake or a dye box is given). False when the program ends here, with
 * @p exitCode.
 */
bool LoadInput(Options& o, Input& in, int& exitCode)
{
  if (!o.Xyz.empty() || !o.Vts.empty())
  {
    in.Label = o.Xyz.empty() ? o.Vts : o.Xyz;
    vtkNew<vtkCurviFlowReader> reader;
    reader->SetFileName(in.Label.c_str());
    reader->SetQFileName(o.Xyz.empty() ? "" : o.Q.c_str());
    for (const std::string& q : o.MoreQ)
      reader->AddQFileName(q.c_str());
    reader->SetVectorsName(o.Array.c_str());
    reader->SetBlocks(o.Blocks);
    if (!reader->GetExecutive()->Update())
    {
      std::cerr << reader->GetLastError() << "\n";
      exitCode = 1;
      return false;
    }
    if (reader->GetNumberOfTimeSteps() >= 2)
      in.Series = reader;
    vtkMultiBlockDataSet* blocks = reader->GetOutput();
    in.Grid = vtkStructuredGrid::SafeDownCast(blocks->GetBlock(0)); // (for the defaults below)
    in.Multi = blocks->GetNumberOfBlocks() > 1 ? blocks : nullptr;
  }
  if (o.ColorArray.empty() && !(o.Xyz.empty() && o.Vts.empty()))
  {
    o.ColorArray = o.Array.empty() ? "Velocity" : o.Array; // the speed, with a legend
  }
  if (o.ColorArray == "dye")
  {
    o.ColorArray.clear(); // colour by the texture's value
  }
  if (o.Xyz.empty() && o.Vts.empty())
  {
    in.Grid = EmbeddedGrid();
    in.Label = "embedded default: potential flow around a circular cylinder on a 33x97x9 O-grid";
    if (!o.Rake && !o.DyeBox)
    {
      // A rake of dye upstream of the cylinder, across the flow.
      o.Rake = true;
      const double pts[6] = { -2.0, -1.4, 0.5, -2.0, 1.4, 0.5 };
      std::copy(pts, pts + 6, o.RakePoints);
    }
  }
  if (!in.Grid || in.Grid->GetNumberOfPoints() == 0)
  {
    std::cerr << "could not read a structured grid from " << in.Label << "\n";
    exitCode = 1;
    return false;
  }
  return true;
}

/// The window: offscreen, or with --interactive on the screen with @p iren initialised on it
/// (before the advection first makes its context current). False, said, when there is no
/// display to render to (VTK's X window would abort the process).
bool PrepareWindow(
  const Options& o, vtkRenderer* ren, vtkRenderWindow* win, vtkRenderWindowInteractor* iren)
{
  if (!vtkCurviFlowGPUContext::HoldDisplay())
  {
    std::cerr << "curviflow-render: no display to render to: "
              << vtkCurviFlowGPUContext::GetDisplayStatus() << "\n";
    return false;
  }
  win->SetOffScreenRendering(o.Interactive ? 0 : 1);
  win->SetSize(o.Size[0], o.Size[1]);
  win->AddRenderer(ren);
  if (o.Interactive)
  {
    win->SetWindowName("CurviFlow");
    iren->SetRenderWindow(win);
    iren->Initialize();
  }
  return true;
}

/// Dye seeds along the rake: separate points (vertices, not a line: a line would be sampled
/// densely into one sheet of dye), each leaving its own streak.
vtkSmartPointer<vtkPolyData> RakeSeeds(const Options& o)
{
  const double* r = o.RakePoints;
  vtkNew<vtkPoints> p;
  vtkNew<vtkCellArray> v;
  for (int s = 0; s < o.RakeSeeds; ++s)
  {
    const double w = o.RakeSeeds > 1 ? s / (o.RakeSeeds - 1.0) : 0.5;
    p->InsertNextPoint(
      r[0] + w * (r[3] - r[0]), r[1] + w * (r[4] - r[1]), r[2] + w * (r[5] - r[2]));
    const vtkIdType id = s;
    v->InsertNextCell(1, &id);
  }
  auto seeds = vtkSmartPointer<vtkPolyData>::New();
  seeds->SetPoints(p);
  seeds->SetVerts(v);
  return seeds;
}

/// The options onto the pipeline (what they leave unset keeps the pipeline's defaults).
void Configure(vtkCurviFlowPipeline* p, const Options& o)
{
  p->SetVectorsName(o.Array);
  p->SetColorArrayName(o.ColorArray);
  if (o.Rake)
  {
    p->SetInitialTexture(vtkTextureAdvection::DYE_SEEDS);
    p->SetSeedData(RakeSeeds(o));
  }
  else if (o.DyeBox)
  {
    p->SetInitialTexture(vtkTextureAdvection::DYE_BOX);
    p->SetDyeBox(const_cast<double*>(o.Box));
  }
  p->SetSeedRegion(!o.SeedEverywhere);
  p->SetSpotDensity(o.Spots);
  p->SetDyeRadius(o.DyeRadius);
  p->SetScheme(o.Scheme == "semilagrangian" ? vtkTextureAdvection::SEMI_LAGRANGIAN
      : o.Scheme == "maccormack"            ? vtkTextureAdvection::MACCORMACK
      : o.Scheme == "levelset"              ? vtkTextureAdvection::LEVEL_SET
                                            : -1);
  p->SetInjectionPulse(o.Pulse);
  p->SetAnimated(o.Frames > 0 || o.Interactive);
  p->SetNumberOfSteps(o.Steps);
  p->SetBodyLengthsPerStep(o.DtBodies);
  p->SetTrailBodyLengths(o.TrailBodies);
  p->SetBackend(o.Backend == "cpu" ? vtkCurviFlowPipeline::CPU
      : o.Backend == "gpu"         ? vtkCurviFlowPipeline::GPU
                                   : vtkCurviFlowPipeline::AUTOMATIC);
  p->SetSamplingFactor(o.FactorGiven ? o.Factor : 0.0);
  p->SetPixelsPerTexel(o.PixelsPerTexel);
  p->SetMemoryBudget(o.MemoryBudget);
  p->SetTimeBudget(o.TimeBudget);
  p->SetPlannedFrameSteps(std::max(o.Frames - 1, 0) * o.PerFrame);
  if (o.Interactive) // (its frames keep their rate: the advection's share of a frame)
  {
    p->SetFrameTimeBudget(curviflow::defaults::InteractiveAdvectionShare /
      curviflow::defaults::InteractiveFramesPerSecond);
    p->SetFrameSteps(o.PerFrame);
  }
  p->SetUseSeriesTimeRange(!o.TimeGiven);
  p->SetTimeRange(const_cast<double*>(o.Time));
  p->SetSlicesPerDiagonal(o.Samples);
  p->SetShade(o.Shade);
  p->SetPreIntegration(o.PreIntegration);
  p->SetFocus(o.Focus == "q"   ? vtkCurviFlowPipeline::Q_CRITERION
      : o.Focus == "vorticity" ? vtkCurviFlowPipeline::VORTICITY
                               : vtkCurviFlowPipeline::NO_FOCUS);
  p->SetPalette(o.Context.Palette);
  p->SetSliceMode(o.Mode == "clustered" ? vtkCurvilinearSliceMapper::CLUSTERED
      : o.Mode == "reference"           ? vtkCurvilinearSliceMapper::REFERENCE
      : o.Mode == "adaptive"            ? vtkCurvilinearSliceMapper::ADAPTIVE
      : o.Mode == "boundary"            ? vtkCurvilinearSliceMapper::BOUNDARY_SUBDIVISION
                                        : vtkCurvilinearSliceMapper::PER_CELL);
  p->SetClusterSize(const_cast<int*>(o.Cluster));
  vtkCurvilinearSliceMapper* m = p->GetMapper();
  m->SetTau(o.Tau);
  m->SetFrameTimeTarget(o.FrameTime);
  m->SetSubdivisionDepth(o.Depth);
  m->SetUseJittering(o.Jitter);
}

/// What the program adds to the pipeline's report.
struct RunSummary
{
  std::string Label; ///< the input
  curviflow::ContextReport Context;
  double WallViewShare = 0.0; ///< the walls' projected area in the view / their largest
  /// Wall-clock seconds: the context (walls, outline), the first frame, all frames.
  double ContextSeconds = 0.0, FirstFrame = 0.0, AllFrames = 0.0;
  int InteractiveFrames = -1;    ///< drawn in the --interactive window (-1: none)
  double InteractiveTau = 0.0;   ///< the level of detail's τ in its last frame (0: none)
  bool InteractivePlain = false; ///< its last frame drawn plain (no shading, pre-integration)
  std::vector<std::string> Written;
};

/// The report: the input, the pipeline's lines, the context, the timings and the files.
std::string Report(const Options& o, const RunSummary& run, vtkCurviFlowPipeline* pipeline)
{
  const curviflow::PipelineReport& p = pipeline->GetReport();
  std::ostringstream r;
  r << "CurviFlow render\n"
    << "input:            " << run.Label << "\n"
    << p.Text() << "context:          " << run.Context.Summary();
  if (run.WallViewShare > 0.0)
    r << "; the view shows the walls at " << int(100.0 * run.WallViewShare + 0.5)
      << " % of their largest projected area, the mean flow across the screen";
  r << "\n"
    << "timings (s):      resample " << p.ResampleSeconds << ", sizing " << p.SizingSeconds
    << ", advection " << p.AdvectionSeconds << ", walls and outline " << run.ContextSeconds
    << ", first frame " << run.FirstFrame << " (slice geometry " << p.GeometrySeconds
    << "), all frames " << run.AllFrames << "\n";
  if (run.InteractiveFrames >= 0)
  {
    r << "interactive:      " << run.InteractiveFrames << " frames drawn";
    if (run.InteractiveTau > 0.0)
      r << ", the last as adaptive clusters of tau " << run.InteractiveTau << " px"
        << (run.InteractivePlain ? ", plain (no shading, no pre-integration)" : "")
        << " (the level of detail for " << curviflow::defaults::InteractiveFramesPerSecond
        << " frames a second)";
    r << "\n";
  }
  r << "wrote:            ";
  for (const auto& w : run.Written)
    r << w << " ";
  r << o.Out << "/render-report.txt\n";
  return r.str();
}

} // namespace

int main(int argc, char* argv[])
{
  cfexample::HandleInterrupts(); // (SIGINT, SIGTERM: no partial file left under a final name)
  Options o;
  Input in;
  int exitCode = 0;
  if (!cfrender::ParseOptions(argc, argv, o, exitCode) || !LoadInput(o, in, exitCode))
  {
    return exitCode;
  }
  vtkNew<cfexample::ProgressPrinter> progress;
  RunSummary run;
  run.Label = in.Label;
  vtkNew<vtkTimerLog> clock;
  vtkNew<vtkRenderer> ren;
  vtkNew<vtkRenderWindow> win;
  vtkNew<vtkRenderWindowInteractor> iren;
  if (!PrepareWindow(o, ren, win, iren))
  {
    return 1;
  }
  vtkNew<vtkCurviFlowPipeline> pipeline;
  if (in.Series)
    pipeline->SetInputConnection(in.Series->GetOutputPort()); // (time requests reach the reader)
  else
    pipeline->SetInputData(in.DataObject());
  pipeline->SetRenderer(ren);
  pipeline->GetResample()->AddObserver(vtkCommand::ProgressEvent, progress);
  pipeline->GetAdvection()->AddObserver(vtkCommand::ProgressEvent, progress);
  Configure(pipeline, o);
  if (in.Series)
    pipeline->SetAdvectionTime(cfrender::SeriesFrameTime(in.Series->GetTimeSteps(), o, 0));

  // The body, the outline and the camera first: the texture's size follows the view.
  clock->StartTimer();
  if (!pipeline->AddContext(ren, o.Context, run.Context))
  {
    return 1;
  }
  run.WallViewShare = pipeline->FrameCamera(ren, run.Context, o.Camera);
  clock->StopTimer();
  run.ContextSeconds = clock->GetElapsedTime();

  // P-Space -> C-Space at the size the screen resolves, seeding, advection.
  if (!pipeline->Update())
  {
    return 1;
  }

  // The picture: the dense texture with a legend, in the context drawn above.
  ren->AddVolume(pipeline->GetVolume());
  pipeline->AddLegend(ren);
  ren->ResetCameraClippingRange();
  clock->StartTimer();
  win->Render();
  clock->StopTimer();
  run.FirstFrame = clock->GetElapsedTime();
  if (o.Frames == 0 && !o.Interactive)
    pipeline->SettleFrameTime(win);
  clock->StartTimer();
  run.Written = cfrender::WriteOutputs(win, pipeline, o);
  if (!run.Written.empty() && !o.SaveTextures.empty())
  {
    const std::vector<std::string> saved =
      cfrender::SaveTextures(pipeline->GetResample()->GetOutputDataObject(0),
        pipeline->GetMapper()->GetInputDataObject(1, 0), in.DataObject(), o.SaveTextures);
    if (saved.empty())
      run.Written.clear(); // (the reason was printed)
    else
      run.Written.insert(run.Written.end(), saved.begin(), saved.end());
  }
  clock->StopTimer();
  run.AllFrames = clock->GetElapsedTime();
  if (!run.Written.empty() && o.Interactive)
  {
    run.InteractiveFrames = cfrender::RunInteractive(iren, win, pipeline, o);
    vtkCurvilinearSliceMapper* m = pipeline->GetMapper();
    run.InteractiveTau = m->GetLastInteractive() ? m->GetLastTau() : 0.0;
    run.InteractivePlain = m->GetLastInteractive() && m->GetLastPlain();
    // (Closed by --exit-after, the window still holds its last frame: kept, as it showed.)
    const std::string last = o.Out + "/interactive-last.png";
    if (o.ExitAfter > 0.0 && cfrender::SavePNG(win, last))
      run.Written.push_back(last);
  }
  // (When nothing was written, the reason was printed.)
  return !run.Written.empty() &&
      cfexample::WriteReport(Report(o, run, pipeline), o.Out + "/render-report.txt")
    ? 0
    : 1;
}
