// SPDX-License-Identifier: BSD-3-Clause
// Benchmark: the unsteady path on the double gyre (a static grid graded 100:1), measured in one
// run on the default VTK SMP backend:
// 1. a new time step: vtkCToCSpaceResample's first execution, a new step on the executed filter
//    (the workspace kept), and vtkResampleToImage on the same step at the same output size;
// 2. advection steps per second, steady (vtkOpenGLTextureAdvection on one step's field) against
//    unsteady (vtkOpenGLUnsteadyTextureAdvection between two stored steps, the velocity
//    interpolated in time), each from the difference of the median runs of S and 2S steps (the
//    fixed costs cancel), on the CPU and the GPU (one render window's context for all);
// 3. seconds per frame through a series of F stored steps, one frame per stored step (each
//    update continues the last: the upstream's new step, the resample and the steps to it).
//
//   build/bin/BenchUnsteadyAdvection [--dims I J K] [--steps S] [--frames F]
//   (defaults 81 41 11, 20 and 100)
#include "CurviFlowBenchTiming.h"
#include "CurviFlowThreads.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkOpenGLTextureAdvection.h"
#include "vtkOpenGLUnsteadyTextureAdvection.h"

#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkResampleToImage.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
struct Options
{
  int Dims[3] = { 81, 41, 11 };
  int Steps = 20;
  int Frames = 100;
};

double Seconds(const std::function<void()>& work)
{
  const auto t0 = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The double gyre with @p stored steps @p spacing apart.
vtkSmartPointer<vtkCurvilinearFlowSource> Gyre(const Options& o, int stored, double spacing)
{
  auto s = vtkSmartPointer<vtkCurvilinearFlowSource>::New();
  s->SetCaseToDoubleGyre();
  s->SetDimensions(o.Dims[0], o.Dims[1], o.Dims[2]);
  s->SetNumberOfTimeSteps(stored);
  s->SetTimeStepSpacing(spacing);
  return s;
}

/// A white-noise texture on @p like's texels.
vtkSmartPointer<vtkImageData> Noise(vtkImageData* like)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(like->GetDimensions());
  vtkNew<vtkFloatArray> v;
  v->SetNumberOfTuples(like->GetNumberOfPoints());
  vtkNew<vtkMinimalStandardRandomSequence> random;
  for (vtkIdType n = 0; n < v->GetNumberOfTuples(); ++n, random->Next())
    v->SetValue(n, static_cast<float>(random->GetValue()));
  image->GetPointData()->SetScalars(v);
  return image;
}

/// The double gyre's series (@p stored steps @p spacing apart) -> C-Space -> the unsteady
/// advection of white noise on @p backend.
struct UnsteadyChain
{
  vtkSmartPointer<vtkCurvilinearFlowSource> Source;
  vtkNew<vtkCToCSpaceResample> CSpace;
  vtkNew<vtkOpenGLUnsteadyTextureAdvection> Advection;
  UnsteadyChain(const Options& o, int stored, double spacing, int backend)
    : Source(Gyre(o, stored, spacing))
  {
    this->CSpace->SetInputConnection(this->Source->GetOutputPort());
    this->CSpace->UpdateTimeStep(0.0);
    this->Advection->SetInputConnection(this->CSpace->GetOutputPort());
    this->Advection->SetInitialTextureData(
      Noise(vtkImageData::SafeDownCast(this->CSpace->GetOutputDataObject(0))));
    this->Advection->SetBackend(backend);
  }
  double Update()
  {
    return Seconds([&] { this->Advection->GetExecutive()->Update(); });
  }
};

void NewStep(const Options& o)
{
  auto source = Gyre(o, 3, 0.5);
  source->UpdateTimeStep(0.0);
  vtkNew<vtkStructuredGrid> first, second;
  first->DeepCopy(source->GetOutputDataObject(0));
  source->UpdateTimeStep(0.5);
  second->DeepCopy(source->GetOutputDataObject(0));
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputData(first);
  const double tFirst = Seconds([&] { cspace->Update(); });
  bool odd = false;
  const double tNew = cfbench::MedianSeconds(7,
    [&]
    {
      cspace->SetInputData((odd = !odd) ? second.Get() : first.Get());
      cspace->Update();
    });
  int dims[3];
  vtkImageData::SafeDownCast(cspace->GetOutputDataObject(0))->GetDimensions(dims);
  vtkNew<vtkResampleToImage> box;
  box->SetInputDataObject(second);
  box->UseInputBoundsOn();
  box->SetSamplingDimensions(dims);
  box->Update(); // warm-up
  const double tBox = cfbench::MedianSeconds(3,
    [&]
    {
      box->Modified();
      box->Update();
    });
  std::printf("new time step, %d x %d x %d nodes -> %d x %d x %d texels:\n", o.Dims[0], o.Dims[1],
    o.Dims[2], dims[0], dims[1], dims[2]);
  std::printf("  vtkCToCSpaceResample first execution %.4f s, a new step %.4f s (%.2fx)\n", tFirst,
    tNew, tFirst / tNew);
  std::printf(
    "  vtkResampleToImage on the same step %.4f s (%.1fx the new step)\n", tBox, tBox / tNew);
}

/// Seconds per step of @p run(steps), from the medians of three runs of S and of 2S steps.
double PerStep(int s, const std::function<double(int)>& run)
{
  auto median = [&](int steps)
  {
    double t[3] = { run(steps), run(steps), run(steps) };
    std::sort(t, t + 3);
    return t[1];
  };
  const double a = median(s), b = median(2 * s);
  return (b - a) / s;
}

void StepsPerSecond(const Options& o)
{
  const double h = 0.05;
  for (int backend : { 0, 1 })
  {
    const char* name = backend ? "GPU" : "CPU";
    vtkNew<vtkRenderWindow> window; // (one context for every run: its creation not counted)
    window->SetOffScreenRendering(1);
    auto steady = [&](int steps)
    {
      auto source = Gyre(o, 1, 1.0);
      vtkNew<vtkCToCSpaceResample> cspace;
      cspace->SetInputConnection(source->GetOutputPort());
      vtkNew<vtkOpenGLTextureAdvection> adv;
      adv->SetInputConnection(cspace->GetOutputPort());
      adv->SetBackend(backend);
      adv->SetRenderWindow(window);
      adv->SetTimeStep(h);
      adv->SetNumberOfSteps(steps);
      cspace->Update();
      return Seconds([&] { adv->Update(); });
    };
    std::string used;
    auto unsteady = [&](int steps)
    {
      UnsteadyChain c(o, 2, steps * h, backend);
      c.Advection->SetRenderWindow(window);
      c.Advection->SetTimeStep(h);
      const double t = c.Update();
      used = c.Advection->GetLastBackend();
      return t;
    };
    const double s = PerStep(o.Steps, steady), u = PerStep(o.Steps, unsteady);
    std::printf("advection on the %s (ran on the %s): steady %.1f steps/s, unsteady %.1f steps/s "
                "(%.2fx the steady step's time)\n",
      name, used.c_str(), 1.0 / s, 1.0 / u, u / s);
  }
}

void Frames(const Options& o)
{
  for (int backend : { 0, 1 })
  {
    UnsteadyChain c(o, o.Frames, 0.1, backend);
    vtkOpenGLUnsteadyTextureAdvection* adv = c.Advection;
    adv->UseSeriesTimeRangeOff();
    adv->SetStartTime(0.0);
    double total = 0.0;
    for (int f = 1; f < o.Frames; ++f)
    {
      adv->SetEndTime(0.1 * f);
      total += c.Update();
    }
    std::printf("series of %d stored steps, a frame per step, on the %s: %.4f s per frame (%d "
                "steps in all, at most %d fields held on the host%s)\n",
      o.Frames, adv->GetLastBackend(), total / (o.Frames - 1), adv->GetLastTotalSteps(),
      adv->GetLastResidentFields(),
      backend ? (", " + std::to_string(adv->GetLastResidentTextures()) + " on the GPU").c_str()
              : "");
  }
}
}

int main(int argc, char* argv[])
{
  curviflow::UseThreadedSMPBackend(); // (the library's default, reported below)
  Options o;
  for (int a = 1; a < argc; ++a)
  {
    if (!std::strcmp(argv[a], "--dims") && a + 3 < argc)
    {
      for (int k = 0; k < 3; ++k)
        o.Dims[k] = std::atoi(argv[++a]);
    }
    else if (!std::strcmp(argv[a], "--steps") && a + 1 < argc)
      o.Steps = std::atoi(argv[++a]);
    else if (!std::strcmp(argv[a], "--frames") && a + 1 < argc)
      o.Frames = std::atoi(argv[++a]);
    else
    {
      std::fprintf(
        stderr, "usage: BenchUnsteadyAdvection [--dims I J K] [--steps S] [--frames F]\n");
      return EXIT_FAILURE;
    }
  }
  if (o.Dims[0] < 2 || o.Dims[1] < 2 || o.Dims[2] < 2 || o.Steps < 1 || o.Frames < 2)
  {
    std::fprintf(stderr, "BenchUnsteadyAdvection: dimensions >= 2, steps >= 1, frames >= 2\n");
    return EXIT_FAILURE;
  }
  std::printf(
    "%d threads (%s)\n", vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend());
  NewStep(o);
  StepsPerSecond(o);
  Frames(o);
  return EXIT_SUCCESS;
}
