// SPDX-License-Identifier: BSD-3-Clause
// Block-to-block interfaces found from the geometry (BlockConnectivityKernel): a box cut in two
// with the second block in each of the 48 index orientations (signed axis permutations), an
// annulus O-grid cut into 4 blocks along its periodic angle (4 interfaces, the wrap-around one
// included, one block reversed and transposed), a face split between two neighbours, a 2:1
// refined neighbour (touching, not matching: rejected), blocks meeting along an edge only (no
// interface); vtkCToCSpaceResample's field data of the interfaces on a multiblock, and its
// C-Space velocity of the 4-block annulus equal to the whole periodic annulus's (central
// differences across the interfaces).
#include "BlockConnectivityKernel.h"
#include "CSpaceTestUtilities.h"
#include "CurviFlowFieldContract.h"
#include "vtkCToCSpaceResample.h"

#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

using namespace curviflow;

namespace
{
using Map = std::function<std::array<double, 3>(int, int, int)>;
std::array<double, 3> Box(double i, double j, double k);

/// A block's points over its own dims: node (i, j, k) at @p place(i, j, k).
std::vector<double> Points(const std::array<int, 3>& d, const Map& place)
{
  std::vector<double> p;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
      {
        const auto x = place(i, j, k);
        p.insert(p.end(), x.begin(), x.end());
      }
  return p;
}

/// A global box of nodes on the unit spacing, slightly sheared (an affine grid).
std::array<double, 3> Box(double i, double j, double k)
{
  return { { i + 0.3 * j, j + 0.1 * k, k + 0.2 * i } };
}

/// The 48 signed permutations of 3 axes: perm[b] is the global axis of B's axis b.
std::vector<std::pair<std::array<int, 3>, std::array<int, 3>>> Orientations()
{
  std::vector<std::pair<std::array<int, 3>, std::array<int, 3>>> all;
  std::array<int, 3> perm = { { 0, 1, 2 } };
  do
  {
    for (int s = 0; s < 8; ++s)
      all.push_back({ perm, { { (s & 1) ? -1 : 1, (s & 2) ? -1 : 1, (s & 4) ? -1 : 1 } } });
  } while (std::next_permutation(perm.begin(), perm.end()));
  return all;
}

int CheckOrientations()
{
  // Global box 9 x 7 x 5; A: i in [0, 4]; B: i in [4, 8], in its own orientation.
  const std::array<int, 3> dA = { { 5, 7, 5 } }, g = { { 5, 7, 5 } };
  const std::vector<double> pa = Points(dA, [](int i, int j, int k) { return Box(i, j, k); });
  for (const auto& o : Orientations())
  {
    const auto& perm = o.first;
    const auto& sign = o.second;
    std::array<int, 3> dB;
    for (int b = 0; b < 3; ++b)
      dB[b] = g[perm[b]];
    auto global = [&](int i, int j, int k)
    {
      const int ijk[3] = { i, j, k };
      std::array<int, 3> x;
      for (int b = 0; b < 3; ++b)
        x[perm[b]] = sign[b] > 0 ? ijk[b] : dB[b] - 1 - ijk[b];
      x[0] += 4;
      return x;
    };
    const std::vector<double> pb = Points(dB,
      [&](int i, int j, int k)
      {
        const auto x = global(i, j, k);
        return Box(x[0], x[1], x[2]);
      });
    ConnectivityReport r;
    const auto found = FindBlockInterfaces({ { dA, pa.data() }, { dB, pb.data() } }, 1e-9, &r);
    CF_CHECK_MSG(found.size() == 1, found.size() << " interfaces");
    const BlockInterface& f = found[0];
    CF_CHECK(f.BlockA == 0 && f.BlockB == 1 && f.FaceA == 1 && f.Nodes == 7 * 5);
    CF_CHECK(f.RangeA == (std::array<int, 6>{ { 4, 0, 0, 4, 6, 4 } }));
    for (int a = 0; a < 3; ++a)
    {
      const int b = int(std::find(perm.begin(), perm.end(), a) - perm.begin());
      CF_CHECK_MSG(f.Transform[a] == sign[b] * (b + 1), "axis " << a);
    }
    // Every node of the patch maps onto the B node at the same global index.
    for (int k = 0; k < 5; ++k)
      for (int j = 0; j < 7; ++j)
      {
        const auto q = f.MapToB({ { 4, j, k } });
        CF_CHECK(global(q[0], q[1], q[2]) == (std::array<int, 3>{ { 4, j, k } }));
      }
    CF_CHECK(r.RejectedContacts == 0 && r.UnmatchedFaces == 10);
  }
  std::cout << "box cut in two: the interface and its transform found in all 48 orientations"
            << std::endl;
  return EXIT_SUCCESS;
}

int CheckAnnulusResample(const std::vector<std::vector<double>>& pts,
  const std::vector<BlockNodes>& blocks, const std::vector<BlockInterface>& found,
  const std::function<std::array<double, 3>(int, int, int)>& at);

int CheckAnnulus()
{
  // r in [0.5, 2] (9 nodes), theta all round (33 nodes, the last on the first), z (3 nodes),
  // cut into 4 blocks of 9 angles; block 2 is stored with i reversed and j, k swapped.
  const double pi = std::acos(-1.0);
  auto at = [&](int i, int j, int k)
  {
    const double r = 0.5 + 1.5 * i / 8.0, t = 2.0 * pi * j / 32.0;
    return std::array<double, 3>{ { r * std::cos(t), r * std::sin(t), 0.5 * k } };
  };
  std::vector<std::vector<double>> pts;
  std::vector<BlockNodes> blocks;
  for (int b = 0; b < 4; ++b)
  {
    const bool odd = b == 2;
    const std::array<int, 3> d =
      odd ? std::array<int, 3>{ { 9, 3, 9 } } : std::array<int, 3>{ { 9, 9, 3 } };
    pts.push_back(Points(
      d, [&](int i, int j, int k) { return odd ? at(8 - i, 8 * b + k, j) : at(i, 8 * b + j, k); }));
    blocks.push_back({ d, nullptr });
  }
  for (int b = 0; b < 4; ++b)
    blocks[b].Points = pts[b].data();
  ConnectivityReport r;
  const auto found = FindBlockInterfaces(blocks, 1e-9, &r);
  CF_CHECK_MSG(found.size() == 4, found.size() << " interfaces");
  int wrap = 0;
  for (const BlockInterface& f : found)
  {
    CF_CHECK(f.Nodes == 27);
    wrap += f.BlockA == 0 && f.BlockB == 3 && f.FaceA == 2 && f.FaceB == 3;
    // Each mapped node coincides with its partner.
    for (int k = f.RangeA[2]; k <= f.RangeA[5]; ++k)
      for (int j = f.RangeA[1]; j <= f.RangeA[4]; ++j)
        for (int i = f.RangeA[0]; i <= f.RangeA[3]; ++i)
        {
          const auto q = f.MapToB({ { i, j, k } });
          const auto& dA = blocks[f.BlockA].Dims;
          const auto& dB = blocks[f.BlockB].Dims;
          const double* x = blocks[f.BlockA].Points + 3 * (i + dA[0] * (j + dA[1] * k));
          const double* y = blocks[f.BlockB].Points + 3 * (q[0] + dB[0] * (q[1] + dB[1] * q[2]));
          CF_CHECK(std::abs(x[0] - y[0]) + std::abs(x[1] - y[1]) + std::abs(x[2] - y[2]) < 1e-12);
        }
  }
  CF_CHECK(wrap == 1);
  CF_CHECK(r.RejectedContacts == 0 && r.UnmatchedFaces == 4 * 6 - 8);

  std::cout << "annulus in 4 blocks: 4 interfaces (the wrap-around one included)" << std::endl;
  return CheckAnnulusResample(pts, blocks, found, at);
}

/**
 * The filter keeps its last interface search while the blocks are unchanged: executed again,
 * the output is the same; once a block has moved away (its points modified), its interfaces
 * are gone from the output (the search ran again), and moved back they return.
 */
int CheckConnectivityCache(vtkCToCSpaceResample* cspace, vtkMultiBlockDataSet* mb)
{
  auto interfaces = [&]
  {
    cspace->Modified();
    cspace->Update();
    return cspace->GetOutputDataObject(0)->GetFieldData()->GetArray(names::BlockInterfaces);
  };
  auto velocity = [&](int b)
  {
    auto* out = vtkMultiBlockDataSet::SafeDownCast(cspace->GetOutputDataObject(0));
    return vtkDataSet::SafeDownCast(out->GetBlock(b))
      ->GetPointData()
      ->GetArray(names::CSpaceVelocity);
  };
  vtkNew<vtkDoubleArray> before;
  before->DeepCopy(velocity(1));
  CF_CHECK(interfaces()->GetNumberOfTuples() == 4);
  for (vtkIdType t = 0; t < before->GetNumberOfValues(); ++t)
    CF_CHECK(velocity(1)->GetComponent(t / 3, t % 3) == before->GetValue(t));
  auto* block1 = vtkStructuredGrid::SafeDownCast(mb->GetBlock(1));
  vtkNew<vtkPoints> original;
  original->DeepCopy(block1->GetPoints());
  for (vtkIdType n = 0; n < block1->GetNumberOfPoints(); ++n)
  {
    double x[3];
    block1->GetPoints()->GetPoint(n, x);
    block1->GetPoints()->SetPoint(n, x[0] + 10.0, x[1], x[2]);
  }
  block1->GetPoints()->Modified();
  CF_CHECK(interfaces()->GetNumberOfTuples() == 2); // block 1's two interfaces gone
  block1->GetPoints()->DeepCopy(original);
  CF_CHECK(interfaces()->GetNumberOfTuples() == 4);
  for (vtkIdType t = 0; t < before->GetNumberOfValues(); ++t)
    CF_CHECK(velocity(1)->GetComponent(t / 3, t % 3) == before->GetValue(t));
  cspace->KeepWorkspaceOff(); // (no cache kept: the same output)
  CF_CHECK(interfaces()->GetNumberOfTuples() == 4);
  cspace->KeepWorkspaceOn();
  return EXIT_SUCCESS;
}

/**
 * The annulus's 4 blocks through vtkCToCSpaceResample: the interfaces in the output's field
 * data (as the kernel @p found them), and every node's C-Space velocity, in index units,
 * equal to the whole periodic annulus's (@p at: its node positions).
 */
int CheckAnnulusResample(const std::vector<std::vector<double>>& pts,
  const std::vector<BlockNodes>& blocks, const std::vector<BlockInterface>& found,
  const std::function<std::array<double, 3>(int, int, int)>& at)
{
  // The same blocks through vtkCToCSpaceResample: the interfaces on the output's field data.
  vtkNew<vtkMultiBlockDataSet> mb;
  for (int b = 0; b < 4; ++b)
  {
    vtkNew<vtkStructuredGrid> g;
    g->SetDimensions(blocks[b].Dims.data());
    vtkNew<vtkPoints> p;
    vtkNew<vtkDoubleArray> v;
    v->SetName("Velocity");
    v->SetNumberOfComponents(3);
    for (std::size_t n = 0; 3 * n < pts[b].size(); ++n)
    {
      p->InsertNextPoint(&pts[b][3 * n]);
      v->InsertNextTuple3(-pts[b][3 * n + 1], pts[b][3 * n], 0.0);
    }
    g->SetPoints(p);
    g->GetPointData()->SetVectors(v);
    mb->SetBlock(b, g);
  }
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputData(mb);
  cspace->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  cspace->Update();
  vtkFieldData* fd = cspace->GetOutputDataObject(0)->GetFieldData();
  vtkDataArray* table = fd->GetArray(names::BlockInterfaces);
  CF_CHECK(table && table->GetNumberOfTuples() == 4 && table->GetNumberOfComponents() == 22);
  CF_CHECK(fd->GetArray(names::InterfaceNodes)->GetTuple1(0) == 4 * 27);
  CF_CHECK(fd->GetArray(names::UnmatchedBlockFaces)->GetTuple1(0) == 16);
  CF_CHECK(fd->GetArray(names::RejectedBlockContacts)->GetTuple1(0) == 0);
  for (int t = 0; t < 4; ++t)
  {
    const BlockInterface& f = found[t];
    const int head[4] = { f.BlockA, f.FaceA, f.BlockB, f.FaceB };
    for (int c = 0; c < 4; ++c)
      CF_CHECK(table->GetComponent(t, c) == head[c]);
    for (int c = 0; c < 3; ++c)
      CF_CHECK(table->GetComponent(t, 16 + c) == f.Transform[c]);
  }
  // The C-Space velocity of every node, in index units, equals the whole periodic annulus's:
  // across the interfaces the Jacobian takes the neighbour's nodes (central differences), as
  // inside one grid. Block 2's axes are (reversed i, k, j) of the whole grid's.
  vtkNew<vtkStructuredGrid> whole;
  whole->SetDimensions(9, 33, 3);
  vtkNew<vtkPoints> wp;
  vtkNew<vtkDoubleArray> wv;
  wv->SetName("Velocity");
  wv->SetNumberOfComponents(3);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 33; ++j)
      for (int i = 0; i < 9; ++i)
      {
        const auto x = at(i, j, k);
        wp->InsertNextPoint(x.data());
        wv->InsertNextTuple3(-x[1], x[0], 0.0);
      }
  whole->SetPoints(wp);
  whole->GetPointData()->SetVectors(wv);
  vtkNew<vtkCToCSpaceResample> single;
  single->SetInputData(whole);
  single->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  single->Update();
  auto indexVelocity =
    [](vtkDataObject* image, const std::array<int, 3>& d, const std::array<int, 3>& ijk)
  {
    auto* u = vtkDataSet::SafeDownCast(image)->GetPointData()->GetArray(names::CSpaceVelocity);
    auto* scale = image->GetFieldData()->GetArray(names::TextureVelocityScale);
    std::array<double, 3> r;
    for (int c = 0; c < 3; ++c)
    {
      const double sc = scale->GetComponent(0, c);
      r[c] = sc != 0.0 ? u->GetComponent(ijk[0] + d[0] * (ijk[1] + d[1] * ijk[2]), c) / sc : 0.0;
    }
    return r;
  };
  auto* out = vtkMultiBlockDataSet::SafeDownCast(cspace->GetOutputDataObject(0));
  double worst = 0.0, largest = 0.0;
  for (int b = 0; b < 4; ++b)
  {
    const auto& d = blocks[b].Dims;
    for (int k = 0; k < d[2]; ++k)
      for (int j = 0; j < d[1]; ++j)
        for (int i = 0; i < d[0]; ++i)
        {
          const auto ub = indexVelocity(out->GetBlock(b), d, { { i, j, k } });
          const bool odd = b == 2;
          const std::array<int, 3> g = odd ? std::array<int, 3>{ { 8 - i, 8 * b + k, j } }
                                           : std::array<int, 3>{ { i, 8 * b + j, k } };
          const auto uw = indexVelocity(single->GetOutputDataObject(0), { { 9, 33, 3 } }, g);
          const std::array<double, 3> expected =
            odd ? std::array<double, 3>{ { -uw[0], uw[2], uw[1] } } : uw;
          for (int c = 0; c < 3; ++c)
          {
            worst = std::max(worst, std::abs(ub[c] - expected[c]));
            largest = std::max(largest, std::abs(uw[c]));
          }
        }
  }
  std::cout << "C-Space velocity of the 4 blocks against the whole annulus: max difference "
            << worst / largest << " (relative)" << std::endl;
  CF_CHECK(largest > 0.0 && worst <= 1e-12 * largest);
  return CheckConnectivityCache(cspace, mb);
}

int CheckSplitRefinedAndEdge()
{
  // A (5 x 7 x 3) with two neighbours on its i-max face: j in [0, 3] and j in [3, 6].
  const std::array<int, 3> dA = { { 5, 7, 3 } }, dB = { { 4, 4, 3 } };
  const auto pa = Points(dA, [](int i, int j, int k) { return Box(i, j, k); });
  const auto pb = Points(dB, [](int i, int j, int k) { return Box(4 + i, j, k); });
  const auto pc = Points(dB, [](int i, int j, int k) { return Box(4 + i, 3 + j, k); });
  ConnectivityReport r;
  auto found =
    FindBlockInterfaces({ { dA, pa.data() }, { dB, pb.data() }, { dB, pc.data() } }, 1e-9, &r);
  CF_CHECK_MSG(found.size() == 3, found.size() << " interfaces"); // A-B, A-C, B-C (j faces)
  int onA = 0;
  for (const auto& f : found)
    onA += f.BlockA == 0 && f.FaceA == 1 && f.Nodes == 4 * 3;
  CF_CHECK(onA == 2);

  // A 2:1 refined neighbour along j: its nodes meet every other one of A's.
  const std::array<int, 3> dR = { { 4, 13, 3 } };
  const auto pr = Points(dR, [](int i, int j, int k) { return Box(4 + i, 0.5 * j, k); });
  found = FindBlockInterfaces({ { dA, pa.data() }, { dR, pr.data() } }, 1e-9, &r);
  CF_CHECK(found.empty() && r.RejectedContacts == 1);

  // Along an edge only.
  const auto pe = Points(dB, [](int i, int j, int k) { return Box(4 + i, 6 + j, k); });
  const auto pf = Points(dB, [](int i, int j, int k) { return Box(7 + i, 9 + j, k); });
  found = FindBlockInterfaces({ { dB, pe.data() }, { dB, pf.data() } }, 1e-9, &r);
  CF_CHECK(found.empty() && r.RejectedContacts == 0 && r.UnmatchedFaces == 12);
  std::cout << "a split face, a refined neighbour (rejected), an edge contact (none)" << std::endl;
  return EXIT_SUCCESS;
}
} // namespace

int TestBlockConnectivity(int, char*[])
{
  if (CheckOrientations() != EXIT_SUCCESS || CheckAnnulus() != EXIT_SUCCESS ||
    CheckSplitRefinedAndEdge() != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
