// SPDX-License-Identifier: BSD-3-Clause
#include "BlockConnectivityKernel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>
#include <unordered_map>

namespace curviflow
{
namespace
{
/// A node on a block's boundary face.
struct FaceNode
{
  int Block, Face;
  std::array<int, 3> Ijk;
  const double* X;
};

std::int64_t NodeId(const std::array<int, 3>& d, const std::array<int, 3>& ijk)
{
  return ijk[0] + std::int64_t(d[0]) * (ijk[1] + std::int64_t(d[1]) * ijk[2]);
}

double Distance2(const double* a, const double* b)
{
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

/// The nodes of every boundary face of every block (axes one node thick have no faces).
std::vector<FaceNode> BoundaryNodes(const std::vector<BlockNodes>& blocks)
{
  std::vector<FaceNode> nodes;
  for (int b = 0; b < int(blocks.size()); ++b)
  {
    const auto& d = blocks[b].Dims;
    for (int face = 0; face < 6; ++face)
    {
      const int a = face / 2;
      if (d[a] < 2)
        continue;
      std::array<int, 3> ijk;
      const int u = (a + 1) % 3, v = (a + 2) % 3;
      ijk[a] = (face % 2) ? d[a] - 1 : 0;
      for (ijk[v] = 0; ijk[v] < d[v]; ++ijk[v])
        for (ijk[u] = 0; ijk[u] < d[u]; ++ijk[u])
          nodes.push_back({ b, face, ijk, blocks[b].Points + 3 * NodeId(d, ijk) });
    }
  }
  return nodes;
}

/// Matched pairs of nodes of one face of A and one face of B.
using FacePair = std::tuple<int, int, int, int>; // block A, face A, block B, face B
using Matches = std::vector<std::pair<std::array<int, 3>, std::array<int, 3>>>;

/// Coincident node pairs of different blocks, grouped by their pair of faces.
std::map<FacePair, Matches> MatchNodes(const std::vector<FaceNode>& nodes, double tol)
{
  // A hash grid of cells 2 tol wide: coincident nodes lie in the same or a neighbouring cell.
  const double h = 2.0 * tol;
  auto cellOf = [h](const double* x)
  {
    return std::array<std::int64_t, 3>{ { std::int64_t(std::floor(x[0] / h)),
      std::int64_t(std::floor(x[1] / h)), std::int64_t(std::floor(x[2] / h)) } };
  };
  auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    return std::uint64_t(i * 73856093) ^ std::uint64_t(j * 19349663) ^ std::uint64_t(k * 83492791);
  };
  std::unordered_multimap<std::uint64_t, std::size_t> grid;
  grid.reserve(nodes.size());
  for (std::size_t n = 0; n < nodes.size(); ++n)
  {
    const auto c = cellOf(nodes[n].X);
    grid.emplace(key(c[0], c[1], c[2]), n);
  }
  std::map<FacePair, Matches> groups;
  const double tol2 = tol * tol;
  for (const FaceNode& a : nodes)
  {
    const auto c = cellOf(a.X);
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
        {
          const auto range = grid.equal_range(key(c[0] + di, c[1] + dj, c[2] + dk));
          for (auto it = range.first; it != range.second; ++it)
          {
            const FaceNode& b = nodes[it->second];
            if (b.Block > a.Block && Distance2(a.X, b.X) <= tol2)
              groups[FacePair(a.Block, a.Face, b.Block, b.Face)].emplace_back(a.Ijk, b.Ijk);
          }
        }
  }
  return groups;
}

/// The signed unit axis of a difference of two node indices (+-(b + 1)), 0 if it is none.
int UnitAxis(const std::array<int, 3>& d)
{
  int axis = 0, count = 0;
  for (int b = 0; b < 3; ++b)
  {
    if (d[b] == 1 || d[b] == -1)
      axis = d[b] * (b + 1), ++count;
    else if (d[b] != 0)
      return 0;
  }
  return count == 1 ? axis : 0;
}

/**
 * The interface of one group of matches: its transform from neighbouring matched nodes, its
 * patch (the box of A's matched nodes), every node of which must map into B and coincide.
 * False for contacts along an edge or a corner (@p contact false) and for patches that do
 * not map node by node (@p contact true).
 */
bool Interface(const std::vector<BlockNodes>& blocks, const FacePair& pair, const Matches& m,
  double tol, BlockInterface& out, bool& contact)
{
  std::tie(out.BlockA, out.FaceA, out.BlockB, out.FaceB) = pair;
  const auto& dA = blocks[out.BlockA].Dims;
  const auto& dB = blocks[out.BlockB].Dims;
  const int aA = out.FaceA / 2, aB = out.FaceB / 2;
  std::array<int, 6> box = { { dA[0], dA[1], dA[2], -1, -1, -1 } };
  std::unordered_multimap<std::int64_t, std::array<int, 3>> toB;
  for (const auto& p : m)
  {
    toB.emplace(NodeId(dA, p.first), p.second);
    for (int a = 0; a < 3; ++a)
    {
      box[a] = std::min(box[a], p.first[a]);
      box[3 + a] = std::max(box[3 + a], p.first[a]);
    }
  }
  // A patch spans at least one cell along every tangential axis that has cells.
  contact = true;
  for (int a = 0; a < 3; ++a)
    if (a != aA && dA[a] > 1 && box[3 + a] == box[a])
      contact = false;
  // Shared nodes on the face's rim only, not filling their box (two blocks that touch along
  // two separate edges, as the halves of an O-grid do besides their interfaces), are edges.
  std::int64_t boxNodes = 1;
  bool rimOnly = true;
  for (int a = 0; a < 3; ++a)
    boxNodes *= box[3 + a] - box[a] + 1;
  for (const auto& p : m)
  {
    bool rim = false;
    for (int a = 0; a < 3; ++a)
      rim = rim || (a != aA && dA[a] > 1 && (p.first[a] == 0 || p.first[a] == dA[a] - 1));
    rimOnly = rimOnly && rim;
  }
  if (rimOnly && std::int64_t(m.size()) < boxNodes)
    contact = false;
  if (!contact)
    return false;
  auto unique = [&](const std::array<int, 3>& ijk, std::array<int, 3>& b)
  {
    if (toB.count(NodeId(dA, ijk)) != 1)
      return false;
    b = toB.find(NodeId(dA, ijk))->second;
    return true;
  };
  // Columns of T: tangential ones from a matched neighbour, the normal one from the faces'
  // sides (leaving A enters B).
  std::array<int, 3> t = { { 0, 0, 0 } };
  const int sA = (out.FaceA % 2) ? 1 : -1, sB = (out.FaceB % 2) ? 1 : -1;
  t[aA] = -sA * sB * (aB + 1);
  for (int a = 0; a < 3; ++a)
  {
    if (a == aA)
      continue;
    if (dA[a] < 2)
    {
      t[a] = 0; // filled below with the axis left over
      continue;
    }
    for (const auto& p : m)
    {
      std::array<int, 3> q, n = p.first, r;
      n[a] += 1;
      if (n[a] <= box[3 + a] && unique(p.first, q) && unique(n, r))
      {
        t[a] = UnitAxis({ { r[0] - q[0], r[1] - q[1], r[2] - q[2] } });
        break;
      }
    }
  }
  // An axis of A one node thick runs along B's axis left over.
  for (int a = 0; a < 3; ++a)
  {
    if (t[a] != 0)
      continue;
    for (int b = 0; b < 3; ++b)
      if (std::none_of(t.begin(), t.end(), [b](int v) { return std::abs(v) == b + 1; }))
        t[a] = b + 1;
  }
  std::array<int, 3> used = { { 0, 0, 0 } };
  for (int v : t)
    if (v == 0 || ++used[std::abs(v) - 1] > 1)
      return false; // no signed permutation
  std::array<int, 3> lo = { { box[0], box[1], box[2] } }, origin;
  if (!unique(lo, origin))
    return false;
  out.Transform = t;
  out.OriginB = origin;
  out.RangeA = box;
  // Every node of the patch maps into B's face and coincides.
  std::array<int, 6> boxB = { { dB[0], dB[1], dB[2], -1, -1, -1 } };
  const double tol2 = tol * tol;
  std::array<int, 3> p;
  for (p[2] = box[2]; p[2] <= box[5]; ++p[2])
    for (p[1] = box[1]; p[1] <= box[4]; ++p[1])
      for (p[0] = box[0]; p[0] <= box[3]; ++p[0])
      {
        const std::array<int, 3> q = out.MapToB(p);
        for (int b = 0; b < 3; ++b)
        {
          if (q[b] < 0 || q[b] >= dB[b])
            return false;
          boxB[b] = std::min(boxB[b], q[b]);
          boxB[3 + b] = std::max(boxB[3 + b], q[b]);
        }
        if (q[aB] != ((out.FaceB % 2) ? dB[aB] - 1 : 0) ||
          Distance2(blocks[out.BlockA].Points + 3 * NodeId(dA, p),
            blocks[out.BlockB].Points + 3 * NodeId(dB, q)) > tol2)
          return false;
      }
  out.RangeB = boxB;
  out.Nodes = std::int64_t(box[3] - box[0] + 1) * (box[4] - box[1] + 1) * (box[5] - box[2] + 1);
  return true;
}
} // namespace

std::array<int, 3> BlockInterface::MapToB(const std::array<int, 3>& ijkA) const
{
  std::array<int, 3> q = this->OriginB;
  for (int a = 0; a < 3; ++a)
  {
    const int axis = std::abs(this->Transform[a]) - 1;
    const int sign = this->Transform[a] > 0 ? 1 : -1;
    q[axis] += sign * (ijkA[a] - this->RangeA[a]);
  }
  return q;
}

std::vector<BlockInterface> FindBlockInterfaces(
  const std::vector<BlockNodes>& blocks, double relativeTolerance, ConnectivityReport* report)
{
  double lo[3] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() };
  double hi[3] = { -lo[0], -lo[1], -lo[2] };
  for (const BlockNodes& b : blocks)
  {
    const std::int64_t n = std::int64_t(b.Dims[0]) * b.Dims[1] * b.Dims[2];
    for (std::int64_t p = 0; p < n; ++p)
      for (int c = 0; c < 3; ++c)
      {
        lo[c] = std::min(lo[c], b.Points[3 * p + c]);
        hi[c] = std::max(hi[c], b.Points[3 * p + c]);
      }
  }
  const double diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) +
    (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
  std::vector<BlockInterface> interfaces;
  ConnectivityReport r;
  if (blocks.size() >= 2 && diagonal > 0.0 && std::isfinite(diagonal))
  {
    const double tol = std::max(relativeTolerance, 1e-15) * diagonal;
    for (const auto& group : MatchNodes(BoundaryNodes(blocks), tol))
    {
      BlockInterface i;
      bool contact = false;
      if (Interface(blocks, group.first, group.second, tol, i, contact))
        interfaces.push_back(i);
      else if (contact)
        ++r.RejectedContacts;
    }
  }
  for (int b = 0; b < int(blocks.size()); ++b)
    for (int face = 0; face < 6; ++face)
      if (blocks[b].Dims[face / 2] > 1 &&
        std::none_of(interfaces.begin(), interfaces.end(),
          [&](const BlockInterface& i)
          { return (i.BlockA == b && i.FaceA == face) || (i.BlockB == b && i.FaceB == face); }))
        ++r.UnmatchedFaces;
  if (report)
    *report = r;
  return interfaces;
}

std::vector<GhostLayers> InterfaceGhostLayers(
  const std::vector<BlockNodes>& blocks, const std::vector<BlockInterface>& interfaces)
{
  std::vector<GhostLayers> ghosts(blocks.size());
  // Writes, for the face node p of block @p a's face @p face, the node q + step of block b.
  auto put = [&](int a, int face, const std::array<int, 3>& p, int b, std::array<int, 3> q,
               int stepAxis, int step)
  {
    const auto& da = blocks[a].Dims;
    const auto& db = blocks[b].Dims;
    std::vector<double>& layer = ghosts[a][face];
    const int u = (face / 2 + 1) % 3, v = (face / 2 + 2) % 3;
    if (layer.empty())
      layer.assign(3 * std::size_t(da[u]) * da[v], std::numeric_limits<double>::quiet_NaN());
    q[stepAxis] += step;
    if (q[stepAxis] < 0 || q[stepAxis] >= db[stepAxis])
      return;
    const double* x = blocks[b].Points + 3 * NodeId(db, q);
    const std::size_t at = 3 * (p[u] + std::size_t(da[u]) * p[v]);
    std::copy(x, x + 3, layer.begin() + at);
  };
  for (const BlockInterface& f : interfaces)
  {
    const int aA = f.FaceA / 2, aB = f.FaceB / 2;
    const int inA = (f.FaceA % 2) ? -1 : 1, inB = (f.FaceB % 2) ? -1 : 1;
    std::array<int, 3> p;
    for (p[2] = f.RangeA[2]; p[2] <= f.RangeA[5]; ++p[2])
      for (p[1] = f.RangeA[1]; p[1] <= f.RangeA[4]; ++p[1])
        for (p[0] = f.RangeA[0]; p[0] <= f.RangeA[3]; ++p[0])
        {
          const std::array<int, 3> q = f.MapToB(p);
          put(f.BlockA, f.FaceA, p, f.BlockB, q, aB, inB);
          put(f.BlockB, f.FaceB, q, f.BlockA, p, aA, inA);
        }
  }
  return ghosts;
}

} // namespace curviflow
