// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearTextureAdvectionRepresentation.h"

#include "CurviFlowPipelineDefaults.h"
#include "vtkCToCSpaceResample.h"
#include "vtkColorTransferFunction.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkCurviFlowOpacityFocus.h"
#include "vtkCurviFlowPipeline.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkDataSet.h"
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
  this->Pipeline->SetSamplingFactor(curviflow::defaults::ParaViewSamplingFactor);
  this->Property->SetInterpolationTypeToLinear(); // (vtkVolumeProperty's default is nearest)
  vtkMath::UninitializeBounds(this->DataBounds);
}

vtkCurvilinearTextureAdvectionRepresentation::~vtkCurvilinearTextureAdvectionRepresentation() =
  default;

vtkCurvilinearSliceMapper* vtkCurvilinearTextureAdvectionRepresentation::GetSliceMapper()
{
  return this->Pipeline->GetMapper();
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
  this->Pipeline->SetSeedData(this->Seeds);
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
    // The delivered grid feeds the pipeline (the texture is made here, before the render;
    // an animation advances here too, never inside the mapper's Render).
    vtkAlgorithmOutput* producer = vtkPVRenderView::GetPieceProducer(inInfo, this);
    this->Pipeline->SetInputConnection(producer);
    this->Focus->SetInputConnection(producer);
    this->Pipeline->SetMapperInputConnection(this->Focus->GetOutputPort());
    this->UpdateTextureProperty();
    if (this->Pipeline->Update() && this->StepsPerFrame > 0 && this->Pipeline->AnimatesOnGPU())
    {
      this->Pipeline->Advance(this->StepsPerFrame);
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
  rview->GetRenderer()->AddActor(this->Pipeline->GetVolume());
  this->Pipeline->SetRenderer(rview->GetRenderer());
  return this->Superclass::AddToView(view);
}

bool vtkCurvilinearTextureAdvectionRepresentation::RemoveFromView(vtkView* view)
{
  vtkPVRenderView* rview = vtkPVRenderView::SafeDownCast(view);
  if (!rview)
  {
    return false;
  }
  rview->GetRenderer()->RemoveActor(this->Pipeline->GetVolume());
  this->Pipeline->SetRenderer(nullptr);
  return this->Superclass::RemoveFromView(view);
}

void vtkCurvilinearTextureAdvectionRepresentation::SetVectorsName(const char* name)
{
  this->Pipeline->SetVectorsName(name ? name : "");
  this->MarkModified();
}

// The properties onto the pipeline (and a stage's own settings onto that stage). The texture
// is made at render time: MarkModified asks the view to render again.
#define curviflowOnto(method, type, target)                                                        \
  void vtkCurvilinearTextureAdvectionRepresentation::method(type value)                            \
  {                                                                                                \
    target->method(value);                                                                         \
    this->MarkModified();                                                                          \
  }
curviflowOnto(SetSamplingFactor, double, this->Pipeline);
curviflowOnto(SetNumberOfSteps, int, this->Pipeline);
curviflowOnto(SetBodyLengthsPerStep, double, this->Pipeline);
curviflowOnto(SetInitialTexture, int, this->Pipeline);
curviflowOnto(SetScheme, int, this->Pipeline);
curviflowOnto(SetBackend, int, this->Pipeline);
curviflowOnto(SetSpotDensity, double, this->Pipeline);
curviflowOnto(SetDyeRadius, double, this->Pipeline);
curviflowOnto(SetTextureOpacity, double, this->Pipeline);
curviflowOnto(SetOpacityThreshold, double, this->Pipeline);
curviflowOnto(SetShade, bool, this->Pipeline);
curviflowOnto(SetPreIntegration, bool, this->Pipeline);
curviflowOnto(SetTimeStep, double, this->Pipeline->GetAdvection());
curviflowOnto(SetContinuousInjection, bool, this->Pipeline->GetAdvection());
curviflowOnto(SetMode, int, this->Pipeline->GetMapper());
curviflowOnto(SetTau, double, this->Pipeline->GetMapper());
#undef curviflowOnto

void vtkCurvilinearTextureAdvectionRepresentation::SetSeedRegion(int region)
{
  this->Pipeline->SetSeedRegion(region == 1);
  this->MarkModified();
}

void vtkCurvilinearTextureAdvectionRepresentation::SetTrailLength(double bodies)
{
  this->Pipeline->SetTrailBodyLengths(bodies);
  this->MarkModified();
}

void vtkCurvilinearTextureAdvectionRepresentation::SetClusterSize(int i, int j, int k)
{
  this->Pipeline->GetMapper()->SetClusterSize(i, j, k);
  this->MarkModified();
}

void vtkCurvilinearTextureAdvectionRepresentation::SetSampleDistance(double distance)
{
  this->Pipeline->SetSlicesPerDiagonal(distance > 0.0 ? 0 : curviflow::defaults::SlicesPerDiagonal);
  this->Pipeline->GetMapper()->SetSampleDistance(distance);
  this->MarkModified();
}

void vtkCurvilinearTextureAdvectionRepresentation::SetStepsPerFrame(int steps)
{
  // Animated, the injection pulses so that bands travel along the flow (streaks from steady
  // injection stand still in a steady flow); still, it injects every step.
  this->StepsPerFrame = std::max(steps, 0);
  this->Pipeline->SetAnimated(this->StepsPerFrame > 0);
  this->MarkModified();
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
  this->Pipeline->SetColorArrayName(byArray ? name : "");
  this->Focus->SetArrayName(focus ? name : "");
  this->Focus->SetFunction(focus ? paraviewOpacity : nullptr);
  vtkCurvilinearSliceMapper* mapper = this->Pipeline->GetMapper();
  mapper->SetOpacityModulationArrayName(
    focus ? vtkCurviFlowOpacityFocus::OutputArrayName : nullptr);
  mapper->SetOpacityModulationRange(0.0, 1.0);
  // (No colour function: the pipeline's dye colours; no opacity of ParaView's: the texture's.)
  const bool textureOpacity = byArray || !paraviewColors;
  this->Pipeline->SetColorFunction(paraviewColors);
  this->Pipeline->SetOpacityFunction(textureOpacity ? nullptr : paraviewOpacity);
  this->Pipeline->SetOpacityUnitDistance(this->Property->GetScalarOpacityUnitDistance(0));
}

void vtkCurvilinearTextureAdvectionRepresentation::SetVisibility(bool visible)
{
  this->Superclass::SetVisibility(visible);
  this->Pipeline->GetVolume()->SetVisibility(visible);
}

void vtkCurvilinearTextureAdvectionRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StepsPerFrame: " << this->StepsPerFrame << "\n";
  os << indent << "WarnedCellColors: " << this->WarnedCellColors << "\n";
  os << indent << "Focus: " << this->Focus.GetPointer() << "\n";
  os << indent << "Pipeline:\n";
  this->Pipeline->PrintSelf(os, indent.GetNextIndent());
}
