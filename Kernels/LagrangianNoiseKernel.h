// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LagrangianNoiseKernel.h
 * @brief Noise that never greys out or freezes (in the spirit of Jobard et al.'s
 * Lagrangian-Eulerian advection): texture coordinates are advected instead of values, and
 * noise is looked up through them at the nearest texel, so its contrast does not diffuse.
 * Coordinates distort as they age, so two sets run half a period apart, each reset to the
 * identity every Period steps with fresh noise; the shown value blends the two with weights
 * sin^2 and cos^2 of the phase and restores the variance of independent noises
 * (divided by sqrt(w_a^2 + w_b^2)). Where a trace left the domain (inflow) or met a hole, the
 * texel shows the fresh noise of its own position. Plain C++ over arrays.
 */
#ifndef LagrangianNoiseKernel_h
#define LagrangianNoiseKernel_h

#include "CurviFlowKernelsModule.h" // for export macro
#include "TextureAdvectionKernel.h" // for AdvectionField

#include <cstdint>

namespace curviflow
{

/// The two coordinate sets' schedule: set a resets at steps 0, P, 2P, ..., set b at P/2, 3P/2.
struct NoiseSchedule
{
  int Period = 32;        ///< steps between the resets of one set (>= 2)
  std::uint64_t Seed = 0; ///< noise of cycle c of set s: HashUniform(texel, Seed, s, c)

  /// Whether set @p set (0 or 1) is reset to the identity before step @p step.
  bool ResetsBefore(int set, int step) const;
  /// The reset cycle of set @p set after @p steps steps (0 before its first reset).
  int Cycle(int set, int steps) const;
  /// The weight of set 0 after @p steps steps (set 1 has 1 - it).
  double Weight0(int steps) const;
  /// The blend after @p steps steps: w[0], w[1] and the variance-keeping factor
  /// 1 / sqrt(w0^2 + w1^2).
  void BlendWeights(int steps, double w[3]) const;
  /// The noise of @p texel for set @p set in cycle @p cycle, uniform in [0, 1).
  float Noise(std::int64_t texel, int set, int cycle) const;
};

/// The texel nearest to coordinate @p c along an axis of @p dims texels (wrapped if periodic).
CURVIFLOWKERNELS_EXPORT int NearestTexel(double c, int dims, bool periodic);

/// Identity coordinates (texel indices, 3 per texel) on texels [begin, end).
CURVIFLOWKERNELS_EXPORT void ResetCoordinates(
  const AdvectionField& f, float* coords, std::int64_t begin, std::int64_t end);

/**
 * The shown noise on texels [begin, end) after @p steps steps, from the two coordinate sets
 * (AdvectCoordinateStep's output: -1 marks a trace that left the domain or met a hole).
 */
CURVIFLOWKERNELS_EXPORT void BlendLagrangianNoise(const AdvectionField& f,
  const NoiseSchedule& schedule, int steps, const float* coords0, const float* coords1, float* out,
  std::int64_t begin, std::int64_t end);

} // namespace curviflow

#endif
