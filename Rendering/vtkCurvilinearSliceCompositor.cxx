// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearSliceCompositor.h"

#include "vtkCurvilinearSliceCompositeFS.h"
#include "vtkCurvilinearTransferTable.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderbuffer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <string>

vtkCurvilinearSliceCompositor::vtkCurvilinearSliceCompositor() = default;
vtkCurvilinearSliceCompositor::~vtkCurvilinearSliceCompositor() = default;

bool vtkCurvilinearSliceCompositor::SizeTexture(
  vtkOpenGLRenderWindow* window, int width, int height)
{
  if (!this->Texture || this->Texture->GetWidth() != unsigned(width) ||
    this->Texture->GetHeight() != unsigned(height))
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
    this->Texture->SetContext(window);
    this->Texture->SetMinificationFilter(vtkTextureObject::Nearest);
    this->Texture->SetMagnificationFilter(vtkTextureObject::Nearest);
    if (!this->Texture->Create2D(width, height, 4, VTK_FLOAT, false))
    {
      this->Texture = nullptr;
      return false;
    }
    this->Samples = -1; // the colour target follows the size
  }
  return true;
}

bool vtkCurvilinearSliceCompositor::PrepareTarget(
  vtkOpenGLRenderWindow* window, int width, int height, int samples)
{
  if (!this->SizeTexture(window, width, height))
  {
    return false;
  }
  if (!this->Accumulation)
  {
    this->Accumulation = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Accumulation->SetContext(window);
  }
  if (samples == this->Samples)
  {
    return true;
  }
  // Colour target: the texture itself, or a multisampled renderbuffer resolved into it
  // (attachments go to the framebuffer in the mode it is bound in).
  if (samples)
  {
    this->Multisampled = vtkSmartPointer<vtkRenderbuffer>::New();
    this->Multisampled->SetContext(window);
    if (!this->Multisampled->Create(GL_RGBA32F, width, height, samples))
    {
      this->Multisampled = nullptr;
      return false;
    }
    if (!this->Resolve)
    {
      this->Resolve = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
      this->Resolve->SetContext(window);
    }
    this->Resolve->Bind(GL_DRAW_FRAMEBUFFER);
    this->Resolve->AddColorAttachment(0, this->Texture);
    this->Resolve->ActivateDrawBuffer(0);
    this->Accumulation->Bind(GL_DRAW_FRAMEBUFFER);
    this->Accumulation->AddColorAttachment(0, this->Multisampled);
  }
  else
  {
    this->Accumulation->Bind(GL_DRAW_FRAMEBUFFER);
    this->Accumulation->AddColorAttachment(0, this->Texture);
    this->Multisampled = nullptr;
  }
  this->Accumulation->ActivateDrawBuffer(0);
  this->Samples = samples;
  this->SharedDepth = 0;
  return true;
}

void vtkCurvilinearSliceCompositor::ShareDepth(unsigned int type, unsigned int name, int samples)
{
  // The scene's depth buffer belongs to the scene's framebuffer: it is attached by its GL name
  // (VTK's framebuffer class attaches only buffers it wraps itself).
  if (name == this->SharedDepth && type == this->SharedDepthType)
  {
    return;
  }
  if (type == GL_RENDERBUFFER)
  {
    glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, name);
  }
  else
  {
    glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
      samples ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D, name, 0);
  }
  this->SharedDepth = name;
  this->SharedDepthType = type;
}

bool vtkCurvilinearSliceCompositor::Begin(vtkOpenGLRenderWindow* window)
{
  vtkOpenGLState* state = window->GetState();
  // The scene's framebuffer must be a framebuffer object whose depth buffer can be shared (VTK
  // renders into one).
  GLint sceneFb = 0, samples = 0, type = GL_NONE, name = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &sceneFb);
  glGetIntegerv(GL_SAMPLES, &samples);
  if (sceneFb == 0)
  {
    return false;
  }
  samples = samples > 1 ? samples : 0;
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
  if (type != GL_RENDERBUFFER && type != GL_TEXTURE)
  {
    return false;
  }
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &name);
  glGetIntegerv(GL_VIEWPORT, this->Viewport);
  const int w = this->Viewport[0] + this->Viewport[2];
  const int h = this->Viewport[1] + this->Viewport[3];
  state->PushFramebufferBindings();
  if (!this->PrepareTarget(window, w, h, samples))
  {
    state->PopFramebufferBindings();
    this->Samples = -1;
    return false;
  }
  this->Accumulation->Bind(GL_DRAW_FRAMEBUFFER);
  this->ShareDepth(type, name, samples);
  if (glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
  {
    state->PopFramebufferBindings();
    this->Samples = -1;
    return false;
  }
  state->vtkglEnable(GL_SCISSOR_TEST);
  state->vtkglScissor(this->Viewport[0], this->Viewport[1], this->Viewport[2], this->Viewport[3]);
  state->vtkglClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  return true;
}

bool vtkCurvilinearSliceCompositor::End(
  vtkOpenGLRenderWindow* window, int projection, vtkTextureObject* transferTable)
{
  vtkOpenGLState* state = window->GetState();
  if (this->Samples > 0)
  {
    // Resolve the samples into the texture.
    const int* v = this->Viewport;
    state->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, this->Accumulation->GetFBOIndex());
    this->Resolve->Bind(GL_DRAW_FRAMEBUFFER);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glBlitFramebuffer(v[0], v[1], v[0] + v[2], v[1] + v[3], v[0], v[1], v[0] + v[2], v[1] + v[3],
      GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  state->PopFramebufferBindings();
  return this->DrawComposite(window, projection, transferTable);
}

bool vtkCurvilinearSliceCompositor::DrawImage(vtkOpenGLRenderWindow* window, const int viewport[4],
  const float* rgba, vtkTextureObject* transferTable)
{
  if (!this->SizeTexture(window, viewport[0] + viewport[2], viewport[1] + viewport[3]))
  {
    return false;
  }
  this->Texture->Activate();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(
    GL_TEXTURE_2D, 0, viewport[0], viewport[1], viewport[2], viewport[3], GL_RGBA, GL_FLOAT, rgba);
  this->Texture->Deactivate();
  return this->DrawComposite(window, 0, transferTable);
}

bool vtkCurvilinearSliceCompositor::DrawComposite(
  vtkOpenGLRenderWindow* window, int projection, vtkTextureObject* transferTable)
{
  vtkOpenGLState* state = window->GetState();
  // Composite the accumulated (premultiplied) slices over the scene, pixel for pixel.
  if (!this->Composite)
  {
    std::string fs = vtkCurvilinearSliceCompositeFS;
    vtkShaderProgram::Substitute(
      fs, "//VTK::TransferTable::Dec", vtkCurvilinearTransferTable::ShaderDeclaration());
    this->Composite.reset(new vtkOpenGLQuadHelper(window, nullptr, fs.c_str(), ""));
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(this->Composite->Program);
  }
  vtkShaderProgram* program = this->Composite->Program;
  if (!program)
  {
    return false;
  }
  state->vtkglDisable(GL_DEPTH_TEST);
  this->Texture->Activate();
  program->SetUniformi("accumTex", this->Texture->GetTextureUnit());
  program->SetUniformi("projection", projection);
  transferTable->Activate();
  program->SetUniformi("transferTex", transferTable->GetTextureUnit());
  this->Composite->Render();
  transferTable->Deactivate();
  this->Texture->Deactivate();
  return true;
}

void vtkCurvilinearSliceCompositor::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto* fbo : { &this->Accumulation, &this->Resolve })
  {
    if (*fbo && window)
    {
      (*fbo)->ReleaseGraphicsResources(window);
    }
    *fbo = nullptr;
  }
  if (this->Multisampled && window)
  {
    this->Multisampled->ReleaseGraphicsResources(window);
  }
  this->Multisampled = nullptr;
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
    this->Texture = nullptr;
  }
  if (this->Composite)
  {
    this->Composite->ReleaseGraphicsResources(window);
    this->Composite.reset();
  }
  this->SharedDepth = this->SharedDepthType = 0;
  this->Samples = -1;
}
