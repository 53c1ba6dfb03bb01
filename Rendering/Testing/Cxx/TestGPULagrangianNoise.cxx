// SPDX-License-Identifier: BSD-3-Clause
// Lagrangian noise on the GPU equals the CPU reference: after 200 steps (six resets of each
// coordinate set) on the rotating cylinder and in the through-flow channel, the texels agree
// within 1e-4 except where a coordinate within round-off of a texel boundary picks the other
// nearest texel (at most 0.5 % of them); the animation continues on the GPU and matches the
// CPU run of as many steps.
#include "CurviFlowTestFlows.h"
#include "CurviFlowTestMacros.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkGPUTextureAdvector.h"
#include "vtkOpenGLTextureAdvection.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <cmath>
#include <cstring>
#include <iostream>
#include <vector>

namespace
{
constexpr double Tolerance = 1e-4;
constexpr double MaximumOffFraction = 0.005;
constexpr int Steps = 200, Interval = 32;

/// @p adv set up for Lagrangian noise on @p cspace, @p steps steps.
void ConfigureNoise(vtkTextureAdvection* adv, vtkAlgorithmOutput* cspace, int steps)
{
  adv->SetInputConnection(cspace);
  adv->SetMode(vtkTextureAdvection::COORDINATES);
  adv->SetNoiseResetInterval(Interval);
  adv->SetTexelsPerStep(0.7);
  adv->SetNumberOfSteps(steps);
}

/// Fraction of texels of @p a and @p b that differ by more than Tolerance.
double OffFraction(const std::vector<double>& a, const std::vector<double>& b)
{
  std::size_t off = 0;
  for (std::size_t n = 0; n < a.size(); ++n)
    off += std::abs(a[n] - b[n]) > Tolerance ? 1 : 0;
  return double(off) / a.size();
}

int Check(const char* name, vtkAlgorithmOutput* cspace)
{
  vtkNew<vtkOpenGLTextureAdvection> adv;
  ConfigureNoise(adv, cspace, Steps);
  adv->SetBackend(vtkOpenGLTextureAdvection::CPU);
  adv->Update();
  const std::vector<double> cpu = cftest::ScalarValues(adv->GetOutput());
  adv->SetBackend(vtkOpenGLTextureAdvection::GPU);
  adv->Update();
  if (std::strcmp(adv->GetLastBackend(), "GPU") != 0)
  {
    std::cout << "no GPU context: skipped\n";
    return 125;
  }
  const double off = OffFraction(cpu, cftest::ScalarValues(adv->GetOutput()));
  std::cout << name << ", " << Steps << " steps: " << 100 * off
            << " % of the texels differ from the CPU by more than " << Tolerance << "\n";
  CF_CHECK(off <= MaximumOffFraction);

  // The animation: 8 more steps on the GPU against the CPU run of Steps + 8.
  CF_CHECK(adv->AdvanceOnGPU(8));
  std::vector<float> gpu(cpu.size());
  CF_CHECK(adv->GetAdvector()->DownloadNoise(gpu.data()));
  vtkNew<vtkTextureAdvection> ref;
  ConfigureNoise(ref, cspace, Steps + 8);
  ref->Update();
  const std::vector<double> later = cftest::ScalarValues(ref->GetOutput());
  const double offLater = OffFraction(later, std::vector<double>(gpu.begin(), gpu.end()));
  std::cout << "  8 animation steps later: " << 100 * offLater << " % differ\n";
  CF_CHECK(offLater <= MaximumOffFraction);
  CF_CHECK(adv->GetAdvector()->GetCurrentTexture() != nullptr);
  return EXIT_SUCCESS;
}
}

int TestGPULagrangianNoise(int, char*[])
{
  cftest::ResampledFlow cylinder, channel;
  cftest::SetRotatingCylinder(cylinder);
  cftest::SetChannel(channel);
  const int r = Check("rotating cylinder", cylinder.Output());
  return r != EXIT_SUCCESS ? r : Check("boundary-layer channel", channel.Output());
}
