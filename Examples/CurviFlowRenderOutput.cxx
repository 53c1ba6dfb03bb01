// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowRenderOutput.h"

#include "CurviFlowPipelineDefaults.h"

#include "CurviFlowSafeFile.h"

#include "vtkCallbackCommand.h"
#include "vtkCurviFlowPipeline.h"
#include "vtkImageData.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkOggTheoraWriter.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkTimerLog.h"
#include "vtkWindowToImageFilter.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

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
  vtkCurviFlowPipeline* Pipeline = nullptr; ///< advanced before each frame (nullptr: still)
  int StepsPerFrame = 0;
};

void OnTimer(vtkObject*, unsigned long, void* clientData, void*)
{
  auto* s = static_cast<InteractiveState*>(clientData);
  namespace d = curviflow::defaults;
  const double frame = 1.0 / d::InteractiveFramesPerSecond;
  const double start = vtkTimerLog::GetUniversalTime();
  if (s->Pipeline)
    s->Pipeline->Advance(s->StepsPerFrame);
  // The slicing's level of detail holds what the advection left of the frame.
  const double left = frame - (vtkTimerLog::GetUniversalTime() - start);
  s->Window->SetDesiredUpdateRate(1.0 / std::max(left, d::InteractiveSlicingShare * frame));
  s->Window->Render();
  ++s->Frames;
  if (s->ExitAfter > 0.0 && vtkTimerLog::GetUniversalTime() - s->Start >= s->ExitAfter)
  {
    s->Interactor->TerminateApp();
  }
}

/// True when PNG file @p path reads back whole, with the dimensions of @p image (a full disk
/// leaves a truncated file that VTK's writer does not always report).
bool WholePNG(const std::string& path, vtkImageData* image)
{
  vtkNew<vtkPNGReader> r;
  vtkNew<vtkCallbackCommand> quiet; // (the caller says what could not be written)
  bool failed = false;
  quiet->SetClientData(&failed);
  quiet->SetCallback([](vtkObject*, unsigned long, void* failedFlag, void*)
    { *static_cast<bool*>(failedFlag) = true; });
  r->AddObserver(vtkCommand::ErrorEvent, quiet);
  r->AddObserver(vtkCommand::WarningEvent, quiet);
  r->SetFileName(path.c_str());
  if (!r->CanReadFile(path.c_str()))
    return false;
  r->Update();
  int a[3], b[3];
  r->GetOutput()->GetDimensions(a);
  image->GetDimensions(b);
  return !failed && r->GetErrorCode() == 0 && a[0] == b[0] && a[1] == b[1];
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
  cfexample::SafeFile out(file);
  w->SetFileName(out.Partial().c_str());
  w->Write();
  if (!out.Commit(w->GetErrorCode() == 0 && WholePNG(out.Partial(), grab->GetOutput())))
  {
    std::cerr << "cannot write " << file << "\n";
    return false;
  }
  return true;
}

double SeriesFrameTime(const std::vector<double>& times, const Options& o, int f)
{
  const double t0 = o.TimeGiven ? o.Time[0] : times.front();
  const double t1 = o.TimeGiven ? o.Time[1] : times.back();
  return o.Frames > 0 ? t0 + (f + 1) * (t1 - t0) / o.Frames : t1;
}

std::vector<std::string> WriteOutputs(
  vtkRenderWindow* win, vtkCurviFlowPipeline* pipeline, const Options& o)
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
  // The movie: the same frames through VTK's Ogg Theora writer.
  vtkNew<vtkWindowToImageFilter> movieGrab;
  movieGrab->SetInput(win);
  movieGrab->ReadFrontBufferOff();
  vtkNew<vtkOggTheoraWriter> movie;
  std::unique_ptr<cfexample::SafeFile> movieFile;
  if (!o.Movie.empty())
  {
    movieFile.reset(new cfexample::SafeFile(o.Movie));
    movie->SetInputConnection(movieGrab->GetOutputPort());
    movie->SetFileName(movieFile->Partial().c_str());
    movie->SetRate(MovieFramesPerSecond);
    movie->SetQuality(2);
    movie->Start();
  }
  const std::vector<double>& times = pipeline->GetTimeSteps();
  for (int f = 0; f < o.Frames; ++f)
  {
    // (The first frame shows the state after --steps; a series' frame its SeriesFrameTime.)
    const bool next = times.size() >= 2 ? pipeline->AdvanceTo(SeriesFrameTime(times, o, f))
                                        : (f == 0 || pipeline->Advance(o.PerFrame));
    if (!next)
      return std::vector<std::string>();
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
    if (!movieFile->Commit(!movie->GetError()))
    {
      std::cerr << "cannot write the movie " << o.Movie << "\n";
      return std::vector<std::string>();
    }
    written.push_back(o.Movie);
  }
  return written;
}

int RunInteractive(vtkRenderWindowInteractor* iren, vtkRenderWindow* win,
  vtkCurviFlowPipeline* pipeline, const Options& o)
{
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  iren->SetInteractorStyle(style);
  // Every frame, orbiting or not, at the interactive rate (the mapper's level of detail).
  iren->SetDesiredUpdateRate(curviflow::defaults::InteractiveFramesPerSecond);
  iren->SetStillUpdateRate(curviflow::defaults::InteractiveFramesPerSecond);
  win->SetDesiredUpdateRate(curviflow::defaults::InteractiveFramesPerSecond);
  InteractiveState state;
  state.Interactor = iren;
  state.Window = win;
  state.ExitAfter = o.ExitAfter;
  state.Start = vtkTimerLog::GetUniversalTime();
  state.Pipeline = pipeline->Animates() ? pipeline : nullptr;
  state.StepsPerFrame = o.PerFrame;
  vtkNew<vtkCallbackCommand> timer;
  timer->SetCallback(OnTimer);
  timer->SetClientData(&state);
  iren->AddObserver(vtkCommand::TimerEvent, timer);
  iren->CreateRepeatingTimer(InteractiveFrameMilliseconds);
  win->Render();
  iren->Start();
  iren->RemoveObserver(timer);
  return state.Frames;
}

} // namespace cfrender
