// SPDX-License-Identifier: BSD-3-Clause
#include "LagrangianNoiseKernel.h"

#include <algorithm>
#include <cmath>

namespace curviflow
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr std::uint64_t SetSeedStride = 0x9E3779B97F4A7C15ULL; ///< decorrelates sets and cycles

/// The offset of set @p set's schedule (set 1 runs half a period behind).
int Offset(const NoiseSchedule& s, int set)
{
  return set == 0 ? 0 : s.Period / 2;
}
}

int NearestTexel(double c, int dims, bool periodic)
{
  if (dims <= 1)
  {
    return 0;
  }
  int t = static_cast<int>(std::floor(c + 0.5));
  if (periodic)
  {
    const int period = dims - 1;
    t = ((t % period) + period) % period;
  }
  return std::min(std::max(t, 0), dims - 1);
}

bool NoiseSchedule::ResetsBefore(int set, int step) const
{
  const int s = step - Offset(*this, set);
  return step > 0 && s >= 0 && s % this->Period == 0;
}

int NoiseSchedule::Cycle(int set, int steps) const
{
  // Resets happened before the steps k in [1, steps - 1] with k = offset (mod Period).
  const int last = steps - 1 - Offset(*this, set);
  if (last < 0)
  {
    return 0;
  }
  return last / this->Period + (Offset(*this, set) > 0 ? 1 : 0);
}

double NoiseSchedule::Weight0(int steps) const
{
  // Set 0 was last reset before step P floor((steps - 1) / P) (or starts at step 0).
  const int age = steps <= 0 ? 0 : steps - this->Period * ((steps - 1) / this->Period);
  const double s = std::sin(Pi * double(age) / this->Period);
  return s * s;
}

void NoiseSchedule::BlendWeights(int steps, double w[3]) const
{
  w[0] = this->Weight0(steps);
  w[1] = 1.0 - w[0];
  w[2] = 1.0 / std::sqrt(w[0] * w[0] + w[1] * w[1]);
}

float NoiseSchedule::Noise(std::int64_t texel, int set, int cycle) const
{
  const std::uint64_t seed =
    this->Seed + SetSeedStride * (std::uint64_t(set) + 2 * std::uint64_t(cycle) + 1);
  return HashUniform(static_cast<std::uint64_t>(texel), seed);
}

void ResetCoordinates(const AdvectionField& f, float* coords, std::int64_t begin, std::int64_t end)
{
  for (std::int64_t n = begin; n < end; ++n)
  {
    coords[3 * n] = float(n % f.Dims[0]);
    coords[3 * n + 1] = float((n / f.Dims[0]) % f.Dims[1]);
    coords[3 * n + 2] = float(n / (std::int64_t(f.Dims[0]) * f.Dims[1]));
  }
}

void BlendLagrangianNoise(const AdvectionField& f, const NoiseSchedule& schedule, int steps,
  const float* coords0, const float* coords1, float* out, std::int64_t begin, std::int64_t end)
{
  double w[3];
  schedule.BlendWeights(steps, w);
  const int cycle[2] = { schedule.Cycle(0, steps), schedule.Cycle(1, steps) };
  const float* coords[2] = { coords0, coords1 };
  for (std::int64_t n = begin; n < end; ++n)
  {
    double v = 0.0;
    for (int set = 0; set < 2; ++set)
    {
      const float* c = coords[set] + 3 * n;
      std::int64_t source = n; // inflow, holes: the fresh noise of the texel itself
      if (c[0] >= 0.0f)
      {
        source = f.Index(NearestTexel(c[0], f.Dims[0], f.Periodic[0]),
          NearestTexel(c[1], f.Dims[1], f.Periodic[1]),
          NearestTexel(c[2], f.Dims[2], f.Periodic[2]));
      }
      v += w[set] * (schedule.Noise(source, set, cycle[set]) - 0.5);
    }
    out[n] = static_cast<float>(std::min(std::max(0.5 + w[2] * v, 0.0), 1.0));
  }
}

} // namespace curviflow
