// SPDX-License-Identifier: BSD-3-Clause
// Texture advection over a multi-block grid as one field (BlockHaloKernel, vtkTextureAdvection
// with BlocksAsOneField): an annulus O-grid in rotation, cut along its periodic angle into 2, 4
// and 8 blocks stored in different index orientations (reversed, transposed, permuted axes).
// After 30 steps that carry the dye through several blocks, every block's texture, mapped back
// to the whole grid's index space, equals the whole periodic annulus's texture (float
// round-off), for the semi-Lagrangian and the MacCormack scheme; blocks advected alone differ
// by the dye that stops at the interfaces. The interface map's inverse is checked for all 48
// orientations. VTK's two-block blunt fin: dye released in block 0 next to the interface
// arrives in block 1, and a P-Space rake line from one block into the other dyes both
// (skipped, 125, without ../shared/data).
#include "BlockHaloKernel.h"
#include "CSpaceTestUtilities.h"
#include "CurviFlowFieldContract.h"
#include "vtkCToCSpaceResample.h"
#include "vtkTextureAdvection.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <vector>

using namespace curviflow;

namespace
{
constexpr int RadialNodes = 9, AngleNodes = 65, AxialNodes = 3; // the whole annulus
constexpr int Steps = 30;

/// Node (i, j, k) of the whole annulus: r in [0.5, 2], the angle all round (the last node on
/// the first), z in [0, 1].
std::array<double, 3> AnnulusPoint(int i, int j, int k)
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
vtkSmartPointer<vtkStructuredGrid> MakeGrid(const std::array<int, 3>& d,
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
float InitialDye(const std::array<int, 3>& g)
{
  return (g[0] >= 2 && g[0] <= 6 && g[1] >= 3 && g[1] <= 12) ? 1.0f : 0.0f;
}

/// An image on @p cspace's geometry whose scalars are InitialDye at @p whole(local).
vtkSmartPointer<vtkImageData> DyeImage(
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

/// The advection filter set up alike for the whole grid and the blocks.
void Configure(vtkTextureAdvection* adv, int scheme)
{
  adv->SetInitialTexture(vtkTextureAdvection::INPUT_TEXTURE);
  adv->SetNumberOfSteps(Steps);
  adv->SetTimeStep(0.15); // about 1.5 texels per step along the angle
  adv->SetScheme(scheme);
}

/// The whole annulus's texture after the steps.
vtkSmartPointer<vtkImageData> WholeTexture(int scheme)
{
  auto grid = MakeGrid(
    { { RadialNodes, AngleNodes, AxialNodes } }, [](const std::array<int, 3>& l) { return l; });
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputData(grid);
  cspace->Update();
  auto* image = vtkImageData::SafeDownCast(cspace->GetOutputDataObject(0));
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputData(image);
  adv->SetInitialTextureData(DyeImage(image, [](const std::array<int, 3>& l) { return l; }));
  Configure(adv, scheme);
  adv->Update();
  return vtkSmartPointer<vtkImageData>(adv->GetOutput());
}

/**
 * The annulus cut into @p n blocks along the angle (orientations cycling through
 * Orientations): the largest difference of a block texel from the whole annulus's texture at
 * the same node, with the blocks as one field (@p joined) or alone. -1 on failure.
 */
double BlocksAgainstWhole(int n, int scheme, bool joined, vtkImageData* whole, int& halo)
{
  std::vector<Block> blocks;
  vtkNew<vtkMultiBlockDataSet> mb;
  const int span = (AngleNodes - 1) / n;
  for (int b = 0; b < n; ++b)
  {
    const Block blk{ { { 0, b * span, 0 } },
      { { RadialNodes - 1, (b + 1) * span, AxialNodes - 1 } }, Orientations[b % 4] };
    blocks.push_back(blk);
    mb->SetBlock(
      b, MakeGrid(blk.Dims(), [&](const std::array<int, 3>& l) { return blk.Whole(l); }));
  }
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputData(mb);
  cspace->Update();
  auto* images = vtkMultiBlockDataSet::SafeDownCast(cspace->GetOutputDataObject(0));
  vtkNew<vtkMultiBlockDataSet> dye;
  for (int b = 0; b < n; ++b)
    dye->SetBlock(b,
      DyeImage(vtkImageData::SafeDownCast(images->GetBlock(b)),
        [&](const std::array<int, 3>& l) { return blocks[b].Whole(l); }));
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputData(images);
  adv->SetInitialTextureData(dye);
  Configure(adv, scheme);
  adv->SetBlocksAsOneField(joined);
  adv->Update();
  halo = adv->GetLastHaloWidth();
  vtkDataArray* table = images->GetFieldData()->GetArray(names::BlockInterfaces);
  vtkDataArray* rejected = images->GetFieldData()->GetArray(names::RejectedBlockContacts);
  if (!table || table->GetNumberOfTuples() != n || !rejected || rejected->GetTuple1(0) != 0)
    return -1.0; // every cut is an interface, and the edges the halves share are not
  // Each interface side: the halo's layers over the 9 x 3 nodes of the cut.
  if (joined && adv->GetLastHaloTexels() != vtkIdType(2 * n * halo * RadialNodes * AxialNodes))
    return -1.0;
  auto* out = vtkMultiBlockDataSet::SafeDownCast(adv->GetOutputDataObject(0));
  if (!out || out->GetNumberOfBlocks() != unsigned(n))
    return -1.0;
  vtkDataArray* w = whole->GetPointData()->GetScalars();
  double worst = 0.0;
  for (int b = 0; b < n; ++b)
  {
    auto* img = vtkImageData::SafeDownCast(out->GetBlock(b));
    vtkDataArray* t = img ? img->GetPointData()->GetArray(names::Texture) : nullptr;
    if (!t)
      return -1.0;
    const std::array<int, 3> d = blocks[b].Dims();
    for (int k = 0; k < d[2]; ++k)
      for (int j = 0; j < d[1]; ++j)
        for (int i = 0; i < d[0]; ++i)
        {
          const std::array<int, 3> g = blocks[b].Whole({ { i, j, k } });
          const double expected =
            w->GetTuple1((vtkIdType(g[2]) * AngleNodes + g[1]) * RadialNodes + g[0]);
          worst = std::max(
            worst, std::abs(t->GetTuple1((vtkIdType(k) * d[1] + j) * d[0] + i) - expected));
        }
  }
  return worst;
}

int CheckInverseInterfaces()
{
  // Every signed permutation: the inverse maps B's patch back onto A's node by node.
  std::array<int, 3> perm = { { 0, 1, 2 } };
  int checked = 0;
  do
  {
    for (int s = 0; s < 8; ++s)
    {
      BlockInterface i;
      i.RangeA = { { 0, 2, 5, 0, 4, 9 } }; // a patch of A's imin face
      i.OriginB = { { 3, 1, 7 } };
      for (int a = 0; a < 3; ++a)
        i.Transform[a] = ((s >> a) & 1) ? -(perm[a] + 1) : perm[a] + 1;
      // B's patch: the box of A's patch corners mapped.
      const std::array<int, 3> c0 = i.MapToB({ { i.RangeA[0], i.RangeA[1], i.RangeA[2] } });
      const std::array<int, 3> c1 = i.MapToB({ { i.RangeA[3], i.RangeA[4], i.RangeA[5] } });
      for (int b = 0; b < 3; ++b)
      {
        i.RangeB[b] = std::min(c0[b], c1[b]);
        i.RangeB[3 + b] = std::max(c0[b], c1[b]);
      }
      const BlockInterface r = InverseInterface(i);
      for (int k = i.RangeA[2]; k <= i.RangeA[5]; ++k)
        for (int j = i.RangeA[1]; j <= i.RangeA[4]; ++j)
        {
          const std::array<int, 3> p = { { 0, j, k } };
          CF_CHECK(r.MapToB(i.MapToB(p)) == p);
        }
      ++checked;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  CF_CHECK(checked == 48);
  return EXIT_SUCCESS;
}

int CheckAnnulusBlocks()
{
  for (const int scheme :
    { int(vtkTextureAdvection::SEMI_LAGRANGIAN), int(vtkTextureAdvection::MACCORMACK) })
  {
    const vtkSmartPointer<vtkImageData> whole = WholeTexture(scheme);
    for (const int n : { 2, 4, 8 })
    {
      if (scheme == vtkTextureAdvection::MACCORMACK && n != 4)
        continue;
      int halo = 0, none = 0;
      const double joined = BlocksAgainstWhole(n, scheme, true, whole, halo);
      const double alone = BlocksAgainstWhole(n, scheme, false, whole, none);
      std::cout << (scheme ? "MacCormack" : "semi-Lagrangian") << ", " << n
                << " blocks: max difference from the whole annulus " << joined
                << " as one field (halo " << halo << " texels), " << alone << " advected alone"
                << std::endl;
      CF_CHECK(joined >= 0.0 && joined <= 1e-5);
      CF_CHECK(halo >= 2 && none == 0);
      CF_CHECK(alone > 0.3); // the dye stops at the interfaces
    }
  }
  return EXIT_SUCCESS;
}

/// A P-Space rake line from block 0 (x < -1) into block 1 (x > 0.5): seeds and dye in each.
int CheckRakeAcrossBlocks(vtkMultiBlockDataSet* grids, vtkMultiBlockDataSet* images)
{
  vtkNew<vtkPolyData> rake;
  vtkNew<vtkPoints> p;
  p->InsertNextPoint(-5.0, 3.0, 0.3);
  p->InsertNextPoint(6.0, 3.0, 0.3);
  rake->SetPoints(p);
  vtkNew<vtkCellArray> line;
  const vtkIdType ids[2] = { 0, 1 };
  line->InsertNextCell(2, ids);
  rake->SetLines(line);
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputData(images);
  adv->SetGridData(grids);
  adv->SetSeedData(rake);
  adv->SetInitialTexture(vtkTextureAdvection::DYE_SEEDS);
  adv->SetNumberOfSteps(0);
  adv->Update();
  auto* out = vtkMultiBlockDataSet::SafeDownCast(adv->GetOutputDataObject(0));
  CF_CHECK(out && out->GetNumberOfBlocks() == 2);
  for (int b = 0; b < 2; ++b)
  {
    auto* img = vtkImageData::SafeDownCast(out->GetBlock(b));
    vtkDataArray* located = img->GetFieldData()->GetArray(names::SeedsLocated);
    vtkDataArray* t = img->GetPointData()->GetArray(names::Texture);
    double dye = 0.0;
    for (vtkIdType v = 0; v < t->GetNumberOfTuples(); ++v)
      dye += t->GetTuple1(v);
    std::cout << "rake across the blocks: block " << b << " holds " << located->GetTuple1(0)
              << " of its 2 end points, dye " << dye << std::endl;
    // One end point each, and dye along the line: more than two spheres of radius 1 (7 texels).
    CF_CHECK(located->GetTuple1(0) == 1 && dye > 14.0);
  }
  return EXIT_SUCCESS;
}

/// VTK's two-block blunt fin: dye in block 0's texels next to the interface reaches block 1.
int CheckTwoBlockBluntFin()
{
  const std::string dir = cftest::DataDirectory();
  vtkSmartPointer<vtkMultiBlockDataSet> mb = cfdata::ReadPlot3DBlocks(
    dir + "/bluntfin_multiblock/multi-bin.xyz", dir + "/bluntfin_multiblock/multi-bin.q");
  if (dir.empty() || !mb || mb->GetNumberOfBlocks() != 2)
  {
    std::cout << "two-block blunt fin not found: skipped" << std::endl;
    return 125;
  }
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputData(mb);
  cspace->Update();
  auto* images = vtkMultiBlockDataSet::SafeDownCast(cspace->GetOutputDataObject(0));
  vtkDataArray* table = images->GetFieldData()->GetArray(names::BlockInterfaces);
  CF_CHECK(table && table->GetNumberOfTuples() == 1);
  // Dye over all of block 0, none in block 1: what block 1 holds afterwards crossed over.
  vtkNew<vtkMultiBlockDataSet> dye;
  for (int b = 0; b < 2; ++b)
  {
    auto* img = vtkImageData::SafeDownCast(images->GetBlock(b));
    dye->SetBlock(b,
      DyeImage(img,
        [b](const std::array<int, 3>&) {
          return std::array<int, 3>{ { b == 0 ? 4 : 0, 5, 0 } };
        }));
  }
  double crossed[2] = { 0.0, 0.0 };
  for (const bool joined : { true, false })
  {
    vtkNew<vtkTextureAdvection> adv;
    adv->SetInputData(images);
    adv->SetInitialTextureData(dye);
    adv->SetInitialTexture(vtkTextureAdvection::INPUT_TEXTURE);
    adv->SetNumberOfSteps(20);
    adv->SetBlocksAsOneField(joined);
    adv->Update();
    auto* out = vtkMultiBlockDataSet::SafeDownCast(adv->GetOutputDataObject(0));
    vtkDataArray* t =
      vtkImageData::SafeDownCast(out->GetBlock(1))->GetPointData()->GetArray(names::Texture);
    for (vtkIdType v = 0; v < t->GetNumberOfTuples(); ++v)
      crossed[joined ? 0 : 1] += t->GetTuple1(v);
  }
  std::cout << "two-block blunt fin: dye in block 1 after 20 steps " << crossed[0]
            << " as one field, " << crossed[1] << " advected alone" << std::endl;
  CF_CHECK(crossed[0] > 5.0 && crossed[1] == 0.0);
  return CheckRakeAcrossBlocks(mb, images);
}
} // namespace

int TestBlockHalo(int, char*[])
{
  if (CheckInverseInterfaces() != EXIT_SUCCESS || CheckAnnulusBlocks() != EXIT_SUCCESS)
    return EXIT_FAILURE;
  return CheckTwoBlockBluntFin();
}
