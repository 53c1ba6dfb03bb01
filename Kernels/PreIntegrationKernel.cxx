// SPDX-License-Identifier: BSD-3-Clause
#include "PreIntegrationKernel.h"

#include <algorithm>
#include <cmath>

namespace curviflow
{

namespace
{
/// Opacities are clamped below 1 so that the extinction stays finite.
constexpr double MaximumOpacity = 1.0 - 1e-7;
}

std::vector<float> PreIntegratedTable(
  const std::vector<float>& rgb, const std::vector<float>& alpha, double exponent)
{
  const std::size_t n = alpha.size();
  // Prefix sums over entries: extinction, extinction-weighted colour, colour.
  std::vector<double> tau(n), sumTau(n + 1, 0.0), sumColorTau(3 * (n + 1), 0.0),
    sumColor(3 * (n + 1), 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    tau[i] = -std::log(1.0 - std::min(std::max(double(alpha[i]), 0.0), MaximumOpacity));
    sumTau[i + 1] = sumTau[i] + tau[i];
    for (int c = 0; c < 3; ++c)
    {
      sumColorTau[3 * (i + 1) + c] = sumColorTau[3 * i + c] + rgb[3 * i + c] * tau[i];
      sumColor[3 * (i + 1) + c] = sumColor[3 * i + c] + rgb[3 * i + c];
    }
  }
  std::vector<float> table(4 * n * n);
  for (std::size_t b = 0; b < n; ++b)
  {
    for (std::size_t f = 0; f < n; ++f)
    {
      // The entries [lo, hi] the slab's scalar runs through, all weighted alike.
      const std::size_t lo = std::min(f, b), hi = std::max(f, b), count = hi - lo + 1;
      const double meanTau = (sumTau[hi + 1] - sumTau[lo]) / double(count);
      float* out = &table[4 * (b * n + f)];
      for (int c = 0; c < 3; ++c)
      {
        const double weighted = sumColorTau[3 * (hi + 1) + c] - sumColorTau[3 * lo + c];
        const double plain = sumColor[3 * (hi + 1) + c] - sumColor[3 * lo + c];
        out[c] = static_cast<float>(
          meanTau > 0.0 ? weighted / (meanTau * double(count)) : plain / double(count));
      }
      out[3] = static_cast<float>(1.0 - std::exp(-exponent * meanTau));
    }
  }
  return table;
}

} // namespace curviflow
