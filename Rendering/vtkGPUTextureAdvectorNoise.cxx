// SPDX-License-Identifier: BSD-3-Clause
// vtkGPUTextureAdvector: Lagrangian noise on the GPU (the shader's passes 4 and 5), the twin of
// curviflow::AdvectCoordinateStep and curviflow::BlendLagrangianNoise.
#include "vtkGPUTextureAdvector.h"

#include "vtkGPUTextureAdvectorPassScope.h"

#include "LagrangianNoiseKernel.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <cmath>
#include <vector>

namespace
{
/// The schedule StartLagrangianNoise was given.
curviflow::NoiseSchedule ScheduleOf(int period, unsigned long long seed)
{
  curviflow::NoiseSchedule schedule;
  schedule.Period = period;
  schedule.Seed = seed;
  return schedule;
}
}

bool vtkGPUTextureAdvector::ResetNoiseSet(int set, int cycle)
{
  const std::int64_t n = std::int64_t(this->Dims[0]) * this->Dims[1] * this->Dims[2];
  curviflow::AdvectionField f;
  std::copy(this->Dims, this->Dims + 3, f.Dims);
  std::vector<float> coords(3 * n), rgba(4 * n), noise(n);
  const curviflow::NoiseSchedule schedule = ScheduleOf(this->NoisePeriod, this->NoiseSeed);
  curviflow::ResetCoordinates(f, coords.data(), 0, n);
  for (std::int64_t t = 0; t < n; ++t)
  {
    std::copy_n(&coords[3 * t], 3, &rgba[4 * t]);
    rgba[4 * t + 3] = 1.0f;
    noise[t] = schedule.Noise(t, set, cycle);
  }
  this->Coords[set][0] = this->NewTexture(4, GL_RGBA32F, rgba.data(), VTK_FLOAT);
  this->Coords[set][1] = this->NewTexture(4, GL_RGBA32F, nullptr, VTK_FLOAT);
  this->SetNoise[set] = this->NewTexture(1, GL_R32F, noise.data(), VTK_FLOAT);
  this->CoordsCurrent[set] = 0;
  return (this->Coords[set][0] && this->Coords[set][1] && this->SetNoise[set])
    ? true
    : this->Fail("cannot create the Lagrangian noise textures");
}

bool vtkGPUTextureAdvector::StartLagrangianNoise(const curviflow::NoiseSchedule& schedule)
{
  if (!this->Velocity || this->Later || !this->Context())
  {
    return this->Fail("SetField first (the Lagrangian noise runs in a steady field)");
  }
  this->NoisePeriod = schedule.Period;
  this->NoiseSeed = schedule.Seed;
  this->Lagrangian = false;
  return this->ResetNoiseSet(0, 0) && this->ResetNoiseSet(1, 0);
}

bool vtkGPUTextureAdvector::DrawNoisePass(
  vtkShaderProgram* prog, const curviflow::AdvectionStepOptions& o, int set, bool blend, int steps)
{
  this->Context()->GetShaderCache()->ReadyShaderProgram(prog);
  this->SetTraceUniforms(prog, o);
  prog->SetUniformi("pass", blend ? 5 : 4);
  this->Velocity->Activate();
  prog->SetUniformi("velocityTex", this->Velocity->GetTextureUnit());
  std::vector<vtkTextureObject*> active;
  auto bind = [&](const char* name, vtkTextureObject* t)
  {
    t->Activate();
    prog->SetUniformi(name, t->GetTextureUnit());
    active.push_back(t);
  };
  vtkTextureObject* dst = nullptr;
  if (blend)
  {
    double w[3];
    ScheduleOf(this->NoisePeriod, this->NoiseSeed).BlendWeights(steps, w);
    const float weights[3] = { float(w[0]), float(w[1]), float(w[2]) };
    prog->SetUniform3f("noiseWeights", weights);
    bind("coordsTex", this->Coords[0][this->CoordsCurrent[0]]);
    bind("coords1Tex", this->Coords[1][this->CoordsCurrent[1]]);
    bind("noise0Tex", this->SetNoise[0]);
    bind("noise1Tex", this->SetNoise[1]);
    dst = this->Display;
  }
  else
  {
    bind("coordsTex", this->Coords[set][this->CoordsCurrent[set]]);
    dst = this->Coords[set][1 - this->CoordsCurrent[set]];
  }
  const bool ok = this->DrawSlices(prog, dst);
  for (vtkTextureObject* t : active)
  {
    t->Deactivate();
  }
  this->Velocity->Deactivate();
  if (!blend)
  {
    this->CoordsCurrent[set] = 1 - this->CoordsCurrent[set];
  }
  return ok;
}

bool vtkGPUTextureAdvector::AdvanceLagrangianNoise(
  int steps, int firstStep, const curviflow::AdvectionStepOptions& o)
{
  vtkOpenGLRenderWindow* ctx = this->Context();
  if (!ctx || !this->Coords[0][0] || !this->Coords[1][0])
  {
    return ctx ? this->Fail("StartLagrangianNoise first") : false;
  }
  vtkShaderProgram* prog = this->ReadyProgram();
  if (!prog)
  {
    return false;
  }
  if (!this->Display)
  {
    this->Display = this->NewTexture(1, GL_R32F, nullptr, VTK_FLOAT, 0.0f);
  }
  const vtkGPUTextureAdvectorPassScope scope(ctx, this->Framebuffer, this->Dims[0], this->Dims[1]);
  const curviflow::NoiseSchedule schedule = ScheduleOf(this->NoisePeriod, this->NoiseSeed);
  bool ok = this->Display != nullptr;
  for (int step = firstStep; step < firstStep + steps && ok; ++step)
  {
    for (int set = 0; set < 2 && ok; ++set)
    {
      if (schedule.ResetsBefore(set, step))
      {
        ok = this->ResetNoiseSet(set, schedule.Cycle(set, step + 1));
        this->Framebuffer->Bind(GL_FRAMEBUFFER);
      }
      ok = ok && this->DrawNoisePass(prog, o, set, false, 0);
    }
  }
  ok = ok && this->DrawNoisePass(prog, o, 0, true, firstStep + steps);
  this->Lagrangian = ok;
  return ok;
}

bool vtkGPUTextureAdvector::DownloadNoise(float* values)
{
  if (!this->Lagrangian || !this->Display || !this->Context())
  {
    return this->Fail("no Lagrangian noise to download");
  }
  this->Display->Activate();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_3D, 0, GL_RED, GL_FLOAT, values);
  this->Display->Deactivate();
  return glGetError() == GL_NO_ERROR ? true : this->Fail("reading the noise back failed");
}
