// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearTextureAdvectionRepresentation.h"

#include "CurviFlowFieldContract.h"
#include "CurviFlowSceneContext.h"
#include "CurviFlowSetRange.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCompositeDataSet.h"
#include "vtkCurviFlowPipeline.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPVRenderView.h"
#include "vtkPVSession.h"
#include "vtkProcessModule.h"
#include "vtkRenderer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkVolumeProperty.h"

vtkStandardNewMacro(vtkCurvilinearTextureAdvectionRepresentation);

namespace
{
/// Bounds of a data set or of a composite's leaves (uninitialized when there is nothing).
void DataBoundsOf(vtkDataObject* data, double bounds[6])
{
  vtkMath::UninitializeBounds(bounds);
  if (auto* ds = vtkDataSet::SafeDownCast(data))
    ds->GetBounds(bounds);
  else if (auto* cds = vtkCompositeDataSet::SafeDownCast(data))
    cds->GetBounds(bounds);
}

/// A client connected to a pvserver (its session serves no data here; a built-in session, as
/// in pvpython or the GUI alone, does).
bool IsRemoteClient()
{
  auto* session = vtkPVSession::SafeDownCast(vtkProcessModule::GetProcessModule()
      ? vtkProcessModule::GetProcessModule()->GetActiveSession()
      : nullptr);
  return session && !session->HasProcessRole(vtkPVSession::DATA_SERVER);
}

/// Under MPI (@p c with several ranks): the union of every rank's @p bounds on rank 0, where
/// the pipeline gathers the grid and draws it, and none on the other ranks (collective).
void GatheredBounds(vtkMultiProcessController* c, double bounds[6])
{
  if (!c || c->GetNumberOfProcesses() < 2)
    return;
  const bool valid = vtkMath::AreBoundsInitialized(bounds);
  const double low[3] = { valid ? bounds[0] : VTK_DOUBLE_MAX, valid ? bounds[2] : VTK_DOUBLE_MAX,
    valid ? bounds[4] : VTK_DOUBLE_MAX };
  const double high[3] = { valid ? bounds[1] : -VTK_DOUBLE_MAX, valid ? bounds[3] : -VTK_DOUBLE_MAX,
    valid ? bounds[5] : -VTK_DOUBLE_MAX };
  double lo[3], hi[3];
  c->AllReduce(low, lo, 3, vtkCommunicator::MIN_OP);
  c->AllReduce(high, hi, 3, vtkCommunicator::MAX_OP);
  vtkMath::UninitializeBounds(bounds);
  if (c->GetLocalProcessId() == 0 && lo[0] <= hi[0])
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = lo[a];
      bounds[2 * a + 1] = hi[a];
    }
}
}

vtkCurvilinearTextureAdvectionRepresentation::vtkCurvilinearTextureAdvectionRepresentation()
{
  this->SetNumberOfInputPorts(2); // the grid, and optional P-Space dye seeds
  this->Pipeline = vtkSmartPointer<vtkCurviFlowPipeline>::New();
  this->Property->SetInterpolationTypeToLinear(); // (vtkVolumeProperty's default is nearest)
  vtkMath::UninitializeBounds(this->DataBounds);
}

vtkCurvilinearTextureAdvectionRepresentation::~vtkCurvilinearTextureAdvectionRepresentation() =
  default;

void vtkCurvilinearTextureAdvectionRepresentation::SetPipeline(vtkCurviFlowPipeline* pipeline)
{
  if (pipeline && pipeline != this->Pipeline)
  {
    pipeline->SetAnimated(this->StepsPerFrame > 0);
    this->Pipeline = pipeline;
    this->MarkModified();
  }
}

vtkCurviFlowPipeline* vtkCurvilinearTextureAdvectionRepresentation::GetPipeline()
{
  return this->Pipeline;
}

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
    vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
    if (input)
    {
      this->Cache.TakeReference(input->NewInstance());
      this->Cache->ShallowCopy(input);
      DataBoundsOf(this->Cache, this->DataBounds);
    }
  }
  GatheredBounds(this->Pipeline->GetController(), this->DataBounds);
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
  // A time series: the pipeline asks the input's producer for its stored steps itself.
  this->SeriesInput = nullptr;
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  if (in && in->Length(SDDP::TIME_STEPS()) >= 2 && this->GetNumberOfInputConnections(0) == 1)
  {
    this->SeriesInput = this->GetInputConnection(0, 0);
    this->SeriesTime =
      this->GetUpdateTimeValid() ? this->GetUpdateTime() : in->Get(SDDP::TIME_STEPS())[0];
  }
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
    // Under MPI the pipeline gathers the grid to rank 0, which draws it all: rank 0's region
    // for ordered compositing is the whole grid's box, the other ranks' are empty (so other
    // data in the view goes to rank 0 too, and every rank's image composites to rank 0's).
    outInfo->Set(vtkPVRenderView::NEED_ORDERED_COMPOSITING(), 1);
    vtkPVRenderView::SetOrderedCompositingConfiguration(
      inInfo, this, vtkPVRenderView::USE_BOUNDS_FOR_REDISTRIBUTION, this->DataBounds);
    vtkPVRenderView::SetRequiresDistributedRendering(inInfo, this, true);
  }
  else if (request == vtkPVView::REQUEST_RENDER() && IsRemoteClient())
  {
    // A client connected to a pvserver: the server renders this representation (it requires
    // distributed rendering) and holds the data; the client has nothing to draw.
    this->Pipeline->SetVisibility(false);
  }
  else if (request == vtkPVView::REQUEST_RENDER())
  {
    // The delivered grid feeds the pipeline (the texture is made here, before the render;
    // an animation advances here too, never inside the mapper's Render).
    if (this->SeriesInput)
    {
      this->Pipeline->SetInputConnection(this->SeriesInput);
      this->Pipeline->SetAdvectionTime(this->SeriesTime);
    }
    else
      this->Pipeline->SetInputConnection(vtkPVRenderView::GetPieceProducer(inInfo, this));
    this->UpdateTextureProperty();
    if (this->Pipeline->Update() && this->StepsPerFrame > 0 && this->Pipeline->Animates())
    {
      this->Pipeline->Advance(this->StepsPerFrame); // (the GPU's textures, or the CPU's run)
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
  this->Pipeline->AddProps(rview->GetRenderer());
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
  this->Pipeline->RemoveProps(rview->GetRenderer());
  this->Pipeline->SetRenderer(nullptr);
  return this->Superclass::RemoveFromView(view);
}

const char* vtkCurvilinearTextureAdvectionRepresentation::GetAdvectedVectors()
{
  const std::vector<vtkDataObject*> leaves = curviflow::LeavesOf(this->Cache);
  auto* first = leaves.empty() ? nullptr : vtkDataSet::SafeDownCast(leaves[0]);
  this->AdvectedVectors =
    first ? curviflow::ResolveVectors(first, this->Pipeline->GetVectorsName()) : std::string();
  return this->AdvectedVectors.c_str();
}

double* vtkCurvilinearTextureAdvectionRepresentation::GetBodyView()
{
  std::fill(std::begin(this->BodyView), std::end(this->BodyView), 0.0);
  curviflow::ContextOptions options;
  options.VelocityArray = this->GetAdvectedVectors();
  std::string error;
  // (BodyCamera writes the view only where it succeeds.)
  if (this->Cache &&
    !curviflow::BodyCamera(
      this->Pipeline->GetRenderer(), this->Cache, options, this->BodyView, error))
  {
    if (!error.empty())
      vtkWarningMacro(<< "No view of the body: " << error);
  }
  return this->BodyView;
}

void vtkCurvilinearTextureAdvectionRepresentation::SetTau(double tau)
{
  if (!curviflow::InRange(&tau, 1, MinimumTau, MaximumTau))
  {
    vtkErrorMacro(<< curviflow::OutOfRange(
                    "Tau", "", tau, MinimumTau, MaximumTau, this->Pipeline->GetMapper()->GetTau()));
    return;
  }
  this->Pipeline->GetMapper()->SetTau(tau);
  this->MarkModified(); // (the texture is made at render time: the view renders again)
}

void vtkCurvilinearTextureAdvectionRepresentation::SetStepsPerFrame(int steps)
{
  // Animated, the injection pulses so that bands travel along the flow (streaks from steady
  // injection stand still in a steady flow); still, it injects every step.
  if (!curviflow::InRange(&steps, 1, 0, MaximumStepsPerFrame))
  {
    vtkErrorMacro(<< curviflow::OutOfRange("StepsPerFrame", "Steps Per Frame", steps, 0,
                    MaximumStepsPerFrame, this->StepsPerFrame));
    return;
  }
  this->StepsPerFrame = steps;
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
  this->Pipeline->ColorLike(this->Property, byArray ? name : "");
}

void vtkCurvilinearTextureAdvectionRepresentation::SetVisibility(bool visible)
{
  this->Superclass::SetVisibility(visible);
  this->Pipeline->SetVisibility(visible);
}

void vtkCurvilinearTextureAdvectionRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StepsPerFrame: " << this->StepsPerFrame << "\n";
  os << indent << "WarnedCellColors: " << this->WarnedCellColors << "\n";
  os << indent << "BodyView (last asked):";
  for (double v : this->BodyView)
    os << " " << v;
  os << "\n" << indent << "AdvectedVectors (last asked): " << this->AdvectedVectors << "\n";
  os << indent << "Cache: " << this->Cache.GetPointer() << "\n";
  os << indent << "Seeds: " << this->Seeds.GetPointer() << "\n";
  os << indent << "SeriesInput: " << this->SeriesInput.GetPointer() << "\n";
  os << indent << "SeriesTime: " << this->SeriesTime << "\n";
  os << indent << "Pipeline:\n";
  this->Pipeline->PrintSelf(os, indent.GetNextIndent());
}
