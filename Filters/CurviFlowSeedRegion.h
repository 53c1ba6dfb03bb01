// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowSeedRegion.h
 * @brief The default seeding on unknown data (curviflow-render's and the ParaView
 * representation's): a seed region of the C-Space
 * texture along the no-slip walls (a thin layer just off them, where the near-wall flow --
 * separation, horseshoe vortices -- shows as streaks) and at the strongest vortex cores (the
 * nodes of largest positive Q-criterion, computed with vtkGradientFilter), where sparse spots
 * are placed; and, dyed whole (DenseSeedValue), a ball across the upstream end of each of the
 * largest cores, so that the dye released where a vortex starts winds round it downstream.
 */
#ifndef CurviFlowSeedRegion_h
#define CurviFlowSeedRegion_h

#include "CurviFlowFiltersModule.h" // for export macro

#include <string>

class vtkImageData;
class vtkStructuredGrid;

namespace curviflow
{

/// Name of the seed-region array put on the C-Space image.
constexpr const char* SeedRegionName = "SeedRegion";

struct CURVIFLOWFILTERS_EXPORT SeedOptions
{
  std::string VelocityArray = "Velocity";
  /// Thickness of the layer along the walls, as a fraction of the grid's diagonal (at least
  /// the first node off the wall).
  double WallLayerFraction = 0.03;
  double CoreFraction = 0.02;           ///< the fraction of nodes taken as vortex cores
  int MaximumCoreStarts = 4;            ///< the largest cores whose start is dyed whole
  int MinimumCoreNodes = 8;             ///< the smallest core component that counts
  double RelativeSpeedTolerance = 1e-3; ///< a wall node's speed, relative to the largest
};

struct CURVIFLOWFILTERS_EXPORT SeedReport
{
  long long WallTexels = 0, CoreTexels = 0, Texels = 0;
  long long CoreStarts = 0, StartTexels = 0; ///< the cores whose start is dyed, their texels
  double CoreQ = 0.0;                        ///< the smallest Q taken as a core
  std::string Summary() const;
};

/**
 * Puts the point array SeedRegionName (1 inside, 0 outside) on @p image, the C-Space image of
 * @p grid, and adds its counts to @p report; false (with the reason in @p error) when the
 * velocity array is missing. An empty region (no walls, no vortex) is no error: the report
 * says so and the caller seeds everywhere.
 */
CURVIFLOWFILTERS_EXPORT bool AddSeedRegion(vtkStructuredGrid* grid, vtkImageData* image,
  const SeedOptions& o, SeedReport& report, std::string& error);

/// Name of the focus array AddFocusArray and vtkCurviFlowOpacityFocus put on the grid.
constexpr const char* FocusArrayName = "CurviFlowOpacityFocus";

/**
 * Puts the feature measure @p kind ("q": the Q-criterion where positive, else 0; "vorticity":
 * the vorticity magnitude; both with vtkGradientFilter) on @p grid as FocusArrayName and
 * returns its 95th percentile over the nodes (the top of the opacity modulation); -1 (with the
 * reason in @p error) for an unknown kind or a missing velocity array.
 */
CURVIFLOWFILTERS_EXPORT double AddFocusArray(vtkStructuredGrid* grid, const std::string& velocity,
  const std::string& kind, std::string& error);

} // namespace curviflow

#endif
