// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGPUTextureAdvectorPassScope
 * @brief   internal helper of vtkGPUTextureAdvector: the GL state of its passes, for a scope
 *
 * No blending, depth or scissor test, the viewport of one texture slice, and the advector's
 * framebuffer bound; on leaving the scope the slice is detached and the caller's state and
 * framebuffer bindings come back.
 */
#ifndef vtkGPUTextureAdvectorPassScope_h
#define vtkGPUTextureAdvectorPassScope_h

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtk_glew.h"

class vtkGPUTextureAdvectorPassScope
{
public:
  vtkGPUTextureAdvectorPassScope(
    vtkOpenGLRenderWindow* ctx, vtkOpenGLFramebufferObject* framebuffer, int width, int height)
    : Blend(ctx->GetState(), GL_BLEND)
    , Depth(ctx->GetState(), GL_DEPTH_TEST)
    , Scissor(ctx->GetState(), GL_SCISSOR_TEST)
    , Viewport(ctx->GetState())
    , Framebuffer(framebuffer)
  {
    vtkOpenGLState* state = ctx->GetState();
    state->vtkglDisable(GL_BLEND);
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_SCISSOR_TEST);
    this->Framebuffer->SaveCurrentBindingsAndBuffers();
    this->Framebuffer->Bind(GL_FRAMEBUFFER);
    state->vtkglViewport(0, 0, width, height);
  }
  ~vtkGPUTextureAdvectorPassScope()
  {
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, 0, 0, 0);
    this->Framebuffer->RestorePreviousBindingsAndBuffers();
  }
  vtkGPUTextureAdvectorPassScope(const vtkGPUTextureAdvectorPassScope&) = delete;
  vtkGPUTextureAdvectorPassScope& operator=(const vtkGPUTextureAdvectorPassScope&) = delete;

private:
  vtkOpenGLState::ScopedglEnableDisable Blend, Depth, Scissor;
  vtkOpenGLState::ScopedglViewport Viewport;
  vtkOpenGLFramebufferObject* Framebuffer;
};

#endif
