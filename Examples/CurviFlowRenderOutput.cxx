// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowRenderOutput.h"

#include "vtkCallbackCommand.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkOggTheoraWriter.h"
#include "vtkOpenGLTextureAdvection.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkTimerLog.h"
#include "vtkWindowToImageFilter.h"

#include <vtksys/SystemTools.hxx>

#include <cstdio>
#include <iostream>

namespace cfrender
{
namespace
{
/// Frame rate of --movie.
constexpr int MovieFramesPerSecond = 24;
/// Milliseconds between the frames of --interactive.
constexpr int InteractiveFrameMilliseconds = 40;

/// What the timer of --interactive works with.
struct InteractiveState
{
  vtkRenderWindowInteractor* Interactor = nullptr;
  vtkRenderWindow* Window = nullptr;
  double ExitAfter = 0.0; ///< seconds (0: until the window is closed)
  double Start = 0.0;     ///< wall-clock seconds when the window opened
  int Frames = 0;
  vtkOpenGLTextureAdvection* Advection = nullptr; ///< advanced before each render (GPU)
  int PerFrame = 0;
};

void OnTimer(vtkObject*, unsigned long, void* clientData, void*)
{
  auto* s = static_cast<InteractiveState*>(clientData);
  if (s->Advection)
  {
    s->Advection->AdvanceOnGPU(s->PerFrame); // (the mapper draws what it left)
  }
  s->Window->Render();
  ++s->Frames;
  if (s->ExitAfter > 0.0 && vtkTimerLog::GetUniversalTime() - s->Start >= s->ExitAfter)
  {
    s->Interactor->TerminateApp();
  }
}

} // namespace

bool SavePNG(vtkRenderWindow* win, const std::string& file)
{
  win->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> w;
  w->SetInputConnection(grab->GetOutputPort());
  w->SetFileName(file.c_str());
  w->Write();
  if (w->GetErrorCode() != 0 || !vtksys::SystemTools::FileExists(file, true))
  {
    std::cerr << "cannot write " << file << "\n";
    return false;
  }
  return true;
}

namespace
{
/// The frames continue the advection on the GPU: one block, or all blocks as one field there.
bool AnimatesOnGPU(vtkOpenGLTextureAdvection* adv, bool multiblock)
{
  return std::string(adv->GetLastBackend()) == "GPU" && (!multiblock || adv->HoldsBlocksOnGPU());
}
}

std::vector<std::string> WriteOutputs(vtkRenderWindow* win, vtkCurvilinearSliceMapper* mapper,
  vtkOpenGLTextureAdvection* adv, const Options& o, bool multiblock)
{
  std::vector<std::string> written;
  if (!vtksys::SystemTools::MakeDirectory(o.Out))
  {
    std::cerr << "cannot create the output folder " << o.Out << "\n";
    return written;
  }
  if (o.Frames <= 0)
  {
    if (!SavePNG(win, o.Out + "/curviflow.png"))
      return written;
    written.push_back(o.Out + "/curviflow.png");
  }
  const bool onGPU = AnimatesOnGPU(adv, multiblock);
  if (o.Frames > 0 && onGPU)
  {
    mapper->SetTextureProvider(adv->GetTextureProvider()); // the first frame: after --steps
  }
  // The movie: the same frames through VTK's Ogg Theora writer.
  vtkNew<vtkWindowToImageFilter> movieGrab;
  movieGrab->SetInput(win);
  movieGrab->ReadFrontBufferOff();
  vtkNew<vtkOggTheoraWriter> movie;
  if (!o.Movie.empty())
  {
    movie->SetInputConnection(movieGrab->GetOutputPort());
    movie->SetFileName(o.Movie.c_str());
    movie->SetRate(MovieFramesPerSecond);
    movie->SetQuality(2);
    movie->Start();
  }
  for (int f = 0; f < o.Frames; ++f)
  {
    if (onGPU)
    {
      if (f > 0)
        adv->AdvanceOnGPU(o.PerFrame);
    }
    else
      adv->SetNumberOfSteps(o.Steps + f * o.PerFrame);
    char name[64];
    std::snprintf(name, sizeof(name), "/curviflow-%04d.png", f);
    if (!SavePNG(win, o.Out + name))
      return std::vector<std::string>();
    written.push_back(o.Out + name);
    if (!o.Movie.empty())
    {
      movieGrab->Modified();
      movie->Write();
    }
    std::cerr << "\rframe " << f + 1 << "/" << o.Frames << std::flush;
  }
  if (o.Frames > 0)
    std::cerr << "\n";
  if (!o.Movie.empty())
  {
    movie->End();
    if (movie->GetError() || !vtksys::SystemTools::FileExists(o.Movie, true))
    {
      std::cerr << "cannot write the movie " << o.Movie << "\n";
      return std::vector<std::string>();
    }
    written.push_back(o.Movie);
  }
  return written;
}

int RunInteractive(vtkRenderWindowInteractor* iren, vtkRenderWindow* win,
  vtkCurvilinearSliceMapper* mapper, vtkOpenGLTextureAdvection* adv, const Options& o,
  bool multiblock)
{
  InteractiveState state;
  if (AnimatesOnGPU(adv, multiblock))
  {
    mapper->SetTextureProvider(adv->GetTextureProvider());
    state.Advection = adv;
    state.PerFrame = o.PerFrame;
  }
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  iren->SetInteractorStyle(style);
  state.Interactor = iren;
  state.Window = win;
  state.ExitAfter = o.ExitAfter;
  state.Start = vtkTimerLog::GetUniversalTime();
  vtkNew<vtkCallbackCommand> timer;
  timer->SetCallback(OnTimer);
  timer->SetClientData(&state);
  iren->AddObserver(vtkCommand::TimerEvent, timer);
  iren->CreateRepeatingTimer(InteractiveFrameMilliseconds);
  win->Render();
  iren->Start();
  iren->RemoveObserver(timer);
  mapper->SetTextureProvider(nullptr);
  return state.Frames;
}

} // namespace cfrender
