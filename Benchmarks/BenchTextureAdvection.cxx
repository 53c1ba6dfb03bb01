// SPDX-License-Identifier: BSD-3-Clause
// Benchmark: texture advection throughput in voxel-steps per second, CPU reference (vtkSMPTools)
// and GPU (vtkGPUTextureAdvector, exact fp32 and hardware-filtered lookups), each against a
// plain copy of the same texture in the same run (the memory-bandwidth floor of its device);
// the CPU steps on departure points traced once against the traced steps.
// Needs an OpenGL context for the GPU rows (run under xvfb-run on X-only VTK builds).
//
//   build/bin/BenchTextureAdvection [DATA_DIR]
#include "CurviFlowData.h"
#include "CurviFlowFieldContract.h"
#include "CurviFlowThreads.h"
#include "LevelSetDyeKernel.h"
#include "TextureAdvectionKernel.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkGPUTextureAdvector.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace
{
double Seconds(const std::function<void()>& work)
{
  const auto t0 = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The advection field of a C-Space image and its one-texel (CFL) time step.
struct Field
{
  curviflow::ImageAdvectionField Image;
  double CFL = 1.0;
};

/// The field of @p img (CurviFlowFieldContract.h); false with @p error when it has none.
bool FromImage(vtkImageData* img, Field& f, std::string& error)
{
  if (!curviflow::AdvectionFieldFromImage(img, f.Image, error))
    return false;
  f.CFL = 1.0 / f.Image.MaximumTexelSpeed;
  return true;
}

/// The sharp schemes on the CPU (RK4): MacCormack (two predictors and a limited corrector per
/// step) and the level set (MacCormack transport, renormalised every 4th step), against the
/// semi-Lagrangian RK4 step's time @p tProperty.
void BenchSchemes(const curviflow::AdvectionField& field, double dt, int steps,
  std::vector<float> a, double tProperty)
{
  const std::int64_t n = field.NumberOfTexels();
  std::vector<float> b(n), hat(n), tilde(n);
  curviflow::AdvectionStepOptions o;
  o.TimeStep = dt;
  o.Scheme = curviflow::AdvectionScheme::MacCormack;
  const curviflow::LevelSetDye dye;
  for (bool levelSet : { false, true })
  {
    const double t = Seconds(
      [&]
      {
        for (int s = 0; s < steps; ++s)
        {
          auto pass = [&](auto&& kernel) { vtkSMPTools::For(0, n, kernel); };
          curviflow::MacCormackStep(field, a.data(), hat.data(), tilde.data(), b.data(), o, pass);
          a.swap(b);
          if (levelSet && (s + 1) % dye.ReinitializationInterval == 0)
          {
            pass([&](vtkIdType i0, vtkIdType i1)
              { curviflow::RenormaliseLevelSet(field, dye, a.data(), b.data(), i0, i1, true); });
            a.swap(b);
          }
        }
      });
    std::printf("  %-34s %10.3g voxel-steps/s  (%.3gx a semi-Lagrangian RK4 step)\n",
      levelSet ? "CPU level set, RK4" : "CPU MacCormack, RK4", double(n) * steps / t,
      t / tProperty);
  }
}

/// Semi-Lagrangian and MacCormack steps (RK4) on departure points traced once for the run
/// (DeparturePoints: a steady field's steps repeat their traces), tracing included, against the
/// same scheme's traced steps in the same run.
void BenchDepartures(
  const curviflow::AdvectionField& field, double dt, int steps, std::vector<float> a)
{
  using namespace curviflow;
  const std::int64_t n = field.NumberOfTexels();
  std::vector<float> b(n), hat(n), tilde(n);
  auto pass = [&](auto&& kernel) { vtkSMPTools::For(0, n, kernel); };
  for (AdvectionScheme scheme : { AdvectionScheme::SemiLagrangian, AdvectionScheme::MacCormack })
  {
    const bool mc = scheme == AdvectionScheme::MacCormack;
    double t[2];
    for (int cached = 0; cached < 2; ++cached)
    {
      AdvectionStepOptions o;
      o.TimeStep = dt;
      o.Scheme = scheme;
      DeparturePoints d;
      t[cached] = Seconds(
        [&]
        {
          if (cached)
          {
            d.Prepare(o, n, mc);
            for (int r = 0; r < (mc ? 2 : 1); ++r)
              pass([&](vtkIdType i0, vtkIdType i1)
                { TraceDepartures(field, o, r == 1, (r ? d.Reverse : d.Forward).data(), i0, i1); });
            d.Attach(o);
          }
          for (int s = 0; s < steps; ++s)
          {
            if (mc)
              MacCormackStep(field, a.data(), hat.data(), tilde.data(), b.data(), o, pass);
            else
              pass([&](vtkIdType i0, vtkIdType i1)
                { AdvectScalarStep(field, a.data(), b.data(), o, i0, i1); });
            a.swap(b);
          }
        });
    }
    std::printf("  %-34s %10.3g voxel-steps/s  (%.3gx the traced steps' speed)\n",
      mc ? "CPU MacCormack, departure points" : "CPU RK4, departure points",
      double(n) * steps / t[1], t[0] / t[1]);
  }
}

/// The schemes on the GPU (exact fp32 lookups, RK4), against its semi-Lagrangian step.
void BenchGPUSchemes(vtkGPUTextureAdvector* gpu, const curviflow::AdvectionField& field, double dt,
  int steps, const std::vector<float>& a)
{
  double tProperty = 0.0;
  const char* labels[3] = { "GPU semi-Lagrangian, RK4", "GPU MacCormack, RK4",
    "GPU level set, RK4" };
  for (int k = 0; k < 3; ++k)
  {
    gpu->SetHardwareInterpolation(false);
    curviflow::AdvectionStepOptions o;
    o.TimeStep = dt;
    o.Scheme =
      k ? curviflow::AdvectionScheme::MacCormack : curviflow::AdvectionScheme::SemiLagrangian;
    if (k == 2)
    {
      const curviflow::LevelSetDye dye;
      o.LevelSetBand = dye.Band;
      o.InterfaceWidth = dye.InterfaceWidth;
      o.ReinitializationInterval = dye.ReinitializationInterval;
    }
    gpu->SetField(field);
    gpu->SetValues(a.data());
    gpu->Advance(1, o); // warm-up: shader compilation, predictor textures
    glFinish();
    const double t = Seconds(
      [&]
      {
        gpu->Advance(steps, o);
        glFinish();
      });
    tProperty = k ? tProperty : t;
    std::printf("  %-34s %10.3g voxel-steps/s  (%.3gx the GPU semi-Lagrangian step)\n", labels[k],
      double(field.NumberOfTexels()) * steps / t, t / tProperty);
  }
}

/// Times the CPU and GPU advection of the field @p f against plain copies (see the top).
void Bench(const char* name, const Field& f)
{
  const curviflow::AdvectionField& field = f.Image.Field;
  const std::int64_t n = field.NumberOfTexels();
  const int steps = 20;
  std::vector<float> a(n), b(n);
  for (std::int64_t t = 0; t < n; ++t)
    a[t] = curviflow::HashUniform(t, 1);
  const double vs = double(n) * steps; // voxel-steps
  std::printf("%s: %d x %d x %d texels, %d steps of 1 CFL\n", name, field.Dims[0], field.Dims[1],
    field.Dims[2], steps);

  // CPU floor: copying the texture once per step.
  const double tCopy = Seconds(
    [&]
    {
      for (int s = 0; s < steps; ++s)
      {
        vtkSMPTools::For(0, n,
          [&](vtkIdType i0, vtkIdType i1)
          { std::copy(a.begin() + i0, a.begin() + i1, b.begin() + i0); });
        a.swap(b);
      }
    });
  std::printf(
    "  %-34s %10.3g voxel-steps/s  (1.00x copy)\n", "CPU copy (bandwidth floor)", vs / tCopy);
  double tProperty = 0.0; // the semi-Lagrangian RK4 step: the schemes' reference
  for (curviflow::Integrator m : { curviflow::Integrator::Euler, curviflow::Integrator::RK4 })
  {
    curviflow::AdvectionStepOptions o;
    o.TimeStep = f.CFL;
    o.Method = m;
    const double t = Seconds(
      [&]
      {
        for (int s = 0; s < steps; ++s)
        {
          vtkSMPTools::For(0, n,
            [&](vtkIdType i0, vtkIdType i1)
            { curviflow::AdvectScalarStep(field, a.data(), b.data(), o, i0, i1); });
          a.swap(b);
        }
      });
    std::printf("  %-34s %10.3g voxel-steps/s  (%.3gx copy time)\n",
      m == curviflow::Integrator::Euler ? "CPU exact, Euler" : "CPU exact, RK4", vs / t, t / tCopy);
    tProperty = t;
  }
  BenchSchemes(field, f.CFL, steps, a, tProperty);
  BenchDepartures(field, f.CFL, steps, a);

  vtkNew<vtkGPUTextureAdvector> gpu;
  if (!gpu->Initialize())
  {
    std::printf("  GPU rows skipped: %s\n", gpu->GetLastError());
    return;
  }
  auto* ctx = vtkOpenGLRenderWindow::SafeDownCast(gpu->GetRenderWindow());
  // GPU floor: copying the texture once per step on the device.
  double tGpuCopy = 0.0;
  if (glCopyImageSubData)
  {
    vtkNew<vtkTextureObject> t0, t1;
    for (vtkTextureObject* t : { t0.GetPointer(), t1.GetPointer() })
    {
      t->SetContext(ctx);
      t->Create3DFromRaw(field.Dims[0], field.Dims[1], field.Dims[2], 1, VTK_FLOAT, a.data());
    }
    glFinish();
    tGpuCopy = Seconds(
      [&]
      {
        for (int s = 0; s < steps; ++s)
        {
          vtkTextureObject* src = (s % 2) ? t1 : t0;
          vtkTextureObject* dst = (s % 2) ? t0 : t1;
          glCopyImageSubData(src->GetHandle(), GL_TEXTURE_3D, 0, 0, 0, 0, dst->GetHandle(),
            GL_TEXTURE_3D, 0, 0, 0, 0, field.Dims[0], field.Dims[1], field.Dims[2]);
        }
        glFinish();
      });
    std::printf(
      "  %-34s %10.3g voxel-steps/s  (1.00x copy)\n", "GPU copy (bandwidth floor)", vs / tGpuCopy);
    t0->ReleaseGraphicsResources(ctx);
    t1->ReleaseGraphicsResources(ctx);
  }
  for (bool hw : { false, true })
  {
    for (curviflow::Integrator m : { curviflow::Integrator::Euler, curviflow::Integrator::RK4 })
    {
      gpu->SetHardwareInterpolation(hw);
      curviflow::AdvectionStepOptions o;
      o.TimeStep = f.CFL;
      o.Method = m;
      gpu->SetField(field);
      gpu->SetValues(a.data());
      gpu->Advance(1, o); // warm-up: shader compilation
      glFinish();
      const double t = Seconds(
        [&]
        {
          gpu->Advance(steps, o);
          glFinish();
        });
      char label[64];
      std::snprintf(label, sizeof(label), "GPU %s, %s", hw ? "hardware filter" : "exact fp32",
        m == curviflow::Integrator::Euler ? "Euler" : "RK4");
      if (tGpuCopy > 0.0)
        std::printf(
          "  %-34s %10.3g voxel-steps/s  (%.3gx copy time)\n", label, vs / t, t / tGpuCopy);
      else
        std::printf("  %-34s %10.3g voxel-steps/s\n", label, vs / t);
    }
  }
  BenchGPUSchemes(gpu, field, f.CFL, steps, a);
  gpu->ReleaseGraphicsResources(ctx);
}

void Bench(const char* name, vtkImageData* img)
{
  Field f;
  std::string error;
  if (!FromImage(img, f, error))
  {
    std::printf("%s: skipped: %s\n", name, error.c_str());
    return;
  }
  Bench(name, f);
}

vtkSmartPointer<vtkImageData> Real(const std::string& xyz, const std::string& q)
{
  vtkSmartPointer<vtkStructuredGrid> grid = cfdata::ReadPlot3D(xyz, q);
  if (!grid)
    return nullptr;
  vtkNew<vtkCToCSpaceResample> cs;
  cs->SetInputData(grid);
  cs->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  cs->PowerOfTwoOn();
  cs->Update();
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->ShallowCopy(cs->GetOutputDataObject(0));
  return img;
}
}

int main(int argc, char* argv[])
{
  curviflow::UseThreadedSMPBackend(); // (the library's default, reported below)
  const std::string data = argc > 1 ? argv[1] : CURVIFLOW_DATA_DIR;
  std::printf("CurviFlow benchmark: texture advection, %d CPU threads (%s)\n",
    vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend());
  if (auto bf = Real(data + "/bluntfin/bluntfinxyz.bin", data + "/bluntfin/bluntfinq.bin"))
    Bench("blunt fin (C-Space, power of two)", bf);
  if (auto lox = Real(data + "/lox_post/postxyz.bin", data + "/lox_post/postq.bin"))
    Bench("LOX post (C-Space, power of two)", lox);
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToPotentialCylinder();
  src->SetDimensions(33, 65, 17);
  vtkNew<vtkCToCSpaceResample> cs;
  cs->SetInputConnection(src->GetOutputPort());
  cs->SetSamplingFactor(2.0);
  cs->Update();
  Bench("synthetic O-grid (C-Space)", vtkImageData::SafeDownCast(cs->GetOutputDataObject(0)));
  return 0;
}
