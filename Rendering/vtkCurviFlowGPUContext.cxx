// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurviFlowGPUContext.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderWindow.h"
#include "vtkRenderingOpenGLConfigure.h"
#include "vtk_glew.h"

#include <cstdlib>
#include <sstream>

#if defined(VTK_USE_X) && !defined(VTK_OPENGL_HAS_OSMESA) && !defined(VTK_OPENGL_HAS_EGL)
#include <X11/Xlib.h>
// Xlib defines these as macros; they clash with VTK and member names.
#undef Status
#undef Bool
#undef None
#define CURVIFLOW_NEEDS_X_DISPLAY 1
#endif

vtkStandardNewMacro(vtkCurviFlowGPUContext);

vtkCurviFlowGPUContext::vtkCurviFlowGPUContext() = default;

vtkCurviFlowGPUContext::~vtkCurviFlowGPUContext()
{
  this->ReleaseGraphicsResources();
}

void vtkCurviFlowGPUContext::SetRenderWindow(vtkRenderWindow* window)
{
  if (this->Window == window && !this->OwnsWindow)
  {
    return;
  }
  this->ReleaseGraphicsResources();
  this->Window = window;
  this->OwnsWindow = false;
  this->Modified();
}

vtkRenderWindow* vtkCurviFlowGPUContext::GetRenderWindow()
{
  return this->Window;
}

namespace
{
/**
 * Can an X display be opened? (VTK's X window aborts the process when it cannot.) The probe
 * connection stays open until the window has connected: closing the last client would make
 * an X server without -noreset reset, and refuse the window's connection meanwhile.
 */
class DisplayProbe
{
public:
  bool Reachable(std::string& why)
  {
#ifdef CURVIFLOW_NEEDS_X_DISPLAY
    const char* name = std::getenv("DISPLAY");
    if (!name || !*name)
    {
      why = "VTK is built for X only and DISPLAY is not set (run under xvfb-run)";
      return false;
    }
    this->Connection = XOpenDisplay(name);
    if (!this->Connection)
    {
      why = std::string("cannot open X display '") + name + "'";
      return false;
    }
#else
    (void)why;
#endif
    return true;
  }
  ~DisplayProbe()
  {
#ifdef CURVIFLOW_NEEDS_X_DISPLAY
    if (this->Connection)
    {
      XCloseDisplay(this->Connection);
    }
#endif
  }

private:
#ifdef CURVIFLOW_NEEDS_X_DISPLAY
  Display* Connection = nullptr;
#endif
};
}

bool vtkCurviFlowGPUContext::Initialize()
{
  this->Usable = false;
  this->Major = this->Minor = this->Max3DTextureSize = 0;
  DisplayProbe probe;
  if (!this->Window)
  {
    std::string why;
    if (!probe.Reachable(why))
    {
      this->Status = "no OpenGL context: " + why;
      return false;
    }
    this->OwnWindow = vtkSmartPointer<vtkRenderWindow>::New();
    this->Window = this->OwnWindow;
    if (!this->Window)
    {
      // The consumer registers the implementation (VTK leaves that to it): C++ with
      // vtk_module_autoinit(... VTK::RenderingOpenGL2), Python by importing the module.
      this->Status = "no OpenGL context: no render window implementation is registered (link "
                     "VTK::RenderingOpenGL2 with vtk_module_autoinit, or import "
                     "vtkmodules.vtkRenderingOpenGL2)";
      return false;
    }
    this->OwnsWindow = true;
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(8, 8);
  }
  auto ogl = vtkOpenGLRenderWindow::SafeDownCast(this->Window);
  if (!ogl)
  {
    this->Status = std::string("no OpenGL context: ") + this->Window->GetClassName() +
      " is not an OpenGL render window";
    return false;
  }
  ogl->Initialize();
  ogl->MakeCurrent();
  if (!ogl->IsCurrent())
  {
    this->Status = "no OpenGL context: the render window's context cannot be made current";
    return false;
  }
  ogl->GetOpenGLVersion(this->Major, this->Minor);
  GLint max3d = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3d);
  this->Max3DTextureSize = max3d;
  std::ostringstream s;
  s << "OpenGL " << this->Major << "." << this->Minor;
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  s << " (" << (renderer ? renderer : "unknown renderer") << "), 3D textures up to "
    << this->Max3DTextureSize;
  if (this->Major * 10 + this->Minor < 32)
  {
    this->Status = "unusable: " + s.str() + "; CurviFlow needs OpenGL 3.2";
    return false;
  }
  if (this->Max3DTextureSize < this->MinimumTextureSize)
  {
    this->Status = "unusable: " + s.str() + "; CurviFlow needs " +
      std::to_string(this->MinimumTextureSize) + " texels";
    return false;
  }
  this->Status = "usable: " + s.str();
  this->Usable = true;
  return true;
}

bool vtkCurviFlowGPUContext::MakeCurrent()
{
  if (!this->Usable || !this->Window)
  {
    return false;
  }
  this->Window->MakeCurrent();
  return this->Window->IsCurrent();
}

void vtkCurviFlowGPUContext::ReleaseGraphicsResources()
{
  if (this->Window && this->OwnsWindow)
  {
    this->Window->Finalize();
  }
  this->Window = nullptr;
  this->OwnWindow = nullptr;
  this->OwnsWindow = false;
  this->Usable = false;
  this->Status = "not initialized";
}

void vtkCurviFlowGPUContext::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RenderWindow: " << this->Window.GetPointer()
     << (this->OwnsWindow ? " (own offscreen window)" : "") << "\n";
  os << indent << "MinimumTextureSize: " << this->MinimumTextureSize << "\n";
  os << indent << "Status: " << this->Status << "\n";
}
