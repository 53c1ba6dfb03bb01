// SPDX-License-Identifier: BSD-3-Clause
#include "AdaptiveClusterKernel.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace curviflow
{
namespace
{
/// A violating cluster's straightest-edge rule: split along the axis whose edges deviate most
/// when that deviation is at least this share of τ, else along the longest interval.
constexpr double EdgeShareOfTau = 0.5;
/// Points inside a cell (local coordinates) whose drawing a cluster must keep within τ: in two
/// different tetrahedra of the cell's Kuhn triangulation, off its 0-7 diagonal.
constexpr std::array<std::array<double, 3>, 2> CellSamples = { { { { 0.25, 0.5, 0.75 } },
  { { 0.75, 0.5, 0.25 } } } };

/// The cells [begin, end) of the interval [lo, hi] of an axis with @p cells cells.
void CellRange(int lo, int hi, int cells, int& begin, int& end)
{
  begin = std::min(lo, cells - 1);
  end = std::min(std::max(hi, lo + 1), cells);
}

int CellsAlong(const StructuredGrid& grid, int a)
{
  return std::max(grid.Dims[a] - 1, 1);
}

/// Hidden cells of the cluster [lo, hi]: 0 none, 1 some, 2 all.
int HiddenState(
  const StructuredGrid& grid, const int lo[3], const int hi[3], const std::uint8_t* hidden)
{
  if (!hidden)
  {
    return 0;
  }
  int b[3], e[3], cells[3];
  for (int a = 0; a < 3; ++a)
  {
    cells[a] = CellsAlong(grid, a);
    CellRange(lo[a], hi[a], cells[a], b[a], e[a]);
  }
  std::int64_t shown = 0, total = 0;
  for (int k = b[2]; k < e[2]; ++k)
    for (int j = b[1]; j < e[1]; ++j)
      for (int i = b[0]; i < e[0]; ++i)
      {
        shown += hidden[(std::int64_t(k) * cells[1] + j) * cells[0] + i] ? 0 : 1;
        ++total;
      }
  return shown == total ? 0 : (shown == 0 ? 2 : 1);
}

/// The cluster's corner positions (bit a of the corner: the upper end along axis a).
void Corners(const StructuredGrid& grid, const int lo[3], const int hi[3], glm::dvec3 x[8])
{
  for (int b = 0; b < 8; ++b)
  {
    const int i = (b & 1) ? hi[0] : lo[0], j = (b & 2) ? hi[1] : lo[1], k = (b & 4) ? hi[2] : lo[2];
    x[b] = grid.Point(grid.NodeIndex(i, j, k));
  }
}

/// The Kuhn (Freudenthal) interpolation of corners @p x at local coordinates @p t in [0, 1]^3:
/// the tetrahedron along the 0-7 diagonal that holds @p t, barycentric.
glm::dvec3 KuhnInterpolation(const glm::dvec3 x[8], const double t[3])
{
  int order[3] = { 0, 1, 2 };
  std::sort(order, order + 3, [&](int p, int q) { return t[p] > t[q]; });
  const int c1 = 1 << order[0], c2 = c1 | (1 << order[1]);
  const double t1 = t[order[0]], t2 = t[order[1]], t3 = t[order[2]];
  return (1.0 - t1) * x[0] + (t1 - t2) * x[c1] + (t2 - t3) * x[c2] + t3 * x[7];
}

/// Largest screen deviation of the nodes along the cluster's four edges parallel to @p axis
/// from the straight edge between their ends.
double EdgeDeviation(const StructuredGrid& grid, const int lo[3], const int hi[3], int axis,
  const ScreenProjection& view)
{
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  double worst = 0.0;
  for (int e = 0; e < 4; ++e)
  {
    int n[3];
    n[u] = (e & 1) ? hi[u] : lo[u];
    n[v] = (e & 2) ? hi[v] : lo[v];
    n[axis] = lo[axis];
    const glm::dvec3 a = grid.Point(grid.NodeIndex(n[0], n[1], n[2]));
    n[axis] = hi[axis];
    const glm::dvec3 b = grid.Point(grid.NodeIndex(n[0], n[1], n[2]));
    for (int s = lo[axis] + 1; s < hi[axis]; ++s)
    {
      n[axis] = s;
      const double t = double(s - lo[axis]) / (hi[axis] - lo[axis]);
      glm::dvec2 p, q;
      if (view.ToPixels(grid.Point(grid.NodeIndex(n[0], n[1], n[2])), p) &&
        view.ToPixels((1.0 - t) * a + t * b, q))
      {
        worst = std::max(worst, glm::length(p - q));
      }
    }
  }
  return worst;
}

/// The interval of @p axis to halve for a violating cluster [lo, hi] (-1: none can be).
int AxisToSplit(const StructuredGrid& grid, const int lo[3], const int hi[3],
  const ScreenProjection& view, double tau)
{
  int best = -1, longest = -1;
  double bestEdge = EdgeShareOfTau * tau;
  for (int a = 0; a < 3; ++a)
  {
    if (hi[a] - lo[a] < 2)
    {
      continue;
    }
    if (longest < 0 || hi[a] - lo[a] > hi[longest] - lo[longest])
    {
      longest = a;
    }
    const double e = EdgeDeviation(grid, lo, hi, a, view);
    if (e >= bestEdge)
    {
      best = a;
      bestEdge = e;
    }
  }
  return best >= 0 ? best : longest;
}
/// The interval per axis of cluster number @p c of a partition of @p n0 x @p n1 x ... intervals.
std::array<int, 3> ClusterIndex(std::int64_t c, int n0, int n1)
{
  return { { int(c % n0), int((c / n0) % n1), int(c / (std::int64_t(n0) * n1)) } };
}

/// The node range [@p lo, @p hi] of the cluster of intervals @p idx.
void Bounds(const ClusterBreaks& breaks, const std::array<int, 3>& idx, int lo[3], int hi[3])
{
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = breaks.Nodes[a][idx[a]];
    hi[a] = breaks.Nodes[a][idx[a] + 1];
  }
}

/// Halve the intervals @p split marks (of two cells or more); @p kept[a][i]: the interval
/// before the halving that interval i is, unsplit, else -1.
void HalveMarked(const std::vector<char> split[3], ClusterBreaks& breaks, std::vector<int> kept[3])
{
  for (int a = 0; a < 3; ++a)
  {
    std::vector<int> refined;
    kept[a].clear();
    for (std::size_t i = 0; i + 1 < breaks.Nodes[a].size(); ++i)
    {
      const int lo = breaks.Nodes[a][i], hi = breaks.Nodes[a][i + 1];
      refined.push_back(lo);
      if (split[a][i] && hi - lo >= 2)
      {
        refined.push_back(lo + (hi - lo) / 2);
        kept[a].insert(kept[a].end(), { -1, -1 });
      }
      else
      {
        kept[a].push_back(int(i));
      }
    }
    refined.push_back(breaks.Nodes[a].back());
    breaks.Nodes[a] = refined;
  }
}
}

bool ScreenProjection::ToPixels(const glm::dvec3& x, glm::dvec2& pixel) const
{
  const glm::dvec4 c = this->ModelToClip * glm::dvec4(x, 1.0);
  if (!(c.w > 0.0))
  {
    return false;
  }
  pixel = glm::dvec2((c.x / c.w + 1.0) * 0.5 * this->Width, (c.y / c.w + 1.0) * 0.5 * this->Height);
  return true;
}

ClusterBreaks UniformBreaks(const StructuredGrid& grid, const int cluster[3])
{
  ClusterBreaks breaks;
  for (int a = 0; a < 3; ++a)
  {
    const int step = std::max(cluster[a], 1), last = std::max(grid.Dims[a] - 1, 0);
    for (int n = 0; n < last; n += step)
    {
      breaks.Nodes[a].push_back(n);
    }
    breaks.Nodes[a].push_back(last);
    if (breaks.Nodes[a].size() < 2)
    {
      breaks.Nodes[a].push_back(last); // a flat axis: the interval [0, 0]
    }
  }
  return breaks;
}

double ClusterDeviation(
  const StructuredGrid& grid, const int lo[3], const int hi[3], const ScreenProjection& view)
{
  glm::dvec3 x[8];
  Corners(grid, lo, hi, x);
  double worst = 0.0;
  auto deviate = [&](const glm::dvec3& drawn, const double t[3])
  {
    glm::dvec2 p, q;
    if (view.ToPixels(drawn, p) && view.ToPixels(KuhnInterpolation(x, t), q))
    {
      worst = std::max(worst, glm::length(p - q));
    }
  };
  // Inside every cell, two points off its 0-7 diagonal (where every Kuhn triangulation of a
  // refinement agrees), in two of its tetrahedra: per-cell slicing draws them by the cell's
  // own Kuhn interpolation.
  const int end[3] = { std::max(hi[0], lo[0] + 1), std::max(hi[1], lo[1] + 1),
    std::max(hi[2], lo[2] + 1) };
  for (int k = lo[2]; k < end[2]; ++k)
    for (int j = lo[1]; j < end[1]; ++j)
      for (int i = lo[0]; i < end[0]; ++i)
      {
        const int c0[3] = { i, j, k };
        const int c1[3] = { std::min(i + 1, hi[0]), std::min(j + 1, hi[1]),
          std::min(k + 1, hi[2]) };
        glm::dvec3 cell[8];
        Corners(grid, c0, c1, cell);
        for (const auto& local : CellSamples)
        {
          double t[3];
          for (int a = 0; a < 3; ++a)
          {
            const double at = c0[a] + local[a] * (c1[a] - c0[a]);
            t[a] = hi[a] > lo[a] ? (at - lo[a]) / (hi[a] - lo[a]) : 0.0;
          }
          deviate(KuhnInterpolation(cell, local.data()), t);
        }
      }
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i)
      {
        const int n[3] = { i, j, k };
        double t[3];
        for (int a = 0; a < 3; ++a)
        {
          t[a] = hi[a] > lo[a] ? double(n[a] - lo[a]) / (hi[a] - lo[a]) : 0.0;
        }
        deviate(grid.Point(grid.NodeIndex(i, j, k)), t);
      }
  return worst;
}

ClusterBreaks AdaptiveBreaks(const StructuredGrid& grid, const ScreenProjection& view, double tau,
  const std::uint8_t* hiddenCells, AdaptiveStatistics* statistics)
{
  ClusterBreaks breaks;
  std::vector<int> kept[3]; // per interval, the last pass's it was (unsplit), else -1
  for (int a = 0; a < 3; ++a)
  {
    const int last = std::max(grid.Dims[a] - 1, 0);
    breaks.Nodes[a] = { 0, last };
    kept[a] = { -1 };
  }
  constexpr double Violates = std::numeric_limits<double>::infinity();
  AdaptiveStatistics stats;
  std::vector<double> previous; // the last pass's deviations
  int previousN0 = 1, previousN1 = 1;
  for (;; ++stats.Passes)
  {
    const int n0 = int(breaks.Nodes[0].size()) - 1, n1 = int(breaks.Nodes[1].size()) - 1;
    const std::int64_t count = breaks.NumberOfClusters();
    // Deviation per cluster (-1: all hidden, left out; infinity: partly hidden); a cluster
    // the last pass's split left alone keeps its deviation.
    std::vector<double> deviation(static_cast<std::size_t>(count), 0.0);
    vtkSMPTools::For(0, count,
      [&](std::int64_t begin, std::int64_t end)
      {
        for (std::int64_t c = begin; c < end; ++c)
        {
          const std::array<int, 3> idx = ClusterIndex(c, n0, n1);
          const std::array<int, 3> old = { { kept[0][idx[0]], kept[1][idx[1]], kept[2][idx[2]] } };
          if (old[0] >= 0 && old[1] >= 0 && old[2] >= 0)
          {
            deviation[c] =
              previous[(std::int64_t(old[2]) * previousN1 + old[1]) * previousN0 + old[0]];
            continue;
          }
          int lo[3], hi[3];
          Bounds(breaks, idx, lo, hi);
          const int hidden = HiddenState(grid, lo, hi, hiddenCells);
          const bool cell = hi[0] - lo[0] <= 1 && hi[1] - lo[1] <= 1 && hi[2] - lo[2] <= 1;
          deviation[c] = hidden == 2 ? -1.0
            : cell                   ? 0.0
            : hidden == 1            ? Violates
                                     : ClusterDeviation(grid, lo, hi, view);
        }
      });
    std::vector<char> split[3];
    for (int a = 0; a < 3; ++a)
    {
      split[a].assign(breaks.Nodes[a].size() - 1, 0);
    }
    bool any = false;
    stats.LargestDeviation = 0.0;
    for (std::int64_t c = 0; c < count; ++c)
    {
      if (deviation[c] <= tau)
      {
        stats.LargestDeviation = std::max(stats.LargestDeviation, deviation[c]);
        continue;
      }
      const std::array<int, 3> idx = ClusterIndex(c, n0, n1);
      int lo[3], hi[3];
      Bounds(breaks, idx, lo, hi);
      const int axis = AxisToSplit(grid, lo, hi, view, tau);
      if (axis >= 0)
      {
        split[axis][idx[axis]] = 1;
        any = true;
      }
    }
    if (!any)
    {
      break;
    }
    HalveMarked(split, breaks, kept);
    previous.swap(deviation);
    previousN0 = n0;
    previousN1 = n1;
  }
  stats.Clusters = breaks.NumberOfClusters();
  if (statistics)
  {
    *statistics = stats;
  }
  return breaks;
}

std::vector<Hexahedron> PartitionHexahedra(
  const StructuredGrid& grid, const ClusterBreaks& breaks, const std::uint8_t* hiddenCells)
{
  const int n[3] = { int(breaks.Nodes[0].size()) - 1, int(breaks.Nodes[1].size()) - 1,
    int(breaks.Nodes[2].size()) - 1 };
  std::vector<Hexahedron> hexes;
  hexes.reserve(static_cast<std::size_t>(std::max<std::int64_t>(breaks.NumberOfClusters(), 0)));
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
      {
        const int c[3] = { i, j, k };
        int lo[3], hi[3];
        for (int a = 0; a < 3; ++a)
        {
          lo[a] = breaks.Nodes[a][c[a]];
          hi[a] = breaks.Nodes[a][c[a] + 1];
        }
        if (HiddenState(grid, lo, hi, hiddenCells) == 2)
        {
          continue;
        }
        Hexahedron h;
        for (int b = 0; b < 8; ++b)
        {
          const int node[3] = { (b & 1) ? hi[0] : lo[0], (b & 2) ? hi[1] : lo[1],
            (b & 4) ? hi[2] : lo[2] };
          h.X[b] = grid.Point(grid.NodeIndex(node[0], node[1], node[2]));
          h.Xi[b] = glm::dvec3(node[0], node[1], node[2]);
        }
        hexes.push_back(h);
      }
  return hexes;
}

} // namespace curviflow
