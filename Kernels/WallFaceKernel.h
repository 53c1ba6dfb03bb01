// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file WallFaceKernel.h
 * @brief The body of a curvilinear CFD grid: the quads of its index faces (i = 0, i = N-1, ...)
 * where the flow sticks to a wall (no-slip: all four nodes at rest).
 *
 * Body-fitted grids put solid walls on index faces; a no-slip wall is where the velocity
 * vanishes. A quad of a boundary face is a wall quad when the speed at its four nodes is at
 * most a threshold; a face can also be taken whole by index. Plain C++ over arrays; the VTK
 * adapter is vtkCurvilinearWallFilter.
 */
#ifndef WallFaceKernel_h
#define WallFaceKernel_h

#include "CurviFlowKernelsModule.h" // for export macro

#include <cstdint>
#include <vector>

namespace curviflow
{

/// The six index faces of a structured block, as bits of a face mask (1 << face).
enum IndexFace : int
{
  FaceIMin = 0,
  FaceIMax = 1,
  FaceJMin = 2,
  FaceJMax = 3,
  FaceKMin = 4,
  FaceKMax = 5,
  NumberOfIndexFaces = 6
};
constexpr unsigned AllIndexFaces = (1u << NumberOfIndexFaces) - 1u;

/// A quad of a boundary face: its face and its four nodes (flat indices, x fastest), ordered so
/// that on a right-handed grid the quad's normal points out of the block (into the body).
struct WallQuad
{
  int Face = 0;
  std::int64_t Nodes[4] = { 0, 0, 0, 0 };
};

/**
 * Wall quads of a block of @p dims nodes. A quad of a face in @p detectMask is taken when
 * the speed of all four nodes is <= @p threshold (speed: one value per node; nullptr takes no
 * quad by speed); every quad of a face in @p forceMask is taken regardless. Faces of flat
 * axes (dims 1) and faces of @p skipAxes (periodic seams, bit per axis) have no quads.
 */
CURVIFLOWKERNELS_EXPORT std::vector<WallQuad> FindWallQuads(const int dims[3], const double* speed,
  double threshold, unsigned detectMask, unsigned forceMask, unsigned skipAxes);

/// The wall quads' count per face (NumberOfIndexFaces entries).
CURVIFLOWKERNELS_EXPORT std::vector<std::int64_t> CountWallQuadsPerFace(
  const std::vector<WallQuad>& quads);

} // namespace curviflow

#endif
