// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGPUTextureAdvector.h"

#include "BlockAtlasKernel.h"
#include "CurviFlowGPUVelocitySlots.h"

#include "vtkGPUTextureAdvectorPassScope.h"

#include "TextureAdvectionKernel.h"

#include "vtkCurviFlowGPUContext.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureAdvectionFS.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <vector>

vtkStandardNewMacro(vtkGPUTextureAdvector);

vtkGPUTextureAdvector::vtkGPUTextureAdvector()
  : GPU(vtkSmartPointer<vtkCurviFlowGPUContext>::New())
  , Stored(new curviflow::GPUVelocitySlots)
{
}

vtkGPUTextureAdvector::~vtkGPUTextureAdvector()
{
  this->ReleaseGraphicsResources(this->GPU->GetRenderWindow());
}

void vtkGPUTextureAdvector::SetRenderWindow(vtkRenderWindow* window)
{
  this->ReleaseGraphicsResources(this->GPU->GetRenderWindow());
  this->GPU->SetRenderWindow(window);
  this->Modified();
}

vtkRenderWindow* vtkGPUTextureAdvector::GetRenderWindow()
{
  return this->GPU->GetRenderWindow();
}

bool vtkGPUTextureAdvector::Fail(const std::string& why)
{
  this->LastError = why;
  return false;
}

vtkOpenGLRenderWindow* vtkGPUTextureAdvector::Context()
{
  if (!this->GPU->IsUsable() && !this->GPU->Initialize())
  {
    this->LastError = this->GPU->GetStatusMessage();
    return nullptr;
  }
  if (!this->GPU->MakeCurrent())
  {
    this->LastError = "the OpenGL context cannot be made current";
    return nullptr;
  }
  return vtkOpenGLRenderWindow::SafeDownCast(this->GPU->GetRenderWindow());
}

const char* vtkGPUTextureAdvector::GetRendererName() const
{
  return this->GPU->IsUsable() ? this->GPU->GetRendererName() : "";
}

bool vtkGPUTextureAdvector::IsSoftwareRasterizer() const
{
  return this->GPU->IsUsable() && this->GPU->IsSoftwareRasterizer();
}

bool vtkGPUTextureAdvector::Initialize()
{
  return this->Context() != nullptr;
}

vtkSmartPointer<vtkTextureObject> vtkGPUTextureAdvector::NewTexture(
  int components, unsigned int internalFormat, const void* data, int vtkType, float border)
{
  auto tex = vtkSmartPointer<vtkTextureObject>::New();
  tex->SetContext(this->Context());
  if (internalFormat)
  {
    tex->SetInternalFormat(internalFormat);
  }
  // Values: the inflow value as border colour pads the texture (see TextureAdvectionKernel.h);
  // velocities are extended constant beyond the faces.
  const int wrap =
    components == 1 ? vtkTextureObject::ClampToBorder : vtkTextureObject::ClampToEdge;
  tex->SetWrapS(wrap);
  tex->SetWrapT(wrap);
  tex->SetWrapR(wrap);
  tex->SetBorderColor(border, border, border, border);
  const int filter =
    this->HardwareInterpolation ? vtkTextureObject::Linear : vtkTextureObject::Nearest;
  tex->SetMinificationFilter(filter);
  tex->SetMagnificationFilter(filter);
  if (!tex->Create3DFromRaw(
        this->Dims[0], this->Dims[1], this->Dims[2], components, vtkType, const_cast<void*>(data)))
  {
    return nullptr;
  }
  return tex;
}

bool vtkGPUTextureAdvector::TakeShape(const curviflow::AdvectionField& field)
{
  if (!this->Context())
  {
    return false;
  }
  const std::int64_t n = field.NumberOfTexels();
  if (n <= 0 || !field.Velocity)
  {
    return this->Fail("empty velocity field");
  }
  GLint max3d = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3d);
  for (int a = 0; a < 3; ++a)
  {
    if (field.Dims[a] > max3d)
    {
      return this->Fail(
        "the texture is larger than GL_MAX_3D_TEXTURE_SIZE (" + std::to_string(max3d) + ")");
    }
    this->Dims[a] = field.Dims[a];
    this->Periodic[a] = field.Periodic[a];
  }
  this->Atlas.reset();
  this->BlockPeriodic.clear();
  this->HaloIndex = this->Gathers = this->HaloSpare = this->HaloFrame = this->FrameMaps = nullptr;
  this->ForgetStored();
  this->Velocity = nullptr;
  this->ForgetValues();
  return true;
}

bool vtkGPUTextureAdvector::SetField(const curviflow::AdvectionField& field)
{
  if (!this->TakeShape(field))
  {
    return false;
  }
  this->Velocity = this->NewTexture(4, GL_RGBA32F, VelocityRGBA(field).data(), VTK_FLOAT);
  return this->Velocity ? true : this->Fail("cannot create the velocity texture");
}

void vtkGPUTextureAdvector::ForgetStored()
{
  this->Stored->Clear(this->GPU->GetRenderWindow());
  this->Later = nullptr;
  this->IntervalStart = this->IntervalLength = 0.0;
}

bool vtkGPUTextureAdvector::UploadStoredVelocity(
  long long key, const curviflow::AdvectionField& field, const long long keep[2])
{
  vtkOpenGLRenderWindow* ctx = this->Context();
  if (!ctx)
  {
    return false;
  }
  const bool same = this->Stored->Resident() > 0 && !this->Atlas &&
    std::equal(field.Dims, field.Dims + 3, this->Dims) &&
    std::equal(field.Periodic, field.Periodic + 3, this->Periodic);
  if (!same && !this->TakeShape(field)) // a new field: nothing resident
  {
    return false;
  }
  if (!field.Velocity)
  {
    return this->Fail("empty velocity field");
  }
  std::string error;
  const auto make = [this]() { return this->NewTexture(4, GL_RGBA32F, nullptr, VTK_FLOAT); };
  return this->Stored->Upload(ctx, key, field, keep, make, error) ? true : this->Fail(error);
}

bool vtkGPUTextureAdvector::BindInterval(
  long long earlier, double earlierTime, long long later, double laterTime)
{
  vtkTextureObject* a = this->Stored->Find(earlier);
  vtkTextureObject* b = this->Stored->Find(later);
  if (!a || !b || !(laterTime > earlierTime))
  {
    return this->Fail("BindInterval needs two resident stored steps at increasing times");
  }
  this->Velocity = a;
  this->Later = b;
  this->IntervalStart = earlierTime;
  this->IntervalLength = laterTime - earlierTime;
  return true;
}

int vtkGPUTextureAdvector::GetResidentStoredVelocities() const
{
  return this->Stored->Resident();
}

long long vtkGPUTextureAdvector::GetStoredVelocityUploads() const
{
  return this->Stored->Uploads();
}

std::vector<float> vtkGPUTextureAdvector::VelocityRGBA(const curviflow::AdvectionField& field)
{
  std::vector<float> rgba(static_cast<std::size_t>(4 * field.NumberOfTexels()));
  curviflow::PackVelocityRGBA(field, rgba.data());
  return rgba;
}

void vtkGPUTextureAdvector::ForgetValues()
{
  this->Values[0] = this->Values[1] = nullptr;
  this->Injection = this->Noise = nullptr;
  this->Predictors[0] = this->Predictors[1] = this->Display = nullptr;
  this->LevelSet = this->Lagrangian = false;
}

bool vtkGPUTextureAdvector::SetValues(const float* values, float inflow)
{
  this->Inflow = inflow;
  if (!this->Velocity || !this->Context())
  {
    return this->Fail("SetField first");
  }
  const unsigned int format = this->TexturePrecision == vtkTextureAdvection::UINT8
    ? GL_R8
    : (this->TexturePrecision == vtkTextureAdvection::FLOAT16 ? GL_R16F : GL_R32F);
  for (int i = 0; i < 2; ++i)
  {
    this->Values[i] = this->NewTexture(1, format, values, VTK_FLOAT, this->Inflow);
    if (!this->Values[i])
    {
      return this->Fail("cannot create the value textures");
    }
  }
  this->Current = 0;
  return true;
}

bool vtkGPUTextureAdvector::SetInjection(const float* values)
{
  if (!values)
  {
    this->Injection = nullptr;
    return true;
  }
  if (!this->Velocity || !this->Context())
  {
    return this->Fail("SetField first");
  }
  this->Injection = this->NewTexture(1, GL_R32F, values, VTK_FLOAT);
  return this->Injection ? true : this->Fail("cannot create the injection texture");
}

bool vtkGPUTextureAdvector::Advance(int steps, const curviflow::AdvectionStepOptions& o,
  void (*blendNoise)(int, float*, void*), void* user)
{
  vtkOpenGLRenderWindow* ctx = this->Context();
  if (!ctx)
  {
    return false;
  }
  if (!this->Values[0] || !this->Velocity)
  {
    return this->Fail("SetField and SetValues first");
  }
  if (o.InflowValue != this->Inflow)
  {
    return this->Fail(
      "the inflow value differs from the one given to SetValues (the border colour)");
  }
  vtkShaderProgram* prog = this->ReadyProgram();
  if (!prog)
  {
    return false;
  }
  const bool blend = o.BlendWeight > 0.0f && blendNoise;
  std::vector<float> noise;
  if (blend)
  {
    noise.resize(std::size_t(this->Dims[0]) * this->Dims[1] * this->Dims[2]);
  }

  const vtkGPUTextureAdvectorPassScope scope(ctx, this->Framebuffer, this->Dims[0], this->Dims[1]);

  const bool maccormack = o.Scheme == curviflow::AdvectionScheme::MacCormack;
  bool ok = !maccormack || this->PreparePredictors();
  for (int step = 0; step < steps && ok; ++step)
  {
    if (blend)
    {
      blendNoise(step, noise.data(), user);
      this->Noise = this->NewTexture(1, GL_R32F, noise.data(), VTK_FLOAT);
      ok = this->Noise != nullptr;
    }
    vtkTextureObject* src = this->Values[this->Current];
    vtkTextureObject* dst = this->Values[1 - this->Current];
    if (maccormack)
    {
      // Predictor, reverse predictor (transport only), then the limited corrector.
      // (Blocks: each pass's ghosts refreshed before the next pass reads them.)
      ok = ok &&
        this->DrawPass(prog, src, this->Predictors[0], curviflow::TransportOnly(o, false), false,
          false, Pass::Advect) &&
        (!this->Atlas || this->RefreshHalo(prog, this->Predictors[0], this->HaloSpare));
      ok = ok &&
        this->DrawPass(prog, this->Predictors[0], this->Predictors[1],
          curviflow::TransportOnly(o, true), false, false, Pass::Advect) &&
        (!this->Atlas || this->RefreshHalo(prog, this->Predictors[1], this->HaloSpare));
    }
    ok = ok &&
      this->DrawPass(
        prog, src, dst, o, o.InjectsAt(step), blend, maccormack ? Pass::Correction : Pass::Advect);
    this->Current = 1 - this->Current;
    ok = ok && this->RefreshValues(prog);
    if (ok && o.RenormalisesAfter(step))
    {
      ok = this->DrawPass(prog, this->Values[this->Current], this->Values[1 - this->Current], o,
        false, false, Pass::Renormalise);
      this->Current = 1 - this->Current;
      ok = ok && this->RefreshValues(prog);
    }
  }
  // A level set is shown as dye: its display texture follows every advance.
  this->LevelSet = o.LevelSetBand > 0.0f;
  this->Lagrangian = false;
  if (ok && this->LevelSet)
  {
    if (!this->Display)
    {
      this->Display = this->NewTexture(1, GL_R32F, nullptr, VTK_FLOAT, 0.0f);
    }
    ok = this->Display &&
      this->DrawPass(
        prog, this->Values[this->Current], this->Display, o, false, false, Pass::ToDye);
  }
  return ok;
}

vtkShaderProgram* vtkGPUTextureAdvector::ReadyProgram()
{
  vtkOpenGLRenderWindow* ctx = this->Context();
  if (!this->Quad)
  {
    this->Quad.reset(new vtkOpenGLQuadHelper(ctx, nullptr, vtkTextureAdvectionFS, ""));
  }
  else
  {
    ctx->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
  }
  vtkShaderProgram* prog = this->Quad->Program;
  if (!prog || !prog->GetCompiled())
  {
    this->Fail("the advection shader did not compile");
    return nullptr;
  }
  if (!this->Framebuffer)
  {
    this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Framebuffer->SetContext(ctx);
  }
  return prog;
}

void vtkGPUTextureAdvector::SetTraceUniforms(
  vtkShaderProgram* prog, const curviflow::AdvectionStepOptions& o)
{
  const int dims[3] = { this->Dims[0], this->Dims[1], this->Dims[2] };
  const int per[3] = { this->Periodic[0], this->Periodic[1], this->Periodic[2] };
  const int origin[3] = { 0, 0, 0 };
  prog->SetUniform1iv("dimsArr", 3, dims);
  prog->SetUniform1iv("periodicArr", 3, per);
  prog->SetUniform1iv("originArr", 3, origin);
  prog->SetUniformf("dt", static_cast<float>(o.TimeStep));
  prog->SetUniformi("method", static_cast<int>(o.Method));
  prog->SetUniformi("maxSubSteps", o.SubSteps.MaximumSubSteps);
  prog->SetUniformf("subStepTexels", static_cast<float>(o.SubSteps.MaximumTexels));
  prog->SetUniformi("hardware", this->HardwareInterpolation ? 1 : 0);
  // Unsteady: times from the earlier step's, in double on the host (float in the shader).
  prog->SetUniformi("unsteady", this->Later ? 1 : 0);
  prog->SetUniformf("traceTime", static_cast<float>(o.EndTime - this->IntervalStart));
  prog->SetUniformf("interval", static_cast<float>(this->Later ? this->IntervalLength : 1.0));
}

bool vtkGPUTextureAdvector::DrawSlices(vtkShaderProgram* prog, vtkTextureObject* dst)
{
  if (this->Atlas)
  {
    this->SetBlockUniforms(prog);
  }
  else
  {
    prog->SetUniformi("numberOfBlocks", 0);
  }
  for (int z = 0; z < this->Dims[2]; ++z)
  {
    // Attach slice z of the destination 3D texture as the only colour target.
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, dst->GetHandle(), 0, z);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    {
      return this->Fail("the framebuffer for a slice of the 3D texture is incomplete");
    }
    prog->SetUniformi("slice", z);
    this->Quad->Render();
  }
  return true;
}

bool vtkGPUTextureAdvector::PreparePredictors()
{
  for (auto& t : this->Predictors)
  {
    if (!t)
    {
      t = this->NewTexture(1, GL_R32F, nullptr, VTK_FLOAT, this->Inflow);
      if (!t)
      {
        return this->Fail("cannot create the MacCormack predictor textures");
      }
    }
  }
  return true;
}

bool vtkGPUTextureAdvector::DrawPass(vtkShaderProgram* prog, vtkTextureObject* src,
  vtkTextureObject* dst, const curviflow::AdvectionStepOptions& o, bool inject, bool blend,
  Pass pass)
{
  const bool correction = pass == Pass::Correction;
  vtkOpenGLRenderWindow* ctx = this->Context();
  ctx->GetShaderCache()->ReadyShaderProgram(prog);
  inject = inject && this->Injection;
  src->Activate();
  this->Velocity->Activate();
  prog->SetUniformi("valuesTex", src->GetTextureUnit());
  prog->SetUniformi("velocityTex", this->Velocity->GetTextureUnit());
  if (this->Later)
  {
    this->Later->Activate();
    prog->SetUniformi("laterTex", this->Later->GetTextureUnit());
  }
  if (inject)
  {
    this->Injection->Activate();
    prog->SetUniformi("injectionTex", this->Injection->GetTextureUnit());
  }
  if (blend && this->Noise)
  {
    this->Noise->Activate();
    prog->SetUniformi("blendTex", this->Noise->GetTextureUnit());
  }
  if (correction)
  {
    this->Predictors[0]->Activate();
    this->Predictors[1]->Activate();
    prog->SetUniformi("hatTex", this->Predictors[0]->GetTextureUnit());
    prog->SetUniformi("tildeTex", this->Predictors[1]->GetTextureUnit());
  }
  this->SetTraceUniforms(prog, o);
  prog->SetUniformf("inflow", o.InflowValue);
  prog->SetUniformf("keep", 1.0f - o.Attenuation);
  prog->SetUniformi("useInjection", inject ? 1 : 0);
  prog->SetUniformi("useBlend", blend ? 1 : 0);
  prog->SetUniformf("blendWeight", o.BlendWeight);
  prog->SetUniformi("pass", static_cast<int>(pass));
  prog->SetUniformf("band", o.LevelSetBand > 0.0f ? o.LevelSetBand : 1.0f);
  prog->SetUniformf("interfaceWidth", o.InterfaceWidth);
  const bool ok = this->DrawSlices(prog, dst);
  src->Deactivate();
  this->Velocity->Deactivate();
  if (this->Later)
  {
    this->Later->Deactivate();
  }
  if (inject)
  {
    this->Injection->Deactivate();
  }
  if (blend && this->Noise)
  {
    this->Noise->Deactivate();
  }
  if (correction)
  {
    this->Predictors[0]->Deactivate();
    this->Predictors[1]->Deactivate();
  }
  return ok;
}

bool vtkGPUTextureAdvector::Download(float* values)
{
  if (!this->Values[this->Current] || !this->Context())
  {
    return this->Fail("nothing to download");
  }
  vtkTextureObject* tex = this->Values[this->Current];
  tex->Activate();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_3D, 0, GL_RED, GL_FLOAT, values);
  tex->Deactivate();
  return glGetError() == GL_NO_ERROR ? true : this->Fail("reading the texture back failed");
}

vtkTextureObject* vtkGPUTextureAdvector::GetCurrentTexture()
{
  return (this->LevelSet || this->Lagrangian) ? this->Display : this->Values[this->Current];
}

void vtkGPUTextureAdvector::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Stored->Clear(window);
  this->Later = nullptr;
  for (auto* t : { &this->Velocity, &this->Values[0], &this->Values[1], &this->Injection,
         &this->HaloIndex, &this->Gathers, &this->HaloSpare, &this->HaloFrame, &this->FrameMaps,
         &this->Noise, &this->Predictors[0], &this->Predictors[1], &this->Display,
         &this->Coords[0][0], &this->Coords[0][1], &this->Coords[1][0], &this->Coords[1][1],
         &this->SetNoise[0], &this->SetNoise[1] })
  {
    if (*t)
    {
      (*t)->ReleaseGraphicsResources(window);
      *t = nullptr;
    }
  }
  if (this->Framebuffer)
  {
    this->Framebuffer->ReleaseGraphicsResources(window);
    this->Framebuffer = nullptr;
  }
  if (this->Quad)
  {
    this->Quad->ReleaseGraphicsResources(window);
    this->Quad.reset();
  }
}

void vtkGPUTextureAdvector::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RenderWindow: " << this->GPU->GetRenderWindow() << "\n";
  os << indent << "HardwareInterpolation: " << this->HardwareInterpolation << "\n";
  const char* precisions[3] = { "Float32", "Float16", "UInt8" };
  os << indent << "TexturePrecision: " << precisions[this->TexturePrecision] << "\n";
  os << indent << "Dimensions: " << this->Dims[0] << " " << this->Dims[1] << " " << this->Dims[2]
     << "\n";
  os << indent << "StoredVelocities: " << this->Stored->Resident() << " resident, "
     << this->Stored->Uploads() << " uploads\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
