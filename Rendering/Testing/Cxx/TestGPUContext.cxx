// SPDX-License-Identifier: BSD-3-Clause
// vtkCurviFlowGPUContext: an offscreen context of its own, a context borrowed from a user's
// render window, and a clean refusal (no abort) when no display can be reached; no reference
// cycle through a user's window (it is held weakly).
#include "CurviFlowTestMacros.h"
#include "vtkCurviFlowGPUContext.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkNew.h"
#include "vtkOpenGLTextureAdvection.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"

#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
/// Counts DeleteEvents.
void CountDelete(vtkObject*, unsigned long, void* clientData, void*)
{
  ++*static_cast<int*>(clientData);
}

/**
 * No reference cycle through the render window: window -> renderer -> volume -> mapper ->
 * texture provider -> (weakly) advection -> advector -> context -> (weakly) window. When the
 * program lets go of them, the window and the advection are deleted.
 */
int CheckNoCycle()
{
  int deleted = 0;
  vtkNew<vtkCallbackCommand> count;
  count->SetCallback(CountDelete);
  count->SetClientData(&deleted);
  {
    vtkNew<vtkRenderWindow> win;
    vtkNew<vtkRenderer> ren;
    vtkNew<vtkVolume> volume;
    vtkNew<vtkCurvilinearSliceMapper> mapper;
    vtkNew<vtkOpenGLTextureAdvection> adv;
    win->SetOffScreenRendering(1);
    win->AddRenderer(ren);
    ren->AddVolume(volume);
    volume->SetMapper(mapper);
    adv->SetRenderWindow(win);
    mapper->SetTextureProvider(adv->GetTextureProvider());
    win->AddObserver(vtkCommand::DeleteEvent, count);
    adv->AddObserver(vtkCommand::DeleteEvent, count);
  }
  std::cout << "window and advection deleted: " << deleted << " of 2" << std::endl;
  CF_CHECK(deleted == 2);
  return EXIT_SUCCESS;
}
} // namespace

int TestGPUContext(int, char*[])
{
  if (CheckNoCycle() != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  // Own offscreen window.
  vtkNew<vtkCurviFlowGPUContext> ctx;
  CF_CHECK(!ctx->IsUsable());
  const bool ok = ctx->Initialize();
  std::cout << "own context: " << ctx->GetStatusMessage() << std::endl;
  CF_CHECK(ok && ctx->IsUsable());
  CF_CHECK(ctx->GetOpenGLMajorVersion() * 10 + ctx->GetOpenGLMinorVersion() >= 32);
  CF_CHECK(ctx->GetMaximum3DTextureSize() >= 256);
  CF_CHECK(ctx->MakeCurrent());
  CF_CHECK(std::string(ctx->GetStatusMessage()).rfind("usable: OpenGL", 0) == 0);
  ctx->ReleaseGraphicsResources();
  CF_CHECK(!ctx->IsUsable() && !ctx->MakeCurrent());

  // A user's render window: its context is used and the window survives the release.
  vtkNew<vtkRenderWindow> win;
  vtkNew<vtkRenderer> ren;
  win->AddRenderer(ren);
  win->SetOffScreenRendering(1);
  win->SetSize(32, 32);
  win->Render();
  vtkNew<vtkCurviFlowGPUContext> borrowed;
  borrowed->SetRenderWindow(win);
  CF_CHECK(borrowed->Initialize());
  CF_CHECK(borrowed->GetRenderWindow() == win.GetPointer());
  borrowed->ReleaseGraphicsResources();
  win->Render(); // still a working window

  // A huge texture requirement makes the context unusable, with the reason.
  vtkNew<vtkCurviFlowGPUContext> picky;
  picky->SetMinimumTextureSize(1 << 20);
  CF_CHECK(!picky->Initialize());
  CF_CHECK(std::string(picky->GetStatusMessage()).find("unusable") != std::string::npos);

#if !defined(_WIN32)
  // No display: a clear refusal instead of VTK's abort on X-only builds.
  const char* display = std::getenv("DISPLAY");
  const std::string saved = display ? display : "";
  setenv("DISPLAY", ":987654", 1);
  vtkNew<vtkCurviFlowGPUContext> none;
  const bool got = none->Initialize();
  std::cout << "unreachable display: " << none->GetStatusMessage() << std::endl;
  if (!saved.empty())
    setenv("DISPLAY", saved.c_str(), 1);
  else
    unsetenv("DISPLAY");
  // On OSMesa/EGL builds a context exists without X; on X builds it must be refused.
  CF_CHECK(got || std::string(none->GetStatusMessage()).find("no OpenGL context") == 0);
#endif
  return EXIT_SUCCESS;
}
