// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LevelSetDyeKernel.h
 * @brief Dye advection without the blur (in the spirit of Weiskopf, 2004): the dye is carried
 * as a level set, a signed distance phi to the dye's boundary (in texels, positive inside,
 * clamped to a narrow band of +-Band), and shown as a ramp of fixed width across phi = 0.
 *
 * Semi-Lagrangian transport interpolates trilinearly, which is exact for a linear function:
 * near the interface, where phi is a distance, advection moves it without smearing it. Only the
 * band's clamped edges round off; every ReinitializationInterval steps phi is renormalised to a
 * distance again (phi / |grad phi|, clamped), which keeps the interface where it is (the sign
 * and the zeros do not change) and restores unit slope, so the shown edge keeps its width for
 * any number of steps. Plain C++ over arrays; the GPU path (vtkTextureAdvectionFS.glsl) is its
 * twin.
 */
#ifndef LevelSetDyeKernel_h
#define LevelSetDyeKernel_h

#include "CurviFlowKernelsModule.h" // for export macro
#include "TextureAdvectionKernel.h" // for AdvectionField

#include <cstdint>

namespace curviflow
{

/// The level-set representation of dye values in [0, 1].
struct LevelSetDye
{
  float Band = 4.0f;                ///< phi is clamped to [-Band, Band] texels
  float InterfaceWidth = 1.0f;      ///< the shown dye ramps from 0 to 1 over phi in [-W, W]
  int ReinitializationInterval = 4; ///< steps between renormalisations (0: never)

  LevelSetDye() = default;
  /// The level set of a step's options.
  explicit LevelSetDye(const AdvectionStepOptions& o)
    : Band(o.LevelSetBand)
    , InterfaceWidth(o.InterfaceWidth)
    , ReinitializationInterval(o.ReinitializationInterval)
  {
  }

  /// phi of a dye value: 0.5 is the interface, 0 and 1 lie a band outside and inside (a sharp
  /// texture becomes a distance after Band passes of RenormaliseLevelSet).
  float ToLevelSet(float dye) const;
  /// The dye shown for phi: the ramp 0.5 + phi / (2 W), clamped to [0, 1].
  float ToDye(float phi) const;
};

/**
 * One renormalisation pass of phi on texels [begin, end), towards the signed distance clamped
 * to the band: a texel next to the interface (a neighbour of the other sign) gets its distance
 * to the plane through the interface's crossings of its edges (found by linear interpolation,
 * so a linear phi keeps its zeros: the interface does not move); any other texel the upwind
 * (Godunov) solution of |grad phi| = 1 from its neighbours, one texel further per pass.
 * Neighbours wrap along periodic axes and are absent beyond faces, along flat axes and in
 * holes. Holes keep their value.
 */
CURVIFLOWKERNELS_EXPORT void RenormaliseLevelSet(const AdvectionField& f, const LevelSetDye& dye,
  const float* in, float* out, std::int64_t begin, std::int64_t end, bool keepInterface = false);

} // namespace curviflow

#endif
