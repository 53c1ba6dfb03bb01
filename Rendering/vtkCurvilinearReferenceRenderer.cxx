// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearReferenceRenderer.h"

#include "vtkCamera.h"
#include "vtkCurvilinearSliceCompositor.h"
#include "vtkCurvilinearTextureAtlas.h"
#include "vtkCurvilinearTransferTable.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtk_glew.h"

#include <algorithm>

namespace
{
/// @p m (VTK's row-major, column vectors) as a glm matrix.
glm::dmat4 ToGlm(vtkMatrix4x4* m)
{
  glm::dmat4 g(1.0);
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      g[c][r] = m->GetElement(r, c);
    }
  }
  return g;
}

/// The scene's depth in @p viewport as normalised device depth ([-1, 1]); empty when the
/// depth buffer cannot be read.
std::vector<float> SceneDepth(vtkOpenGLRenderWindow* window, const int viewport[4])
{
  std::vector<float> depth(std::size_t(viewport[2]) * viewport[3]);
  vtkOpenGLState* state = window->GetState();
  unsigned int draw = 0, buffer = 0;
  state->GetCurrentDrawFramebufferState(draw, buffer);
  state->PushReadFramebufferBinding();
  state->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, draw);
  while (glGetError() != GL_NO_ERROR)
  {
  }
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(
    viewport[0], viewport[1], viewport[2], viewport[3], GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  const bool ok = glGetError() == GL_NO_ERROR;
  state->PopReadFramebufferBinding();
  if (!ok)
  {
    return std::vector<float>();
  }
  for (float& d : depth)
  {
    d = 2.0f * d - 1.0f;
  }
  return depth;
}
}

bool vtkCurvilinearReferenceRenderer::UpdateBlocks(
  const std::vector<vtkCurvilinearSliceGeometry::Block>& blocks, vtkVolumeMapper* mapper,
  const char* colorArray, std::string& error)
{
  std::vector<vtkMTimeType> times;
  std::vector<vtkDataArray*> arrays, colors;
  for (std::size_t b = 0; b < blocks.size(); ++b)
  {
    const auto& blk = blocks[b];
    vtkDataSet* source =
      blk.Texture ? static_cast<vtkDataSet*>(blk.Texture) : static_cast<vtkDataSet*>(blk.Grid);
    int cellFlag = 0;
    vtkDataArray* scalars = vtkCurvilinearTextureAtlas::RenderedScalars(mapper, source, cellFlag);
    const vtkIdType texels = vtkIdType(blk.TexDims[0]) * blk.TexDims[1] * blk.TexDims[2];
    if (!scalars || cellFlag || scalars->GetNumberOfTuples() != texels)
    {
      error = "REFERENCE mode: block " + std::to_string(b) + " has no point scalars to render.";
      return false;
    }
    vtkDataArray* color = colorArray ? blk.Grid->GetPointData()->GetArray(colorArray) : nullptr;
    if (colorArray && (!color || color->GetNumberOfTuples() != blk.Grid->GetNumberOfPoints()))
    {
      error = std::string("REFERENCE mode: the grid has no point array '") + colorArray + "'.";
      return false;
    }
    arrays.push_back(scalars);
    colors.push_back(color);
    times.push_back(std::max({ source->GetMTime(), scalars->GetMTime(), blk.Grid->GetMTime(),
      color ? color->GetMTime() : vtkMTimeType(0) }));
  }
  std::vector<void*> used(arrays.begin(), arrays.end());
  used.insert(used.end(), colors.begin(), colors.end());
  if (times == this->Times && used == this->Arrays)
  {
    return true;
  }
  this->Times.clear();
  this->Textures.assign(blocks.size(), std::vector<float>());
  this->Colors.assign(blocks.size(), std::vector<float>());
  std::vector<curviflow::ReferenceBlock> rb(blocks.size());
  for (std::size_t b = 0; b < blocks.size(); ++b)
  {
    // As the slicer's atlases hold them: the scalar's component 0, the colour's magnitude.
    vtkCurvilinearTextureAtlas::NodeValues(arrays[b], false, this->Textures[b]);
    if (colors[b])
    {
      vtkCurvilinearTextureAtlas::NodeValues(colors[b], true, this->Colors[b]);
      rb[b].Color = this->Colors[b].data();
    }
    rb[b].Grid = blocks[b].Kernel();
    rb[b].Texture = this->Textures[b].data();
    std::copy(blocks[b].TexDims, blocks[b].TexDims + 3, rb[b].TexDims.begin());
  }
  if (!this->Caster.SetBlocks(rb))
  {
    error = "REFERENCE mode needs 3D grid blocks (at least 2 nodes along every axis).";
    return false;
  }
  this->Times = times;
  this->Arrays = used;
  return true;
}

bool vtkCurvilinearReferenceRenderer::Draw(vtkRenderer* ren, vtkVolume* vol,
  vtkOpenGLRenderWindow* window, const std::vector<vtkCurvilinearSliceGeometry::Block>& blocks,
  vtkVolumeMapper* mapper, const Request& request, const vtkCurvilinearTransferTable& transfer,
  vtkCurvilinearSliceCompositor& compositor, std::string& error)
{
  if (!this->UpdateBlocks(blocks, mapper, request.ColorArray, error))
  {
    return false;
  }
  int viewport[4];
  ren->GetTiledSizeAndOrigin(&viewport[2], &viewport[3], &viewport[0], &viewport[1]);
  if (viewport[2] <= 0 || viewport[3] <= 0)
  {
    error = "REFERENCE mode: the viewport is empty.";
    return false;
  }
  vtkCamera* cam = ren->GetActiveCamera();
  const double aspect = double(viewport[2]) / viewport[3];
  // Model coordinates relative to the origin: the view's translation and the grid's cancel in
  // V M T(origin) before anything is inverted.
  const glm::dmat4 local = ToGlm(cam->GetModelViewTransformMatrix()) * ToGlm(vol->GetMatrix()) *
    glm::dmat4(
      1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, request.Origin.x, request.Origin.y, request.Origin.z, 1);
  const glm::dmat4 modelToDevice = ToGlm(cam->GetProjectionTransformMatrix(aspect, -1, 1)) * local;
  curviflow::ReferenceView view;
  view.Width = viewport[2];
  view.Height = viewport[3];
  view.DeviceToModel = glm::inverse(modelToDevice);
  view.Origin = request.Origin;
  view.Normal = request.Normal;
  view.Planes = *request.Planes;
  view.Perspective = cam->GetParallelProjection() == 0;
  // The view axis in model coordinates: the direction between the near and far points of the
  // screen's centre.
  const glm::dvec4 n = view.DeviceToModel * glm::dvec4(0, 0, -1, 1);
  const glm::dvec4 f = view.DeviceToModel * glm::dvec4(0, 0, 1, 1);
  view.ViewAxis = glm::normalize(glm::dvec3(f) / f.w - glm::dvec3(n) / n.w);
  const std::vector<float> depth = SceneDepth(window, viewport);
  view.Depth = depth.empty() ? nullptr : depth.data();
  curviflow::ReferenceTransfer tf;
  tf.Table = transfer.GetTable().data();
  tf.TableSize = vtkCurvilinearTransferTable::TableSize;
  tf.Lo = request.ScalarRange[0];
  tf.Hi = request.ScalarRange[1];
  tf.ColorLo = request.ColorRange[0];
  tf.ColorHi = request.ColorRange[1];
  std::vector<float> rgba;
  this->Statistics = this->Caster.Render(view, tf, rgba);
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (!compositor.DrawImage(window, viewport, rgba.data(), transfer.GetTexture()))
  {
    error = "REFERENCE mode: the picture cannot be drawn (texture or shader).";
    return false;
  }
  return true;
}
