// SPDX-License-Identifier: BSD-3-Clause
// Texture advection over a multi-block grid as one field (BlockHaloKernel, vtkTextureAdvection
// with BlocksAsOneField): an annulus O-grid in rotation, cut along its periodic angle into 2, 4
// and 8 blocks stored in different index orientations (reversed, transposed, permuted axes).
// After 30 steps that carry the dye through several blocks, every block's texture, mapped back
// to the whole grid's index space, equals the whole periodic annulus's texture (float
// round-off), for the semi-Lagrangian and the MacCormack scheme, the level set (its
// renormalisation passes through the halo too), continuous injection with fading and
// COORDINATES mode (the texture coordinates cross the interfaces); blocks advected alone
// differ by the dye that stops at the interfaces. The Lagrangian noise as one field shows at
// every texel the noise of its trace's origin, blocks away. The interface map's inverse is checked
// for all 48 orientations. VTK's two-block blunt fin: dye released in block 0 next to the interface
// arrives in block 1, and a P-Space rake line from one block into the other dyes both
// (skipped, 125, without ../shared/data).
#include "BlockAtlasKernel.h"
#include "BlockCoordinateKernel.h"
#include "BlockHaloKernel.h"
#include "CSpaceTestUtilities.h"
#include "CurviFlowAnnulusBlocks.h"
#include "CurviFlowFieldContract.h"
#include "LagrangianNoiseKernel.h"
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
using namespace cftest::annulus;

namespace
{
constexpr int Steps = 30;

/// The advection filter set up alike for the whole grid and the blocks (COORDINATES mode
/// for scheme -1).
void Configure(vtkTextureAdvection* adv, int scheme, bool inject)
{
  adv->SetInitialTexture(vtkTextureAdvection::INPUT_TEXTURE);
  if (scheme < 0)
  {
    adv->SetMode(vtkTextureAdvection::COORDINATES);
    scheme = vtkTextureAdvection::SEMI_LAGRANGIAN;
  }
  adv->SetNumberOfSteps(Steps);
  adv->SetTimeStep(0.15); // about 1.5 texels per step along the angle
  adv->SetScheme(scheme);
  // The dye re-injected where it started, fading as it travels (not for a level set).
  adv->SetContinuousInjection(inject);
  adv->SetAttenuation(inject && scheme != vtkTextureAdvection::LEVEL_SET ? 0.02 : 0.0);
}

/// The whole annulus's texture after the steps.
vtkSmartPointer<vtkImageData> WholeTexture(int scheme, bool inject)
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
  Configure(adv, scheme, inject);
  adv->Update();
  return vtkSmartPointer<vtkImageData>(adv->GetOutput());
}

/**
 * The annulus cut into @p n blocks along the angle (orientations cycling through
 * Orientations): the largest difference of a block texel from the whole annulus's texture at
 * the same node, with the blocks as one field (@p joined) or alone. -1 on failure.
 */
double BlocksAgainstWhole(
  int n, int scheme, bool inject, bool joined, vtkImageData* whole, int& halo)
{
  std::vector<Block> blocks;
  const vtkSmartPointer<vtkMultiBlockDataSet> mb = CutInto(n, blocks);
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputData(mb);
  cspace->Update();
  auto* images = vtkMultiBlockDataSet::SafeDownCast(cspace->GetOutputDataObject(0));
  const vtkSmartPointer<vtkMultiBlockDataSet> dye = BlockDye(images, blocks);
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputData(images);
  adv->SetInitialTextureData(dye);
  Configure(adv, scheme, inject);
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

/**
 * The atlas of the GPU exchange (BlockAtlasKernel): two blocks joined at A's imax face and B's
 * imin face with B's j reversed and B sampled finer (ghosts interpolate): packing round-trips,
 * and the exchange in atlas texels (ExchangeAtlas, the GPU pass's twin) refreshes the same
 * ghosts to the same values as ExchangeHalo.
 */
int CheckAtlasExchange()
{
  std::vector<HaloBlock> blocks(2);
  blocks[0].Texels = blocks[0].Nodes = blocks[1].Nodes = { { 5, 4, 3 } };
  blocks[1].Texels = { { 9, 7, 3 } };
  BlockInterface i;
  i.BlockA = 0;
  i.FaceA = 1;
  i.BlockB = 1;
  i.FaceB = 0;
  i.RangeA = { { 4, 0, 0, 4, 3, 2 } };
  i.RangeB = { { 0, 0, 0, 0, 3, 2 } };
  i.Transform = { { 1, -2, 3 } };
  i.OriginB = { { 0, 3, 0 } };
  const HaloPlan plan = BuildHaloPlan(blocks, { i }, 2);
  CF_CHECK(plan.Gathers[0].size() == 2 * 4 * 3 && plan.Gathers[1].size() == 2 * 7 * 3);
  // The fewest layers: side by side along j (11 x 11 x 3); along k it would take 6 layers.
  const BlockAtlas chosen = LayOutBlockAtlas(plan, 2048);
  CF_CHECK(chosen.StackAxis == 1 && chosen.Dims == (std::array<int, 3>{ { 11, 11, 3 } }));
  CF_CHECK(LayOutBlockAtlas(plan, 10).StackAxis == -1); // no stacking fits 10 texels
  // The coordinate exchange's affine maps (the GPU's) are MapTexelPosition's, beyond the patch
  // too; the gather table names every ghost's frame.
  const std::vector<AffineTexelMap> maps = CoordinateFrameMaps(plan, blocks);
  CF_CHECK(maps.size() == plan.Sides.size());
  double mapWorst = 0.0;
  for (std::size_t f = 0; f < maps.size(); ++f)
  {
    const BlockInterface back = InverseInterface(plan.Sides[f]);
    for (int q = 0; q < 20; ++q)
    {
      const std::array<double, 3> p = { { -3.0 + 0.7 * q, 8.5 - 0.45 * q, 0.1 * q } };
      const std::array<double, 3> m =
        MapTexelPosition(back, blocks[back.BlockA], blocks[back.BlockB], p);
      for (int r = 0; r < 3; ++r)
      {
        const float* row = maps[f].data() + 4 * r;
        mapWorst = std::max(
          mapWorst, std::abs(row[0] * p[0] + row[1] * p[1] + row[2] * p[2] + row[3] - m[r]));
      }
    }
  }
  const AtlasGathers table = AtlasGatherTable(chosen, plan, 5);
  int framed = 0;
  for (std::size_t b = 0; b < 2; ++b)
    for (const HaloGather& h : plan.Gathers[b])
      framed += table.Frame[std::size_t(chosen.AtlasIndex(b, h.Target))] == float(h.Frame + 1);
  std::cout << "coordinate maps of " << maps.size() << " frames: max difference from "
            << "MapTexelPosition " << mapWorst << "; " << framed << " ghosts framed" << std::endl;
  CF_CHECK(mapWorst <= 1e-5 && framed == int(plan.NumberOfGathers()));
  std::vector<std::vector<float>> ext(2);
  for (std::size_t b = 0; b < 2; ++b)
  {
    ext[b].resize(static_cast<std::size_t>(plan.Layouts[b].NumberOfTexels()));
    for (std::size_t t = 0; t < ext[b].size(); ++t)
      ext[b][t] = float(std::sin(0.37 * t + 1.3 * b));
  }
  std::vector<std::vector<float>> expected(ext);
  ExchangeHalo(plan, { expected[0].data(), expected[1].data() });
  for (int axis = 0; axis < 3; ++axis)
  {
    const BlockAtlas atlas = StackBlocks(plan, axis);
    std::vector<float> packed(static_cast<std::size_t>(atlas.NumberOfTexels()), -1.0f);
    for (std::size_t b = 0; b < 2; ++b)
      PackBlock(atlas, b, ext[b].data(), 1, packed.data());
    std::vector<float> exchanged(packed.size());
    ExchangeAtlas(atlas, AtlasGatherTable(atlas, plan, 5), packed.data(), exchanged.data());
    double worst = 0.0;
    int changed = 0;
    for (std::size_t b = 0; b < 2; ++b)
    {
      std::vector<float> back(ext[b].size());
      UnpackBlock(atlas, b, exchanged.data(), 1, back.data());
      for (std::size_t t = 0; t < back.size(); ++t)
      {
        worst = std::max(worst, double(std::abs(back[t] - expected[b][t])));
        changed += back[t] != ext[b][t];
      }
    }
    std::cout << "atlas exchange, blocks side by side along axis " << axis << " (" << atlas.Dims[0]
              << " x " << atlas.Dims[1] << " x " << atlas.Dims[2] << "): " << changed
              << " ghosts refreshed, max difference from ExchangeHalo " << worst << std::endl;
    CF_CHECK(worst <= 1e-6 && changed == int(plan.NumberOfGathers()));
  }
  return EXIT_SUCCESS;
}

int CheckAnnulusBlocks()
{
  const char* names[] = { "coordinates", "semi-Lagrangian", "MacCormack", "level set" };
  const struct
  {
    int Scheme;
    bool Inject;
  } variants[] = { { -1, false }, { vtkTextureAdvection::SEMI_LAGRANGIAN, false },
    { vtkTextureAdvection::MACCORMACK, false }, { vtkTextureAdvection::LEVEL_SET, false },
    { vtkTextureAdvection::SEMI_LAGRANGIAN, true }, { vtkTextureAdvection::LEVEL_SET, true } };
  for (const auto& v : variants)
  {
    const int scheme = v.Scheme;
    const vtkSmartPointer<vtkImageData> whole = WholeTexture(scheme, v.Inject);
    for (const int n : { 2, 4, 8 })
    {
      if ((scheme > vtkTextureAdvection::SEMI_LAGRANGIAN || v.Inject) && n != 4)
        continue;
      int halo = 0, none = 0;
      const double joined = BlocksAgainstWhole(n, scheme, v.Inject, true, whole, halo);
      const double alone = BlocksAgainstWhole(n, scheme, v.Inject, false, whole, none);
      std::cout << names[scheme + 1] << (v.Inject ? " with continuous injection" : "")
                << (v.Inject && scheme != vtkTextureAdvection::LEVEL_SET ? " and fading" : "")
                << ", " << n << " blocks: max difference from the whole annulus " << joined
                << " as one field (halo " << halo << " texels), " << alone << " advected alone"
                << std::endl;
      // Coordinates (up to 64 texels) carry float round-off of 4e-6 per pass; times the dye
      // box's slope of one per texel.
      CF_CHECK(joined >= 0.0 && joined <= (scheme < 0 ? 1e-4 : 1e-5));
      CF_CHECK(halo >= 2 && none == 0);
      CF_CHECK(alone > 0.3); // the dye stops at the interfaces
    }
  }
  return EXIT_SUCCESS;
}

/**
 * Lagrangian noise across the interfaces. The C-Space speed along the annulus's angle is
 * uniform (rigid rotation), so a time step that turns it by exactly Turn angle nodes in Steps
 * steps puts every trace's origin on the node Turn nodes upstream, in whichever block holds
 * it; with a reset period of 64 neither coordinate set resets within the steps. As one field
 * every texel shows the noise hashed from its origin's index over all blocks (either block's
 * where the origin is an interface node); advected alone the texels whose origin lies in
 * another block show their own fresh noise instead.
 */
int CheckBlockLagrangianNoise()
{
  constexpr int Turn = 20, Period = 64;
  for (const int n : { 4, 8 })
  {
    std::vector<Block> blocks;
    const vtkSmartPointer<vtkMultiBlockDataSet> mb = CutInto(n, blocks);
    vtkNew<vtkCToCSpaceResample> cspace;
    cspace->SetInputData(mb);
    cspace->Update();
    auto* images = vtkMultiBlockDataSet::SafeDownCast(cspace->GetOutputDataObject(0));
    // Block 0 is stored as the whole grid is (angle along j): its angular speed in nodes.
    auto* first = vtkImageData::SafeDownCast(images->GetBlock(0));
    vtkDataArray* u = first->GetPointData()->GetArray(names::CSpaceVelocity);
    const double speed = u->GetComponent(u->GetNumberOfTuples() / 2, 1) * first->GetDimensions()[1];
    CF_CHECK(std::abs(u->GetComponent(0, 1) * first->GetDimensions()[1] - speed) < 1e-5 * speed);
    std::vector<std::int64_t> offsets(1, 0);
    for (const Block& b : blocks)
    {
      const std::array<int, 3> d = b.Dims();
      offsets.push_back(offsets.back() + std::int64_t(d[0]) * d[1] * d[2]);
    }
    for (const bool joined : { true, false })
    {
      vtkNew<vtkTextureAdvection> adv;
      adv->SetInputData(images);
      adv->SetMode(vtkTextureAdvection::COORDINATES);
      adv->SetNoiseResetInterval(Period);
      adv->SetNumberOfSteps(Steps);
      adv->SetTimeStep(Turn / (Steps * speed));
      adv->SetBlocksAsOneField(joined);
      adv->Update();
      auto* out = vtkMultiBlockDataSet::SafeDownCast(adv->GetOutputDataObject(0));
      NoiseSchedule schedule;
      schedule.Period = Period;
      schedule.Seed = static_cast<std::uint64_t>(adv->GetSeed());
      double w[3];
      schedule.BlendWeights(Steps, w);
      auto expected = [&](std::int64_t id)
      {
        const double v =
          w[0] * (schedule.Noise(id, 0, 0) - 0.5) + w[1] * (schedule.Noise(id, 1, 0) - 0.5);
        return std::min(std::max(0.5 + w[2] * v, 0.0), 1.0);
      };
      vtkIdType texels = 0, matched = 0;
      for (int b = 0; b < n; ++b)
      {
        vtkDataArray* t =
          vtkImageData::SafeDownCast(out->GetBlock(b))->GetPointData()->GetArray(names::Texture);
        const std::array<int, 3> d = blocks[b].Dims();
        for (vtkIdType id = 0; id < t->GetNumberOfTuples(); ++id, ++texels)
        {
          const std::array<int, 3> l{ { int(id % d[0]), int((id / d[0]) % d[1]),
            int(id / (vtkIdType(d[0]) * d[1])) } };
          std::array<int, 3> origin = blocks[b].Whole(l);
          origin[1] = (origin[1] - Turn + 2 * (AngleNodes - 1)) % (AngleNodes - 1);
          bool found = false;
          for (int c = 0; c < n && !found; ++c) // every block that holds the origin node
          {
            const std::array<int, 3> dc = blocks[c].Dims();
            for (vtkIdType q = 0; q < vtkIdType(dc[0]) * dc[1] * dc[2] && !found; ++q)
            {
              std::array<int, 3> g = blocks[c].Whole({ { int(q % dc[0]), int((q / dc[0]) % dc[1]),
                int(q / (vtkIdType(dc[0]) * dc[1])) } });
              g[1] %= AngleNodes - 1;
              found = g == origin && std::abs(t->GetTuple1(id) - expected(offsets[c] + q)) < 1e-6;
            }
          }
          matched += found ? 1 : 0;
        }
      }
      std::cout << "Lagrangian noise, " << n << " blocks "
                << (joined ? "as one field" : "advected alone") << ": " << matched << " of "
                << texels << " texels show their origin's noise " << Turn << " angle nodes upstream"
                << std::endl;
      CF_CHECK(joined ? matched == texels : matched < texels / 2);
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
  if (CheckInverseInterfaces() != EXIT_SUCCESS || CheckAtlasExchange() != EXIT_SUCCESS ||
    CheckAnnulusBlocks() != EXIT_SUCCESS || CheckBlockLagrangianNoise() != EXIT_SUCCESS)
    return EXIT_FAILURE;
  return CheckTwoBlockBluntFin();
}
