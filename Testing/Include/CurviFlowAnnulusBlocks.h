// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowAnnulusBlocks.h
 * @brief Tests' annulus O-grid in rotation (u = (-y, x)), whole or cut along its periodic
 * angle into blocks stored in different index orientations, with a dye box; shared by the
 * CPU and GPU halo tests.
 */
#ifndef CurviFlowAnnulusBlocks_h
#define CurviFlowAnnulusBlocks_h

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"

#include <array>
#include <cmath>
#include <functional>
#include <vector>

namespace cftest
{
namespace annulus
{
constexpr int RadialNodes = 9, AngleNodes = 65, AxialNodes = 3; // the whole annulus

/// Node (i, j, k) of the whole annulus: r in [0.5, 2], the angle all round (the last node on
/// the first), z in [0, 1].
inline std::array<double, 3> AnnulusPoint(int i, int j, int k)
{
  const double pi = std::acos(-1.0);
  const double r = 0.5 + 1.5 * i / (RadialNodes - 1.0), t = 2.0 * pi * j / (AngleNodes - 1.0);
  return { { r * std::cos(t), r * std::sin(t), 0.5 * k } };
}

/// How a block stores its part of the whole grid: local axis a runs along whole axis Axis[a],
/// backwards when Reverse[a].
struct Storage
{
  std::array<int, 3> Axis;
  std::array<bool, 3> Reverse;
};

const Storage Orientations[4] = { { { { 0, 1, 2 } }, { { false, false, false } } },
  { { { 0, 1, 2 } }, { { true, false, false } } }, { { { 0, 2, 1 } }, { { false, false, true } } },
  { { { 1, 2, 0 } }, { { false, true, false } } } };

/// One block: whole-grid node ranges lo..hi (inclusive) stored as @p s.
struct Block
{
  std::array<int, 3> Lo, Hi;
  Storage S;
  std::array<int, 3> Dims() const
  {
    std::array<int, 3> d;
    for (int a = 0; a < 3; ++a)
      d[a] = this->Hi[this->S.Axis[a]] - this->Lo[this->S.Axis[a]] + 1;
    return d;
  }
  /// The whole grid's node of local node @p l.
  std::array<int, 3> Whole(const std::array<int, 3>& l) const
  {
    std::array<int, 3> g = this->Lo;
    const std::array<int, 3> d = this->Dims();
    for (int a = 0; a < 3; ++a)
      g[this->S.Axis[a]] =
        this->Lo[this->S.Axis[a]] + (this->S.Reverse[a] ? d[a] - 1 - l[a] : l[a]);
    return g;
  }
};

/// A grid over @p d nodes at the whole annulus's nodes @p whole(local), rotating (u = -y, x).
inline vtkSmartPointer<vtkStructuredGrid> MakeGrid(const std::array<int, 3>& d,
  const std::function<std::array<int, 3>(const std::array<int, 3>&)>& whole)
{
  auto g = vtkSmartPointer<vtkStructuredGrid>::New();
  g->SetDimensions(d.data());
  vtkNew<vtkPoints> p;
  vtkNew<vtkDoubleArray> v;
  v->SetName("Velocity");
  v->SetNumberOfComponents(3);
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
      {
        const std::array<int, 3> w = whole({ { i, j, k } });
        const auto x = AnnulusPoint(w[0], w[1], w[2]);
        p->InsertNextPoint(x.data());
        v->InsertNextTuple3(-x[1], x[0], 0.0);
      }
  g->SetPoints(p);
  g->GetPointData()->SetVectors(v);
  return g;
}

/// The initial dye at a whole-grid node: a box of angles and radii.
inline float InitialDye(const std::array<int, 3>& g)
{
  return (g[0] >= 2 && g[0] <= 6 && g[1] >= 3 && g[1] <= 12) ? 1.0f : 0.0f;
}

/// An image on @p cspace's geometry whose scalars are InitialDye at @p whole(local).
inline vtkSmartPointer<vtkImageData> DyeImage(
  vtkImageData* cspace, const std::function<std::array<int, 3>(const std::array<int, 3>&)>& whole)
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->CopyStructure(cspace);
  int d[3];
  cspace->GetDimensions(d);
  vtkNew<vtkFloatArray> s;
  s->SetNumberOfTuples(vtkIdType(d[0]) * d[1] * d[2]);
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
        s->SetValue((vtkIdType(k) * d[1] + j) * d[0] + i, InitialDye(whole({ { i, j, k } })));
  img->GetPointData()->SetScalars(s);
  return img;
}

/// The annulus cut into @p n blocks along the angle, orientations cycling through
/// Orientations: the grids (@p blocks says how each stores its part).
inline vtkSmartPointer<vtkMultiBlockDataSet> CutInto(int n, std::vector<Block>& blocks)
{
  auto mb = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  blocks.clear();
  const int span = (AngleNodes - 1) / n;
  for (int b = 0; b < n; ++b)
  {
    const Block blk{ { { 0, b * span, 0 } },
      { { RadialNodes - 1, (b + 1) * span, AxialNodes - 1 } }, Orientations[b % 4] };
    blocks.push_back(blk);
    mb->SetBlock(
      b, MakeGrid(blk.Dims(), [&](const std::array<int, 3>& l) { return blk.Whole(l); }));
  }
  return mb;
}

/// The initial dye of every block of @p images (C-Space images of CutInto's grids).
inline vtkSmartPointer<vtkMultiBlockDataSet> BlockDye(
  vtkMultiBlockDataSet* images, const std::vector<Block>& blocks)
{
  auto dye = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  for (std::size_t b = 0; b < blocks.size(); ++b)
    dye->SetBlock(static_cast<unsigned>(b),
      DyeImage(vtkImageData::SafeDownCast(images->GetBlock(static_cast<unsigned>(b))),
        [&](const std::array<int, 3>& l) { return blocks[b].Whole(l); }));
  return dye;
}
} // namespace annulus
} // namespace cftest

#endif
