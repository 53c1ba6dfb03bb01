// SPDX-License-Identifier: BSD-3-Clause
#include "vtkOpenGLTextureAdvection.h"

#include "BlockAtlasKernel.h"
#include "BlockCoordinateKernel.h"
#include "LagrangianNoiseKernel.h"
#include "TextureAdvectionKernel.h"
#include "vtkCurvilinearTextureProvider.h"
#include "vtkDataObject.h"
#include "vtkGPUTextureAdvector.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseKey.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderWindow.h"
#include "vtkWeakPointer.h"

#include <string>

#include <algorithm>
#include <cstring>

namespace
{
/**
 * The GPU advection as the slice mapper's texture provider (see GetTextureProvider()): it
 * hands over the advection's current GPU texture when that lives in the mapper's context, and
 * never sets the advection's window, updates or advances it.
 */
class vtkTextureAdvectionProvider : public vtkCurvilinearTextureProvider
{
public:
  static vtkTextureAdvectionProvider* New();
  vtkTypeMacro(vtkTextureAdvectionProvider, vtkCurvilinearTextureProvider);

  vtkWeakPointer<vtkOpenGLTextureAdvection> Advection;
  std::string Error;

  vtkTextureObject* RequestTexture(vtkOpenGLRenderWindow* window) override
  {
    vtkOpenGLTextureAdvection* adv = this->Advection;
    if (!adv)
    {
      this->Error = "The texture provider's advection no longer exists.";
      return nullptr;
    }
    if (!window || adv->GetRenderWindow() != window)
    {
      this->Error = std::string("The advection's GPU texture is not in this render window's "
                                "OpenGL context (the advection computes in ") +
        (adv->GetRenderWindow() ? "another window's context" : "no context yet") +
        "): call SetRenderWindow(<the mapper's render window>) on the advection before "
        "updating it.";
      return nullptr;
    }
    vtkTextureObject* tex = adv->RanOnGPU() ? adv->GetAdvector()->GetCurrentTexture() : nullptr;
    if (!tex)
    {
      this->Error = std::string("The advection holds no GPU texture (its last update ran on the ") +
        adv->GetLastBackend() +
        ", or its graphics resources were released): update it with the GPU backend.";
    }
    return tex;
  }

  vtkDataObject* GetTextureMetaData() override
  {
    return this->Advection ? this->Advection->GetOutputDataObject(0) : nullptr;
  }

  const char* GetLastError() override { return this->Error.c_str(); }

  bool GetBlockLayout(
    std::vector<std::array<int, 3>>& origin, std::vector<std::array<int, 3>>& texels) override
  {
    return this->Advection && this->Advection->GetBlockLayout(origin, texels);
  }

  void ReleaseGraphicsResources(vtkWindow* window) override
  {
    // Only the context the advection's GPU state lives in (another window's going away
    // leaves it alone).
    if (this->Advection && window && window == this->Advection->GetRenderWindow())
    {
      this->Advection->ReleaseGraphicsResources(window);
    }
  }

  vtkTextureObject* GetTextureOf(vtkDataObject* data, vtkOpenGLRenderWindow* window) override
  {
    vtkOpenGLTextureAdvection* adv = this->Advection;
    // Only the advection's own output, as computed: not advanced since, in this context.
    if (!adv || !data || data != adv->GetOutputDataObject(0) ||
      adv->GetAdvector()->GetRenderWindow() != window || !adv->HoldsOutputOnGPU())
    {
      return nullptr;
    }
    return adv->GetAdvector()->GetCurrentTexture();
  }

protected:
  vtkTextureAdvectionProvider() = default;
  ~vtkTextureAdvectionProvider() override = default;
};
vtkStandardNewMacro(vtkTextureAdvectionProvider);
}

vtkStandardNewMacro(vtkOpenGLTextureAdvection);

bool vtkOpenGLTextureAdvection::HoldsBlocksOnGPU() const
{
  return this->BlocksOnGPU && this->RanOnGPU() && this->Advector->GetAtlas();
}

bool vtkOpenGLTextureAdvection::GetBlockLayout(
  std::vector<std::array<int, 3>>& origin, std::vector<std::array<int, 3>>& texels) const
{
  origin.clear();
  texels.clear();
  if (!this->HoldsBlocksOnGPU())
  {
    return false;
  }
  const curviflow::BlockAtlas& atlas = *this->Advector->GetAtlas();
  for (std::size_t b = 0; b < atlas.Layouts.size(); ++b)
  {
    const curviflow::HaloLayout& l = atlas.Layouts[b];
    const std::array<int, 3>& o = atlas.Origin[b];
    origin.push_back({ { o[0] + l.Lower[0], o[1] + l.Lower[1], o[2] + l.Lower[2] } });
    texels.push_back(l.Texels);
  }
  return true;
}

bool vtkOpenGLTextureAdvection::HoldsOutputOnGPU() const
{
  return this->AnimationSteps == 0 && this->RanOnGPU();
}

bool vtkOpenGLTextureAdvection::RanOnGPU() const
{
  return this->GPUValueCount > 0 && this->Backend == GPU &&
    std::strcmp(this->LastBackend, "GPU") == 0;
}

int vtkOpenGLTextureAdvection::RequestData(
  vtkInformation* request, vtkInformationVector** inputs, vtkInformationVector* outputs)
{
  this->BlocksOnGPU = false;
  const int ok = this->Superclass::RequestData(request, inputs, outputs);
  if (vtkMultiBlockDataSet::GetData(outputs, 0) && !this->BlocksOnGPU)
  {
    this->GPUValueCount = 0; // blocks advected alone: the GPU holds the last block only
  }
  // The output's values stay on the GPU too: a slice mapper in the same context draws them
  // from there.
  if (vtkDataObject* output = vtkDataObject::GetData(outputs, 0))
  {
    if (ok && this->HoldsOutputOnGPU())
    {
      output->GetInformation()->Set(
        vtkCurvilinearTextureProvider::TEXTURE_PROVIDER(), this->GetTextureProvider());
    }
    else
    {
      output->GetInformation()->Remove(vtkCurvilinearTextureProvider::TEXTURE_PROVIDER());
    }
  }
  return ok;
}

vtkCurvilinearTextureProvider* vtkOpenGLTextureAdvection::GetTextureProvider()
{
  if (!this->TextureProvider)
  {
    auto provider = vtkSmartPointer<vtkTextureAdvectionProvider>::New();
    provider->Advection = this;
    this->TextureProvider = provider;
  }
  return this->TextureProvider;
}

vtkOpenGLTextureAdvection::vtkOpenGLTextureAdvection()
  : Advector(vtkSmartPointer<vtkGPUTextureAdvector>::New())
{
}

vtkOpenGLTextureAdvection::~vtkOpenGLTextureAdvection()
{
  this->ReleaseGraphicsResources(this->Advector->GetRenderWindow());
}

void vtkOpenGLTextureAdvection::SetRenderWindow(vtkRenderWindow* window)
{
  if (window && window == this->Advector->GetRenderWindow())
  {
    return; // (the same context: the GPU state stays, no new update is due)
  }
  this->Advector->SetRenderWindow(window);
  this->Modified();
}

vtkRenderWindow* vtkOpenGLTextureAdvection::GetRenderWindow()
{
  return this->Advector->GetRenderWindow();
}

vtkGPUTextureAdvector* vtkOpenGLTextureAdvection::GetAdvector()
{
  return this->Advector;
}

void vtkOpenGLTextureAdvection::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Advector->ReleaseGraphicsResources(window);
}

namespace
{
/// @p steps steps on @p gpu in at most ProgressChunks chunks, @p filter's progress reported
/// after each; @p source's FirstStep follows (the noise callback's state).
constexpr int ProgressChunks = 20;
template <typename Source>
bool AdvanceInChunks(vtkGPUTextureAdvector* gpu, int steps, curviflow::AdvectionStepOptions o,
  void (*noise)(int, float*, void*), Source& source, vtkOpenGLTextureAdvection* filter)
{
  const int chunks = std::max(1, std::min(steps, ProgressChunks));
  bool ok = true;
  for (int c = 0; c < chunks && ok; ++c)
  {
    const int first = steps * c / chunks, last = steps * (c + 1) / chunks;
    source.FirstStep = first;
    o.FirstStep = first;
    ok = gpu->Advance(last - first, o, o.BlendWeight > 0.0f ? noise : nullptr, &source);
    filter->UpdateProgress(double(c + 1) / chunks);
  }
  return ok;
}

struct NoiseSource
{
  const vtkOpenGLTextureAdvection* Self;
  int FirstStep;
  vtkIdType Count;
};
}

/// The noise of every block of an atlas (StepBlocks' noise, each block its own sequence).
struct vtkOpenGLTextureAdvection::BlockNoiseSource
{
  const vtkOpenGLTextureAdvection* Self;
  const curviflow::BlockAtlas* Atlas;
  int FirstStep;
  int Stride;
  std::vector<float> Block;
};

void vtkOpenGLTextureAdvection::FillNoise(int step, float* out, void* user)
{
  auto* src = static_cast<NoiseSource*>(user);
  src->Self->StepNoise(src->FirstStep + step, out, src->Count);
}

void vtkOpenGLTextureAdvection::FillBlockNoise(int step, float* out, void* user)
{
  auto* src = static_cast<BlockNoiseSource*>(user);
  for (std::size_t b = 0; b < src->Atlas->Layouts.size(); ++b)
  {
    src->Block.resize(static_cast<std::size_t>(src->Atlas->Layouts[b].NumberOfTexels()));
    src->Self->StepNoise(src->FirstStep + step + int(b) * src->Stride, src->Block.data(),
      static_cast<vtkIdType>(src->Block.size()));
    curviflow::PackBlock(*src->Atlas, b, src->Block.data(), 1, out);
  }
}

bool vtkOpenGLTextureAdvection::AdvanceOnGPU(int steps)
{
  if (this->GPUValueCount == 0 || this->Backend != GPU)
  {
    this->GPUError = "the last update did not run on the GPU";
    return false;
  }
  NoiseSource source{ this, this->NumberOfSteps + this->AnimationSteps, this->GPUValueCount };
  curviflow::AdvectionStepOptions o = this->StepOptions();
  o.FirstStep = this->NumberOfSteps + this->AnimationSteps;
  BlockNoiseSource blocks{ this, this->Advector->GetAtlas(), o.FirstStep, BlockNoiseSeedStride,
    {} };
  const bool blend = o.BlendWeight > 0.0f;
  const bool ok = this->NoiseOnGPU
    ? this->Advector->AdvanceLagrangianNoise(steps, o.FirstStep, o)
    : (this->BlocksOnGPU
          ? this->Advector->Advance(steps, o, blend ? &FillBlockNoise : nullptr, &blocks)
          : this->Advector->Advance(steps, o, blend ? &FillNoise : nullptr, &source));
  if (!ok)
  {
    this->GPUError = this->Advector->GetLastError();
    return false;
  }
  this->AnimationSteps += steps;
  return true;
}

const char* vtkOpenGLTextureAdvection::GetGPUError() const
{
  return this->GPUError.c_str();
}

bool vtkOpenGLTextureAdvection::AdvectValues(const curviflow::AdvectionField& field,
  std::vector<float>& values, const std::vector<float>& injection, std::size_t block)
{
  if (this->Backend == CPU)
  {
    return this->Superclass::AdvectValues(field, values, injection, block);
  }
  this->GPUValueCount = 0;
  this->AnimationSteps = 0;
  this->NoiseOnGPU = false;
  vtkGPUTextureAdvector* gpu = this->Advector;
  gpu->SetHardwareInterpolation(this->HardwareInterpolation);
  gpu->SetTexturePrecision(this->TexturePrecision);
  curviflow::AdvectionStepOptions o = this->StepOptions();
  bool ok = gpu->Initialize() && gpu->SetField(field) &&
    gpu->SetValues(values.data(), o.InflowValue) &&
    gpu->SetInjection(injection.empty() ? nullptr : injection.data());
  NoiseSource source{ this, 0, static_cast<vtkIdType>(values.size()) };
  ok = ok && AdvanceInChunks(gpu, this->NumberOfSteps, o, &FillNoise, source, this);
  std::vector<float> result(values.size());
  ok = ok && gpu->Download(result.data());
  if (!ok)
  {
    vtkWarningMacro("GPU texture advection is not available (" << gpu->GetLastError()
                                                               << "); using the CPU backend.");
    return this->Superclass::AdvectValues(field, values, injection, block);
  }
  values.swap(result);
  this->LastBackend = "GPU";
  this->GPUValueCount = static_cast<vtkIdType>(values.size());
  return true;
}

bool vtkOpenGLTextureAdvection::AdvectLagrangianNoise(
  const curviflow::AdvectionField& field, std::vector<float>& result)
{
  if (this->Backend == CPU)
  {
    return this->Superclass::AdvectLagrangianNoise(field, result);
  }
  this->GPUValueCount = 0;
  this->AnimationSteps = 0;
  this->NoiseOnGPU = false;
  vtkGPUTextureAdvector* gpu = this->Advector;
  gpu->SetHardwareInterpolation(this->HardwareInterpolation);
  const curviflow::AdvectionStepOptions o = this->StepOptions();
  bool ok = gpu->Initialize() && gpu->SetField(field) &&
    gpu->StartLagrangianNoise(this->LagrangianNoiseSchedule());
  // Advance in chunks so that the progress bar moves.
  const int chunks = std::max(1, std::min(this->NumberOfSteps, 20));
  for (int c = 0; c < chunks && ok; ++c)
  {
    const int first = this->NumberOfSteps * c / chunks;
    const int last = this->NumberOfSteps * (c + 1) / chunks;
    ok = gpu->AdvanceLagrangianNoise(last - first, first, o);
    this->UpdateProgress(double(c + 1) / chunks);
  }
  result.resize(field.NumberOfTexels());
  ok = ok && gpu->DownloadNoise(result.data());
  if (!ok)
  {
    vtkWarningMacro("GPU Lagrangian noise is not available (" << gpu->GetLastError()
                                                              << "); using the CPU backend.");
    return this->Superclass::AdvectLagrangianNoise(field, result);
  }
  this->LastBackend = "GPU";
  this->NoiseOnGPU = true;
  this->GPUValueCount = static_cast<vtkIdType>(result.size());
  return true;
}

bool vtkOpenGLTextureAdvection::StepBlocks(const curviflow::HaloPlan& plan,
  const std::vector<curviflow::AdvectionField>& fields, std::vector<std::vector<float>>& values,
  const std::vector<std::vector<float>>& injection)
{
  this->GPUValueCount = 0;
  this->AnimationSteps = 0;
  this->NoiseOnGPU = false;
  if (this->Backend == CPU)
  {
    return this->Superclass::StepBlocks(plan, fields, values, injection);
  }
  vtkGPUTextureAdvector* gpu = this->Advector;
  gpu->SetTexturePrecision(this->TexturePrecision);
  curviflow::AdvectionStepOptions o = this->StepOptions();
  bool ok = gpu->Initialize() && gpu->SetBlocks(plan, fields);
  const curviflow::BlockAtlas* atlas = gpu->GetAtlas();
  std::vector<float> packed;
  auto pack = [&](const std::vector<std::vector<float>>& blocks)
  {
    packed.assign(static_cast<std::size_t>(atlas->NumberOfTexels()), o.InflowValue);
    for (std::size_t b = 0; b < blocks.size(); ++b)
    {
      curviflow::PackBlock(*atlas, b, blocks[b].data(), 1, packed.data());
    }
    return packed.data();
  };
  ok = ok && gpu->SetValues(pack(values), o.InflowValue) &&
    gpu->SetInjection(injection.empty() ? nullptr : pack(injection));
  BlockNoiseSource source{ this, atlas, 0, BlockNoiseSeedStride, {} };
  ok = ok && AdvanceInChunks(gpu, this->NumberOfSteps, o, &FillBlockNoise, source, this);
  std::vector<float> result(ok ? static_cast<std::size_t>(atlas->NumberOfTexels()) : 0);
  ok = ok && gpu->Download(result.data());
  if (!ok)
  {
    vtkWarningMacro("GPU texture advection of the blocks is not available ("
      << gpu->GetLastError() << "); using the CPU backend.");
    return this->Superclass::StepBlocks(plan, fields, values, injection);
  }
  for (std::size_t b = 0; b < values.size(); ++b)
  {
    curviflow::UnpackBlock(*atlas, b, result.data(), 1, values[b].data());
  }
  this->LastBackend = "GPU";
  this->BlocksOnGPU = true;
  this->GPUValueCount = static_cast<vtkIdType>(result.size());
  return true;
}

bool vtkOpenGLTextureAdvection::StepBlockCoordinates(const curviflow::HaloPlan& plan,
  const std::vector<curviflow::HaloBlock>& blocks,
  const std::vector<curviflow::AdvectionField>& fields,
  std::vector<std::vector<std::vector<float>>>& sets)
{
  this->GPUValueCount = 0;
  this->AnimationSteps = 0;
  this->NoiseOnGPU = false;
  if (this->Backend == CPU)
  {
    return this->Superclass::StepBlockCoordinates(plan, blocks, fields, sets);
  }
  // The identity of every set, for its resets.
  const std::vector<std::vector<float>> identity(sets[0]);
  std::vector<const float*> start;
  for (const std::vector<float>& c : identity)
  {
    start.push_back(c.data());
  }
  vtkGPUTextureAdvector* gpu = this->Advector;
  const curviflow::AdvectionStepOptions o = this->StepOptions();
  const curviflow::NoiseSchedule schedule = this->LagrangianNoiseSchedule();
  bool ok = gpu->Initialize() && gpu->SetBlocks(plan, fields);
  for (std::size_t s = 0; s < sets.size() && ok; ++s)
  {
    ok = gpu->SetBlockCoordinates(int(s), plan, blocks, start);
  }
  for (int step = 0; step < this->NumberOfSteps && ok; ++step)
  {
    for (int s = 0; s < int(sets.size()) && ok; ++s)
    {
      if (sets.size() > 1 && schedule.ResetsBefore(s, step))
      {
        ok = gpu->SetBlockCoordinates(s, plan, blocks, start);
      }
      ok = ok && gpu->StepBlockCoordinates(s, o);
    }
    this->UpdateProgress(double(step + 1) / std::max(this->NumberOfSteps, 1));
  }
  for (std::size_t s = 0; s < sets.size() && ok; ++s)
  {
    std::vector<float*> out;
    for (std::vector<float>& c : sets[s])
    {
      out.push_back(c.data());
    }
    ok = gpu->DownloadBlockCoordinates(int(s), out);
  }
  if (!ok)
  {
    vtkWarningMacro("GPU coordinate advection of the blocks is not available ("
      << gpu->GetLastError() << "); using the CPU backend.");
    for (std::size_t s = 0; s < sets.size(); ++s)
    {
      sets[s] = identity;
    }
    return this->Superclass::StepBlockCoordinates(plan, blocks, fields, sets);
  }
  this->LastBackend = "GPU";
  return true;
}

void vtkOpenGLTextureAdvection::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Backend: " << (this->Backend == GPU ? "GPU" : "CPU") << "\n";
  os << indent << "HardwareInterpolation: " << this->HardwareInterpolation << "\n";
  os << indent << "RenderWindow: " << this->Advector->GetRenderWindow() << "\n";
  os << indent << "AnimationSteps: " << this->AnimationSteps << "\n";
  os << indent << "GPUError: " << (this->GPUError.empty() ? "(none)" : this->GPUError) << "\n";
  os << indent << "Advector: " << this->Advector.GetPointer() << "\n";
  os << indent << "TextureProvider: " << this->TextureProvider.GetPointer() << "\n";
}
