// SPDX-License-Identifier: BSD-3-Clause
// The MACCORMACK and LEVEL_SET schemes on the GPU equal the CPU reference within 1e-4: a dye
// box carried round the synthetic cylinder (periodic j), with continuous injection and fading,
// as a level set (and its animation continues on the GPU), and noise through an open channel
// (inflow faces). And an animation of pulsed noise spots keeps moving for 300 frames.
#include "CurviFlowTestFlows.h"
#include "CurviFlowTestMacros.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkGPUTextureAdvector.h"
#include "vtkOpenGLTextureAdvection.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <vector>

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double Tolerance = 1e-4;

/// Largest |GPU - CPU| of @p adv's output with both backends (negative: the GPU did not run).
double GPUVersusCPU(vtkOpenGLTextureAdvection* adv)
{
  adv->SetBackend(vtkOpenGLTextureAdvection::CPU);
  adv->Update();
  vtkNew<vtkImageData> cpu;
  cpu->DeepCopy(adv->GetOutput());
  adv->SetBackend(vtkOpenGLTextureAdvection::GPU);
  adv->Update();
  if (std::strcmp(adv->GetLastBackend(), "GPU") != 0)
  {
    return -1.0;
  }
  vtkDataArray* a = cpu->GetPointData()->GetScalars();
  vtkDataArray* b = adv->GetOutput()->GetPointData()->GetScalars();
  double diff = 0.0;
  for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
  {
    diff = std::max(diff, std::abs(a->GetComponent(t, 0) - b->GetComponent(t, 0)));
  }
  return diff;
}

/// curviflow-render's animation of sparse noise spots (MacCormack, pulsed injection every 24
/// steps, fading): for 300 frames of 4 GPU steps the texture keeps changing, by at least
/// MovingFloor on average per frame.
int CheckKeepsMoving(vtkAlgorithmOutput* cspace)
{
  constexpr int Frames = 300, StepsPerFrame = 4;
  constexpr double MovingFloor = 1e-3;
  vtkNew<vtkOpenGLTextureAdvection> adv;
  adv->SetInputConnection(cspace);
  adv->SetInitialTexture(vtkTextureAdvection::SPARSE_NOISE);
  adv->SetSpotDensity(0.02);
  adv->SetSchemeToMacCormack();
  adv->SetContinuousInjection(true);
  adv->SetAttenuation(0.012);
  adv->SetInjectionPeriod(24);
  adv->SetInjectionSteps(12);
  adv->SetTexelsPerStep(2.0);
  adv->SetNumberOfSteps(120);
  adv->Update();
  CF_CHECK(std::strcmp(adv->GetLastBackend(), "GPU") == 0);
  std::vector<float> before(adv->GetOutput()->GetNumberOfPoints()), after(before.size());
  CF_CHECK(adv->GetAdvector()->Download(before.data()));
  double least = 1e30;
  for (int f = 0; f < Frames; ++f)
  {
    CF_CHECK(adv->AdvanceOnGPU(StepsPerFrame) && adv->GetAdvector()->Download(after.data()));
    double change = 0.0;
    for (std::size_t n = 0; n < after.size(); ++n)
      change += std::abs(after[n] - before[n]);
    least = std::min(least, change / after.size());
    before.swap(after);
  }
  std::cout << "animation of noise spots: the smallest mean change of " << Frames << " frames is "
            << least << "\n";
  CF_CHECK(least >= MovingFloor);
  return EXIT_SUCCESS;
}
}

int TestGPUSharpAdvection(int, char*[])
{
  cftest::ResampledFlow cylinder;
  cftest::SetRotatingCylinder(cylinder, 2.0);
  vtkNew<vtkOpenGLTextureAdvection> adv;
  adv->SetInputConnection(cylinder.Output());
  adv->SetSchemeToMacCormack();
  adv->SetInitialTexture(vtkTextureAdvection::DYE_BOX);
  adv->SetDyeBox(2.0, 6.0, 4.0, 12.0, 0.0, 2.0);
  adv->SetNumberOfSteps(100);
  adv->SetTimeStep(2.0 * Pi / 200.0);
  const double rotation = GPUVersusCPU(adv);
  std::cout << "cylinder dye box, 100 MacCormack steps: GPU vs CPU " << rotation << "\n";
  if (rotation < 0.0)
  {
    std::cout << "no GPU context: skipped\n";
    return 125;
  }
  CF_CHECK(rotation <= Tolerance);

  adv->SetContinuousInjection(true);
  adv->SetAttenuation(0.02);
  adv->SetIntegrator(vtkTextureAdvection::EULER);
  const double injected = GPUVersusCPU(adv);
  std::cout << "with injection and fading (Euler): GPU vs CPU " << injected << "\n";
  CF_CHECK(injected >= 0.0 && injected <= Tolerance);
  adv->SetInjectionPeriod(10);
  adv->SetInjectionSteps(3);
  const double pulsed = GPUVersusCPU(adv);
  std::cout << "pulsed injection (3 of 10 steps): GPU vs CPU " << pulsed << "\n";
  CF_CHECK(pulsed >= 0.0 && pulsed <= Tolerance);
  adv->SetInjectionPeriod(0);

  adv->SetContinuousInjection(false);
  adv->SetAttenuation(0.0);
  adv->SetIntegrator(vtkTextureAdvection::RK4);
  adv->SetSchemeToLevelSet();
  // (GPU and CPU round differently, by about 1e-6 per step; after many steps a texel next to
  // the interface can be classified differently by that round-off, a local difference.)
  adv->SetNumberOfSteps(60);
  const double levelSet = GPUVersusCPU(adv);
  std::cout << "cylinder dye box, 60 level-set steps: GPU vs CPU " << levelSet << "\n";
  CF_CHECK(levelSet >= 0.0 && levelSet <= Tolerance);
  // The animation continues on the GPU: the texture drawn is the dye (in [0, 1]).
  CF_CHECK(adv->AdvanceOnGPU(8));
  std::vector<float> phi(adv->GetOutput()->GetNumberOfPoints());
  CF_CHECK(adv->GetAdvector()->Download(phi.data()));
  const auto range = std::minmax_element(phi.begin(), phi.end());
  std::cout << "level set after 8 more GPU steps: phi in [" << *range.first << ", " << *range.second
            << "]\n";
  CF_CHECK(*range.first >= -adv->GetLevelSetBand() && *range.second <= adv->GetLevelSetBand());
  CF_CHECK(*range.first < 0.0f && *range.second > 0.0f); // the dye is still there
  CF_CHECK(adv->GetAdvector()->GetCurrentTexture() != nullptr);

  cftest::ResampledFlow channel; // inflow faces
  cftest::SetChannel(channel);
  vtkNew<vtkOpenGLTextureAdvection> adv2;
  adv2->SetInputConnection(channel.Output());
  adv2->SetSchemeToMacCormack();
  adv2->SetInitialTexture(vtkTextureAdvection::WHITE_NOISE);
  adv2->SetNumberOfSteps(20);
  adv2->SetTimeStep(0.05);
  adv2->SetInflowValue(0.25);
  const double open = GPUVersusCPU(adv2);
  std::cout << "boundary-layer channel noise, 20 MacCormack steps: GPU vs CPU " << open << "\n";
  CF_CHECK(open >= 0.0 && open <= Tolerance);
  return CheckKeepsMoving(channel.Output());
}
