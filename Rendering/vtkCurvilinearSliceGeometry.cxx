// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearSliceGeometry.h"

#include "CurviFlowFieldContract.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace
{
using Leaves = std::vector<std::pair<vtkDataObject*, vtkDataObject*>>;

/// The grid blocks (non-empty leaves of a composite, or the grid) with their textures.
bool CollectLeaves(
  vtkDataObject* grids, vtkDataObject* textures, Leaves& leaves, std::string& error)
{
  auto* cd = vtkCompositeDataSet::SafeDownCast(grids);
  if (!cd)
  {
    leaves.emplace_back(grids, textures);
    return true;
  }
  auto* tcd = vtkCompositeDataSet::SafeDownCast(textures);
  if (textures && !tcd)
  {
    error = "A multiblock grid needs a multiblock texture (one image per block).";
    return false;
  }
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(cd->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto* ds = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
    if (ds && ds->GetNumberOfPoints() > 0)
    {
      leaves.emplace_back(ds, tcd ? tcd->GetDataSet(it) : nullptr);
      if (tcd && !leaves.back().second)
      {
        error = "The multiblock texture has no image for grid block " +
          std::to_string(it->GetCurrentFlatIndex()) + ".";
        return false;
      }
    }
  }
  return true;
}

/// Hidden cells (blanked points, e.g. PLOT3D IBlank 0, or hidden-cell ghosts): 1 per cell, or
/// empty when there are none.
std::vector<std::uint8_t> HiddenCells(vtkStructuredGrid* grid)
{
  std::vector<std::uint8_t> hidden;
  if (grid->HasAnyBlankCells() || grid->HasAnyBlankPoints())
  {
    hidden.resize(grid->GetNumberOfCells());
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
    {
      hidden[c] = grid->IsCellVisible(c) ? 0 : 1;
    }
  }
  return hidden;
}
}

bool vtkCurvilinearSliceGeometry::Block::TakeTextureDims(std::string& error)
{
  std::copy(this->Dims, this->Dims + 3, this->TexDims);
  if (!this->Texture)
  {
    return true;
  }
  this->Texture->GetDimensions(this->TexDims);
  auto text = [](const int d[3])
  { return std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]); };
  for (int a = 0; a < 3; ++a)
  {
    if ((this->Dims[a] == 1) != (this->TexDims[a] == 1))
    {
      error = "The texture's " + text(this->TexDims) +
        " texels do not cover the grid's index space (" + text(this->Dims) + " nodes).";
      return false;
    }
  }
  return true;
}

curviflow::StructuredGrid vtkCurvilinearSliceGeometry::Block::Kernel() const
{
  curviflow::StructuredGrid g;
  std::copy(this->Dims, this->Dims + 3, g.Dims);
  g.Points = this->Points.data();
  for (int a = 0; a < 3; ++a)
  {
    g.Periodic[a] = this->Period[a] > 0.0;
  }
  return g;
}

std::vector<std::array<int, 3>> vtkCurvilinearSliceGeometry::TexelDims() const
{
  std::vector<std::array<int, 3>> dims;
  for (const Block& blk : this->List)
  {
    dims.push_back({ { blk.TexDims[0], blk.TexDims[1], blk.TexDims[2] } });
  }
  return dims;
}

bool vtkCurvilinearSliceGeometry::Collect(
  vtkDataObject* grids, vtkDataObject* textures, std::string& error)
{
  Leaves leaves;
  if (!CollectLeaves(grids, textures, leaves, error))
  {
    return false;
  }
  if (leaves.empty())
  {
    error = "The input is empty: no grid block has points.";
    return false;
  }
  if (this->List.size() != leaves.size())
  {
    this->List.clear();
    this->List.resize(leaves.size());
  }
  for (std::size_t b = 0; b < leaves.size(); ++b)
  {
    Block& blk = this->List[b];
    blk.Grid = vtkStructuredGrid::SafeDownCast(leaves[b].first);
    if (!blk.Grid)
    {
      error = std::string("The input must be a vtkStructuredGrid or a multiblock of them, not a ") +
        (leaves[b].first ? leaves[b].first->GetClassName() : "null") + ".";
      return false;
    }
    if (blk.Grid->GetNumberOfPoints() == 0)
    {
      error = "The structured grid is empty.";
      return false;
    }
    blk.Texture = nullptr;
    if (leaves[b].second)
    {
      blk.Texture = vtkImageData::SafeDownCast(leaves[b].second);
      if (!blk.Texture)
      {
        error = std::string("The texture must be a vtkImageData, not a ") +
          leaves[b].second->GetClassName() + ".";
        return false;
      }
    }
  }
  return true;
}

bool vtkCurvilinearSliceGeometry::Update(int mode, const int cluster[3], vtkDataObject* metaData,
  std::string& error, const AdaptiveView* adaptive)
{
  if (mode == vtkCurvilinearSliceMapper::ADAPTIVE && !adaptive)
  {
    error = "ADAPTIVE mode needs a view to choose its clusters for.";
    return false;
  }
  for (Block& blk : this->List)
  {
    if (!this->UpdateBlock(blk, mode, cluster, metaData, error, adaptive))
    {
      return false;
    }
  }
  return true;
}

void vtkCurvilinearSliceGeometry::ChooseClusters(Block& blk, const AdaptiveView& adaptive)
{
  const curviflow::StructuredGrid g = blk.Kernel();
  const std::uint8_t* flags = blk.Hidden.empty() ? nullptr : blk.Hidden.data();
  blk.Hexahedra = curviflow::PartitionHexahedra(
    g, curviflow::AdaptiveBreaks(g, adaptive.View, adaptive.Tau, flags, &blk.Adaptive), flags);
  blk.GeometryView = adaptive.View;
  blk.GeometryTau = adaptive.Tau;
}

bool vtkCurvilinearSliceGeometry::UpdateBlock(Block& blk, int mode, const int cluster[3],
  vtkDataObject* metaData, std::string& error, const AdaptiveView* adaptive)
{
  using namespace curviflow;
  int nd[3];
  blk.Grid->GetDimensions(nd);
  // The periodic axes: recorded with the texture (a user's override included), else detected.
  bool periodic[3] = { false, false, false };
  vtkDataObject* record = blk.Texture ? static_cast<vtkDataObject*>(blk.Texture) : metaData;
  const bool recorded = PeriodicAxes(record, nd, periodic);
  double period[3];
  for (int a = 0; a < 3; ++a)
  {
    period[a] = periodic[a] ? nd[a] - 1 : 0.0;
  }
  const vtkMTimeType gridTime = blk.Grid->GetMTime();
  const bool adaptiveMode = mode == vtkCurvilinearSliceMapper::ADAPTIVE;
  if (gridTime == blk.GeometryTime && mode == blk.GeometryMode &&
    std::equal(cluster, cluster + 3, blk.GeometryCluster) && std::equal(nd, nd + 3, blk.Dims) &&
    (!recorded || std::equal(period, period + 3, blk.Period)))
  {
    // The points are current: ADAPTIVE chooses its clusters again for a new view or τ only.
    if (adaptiveMode &&
      !(adaptive->Tau == blk.GeometryTau &&
        adaptive->View.ModelToClip == blk.GeometryView.ModelToClip &&
        adaptive->View.Width == blk.GeometryView.Width &&
        adaptive->View.Height == blk.GeometryView.Height))
    {
      ChooseClusters(blk, *adaptive);
    }
    return true;
  }
  std::copy(nd, nd + 3, blk.Dims);
  blk.Points.resize(3 * blk.Grid->GetNumberOfPoints());
  for (vtkIdType p = 0; p < blk.Grid->GetNumberOfPoints(); ++p)
  {
    blk.Grid->GetPoint(p, &blk.Points[3 * p]);
    if (!std::isfinite(blk.Points[3 * p]) || !std::isfinite(blk.Points[3 * p + 1]) ||
      !std::isfinite(blk.Points[3 * p + 2]))
    {
      error = "Grid point " + std::to_string(p) + " is not finite.";
      blk.GeometryTime = 0;
      return false;
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    blk.Period[a] = recorded
      ? period[a]
      : (DetectPeriodicAxis(blk.Kernel(), a, PeriodicTolerance) ? nd[a] - 1 : 0.0);
  }
  StructuredGrid g = blk.Kernel();
  blk.Hexahedra.clear();
  blk.Boundary.reset();
  if (mode != vtkCurvilinearSliceMapper::BOUNDARY_SUBDIVISION &&
    (nd[0] < 2 || nd[1] < 2 || nd[2] < 2))
  {
    // A flat block has no volume: its slices would be empty and the picture blank.
    error = "Slicing needs 3D grid blocks: this block has " + std::to_string(nd[0]) + "x" +
      std::to_string(nd[1]) + "x" + std::to_string(nd[2]) +
      " nodes, a surface with no volume to slice (show it as a surface, e.g. with "
      "vtkSurfaceLICMapper).";
    return false;
  }
  if (mode == vtkCurvilinearSliceMapper::BOUNDARY_SUBDIVISION)
  {
    blk.Boundary.reset(new BoundarySlicer);
    if (nd[0] < 2 || nd[1] < 2 || nd[2] < 2 || !blk.Boundary->Build(g))
    {
      error = "Boundary subdivision needs 3D grid blocks (this block has " + std::to_string(nd[0]) +
        "x" + std::to_string(nd[1]) + "x" + std::to_string(nd[2]) + " nodes).";
      blk.Boundary.reset();
      return false;
    }
  }
  else
  {
    blk.Hidden = HiddenCells(blk.Grid);
    if (adaptiveMode)
    {
      ChooseClusters(blk, *adaptive);
    }
    else
    {
      blk.Hexahedra = GridHexahedra(g, cluster, blk.Hidden.empty() ? nullptr : blk.Hidden.data());
    }
  }
  blk.GeometryTime = gridTime;
  blk.GeometryMode = mode;
  std::copy(cluster, cluster + 3, blk.GeometryCluster);
  return true;
}

void vtkCurvilinearSliceGeometry::Bounds(vtkDataObject* data, double b[6])
{
  vtkMath::UninitializeBounds(b);
  auto add = [&](vtkDataSet* ds)
  {
    if (!ds || ds->GetNumberOfPoints() == 0)
    {
      return;
    }
    double db[6];
    ds->GetBounds(db);
    if (!vtkMath::AreBoundsInitialized(b))
    {
      std::copy(db, db + 6, b);
      return;
    }
    for (int a = 0; a < 3; ++a)
    {
      b[2 * a] = std::min(b[2 * a], db[2 * a]);
      b[2 * a + 1] = std::max(b[2 * a + 1], db[2 * a + 1]);
    }
  };
  if (auto* cd = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cd->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      add(vtkDataSet::SafeDownCast(it->GetCurrentDataObject()));
    }
  }
  else
  {
    add(vtkDataSet::SafeDownCast(data));
  }
}

void vtkCurvilinearSliceGeometry::DepthRange(const glm::dvec3& n, double& lo, double& hi) const
{
  lo = VTK_DOUBLE_MAX;
  hi = -VTK_DOUBLE_MAX;
  for (const Block& blk : this->List)
  {
    double l, h;
    curviflow::DepthRange(blk.Kernel(), n, l, h);
    lo = std::min(lo, l);
    hi = std::max(hi, h);
  }
}

curviflow::BoundarySliceStatistics vtkCurvilinearSliceGeometry::SliceBlock(Block& blk,
  const glm::dvec3& n, const std::vector<double>& planes, int subdivisionDepth,
  std::size_t planeTriangles)
{
  using namespace curviflow;
  BoundarySliceStatistics stats;
  if (blk.Boundary)
  {
    stats = blk.Boundary->SliceAll(n, planes, subdivisionDepth, blk.Slices, planeTriangles);
    for (SliceTriangles& t : blk.Slices)
    {
      WrapPeriodic(t, blk.Period);
    }
  }
  else
  {
    SliceHexahedra(blk.Hexahedra, n, planes, blk.Slices,
      blk.Skip.size() == blk.Hexahedra.size() ? blk.Skip.data() : nullptr);
  }
  return stats;
}
