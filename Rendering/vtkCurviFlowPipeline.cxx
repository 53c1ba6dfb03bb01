// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurviFlowPipeline.h"

#include "CurviFlowFieldContract.h"
#include "CurviFlowPipelineDefaults.h"
#include "CurviFlowPipelineInput.h"
#include "CurviFlowPipelineReport.h"
#include "CurviFlowSceneContext.h"
#include "CurviFlowSeedRegion.h"
#include "CurviFlowTextureBudget.h"
#include "CurviFlowTextureLook.h"
#include "CurviFlowUnsteadyStage.h"
#include "FlowScaleKernel.h"
#include "vtkBoundingBox.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurviFlowOpacityFocus.h"
#include "vtkCurviFlowSeedRegionStage.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkCurvilinearWallFilter.h"
#include "vtkOpenGLTextureAdvection.h"
#include "vtkTextureSeeding.h"

#include "vtkActor.h"
#include "vtkAlgorithmOutput.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLUnsteadyTextureAdvection.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"
#include "vtkTimerLog.h"
#include "vtkTrivialProducer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkCurviFlowPipeline);

namespace
{
/// The steps beyond NumberOfSteps that @p adv's output shows (a continued CPU run's).
int StepsContinued(vtkTextureAdvection* adv)
{
  return std::max(adv->GetLastNumberOfSteps() - adv->GetNumberOfSteps(), 0);
}
}

class vtkCurviFlowPipeline::vtkInternals
{
public:
  vtkWeakPointer<vtkRenderer> Renderer;
  curviflow::PipelineReport Report;
  curviflow::ContextReport Context;
  curviflow::TextureLook Look;
  curviflow::ScreenSizing Sizing;
  vtkNew<vtkCurvilinearWallFilter> WallFilter;
  vtkNew<vtkActor> Walls;
  std::vector<vtkImageData*> Images;
  curviflow::UnsteadyStage Unsteady;
  curviflow::PipelineInput In;
};

vtkCurviFlowPipeline::vtkCurviFlowPipeline()
  : InitialTexture(vtkTextureAdvection::SPARSE_NOISE)
  , SpotDensity(curviflow::defaults::SpotDensity)
  , DyeRadius(curviflow::defaults::DyeRadius)
  , NumberOfSteps(curviflow::DefaultRunSteps)
  , TrailBodyLengths(curviflow::DefaultTrailBodies)
  , PixelsPerTexel(curviflow::defaults::PixelsPerTexel)
  , MemoryBudget(curviflow::defaults::MemoryBudget)
  , TimeBudget(curviflow::defaults::TimeBudget)
  , FrameSteps(curviflow::defaults::StepsPerFrame)
  , SlicesPerDiagonal(curviflow::defaults::SlicesPerDiagonal)
  , TextureOpacity(curviflow::defaults::TextureOpacity)
  , OpacityThreshold(curviflow::defaults::OpacityThreshold)
  , Internals(new vtkInternals)
{
  // resample -> seed region -> seeding (the initial texture) -> advection (its port 0, the
  // C-Space velocity, and port 1, the initial texture, are the seeding's output).
  this->SeedRegionStage->SetInputConnection(this->CSpace->GetOutputPort());
  this->Seeding->SetInputConnection(this->SeedRegionStage->GetOutputPort());
  this->Advection->SetInputConnection(this->Seeding->GetOutputPort());
  this->Advection->SetInitialTextureConnection(this->Seeding->GetOutputPort());
  this->Advection->SetInitialTexture(vtkTextureAdvection::INPUT_TEXTURE);
  this->Advection->UseFlowTermDefaults();
  this->Advection->SetAttenuation(0.0); // (the trails fade by TrailBodyLengths)
  this->Mapper->SetTextureConnection(this->Advection->GetOutputPort());
  curviflow::TextureLook::SetMaterial(this->Property);
  this->SliceMode = this->Mapper->GetMode(); // (the mapper's defaults)
  this->Mapper->GetClusterSize(this->ClusterSize);
  curviflow::Palette palette;
  curviflow::PaletteByName("paraview", palette);
  std::copy(palette.Wall, palette.Wall + 3, this->WallColor);
  curviflow::ShowWalls(
    this->Internals->Walls, this->Internals->WallFilter->GetOutputPort(), palette.Wall);
  this->Internals->Walls->VisibilityOff();
  this->Volume->SetMapper(this->Mapper);
  this->Volume->SetProperty(this->Property);
  this->SetVisibility(this->Visibility); // (hidden on a helper rank under MPI)
}

vtkCurviFlowPipeline::~vtkCurviFlowPipeline() = default;

void vtkCurviFlowPipeline::SetInputConnection(vtkAlgorithmOutput* output)
{
  if (this->Input != output)
  {
    this->Input = output;
    this->Modified();
  }
}

void vtkCurviFlowPipeline::SetInputData(vtkDataObject* data)
{
  this->InputProducer->SetOutput(data);
  this->SetInputConnection(data ? this->InputProducer->GetOutputPort() : nullptr);
}

void vtkCurviFlowPipeline::SetSeedConnection(vtkAlgorithmOutput* output)
{
  this->Seeding->SetSeedConnection(output);
  this->Modified();
}

void vtkCurviFlowPipeline::SetSeedData(vtkDataObject* data)
{
  this->Seeding->SetSeedData(data);
  this->Modified();
}

void vtkCurviFlowPipeline::SetFocusFunction(vtkPiecewiseFunction* function)
{
  if (this->FocusFunction != function)
  {
    this->FocusFunction = function;
    this->Modified();
  }
}

void vtkCurviFlowPipeline::ColorLike(vtkVolumeProperty* property, const std::string& pointArray)
{
  const curviflow::Coloring c = curviflow::ColoringOf(property, pointArray);
  this->SetColorArrayName(c.ColorArray);
  this->SetColorFunction(c.Colors);
  this->SetOpacityFunction(c.Opacity);
  this->SetFocus(c.Focus ? ARRAY_FUNCTION : NO_FOCUS);
  this->SetFocusArrayName(c.Focus ? pointArray : std::string());
  this->SetFocusFunction(c.Focus);
  this->SetOpacityUnitDistance(property->GetScalarOpacityUnitDistance(0));
}

void vtkCurviFlowPipeline::SetController(vtkMultiProcessController* controller)
{
  this->Internals->In.SetController(controller);
  this->SetVisibility(this->Visibility);
  this->Modified();
}

vtkMultiProcessController* vtkCurviFlowPipeline::GetController()
{
  return this->Internals->In.GetController();
}

void vtkCurviFlowPipeline::SetRenderer(vtkRenderer* renderer)
{
  if (this->Internals->Renderer != renderer)
  {
    this->Internals->Renderer = renderer;
    this->Modified();
  }
}

vtkRenderer* vtkCurviFlowPipeline::GetRenderer()
{
  return this->Internals->Renderer;
}

void vtkCurviFlowPipeline::SetColorFunction(vtkColorTransferFunction* colors)
{
  if (this->UserColors != colors)
  {
    this->UserColors = colors;
    this->Modified();
  }
}

void vtkCurviFlowPipeline::SetOpacityFunction(vtkPiecewiseFunction* opacity)
{
  if (this->UserOpacity != opacity)
  {
    this->UserOpacity = opacity;
    this->Modified();
  }
}

vtkVolume* vtkCurviFlowPipeline::GetVolume()
{
  return this->Volume;
}

vtkActor* vtkCurviFlowPipeline::GetWalls()
{
  return this->Internals->Walls;
}

void vtkCurviFlowPipeline::AddProps(vtkRenderer* renderer)
{
  renderer->AddVolume(this->Volume);
  renderer->AddActor(this->Internals->Walls);
}

void vtkCurviFlowPipeline::RemoveProps(vtkRenderer* renderer)
{
  renderer->RemoveVolume(this->Volume);
  renderer->RemoveActor(this->Internals->Walls);
}

void vtkCurviFlowPipeline::SetVisibility(bool visible)
{
  this->Visibility = visible;
  this->Volume->SetVisibility(visible && !this->Internals->In.IsHelper());
  this->UpdateWallsVisibility();
}

void vtkCurviFlowPipeline::UpdateWallsVisibility()
{
  // (before the first Update, the wall search has no input yet)
  this->Internals->Walls->SetVisibility(this->Visibility && this->ShowWalls &&
    !this->Internals->In.IsHelper() &&
    this->Internals->WallFilter->GetNumberOfInputConnections(0) > 0);
}

vtkCToCSpaceResample* vtkCurviFlowPipeline::GetResample()
{
  return this->CSpace;
}

vtkCurviFlowSeedRegionStage* vtkCurviFlowPipeline::GetSeedRegionStage()
{
  return this->SeedRegionStage;
}

vtkTextureSeeding* vtkCurviFlowPipeline::GetSeeding()
{
  return this->Seeding;
}

vtkOpenGLTextureAdvection* vtkCurviFlowPipeline::GetAdvection()
{
  return this->Advection;
}

vtkCurvilinearSliceMapper* vtkCurviFlowPipeline::GetMapper()
{
  return this->Mapper;
}

vtkVolumeProperty* vtkCurviFlowPipeline::GetVolumeProperty()
{
  return this->Property;
}

bool vtkCurviFlowPipeline::Fail(const std::string& error)
{
  this->LastError = error;
  vtkErrorMacro(<< error);
  return false;
}

vtkDataObject* vtkCurviFlowPipeline::UpdateInput()
{
  std::string error;
  curviflow::PipelineInput::SeriesStart start{ this->UseSeriesTimeRange, this->TimeRange[0] };
  vtkDataObject* data = this->Internals->In.Update(
    this->Input, this->Internals->Unsteady, start, this->Seeding, this->VectorsName, error);
  this->GridPort = this->Internals->In.GetGridPort();
  if (!data && !error.empty())
    this->Fail(error);
  return data;
}

std::string vtkCurviFlowPipeline::ResolvedVectors() const
{
  return curviflow::ResolveVectors(
    this->Internals->In.GetGrids().empty() ? nullptr : this->Internals->In.GetGrids()[0],
    this->VectorsName);
}

bool vtkCurviFlowPipeline::Resample(vtkDataObject* input)
{
  const std::string vectors = this->ResolvedVectors();
  if (vectors.empty())
    this->CSpace->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
  else
    this->CSpace->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vectors.c_str());
  this->CSpace->SetInputConnection(this->GridPort);
  this->CSpace->SetSamplingFactor(this->SamplingFactor > 0.0 ? this->SamplingFactor : 1.0);
  if (!this->CSpace->GetExecutive()->Update())
  {
    return this->Fail("The C-Space transformation failed.");
  }
  auto& images = this->Internals->Images;
  images.clear();
  for (vtkDataObject* leaf : curviflow::LeavesOf(this->CSpace->GetOutputDataObject(0)))
    images.push_back(vtkImageData::SafeDownCast(leaf));
  const auto& grids = this->Internals->In.GetGrids();
  if (images.size() != grids.size() || std::count(images.begin(), images.end(), nullptr) > 0)
  {
    return this->Fail("The C-Space transformation gave no image for every block.");
  }
  vtkIdType cells = 0, degenerate = 0;
  for (std::size_t b = 0; b < grids.size(); ++b)
  {
    vtkDataArray* d = images[b]->GetFieldData()->GetArray(curviflow::names::DegenerateCells);
    cells += grids[b]->GetNumberOfCells();
    degenerate += d ? vtkIdType(d->GetTuple1(0)) : 0;
  }
  if (cells > 0 && degenerate == cells)
  {
    return this->Fail("the grid has no volume: all " + std::to_string(cells) +
      " cells are degenerate (its points coincide, lie in one plane or collapse); nothing can "
      "be drawn");
  }
  return true;
}

void vtkCurviFlowPipeline::ConfigureAdvection(vtkDataObject* input)
{
  vtkOpenGLTextureAdvection* adv = this->Advection;
  if (vtkRenderer* ren = this->Internals->Renderer)
    adv->SetRenderWindow(ren->GetRenderWindow()); // (the GPU in the window's context)
  // The initial texture: noise spots along the walls and at the vortex cores rather than
  // everywhere (fog), or dye.
  vtkTextureSeeding* seeding = this->Seeding;
  seeding->SetTexture(this->InitialTexture);
  seeding->SetSpotDensity(this->SpotDensity);
  seeding->SetDyeRadius(this->DyeRadius);
  seeding->SetDyeBox(this->DyeBox);
  seeding->SetGridConnection(this->GridPort);
  const std::string vectors = this->ResolvedVectors();
  const bool region = this->SeedRegion && this->InitialTexture == vtkTextureAdvection::SPARSE_NOISE;
  this->SeedRegionStage->SetEnabled(region);
  this->SeedRegionStage->SetVelocityArray(vectors);
  this->SeedRegionStage->SetGridConnection(this->GridPort);
  seeding->SetSeedRegionArrayName(region ? curviflow::SeedRegionName : nullptr);
  // A region that keeps sharp edges (a dye box) by the level set; thin streaks, which a level
  // set would thin, by MacCormack.
  adv->SetScheme(this->Scheme >= 0                           ? this->Scheme
      : this->InitialTexture == vtkTextureAdvection::DYE_BOX ? vtkTextureAdvection::LEVEL_SET
                                                             : vtkTextureAdvection::MACCORMACK);
  const int pulse = this->InjectionPulse >= 0
    ? this->InjectionPulse
    : (this->Animated ? curviflow::defaults::AnimationPulse : 0);
  adv->SetInjectionPeriod(pulse);
  adv->SetInjectionSteps(pulse / 2);
  // The step and the trails in the flow's own terms (body lengths), whatever the grading; the
  // grid (port 2) gives the scales.
  adv->SetGridConnection(this->GridPort);
  if (vectors.empty())
    adv->SetInputArrayToProcess(
      1, 2, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
  else
    adv->SetInputArrayToProcess(1, 2, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vectors.c_str());
  adv->SetStepRuleToBodyLengths();
  adv->SetBodyLengthsPerStep(this->BodyLengthsPerStep > 0.0 ? this->BodyLengthsPerStep
                                                            : curviflow::DefaultBodyLengthsPerStep);
  adv->SetTrailBodyLengths(
    adv->GetScheme() == vtkTextureAdvection::LEVEL_SET ? 0.0 : this->TrailBodyLengths);
  // (A series: the steady advection gives the step and the fading; the unsteady one advects.)
  adv->SetNumberOfSteps(this->Internals->Unsteady.IsSeries() ? 0 : this->NumberOfSteps);
  adv->SetTimeStep(this->TimeStep);
  adv->SetContinuousInjection(this->ContinuousInjection);
  // (Automatic: the backend its sizing chose.)
  const int chosen = this->Internals->Sizing.GetChosenBackend();
  adv->SetBackend(this->Backend == CPU            ? vtkOpenGLTextureAdvection::CPU
      : this->Backend == AUTOMATIC && chosen >= 0 ? chosen
                                                  : vtkOpenGLTextureAdvection::GPU);
  // (On the CPU the frames advanced continue the last run; the GPU holds its own.)
  adv->SetContinuedSteps(adv->ContinuesOnCPU() ? this->AdvancedSteps : 0);
}

curviflow::SizingRequest vtkCurviFlowPipeline::SizingRequest() const
{
  curviflow::SizingRequest request;
  request.PixelsPerTexel = this->PixelsPerTexel;
  request.MemoryBudget = this->MemoryBudget;
  request.TimeBudget = this->TimeBudget;
  request.Steps = this->NumberOfSteps + this->PlannedFrameSteps;
  request.FrameSeconds = this->FrameTimeBudget;
  request.FrameSteps = this->FrameSteps;
  return request;
}

bool vtkCurviFlowPipeline::SizeTexture(vtkDataObject* input, bool fromScreen)
{
  curviflow::PipelineReport& r = this->Internals->Report;
  long long texels = 0;
  for (vtkImageData* image : this->Internals->Images)
    texels += image->GetNumberOfPoints();
  double f[3];
  std::string error;
  curviflow::ScreenSizing& sizing = this->Internals->Sizing;
  if (!fromScreen) // (the factor given: the backend alone)
    return sizing.Choose(input, this->BackendChoice(), this->Advection, texels, !this->Animated,
             r.Chosen, error) ||
      this->Fail(error);
  if (!sizing.Size(input, this->Internals->Renderer, this->SizingRequest(), this->BackendChoice(),
        this->Advection, texels, !this->Animated, f, r.Sizing, r.Chosen, error))
    return this->Fail(error);
  this->CSpace->SetAxisSamplingFactors(f);
  return (f[0] == 1.0 && f[1] == 1.0 && f[2] == 1.0) || this->Resample(input);
}

bool vtkCurviFlowPipeline::CheckSeeds()
{
  curviflow::PipelineReport& r = this->Internals->Report;
  r.SeedsLocated = r.SeedPoints = 0;
  if (this->InitialTexture != vtkTextureAdvection::DYE_SEEDS)
    return true;
  r.SeedsLocated = curviflow::LocatedSeeds(this->Advection->GetOutputDataObject(0), r.SeedPoints);
  return r.SeedsLocated > 0 || r.SeedPoints == 0 ||
    this->Fail(curviflow::SeedsOutside(this->Internals->In.GetGrids()[0]));
}

bool vtkCurviFlowPipeline::ConfigureFocus()
{
  vtkCurviFlowOpacityFocus* stage = this->FocusStage;
  stage->SetFeature(this->Focus);
  stage->SetVectorsName(this->ResolvedVectors().c_str());
  stage->SetArrayName(this->FocusArrayName.c_str());
  stage->SetFunction(this->FocusFunction);
  std::string error;
  return curviflow::TextureLook::ApplyFocus(
           stage, this->Mapper, this->GridPort, this->Internals->Report.Focus, error) ||
    this->Fail(error);
}

bool vtkCurviFlowPipeline::ConfigureLook()
{
  // The body's walls (when shown, the actor's mapper runs the wall search at the render).
  vtkCurvilinearWallFilter* walls = this->Internals->WallFilter;
  walls->SetInputConnection(this->GridPort);
  walls->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, this->ResolvedVectors().c_str());
  this->Internals->Walls->GetProperty()->SetColor(this->WallColor);
  this->UpdateWallsVisibility();
  this->Mapper->SetMode(this->SliceMode);
  this->Mapper->SetClusterSize(this->ClusterSize);
  const bool reference = this->Mapper->GetMode() == vtkCurvilinearSliceMapper::REFERENCE;
  this->Mapper->SetPreIntegration(this->PreIntegration && !reference);
  double bounds[6];
  this->Mapper->GetBounds(bounds); // (all blocks)
  const double diagonal = vtkBoundingBox(bounds).GetDiagonalLength();
  if (this->SampleDistance > 0.0 || this->SlicesPerDiagonal > 0)
    this->Mapper->SetSampleDistance(
      this->SampleDistance > 0.0 ? this->SampleDistance : diagonal / this->SlicesPerDiagonal);
  curviflow::LookSettings look;
  look.ColorArray = this->ColorArrayName;
  look.TextureOpacity = this->TextureOpacity;
  look.OpacityThreshold = this->OpacityThreshold;
  look.Colors = this->UserColors;
  look.Opacity = this->UserOpacity;
  std::string error;
  if (!this->Internals->Look.Apply(this->Internals->In.GetGrids(), look, this->Property, error))
    return this->Fail(error);
  this->Mapper->SetColorArrayName(
    this->ColorArrayName.empty() ? nullptr : this->ColorArrayName.c_str());
  // Gradient shading with the headlight: the streaks read as 3D tubes (the reference
  // classifies points, unshaded).
  this->Property->SetShade(this->Shade && !reference);
  this->Property->SetScalarOpacityUnitDistance(this->OpacityUnitDistance > 0.0
      ? this->OpacityUnitDistance
      : diagonal * curviflow::defaults::OpacityUnitFraction);
  return true;
}

bool vtkCurviFlowPipeline::Update()
{
  const bool ok = this->UpdateStages();
  // (Under MPI the other ranks serve a series' reads until rank 0, done, arrives here.)
  if (this->Internals->Unsteady.IsSeries())
    this->Internals->Unsteady.Synchronize(this->Input);
  return ok;
}

bool vtkCurviFlowPipeline::UpdateStages()
{
  this->LastError.clear();
  vtkNew<vtkTimerLog> clock;
  curviflow::PipelineReport& r = this->Internals->Report;
  vtkDataObject* input = this->UpdateInput();
  if (!input)
    return this->LastError.empty() && this->Internals->In.IsHelper(); // (a helper draws nothing)
  // The texture's size: the factor given (checked against the budget first), or from the
  // screen after a first resample at one texel per node (the last sizing kept while it holds).
  const bool fromScreen = this->SamplingFactor <= 0.0 && this->Internals->Renderer;
  double f[3] = { 1.0, 1.0, 1.0 };
  const bool kept = fromScreen &&
    this->Internals->Sizing.Keep(
      input, this->Internals->Renderer, this->SizingRequest(), this->BackendChoice(), f, r.Sizing);
  r.SizingSeconds = 0.0;
  std::string error;
  const double factor = this->SamplingFactor > 0.0 ? this->SamplingFactor : 1.0;
  if (!fromScreen && !curviflow::FactorFits(input, factor, this->MemoryBudget, r.Sizing, error))
    return this->Fail(error);
  if (!kept)
    r.Chosen.clear();
  this->CSpace->SetAxisSamplingFactors(f);
  clock->StartTimer();
  if (!this->Resample(input))
    return false;
  clock->StopTimer();
  r.ResampleSeconds = clock->GetElapsedTime();
  this->ConfigureAdvection(input);
  clock->StartTimer();
  if (!kept && !this->SizeTexture(input, fromScreen))
    return false;
  clock->StopTimer();
  r.SizingSeconds = fromScreen && !kept ? clock->GetElapsedTime() : 0.0;
  vtkDataObject* before = this->Advection->GetOutputDataObject(0);
  const vtkMTimeType advected = before ? before->GetMTime() : 0;
  clock->StartTimer();
  if (!this->Advection->GetExecutive()->Update())
    return this->Fail("The texture advection failed.");
  clock->StopTimer();
  if (this->Advection->GetOutputDataObject(0)->GetMTime() != advected)
  {
    // A new texture: the mapper draws the output's own (its GPU copy) until Advance; the
    // steps beyond NumberOfSteps it shows when it continued the CPU run.
    r.AdvectionSeconds = clock->GetElapsedTime();
    this->AdvancedSteps = StepsContinued(this->Advection);
    this->Mapper->SetTextureProvider(nullptr);
  }
  this->Mapper->SetTextureConnection(this->Advection->GetOutputPort());
  if (!this->CheckSeeds() || !this->ConfigureFocus() || !this->ConfigureLook())
    return false;
  if (this->Internals->Unsteady.IsSeries() && !this->UpdateSeries())
    return false;
  this->FillReport();
  return true;
}

bool vtkCurviFlowPipeline::UpdateSeries()
{
  curviflow::UnsteadySettings s;
  s.WholeSeries = this->UseSeriesTimeRange;
  std::copy(this->TimeRange, this->TimeRange + 2, s.Range);
  s.To = this->AdvectionTime;
  s.ContinuousInjection = this->ContinuousInjection;
  s.Vectors = this->ResolvedVectors();
  s.Steady = this->Advection;               // (its step, fading, scheme and pulses)
  s.GridToMapper = this->Focus == NO_FOCUS; // (a moving grid drawn at the time reached)
  std::string error;
  if (!this->Internals->Unsteady.Advect(
        this->Input, s, this->CSpace, this->Seeding->GetOutputDataObject(0), this->Mapper, error))
    return this->Fail(error);
  this->Internals->Report.AdvectionSeconds = this->Internals->Unsteady.GetSeconds();
  return true;
}

const std::vector<double>& vtkCurviFlowPipeline::GetTimeSteps() const
{
  return this->Internals->Unsteady.GetTimes();
}

void vtkCurviFlowPipeline::FillReport()
{
  curviflow::PipelineReport& r = this->Internals->Report;
  vtkImageData* image = this->Internals->Images[0];
  this->Internals->In.GetGrids()[0]->GetDimensions(r.GridDims);
  image->GetDimensions(r.TextureDims);
  curviflow::PeriodicAxes(image, r.TextureDims, r.Periodic);
  r.Blocks = this->Internals->In.GetGrids().size();
  r.Interfaces = curviflow::InterfacesOf(this->CSpace->GetOutputDataObject(0));
  r.Quality = curviflow::CSpaceQualityOf(this->CSpace->GetOutputDataObject(0));
  r.FromAdvection(this->Advection);
  r.InitialTexture = this->InitialTexture; // (the advection's is the seeding's output)
  r.SeedRegion = this->SeedRegionStage->GetEnabled();
  r.Seeds = this->SeedRegionStage->GetLastReport();
}

const curviflow::PipelineReport& vtkCurviFlowPipeline::GetReport()
{
  curviflow::PipelineReport& r = this->Internals->Report;
  r.FromMapper(this->Mapper);                       // (the slicing of the last frame)
  r.Unsteady = this->Internals->Unsteady.Summary(); // (the time reached)
  r.Ranks = this->Internals->In.Summary();
  r.SlicesPerDiagonal = this->SlicesPerDiagonal;
  r.ColorArray = this->ColorArrayName;
  return r;
}

std::string vtkCurviFlowPipeline::GetReportText()
{
  return this->GetReport().Text();
}

bool vtkCurviFlowPipeline::AnimatesOnGPU()
{
  vtkOpenGLTextureAdvection* adv = this->Advection;
  const bool blocks = vtkMultiBlockDataSet::SafeDownCast(adv->GetOutputDataObject(0)) != nullptr;
  return std::string(adv->GetLastBackend()) == "GPU" && (!blocks || adv->HoldsBlocksOnGPU()) &&
    !(this->Internals->Unsteady.IsSeries() && this->Internals->In.IsDistributed());
}

bool vtkCurviFlowPipeline::Animates()
{
  vtkOpenGLTextureAdvection* adv = this->Advection;
  return this->AnimatesOnGPU() || (!this->Internals->Unsteady.IsSeries() && adv->ContinuesOnCPU());
}

bool vtkCurviFlowPipeline::Advance(int steps)
{
  this->LastError.clear();
  const bool series = this->Internals->Unsteady.IsSeries();
  if (steps <= 0 || (this->Internals->In.IsHelper() && !series))
    return true;
  this->AdvancedSteps += steps;
  if (series)
  {
    // Physical time moves on by that many steps; the advection continues from where it is
    // (a helper rank only serves rank 0's reads: its own advection never runs).
    vtkUnsteadyTextureAdvection* u = this->Internals->Unsteady.GetAdvection();
    return this->AdvanceTo(this->Internals->In.IsHelper()
        ? this->AdvectionTime
        : u->GetLastTime() + steps * u->GetLastTimeStep());
  }
  if (this->AnimatesOnGPU())
  {
    // The texture stays on the GPU; the mapper draws the advection's current one.
    if (!this->Advection->AdvanceOnGPU(steps))
      return this->Fail(
        std::string("The flow cannot advance on the GPU: ") + this->Advection->GetGPUError());
    this->Mapper->SetTextureProvider(this->Advection->GetTextureProvider());
  }
  else if (this->Animates())
  {
    // On the CPU: the last run continued by that many steps, now (as on the GPU, so that no
    // other rank has to take part in a later update).
    vtkOpenGLTextureAdvection* adv = this->Advection;
    adv->SetContinuedSteps(this->AdvancedSteps);
    if (!adv->GetExecutive()->Update())
      return this->Fail("The texture advection failed.");
    this->AdvancedSteps = StepsContinued(adv);
  }
  else // (COORDINATES mode, a GPU fallen back: again from the start at the next render)
    this->Advection->SetNumberOfSteps(this->Advection->GetNumberOfSteps() + steps);
  return true;
}

bool vtkCurviFlowPipeline::AdvanceTo(double time)
{
  this->LastError.clear();
  if (!this->Internals->Unsteady.IsSeries())
    return this->Fail("AdvanceTo needs a time series on the input (two or more TIME_STEPS).");
  this->AdvectionTime = time;
  const bool ok = this->Internals->In.IsHelper() || this->UpdateSeries(); // (a helper serves)
  this->Internals->Unsteady.Synchronize(this->Input);
  return ok;
}

int vtkCurviFlowPipeline::SettleFrameTime(vtkRenderWindow* window)
{
  return this->Internals->Report.TrialFrames = this->Mapper->SettleTau(window, MaximumTrialFrames);
}

bool vtkCurviFlowPipeline::AddContext(vtkRenderer* renderer)
{
  curviflow::ContextOptions options;
  options.Palette = this->Palette;
  return this->AddContext(renderer, options, this->Internals->Context);
}

bool vtkCurviFlowPipeline::AddContext(
  vtkRenderer* renderer, const curviflow::ContextOptions& options, curviflow::ContextReport& r)
{
  this->LastError.clear();
  vtkDataObject* input = this->UpdateInput();
  if (!renderer || !input)
    return renderer ? false : this->Fail("AddContext needs a renderer.");
  curviflow::ContextOptions o = options;
  o.VelocityArray = this->ResolvedVectors();
  std::string error;
  if (!curviflow::AddContext(renderer, input, o, r, error))
    return this->Fail(error);
  this->Internals->Context = r;
  return true;
}

double vtkCurviFlowPipeline::FrameCamera(vtkRenderer* renderer)
{
  return this->FrameCamera(renderer, this->Internals->Context, curviflow::CameraOptions());
}

double vtkCurviFlowPipeline::FrameCamera(
  vtkRenderer* renderer, const curviflow::ContextReport& r, const curviflow::CameraOptions& c)
{
  return renderer ? curviflow::ConfigureCamera(renderer, r, c) : 0.0;
}

void vtkCurviFlowPipeline::AddLegend(vtkRenderer* renderer)
{
  if (!renderer || this->ColorArrayName.empty())
    return;
  curviflow::ContextOptions options;
  options.Palette = this->Palette;
  curviflow::AddLegend(
    renderer, this->Property->GetRGBTransferFunction(0), "|" + this->ColorArrayName + "|", options);
}

void vtkCurviFlowPipeline::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Input: " << this->Input.GetPointer() << "\n";
  os << indent << "Controller: " << this->GetController() << "\n";
  os << indent << "Renderer: " << this->Internals->Renderer.GetPointer() << "\n";
  os << indent << "VectorsName: " << (this->VectorsName.empty() ? "(automatic)" : this->VectorsName)
     << "\n";
  os << indent << "InitialTexture: " << this->InitialTexture << "\n";
  os << indent << "SeedRegion: " << this->SeedRegion << "\n";
  os << indent << "SpotDensity: " << this->SpotDensity << "\n";
  os << indent << "DyeRadius: " << this->DyeRadius << "\n";
  os << indent << "DyeBox: " << this->DyeBox[0] << " " << this->DyeBox[1] << " " << this->DyeBox[2]
     << " " << this->DyeBox[3] << " " << this->DyeBox[4] << " " << this->DyeBox[5] << "\n";
  os << indent << "NumberOfSteps: " << this->NumberOfSteps << "\n";
  os << indent << "BodyLengthsPerStep: " << this->BodyLengthsPerStep << "\n";
  os << indent << "TrailBodyLengths: " << this->TrailBodyLengths << "\n";
  os << indent << "Scheme: " << this->Scheme << "\n";
  os << indent << "InjectionPulse: " << this->InjectionPulse << "\n";
  os << indent << "Animated: " << this->Animated << "\n";
  os << indent << "Backend: "
     << (this->Backend == CPU      ? "CPU"
            : this->Backend == GPU ? "GPU"
                                   : "AUTOMATIC")
     << "\n";
  os << indent << "SamplingFactor: " << this->SamplingFactor << "\n";
  os << indent << "PixelsPerTexel: " << this->PixelsPerTexel << "\n";
  os << indent << "MemoryBudget: " << this->MemoryBudget << "\n";
  os << indent << "TimeBudget: " << this->TimeBudget << "\n";
  os << indent << "PlannedFrameSteps: " << this->PlannedFrameSteps << "\n";
  os << indent << "FrameTimeBudget: " << this->FrameTimeBudget << " s\n";
  os << indent << "FrameSteps: " << this->FrameSteps << "\n";
  os << indent << "ColorArrayName: " << this->ColorArrayName << "\n";
  os << indent << "SlicesPerDiagonal: " << this->SlicesPerDiagonal << "\n";
  os << indent << "Shade: " << this->Shade << "\n";
  os << indent << "PreIntegration: " << this->PreIntegration << "\n";
  os << indent << "TextureOpacity: " << this->TextureOpacity << "\n";
  os << indent << "OpacityThreshold: " << this->OpacityThreshold << "\n";
  os << indent << "OpacityUnitDistance: " << this->OpacityUnitDistance << "\n";
  os << indent << "ColorFunction: " << this->UserColors.GetPointer() << "\n";
  os << indent << "OpacityFunction: " << this->UserOpacity.GetPointer() << "\n";
  os << indent << "Focus: " << this->Focus << "\n";
  os << indent << "TimeStep: " << this->TimeStep << "\n";
  os << indent << "ContinuousInjection: " << this->ContinuousInjection << "\n";
  os << indent << "SliceMode: " << this->SliceMode << "\n";
  os << indent << "ClusterSize: " << this->ClusterSize[0] << " " << this->ClusterSize[1] << " "
     << this->ClusterSize[2] << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "ShowWalls: " << this->ShowWalls << "\n";
  os << indent << "WallColor: " << this->WallColor[0] << " " << this->WallColor[1] << " "
     << this->WallColor[2] << "\n";
  os << indent << "Visibility: " << this->Visibility << "\n";
  os << indent << "FocusArrayName: " << this->FocusArrayName << "\n";
  os << indent << "FocusFunction: " << this->FocusFunction.GetPointer() << "\n";
  os << indent << "Palette: " << this->Palette << "\n";
  os << indent << "AdvancedSteps: " << this->AdvancedSteps << "\n";
  os << indent << "UseSeriesTimeRange: " << this->UseSeriesTimeRange << "\n";
  os << indent << "TimeRange: " << this->TimeRange[0] << " " << this->TimeRange[1] << "\n";
  os << indent << "AdvectionTime: " << this->AdvectionTime << "\n";
  os << indent << "Resample: " << this->CSpace.GetPointer() << "\n";
  os << indent << "SeedRegionStage: " << this->SeedRegionStage.GetPointer() << "\n";
  os << indent << "Seeding: " << this->Seeding.GetPointer() << "\n";
  os << indent << "Advection: " << this->Advection.GetPointer() << "\n";
  os << indent << "Mapper: " << this->Mapper.GetPointer() << "\n";
}
