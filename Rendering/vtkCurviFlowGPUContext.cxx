// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurviFlowGPUContext.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderWindow.h"
#include "vtkRenderingOpenGLConfigure.h"
#include "vtk_glew.h"
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <map>
#include <sstream>
#include <thread>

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
/// How often HoldDisplay tries to connect while it waits.
constexpr double DisplayRetrySeconds = 0.05;

/**
 * This process's own connections to X displays (one per DISPLAY name it rendered on), opened
 * once and kept until exit. An X server without -noreset resets when its last client leaves
 * and refuses connections meanwhile; VTK's X window aborts the process when its connection is
 * refused. Holding a connection keeps the server from resetting between this process's
 * windows, and opening it with retries rides out a reset that another process's exit started.
 */
struct HeldDisplay
{
#ifdef CURVIFLOW_NEEDS_X_DISPLAY
  std::map<std::string, Display*> Connections;
  ~HeldDisplay()
  {
    for (auto& c : this->Connections)
    {
      XCloseDisplay(c.second);
    }
  }
#endif
  std::string Status = "not tried";
};

HeldDisplay& TheHeldDisplay()
{
  static HeldDisplay held;
  return held;
}

/// A local display (":N" or ":N.S") whose server socket does not exist: no server to wait for.
bool NoLocalServer(const std::string& name)
{
  if (name.size() < 2 || name[0] != ':')
  {
    return false;
  }
  const std::size_t digits = name.find_first_not_of("0123456789", 1);
  const std::string number = name.substr(1, digits == std::string::npos ? digits : digits - 1);
  return !number.empty() && !vtksys::SystemTools::FileExists("/tmp/.X11-unix/X" + number);
}
}

bool vtkCurviFlowGPUContext::HoldDisplay(double seconds)
{
  HeldDisplay& held = TheHeldDisplay();
#ifdef CURVIFLOW_NEEDS_X_DISPLAY
  const char* env = std::getenv("DISPLAY");
  if (!env || !*env)
  {
    held.Status = "VTK is built for X only and DISPLAY is not set (run under xvfb-run)";
    return false;
  }
  const std::string name = env;
  if (held.Connections.count(name))
  {
    return true;
  }
  const auto start = std::chrono::steady_clock::now();
  const auto wait = std::chrono::duration<double>(std::max(seconds, 0.0));
  Display* connection = nullptr;
  for (;;)
  {
    connection = XOpenDisplay(name.c_str());
    if (connection || NoLocalServer(name) || std::chrono::steady_clock::now() - start >= wait)
    {
      break;
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(DisplayRetrySeconds));
  }
  if (!connection)
  {
    held.Status = "cannot open X display '" + name + "'";
    return false;
  }
  held.Connections[name] = connection;
  held.Status = "holding a connection to X display '" + name + "'";
#else
  (void)seconds;
  held.Status = "this VTK renders without an X display";
#endif
  return true;
}

const char* vtkCurviFlowGPUContext::GetDisplayStatus()
{
  return TheHeldDisplay().Status.c_str();
}

bool vtkCurviFlowGPUContext::Initialize()
{
  this->Usable = false;
  this->Major = this->Minor = this->Max3DTextureSize = 0;
  if (!this->Window)
  {
    if (!vtkCurviFlowGPUContext::HoldDisplay())
    {
      this->Status =
        std::string("no OpenGL context: ") + vtkCurviFlowGPUContext::GetDisplayStatus();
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
  this->Renderer = renderer ? renderer : "";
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

int vtkCurviFlowGPUContext::CountGLObjects(vtkRenderWindow* window, int kind, int maxName)
{
  auto* ogl = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!ogl || ogl->GetNeverRendered() || maxName < 1)
  {
    return -1;
  }
  GLboolean (*isObject)(GLuint) = nullptr;
  switch (kind)
  {
    case GLTextures:
      isObject = [](GLuint name) { return glIsTexture(name); };
      break;
    case GLBuffers:
      isObject = [](GLuint name) { return glIsBuffer(name); };
      break;
    case GLFramebuffers:
      isObject = [](GLuint name) { return glIsFramebuffer(name); };
      break;
    case GLPrograms:
      isObject = [](GLuint name) { return glIsProgram(name); };
      break;
    default:
      return -1;
  }
  ogl->MakeCurrent();
  int count = 0;
  for (GLuint name = 1; name <= static_cast<GLuint>(maxName); ++name)
  {
    count += isObject(name) == GL_TRUE ? 1 : 0;
  }
  return count;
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
  os << indent << "Usable: " << this->Usable << "\n";
  os << indent << "OpenGLMajorVersion: " << this->Major << "\n";
  os << indent << "OpenGLMinorVersion: " << this->Minor << "\n";
  os << indent << "Maximum3DTextureSize: " << this->Max3DTextureSize << "\n";
  os << indent << "Status: " << this->Status << "\n";
  os << indent << "RendererName: " << this->Renderer
     << (this->IsSoftwareRasterizer() ? " (software)" : "") << "\n";
}

bool vtkCurviFlowGPUContext::IsSoftwareRendererName(const std::string& renderer)
{
  std::string lower(renderer);
  std::transform(lower.begin(), lower.end(), lower.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* name :
    { "llvmpipe", "softpipe", "swrast", "lavapipe", "swr", "software rasterizer", "gdi generic" })
  {
    if (lower.find(name) != std::string::npos)
      return true;
  }
  return false;
}
