// SPDX-License-Identifier: BSD-3-Clause
// vtkGPUTextureAdvector: COORDINATES mode over blocks on the GPU, the shader's passes 7 (the
// coordinate step of every block, curviflow::AdvectBlockCoordinateStep) and 8 (the coordinate
// exchange, curviflow::ExchangeCoordinateHalo) on the blocks' atlas.
#include "vtkGPUTextureAdvector.h"

#include "vtkGPUTextureAdvectorPassScope.h"

#include "BlockAtlasKernel.h"
#include "BlockCoordinateKernel.h"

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
/// The shader's passes of the block coordinates (vtkTextureAdvectionFS.glsl).
constexpr int BlockCoordinateStepPass = 7;
constexpr int CoordinateExchangePass = 8;
/// RGBA texels per affine map in the frame-map texture (one per row of [M | o]).
constexpr int TexelsPerFrameMap = 3;
}

bool vtkGPUTextureAdvector::SetBlockCoordinates(int set, const curviflow::HaloPlan& plan,
  const std::vector<curviflow::HaloBlock>& blocks, const std::vector<const float*>& coords)
{
  if (!this->Atlas || !this->Context())
  {
    return this->Context() ? this->Fail("SetBlocks first") : false;
  }
  const curviflow::BlockAtlas& atlas = *this->Atlas;
  if (set < 0 || set > 1 || coords.size() != atlas.Layouts.size() ||
    blocks.size() != atlas.Layouts.size() || plan.Layouts.size() != atlas.Layouts.size())
  {
    return this->Fail("the block coordinates do not match the blocks");
  }
  if (!this->FrameMaps)
  {
    std::vector<curviflow::AffineTexelMap> maps = curviflow::CoordinateFrameMaps(plan, blocks);
    maps.resize(std::max<std::size_t>(maps.size(), 1));
    auto tex = vtkSmartPointer<vtkTextureObject>::New();
    tex->SetContext(this->Context());
    tex->SetInternalFormat(GL_RGBA32F);
    tex->SetMinificationFilter(vtkTextureObject::Nearest);
    tex->SetMagnificationFilter(vtkTextureObject::Nearest);
    GLint max3d = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3d);
    if (static_cast<GLint>(maps.size()) > max3d ||
      !tex->Create3DFromRaw(
        TexelsPerFrameMap, static_cast<unsigned>(maps.size()), 1, 4, VTK_FLOAT, maps.data()))
    {
      return this->Fail("cannot create the interfaces' coordinate maps");
    }
    this->FrameMaps = tex;
  }
  // Gaps between the blocks hold lost coordinates (no block reads them).
  std::vector<float> rgba(
    static_cast<std::size_t>(4 * atlas.NumberOfTexels()), curviflow::LostCoordinate);
  std::vector<float> block;
  for (std::size_t b = 0; b < coords.size(); ++b)
  {
    const std::int64_t n = atlas.Layouts[b].NumberOfTexels();
    block.resize(static_cast<std::size_t>(4 * n));
    for (std::int64_t t = 0; t < n; ++t)
    {
      std::copy_n(coords[b] + 3 * t, 3, &block[4 * t]);
      block[4 * t + 3] = 1.0f;
    }
    curviflow::PackBlock(atlas, b, block.data(), 4, rgba.data());
  }
  this->Coords[set][0] = this->NewTexture(4, GL_RGBA32F, rgba.data(), VTK_FLOAT);
  this->Coords[set][1] = this->NewTexture(4, GL_RGBA32F, nullptr, VTK_FLOAT);
  this->CoordsCurrent[set] = 0;
  return (this->Coords[set][0] && this->Coords[set][1])
    ? true
    : this->Fail("cannot create the block coordinate textures");
}

bool vtkGPUTextureAdvector::StepBlockCoordinates(int set, const curviflow::AdvectionStepOptions& o)
{
  vtkOpenGLRenderWindow* ctx = this->Context();
  if (!ctx || set < 0 || set > 1 || !this->Atlas || !this->Coords[set][0] || !this->FrameMaps)
  {
    return ctx ? this->Fail("SetBlockCoordinates first") : false;
  }
  vtkShaderProgram* prog = this->ReadyProgram();
  if (!prog)
  {
    return false;
  }
  const vtkGPUTextureAdvectorPassScope scope(ctx, this->Framebuffer, this->Dims[0], this->Dims[1]);
  ctx->GetShaderCache()->ReadyShaderProgram(prog);
  int& current = this->CoordsCurrent[set];
  // The step: every block's coordinates traced back in its extended texture.
  this->SetTraceUniforms(prog, o);
  prog->SetUniformi("pass", BlockCoordinateStepPass);
  this->Velocity->Activate();
  this->Coords[set][current]->Activate();
  prog->SetUniformi("velocityTex", this->Velocity->GetTextureUnit());
  prog->SetUniformi("coordsTex", this->Coords[set][current]->GetTextureUnit());
  bool ok = this->DrawSlices(prog, this->Coords[set][1 - current]);
  this->Coords[set][current]->Deactivate();
  this->Velocity->Deactivate();
  current = 1 - current;
  if (!ok)
  {
    return false;
  }
  // The exchange: every ghost's coordinates from its source block, in its own block's frame.
  vtkTextureObject* textures[] = { this->Coords[set][current], this->HaloIndex, this->Gathers,
    this->HaloFrame, this->FrameMaps };
  const char* names[] = { "coordsTex", "haloIndexTex", "gatherTex", "haloFrameTex", "frameMapTex" };
  for (int t = 0; t < 5; ++t)
  {
    textures[t]->Activate();
    prog->SetUniformi(names[t], textures[t]->GetTextureUnit());
  }
  prog->SetUniformi("gathersPerRow", this->GathersPerRow);
  prog->SetUniformi("pass", CoordinateExchangePass);
  ok = this->DrawSlices(prog, this->Coords[set][1 - current]);
  for (vtkTextureObject* t : textures)
  {
    t->Deactivate();
  }
  current = 1 - current;
  return ok;
}

bool vtkGPUTextureAdvector::DownloadBlockCoordinates(int set, const std::vector<float*>& coords)
{
  if (!this->Context() || set < 0 || set > 1 || !this->Atlas || !this->Coords[set][0] ||
    coords.size() != this->Atlas->Layouts.size())
  {
    return this->Context() ? this->Fail("no block coordinates to download") : false;
  }
  const curviflow::BlockAtlas& atlas = *this->Atlas;
  std::vector<float> rgba(static_cast<std::size_t>(4 * atlas.NumberOfTexels()));
  vtkTextureObject* tex = this->Coords[set][this->CoordsCurrent[set]];
  tex->Activate();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_FLOAT, rgba.data());
  tex->Deactivate();
  if (glGetError() != GL_NO_ERROR)
  {
    return this->Fail("reading the block coordinates back failed");
  }
  std::vector<float> block;
  for (std::size_t b = 0; b < coords.size(); ++b)
  {
    const std::int64_t n = atlas.Layouts[b].NumberOfTexels();
    block.resize(static_cast<std::size_t>(4 * n));
    curviflow::UnpackBlock(atlas, b, rgba.data(), 4, block.data());
    for (std::int64_t t = 0; t < n; ++t)
    {
      std::copy_n(&block[4 * t], 3, coords[b] + 3 * t);
    }
  }
  return true;
}
