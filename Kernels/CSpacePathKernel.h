// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CSpacePathKernel.h
 * @brief Particle paths integrated in C-Space and mapped back to P-Space, to measure the
 * accuracy of C-Space advection against P-Space integration. Plain C++ (no VTK).
 *
 * The field is a C-Space velocity texture with one texel per node (T == N), so texel space
 * is xi space (TextureAdvectionKernel.h).
 */
#ifndef CSpacePathKernel_h
#define CSpacePathKernel_h

#include "CSpaceTransformKernel.h"  // for StructuredGrid
#include "CurviFlowKernelsModule.h" // for export macro
#include "TextureAdvectionKernel.h" // for AdvectionField

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace curviflow
{

/**
 * Advance the C-Space position @p xi over time @p t (forward) with classical RK4 steps of at
 * most @p maxStep time units. False when the path leaves the domain (xi is then the last
 * position inside).
 */
CURVIFLOWKERNELS_EXPORT bool AdvanceCSpacePath(
  const AdvectionField& field, glm::dvec3& xi, double t, double maxStep);

/// P-Space position of C-Space position @p xi: the trilinear map of cell floor(xi).
CURVIFLOWKERNELS_EXPORT glm::dvec3 CSpaceToPSpace(const StructuredGrid& grid, const glm::dvec3& xi);

/// Cell of C-Space position @p xi (clamped to the grid's cells) and its mean edge length.
CURVIFLOWKERNELS_EXPORT std::int64_t CellOfPosition(
  const StructuredGrid& grid, const glm::dvec3& xi, double* meanEdge = nullptr);

/**
 * @p count reproducible C-Space positions in a grid of @p dims nodes, uniform in the interior
 * at least one node from every face (from HashUniform with @p seed): the path studies' seeds.
 */
CURVIFLOWKERNELS_EXPORT std::vector<glm::dvec3> InteriorSeeds(
  const int dims[3], int count, std::uint64_t seed);

/// Median, 90th percentile and maximum of a sorted sample (zeros when it is empty).
struct SampleSummary
{
  double Median = 0.0, P90 = 0.0, Maximum = 0.0;
};
CURVIFLOWKERNELS_EXPORT SampleSummary SummaryOfSorted(const std::vector<double>& sorted);

} // namespace curviflow

#endif
