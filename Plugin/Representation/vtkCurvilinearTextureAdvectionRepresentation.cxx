// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearTextureAdvectionRepresentation.h"

#include "CurviFlowSeedRegion.h"
#include "vtkCToCSpaceResample.h"
#include "vtkColorTransferFunction.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkCurviFlowOpacityFocus.h"
#include "vtkCurviFlowSeedRegionStage.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLTextureAdvection.h"
#include "vtkPVRenderView.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

vtkStandardNewMacro(vtkCurvilinearTextureAdvectionRepresentation);

namespace
{
// The representation's advection defaults (a dense texture of streaks, as curviflow-render's):
// noise spots re-injected every step, each leaving a fading streak along the flow.
constexpr double DefaultSpotDensity = 0.02;
constexpr double DefaultSamplingFactor = 2.0;
constexpr int AnimationPulse = 24; // steps of an injection pulse while animating
// The material when shading (the texture's streaks read as tubes under the headlight).
constexpr double ShadeAmbient = 0.35, ShadeDiffuse = 0.75, ShadeSpecular = 0.25,
                 ShadeSpecularPower = 20.0;

/// Bounds of a data set or of a composite's leaves (uninitialized when there is nothing).
void DataBoundsOf(vtkDataObject* data, double bounds[6])
{
  vtkMath::UninitializeBounds(bounds);
  if (auto* ds = vtkDataSet::SafeDownCast(data))
  {
    ds->GetBounds(bounds);
  }
  else if (auto* cds = vtkCompositeDataSet::SafeDownCast(data))
  {
    cds->GetBounds(bounds); // (its leaves' bounding box; invalid when no leaf has a point)
  }
  if (!vtkMath::AreBoundsInitialized(bounds))
  {
    vtkMath::UninitializeBounds(bounds);
  }
}

/**
 * The one structured grid of a composite that holds only it (a PLOT3D file's single block),
 * else @p data: one grid is advected as one texture (and animated on the GPU), a composite
 * block by block.
 */
vtkDataObject* SingleGridOf(vtkDataObject* data)
{
  auto* cds = vtkCompositeDataSet::SafeDownCast(data);
  if (!cds)
  {
    return data;
  }
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(cds->NewIterator());
  vtkStructuredGrid* single = nullptr;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto* grid = vtkStructuredGrid::SafeDownCast(it->GetCurrentDataObject());
    if (!grid || single)
    {
      return data;
    }
    single = grid;
  }
  return single ? single : data;
}
}

vtkCurvilinearTextureAdvectionRepresentation::vtkCurvilinearTextureAdvectionRepresentation()
{
  this->SetNumberOfInputPorts(2); // the grid, and optional P-Space dye seeds
  this->CSpace->SetSamplingFactor(DefaultSamplingFactor);
  this->Seeding->SetInputConnection(this->CSpace->GetOutputPort());
  this->Advection->SetInputConnection(this->Seeding->GetOutputPort());
  this->Advection->SetInitialTexture(vtkTextureAdvection::SPARSE_NOISE);
  this->Advection->SetSpotDensity(DefaultSpotDensity);
  // The run in the flow's own terms (FlowScaleKernel.h): the default steps carry the dye
  // DefaultRunBodies body lengths, with trails of DefaultTrailBodies, whatever the grading.
  this->Advection->UseFlowTermDefaults();
  this->Advection->ContinuousInjectionOn();
  this->Advection->SetScheme(vtkTextureAdvection::MACCORMACK);
  this->Mapper->SetTextureConnection(this->Advection->GetOutputPort());
  this->Mapper->SetPreIntegration(true);
  // The mapper's material: ParaView's colours, the texture's opacity (UpdateTextureProperty).
  this->Property->SetInterpolationTypeToLinear(); // (vtkVolumeProperty's default is nearest)
  this->TextureProperty->SetInterpolationTypeToLinear();
  this->TextureProperty->SetShade(true);
  this->TextureProperty->SetAmbient(ShadeAmbient);
  this->TextureProperty->SetDiffuse(ShadeDiffuse);
  this->TextureProperty->SetSpecular(ShadeSpecular);
  this->TextureProperty->SetSpecularPower(ShadeSpecularPower);
  this->TextureColors->AddRGBPoint(0.0, 0.05, 0.15, 0.6); // (no colouring array: the dye's)
  this->TextureColors->AddRGBPoint(0.5, 0.2, 0.8, 0.9);
  this->TextureColors->AddRGBPoint(1.0, 1.0, 0.95, 0.6);
  this->BuildTextureOpacity();
  // A plain vtkVolume (the base's LOD volume does not hand custom mappers their render).
  this->Volume->SetProperty(this->TextureProperty);
  this->Volume->SetMapper(this->Mapper);
  vtkMath::UninitializeBounds(this->DataBounds);
}

vtkCurvilinearTextureAdvectionRepresentation::~vtkCurvilinearTextureAdvectionRepresentation()
{
  this->Mapper->SetTextureProvider(nullptr);
}

int vtkCurvilinearTextureAdvectionRepresentation::FillInputPortInformation(
  int port, vtkInformation* info)
{
  if (port == 1)
  {
    // Dye seeds: points (vertices or any cell's points) and lines, in P-Space.
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkStructuredGrid");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkCurvilinearTextureAdvectionRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMath::UninitializeBounds(this->DataBounds);
  this->Cache = nullptr;
  if (inputVector[0]->GetNumberOfInformationObjects() == 1)
  {
    vtkDataObject* input = SingleGridOf(vtkDataObject::GetData(inputVector[0], 0));
    if (input)
    {
      this->Cache.TakeReference(input->NewInstance());
      this->Cache->ShallowCopy(input);
      DataBoundsOf(this->Cache, this->DataBounds);
    }
  }
  this->Seeds = nullptr;
  if (this->GetNumberOfInputPorts() > 1 && inputVector[1]->GetNumberOfInformationObjects() == 1)
  {
    if (vtkDataObject* seeds = vtkDataObject::GetData(inputVector[1], 0))
    {
      this->Seeds.TakeReference(seeds->NewInstance());
      this->Seeds->ShallowCopy(seeds);
    }
  }
  this->Advection->SetSeedData(this->Seeds);
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

int vtkCurvilinearTextureAdvectionRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request, inInfo, outInfo))
  {
    return 0; // (not visible)
  }
  if (request == vtkPVView::REQUEST_UPDATE())
  {
    vtkPVView::SetPiece(inInfo, this, this->Cache);
    vtkPVRenderView::SetGeometryBounds(inInfo, this, this->DataBounds);
    // Translucent pieces on several ranks are composited in order; the grid is not moved
    // between ranks (it must stay structured): the pieces' bounds partition the space.
    outInfo->Set(vtkPVRenderView::NEED_ORDERED_COMPOSITING(), 1);
    vtkPVRenderView::SetOrderedCompositingConfiguration(
      inInfo, this, vtkPVRenderView::USE_BOUNDS_FOR_REDISTRIBUTION, this->DataBounds);
    vtkPVRenderView::SetRequiresDistributedRendering(inInfo, this, true);
  }
  else if (request == vtkPVView::REQUEST_RENDER())
  {
    // The delivered grid feeds the resample and the mapper (the texture is made here).
    vtkAlgorithmOutput* producer = vtkPVRenderView::GetPieceProducer(inInfo, this);
    this->CSpace->SetInputConnection(producer);
    this->Advection->SetGridConnection(producer); // (locates dye seeds)
    this->Seeding->SetGridConnection(producer);
    // Noise spots along the walls and at the vortex cores (not for dye at the seeds).
    const bool region = this->SeedAlongWalls &&
      this->Advection->GetInitialTexture() != vtkTextureAdvection::DYE_SEEDS;
    this->Seeding->SetEnabled(region);
    this->Advection->SetSeedRegionArrayName(region ? curviflow::SeedRegionName : nullptr);
    this->Focus->SetInputConnection(producer);
    this->Mapper->SetInputConnection(this->Focus->GetOutputPort());
    this->UpdateTextureProperty();
    // The animation: the GPU texture moves on before the render (the mapper only draws it;
    // before the advection's first update there is nothing to advance).
    if (this->StepsPerFrame > 0 && this->Advection->RanOnGPU())
    {
      this->Advection->AdvanceOnGPU(this->StepsPerFrame);
    }
  }
  return 1;
}

bool vtkCurvilinearTextureAdvectionRepresentation::AddToView(vtkView* view)
{
  vtkPVRenderView* rview = vtkPVRenderView::SafeDownCast(view);
  if (!rview)
  {
    return false;
  }
  rview->GetRenderer()->AddActor(this->Volume);
  // The advection computes in the view's context, where the mapper draws its GPU texture.
  this->Advection->SetRenderWindow(rview->GetRenderWindow());
  return this->Superclass::AddToView(view);
}

bool vtkCurvilinearTextureAdvectionRepresentation::RemoveFromView(vtkView* view)
{
  vtkPVRenderView* rview = vtkPVRenderView::SafeDownCast(view);
  if (!rview)
  {
    return false;
  }
  rview->GetRenderer()->RemoveActor(this->Volume);
  return this->Superclass::RemoveFromView(view);
}

void vtkCurvilinearTextureAdvectionRepresentation::SetVectorsName(const char* name)
{
  this->VectorsName = name ? name : "";
  this->Seeding->SetVelocityArray(this->VectorsName);
  if (this->VectorsName.empty())
  {
    this->CSpace->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
    this->Advection->SetInputArrayToProcess(
      1, 2, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
  }
  else
  {
    this->CSpace->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, this->VectorsName.c_str());
    this->Advection->SetInputArrayToProcess(
      1, 2, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, this->VectorsName.c_str());
  }
  this->MarkModified();
}

void vtkCurvilinearTextureAdvectionRepresentation::SetSamplingFactor(double factor)
{
  this->CSpace->SetSamplingFactor(factor);
  this->MarkModified();
}

void vtkCurvilinearTextureAdvectionRepresentation::SetNumberOfSteps(int steps)
{
  this->Advection->SetNumberOfSteps(steps);
  this->MarkModified();
}

void vtkCurvilinearTextureAdvectionRepresentation::SetBodyLengthsPerStep(double bodies)
{
  this->Advection->SetBodyLengthsPerStep(bodies);
  this->MarkModified();
}

void vtkCurvilinearTextureAdvectionRepresentation::SetInitialTexture(int texture)
{
  this->Advection->SetInitialTexture(texture);
  this->MarkModified();
}

void vtkCurvilinearTextureAdvectionRepresentation::SetScheme(int scheme)
{
  this->Advection->SetScheme(scheme);
  this->MarkModified();
}

void vtkCurvilinearTextureAdvectionRepresentation::SetBackend(int backend)
{
  this->Advection->SetBackend(backend);
  this->MarkModified();
}

void vtkCurvilinearTextureAdvectionRepresentation::SetSeedRegion(int region)
{
  this->SeedAlongWalls = region == 1;
  this->MarkModified();
}

void vtkCurvilinearTextureAdvectionRepresentation::SetTimeStep(double dt)
{
  this->Advection->SetTimeStep(dt);
  this->MarkModified();
}

void vtkCurvilinearTextureAdvectionRepresentation::SetContinuousInjection(bool inject)
{
  this->Advection->SetContinuousInjection(inject);
  this->MarkModified();
}

void vtkCurvilinearTextureAdvectionRepresentation::SetTrailLength(double bodies)
{
  this->Advection->SetTrailBodyLengths(bodies);
  this->MarkModified();
}

void vtkCurvilinearTextureAdvectionRepresentation::SetSpotDensity(double density)
{
  this->Advection->SetSpotDensity(density);
  this->MarkModified();
}

void vtkCurvilinearTextureAdvectionRepresentation::SetDyeRadius(double radius)
{
  this->Advection->SetDyeRadius(radius);
  this->MarkModified();
}

void vtkCurvilinearTextureAdvectionRepresentation::SetTextureOpacity(double opacity)
{
  this->TextureOpacity = vtkMath::ClampValue(opacity, 0.0, 1.0);
  this->BuildTextureOpacity();
}

void vtkCurvilinearTextureAdvectionRepresentation::SetOpacityThreshold(double threshold)
{
  this->OpacityThreshold = vtkMath::ClampValue(threshold, 0.0, 0.99);
  this->BuildTextureOpacity();
}

void vtkCurvilinearTextureAdvectionRepresentation::BuildTextureOpacity()
{
  this->TextureOpacityFunction->RemoveAllPoints();
  this->TextureOpacityFunction->AddPoint(0.0, 0.0);
  this->TextureOpacityFunction->AddPoint(this->OpacityThreshold, 0.0);
  this->TextureOpacityFunction->AddPoint(1.0, this->TextureOpacity);
}

void vtkCurvilinearTextureAdvectionRepresentation::SetPreIntegration(bool on)
{
  this->Mapper->SetPreIntegration(on);
}

void vtkCurvilinearTextureAdvectionRepresentation::UpdateTextureProperty()
{
  // The colouring array ParaView chose (ColorArrayName: SetInputArrayToProcess(0, ...)).
  vtkInformation* array = this->GetInputArrayInformation(0);
  const char* name = array && array->Has(vtkDataObject::FIELD_NAME())
    ? array->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  const int association = array && array->Has(vtkDataObject::FIELD_ASSOCIATION())
    ? array->Get(vtkDataObject::FIELD_ASSOCIATION())
    : vtkDataObject::FIELD_ASSOCIATION_POINTS;
  const bool byArray = name && *name && association == vtkDataObject::FIELD_ASSOCIATION_POINTS;
  if (name && *name && !byArray && !this->WarnedCellColors)
  {
    vtkWarningMacro("Colouring by the cell array '" << name << "' is not supported: the "
                                                    << "texture is coloured by its own value");
    this->WarnedCellColors = true;
  }
  // ParaView's colour function (a discretizable one; none when coloured by a solid colour).
  auto* paraviewColors =
    vtkDiscretizableColorTransferFunction::SafeDownCast(this->Property->GetRGBTransferFunction(0));
  vtkPiecewiseFunction* paraviewOpacity = this->Property->GetScalarOpacity(0);
  // By an array: its colours, the texture's opacity (scaled by ParaView's opacity function of
  // the array when the colour function maps opacity). Else ParaView's functions map the
  // texture's values in [0, 1], or (a solid colour) the dye's colours and the texture's opacity.
  const bool focus = byArray && paraviewColors && paraviewColors->GetEnableOpacityMapping();
  this->Mapper->SetColorArrayName(byArray ? name : nullptr);
  this->Focus->SetArrayName(focus ? name : "");
  this->Focus->SetFunction(focus ? paraviewOpacity : nullptr);
  this->Mapper->SetOpacityModulationArrayName(
    focus ? vtkCurviFlowOpacityFocus::OutputArrayName : nullptr);
  this->Mapper->SetOpacityModulationRange(0.0, 1.0);
  const bool textureOpacity = byArray || !paraviewColors;
  vtkColorTransferFunction* colors =
    paraviewColors ? static_cast<vtkColorTransferFunction*>(paraviewColors) : this->TextureColors;
  if (this->TextureProperty->GetRGBTransferFunction(0) != colors)
  {
    this->TextureProperty->SetColor(colors);
  }
  vtkPiecewiseFunction* opacity =
    textureOpacity ? this->TextureOpacityFunction.GetPointer() : paraviewOpacity;
  if (this->TextureProperty->GetScalarOpacity(0) != opacity)
  {
    this->TextureProperty->SetScalarOpacity(opacity);
  }
  this->TextureProperty->SetScalarOpacityUnitDistance(
    this->Property->GetScalarOpacityUnitDistance(0));
}

void vtkCurvilinearTextureAdvectionRepresentation::SetMode(int mode)
{
  this->Mapper->SetMode(mode);
}

void vtkCurvilinearTextureAdvectionRepresentation::SetTau(double tau)
{
  this->Mapper->SetTau(tau);
}

void vtkCurvilinearTextureAdvectionRepresentation::SetClusterSize(int i, int j, int k)
{
  this->Mapper->SetClusterSize(i, j, k);
}

void vtkCurvilinearTextureAdvectionRepresentation::SetSampleDistance(double distance)
{
  this->Mapper->SetSampleDistance(distance);
}

void vtkCurvilinearTextureAdvectionRepresentation::SetStepsPerFrame(int steps)
{
  // ProcessViewRequest advances the GPU texture before each render and the mapper draws it
  // through the advection's texture provider; a still picture needs no animation.
  this->StepsPerFrame = steps;
  this->Mapper->SetTextureProvider(steps > 0 ? this->Advection->GetTextureProvider() : nullptr);
  // Animated, the injection pulses so that bands travel along the flow (streaks from steady
  // injection stand still in a steady flow); still, it injects every step.
  const int period = steps > 0 ? AnimationPulse : 0;
  if (this->Advection->GetInjectionPeriod() != period)
  {
    this->Advection->SetInjectionPeriod(period);
    this->Advection->SetInjectionSteps(period / 2);
    this->MarkModified();
  }
}

void vtkCurvilinearTextureAdvectionRepresentation::SetVisibility(bool visible)
{
  this->Superclass::SetVisibility(visible);
  this->Volume->SetVisibility(visible);
}

void vtkCurvilinearTextureAdvectionRepresentation::SetShade(bool shade)
{
  this->TextureProperty->SetShade(shade);
}

void vtkCurvilinearTextureAdvectionRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VectorsName: " << (this->VectorsName.empty() ? "(active)" : this->VectorsName)
     << "\n";
  os << indent << "SeedRegion: " << (this->SeedAlongWalls ? "walls and vortex cores" : "everywhere")
     << "\n";
  os << indent << "TextureOpacity: " << this->TextureOpacity << "\n";
  os << indent << "OpacityThreshold: " << this->OpacityThreshold << "\n";
  os << indent << "Advection: " << this->Advection << "\n";
  os << indent << "Mapper: " << this->Mapper << "\n";
}
