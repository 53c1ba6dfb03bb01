// SPDX-License-Identifier: BSD-3-Clause
// curviflow-render: the main job. Reads a curvilinear data set (PLOT3D xyz + q with
// auto-detection, or a .vts file) -- or, with no data argument, the embedded synthetic case --
// and runs P-Space -> C-Space resampling, texture advection and viewport-aligned slicing
// offscreen, writing a PNG (or, with --frames, a PNG sequence of the moving flow) and a report.
#include "CurviFlowDataInput.h"
#include "CurviFlowExampleIO.h"
#include "CurviFlowFieldContract.h"
#include "CurviFlowRenderContext.h"
#include "CurviFlowRenderOptions.h"
#include "CurviFlowRenderOutput.h"
#include "CurviFlowRenderReport.h"
#include "CurviFlowRenderSizing.h"
#include "CurviFlowRenderTextures.h"
#include "CurviFlowSeedRegion.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurviFlowGPUContext.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkOpenGLTextureAdvection.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiBlockPLOT3DReader.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkXMLStructuredGridReader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vtksys/SystemTools.hxx>

#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using cfrender::Options;
using cfrender::RunSummary;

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
  cfexample::DataInput data;
  std::string error;
  if (!o.Xyz.empty())
  {
    in.Label = o.Xyz;
    vtkSmartPointer<vtkMultiBlockDataSet> all = cfdata::ReadPlot3DBlocks(o.Xyz, o.Q);
    if (all && !cfexample::SelectBlocks(all, o.Xyz, o.Blocks, o.Array, data, error))
    {
      std::cerr << error << "\n";
      exitCode = 1;
      return false;
    }
  }
  else if (!o.Vts.empty())
  {
    in.Label = o.Vts;
    if (!cfexample::ReadDataFile(o.Vts, o.Blocks, o.Array, data, error))
    {
      std::cerr << error << "\n";
      exitCode = 1;
      return false;
    }
  }
  in.Grid = data.Grid;
  in.Multi = data.Multi;
  if (in.Multi)
  {
    in.Grid = vtkStructuredGrid::SafeDownCast(in.Multi->GetBlock(0)); // for the defaults below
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

/**
 * P-Space -> C-Space of the input into @p cspace, and the grid blocks with their C-Space
 * images into @p grids and @p images. False (with a message) when it fails.
 */
bool Resample(const Options& o, const Input& in, vtkCToCSpaceResample* cspace, vtkCommand* progress,
  std::vector<vtkStructuredGrid*>& grids, std::vector<vtkImageData*>& images)
{
  cspace->SetInputData(in.DataObject());
  if (!o.Array.empty() || in.Grid->GetPointData()->GetArray("Velocity"))
    cspace->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
      o.Array.empty() ? "Velocity" : o.Array.c_str());
  cspace->SetSamplingFactor(o.FactorGiven ? o.Factor : 1.0);
  cspace->AddObserver(vtkCommand::ProgressEvent, progress);
  if (!cspace->GetExecutive()->Update())
  {
    std::cerr << "the C-Space transformation failed\n";
    return false;
  }
  if (in.Multi)
  {
    auto* out = vtkMultiBlockDataSet::SafeDownCast(cspace->GetOutputDataObject(0));
    for (unsigned int b = 0; b < in.Multi->GetNumberOfBlocks(); ++b)
    {
      auto* g = vtkStructuredGrid::SafeDownCast(in.Multi->GetBlock(b));
      auto* i = out ? vtkImageData::SafeDownCast(out->GetBlock(b)) : nullptr;
      if (g && i)
      {
        grids.push_back(g);
        images.push_back(i);
      }
    }
  }
  else
  {
    grids.push_back(in.Grid);
    images.push_back(vtkImageData::SafeDownCast(cspace->GetOutputDataObject(0)));
  }
  if (images.empty() || !images[0])
  {
    std::cerr << "the C-Space transformation gave no image\n";
    return false;
  }
  return cfrender::CheckVolume(grids, images);
}

/// Steps of an injection pulse (0: every step): bands that travel in an animation.
int PulseOf(const Options& o)
{
  constexpr int AnimationPulse = 24;
  return o.Pulse >= 0 ? o.Pulse : (o.Frames > 0 ? AnimationPulse : 0);
}

/// The scheme: the option's, else the level set for a dye box (a region that keeps sharp edges)
/// and MacCormack for a rake's streaks and noise spots (thin features a level set would thin).
int SchemeOf(const Options& o)
{
  if (o.Scheme == "semilagrangian")
    return vtkTextureAdvection::SEMI_LAGRANGIAN;
  if (o.Scheme == "maccormack")
    return vtkTextureAdvection::MACCORMACK;
  if (o.Scheme == "levelset" || (o.Scheme.empty() && o.DyeBox))
    return vtkTextureAdvection::LEVEL_SET;
  return vtkTextureAdvection::MACCORMACK;
}

/// The initial texture: dye at the rake's seeds (into @p seeds), a C-Space dye box, or sparse
/// noise spots.
void ConfigureInitialTexture(
  vtkOpenGLTextureAdvection* adv, const Options& o, const Input& in, vtkPolyData* seeds)
{
  if (o.Rake)
  {
    // Separate seed points along the rake (vertices, not a line: a line would be sampled
    // densely into one sheet of dye): each leaves its own streak.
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
    seeds->SetPoints(p);
    seeds->SetVerts(v);
    adv->SetSeedData(seeds); // (located in every block of the grid ConfigureAdvection sets)
    adv->SetInitialTexture(vtkTextureAdvection::DYE_SEEDS);
    adv->SetDyeRadius(o.DyeRadius);
  }
  else if (o.DyeBox)
  {
    adv->SetInitialTexture(vtkTextureAdvection::DYE_BOX);
    adv->SetDyeBox(o.Box);
  }
  else
  {
    // The dense texture: sparse noise spots, re-injected every step, each leaving a fading
    // streak along the flow, in every block.
    adv->SetInitialTexture(vtkTextureAdvection::SPARSE_NOISE);
    adv->SetSpotDensity(o.Spots);
  }
}

/// The length of the diagonal of @p bounds.
double Diagonal(const double bounds[6])
{
  return std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
}

/// The volume's material when shading (--no-shade turns it off).
constexpr double ShadeAmbient = 0.35, ShadeDiffuse = 0.75, ShadeSpecular = 0.25,
                 ShadeSpecularPower = 20.0;

/**
 * The seeds of the rake that @p adv located in the grid, into @p located; false (with a
 * message) when none was: the rake lies entirely outside the grid.
 */
bool RakeInside(vtkOpenGLTextureAdvection* adv, const Input& in, long long& located)
{
  // A seed is located when some block holds it (one on an interface is in both).
  std::vector<char> found;
  auto count = [&](vtkDataObject* image)
  {
    vtkDataArray* xi =
      image ? image->GetFieldData()->GetArray(curviflow::names::SeedCSpaceCoordinates) : nullptr;
    for (vtkIdType s = 0; xi && s < xi->GetNumberOfTuples(); ++s)
    {
      found.resize(std::max<std::size_t>(found.size(), std::size_t(s) + 1), 0);
      found[s] = found[s] || xi->GetComponent(s, 0) >= 0.0;
    }
  };
  vtkDataObject* out = adv->GetOutputDataObject(0);
  if (auto* mb = vtkMultiBlockDataSet::SafeDownCast(out))
  {
    for (unsigned int b = 0; b < mb->GetNumberOfBlocks(); ++b)
      count(mb->GetBlock(b));
  }
  else
  {
    count(out);
  }
  located = std::count(found.begin(), found.end(), 1);
  if (located > 0)
  {
    return true;
  }
  double b[6];
  in.Grid->GetBounds(b);
  std::cerr << "the rake lies entirely outside the grid (no seed located); the grid spans x ["
            << b[0] << ", " << b[1] << "], y [" << b[2] << ", " << b[3] << "], z [" << b[4] << ", "
            << b[5] << "]\n";
  return false;
}

/**
 * --focus: the feature measure on every block, the mapper's opacity modulated by it over
 * [0, its largest 95th percentile]; @p report says what. False (with a message) on bad input.
 */
bool ConfigureFocus(vtkCurvilinearSliceMapper* mapper, const Options& o,
  const std::vector<vtkStructuredGrid*>& grids, std::string& report)
{
  double top = 0.0;
  for (vtkStructuredGrid* g : grids)
  {
    std::string error;
    const double t =
      curviflow::AddFocusArray(g, o.Array.empty() ? "Velocity" : o.Array, o.Focus, error);
    if (t < 0.0)
    {
      std::cerr << "--" << error << "\n";
      return false;
    }
    top = std::max(top, t);
  }
  std::ostringstream r;
  if (!(top > 0.0))
  {
    r << "the " << o.Focus << " feature is zero everywhere: no focus, the texture as it is";
    report = r.str();
    return true;
  }
  mapper->SetOpacityModulationArrayName(curviflow::FocusArrayName);
  mapper->SetOpacityModulationRange(0.0, top);
  r << "opacity times " << (o.Focus == "q" ? "the Q-criterion" : "|vorticity|") << " / " << top
    << " (its 95th percentile), clamped to 1";
  report = r.str();
  return true;
}

/// Opacity unit distance of the volume property, as a fraction of the data's diagonal.
constexpr double OpacityUnitFraction = 1.0 / 100.0;
/// --frame-time with a still picture: at most this many trial frames before it is written.
constexpr int MaximumTrialFrames = 16;

/**
 * Slicing mode, sample distance and the transfer functions of @p prop (colour by the dye, or
 * by --color's grid array). False (with a message) when the grid lacks that array.
 */
bool ConfigureMapper(
  vtkCurvilinearSliceMapper* mapper, vtkVolumeProperty* prop, const Options& o, const Input& in)
{
  mapper->SetMode(o.Mode == "percell" ? vtkCurvilinearSliceMapper::PER_CELL
      : o.Mode == "clustered"         ? vtkCurvilinearSliceMapper::CLUSTERED
      : o.Mode == "reference"         ? vtkCurvilinearSliceMapper::REFERENCE
      : o.Mode == "adaptive"          ? vtkCurvilinearSliceMapper::ADAPTIVE
                                      : vtkCurvilinearSliceMapper::BOUNDARY_SUBDIVISION);
  mapper->SetClusterSize(o.Cluster);
  mapper->SetTau(o.Tau);
  mapper->SetFrameTimeTarget(o.FrameTime);
  mapper->SetSubdivisionDepth(o.Depth);
  mapper->SetPreIntegration(o.PreIntegration && o.Mode != "reference");
  mapper->SetUseJittering(o.Jitter);
  double bounds[6];
  mapper->GetBounds(bounds); // all blocks
  const double diag = Diagonal(bounds);
  mapper->SetSampleDistance(diag / o.Samples);
  vtkNew<vtkColorTransferFunction> color;
  if (!o.ColorArray.empty())
  {
    // Colour by a grid array (its magnitude), cool to warm over its range.
    vtkDataArray* c = in.Grid->GetPointData()->GetArray(o.ColorArray.c_str());
    if (!c)
    {
      std::cerr << "the grid has no point array '" << o.ColorArray << "'\n";
      return false;
    }
    double cr[2];
    c->GetRange(cr, c->GetNumberOfComponents() > 1 ? -1 : 0);
    // A saturated rainbow ("jet", as CFD codes colour speed): no light grey that the lit walls
    // would swallow.
    constexpr double jet[6][4] = { { 0.0, 0.0, 0.0, 0.56 }, { 0.125, 0.0, 0.0, 1.0 },
      { 0.375, 0.0, 1.0, 1.0 }, { 0.625, 1.0, 1.0, 0.0 }, { 0.875, 1.0, 0.0, 0.0 },
      { 1.0, 0.5, 0.0, 0.0 } };
    for (const auto& p : jet)
    {
      color->AddRGBPoint(cr[0] + p[0] * (cr[1] - cr[0]), p[1], p[2], p[3]);
    }
    mapper->SetColorArrayName(o.ColorArray.c_str());
  }
  else
  {
    color->AddRGBPoint(0.0, 0.05, 0.15, 0.6);
    color->AddRGBPoint(0.5, 0.2, 0.8, 0.9);
    color->AddRGBPoint(1.0, 1.0, 0.95, 0.6);
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.05, 0.0);
  opacity->AddPoint(1.0, 0.9);
  prop->SetColor(color);
  prop->SetScalarOpacity(opacity);
  prop->SetInterpolationTypeToLinear();
  // Gradient shading with the headlight: the dense texture's streaks read as 3D tubes.
  prop->SetShade(o.Shade && o.Mode != "reference"); // (the reference classifies points)
  prop->SetAmbient(ShadeAmbient);
  prop->SetDiffuse(ShadeDiffuse);
  prop->SetSpecular(ShadeSpecular);
  prop->SetSpecularPower(ShadeSpecularPower);
  prop->SetScalarOpacityUnitDistance(diag * OpacityUnitFraction);
  return true;
}

} // namespace

/**
 * The advection of @p adv: initial texture (with the default seed region on @p images),
 * scheme, injection pulses, fading and step. False (with a message) when seeding fails.
 */
bool ConfigureAdvection(vtkOpenGLTextureAdvection* adv, const Options& o, const Input& in,
  const std::vector<vtkStructuredGrid*>& grids, const std::vector<vtkImageData*>& images,
  vtkPolyData* seeds, curviflow::SeedReport& seedReport)
{
  ConfigureInitialTexture(adv, o, in, seeds);
  if (!o.Rake && !o.DyeBox && !o.SeedEverywhere)
  {
    // Noise spots along the walls and at the vortex cores rather than everywhere (fog).
    curviflow::SeedOptions so;
    so.VelocityArray = o.Array.empty() ? "Velocity" : o.Array;
    for (std::size_t b = 0; b < grids.size(); ++b)
    {
      std::string error;
      if (!curviflow::AddSeedRegion(grids[b], images[b], so, seedReport, error))
      {
        std::cerr << error << "\n";
        return false;
      }
    }
    if (seedReport.WallTexels + seedReport.CoreTexels > 0)
    {
      adv->SetSeedRegionArrayName(curviflow::SeedRegionName);
    }
  }
  adv->ContinuousInjectionOn();
  adv->SetScheme(SchemeOf(o));
  const int pulse = PulseOf(o);
  adv->SetInjectionPeriod(pulse);
  adv->SetInjectionSteps(pulse / 2);
  // The step and the trails in the flow's own terms (body lengths), whatever the grading; the
  // grid (port 2) gives the scales. (A level set's boundary does not fade: its streaks stay
  // sharp.)
  adv->SetGridData(in.DataObject());
  if (!o.Array.empty())
    adv->SetInputArrayToProcess(1, 2, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, o.Array.c_str());
  adv->UseFlowTermDefaults();
  if (o.DtBodies > 0.0)
    adv->SetBodyLengthsPerStep(o.DtBodies);
  adv->SetAttenuation(0.0);
  adv->SetTrailBodyLengths(
    adv->GetScheme() == vtkTextureAdvection::LEVEL_SET ? 0.0 : o.TrailBodies);
  adv->SetNumberOfSteps(o.Steps);
  if (o.Backend != "auto") // (auto: SizeTexture chooses)
    adv->SetBackend(
      o.Backend == "cpu" ? vtkOpenGLTextureAdvection::CPU : vtkOpenGLTextureAdvection::GPU);
  return true;
}

/**
 * The texture's size (unless --factor gives it): from the screen (the camera of @p ren) within the
 * memory budget and the time budget, which needs the cost of a step of @p adv measured on the
 * one-texel-per-node texture. Resamples again when the size changes. False (with a message) when it
 * fails.
 */
bool SizeTexture(const Options& o, const Input& in, vtkRenderer* ren, vtkCToCSpaceResample* cspace,
  vtkOpenGLTextureAdvection* adv, vtkCommand* progress, std::vector<vtkStructuredGrid*>& grids,
  std::vector<vtkImageData*>& images, RunSummary& run)
{
  if (o.FactorGiven)
  {
    return true; // (checked against the budget before resampling)
  }
  cfrender::SizingRequest request;
  request.PixelsPerTexel = o.PixelsPerTexel;
  request.MemoryBudget = o.MemoryBudget;
  request.TimeBudget = o.TimeBudget;
  request.Steps = o.Steps + std::max(o.Frames - 1, 0) * o.PerFrame;
  if (o.TimeBudget > 0.0)
  {
    vtkNew<vtkPolyData> seeds;
    curviflow::SeedReport probeSeeds;
    if (!ConfigureAdvection(adv, o, in, grids, images, seeds, probeSeeds))
    {
      return false;
    }
    long long texels = 0;
    for (vtkImageData* image : images)
      texels += image->GetNumberOfPoints();
    request.StepSeconds =
      cfrender::ChooseBackend(adv, texels, o.Backend, o.Frames == 0 && !o.Interactive, run.Chosen);
    if (request.StepSeconds < 0.0)
    {
      return false;
    }
  }
  double f[3];
  if (!cfrender::FactorsFromScreen(in.DataObject(), ren, request, f, run.Sizing))
  {
    return false;
  }
  if (f[0] == 1.0 && f[1] == 1.0 && f[2] == 1.0)
  {
    return true; // the texture at hand
  }
  cspace->SetAxisSamplingFactors(f);
  grids.clear();
  images.clear();
  return Resample(o, in, cspace, progress, grids, images);
}

/// ", N block interfaces (M nodes)" from the C-Space output's field data ("" for one grid).
std::string InterfacesOf(vtkDataObject* cspaceOutput)
{
  vtkFieldData* fd = cspaceOutput ? cspaceOutput->GetFieldData() : nullptr;
  vtkDataArray* table = fd ? fd->GetArray(curviflow::names::BlockInterfaces) : nullptr;
  vtkDataArray* nodes = fd ? fd->GetArray(curviflow::names::InterfaceNodes) : nullptr;
  if (!table || !nodes || nodes->GetNumberOfTuples() < 1)
    return std::string();
  const vtkIdType n = table->GetNumberOfTuples();
  return ", " + std::to_string(n) + (n == 1 ? " block interface (" : " block interfaces (") +
    std::to_string(static_cast<long long>(nodes->GetTuple1(0))) +
    " nodes; advected as one field across them)";
}

/// Run the advection with @p progress reported; false, said, when it failed.
bool UpdateAdvection(vtkOpenGLTextureAdvection* adv, vtkCommand* progress)
{
  adv->AddObserver(vtkCommand::ProgressEvent, progress);
  if (!adv->GetExecutive()->Update())
  {
    std::cerr << "the texture advection failed\n";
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

/// --frame-time with a still picture: trial frames until the target's tau settles; how many.
int TrialFrames(const Options& o, vtkRenderWindow* win, vtkCurvilinearSliceMapper* mapper)
{
  int frames = 0;
  double tau = 0.0;
  while (o.FrameTime > 0.0 && o.Frames == 0 && !o.Interactive && frames < MaximumTrialFrames &&
    tau != mapper->GetLastTau())
  {
    tau = mapper->GetLastTau();
    win->Render();
    ++frames;
  }
  return frames;
}

int main(int argc, char* argv[])
{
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
  in.Grid->GetDimensions(run.GridDims);
  run.Pulse = PulseOf(o);
  vtkNew<vtkTimerLog> clock;
  vtkNew<vtkRenderer> ren;
  vtkNew<vtkRenderWindow> win;
  vtkNew<vtkRenderWindowInteractor> iren;
  if (!PrepareWindow(o, ren, win, iren))
  {
    return 1;
  }

  // The body, the outline and the camera first: the texture's size follows the view.
  clock->StartTimer();
  cfrender::ContextOptions context = o.Context;
  context.VelocityArray = o.Array.empty() ? "Velocity" : o.Array;
  if (!cfrender::AddContext(ren, in.DataObject(), context, run.Context))
  {
    return 1;
  }
  run.WallViewShare = cfrender::ConfigureCamera(ren, run.Context, o.Camera);
  clock->StopTimer();
  run.Seconds[2] = clock->GetElapsedTime();

  // P-Space -> C-Space, at the size the screen resolves.
  clock->StartTimer();
  vtkNew<vtkCToCSpaceResample> cspace;
  std::vector<vtkStructuredGrid*> grids;
  std::vector<vtkImageData*> images;
  if ((o.FactorGiven &&
        !cfrender::FactorFits(in.DataObject(), o.Factor, o.MemoryBudget, run.Sizing)) ||
    !Resample(o, in, cspace, progress, grids, images))
  {
    return 1;
  }
  clock->StopTimer();
  run.Seconds[0] = clock->GetElapsedTime();
  run.Interfaces = InterfacesOf(cspace->GetOutputDataObject(0));
  clock->StartTimer();
  vtkNew<vtkOpenGLTextureAdvection> adv; // (GPU when the window's context is usable)
  adv->SetRenderWindow(win);
  adv->SetInputConnection(cspace->GetOutputPort()); // a multiblock is advected block by block
  if (!SizeTexture(o, in, ren, cspace, adv, progress, grids, images, run))
  {
    return 1;
  }
  clock->StopTimer();
  run.Seconds[5] = clock->GetElapsedTime();

  // Texture advection.
  clock->StartTimer();
  vtkNew<vtkPolyData> seeds;
  if (!ConfigureAdvection(adv, o, in, grids, images, seeds, run.Seeds) ||
    !UpdateAdvection(adv, progress) || (o.Rake && !RakeInside(adv, in, run.SeedsLocated)))
  {
    return 1;
  }
  clock->StopTimer();
  run.Seconds[1] = clock->GetElapsedTime();

  // The picture: the dense texture with a legend, in the context drawn above.
  vtkNew<vtkCurvilinearSliceMapper> mapper;
  mapper->SetInputDataObject(in.DataObject());
  mapper->SetTextureConnection(adv->GetOutputPort());
  vtkNew<vtkVolumeProperty> prop;
  if (!ConfigureMapper(mapper, prop, o, in) ||
    (!o.Focus.empty() && !ConfigureFocus(mapper, o, grids, run.Focus)))
  {
    return 1;
  }
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(prop);
  ren->AddVolume(volume);
  if (!o.ColorArray.empty())
  {
    cfrender::AddLegend(ren, prop->GetRGBTransferFunction(), "|" + o.ColorArray + "|", context);
  }
  ren->ResetCameraClippingRange();
  clock->StartTimer();
  win->Render();
  clock->StopTimer();
  run.Seconds[3] = clock->GetElapsedTime();
  run.TrialFrames = TrialFrames(o, win, mapper);
  clock->StartTimer();
  run.Written = cfrender::WriteOutputs(win, mapper, adv, o, in.Multi != nullptr);
  if (!run.Written.empty() && !o.SaveTextures.empty())
  {
    const std::vector<std::string> saved =
      cfrender::SaveTextures(adv->GetOutputDataObject(0), in.DataObject(), o.SaveTextures);
    if (saved.empty())
      run.Written.clear(); // (the reason was printed)
    else
      run.Written.insert(run.Written.end(), saved.begin(), saved.end());
  }
  clock->StopTimer();
  run.Seconds[4] = clock->GetElapsedTime();
  if (!run.Written.empty() && o.Interactive)
  {
    run.InteractiveFrames =
      cfrender::RunInteractive(iren, win, mapper, adv, o, in.Multi != nullptr);
  }
  // (When nothing was written, the reason was printed.)
  return !run.Written.empty() && cfrender::FinishReport(o, images, mapper, adv, run) ? 0 : 1;
}
