// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTextureAdvection.h"

#include "CellLocationKernel.h"
#include "CurviFlowFieldContract.h"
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

namespace
{
/// The period of each axis of @p image in xi units ((T - 1) * spacing), 0 where not periodic.
void PeriodsOf(vtkImageData* image, double period[3])
{
  int d[3];
  image->GetDimensions(d);
  bool periodic[3];
  curviflow::PeriodicAxes(image, d, periodic);
  const double* spacing = image->GetSpacing();
  for (int a = 0; a < 3; ++a)
  {
    period[a] = periodic[a] ? (d[a] - 1) * spacing[a] : 0.0;
  }
}
}

void vtkTextureAdvection::MakeSeamConsistent(vtkImageData* image, std::vector<float>& tex)
{
  const vtkIdType n = image->GetNumberOfPoints();
  int d[3];
  image->GetDimensions(d);
  bool periodic[3];
  curviflow::PeriodicAxes(image, d, periodic);
  for (int a = 0; a < 3; ++a)
  {
    if (!periodic[a])
    {
      continue;
    }
    for (vtkIdType t = 0; t < n; ++t)
    {
      const int c[3] = { int(t % d[0]), int((t / d[0]) % d[1]), int(t / (vtkIdType(d[0]) * d[1])) };
      if (c[a] == d[a] - 1)
      {
        int z[3] = { c[0], c[1], c[2] };
        z[a] = 0;
        tex[t] = tex[(vtkIdType(z[2]) * d[1] + z[1]) * d[0] + z[0]];
      }
    }
  }
}

vtkTextureAdvection::~vtkTextureAdvection()
{
  this->SetSeedRegionArrayName(nullptr);
}

vtkTextureAdvection::vtkTextureAdvection()
  : BodyLengthsPerStep(curviflow::DefaultBodyLengthsPerStep)
  , MaximumSubSteps(curviflow::DefaultMaximumSubSteps)
  , SubStepTexels(curviflow::DefaultSubStepTexels)
{
  this->SetNumberOfInputPorts(4);
  this->SetInputArrayToProcess(
    1, 2, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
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

void vtkTextureAdvection::SplatDye(
  vtkImageData* image, const double xi[3], std::vector<float>& tex) const
{
  int d[3];
  image->GetDimensions(d);
  const double* sp = image->GetSpacing();
  double period[3];
  PeriodsOf(image, period);
  const double r = this->DyeRadius;
  // Texel ranges per axis (in texel indices, before wrapping).
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    if (d[a] <= 1)
    {
      lo[a] = hi[a] = 0;
      continue;
    }
    lo[a] = int(std::floor((xi[a] - r) / sp[a]));
    hi[a] = int(std::ceil((xi[a] + r) / sp[a]));
    if (period[a] <= 0.0)
    {
      lo[a] = std::max(lo[a], 0);
      hi[a] = std::min(hi[a], d[a] - 1);
    }
  }
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i)
      {
        int t[3] = { i, j, k };
        double q = 0.0;
        for (int a = 0; a < 3; ++a)
        {
          const double o = (d[a] > 1 ? t[a] * sp[a] : 0.0) - xi[a];
          q += o * o;
          if (period[a] > 0.0)
          {
            const int p = d[a] - 1;
            t[a] = ((t[a] % p) + p) % p;
          }
        }
        if (q <= r * r)
        {
          tex[(vtkIdType(t[2]) * d[1] + t[1]) * d[0] + t[0]] = 1.0f;
        }
      }
}

int vtkTextureAdvection::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Each input is needed whole; their extents are compared in RequestData.
  for (int port = 0; port < 4; ++port)
  {
    if (vtkInformation* info = inputVector[port]->GetInformationObject(0))
    {
      if (info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
      {
        info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
          info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
      }
    }
  }
  return 1;
}

bool vtkTextureAdvection::ReadSeedRegion(vtkImageData* image, std::vector<float>& region)
{
  region.clear();
  if (!this->SeedRegionArrayName || !*this->SeedRegionArrayName)
  {
    return true;
  }
  vtkDataArray* a = image->GetPointData()->GetArray(this->SeedRegionArrayName);
  if (!a || a->GetNumberOfComponents() != 1 || a->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    vtkErrorMacro("The seed region '" << this->SeedRegionArrayName
                                      << "' is not a one-component point array of the C-Space "
                                         "image.");
    return false;
  }
  region.resize(a->GetNumberOfTuples());
  vtkIdType inside = 0;
  for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
  {
    const double value = a->GetTuple1(t);
    const float dense = curviflow::DenseSeedValue;
    region[t] = value >= dense ? dense : (value > 0.0 ? 1.0f : 0.0f);
    inside += region[t] > 0.0f;
  }
  if (inside == 0)
  {
    vtkErrorMacro("The seed region '" << this->SeedRegionArrayName << "' holds no texel.");
    return false;
  }
  return true;
}

void vtkTextureAdvection::MakeSparseNoise(
  vtkImageData* image, const float* region, std::vector<float>& tex) const
{
  using curviflow::HashUniform;
  const vtkIdType n = image->GetNumberOfPoints();
  const std::uint64_t seed = static_cast<std::uint64_t>(static_cast<std::int64_t>(this->Seed));
  int d[3];
  image->GetDimensions(d);
  const double r = std::max(this->SpotRadius, 0.5);
  const double spotVolume = (4.0 / 3.0) * 3.14159265358979323846 * r * r * r;
  // Spot centres: anywhere, or at texels of the seed region (jittered by half a texel).
  std::vector<vtkIdType> inside;
  for (vtkIdType t = 0; region && t < n; ++t)
  {
    if (region[t] > 0.0f && region[t] < curviflow::DenseSeedValue)
    {
      inside.push_back(t);
    }
    else if (region[t] >= curviflow::DenseSeedValue)
    {
      tex[t] = 1.0f; // dyed whole
    }
  }
  if (region && inside.empty())
  {
    return; // (only texels dyed whole)
  }
  const double room = region ? double(inside.size()) : double(n);
  const vtkIdType spots =
    std::max<vtkIdType>(1, vtkIdType(std::llround(this->SpotDensity * room / spotVolume)));
  const int reach = int(std::ceil(r));
  for (vtkIdType s = 0; s < spots; ++s)
  {
    double c[3];
    if (region)
    {
      const vtkIdType t =
        inside[std::min<std::size_t>(inside.size() - 1, HashUniform(s, seed + 2) * inside.size())];
      const vtkIdType at[3] = { t % d[0], (t / d[0]) % d[1], t / (vtkIdType(d[0]) * d[1]) };
      for (int a = 0; a < 3; ++a)
      {
        c[a] =
          std::min(std::max(at[a] + HashUniform(3 * s + a, seed + 1) - 0.5, 0.0), double(d[a] - 1));
      }
    }
    else
    {
      for (int a = 0; a < 3; ++a)
      {
        c[a] = HashUniform(3 * s + a, seed + 1) * (d[a] - 1);
      }
    }
    for (int k = std::max(0, int(c[2]) - reach); k <= std::min(d[2] - 1, int(c[2]) + reach + 1);
         ++k)
      for (int j = std::max(0, int(c[1]) - reach); j <= std::min(d[1] - 1, int(c[1]) + reach + 1);
           ++j)
        for (int i = std::max(0, int(c[0]) - reach); i <= std::min(d[0] - 1, int(c[0]) + reach + 1);
             ++i)
        {
          const double q =
            (i - c[0]) * (i - c[0]) + (j - c[1]) * (j - c[1]) + (k - c[2]) * (k - c[2]);
          if (q <= r * r)
          {
            tex[(vtkIdType(k) * d[1] + j) * d[0] + i] = 1.0f;
          }
        }
  }
}

void vtkTextureAdvection::MakeInitialTexture(
  vtkImageData* image, const float* region, std::vector<float>& tex) const
{
  using curviflow::HashUniform;
  const vtkIdType n = image->GetNumberOfPoints();
  tex.assign(n, 0.0f);
  const std::uint64_t seed = static_cast<std::uint64_t>(static_cast<std::int64_t>(this->Seed));
  switch (this->InitialTexture)
  {
    case WHITE_NOISE:
      for (vtkIdType t = 0; t < n; ++t)
      {
        tex[t] = HashUniform(t, seed);
      }
      break;
    case SPARSE_NOISE:
      this->MakeSparseNoise(image, region, tex);
      break;
    case DYE_BOX:
    case DYE_SPHERE:
    {
      // Periodic axes (field data of vtkCToCSpaceResample) wrap: dye placed on a seam shows
      // on both sides of it. Period in xi units: (T - 1) * spacing.
      double period[3];
      PeriodsOf(image, period);
      // Signed offset of xi from the reference along an axis, by the minimum image.
      auto offset = [&](int a, double xi, double ref)
      {
        double o = xi - ref;
        if (period[a] > 0.0)
        {
          o -= period[a] * std::round(o / period[a]);
        }
        return o;
      };
      for (vtkIdType t = 0; t < n; ++t)
      {
        double xi[3];
        image->GetPoint(t, xi); // C-Space coordinates
        bool inside = true;
        if (this->InitialTexture == DYE_BOX)
        {
          for (int a = 0; a < 3; ++a)
          {
            const double lo = this->DyeBox[2 * a], width = this->DyeBox[2 * a + 1] - lo;
            double o = xi[a] - lo; // position relative to the box start
            if (period[a] > 0.0)
            {
              o -= period[a] * std::floor((o + 1e-12) / period[a]);
            }
            inside = inside && o >= -1e-12 && o <= width + 1e-12;
          }
        }
        else
        {
          double q = 0.0;
          for (int a = 0; a < 3; ++a)
          {
            const double o = offset(a, xi[a], this->DyeCenter[a]);
            q += o * o;
          }
          inside = q <= this->DyeRadius * this->DyeRadius;
        }
        tex[t] = inside ? 1.0f : 0.0f;
      }
      break;
    }
    default:
      break;
  }
  MakeSeamConsistent(image, tex);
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
  std::vector<float>& values, const std::vector<float>& injection)
{
  using namespace curviflow;
  const vtkIdType n = static_cast<vtkIdType>(values.size());
  std::vector<float> next(n), noise;
  AdvectionStepOptions o = this->StepOptions();
  const float* source = injection.empty() ? nullptr : injection.data();
  if (o.BlendWeight > 0.0f)
  {
    noise.resize(n);
    o.Blend = noise.data();
  }
  for (int step = 0; step < this->NumberOfSteps; ++step)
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
    this->UpdateProgress(double(step + 1) / std::max(this->NumberOfSteps, 1));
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
  std::vector<float> region;
  if (!this->ReadSeedRegion(input, region))
  {
    return false;
  }
  if (this->InitialTexture == DYE_SEEDS)
  {
    if (!this->SeedDye(input, sources.Grid, sources.Seeds, initial, output))
    {
      return false;
    }
  }
  else
  {
    this->MakeInitialTexture(input, region.empty() ? nullptr : region.data(), initial);
  }
  for (std::size_t t = 0; t < region.size(); ++t)
  {
    initial[t] *= std::min(region[t], 1.0f);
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
  if (this->Mode == PROPERTY)
  {
    if (!this->AdvectProperty(field.Field, initial, result))
    {
      return 0;
    }
  }
  else
  {
    this->AdvectCoordinates(field.Field, initial, result);
  }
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
  os << indent << "NumberOfSteps: " << this->NumberOfSteps << "\n";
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
