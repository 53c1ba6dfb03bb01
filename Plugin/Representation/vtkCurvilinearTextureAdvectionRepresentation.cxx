// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearTextureAdvectionRepresentation.h"

#include "vtkCToCSpaceResample.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLTextureAdvection.h"
#include "vtkPVLODVolume.h"
#include "vtkPVRenderView.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

vtkStandardNewMacro(vtkCurvilinearTextureAdvectionRepresentation);

namespace
{
/// Bounds of a data set or of a composite's leaves; false when there is nothing.
bool DataBoundsOf(vtkDataObject* data, double bounds[6])
{
  vtkMath::UninitializeBounds(bounds);
  if (auto* ds = vtkDataSet::SafeDownCast(data))
  {
    ds->GetBounds(bounds);
    return vtkMath::AreBoundsInitialized(bounds);
  }
  auto* cds = vtkCompositeDataSet::SafeDownCast(data);
  if (!cds)
  {
    return false;
  }
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(cds->NewIterator());
  bool any = false;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto* leaf = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
    if (!leaf || leaf->GetNumberOfPoints() == 0)
    {
      continue;
    }
    double b[6];
    leaf->GetBounds(b);
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = any ? std::min(bounds[2 * a], b[2 * a]) : b[2 * a];
      bounds[2 * a + 1] = any ? std::max(bounds[2 * a + 1], b[2 * a + 1]) : b[2 * a + 1];
    }
    any = true;
  }
  return any;
}
}

vtkCurvilinearTextureAdvectionRepresentation::vtkCurvilinearTextureAdvectionRepresentation()
{
  this->Advection->SetInputConnection(this->CSpace->GetOutputPort());
  this->Mapper->SetTextureConnection(this->Advection->GetOutputPort());
  // A plain vtkVolume (the base's LOD volume does not hand custom mappers their render).
  this->Property->SetInterpolationTypeToLinear(); // (vtkVolumeProperty's default is nearest)
  this->Volume->SetProperty(this->Property);
  this->Volume->SetMapper(this->Mapper);
  vtkMath::UninitializeBounds(this->DataBounds);
}

vtkCurvilinearTextureAdvectionRepresentation::~vtkCurvilinearTextureAdvectionRepresentation()
{
  this->Mapper->SetAnimation(nullptr);
}

int vtkCurvilinearTextureAdvectionRepresentation::FillInputPortInformation(
  int, vtkInformation* info)
{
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
    this->Mapper->SetInputConnection(producer);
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
  if (this->VectorsName.empty())
  {
    this->CSpace->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
  }
  else
  {
    this->CSpace->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, this->VectorsName.c_str());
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

void vtkCurvilinearTextureAdvectionRepresentation::SetTexelsPerStep(double texels)
{
  this->Advection->SetTexelsPerStep(texels);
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
  // The mapper advances the GPU texture itself; a still picture needs no animation.
  this->Mapper->SetStepsPerFrame(steps);
  this->Mapper->SetAnimation(steps > 0 ? this->Advection.GetPointer() : nullptr);
}

void vtkCurvilinearTextureAdvectionRepresentation::SetVisibility(bool visible)
{
  this->Superclass::SetVisibility(visible);
  this->Volume->SetVisibility(visible);
}

void vtkCurvilinearTextureAdvectionRepresentation::SetShade(bool shade)
{
  this->Property->SetShade(shade);
}

void vtkCurvilinearTextureAdvectionRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VectorsName: " << (this->VectorsName.empty() ? "(active)" : this->VectorsName)
     << "\n";
  os << indent << "Mapper: " << this->Mapper << "\n";
}
