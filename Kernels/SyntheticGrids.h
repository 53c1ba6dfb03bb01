// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SyntheticGrids.h
 * @brief Analytic curvilinear grids with analytic velocity fields, and their exact C-Space
 * velocity, for tests, benchmarks and the embedded default case. Plain C++, no VTK.
 */
#ifndef SyntheticGrids_h
#define SyntheticGrids_h

#include "CurviFlowKernelsModule.h" // for export macro

#include <string>
#include <vector>

namespace curviflow
{

enum class SyntheticCase
{
  Affine = 0,            ///< x = A xi + b (general matrix); uniform or linear flow
  Sheared = 1,           ///< strongly sheared, anisotropic affine grid; uniform or linear flow
  Cylinder = 2,          ///< annulus / cylinder O-grid (r, theta, z), rigid rotation
  PaperCylinder = 3,     ///< the paper's cylinder: O-grid including the axis r = 0, closed seam
  PotentialCylinder = 4, ///< potential flow around a circular cylinder on an O-grid
  BoundaryLayer = 5,     ///< flat-plate boundary-layer grid, geometric wall stretching
  Folded = 6             ///< uniform grid with one node pushed through its neighbour
};

CURVIFLOWKERNELS_EXPORT const char* SyntheticCaseName(SyntheticCase c);

struct SyntheticParameters
{
  SyntheticCase Case = SyntheticCase::Cylinder;
  int Dims[3] = { 16, 16, 16 };
  bool LinearFlow = false;       ///< Affine/Sheared: v = L x + c instead of a uniform v = c
  double InnerRadius = 0.5;      ///< Cylinder/PotentialCylinder (ignored with IncludeAxis)
  double OuterRadius = 2.0;      ///< Cylinder/PotentialCylinder
  double Height = 1.0;           ///< extent along z (Cylinder, PotentialCylinder, BoundaryLayer)
  bool IncludeAxis = false;      ///< Cylinder: radial lines start on the axis r = 0
  double SectorAngle = 360.0;    ///< degrees; 360 closes the O-grid with a duplicated seam plane
  double AngularVelocity = 1.0;  ///< rigid rotation rate (rad per time unit)
  double FreeStream = 1.0;       ///< PotentialCylinder / BoundaryLayer free-stream speed
  double AspectRatio = 1000.0;   ///< BoundaryLayer: dx / (first wall-normal spacing)
  double FoldDisplacement = 1.5; ///< Folded: displacement of the centre node, in cells along +i
  double Scale = 1.0;            ///< multiplies coordinates and velocities (scale studies)
};

struct SyntheticGridData
{
  int Dims[3] = { 0, 0, 0 };
  std::vector<double> Points;             ///< 3 per node, x fastest
  std::vector<double> Velocity;           ///< P-Space velocity, 3 per node
  std::vector<double> ExactIndexVelocity; ///< exact C-Space velocity d(xi)/dt, 3 per node
  std::string Error;                      ///< non-empty when the parameters are invalid
};

/// Generate the grid. On invalid parameters, returns empty arrays and sets Error.
CURVIFLOWKERNELS_EXPORT SyntheticGridData GenerateSyntheticGrid(const SyntheticParameters& p);

} // namespace curviflow

#endif
