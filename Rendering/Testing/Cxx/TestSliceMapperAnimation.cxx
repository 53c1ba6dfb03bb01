// SPDX-License-Identifier: BSD-3-Clause
// Animation: the caller advances the GPU advection by StepsPerFrame steps before each render
// (adv->AdvanceOnGPU, then window->Render()) and vtkCurvilinearSliceMapper draws the
// advection's texture straight from the GPU through its texture provider. After F frames the
// GPU texture equals the CPU reference run for NumberOfSteps + F * StepsPerFrame steps; the
// picture moves from frame to frame; a mapper in another window gets no texture and an error
// that says to call SetRenderWindow, and the advection stays where it is, unchanged; a
// provider of an advection without a GPU run gives no texture either; 200 frames do not grow
// the process memory (with Mesa llvmpipe, GPU memory is process memory too; the test runs
// serially, as Mesa's transient buffers vary with the load). With the argument --soak (the
// ctest TestAnimationSoak): 1,000 frames in a smaller window, the same memory bounds, and the
// texture still finite and bounded (the continuously injected, fading dye of this steady
// rotation settles; that pulsed injection keeps a picture moving is TestGPUSharpAdvection's).
#include "CurviFlowImageCompare.h"
#include "CurviFlowTestMacros.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkCurvilinearTextureProvider.h"
#include "vtkGPUTextureAdvector.h"
#include "vtkOpenGLTextureAdvection.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTestErrorObserver.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
/// Resident set size of this process in MiB (Linux), or -1.
double ResidentMiB()
{
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  if (!(statm >> pages >> resident))
    return -1.0;
  return resident * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

void Configure(vtkTextureAdvection* adv, int steps)
{
  adv->SetInitialTexture(vtkTextureAdvection::DYE_BOX);
  adv->SetDyeBox(2.0, 6.0, 0.0, 3.0, 0.0, 5.0);
  adv->ContinuousInjectionOn();
  adv->SetAttenuation(0.02);
  adv->SetIntegrator(vtkTextureAdvection::RK4);
  adv->SetTimeStep(0.05);
  adv->SetNumberOfSteps(steps);
}
}

/// Orbits @p ren for a warm-up and 4 @p quarterFrames more frames, @p adv advanced by
/// @p stepsPerFrame steps before each: no growth of the process memory.
int CheckMemory(vtkRenderer* ren, vtkRenderWindow* win, vtkOpenGLTextureAdvection* adv,
  int stepsPerFrame, int quarterFrames)
{
  // 200 frames: no growth of the process memory. The working set depends on the view (slice
  // sizes, Mesa's buffers), so a warm-up orbit visits every view first; then 200 frames orbit
  // again, and the medians of the resident size over each quarter of them (50 frames) are
  // compared (single samples fluctuate by MiBs, and Mesa may grow once by a few MiB at some
  // frame: a leak grows every quarter).
  for (int f = 0; f < 100; ++f)
  {
    ren->GetActiveCamera()->Azimuth(3.6);
    CF_CHECK(adv->AdvanceOnGPU(stepsPerFrame));
    win->Render();
  }
  constexpr int Quarters = 4;
  const int QuarterFrames = quarterFrames;
  std::vector<double> samples[Quarters];
  for (int f = 0; f < Quarters * QuarterFrames; ++f)
  {
    ren->GetActiveCamera()->Azimuth(1.8);
    CF_CHECK(adv->AdvanceOnGPU(stepsPerFrame));
    win->Render();
    if (f % 5 == 4)
    {
      samples[f / QuarterFrames].push_back(ResidentMiB());
    }
  }
  auto median = [](std::vector<double> v)
  {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  double m[Quarters], smallestGrowth = 1e30;
  for (int q = 0; q < Quarters; ++q)
  {
    m[q] = median(samples[q]);
    if (q > 0)
      smallestGrowth = std::min(smallestGrowth, m[q] - m[q - 1]);
  }
  std::cout << "resident memory, medians over the 4 quarters of " << Quarters * QuarterFrames
            << " frames: " << m[0] << ", " << m[1] << ", " << m[2] << ", " << m[3] << " MiB"
            << std::endl;
  // 2 MiB per quarter in every quarter: any leak of 40 KiB (soak: 8 KiB) or more per frame fails
  // (the
  // accumulation texture is 230 KiB, the slices' vertex buffer larger); a leak-free run's
  // quarters differ by less than 0.1 MiB when run alone, and a one-time step of Mesa's shows in
  // one quarter only. The whole run must not grow by more than 16 MiB either.
  CF_CHECK(m[0] > 0.0 && smallestGrowth < 2.0 && m[3] - m[0] < 16.0);
  return EXIT_SUCCESS;
}

/// The GPU texture after the animation: finite, within the dye's [0, 1], and not faded away.
int CheckTexture(vtkOpenGLTextureAdvection* adv, vtkIdType texels)
{
  std::vector<float> values(texels);
  CF_CHECK(adv->GetAdvector()->Download(values.data()));
  double peak = 0.0;
  for (const float v : values)
  {
    CF_CHECK_MSG(std::isfinite(v) && v >= -1e-4f && v <= 1.0f + 1e-4f, "texel value " << v);
    peak = std::max(peak, double(v));
  }
  std::cout << "after " << adv->GetAnimationSteps() << " GPU steps: all " << texels
            << " texels finite in [0, 1], peak " << peak << std::endl;
  CF_CHECK(peak > 0.5);
  return EXIT_SUCCESS;
}

/**
 * The contract's refusals. A mapper in @p other's window, given the provider of @p adv
 * (which computes in another window's context), draws nothing and reports an error that
 * tells the caller to call SetRenderWindow; @p adv is not moved, modified or advanced, and
 * its texture is still there for its own window @p own. An advection whose last update ran on
 * the CPU gives no texture either, with an error saying so.
 */
int CheckRefusals(vtkOpenGLTextureAdvection* adv, vtkRenderWindow* own, vtkAlgorithm* grid)
{
  vtkCurvilinearTextureProvider* provider = adv->GetTextureProvider();
  const int steps = adv->GetAnimationSteps();
  const vtkMTimeType mtime = adv->GetMTime();
  {
    vtkNew<vtkRenderWindow> other;
    other->SetSize(64, 64);
    other->SetMultiSamples(0);
    vtkNew<vtkRenderer> ren;
    other->AddRenderer(ren);
    vtkNew<vtkCurvilinearSliceMapper> mapper;
    mapper->SetInputConnection(grid->GetOutputPort());
    mapper->SetTextureProvider(provider);
    vtkNew<vtkTest::ErrorObserver> errors;
    mapper->AddObserver(vtkCommand::ErrorEvent, errors);
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    ren->AddVolume(volume);
    ren->ResetCamera();
    other->Render();
    const std::string message = errors->GetErrorMessage();
    std::cout << "a mapper in another window: " << mapper->GetLastTriangleCount()
              << " triangles, error: " << message << std::endl;
    CF_CHECK(errors->GetError() && mapper->GetLastTriangleCount() == 0);
    CF_CHECK(message.find("call SetRenderWindow(<the mapper's render window>) on the advection "
                          "before updating it") != std::string::npos);
    auto* otherGL = vtkOpenGLRenderWindow::SafeDownCast(other);
    CF_CHECK(otherGL && provider->RequestTexture(otherGL) == nullptr);
    CF_CHECK(std::string(provider->GetLastError()).find("SetRenderWindow") != std::string::npos);
    CF_CHECK(adv->GetRenderWindow() == own);
  } // (the other window goes away: its release leaves the advection's GPU state alone)
  CF_CHECK(adv->GetAnimationSteps() == steps && adv->GetMTime() == mtime);
  CF_CHECK(adv->RanOnGPU() &&
    provider->RequestTexture(vtkOpenGLRenderWindow::SafeDownCast(own)) != nullptr);

  // No GPU run: no texture, and the error says to update with the GPU backend.
  vtkNew<vtkOpenGLTextureAdvection> cpu;
  cpu->SetInputConnection(adv->GetInputConnection(0, 0));
  cpu->SetBackend(vtkOpenGLTextureAdvection::CPU);
  cpu->SetRenderWindow(own);
  Configure(cpu, 2);
  cpu->Update();
  vtkCurvilinearTextureProvider* none = cpu->GetTextureProvider();
  CF_CHECK(none->RequestTexture(vtkOpenGLRenderWindow::SafeDownCast(own)) == nullptr);
  std::cout << "an advection run on the CPU: " << none->GetLastError() << std::endl;
  CF_CHECK(
    std::string(none->GetLastError()).find("update it with the GPU backend") != std::string::npos);
  return EXIT_SUCCESS;
}

int TestSliceMapperAnimation(int argc, char* argv[])
{
  const bool soak = argc > 1 && std::string(argv[argc - 1]) == "--soak";
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToCylinder();
  src->SetInnerRadius(0.4);
  src->SetOuterRadius(1.0);
  src->SetHeight(0.4);
  src->SetDimensions(12, 41, 6);
  vtkNew<vtkCToCSpaceResample> cs;
  cs->SetInputConnection(src->GetOutputPort());

  vtkNew<vtkRenderWindow> win;
  win->SetSize(120, 120);
  win->SetMultiSamples(0);
  vtkNew<vtkRenderer> ren;
  win->AddRenderer(ren);
  vtkNew<vtkOpenGLTextureAdvection> adv;
  adv->SetInputConnection(cs->GetOutputPort());
  adv->SetRenderWindow(win); // (the mapper draws the GPU texture only in this context)
  Configure(adv, 10);
  const int stepsPerFrame = 2;
  vtkNew<vtkCurvilinearSliceMapper> mapper;
  mapper->SetInputConnection(src->GetOutputPort());
  mapper->SetTextureConnection(adv->GetOutputPort());
  mapper->SetTextureProvider(adv->GetTextureProvider());
  mapper->SetSampleDistance(0.025);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.1, 0.2, 0.9);
  color->AddRGBPoint(1.0, 1.0, 0.9, 0.2);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(1.0, 0.8);
  vtkNew<vtkVolumeProperty> prop;
  prop->SetColor(color);
  prop->SetScalarOpacity(opacity);
  prop->SetInterpolationTypeToLinear();
  prop->SetScalarOpacityUnitDistance(0.05);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(prop);
  ren->AddVolume(volume);
  ren->GetActiveCamera()->SetPosition(0.0, 0.0, 5.0);
  ren->GetActiveCamera()->SetFocalPoint(0.0, 0.0, 0.2);
  ren->ResetCamera();

  adv->Update();
  CF_CHECK(std::string(adv->GetLastBackend()) == "GPU");
  // Each frame shows stepsPerFrame more steps: the caller advances, then renders.
  CF_CHECK(adv->AdvanceOnGPU(stepsPerFrame));
  win->Render();
  const auto first = cftest::Capture(win);
  const int frames = 12;
  for (int f = 1; f < frames; ++f)
  {
    CF_CHECK(adv->AdvanceOnGPU(stepsPerFrame));
    win->Render();
  }
  const auto later = cftest::Capture(win);
  double mean;
  int max;
  cftest::Difference(first, later, mean, max);
  std::cout << "after " << frames << " frames (" << adv->GetAnimationSteps()
            << " GPU steps): image change mean " << mean << ", max " << max << ", covered "
            << cftest::Covered(later) << " pixels" << std::endl;
  CF_CHECK(adv->GetAnimationSteps() == frames * stepsPerFrame);
  CF_CHECK(mean > 0.5 && max > 40 && cftest::Covered(later) > 1000);

  // The GPU texture equals the CPU reference run for all the steps.
  vtkNew<vtkTextureAdvection> cpu;
  cpu->SetInputConnection(cs->GetOutputPort());
  Configure(cpu, 10 + frames * stepsPerFrame);
  cpu->Update();
  vtkDataArray* ref = cpu->GetOutput()->GetPointData()->GetScalars();
  std::vector<float> gpu(ref->GetNumberOfTuples());
  CF_CHECK(adv->GetAdvector()->Download(gpu.data()));
  double err = 0.0, peak = 0.0;
  for (vtkIdType t = 0; t < ref->GetNumberOfTuples(); ++t)
  {
    err = std::max(err, std::abs(gpu[t] - ref->GetComponent(t, 0)));
    peak = std::max(peak, ref->GetComponent(t, 0));
  }
  std::cout << "GPU animation vs CPU reference after " << 10 + frames * stepsPerFrame
            << " steps: max difference " << err << " (values up to " << peak << ")" << std::endl;
  CF_CHECK(err < 1e-4 && peak > 0.5);
  if (CheckRefusals(adv, win, src) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }

  if (soak)
  {
    win->SetSize(64, 64);
    mapper->SetSampleDistance(0.1);
  }
  if (CheckMemory(ren, win, adv, stepsPerFrame, soak ? 250 : 50) != EXIT_SUCCESS ||
    CheckTexture(adv, ref->GetNumberOfTuples()) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }

  // Releasing the graphics resources and rendering again works.
  mapper->ReleaseGraphicsResources(win);
  adv->Modified();
  win->Render();
  CF_CHECK(mapper->GetLastTriangleCount() > 0);
  return EXIT_SUCCESS;
}
