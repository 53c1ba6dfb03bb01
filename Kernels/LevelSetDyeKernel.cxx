// SPDX-License-Identifier: BSD-3-Clause
#include "LevelSetDyeKernel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace curviflow
{

float LevelSetDye::ToLevelSet(float dye) const
{
  const float c = std::min(std::max(dye, 0.0f), 1.0f);
  return (2.0f * c - 1.0f) * this->Band;
}

float LevelSetDye::ToDye(float phi) const
{
  const float v = 0.5f + 0.5f * phi / this->InterfaceWidth;
  return std::min(std::max(v, 0.0f), 1.0f);
}

namespace
{
/// The neighbour index of texel @p t along an axis of @p dims texels: wrapped (periodic, the
/// seam texel duplicates texel 0); -1 beyond a face or along a flat axis.
int Neighbour(int t, int step, int dims, bool periodic)
{
  if (dims <= 1)
  {
    return -1;
  }
  const int n = t + step;
  if (periodic)
  {
    const int period = dims - 1;
    return ((n % period) + period) % period;
  }
  return (n < 0 || n >= dims) ? -1 : n;
}

/// The renormalised value of a texel of value @p phi whose neighbours along axis a are
/// nb[a][0] (lower) and nb[a][1] (upper), has[a][.] telling which exist. A texel next to the
/// interface (a neighbour of the other sign) gets its distance to the plane through the
/// interface's crossings on its edges (linear interpolation: a linear phi keeps its zeros);
/// any other texel the upwind solution of |grad phi| = 1 from its neighbours' magnitudes
/// (Godunov's local solver of the eikonal equation, as in fast sweeping). Clamped to the band.
float Renormalised(
  float phi, const float nb[3][2], const bool has[3][2], float band, bool keepInterface)
{
  const bool negative = phi < 0.0f;
  const float sign = negative ? -1.0f : 1.0f;
  float inverse2 = 0.0f; // sum over crossing axes of 1 / theta^2
  bool interface = false;
  float a[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    float theta = std::numeric_limits<float>::max();
    a[axis] = std::numeric_limits<float>::max();
    for (int side = 0; side < 2; ++side)
    {
      if (!has[axis][side])
      {
        continue;
      }
      const float v = nb[axis][side];
      if ((v < 0.0f) != negative)
      {
        theta = std::min(theta, std::abs(phi) / std::abs(phi - v)); // in [0, 1]
      }
      else
      {
        a[axis] = std::min(a[axis], std::abs(v));
      }
    }
    if (theta <= 1.0f)
    {
      if (theta == 0.0f)
      {
        return 0.0f;
      }
      interface = true;
      inverse2 += 1.0f / (theta * theta);
    }
  }
  if (interface)
  {
    return keepInterface ? phi : sign * std::min(1.0f / std::sqrt(inverse2), band);
  }
  std::sort(a, a + 3);
  float x = a[0] + 1.0f;
  if (x > a[1])
  {
    x = 0.5f * (a[0] + a[1] + std::sqrt(2.0f - (a[0] - a[1]) * (a[0] - a[1])));
    if (x > a[2])
    {
      const float s = a[0] + a[1] + a[2];
      const float q = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
      x = (s + std::sqrt(std::max(s * s - 3.0f * (q - 1.0f), 0.0f))) / 3.0f;
    }
  }
  return sign * std::min(x, band);
}
}

void RenormaliseLevelSet(const AdvectionField& f, const LevelSetDye& dye, const float* in,
  float* out, std::int64_t begin, std::int64_t end, bool keepInterface)
{
  const int t0 = f.Dims[0], t1 = f.Dims[1];
  for (std::int64_t n = begin; n < end; ++n)
  {
    if (f.Valid && !f.Valid[n])
    {
      out[n] = in[n];
      continue;
    }
    const int idx[3] = { int(n % t0), int((n / t0) % t1), int(n / (std::int64_t(t0) * t1)) };
    float nb[3][2] = { { 0.0f, 0.0f }, { 0.0f, 0.0f }, { 0.0f, 0.0f } };
    bool has[3][2] = { { false, false }, { false, false }, { false, false } };
    for (int a = 0; a < 3; ++a)
    {
      for (int side = 0; side < 2; ++side)
      {
        const int m = Neighbour(idx[a], side ? 1 : -1, f.Dims[a], f.Periodic[a]);
        if (m < 0 || m == idx[a])
        {
          continue;
        }
        int id[3] = { idx[0], idx[1], idx[2] };
        id[a] = m;
        const std::int64_t k = f.Index(id[0], id[1], id[2]);
        if (f.Valid && !f.Valid[k])
        {
          continue; // holes carry no distance
        }
        nb[a][side] = in[k];
        has[a][side] = true;
      }
    }
    out[n] = Renormalised(in[n], nb, has, dye.Band, keepInterface);
  }
}

} // namespace curviflow
