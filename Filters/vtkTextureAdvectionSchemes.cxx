// SPDX-License-Identifier: BSD-3-Clause
// vtkTextureAdvection: the time step and the transport schemes of PROPERTY mode
// (semi-Lagrangian, MacCormack, level-set dye). The pipeline side is vtkTextureAdvection.cxx.
#include "vtkTextureAdvection.h"

#include "CurviFlowAdvectionState.h"
#include "CurviFlowFieldContract.h"
#include "LagrangianNoiseKernel.h"
#include "LevelSetDyeKernel.h"
#include "TextureAdvectionKernel.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace
{
constexpr double BytesPerMiB = 1048576.0;
}

void vtkTextureAdvection::MacCormackStep(const curviflow::AdvectionField& field,
  const std::vector<float>& values, std::vector<float>& next,
  const curviflow::AdvectionStepOptions& o)
{
  using namespace curviflow;
  const vtkIdType n = static_cast<vtkIdType>(values.size());
  this->Predictor.resize(n);
  this->Reverse.resize(n);
  curviflow::MacCormackStep(field, values.data(), this->Predictor.data(), this->Reverse.data(),
    next.data(), o, [n](auto&& kernel) { vtkSMPTools::For(0, n, kernel); });
}

void vtkTextureAdvection::AttachDepartures(const curviflow::AdvectionField& field,
  curviflow::AdvectionStepOptions& o, std::size_t block, std::int64_t runTexels)
{
  using namespace curviflow;
  const bool reverse = o.Scheme == AdvectionScheme::MacCormack;
  const double bytes = WorkingBytesPerTexel + DeparturePoints::BytesPerTexel * (reverse ? 2 : 1);
  this->LastDeparturesCached = this->CacheDepartures && !field.IsUnsteady() &&
    double(runTexels) * bytes / BytesPerMiB <= this->MaximumMemory;
  if (!this->LastDeparturesCached)
  {
    return;
  }
  DeparturePoints& d = this->State->Departures(block);
  const std::int64_t n = field.NumberOfTexels();
  if (!d.Serves(o, n, reverse))
  {
    d.Prepare(o, n, reverse);
    for (int r = 0; r < (reverse ? 2 : 1); ++r)
    {
      glm::dvec3* out = r ? d.Reverse.data() : d.Forward.data();
      vtkSMPTools::For(0, static_cast<vtkIdType>(n),
        [&](vtkIdType b, vtkIdType e) { TraceDepartures(field, o, r == 1, out, b, e); });
    }
  }
  d.Attach(o);
}

curviflow::SubStepRule vtkTextureAdvection::SubStepRuleInUse() const
{
  curviflow::SubStepRule rule;
  rule.MaximumSubSteps = this->MaximumSubSteps;
  rule.MaximumTexels = this->SubStepTexels;
  return rule;
}

curviflow::SubStepStatistics vtkTextureAdvection::MeasureBlockSubSteps(
  const curviflow::AdvectionField& field) const
{
  using namespace curviflow;
  vtkSMPThreadLocal<SubStepStatistics> local;
  const auto method = static_cast<curviflow::Integrator>(this->Integrator);
  const SubStepRule rule = this->SubStepRuleInUse();
  vtkSMPTools::For(0, static_cast<vtkIdType>(field.NumberOfTexels()),
    [&](vtkIdType b, vtkIdType e)
    {
      SubStepStatistics& s = local.Local();
      s = Combine(s, curviflow::MeasureSubSteps(field, this->LastTimeStep, method, rule, b, e));
    });
  SubStepStatistics all;
  for (const SubStepStatistics& s : local)
  {
    all = Combine(all, s);
  }
  return all;
}

void vtkTextureAdvection::MeasureSubSteps(
  const std::vector<const curviflow::AdvectionField*>& fields, vtkFieldData* fd)
{
  std::int64_t texels = 0, capped = 0;
  double total = 0.0;
  int most = 0;
  // (A continued run has the last run's field and step, so its statistics.)
  for (std::size_t b = 0; !this->LastContinued && b < fields.size(); ++b)
  {
    const curviflow::SubStepStatistics s = this->MeasureBlockSubSteps(*fields[b]);
    texels += s.Texels;
    capped += s.Capped;
    total += s.Mean * double(s.Texels);
    most = std::max(most, s.Maximum);
  }
  if (!this->LastContinued)
  {
    this->LastSubStepMean = texels > 0 ? total / double(texels) : 0.0;
    this->LastSubStepMaximum = most;
    this->LastCappedFraction = texels > 0 ? double(capped) / double(texels) : 0.0;
  }
  vtkNew<vtkDoubleArray> a;
  a->SetName("SubSteps");
  a->InsertNextValue(this->LastSubStepMean);
  a->InsertNextValue(this->LastSubStepMaximum);
  a->InsertNextValue(this->LastCappedFraction);
  fd->AddArray(a);
}

curviflow::AdvectionStepOptions vtkTextureAdvection::StepOptions() const
{
  curviflow::AdvectionStepOptions o;
  const bool levelSet = this->Scheme == LEVEL_SET;
  // The level set is transported by MacCormack too: semi-Lagrangian diffusion of a curved
  // distance would move its zeros (mean-curvature shrinking).
  o.Scheme = this->Scheme == SEMI_LAGRANGIAN ? curviflow::AdvectionScheme::SemiLagrangian
                                             : curviflow::AdvectionScheme::MacCormack;
  o.TimeStep = this->LastTimeStep;
  o.Method = static_cast<curviflow::Integrator>(this->Integrator);
  o.SubSteps = this->SubStepRuleInUse();
  o.InflowValue = static_cast<float>(this->InflowValue);
  o.Attenuation = levelSet ? 0.0f : static_cast<float>(this->LastAttenuation);
  o.BlendWeight = levelSet ? 0.0f : static_cast<float>(this->NoiseBlend);
  o.InjectionPeriod = this->InjectionPeriod;
  o.InjectionSteps = this->InjectionSteps;
  if (levelSet)
  {
    o.LevelSetBand = static_cast<float>(this->LevelSetBand);
    o.InterfaceWidth = static_cast<float>(this->InterfaceWidth);
    o.ReinitializationInterval = this->ReinitializationInterval;
    o.InflowValue = curviflow::LevelSetDye(o).ToLevelSet(o.InflowValue);
  }
  return o;
}

bool vtkTextureAdvection::AdvectProperty(const curviflow::AdvectionField& field,
  const std::vector<float>& initial, std::vector<float>& result, std::size_t block,
  std::vector<float>* working)
{
  using namespace curviflow;
  const bool levelSet = this->Scheme == LEVEL_SET;
  if (levelSet && !this->CheckLevelSet())
  {
    return false;
  }
  // (A continued run starts from its kept values: only the injection is prepared anew.)
  const std::vector<float>* kept = this->ContinuedValues(block);
  result = kept ? std::vector<float>() : initial;
  std::vector<float> injection = this->ContinuousInjection ? initial : std::vector<float>();
  const vtkIdType n = static_cast<vtkIdType>(initial.size());
  for (vtkIdType t = 0; field.Valid && !result.empty() && t < n; ++t)
  {
    result[t] = field.Valid[t] ? result[t] : static_cast<float>(this->InflowValue);
  }
  const AdvectionStepOptions o = this->StepOptions();
  const LevelSetDye dye(o);
  if (levelSet)
  {
    // The dye as a distance to its boundary: converted, then renormalised until the slope
    // reaches the band's edge.
    for (std::vector<float>* v : { &result, &injection })
    {
      std::transform(v->begin(), v->end(), v->begin(), [&](float x) { return dye.ToLevelSet(x); });
    }
    std::vector<float> scratch(n);
    const int passes = static_cast<int>(std::ceil(dye.Band));
    for (std::vector<float>* v : { &result, &injection })
    {
      for (int p = 0; p < passes && !v->empty(); ++p)
      {
        RenormaliseLevelSet(field, dye, v->data(), scratch.data(), 0, n);
        v->swap(scratch);
      }
    }
  }
  this->Quantise(result);
  if (kept)
  {
    result = *kept;
  }
  if (!this->AdvectValues(field, result, injection, block))
  {
    return false;
  }
  if (working && this->ContinuesOnCPU())
  {
    *working = result;
  }
  if (levelSet)
  {
    std::transform(
      result.begin(), result.end(), result.begin(), [&](float phi) { return dye.ToDye(phi); });
  }
  return true;
}

bool vtkTextureAdvection::CheckLevelSet()
{
  if (this->TexturePrecision == UINT8)
  {
    vtkErrorMacro("The LEVEL_SET scheme needs FLOAT16 or FLOAT32 storage: an 8-bit texture "
                  "cannot hold a signed distance.");
    return false;
  }
  if (this->Attenuation > 0.0 || this->NoiseBlend > 0.0)
  {
    vtkWarningMacro("Attenuation and NoiseBlend do not apply to the LEVEL_SET scheme (a dye "
                    "boundary neither fades nor mixes); they are ignored.");
  }
  return true;
}

bool vtkTextureAdvection::CheckProperties(vtkIdType texels)
{
  const double* c = this->DyeCenter;
  const double* b = this->DyeBox;
  if (const char* bad = curviflow::FirstNonFinite(
        { { "TexelsPerStep", this->TexelsPerStep }, { "SubStepTexels", this->SubStepTexels },
          { "LevelSetBand", this->LevelSetBand }, { "InterfaceWidth", this->InterfaceWidth },
          { "SpotRadius", this->SpotRadius }, { "SpotDensity", this->SpotDensity },
          { "DyeCenter", c[0] }, { "DyeCenter", c[1] }, { "DyeCenter", c[2] },
          { "DyeRadius", this->DyeRadius }, { "DyeBox", b[0] }, { "DyeBox", b[1] },
          { "DyeBox", b[2] }, { "DyeBox", b[3] }, { "DyeBox", b[4] }, { "DyeBox", b[5] },
          { "Attenuation", this->Attenuation }, { "NoiseBlend", this->NoiseBlend },
          { "InflowValue", this->InflowValue }, { "MaximumMemory", this->MaximumMemory } }))
  {
    vtkErrorMacro("The property " << bad << " is not a finite number.");
    return false;
  }
  // The CPU path's arrays per texel: the velocity (12 bytes), two value buffers and the
  // initial texture (12), a scheme's temporaries (8), injection and noise (8), the output (4),
  // and the texture kept for a continued run (4).
  const double mib = static_cast<double>(texels) * WorkingBytesPerTexel / BytesPerMiB;
  if (mib > this->MaximumMemory)
  {
    vtkErrorMacro("Advecting " << texels << " texels needs about " << mib
                               << " MiB, more than MaximumMemory (" << this->MaximumMemory
                               << " MiB).");
    return false;
  }
  return true;
}

bool vtkTextureAdvection::ChooseTimeStep(
  vtkImageData* input, const curviflow::ImageAdvectionField& field)
{
  using namespace curviflow;
  if (!std::isfinite(this->TimeStep) || this->TimeStep < 0.0)
  {
    vtkErrorMacro(
      "TimeStep " << this->TimeStep
                  << " is not a time step: give one >= 0 (0 chooses it from the field).");
    return false;
  }
  const AdvectionField& f = field.Field;
  this->LastTimeStep = this->TimeStep;
  if (field.MaximumTexelSpeed == 0.0)
  {
    vtkWarningMacro("The velocity field is zero everywhere: nothing can move.");
    this->LastTimeStep = this->TimeStep > 0.0 ? this->TimeStep : 1.0;
    return true;
  }
  if (this->TimeStep == 0.0)
  {
    const double body = this->BodyStep();
    this->LastTimeStep = body > 0.0 ? body : this->TexelsPerStep / RobustTexelSpeed(input, field);
  }
  // Over the whole run: the median texel's travel, and the texels a straight trace with their
  // own velocity would carry out of the domain (periodic axes keep them; injection and noise
  // blending renew the texture, so there leaving is what streaks do).
  const double time = this->LastTimeStep * this->NumberOfSteps;
  const double travel = TexelSpeedQuantile(f, nullptr, 0.5) * time; // of the median texel
  std::int64_t valid = 0, leaving = 0;
  for (std::int64_t n = 0; n < f.NumberOfTexels(); ++n)
  {
    if (f.Valid && !f.Valid[n])
    {
      continue;
    }
    ++valid;
    const std::int64_t idx[3] = { n % f.Dims[0], (n / f.Dims[0]) % f.Dims[1],
      n / (std::int64_t(f.Dims[0]) * f.Dims[1]) };
    bool out = false;
    for (int a = 0; a < 3 && !out; ++a)
    {
      const double q = double(idx[a]) - time * f.Velocity[3 * n + a] * f.Dims[a];
      out = f.Dims[a] > 1 && !f.Periodic[a] && (q < -0.5 || q > f.Dims[a] - 0.5);
    }
    leaving += out ? 1 : 0;
  }
  constexpr double MostOfTheTexture = 0.5;
  if (this->NumberOfSteps > 0 && travel < 0.5)
  {
    vtkWarningMacro("The median texel moves "
      << travel << " texels in " << this->NumberOfSteps << " steps of " << this->LastTimeStep
      << ": the texture will hardly move. Use a larger TimeStep, more steps, or TimeStep 0.");
  }
  else if (!this->PassesThroughInterfaces && this->NumberOfSteps > 0 &&
    leaving > MostOfTheTexture * valid && !this->ContinuousInjection && !(this->NoiseBlend > 0.0) &&
    !(this->Mode == COORDINATES && this->NoiseResetInterval > 0))
  {
    vtkWarningMacro(<< 100.0 * leaving / valid << " % of the texture leaves the domain in "
                    << this->NumberOfSteps << " steps of " << this->LastTimeStep
                    << ". Use a smaller TimeStep, fewer steps, or TimeStep 0.");
  }
  return true;
}

curviflow::NoiseSchedule vtkTextureAdvection::LagrangianNoiseSchedule() const
{
  curviflow::NoiseSchedule schedule;
  schedule.Period = std::max(this->NoiseResetInterval, 2);
  schedule.Seed = static_cast<std::uint64_t>(this->Seed);
  return schedule;
}

bool vtkTextureAdvection::AdvectLagrangianNoise(
  const curviflow::AdvectionField& field, std::vector<float>& result)
{
  using namespace curviflow;
  const NoiseSchedule schedule = this->LagrangianNoiseSchedule();
  const curviflow::Integrator method = static_cast<curviflow::Integrator>(this->Integrator);
  const vtkIdType n = static_cast<vtkIdType>(field.NumberOfTexels());
  std::vector<float> sets[2] = { std::vector<float>(3 * n), std::vector<float>(3 * n) };
  std::vector<float> scratch(3 * n);
  for (auto& c : sets)
  {
    ResetCoordinates(field, c.data(), 0, n);
  }
  for (int step = 0; step < this->NumberOfSteps; ++step)
  {
    for (int s = 0; s < 2; ++s)
    {
      std::vector<float>& c = sets[s];
      if (schedule.ResetsBefore(s, step))
      {
        ResetCoordinates(field, c.data(), 0, n);
      }
      vtkSMPTools::For(0, n,
        [&](vtkIdType begin, vtkIdType end)
        {
          AdvectCoordinateStep(field, c.data(), scratch.data(), this->LastTimeStep, method, begin,
            end, this->SubStepRuleInUse());
        });
      c.swap(scratch);
    }
    this->UpdateProgress(double(step + 1) / std::max(this->NumberOfSteps, 1));
  }
  result.resize(n);
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      BlendLagrangianNoise(field, schedule, this->NumberOfSteps, sets[0].data(), sets[1].data(),
        result.data(), begin, end);
    });
  return true;
}
