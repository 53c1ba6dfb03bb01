// SPDX-License-Identifier: BSD-3-Clause
// vtkGPUTextureAdvector: several blocks advected as one field in one atlas texture
// (BlockAtlasKernel.h), their ghost texels refreshed after every pass by the shader's exchange
// pass (pass 6), the twin of curviflow::ExchangeAtlas.
#include "vtkGPUTextureAdvector.h"

#include "vtkGPUTextureAdvectorPassScope.h"

#include "BlockAtlasKernel.h"
#include "BlockHaloKernel.h"
#include "TextureAdvectionKernel.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <string>
#include <vector>

namespace
{
/// Gathers per row of the gather table (8 RGBA texels each: a row of 2048 texels).
constexpr int GathersPerTableRow = 256;
/// Blocks the shader's uniform arrays hold (MaxAtlasBlocks in vtkTextureAdvectionFS.glsl).
constexpr int MaximumAtlasBlocks = 64;
}

bool vtkGPUTextureAdvector::SetBlocks(
  const curviflow::HaloPlan& plan, const std::vector<curviflow::AdvectionField>& fields)
{
  if (!this->Context())
  {
    return false;
  }
  if (fields.empty() || fields.size() != plan.Layouts.size())
  {
    return this->Fail("the blocks' fields do not match the halo plan");
  }
  if (fields.size() > std::size_t(MaximumAtlasBlocks))
  {
    return this->Fail("more than " + std::to_string(MaximumAtlasBlocks) + " blocks");
  }
  GLint max3d = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3d);
  auto atlas = std::make_unique<curviflow::BlockAtlas>(curviflow::LayOutBlockAtlas(plan, max3d));
  if (atlas->StackAxis < 0)
  {
    return this->Fail("the blocks side by side along any axis exceed GL_MAX_3D_TEXTURE_SIZE (" +
      std::to_string(max3d) + ")");
  }
  // The atlas's velocity and validity: gaps are holes.
  std::vector<float> rgba(static_cast<std::size_t>(4 * atlas->NumberOfTexels()), 0.0f);
  std::vector<std::array<bool, 3>> periodic;
  for (std::size_t b = 0; b < fields.size(); ++b)
  {
    const curviflow::AdvectionField& f = fields[b];
    const std::int64_t n = f.NumberOfTexels();
    if (n != plan.Layouts[b].NumberOfTexels() || !f.Velocity)
    {
      return this->Fail("block " + std::to_string(b) + "'s field does not match its layout");
    }
    curviflow::PackBlock(*atlas, b, VelocityRGBA(f).data(), 4, rgba.data());
    periodic.push_back({ { f.Periodic[0], f.Periodic[1], f.Periodic[2] } });
  }
  this->HardwareInterpolation = false;
  for (int a = 0; a < 3; ++a)
  {
    this->Dims[a] = atlas->Dims[a];
    this->Periodic[a] = false;
  }
  this->ForgetStored();
  this->Velocity = this->NewTexture(4, GL_RGBA32F, rgba.data(), VTK_FLOAT);
  this->ForgetValues();
  if (!this->Velocity)
  {
    return this->Fail("cannot create the blocks' velocity texture");
  }
  this->BlockPeriodic = periodic;
  this->Atlas = std::move(atlas);
  return this->UploadGathers(plan);
}

bool vtkGPUTextureAdvector::UploadGathers(const curviflow::HaloPlan& plan)
{
  const curviflow::AtlasGathers g =
    curviflow::AtlasGatherTable(*this->Atlas, plan, GathersPerTableRow);
  GLint max2d = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max2d);
  const int width = curviflow::AtlasGathers::Corners * g.PerRow, rows = std::max(g.Rows, 1);
  if (width > max2d || rows > max2d)
  {
    return this->Fail("the halo's gather table (" + std::to_string(plan.NumberOfGathers()) +
      " gathers) is larger than GL_MAX_3D_TEXTURE_SIZE (" + std::to_string(max2d) + ")");
  }
  this->GathersPerRow = g.PerRow;
  this->HaloIndex = this->NewTexture(1, GL_R32F, g.Index.data(), VTK_FLOAT);
  this->HaloFrame = this->NewTexture(1, GL_R32F, g.Frame.data(), VTK_FLOAT);
  this->FrameMaps = nullptr;
  this->HaloSpare = this->NewTexture(1, GL_R32F, nullptr, VTK_FLOAT, this->Inflow);
  std::vector<float> table(g.Table);
  table.resize(std::size_t(4) * width * rows, 0.0f);
  auto gathers = vtkSmartPointer<vtkTextureObject>::New();
  gathers->SetContext(this->Context());
  gathers->SetInternalFormat(GL_RGBA32F);
  gathers->SetMinificationFilter(vtkTextureObject::Nearest);
  gathers->SetMagnificationFilter(vtkTextureObject::Nearest);
  if (!this->HaloIndex || !this->HaloFrame || !this->HaloSpare ||
    !gathers->Create3DFromRaw(width, rows, 1, 4, VTK_FLOAT, table.data()))
  {
    return this->Fail("cannot create the halo exchange's textures");
  }
  this->Gathers = gathers;
  return true;
}

void vtkGPUTextureAdvector::SetBlockUniforms(vtkShaderProgram* prog)
{
  const curviflow::BlockAtlas& atlas = *this->Atlas;
  const int n = static_cast<int>(atlas.Layouts.size());
  std::vector<int> origin(3 * MaximumAtlasBlocks, 0), dims(3 * MaximumAtlasBlocks, 1),
    periodic(3 * MaximumAtlasBlocks, 0);
  for (int b = 0; b < n; ++b)
  {
    for (int a = 0; a < 3; ++a)
    {
      origin[3 * b + a] = atlas.Origin[b][a];
      dims[3 * b + a] = atlas.Layouts[b].Dim(a);
      periodic[3 * b + a] = this->BlockPeriodic[b][a] ? 1 : 0;
    }
  }
  prog->SetUniformi("numberOfBlocks", n);
  prog->SetUniformi("stackAxis", atlas.StackAxis);
  prog->SetUniform1iv("blockOrigin", 3 * MaximumAtlasBlocks, origin.data());
  prog->SetUniform1iv("blockDims", 3 * MaximumAtlasBlocks, dims.data());
  prog->SetUniform1iv("blockPeriodic", 3 * MaximumAtlasBlocks, periodic.data());
}

bool vtkGPUTextureAdvector::RefreshHalo(vtkShaderProgram* prog,
  vtkSmartPointer<vtkTextureObject>& tex, vtkSmartPointer<vtkTextureObject>& spare)
{
  this->Context()->GetShaderCache()->ReadyShaderProgram(prog);
  tex->Activate();
  this->HaloIndex->Activate();
  this->Gathers->Activate();
  prog->SetUniformi("valuesTex", tex->GetTextureUnit());
  prog->SetUniformi("haloIndexTex", this->HaloIndex->GetTextureUnit());
  prog->SetUniformi("gatherTex", this->Gathers->GetTextureUnit());
  prog->SetUniformi("gathersPerRow", this->GathersPerRow);
  prog->SetUniformi("pass", 6);
  const bool ok = this->DrawSlices(prog, spare);
  tex->Deactivate();
  this->HaloIndex->Deactivate();
  this->Gathers->Deactivate();
  std::swap(tex, spare);
  return ok;
}

bool vtkGPUTextureAdvector::RefreshValues(vtkShaderProgram* prog)
{
  return !this->Atlas ||
    this->RefreshHalo(prog, this->Values[this->Current], this->Values[1 - this->Current]);
}
