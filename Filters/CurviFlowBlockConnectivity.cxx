// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowBlockConnectivity.h"

#include "CurviFlowFieldContract.h"

#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkStructuredGrid.h"

namespace curviflow
{
namespace
{
constexpr int InterfaceComponents = 22;
const char* const ComponentNames[InterfaceComponents] = { "BlockA", "FaceA", "BlockB", "FaceB",
  "RangeA_ILo", "RangeA_JLo", "RangeA_KLo", "RangeA_IHi", "RangeA_JHi", "RangeA_KHi", "RangeB_ILo",
  "RangeB_JLo", "RangeB_KLo", "RangeB_IHi", "RangeB_JHi", "RangeB_KHi", "TransformI", "TransformJ",
  "TransformK", "OriginB_I", "OriginB_J", "OriginB_K" };

/// Whether @p cache holds the search of @p grids with @p tolerance.
bool CacheHolds(
  const ConnectivityCache& cache, const std::vector<vtkStructuredGrid*>& grids, double tolerance)
{
  if (cache.Grids != grids || cache.Tolerance != tolerance)
  {
    return false;
  }
  for (std::size_t b = 0; b < grids.size(); ++b)
  {
    if (cache.Times[b] != grids[b]->GetMTime()) // (vtkPointSet's includes its points')
    {
      return false;
    }
  }
  return true;
}

void AddCount(vtkFieldData* fd, const char* name, vtkIdType value)
{
  vtkNew<vtkIdTypeArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}
} // namespace

/// names::BlockInterfaces and the counts of @p found and @p report on @p fd.
void WriteConnectivity(
  const std::vector<BlockInterface>& found, const ConnectivityReport& report, vtkFieldData* fd);

std::vector<BlockInterface> AddBlockConnectivity(const std::vector<vtkStructuredGrid*>& grids,
  double relativeTolerance, vtkFieldData* fd, ConnectivityReport& report,
  std::vector<GhostLayers>* ghosts, ConnectivityCache* cache)
{
  if (cache && CacheHolds(*cache, grids, relativeTolerance))
  {
    report = cache->Report;
    if (ghosts)
      *ghosts = cache->Ghosts;
    WriteConnectivity(cache->Found, report, fd);
    return cache->Found;
  }
  std::vector<std::vector<double>> points(grids.size());
  std::vector<BlockNodes> blocks(grids.size());
  for (std::size_t b = 0; b < grids.size(); ++b)
    blocks[b].Points = CopyBlockPoints(grids[b], points[b], blocks[b].Dims);
  const std::vector<BlockInterface> found = FindBlockInterfaces(blocks, relativeTolerance, &report);
  if (ghosts || cache)
  {
    std::vector<GhostLayers> layers = InterfaceGhostLayers(blocks, found);
    if (cache)
    {
      cache->Grids = grids;
      cache->Times.clear();
      for (vtkStructuredGrid* g : grids)
        cache->Times.push_back(g->GetMTime());
      cache->Tolerance = relativeTolerance;
      cache->Found = found;
      cache->Report = report;
      cache->Ghosts = layers;
    }
    if (ghosts)
      *ghosts = std::move(layers);
  }
  WriteConnectivity(found, report, fd);
  return found;
}

void WriteConnectivity(
  const std::vector<BlockInterface>& found, const ConnectivityReport& report, vtkFieldData* fd)
{
  vtkNew<vtkIntArray> table;
  table->SetName(names::BlockInterfaces);
  table->SetNumberOfComponents(InterfaceComponents);
  for (int c = 0; c < InterfaceComponents; ++c)
    table->SetComponentName(c, ComponentNames[c]);
  vtkIdType nodes = 0;
  for (const BlockInterface& i : found)
  {
    int t[InterfaceComponents] = { i.BlockA, i.FaceA, i.BlockB, i.FaceB };
    std::copy(i.RangeA.begin(), i.RangeA.end(), t + 4);
    std::copy(i.RangeB.begin(), i.RangeB.end(), t + 10);
    std::copy(i.Transform.begin(), i.Transform.end(), t + 16);
    std::copy(i.OriginB.begin(), i.OriginB.end(), t + 19);
    table->InsertNextTypedTuple(t);
    nodes += i.Nodes;
  }
  fd->AddArray(table);
  AddCount(fd, names::InterfaceNodes, nodes);
  AddCount(fd, names::UnmatchedBlockFaces, report.UnmatchedFaces);
  AddCount(fd, names::RejectedBlockContacts, report.RejectedContacts);
}

const double* CopyBlockPoints(
  vtkStructuredGrid* grid, std::vector<double>& points, std::array<int, 3>& dims)
{
  grid->GetDimensions(dims.data());
  const vtkIdType n = grid->GetNumberOfPoints();
  points.resize(3 * static_cast<std::size_t>(n));
  for (vtkIdType p = 0; p < n; ++p)
    grid->GetPoint(p, &points[3 * p]);
  return points.data();
}

} // namespace curviflow
