// SPDX-License-Identifier: BSD-3-Clause
// GPU texture advection against the CPU reference: synthetic cylinder, blunt fin and LOX post
// (max abs difference <= 1e-4 on unit-range textures with exact interpolation), the hardware
// filter's difference (within what its measured weight precision allows), uint8 stagnation on the
// GPU, incremental advancing with textures kept on the GPU, release and re-use, and the logged
// fall-back to the CPU without a display. Without shared/data the synthetic checks still run and
// the test reports skipped (125).
#include "CurviFlowData.h"
#include "CurviFlowTestMacros.h"
#include "TextureAdvectionKernel.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkGPUTextureAdvector.h"
#include "vtkOpenGLTextureAdvection.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{
std::vector<float> Values(vtkTextureAdvection* adv)
{
  adv->Update();
  vtkDataArray* a = adv->GetOutput()->GetPointData()->GetArray("AdvectedTexture");
  std::vector<float> v(a->GetNumberOfTuples());
  for (std::size_t t = 0; t < v.size(); ++t)
    v[t] = float(a->GetTuple1(t));
  return v;
}

double MaxDiff(const std::vector<float>& a, const std::vector<float>& b)
{
  double d = 0.0;
  for (std::size_t t = 0; t < a.size(); ++t)
    d = std::max(d, double(std::abs(a[t] - b[t])));
  return d;
}

/// A field at rest on @p d0 x @p d1 x @p d2 texels with value and result buffers.
struct RestingField
{
  curviflow::AdvectionField F;
  std::vector<float> Velocity, Values, Got;
  RestingField(int d0, int d1, int d2)
  {
    F.Dims[0] = d0;
    F.Dims[1] = d1;
    F.Dims[2] = d2;
    Velocity.assign(3 * F.NumberOfTexels(), 0.0f);
    Values.resize(F.NumberOfTexels());
    Got.resize(Values.size());
    F.Velocity = Velocity.data();
  }
};

/// The texture unit's filter-weight error: the largest |got - exact| of one hardware-filtered
/// lookup at a fraction s of a texel between texels 0 and 1 (a uniform shift by s over
/// alternating 0/1 texels; the uniform velocity's own lookups are exact whatever the weights).
/// OpenGL leaves the weights' precision to the implementation: fp32 in Mesa's llvmpipe, 8
/// fractional bits (an error up to 2^-9) on common GPUs. Negative on failure.
double HardwareWeightError()
{
  RestingField rest(8, 3, 3);
  curviflow::AdvectionField& f = rest.F;
  std::vector<float>&vel = rest.Velocity, &v0 = rest.Values, &got = rest.Got;
  for (std::size_t t = 0; t < v0.size(); ++t)
    v0[t] = float(t % 2); // (i = t % 8 alternates)
  vtkNew<vtkGPUTextureAdvector> adv;
  adv->HardwareInterpolationOn();
  curviflow::AdvectionStepOptions o;
  o.Method = curviflow::Integrator::Euler;
  double worst = 0.0;
  for (const double shift : { 0.1, 0.3, 0.377, 0.6, 0.85 })
  {
    for (std::size_t t = 0; t < v0.size(); ++t)
      vel[3 * t] = float(shift / 8.0);
    if (!adv->Initialize() || !adv->SetField(f) || !adv->SetValues(v0.data()) ||
      !adv->Advance(1, o) || !adv->Download(got.data()))
      return -1.0;
    for (std::size_t t = 0; t < v0.size(); ++t)
      if (t % 8 != 0) // (i = 0 traces back out of the domain)
        worst = std::max(worst, std::abs(got[t] - ((1.0 - shift) * v0[t] + shift * v0[t - 1])));
  }
  return worst;
}

/// GPU vs CPU on one C-Space image; returns non-zero on failure. @p weightError is
/// HardwareWeightError().
int Compare(const char* name, vtkImageData* cspace, double dt, int steps, double weightError)
{
  vtkNew<vtkOpenGLTextureAdvection> gpu, cpu;
  for (vtkOpenGLTextureAdvection* a : { gpu.GetPointer(), cpu.GetPointer() })
  {
    a->SetInputData(cspace);
    a->SetNumberOfSteps(steps);
    a->SetTimeStep(dt);
    a->SetInitialTexture(vtkTextureAdvection::WHITE_NOISE);
    a->SetSeed(5);
  }
  cpu->SetBackend(vtkOpenGLTextureAdvection::CPU);
  for (int method : { vtkTextureAdvection::EULER, vtkTextureAdvection::RK4 })
  {
    gpu->SetIntegrator(method);
    cpu->SetIntegrator(method);
    gpu->HardwareInterpolationOff();
    const std::vector<float> c = Values(cpu);
    const std::vector<float> g = Values(gpu);
    CF_CHECK(std::string(gpu->GetLastBackend()) == "GPU");
    CF_CHECK(std::string(cpu->GetLastBackend()) == "CPU");
    gpu->HardwareInterpolationOn();
    const std::vector<float> h = Values(gpu);
    const double exact = MaxDiff(c, g), hw = MaxDiff(c, h);
    std::cout << name << (method ? " RK4" : " Euler") << ": GPU exact vs CPU max |diff| " << exact
              << ", GPU hardware filter vs CPU " << hw << " (sub-steps: mean "
              << cpu->GetLastSubStepMean() << ", most " << cpu->GetLastSubStepMaximum() << ")"
              << std::endl;
    // The steps of 1.5-2 CFL make the fast texels sub-step: GPU = CPU covers the rule.
    CF_CHECK(cpu->GetLastSubStepMaximum() >= 2);
    if (exact > 1e-4)
    {
      int d[3];
      cspace->GetDimensions(d);
      int shown = 0;
      for (std::size_t t = 0; t < c.size() && shown < 10; ++t)
        if (std::abs(c[t] - g[t]) > 1e-4)
        {
          vtkDataArray* vv = cspace->GetPointData()->GetArray("CSpaceVelocity");
          std::cout << "  u_p = (" << vv->GetComponent(t, 0) * d[0] << ", "
                    << vv->GetComponent(t, 1) * d[1] << ", " << vv->GetComponent(t, 2) * d[2]
                    << ") dt " << dt << " valid "
                    << cspace->GetPointData()->GetArray("ValidMask")->GetTuple1(t) << "\n";
          std::cout << "  texel (" << t % d[0] << "," << (t / d[0]) % d[1] << ","
                    << t / (d[0] * d[1]) << ") CPU " << c[t] << " GPU " << g[t] << std::endl;
          ++shown;
        }
    }
    CF_CHECK(exact <= 1e-4);
    // The hardware filter's contract is its weight precision (HardwareWeightError): per step
    // the value lookup may be off by 3 weight errors (three axes, unit-range noise), and the
    // velocity lookups move the traced point by as much again (an allowance: dt |u| <= 2
    // texels here); the errors add over the steps, on top of the exact path's 1e-4. (llvmpipe:
    // weight error 1.9e-7, the bound 1.1e-4 for 10 steps against 5.2e-5 on the LOX post; 8-bit
    // weights: 0.12.)
    const double hwBound = 1e-4 + steps * 6.0 * weightError;
    CF_CHECK_MSG(hw <= hwBound, "hardware filter vs CPU " << hw << ", bound " << hwBound);
  }
  return EXIT_SUCCESS;
}

vtkSmartPointer<vtkImageData> RealCSpace(const std::string& xyz, const std::string& q)
{
  vtkNew<vtkCToCSpaceResample> cs;
  cs->SetInputData(cfdata::ReadPlot3D(xyz, q));
  cs->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  cs->Update();
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->ShallowCopy(cs->GetOutputDataObject(0));
  return img;
}

double CFL(vtkImageData* img)
{
  vtkDataArray* v = img->GetPointData()->GetArray("CSpaceVelocity");
  int d[3];
  img->GetDimensions(d);
  double m = 0.0;
  for (vtkIdType t = 0; t < v->GetNumberOfTuples(); ++t)
    for (int c = 0; c < 3; ++c)
      m = std::max(m, std::abs(v->GetComponent(t, c)) * d[c]);
  return 1.0 / m;
}

/// Upload / download round trip, zero velocity is the identity, a one-texel shift is exact.
int TestRoundTripAndShift()
{
  RestingField rest(8, 5, 3);
  curviflow::AdvectionField& f = rest.F;
  std::vector<float>&vel = rest.Velocity, &v0 = rest.Values, &got = rest.Got;
  for (std::size_t t = 0; t < v0.size(); ++t)
    v0[t] = curviflow::HashUniform(t, 1);
  vtkNew<vtkGPUTextureAdvector> adv;
  CF_CHECK(adv->Initialize());
  CF_CHECK(adv->SetField(f) && adv->SetValues(v0.data()) && adv->Download(got.data()));
  CF_CHECK(got == v0);
  curviflow::AdvectionStepOptions o;
  CF_CHECK(adv->Advance(3, o) && adv->Download(got.data()));
  std::cout << "zero velocity, 3 steps: max |diff| " << MaxDiff(got, v0) << std::endl;
  CF_CHECK(MaxDiff(got, v0) == 0.0);
  // One texel per unit time along +i (inflow at i = 0) and along -i (inflow at i = 7).
  o.InflowValue = -1.0f;
  for (const int dir : { +1, -1 })
  {
    for (std::size_t t = 0; t < v0.size(); ++t)
      vel[3 * t] = dir / 8.0f;
    CF_CHECK(adv->SetField(f) && adv->SetValues(v0.data(), -1.0f) && adv->Advance(1, o));
    CF_CHECK(adv->Download(got.data()));
    const int inflowI = dir > 0 ? 0 : 7;
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 8; ++i)
        {
          const std::size_t t = (std::size_t(k) * 5 + j) * 8 + i;
          CF_CHECK_MSG(std::abs(got[t] - (i == inflowI ? -1.0f : v0[t - dir])) < 1e-5f,
            "direction " << dir << " at " << i << " " << j << " " << k << ": " << got[t]);
        }
  }
  return EXIT_SUCCESS;
}

/// C-Space image of the synthetic potential-flow cylinder (17 x 49 x 6, sampling factor 2).
vtkSmartPointer<vtkImageData> SyntheticCylinder()
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToPotentialCylinder();
  src->SetDimensions(17, 49, 6);
  vtkNew<vtkCToCSpaceResample> cs;
  cs->SetInputConnection(src->GetOutputPort());
  cs->SetSamplingFactor(2.0);
  cs->Update();
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->ShallowCopy(cs->GetOutputDataObject(0));
  return img;
}

/// GPU vs CPU on the blunt fin and the LOX post; @p found is false (and nothing is compared)
/// when shared/data is missing.
int TestRealData(bool& found, double weightError)
{
  const std::string dir = cfdata::DataDirectory();
  found = !dir.empty();
  if (found)
  {
    auto bf = RealCSpace(dir + "/bluntfin/bluntfinxyz.bin", dir + "/bluntfin/bluntfinq.bin");
    if (Compare("blunt fin", bf, 1.5 * CFL(bf), 10, weightError) != EXIT_SUCCESS)
      return EXIT_FAILURE;
    auto lox = RealCSpace(dir + "/lox_post/postxyz.bin", dir + "/lox_post/postq.bin");
    if (Compare("LOX post", lox, 1.5 * CFL(lox), 10, weightError) != EXIT_SUCCESS)
      return EXIT_FAILURE;
  }
  else
  {
    std::cout << "shared/data not found: real-data comparisons skipped" << std::endl;
  }
  return EXIT_SUCCESS;
}

/// Fading, injection and noise blending match too.
int TestFadingInjectionBlending(vtkImageData* cyl)
{
  vtkNew<vtkOpenGLTextureAdvection> gpu, cpu;
  for (vtkOpenGLTextureAdvection* a : { gpu.GetPointer(), cpu.GetPointer() })
  {
    a->SetInputData(cyl);
    a->SetNumberOfSteps(15);
    a->SetTimeStep(CFL(cyl));
    a->SetInitialTexture(vtkTextureAdvection::DYE_SPHERE);
    a->SetDyeCenter(4.0, 10.0, 2.0);
    a->SetDyeRadius(1.5);
    a->ContinuousInjectionOn();
    a->SetAttenuation(0.05);
    a->SetNoiseBlend(0.1);
    a->SetInflowValue(0.25);
  }
  cpu->SetBackend(vtkOpenGLTextureAdvection::CPU);
  const double d = MaxDiff(Values(cpu), Values(gpu));
  std::cout << "fading + injection + blending: GPU vs CPU max |diff| " << d << std::endl;
  CF_CHECK(std::string(gpu->GetLastBackend()) == "GPU" && d <= 1e-4);
  return EXIT_SUCCESS;
}

/// Stagnation on the GPU: 200 steps of 1e-3 texel do not move a uint8 texture.
int TestUInt8Stagnation(vtkImageData* cyl)
{
  vtkNew<vtkOpenGLTextureAdvection> a;
  a->SetInputData(cyl);
  a->SetInitialTexture(vtkTextureAdvection::WHITE_NOISE);
  a->SetNumberOfSteps(0);
  a->SetTexturePrecision(vtkTextureAdvection::UINT8);
  a->SetBackend(vtkOpenGLTextureAdvection::CPU);
  const std::vector<float> start = Values(a);
  a->SetBackend(vtkOpenGLTextureAdvection::GPU);
  a->SetNumberOfSteps(200);
  a->SetTimeStep(1e-3 * CFL(cyl));
  const std::vector<float> u8 = Values(a);
  a->SetTexturePrecision(vtkTextureAdvection::FLOAT32);
  const std::vector<float> f32 = Values(a);
  std::cout << "GPU, 200 steps of 1e-3 CFL: uint8 max change " << MaxDiff(u8, start) << ", float32 "
            << MaxDiff(f32, start) << std::endl;
  CF_CHECK(MaxDiff(u8, start) <= 1.0 / 255.0 + 1e-6 && MaxDiff(f32, start) > 1e-3);
  return EXIT_SUCCESS;
}

/// The advector keeps its textures on the GPU: 2 x 5 steps == 10 steps; release and re-use.
int TestIncrementalAndRelease(vtkImageData* cyl)
{
  curviflow::AdvectionField f;
  cyl->GetDimensions(f.Dims);
  f.Periodic[1] = true;
  vtkFloatArray* vel = vtkFloatArray::SafeDownCast(cyl->GetPointData()->GetArray("CSpaceVelocity"));
  f.Velocity = vel->GetPointer(0);
  std::vector<float> v0(f.NumberOfTexels());
  for (std::size_t t = 0; t < v0.size(); ++t)
    v0[t] = curviflow::HashUniform(t, 9);
  curviflow::AdvectionStepOptions o;
  o.TimeStep = CFL(cyl);
  vtkNew<vtkGPUTextureAdvector> adv;
  CF_CHECK(adv->Initialize());
  CF_CHECK(adv->SetField(f) && adv->SetValues(v0.data()));
  CF_CHECK(adv->Advance(5, o) && adv->Advance(5, o));
  CF_CHECK(adv->GetCurrentTexture() != nullptr);
  std::vector<float> twice(v0.size()), once(v0.size());
  CF_CHECK(adv->Download(twice.data()));
  adv->ReleaseGraphicsResources(adv->GetRenderWindow());
  CF_CHECK(adv->GetCurrentTexture() == nullptr);
  CF_CHECK(adv->SetField(f) && adv->SetValues(v0.data()) && adv->Advance(10, o));
  CF_CHECK(adv->Download(once.data()));
  CF_CHECK(twice == once);
  // Advance before SetField fails cleanly.
  vtkNew<vtkGPUTextureAdvector> empty;
  CF_CHECK(!empty->Advance(1, o) && std::string(empty->GetLastError()).size() > 0);
  return EXIT_SUCCESS;
}

/// No display: a warning, the CPU backend, and the CPU result.
int TestNoDisplayFallback(vtkImageData* cyl)
{
  const char* display = std::getenv("DISPLAY");
  const std::string saved = display ? display : "";
  setenv("DISPLAY", ":987654", 1);
  vtkNew<vtkOpenGLTextureAdvection> a, cpu;
  for (vtkOpenGLTextureAdvection* x : { a.GetPointer(), cpu.GetPointer() })
  {
    x->SetInputData(cyl);
    x->SetNumberOfSteps(3);
    x->SetTimeStep(CFL(cyl));
  }
  cpu->SetBackend(vtkOpenGLTextureAdvection::CPU);
  vtkNew<vtkTest::ErrorObserver> warnings;
  a->AddObserver(vtkCommand::WarningEvent, warnings);
  const std::vector<float> v = Values(a);
  if (!saved.empty())
    setenv("DISPLAY", saved.c_str(), 1);
  else
    unsetenv("DISPLAY");
  std::cout << "without a display: backend " << a->GetLastBackend() << std::endl;
  CF_CHECK(std::string(a->GetLastBackend()) == "CPU");
  CF_CHECK(warnings->GetWarning() &&
    warnings->GetWarningMessage().find("using the CPU backend") != std::string::npos);
  CF_CHECK(v == Values(cpu));
  vtkStringArray* used = vtkStringArray::SafeDownCast(
    a->GetOutput()->GetFieldData()->GetAbstractArray("AdvectionBackend"));
  CF_CHECK(used && used->GetValue(0) == "CPU");
  return EXIT_SUCCESS;
}
}

int TestGPUTextureAdvection(int, char*[])
{
  const int skipped = 125; // VTK_SKIP_RETURN_CODE: no OpenGL context, or the real data is missing
  {
    vtkNew<vtkGPUTextureAdvector> probe;
    if (!probe->Initialize())
    {
      std::cout << "no OpenGL context (" << probe->GetLastError() << "): skipped" << std::endl;
      return skipped;
    }
  }
  if (TestRoundTripAndShift() != EXIT_SUCCESS)
    return EXIT_FAILURE;

  const double weightError = HardwareWeightError();
  std::cout << "hardware filter weight error " << weightError << std::endl;
  CF_CHECK(weightError >= 0.0 && weightError <= std::ldexp(1.0, -8));
  vtkSmartPointer<vtkImageData> cyl = SyntheticCylinder();
  // (Steps of 8 CFL: the fastest texels trace in 8 sub-steps on both paths.)
  if (Compare("synthetic cylinder", cyl, 2.0 * CFL(cyl), 12, weightError) != EXIT_SUCCESS ||
    Compare("synthetic cylinder, 8 CFL", cyl, 8.0 * CFL(cyl), 4, weightError) != EXIT_SUCCESS)
    return EXIT_FAILURE;

  bool haveData = false;
  if (TestRealData(haveData, weightError) != EXIT_SUCCESS)
    return EXIT_FAILURE;

  if (TestFadingInjectionBlending(cyl) != EXIT_SUCCESS ||
    TestUInt8Stagnation(cyl) != EXIT_SUCCESS || TestIncrementalAndRelease(cyl) != EXIT_SUCCESS ||
    TestNoDisplayFallback(cyl) != EXIT_SUCCESS)
    return EXIT_FAILURE;

  if (!haveData)
  {
    std::cout << "synthetic checks passed; real data missing: reporting skipped" << std::endl;
    return skipped;
  }
  return EXIT_SUCCESS;
}
