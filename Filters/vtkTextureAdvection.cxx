// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTextureAdvection.h"

#include "CellLocationKernel.h"
#include "CurviFlowAdvectionState.h"
#include "CurviFlowFieldContract.h"
#include "CurviFlowThreads.h"
#include "FlowScaleKernel.h"
#include "LevelSetDyeKernel.h"
#include "TextureAdvectionKernel.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <new>

vtkStandardNewMacro(vtkTextureAdvection);

vtkTextureAdvection::~vtkTextureAdvection()
{
  this->SetSeedRegionArrayName(nullptr);
}

vtkTextureAdvection::vtkTextureAdvection()
  : State(new curviflow::AdvectionState)
  , BodyLengthsPerStep(curviflow::DefaultBodyLengthsPerStep)
  , MaximumSubSteps(curviflow::DefaultMaximumSubSteps)
  , SubStepTexels(curviflow::DefaultSubStepTexels)
{
  curviflow::UseThreadedSMPBackend(); // (its loops on threads: CurviFlowThreads.h)
  this->SetNumberOfInputPorts(4);
  this->SetInputArrayToProcess(
    1, 2, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

void vtkTextureAdvection::Modified()
{
  // (A setter assigns before it calls Modified: a change of the steps shows in them.)
  const bool steps =
    this->TrackedSteps[0] != this->NumberOfSteps || this->TrackedSteps[1] != this->ContinuedSteps;
  this->TrackedSteps[0] = this->NumberOfSteps;
  this->TrackedSteps[1] = this->ContinuedSteps;
  if (!steps && this->State)
  {
    this->State->Clear();
  }
  this->Superclass::Modified();
}

void vtkTextureAdvection::PlanRun(vtkInformationVector** inputVector)
{
  using curviflow::AdvectionState;
  const int target = this->NumberOfSteps + this->ContinuedSteps;
  this->LastContinued = this->ContinuesOnCPU() &&
    this->State->CanContinue(AdvectionState::StampsOf(inputVector, AdvectionState::Ports), target);
  if (!this->LastContinued)
  {
    this->State->Clear();
  }
  this->RunFirstStep = this->LastContinued ? this->State->GetSteps() : 0;
  this->RunEndStep = this->LastContinued ? target : this->NumberOfSteps;
}

void vtkTextureAdvection::KeepState(
  vtkInformationVector** inputVector, std::vector<std::vector<float>> values)
{
  using curviflow::AdvectionState;
  this->LastNumberOfSteps = this->RunEndStep;
  if (this->ContinuesOnCPU())
  {
    this->State->Keep(AdvectionState::StampsOf(inputVector, AdvectionState::Ports),
      this->RunEndStep, std::move(values));
  }
}

const std::vector<float>* vtkTextureAdvection::ContinuedValues(std::size_t b) const
{
  return this->LastContinued ? this->State->Block(b) : nullptr;
}

int vtkTextureAdvection::FillInputPortInformation(int port, vtkInformation* info)
{
  const char* types[4] = { "vtkImageData", "vtkImageData", "vtkStructuredGrid", "vtkPolyData" };
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), types[port]);
  if (port < 3) // a multi-block is advected as a whole (BlocksAsOneField)
  {
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  }
  if (port > 0)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkTextureAdvection::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Each input is needed whole; their extents are compared in RequestData.
  curviflow::RequestWholeExtents(inputVector, 4);
  return 1;
}

void vtkTextureAdvection::Quantise(std::vector<float>& v) const
{
  if (this->TexturePrecision == UINT8)
  {
    std::transform(v.begin(), v.end(), v.begin(), curviflow::QuantiseUNorm8);
  }
  else if (this->TexturePrecision == FLOAT16)
  {
    std::transform(v.begin(), v.end(), v.begin(), curviflow::QuantiseHalf);
  }
}

void vtkTextureAdvection::StepNoise(int step, float* noise, vtkIdType n) const
{
  const std::uint64_t seed = std::uint64_t(std::int64_t(this->Seed)) * 1000003u + step + 17u;
  for (vtkIdType t = 0; t < n; ++t)
  {
    noise[t] = curviflow::HashUniform(t, seed);
  }
}

bool vtkTextureAdvection::AdvectValues(const curviflow::AdvectionField& field,
  std::vector<float>& values, const std::vector<float>& injection, std::size_t block)
{
  using namespace curviflow;
  const vtkIdType n = static_cast<vtkIdType>(values.size());
  std::vector<float> next(n), noise;
  AdvectionStepOptions o = this->StepOptions();
  this->AttachDepartures(field, o, block, n);
  const float* source = injection.empty() ? nullptr : injection.data();
  if (o.BlendWeight > 0.0f)
  {
    noise.resize(n);
    o.Blend = noise.data();
  }
  for (int step = this->RunFirstStep; step < this->RunEndStep; ++step)
  {
    if (!noise.empty())
    {
      this->StepNoise(step, noise.data(), n);
    }
    o.Injection = o.InjectsAt(step) ? source : nullptr;
    if (o.Scheme == AdvectionScheme::MacCormack)
    {
      this->MacCormackStep(field, values, next, o);
    }
    else
    {
      vtkSMPTools::For(0, n,
        [&](vtkIdType begin, vtkIdType end)
        { AdvectScalarStep(field, values.data(), next.data(), o, begin, end); });
    }
    values.swap(next);
    if (o.RenormalisesAfter(step))
    {
      const LevelSetDye dye(o);
      vtkSMPTools::For(0, n,
        [&](vtkIdType begin, vtkIdType end)
        { RenormaliseLevelSet(field, dye, values.data(), next.data(), begin, end, true); });
      values.swap(next);
    }
    this->Quantise(values);
    this->UpdateProgress(this->RunProgress(step));
    if (this->GetAbortExecute())
    {
      vtkErrorMacro("Aborted.");
      return false;
    }
  }
  return true;
}

bool vtkTextureAdvection::ReadInitialTexture(
  vtkImageData* texture, const int dims[3], std::vector<float>& initial)
{
  if (!texture)
  {
    vtkErrorMacro("InitialTexture is INPUT_TEXTURE but no texture is connected to port 1.");
    return false;
  }
  int td[3];
  texture->GetDimensions(td);
  if (td[0] != dims[0] || td[1] != dims[1] || td[2] != dims[2])
  {
    vtkErrorMacro("The initial texture has " << td[0] << "x" << td[1] << "x" << td[2]
                                             << " texels, the C-Space image " << dims[0] << "x"
                                             << dims[1] << "x" << dims[2] << ".");
    return false;
  }
  const vtkIdType n = vtkIdType(dims[0]) * dims[1] * dims[2];
  vtkDataArray* s = texture->GetPointData()->GetScalars();
  if (!s && texture->GetPointData()->GetNumberOfArrays() > 0)
  {
    s = texture->GetPointData()->GetArray(0);
  }
  if (!s || s->GetNumberOfTuples() != n)
  {
    vtkErrorMacro("The initial texture has no point scalars.");
    return false;
  }
  initial.resize(n);
  for (vtkIdType t = 0; t < n; ++t)
  {
    const double v = s->GetComponent(t, 0);
    if (!std::isfinite(v))
    {
      vtkErrorMacro("The initial texture has a non-finite value at texel " << t << ".");
      return false;
    }
    initial[t] = static_cast<float>(v);
  }
  return true;
}

bool vtkTextureAdvection::PrepareInitialTexture(vtkImageData* input, const BlockSources& sources,
  const int dims[3], std::vector<float>& initial, vtkImageData* output)
{
  if (this->InitialTexture == INPUT_TEXTURE)
  {
    return this->ReadInitialTexture(sources.Texture, dims, initial);
  }
  // The built-in textures are vtkTextureSeeding's, with this filter's seeding properties.
  vtkNew<vtkTextureSeeding> seeding;
  seeding->SetTexture(this->InitialTexture);
  seeding->SetSeed(this->Seed);
  seeding->SetSpotRadius(this->SpotRadius);
  seeding->SetSpotDensity(this->SpotDensity);
  seeding->SetDyeCenter(this->DyeCenter);
  seeding->SetDyeRadius(this->DyeRadius);
  seeding->SetDyeBox(this->DyeBox);
  seeding->SetSeedRegionArrayName(this->SeedRegionArrayName);
  if (!seeding->SeedBlock(input, sources.Grid, sources.Seeds, initial, output->GetFieldData()))
  {
    vtkErrorMacro(<< seeding->GetLastError());
    return false;
  }
  return true;
}

void vtkTextureAdvection::WarnIgnoredByCoordinates()
{
  if (this->Attenuation > 0.0 || this->ContinuousInjection || this->NoiseBlend > 0.0 ||
    this->Scheme != SEMI_LAGRANGIAN)
  {
    vtkWarningMacro("Attenuation, ContinuousInjection, NoiseBlend and Scheme apply to PROPERTY "
                    "mode only; COORDINATES mode ignores them.");
  }
  if (this->NoiseResetInterval > 0 && this->InitialTexture != WHITE_NOISE)
  {
    vtkWarningMacro("NoiseResetInterval shows Lagrangian noise of its own; the initial texture "
                    "is not used.");
  }
}

void vtkTextureAdvection::AdvectCoordinates(const curviflow::AdvectionField& field,
  const std::vector<float>& initial, std::vector<float>& result)
{
  using namespace curviflow;
  this->WarnIgnoredByCoordinates();
  const curviflow::Integrator method = static_cast<curviflow::Integrator>(this->Integrator);
  const vtkIdType n = static_cast<vtkIdType>(initial.size());
  if (this->NoiseResetInterval > 0)
  {
    if (!this->AdvectLagrangianNoise(field, result))
    {
      result.assign(n, static_cast<float>(this->InflowValue));
    }
    return;
  }
  // Texture coordinates (texel indices) per texel, advected; looked up once at the end.
  std::vector<float> a(3 * n), b(3 * n);
  for (vtkIdType t = 0; t < n; ++t)
  {
    a[3 * t] = float(t % field.Dims[0]);
    a[3 * t + 1] = float((t / field.Dims[0]) % field.Dims[1]);
    a[3 * t + 2] = float(t / (vtkIdType(field.Dims[0]) * field.Dims[1]));
  }
  for (int step = 0; step < this->NumberOfSteps; ++step)
  {
    vtkSMPTools::For(0, n,
      [&](vtkIdType begin, vtkIdType end)
      {
        AdvectCoordinateStep(field, a.data(), b.data(), this->LastTimeStep, method, begin, end,
          this->SubStepRuleInUse());
      });
    a.swap(b);
    this->UpdateProgress(double(step + 1) / std::max(this->NumberOfSteps, 1));
  }
  result.resize(n);
  for (vtkIdType t = 0; t < n; ++t)
  {
    glm::dvec3 p(a[3 * t], a[3 * t + 1], a[3 * t + 2]);
    bool ok = p.x >= 0.0 && CanonicalPosition(field, p);
    const double v = ok ? SampleScalar(field, initial.data(), p, ok) : 0.0;
    result[t] = ok ? static_cast<float>(v) : static_cast<float>(this->InflowValue);
  }
}

void vtkTextureAdvection::StoreResult(
  vtkImageData* input, vtkImageData* output, const std::vector<float>& result)
{
  namespace names = curviflow::names;
  // The input's field data, the seeding results SeedDye put on the output, and the backend.
  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(input->GetFieldData());
  for (const char* name :
    { names::SeedCSpaceCoordinates, names::SeedsLocated, names::SeedsOutside })
  {
    if (vtkAbstractArray* a = output->GetFieldData()->GetAbstractArray(name))
    {
      fd->AddArray(a);
    }
  }
  vtkNew<vtkStringArray> backend;
  backend->SetName(names::AdvectionBackend);
  backend->InsertNextValue(this->LastBackend);
  fd->AddArray(backend);
  output->SetFieldData(fd);
  vtkNew<vtkFloatArray> out;
  out->SetName(names::Texture);
  out->SetNumberOfTuples(static_cast<vtkIdType>(result.size()));
  std::copy(result.begin(), result.end(), out->GetPointer(0));
  output->GetPointData()->SetScalars(out);
}

int vtkTextureAdvection::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  try
  {
    return this->Advect(inputVector, outputVector);
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro("Out of memory advecting the texture: lower MaximumMemory or the texture.");
    return 0;
  }
}

int vtkTextureAdvection::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataObject");
  return 1;
}

vtkTypeBool vtkTextureAdvection::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    return this->RequestDataObject(inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkTextureAdvection::RequestDataObject(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const bool multi = vtkMultiBlockDataSet::SafeDownCast(input) != nullptr;
  vtkDataObject* output = outInfo->Get(vtkDataObject::DATA_OBJECT());
  if (multi && !vtkMultiBlockDataSet::SafeDownCast(output))
  {
    vtkNew<vtkMultiBlockDataSet> mb;
    outInfo->Set(vtkDataObject::DATA_OBJECT(), mb);
  }
  else if (!multi && !vtkImageData::SafeDownCast(output))
  {
    vtkNew<vtkImageData> image;
    outInfo->Set(vtkDataObject::DATA_OBJECT(), image);
  }
  return 1;
}

int vtkTextureAdvection::Advect(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (vtkMultiBlockDataSet::GetData(inputVector[0], 0))
  {
    return this->AdvectMultiBlock(inputVector, outputVector);
  }
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  output->GetFieldData()->Initialize();
  if (!input || !this->CheckProperties(input->GetNumberOfPoints()))
  {
    return 0;
  }
  curviflow::ImageAdvectionField field;
  std::string error;
  if (!curviflow::AdvectionFieldFromImage(input, field, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (!this->PrepareFlowScales(vtkDataObject::GetData(inputVector[2], 0)) ||
    !this->ChooseTimeStep(input, field))
  {
    return 0;
  }
  this->ChooseAttenuation();
  this->PlanRun(inputVector);

  // The output has the input's geometry (CopyStructure resets the output, field data too).
  output->CopyStructure(input);

  std::vector<float> initial;
  const BlockSources sources{ vtkImageData::GetData(inputVector[1], 0),
    vtkStructuredGrid::GetData(inputVector[2], 0), vtkPolyData::GetData(inputVector[3], 0) };
  if (!this->PrepareInitialTexture(input, sources, field.Field.Dims, initial, output))
  {
    return 0;
  }
  const bool dye = this->InitialTexture == DYE_BOX || this->InitialTexture == DYE_SPHERE ||
    this->InitialTexture == DYE_SEEDS;
  if (dye && std::all_of(initial.begin(), initial.end(), [](float v) { return v == 0.0f; }))
  {
    vtkWarningMacro("The dye set is empty (the dye box or sphere lies outside the texture, or no "
                    "seed lies in the grid): the texture will show nothing.");
  }

  std::vector<float> result;
  this->LastBackend = "CPU";
  std::vector<std::vector<float>> working(1);
  if (this->Mode == PROPERTY)
  {
    if (!this->AdvectProperty(field.Field, initial, result, 0, &working[0]))
    {
      return 0;
    }
  }
  else
  {
    this->AdvectCoordinates(field.Field, initial, result);
  }
  this->KeepState(inputVector, std::move(working));
  this->StoreResult(input, output, result);
  vtkNew<vtkDoubleArray> dt;
  dt->SetName("TimeStep");
  dt->InsertNextValue(this->LastTimeStep);
  output->GetFieldData()->AddArray(dt);
  this->MeasureSubSteps({ &field.Field }, output->GetFieldData());
  return 1;
}

void vtkTextureAdvection::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumMemory: " << this->MaximumMemory << " MiB\n";
  os << indent << "CacheDepartures: " << this->CacheDepartures << "\n";
  os << indent << "LastDeparturesCached: " << this->LastDeparturesCached << "\n";
  os << indent << "NumberOfSteps: " << this->NumberOfSteps << "\n";
  os << indent << "ContinuedSteps: " << this->ContinuedSteps << "\n";
  os << indent << "LastNumberOfSteps: " << this->LastNumberOfSteps << "\n";
  os << indent << "LastContinued: " << this->LastContinued << "\n";
  os << indent << "Kept state: " << this->State->GetSteps() << " steps\n";
  os << indent << "TimeStep: " << this->TimeStep << "\n";
  os << indent << "TexelsPerStep: " << this->TexelsPerStep << "\n";
  os << indent << "StepRule: "
     << (this->StepRule == BODY_LENGTHS_PER_STEP ? "BodyLengthsPerStep" : "TexelsPerStep") << "\n";
  os << indent << "BodyLengthsPerStep: " << this->BodyLengthsPerStep << "\n";
  os << indent << "TrailBodyLengths: " << this->TrailBodyLengths << "\n";
  os << indent << "LastReferenceSpeed: " << this->LastReferenceSpeed << "\n";
  os << indent << "LastBodyLength: " << this->LastBodyLength
     << (this->LastBodyFromWalls ? " (walls)" : " (domain)") << "\n";
  os << indent << "LastBodyFromWalls: " << this->LastBodyFromWalls << "\n";
  os << indent << "LastAttenuation: " << this->LastAttenuation << "\n";
  os << indent << "MaximumSubSteps: " << this->MaximumSubSteps << "\n";
  os << indent << "SubStepTexels: " << this->SubStepTexels << "\n";
  os << indent << "LastSubStepMean: " << this->LastSubStepMean << "\n";
  os << indent << "LastSubStepMaximum: " << this->LastSubStepMaximum << "\n";
  os << indent << "LastCappedFraction: " << this->LastCappedFraction << "\n";
  os << indent << "NoiseResetInterval: " << this->NoiseResetInterval << "\n";
  os << indent << "InjectionPeriod: " << this->InjectionPeriod << "\n";
  os << indent << "InjectionSteps: " << this->InjectionSteps << "\n";
  os << indent << "LastTimeStep: " << this->LastTimeStep << "\n";
  const char* integrators[3] = { "Euler", "RK2", "RK4" };
  os << indent << "Integrator: " << integrators[this->Integrator] << "\n";
  const char* schemes[3] = { "SemiLagrangian", "MacCormack", "LevelSet" };
  os << indent << "Scheme: " << schemes[this->Scheme] << "\n";
  os << indent << "LevelSetBand: " << this->LevelSetBand << "\n";
  os << indent << "InterfaceWidth: " << this->InterfaceWidth << "\n";
  os << indent << "ReinitializationInterval: " << this->ReinitializationInterval << "\n";
  os << indent << "Mode: " << (this->Mode == COORDINATES ? "Coordinates" : "Property") << "\n";
  const char* textures[6] = { "WhiteNoise", "SparseNoise", "DyeBox", "DyeSphere", "InputTexture",
    "DyeSeeds" };
  os << indent << "InitialTexture: " << textures[this->InitialTexture] << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "SpotRadius: " << this->SpotRadius << "\n";
  os << indent << "SpotDensity: " << this->SpotDensity << "\n";
  os << indent << "SeedRegionArrayName: "
     << (this->SeedRegionArrayName ? this->SeedRegionArrayName : "(none)") << "\n";
  os << indent << "DyeCenter: " << this->DyeCenter[0] << " " << this->DyeCenter[1] << " "
     << this->DyeCenter[2] << "\n";
  os << indent << "DyeRadius: " << this->DyeRadius << "\n";
  os << indent << "DyeBox: " << this->DyeBox[0] << " " << this->DyeBox[1] << " " << this->DyeBox[2]
     << " " << this->DyeBox[3] << " " << this->DyeBox[4] << " " << this->DyeBox[5] << "\n";
  os << indent << "Attenuation: " << this->Attenuation << "\n";
  os << indent << "ContinuousInjection: " << this->ContinuousInjection << "\n";
  os << indent << "NoiseBlend: " << this->NoiseBlend << "\n";
  os << indent << "InflowValue: " << this->InflowValue << "\n";
  const char* precisions[3] = { "Float32", "Float16", "UInt8" };
  os << indent << "TexturePrecision: " << precisions[this->TexturePrecision] << "\n";
  os << indent << "BlocksAsOneField: " << this->BlocksAsOneField << "\n";
  os << indent << "LastHaloWidth: " << this->LastHaloWidth << "\n";
  os << indent << "LastHaloTexels: " << this->LastHaloTexels << "\n";
  os << indent << "LastBackend: " << this->LastBackend << "\n";
}
