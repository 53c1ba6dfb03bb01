// SPDX-License-Identifier: BSD-3-Clause
// vtkCurviFlowPipeline, the object behind every front end, on the CPU backend (no context):
// - its texture equals a hand-wired resample -> seed region -> advection with the same settings
//   (max |difference| 0), and its defaults are the project's: DefaultRunSteps steps that carry
//   the dye DefaultRunBodies body lengths, trails of DefaultTrailBodies;
// - an Update without changes re-executes nothing (the advection's output is the same object
//   at the same modification time), so a representation may call it before every render;
// - Advance on the CPU runs the advection that many steps longer, and the next Update starts
//   over (AdvancedSteps 0);
// - sized from the screen (SamplingFactor 0, a renderer), the texture is kept while the view's
//   factors stay within defaults::ResizeRatio (an Update after a small zoom re-executes
//   nothing) and sized again beyond it (a larger zoom gives more texels, without measuring);
// - within a time budget, the texture follows the nominal rule (CheckTimeRule): the same size
//   every time, texels growing as the budget^(3/4);
// - the report says what it chose (texture dims = grid dims at factor 1, the seeds' region);
// - the bad inputs fail with a message: no input, a colour array the grid lacks, seeds outside
//   the grid, a factor over the memory budget, a grid without volume.
#include "CurviFlowPipelineDefaults.h"
#include "CurviFlowPipelineReport.h"
#include "CurviFlowSeedRegion.h"
#include "CurviFlowTestMacros.h"
#include "CurviFlowTextureBudget.h"
#include "CurviFlowTextureCompare.h"
#include "FlowScaleKernel.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurviFlowGPUContext.h"
#include "vtkCurviFlowPipeline.h"
#include "vtkCurviFlowSeedRegionStage.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkOpenGLTextureAdvection.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

namespace
{
/// A pipeline on @p grid on the CPU backend at one texel per node, with @p steps steps.
void CPUPipeline(vtkCurviFlowPipeline* p, vtkStructuredGrid* grid, int steps)
{
  p->SetInputData(grid);
  p->SetBackend(vtkCurviFlowPipeline::CPU);
  p->SetSamplingFactor(1.0);
  p->SetNumberOfSteps(steps);
}

/// Texels of @p p's texture.
long long Texels(vtkCurviFlowPipeline* p)
{
  auto* image = vtkImageData::SafeDownCast(p->GetAdvection()->GetOutputDataObject(0));
  return image ? image->GetNumberOfPoints() : 0;
}

/// The texture from the screen, kept for small view changes, sized again for large ones.
int CheckScreenSizing(vtkStructuredGrid* grid)
{
  vtkNew<vtkRenderWindow> window; // (no context: nothing is rendered)
  window->SetSize(120, 80);
  vtkNew<vtkRenderer> ren;
  window->AddRenderer(ren);
  ren->ResetCamera(grid->GetBounds());
  ren->GetActiveCamera()->Zoom(1.5);
  vtkNew<vtkCurviFlowPipeline> p;
  CPUPipeline(p, grid, 2);
  p->SetSamplingFactor(0.0);
  p->SetTimeBudget(0.0);
  p->SetRenderer(ren);
  CF_CHECK_MSG(p->Update(), p->GetLastError());
  const long long first = Texels(p);
  vtkDataObject* texture = p->GetAdvection()->GetOutputDataObject(0);
  const vtkMTimeType time = texture->GetMTime();
  ren->GetActiveCamera()->Zoom(1.2); // (within the resize ratio: kept)
  CF_CHECK(p->Update() && p->GetAdvection()->GetOutputDataObject(0)->GetMTime() == time);
  ren->GetActiveCamera()->Zoom(2.0); // (2.4 times the kept view: sized again)
  CF_CHECK(p->Update());
  std::cout << "texels from the screen: " << first << ", after a 2.4x zoom " << Texels(p) << "\n";
  CF_CHECK(Texels(p) > 2 * first && curviflow::defaults::ResizeRatio < 2.4);
  return EXIT_SUCCESS;
}

/// A texture sized from a 480 x 320 view of @p grid within @p budget seconds of @p steps CPU
/// steps (and @p frame seconds a frame of 8 steps); its texels and the nominal cost it used.
struct Sized
{
  long long Texels = -1;
  curviflow::StepCost Cost;
  std::string Report;
};
Sized TimeBudgetTexels(vtkStructuredGrid* grid, double budget, int steps, double frame = 0.0)
{
  vtkNew<vtkRenderWindow> window; // (no context: nothing is rendered)
  window->SetSize(480, 320);
  vtkNew<vtkRenderer> ren;
  window->AddRenderer(ren);
  ren->ResetCamera(grid->GetBounds());
  vtkNew<vtkCurviFlowPipeline> p;
  CPUPipeline(p, grid, steps);
  p->SetSamplingFactor(0.0);
  p->SetTimeBudget(budget);
  p->SetFrameTimeBudget(frame);
  p->SetFrameSteps(8);
  p->SetRenderer(ren);
  Sized s;
  if (!p->Update())
    return s;
  s.Report = p->GetReportText();
  s.Cost = p->GetReport().Sizing.Cost;
  s.Texels = Texels(p);
  return s;
}

/**
 * The time budget's rule (CurviFlowTextureBudget.h): a nominal cost per sub-step, back-trace
 * and thread, no timing: the same sizing every time. The CPU path traces its departure points
 * once and looks them up every step. The texture is the largest whose nominal run fits the
 * budget's planned share (0.8), and with a frame budget whose frame of steps fits too;
 * software rasterisers by their name.
 */
int CheckTimeRule(vtkStructuredGrid* grid)
{
  using curviflow::CostBackend;
  using curviflow::NominalStepCost;
  const curviflow::StepCost cpu = NominalStepCost(CostBackend::CPU, 2, 3.0, 2);
  const curviflow::StepCost cpu1 = NominalStepCost(CostBackend::CPU, 1, 3.0, 2);
  const curviflow::StepCost hw = NominalStepCost(CostBackend::HardwareGPU, 16, 3.0, 2);
  const curviflow::StepCost hw1 = NominalStepCost(CostBackend::HardwareGPU, 1, 3.0, 2);
  CF_CHECK(std::abs(cpu1.TexelSeconds - 2.0 * cpu.TexelSeconds) < 1e-20 && cpu.PassSeconds == 0.0);
  CF_CHECK(hw.TexelSeconds == hw1.TexelSeconds && hw.TexelSeconds < cpu.TexelSeconds);
  CF_CHECK(NominalStepCost(CostBackend::SoftwareGPU, 2, 3.0, 2).PassSeconds > 0.0);
  // Departure points: three traces once (two and the statistics), three lookup passes a step.
  const curviflow::StepCost looked = NominalStepCost(CostBackend::CPU, 2, 3.0, 2, true);
  CF_CHECK(looked.TexelSeconds == 0.0 && looked.LookupSeconds > 0.0);
  CF_CHECK(std::abs(looked.SetupSeconds - 1.5 * cpu.TexelSeconds) < 1e-20);
  CF_CHECK(std::abs(looked.RunSeconds(1e5, 20) -
             1e5 * (looked.SetupSeconds + 20 * looked.LookupSeconds)) < 1e-12);
  CF_CHECK(NominalStepCost(CostBackend::SoftwareGPU, 2, 3.0, 2, true).SetupSeconds == 0.0);
  CF_CHECK(vtkCurviFlowGPUContext::IsSoftwareRendererName("llvmpipe (LLVM 15.0.6, 256 bits)"));
  CF_CHECK(vtkCurviFlowGPUContext::IsSoftwareRendererName("Gallium 0.4 on softpipe"));
  CF_CHECK(!vtkCurviFlowGPUContext::IsSoftwareRendererName("NVIDIA H100 PCIe/PCIe/SSE2"));
  CF_CHECK(!vtkCurviFlowGPUContext::IsSoftwareRendererName("AMD Radeon RX 7900 XTX"));
  const Sized small = TimeBudgetTexels(grid, 0.04, 40);
  const Sized again = TimeBudgetTexels(grid, 0.04, 40);
  const Sized large = TimeBudgetTexels(grid, 0.32, 40);
  const Sized framed = TimeBudgetTexels(grid, 0.32, 40, 0.005);
  std::cout << "texels within 0.04 s: " << small.Texels << " (again " << again.Texels
            << "), within 0.32 s " << large.Texels << ", and 5 ms a frame of 8 steps "
            << framed.Texels << "\n";
  CF_CHECK(small.Texels > 0 && again.Texels == small.Texels && small.Report == again.Report);
  CF_CHECK(
    small.Report.find("scaled down to the time budget (0.04 s at a nominal") != std::string::npos);
  CF_CHECK(small.Report.find("traced once (the departure points") != std::string::npos);
  CF_CHECK(large.Report.find("scaled down to the time budget") != std::string::npos);
  // The planned share of the budget, nominally; the sizer rounds each axis to whole texels.
  for (const Sized* s : { &small, &large, &framed })
  {
    const double run = s->Cost.RunSeconds(double(s->Texels), 40);
    const double budget = 0.8 * (s == &small ? 0.04 : 0.32);
    CF_CHECK_MSG(run <= 1.02 * budget && (s == &framed || run >= 0.5 * budget),
      s->Texels << " texels: nominally " << run << " s");
  }
  CF_CHECK(large.Texels > 4 * small.Texels && framed.Texels < large.Texels / 2);
  const double frame = framed.Cost.RunSeconds(double(framed.Texels), 8, false);
  CF_CHECK_MSG(frame <= 1.02 * 0.8 * 0.005 && frame >= 0.5 * 0.8 * 0.005, frame << " s a frame");
  return EXIT_SUCCESS;
}

/// True when the last error of @p p contains @p text.
bool Says(vtkCurviFlowPipeline* p, const char* text)
{
  const bool says = std::string(p->GetLastError()).find(text) != std::string::npos;
  if (!says)
    std::cerr << "expected '" << text << "', the error was '" << p->GetLastError() << "'\n";
  return says;
}
} // namespace

int TestCurviFlowPipeline(int, char*[])
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToPotentialCylinder();
  src->SetDimensions(17, 33, 5);
  src->Update();
  vtkStructuredGrid* grid = src->GetOutput();
  constexpr int Steps = 12;

  vtkNew<vtkCurviFlowPipeline> pipeline;
  CPUPipeline(pipeline, grid, Steps);
  CF_CHECK_MSG(pipeline->Update(), pipeline->GetLastError());

  // The same stages wired by hand with the pipeline's settings.
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputData(grid);
  vtkNew<vtkCurviFlowSeedRegionStage> seeding;
  seeding->SetInputConnection(cspace->GetOutputPort());
  seeding->SetGridData(grid);
  seeding->SetVelocityArray("Velocity");
  vtkNew<vtkOpenGLTextureAdvection> adv;
  adv->SetInputConnection(seeding->GetOutputPort());
  adv->SetGridData(grid);
  adv->SetBackend(vtkOpenGLTextureAdvection::CPU);
  adv->UseFlowTermDefaults();
  adv->SetNumberOfSteps(Steps);
  adv->ContinuousInjectionOn();
  adv->SetAttenuation(0.0);
  adv->SetScheme(vtkTextureAdvection::MACCORMACK);
  adv->SetInitialTexture(vtkTextureAdvection::SPARSE_NOISE);
  adv->SetSpotDensity(pipeline->GetSpotDensity());
  adv->SetSeedRegionArrayName(curviflow::SeedRegionName);
  adv->Update();
  auto* mine = vtkImageData::SafeDownCast(pipeline->GetAdvection()->GetOutputDataObject(0));
  const double diff = cftest::MaxTextureDifference(mine, adv->GetOutput());
  CF_CHECK_MSG(diff == 0.0, "the pipeline's texture differs from the hand-wired one by " << diff);

  // The defaults in the flow's terms, and the report.
  const curviflow::PipelineReport& r = pipeline->GetReport();
  const double bodies = r.Steps * r.Dt * r.ReferenceSpeed / r.BodyLength;
  CF_CHECK_MSG(r.Steps == Steps && r.Backend == "CPU", r.Steps << " steps on the " << r.Backend);
  CF_CHECK_MSG(std::abs(bodies - Steps * curviflow::DefaultBodyLengthsPerStep) < 1e-9,
    "the run carries the dye " << bodies << " body lengths");
  CF_CHECK(r.TrailBodies == curviflow::DefaultTrailBodies && r.Attenuation > 0.0);
  CF_CHECK(r.TextureDims[0] == 17 && r.TextureDims[1] == 33 && r.TextureDims[2] == 5);
  CF_CHECK(r.SeedRegion && r.Seeds.Texels == 17 * 33 * 5);
  CF_CHECK(pipeline->GetReportText().find("seeds:") != std::string::npos);
  vtkNew<vtkCurviFlowPipeline> defaults;
  CF_CHECK(defaults->GetNumberOfSteps() == curviflow::DefaultRunSteps &&
    defaults->GetTrailBodyLengths() == curviflow::DefaultTrailBodies);

  CF_CHECK(CheckScreenSizing(grid) == EXIT_SUCCESS);
  CF_CHECK(CheckTimeRule(grid) == EXIT_SUCCESS);

  // An Update without changes re-executes nothing; Advance on the CPU continues the run (its
  // new steps only): the texture of the hand-wired filter run that many steps longer.
  vtkDataObject* before = pipeline->GetAdvection()->GetOutputDataObject(0);
  const vtkMTimeType time = before->GetMTime();
  CF_CHECK(pipeline->Update());
  CF_CHECK(
    pipeline->GetAdvection()->GetOutputDataObject(0) == before && before->GetMTime() == time);
  vtkOpenGLTextureAdvection* own = pipeline->GetAdvection();
  CF_CHECK(!pipeline->AnimatesOnGPU() && pipeline->Animates() && pipeline->Advance(5));
  CF_CHECK(pipeline->GetAdvancedSteps() == 5 && pipeline->Update());
  CF_CHECK_MSG(pipeline->GetAdvancedSteps() == 5 && own->GetLastContinued() &&
      own->GetLastNumberOfSteps() == Steps + 5 && own->GetNumberOfSteps() == Steps,
    own->GetLastNumberOfSteps() << " steps, continued " << own->GetLastContinued());
  CF_CHECK(pipeline->Advance(3) && pipeline->Update() && own->GetLastContinued() &&
    own->GetLastNumberOfSteps() == Steps + 8 && pipeline->GetAdvancedSteps() == 8);
  const vtkMTimeType advanced = own->GetOutputDataObject(0)->GetMTime();
  CF_CHECK(pipeline->Update() && own->GetOutputDataObject(0)->GetMTime() == advanced);
  adv->SetNumberOfSteps(Steps + 8);
  adv->Update();
  const double later = cftest::MaxTextureDifference(
    vtkImageData::SafeDownCast(own->GetOutputDataObject(0)), adv->GetOutput());
  CF_CHECK_MSG(later == 0.0, "the advanced texture differs from the hand-wired one by " << later);
  // A changed setting starts over at NumberOfSteps.
  pipeline->SetSpotDensity(2.0 * pipeline->GetSpotDensity());
  CF_CHECK(pipeline->Update() && !own->GetLastContinued() && own->GetLastNumberOfSteps() == Steps &&
    pipeline->GetAdvancedSteps() == 0);
  pipeline->SetSpotDensity(adv->GetSpotDensity());

  // Bad input: a clear error (GetLastError; not displayed here) and a failed update.
  vtkObject::GlobalWarningDisplayOff();
  vtkNew<vtkCurviFlowPipeline> empty;
  CF_CHECK(!empty->Update() && Says(empty, "No input"));
  pipeline->SetColorArrayName("NoSuchArray");
  CF_CHECK(!pipeline->Update() && Says(pipeline, "no point array 'NoSuchArray'"));
  pipeline->SetColorArrayName("");
  vtkNew<vtkPolyData> seeds;
  vtkNew<vtkPoints> far;
  far->InsertNextPoint(100.0, 100.0, 100.0);
  vtkNew<vtkCellArray> verts;
  const vtkIdType id = 0;
  verts->InsertNextCell(1, &id);
  seeds->SetPoints(far);
  seeds->SetVerts(verts);
  pipeline->SetSeedData(seeds);
  pipeline->SetInitialTexture(vtkTextureAdvection::DYE_SEEDS);
  CF_CHECK(!pipeline->Update() && Says(pipeline, "the seeds lie entirely outside the grid"));
  pipeline->SetInitialTexture(vtkTextureAdvection::SPARSE_NOISE);
  pipeline->SetMemoryBudget(1.0);
  pipeline->SetSamplingFactor(40.0);
  CF_CHECK(!pipeline->Update() && Says(pipeline, "exceeds the memory budget"));
  vtkNew<vtkStructuredGrid> flat;
  flat->DeepCopy(grid);
  for (vtkIdType i = 0; i < flat->GetNumberOfPoints(); ++i)
  {
    double x[3];
    flat->GetPoint(i, x);
    flat->GetPoints()->SetPoint(i, x[0], x[1], 0.0);
  }
  vtkNew<vtkCurviFlowPipeline> planar;
  CPUPipeline(planar, flat, 2);
  CF_CHECK(!planar->Update() && Says(planar, "the grid has no volume"));
  return EXIT_SUCCESS;
}
