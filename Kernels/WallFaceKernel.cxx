// SPDX-License-Identifier: BSD-3-Clause
#include "WallFaceKernel.h"

namespace curviflow
{

namespace
{
/// The quads of one face: @p axis fixed at @p plane, the other two axes (u, v) in cyclic order.
void FaceQuads(const int dims[3], int face, const double* speed, double threshold, bool force,
  std::vector<WallQuad>& out)
{
  const int axis = face / 2;
  const bool maxSide = face % 2 == 1;
  const int plane = maxSide ? dims[axis] - 1 : 0;
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  auto node = [&](int a, int b)
  {
    int ijk[3];
    ijk[axis] = plane;
    ijk[u] = a;
    ijk[v] = b;
    return (static_cast<std::int64_t>(ijk[2]) * dims[1] + ijk[1]) * dims[0] + ijk[0];
  };
  for (int b = 0; b + 1 < dims[v]; ++b)
  {
    for (int a = 0; a + 1 < dims[u]; ++a)
    {
      // (u, v, axis) is right-handed: u x v points along +axis, out of the block on the max
      // face; the min face reverses the order.
      WallQuad q;
      q.Face = face;
      q.Nodes[0] = node(a, b);
      q.Nodes[1] = maxSide ? node(a + 1, b) : node(a, b + 1);
      q.Nodes[2] = node(a + 1, b + 1);
      q.Nodes[3] = maxSide ? node(a, b + 1) : node(a + 1, b);
      bool wall = force;
      if (!wall && speed)
      {
        wall = true;
        for (const std::int64_t n : q.Nodes)
        {
          wall = wall && speed[n] <= threshold;
        }
      }
      if (wall)
      {
        out.push_back(q);
      }
    }
  }
}
} // namespace

std::vector<WallQuad> FindWallQuads(const int dims[3], const double* speed, double threshold,
  unsigned detectMask, unsigned forceMask, unsigned skipAxes)
{
  std::vector<WallQuad> quads;
  for (int face = 0; face < NumberOfIndexFaces; ++face)
  {
    const int axis = face / 2;
    const bool detect = (detectMask >> face) & 1u, force = (forceMask >> face) & 1u;
    if ((!detect && !force) || dims[axis] < 2 || ((skipAxes >> axis) & 1u) ||
      dims[(axis + 1) % 3] < 2 || dims[(axis + 2) % 3] < 2)
    {
      continue;
    }
    FaceQuads(dims, face, detect ? speed : nullptr, threshold, force, quads);
  }
  return quads;
}

std::vector<std::int64_t> CountWallQuadsPerFace(const std::vector<WallQuad>& quads)
{
  std::vector<std::int64_t> count(NumberOfIndexFaces, 0);
  for (const WallQuad& q : quads)
  {
    ++count[q.Face];
  }
  return count;
}

} // namespace curviflow
