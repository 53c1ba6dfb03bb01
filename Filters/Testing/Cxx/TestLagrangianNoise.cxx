// SPDX-License-Identifier: BSD-3-Clause
// Lagrangian noise (COORDINATES mode with NoiseResetInterval): after 1,000 steps on the rotating
// cylinder and in a through-flow channel (fresh noise at the inflow) the texture keeps at least
// 80 % of the variance of uniform noise, and four steps later it has changed by at least 0.1
// on average (the picture keeps moving); property advection of the same noise greys out.
#include "CurviFlowTestFlows.h"
#include "CurviFlowTestMacros.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkTextureAdvection.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <cmath>
#include <iostream>
#include <vector>

namespace
{
constexpr double UniformVariance = 1.0 / 12.0;
constexpr double RetainedVariance = 0.8; ///< of the uniform noise's
constexpr double ChangeFloor = 0.1;      ///< mean |difference| over four steps
constexpr int Steps = 1000, Later = 4, ResetInterval = 32;
constexpr double TexelsPerStep = 0.7; ///< not a whole texel: lookups interpolate

std::vector<double> Run(vtkTextureAdvection* adv, int steps)
{
  adv->SetNumberOfSteps(steps);
  adv->Update();
  return cftest::ScalarValues(adv->GetOutput());
}

double Variance(const std::vector<double>& v)
{
  double m = 0.0, m2 = 0.0;
  for (double x : v)
  {
    m += x;
    m2 += x * x;
  }
  m /= v.size();
  return m2 / v.size() - m * m;
}

int Check(const char* name, vtkAlgorithmOutput* cspace, bool closed)
{
  vtkNew<vtkTextureAdvection> noise;
  noise->SetInputConnection(cspace);
  noise->SetMode(vtkTextureAdvection::COORDINATES);
  noise->SetNoiseResetInterval(ResetInterval);
  noise->SetTexelsPerStep(TexelsPerStep);
  const std::vector<double> a = Run(noise, Steps), b = Run(noise, Steps + Later);
  double change = 0.0;
  for (std::size_t n = 0; n < a.size(); ++n)
  {
    change += std::abs(a[n] - b[n]);
  }
  change /= a.size();
  vtkNew<vtkTextureAdvection> property; // the same noise, advected as values
  property->SetInputConnection(cspace);
  property->SetTexelsPerStep(TexelsPerStep);
  const double grey = Variance(Run(property, Steps)) / UniformVariance;
  const double kept = Variance(a) / UniformVariance;
  std::cout << name << ": after " << Steps << " steps Lagrangian noise keeps " << 100 * kept
            << " % of the variance (property advection " << 100 * grey << " %), " << Later
            << " steps later it changed by " << change << " on average\n";
  CF_CHECK(kept >= RetainedVariance);
  CF_CHECK(change >= ChangeFloor);
  // (In a through-flow, property advection's texture is replaced by the inflow value instead.)
  CF_CHECK(!closed || grey < 0.5 * kept);
  return EXIT_SUCCESS;
}
}

int TestLagrangianNoise(int, char*[])
{
  cftest::ResampledFlow cylinder, channel;
  cftest::SetRotatingCylinder(cylinder);
  cftest::SetChannel(channel);
  if (Check("rotating cylinder", cylinder.Output(), true) != EXIT_SUCCESS ||
    Check("boundary-layer channel", channel.Output(), false) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
