// SPDX-License-Identifier: BSD-3-Clause
// vtkCToCSpaceResample on the real CFD data sets of ../shared/data (skipped when absent):
// blunt fin (degenerate fin/plate junction), combustor (two folded cells), LOX post
// (periodic seam, IBlank with negative fringe values) and the two-block blunt fin
// (multiblock output that agrees with the single-block blunt fin).
#include "CSpaceTestUtilities.h"
#include "vtkCToCSpaceResample.h"

#include "CurviFlowFieldContract.h"
#include "vtkFieldData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiBlockPLOT3DReader.h"
#include "vtkNew.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <vector>

namespace
{
vtkSmartPointer<vtkMultiBlockPLOT3DReader> Reader(
  const std::string& xyz, const std::string& q, bool multi = false)
{
  auto r = vtkSmartPointer<vtkMultiBlockPLOT3DReader>::New();
  r->SetXYZFileName(xyz.c_str());
  r->SetQFileName(q.c_str());
  if (multi)
  {
    r->AutoDetectFormatOff();
    r->BinaryFileOn();
    r->SetByteOrderToLittleEndian();
    r->MultiGridOn();
    r->HasByteCountOn();
    r->IBlankingOff();
    r->DoublePrecisionOn();
  }
  else
  {
    r->AutoDetectFormatOn();
  }
  r->SetVectorFunctionNumber(200); // velocity = momentum / density
  return r;
}

vtkImageData* Transform(vtkCToCSpaceResample* f, vtkAlgorithm* reader, vtkDataObject** in = nullptr)
{
  f->SetInputConnection(reader->GetOutputPort());
  f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  f->Update();
  auto mb = vtkMultiBlockDataSet::SafeDownCast(f->GetOutputDataObject(0));
  if (in)
  {
    *in = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0))->GetBlock(0);
  }
  return mb ? vtkImageData::SafeDownCast(mb->GetBlock(0)) : nullptr;
}

vtkIdType CountCellFlag(vtkImageData* img, int bit)
{
  vtkDataArray* flags = img->GetPointData()->GetArray("QualityFlags");
  vtkIdType n = 0;
  for (vtkIdType t = 0; t < flags->GetNumberOfTuples(); ++t)
    n += (int(flags->GetTuple1(t)) & bit) ? 1 : 0;
  return n;
}

void Report(const char* name, vtkImageData* img)
{
  std::cout << name << ": periodic " << cftest::PeriodicAxis(img, 0) << cftest::PeriodicAxis(img, 1)
            << cftest::PeriodicAxis(img, 2) << ", regularised nodes "
            << cftest::FieldCount(img, "RegularisedNodes") << ", degenerate cells "
            << cftest::FieldCount(img, "DegenerateCells") << ", folded cells "
            << cftest::FieldCount(img, "FoldedCells") << ", blanked nodes "
            << cftest::FieldCount(img, "BlankedNodes") << std::endl;
}

/// Blunt fin: 39 degenerate cells at the fin/plate junction, nothing else. @p grid gets
/// the P-Space grid.
int CheckBluntFin(vtkAlgorithm* reader, vtkCToCSpaceResample* f, vtkDataObject*& grid)
{
  vtkImageData* img = Transform(f, reader, &grid);
  CF_CHECK(img);
  Report("blunt fin", img);
  int dims[3];
  img->GetDimensions(dims);
  CF_CHECK(dims[0] == 40 && dims[1] == 32 && dims[2] == 32);
  CF_CHECK(cftest::AllFinite(img));
  CF_CHECK(cftest::FieldCount(img, "DegenerateCells") == 39);
  CF_CHECK(cftest::FieldCount(img, "FoldedCells") == 0);
  CF_CHECK(cftest::FieldCount(img, "BlankedNodes") == 0);
  CF_CHECK(cftest::FieldCount(img, "GridOrientation") == 1);
  CF_CHECK(
    cftest::PeriodicAxis(img, 0) + cftest::PeriodicAxis(img, 1) + cftest::PeriodicAxis(img, 2) ==
    0);
  // Texels == nodes; a texel belongs to cell floor(xi) (clamped to the last cell), so the 39
  // junction cells (i = 0..38, j = 0, k = 0) hold the 40 texels i = 0..39, j = 0, k = 0.
  CF_CHECK_MSG(CountCellFlag(img, 8) == 40, CountCellFlag(img, 8));
  CF_CHECK(img->GetPointData()->GetArray("ValidMask")->GetRange()[0] == 1.0);
  // The paper's texture size.
  f->PowerOfTwoOn();
  f->Update();
  vtkImageData::SafeDownCast(
    vtkMultiBlockDataSet::SafeDownCast(f->GetOutputDataObject(0))->GetBlock(0))
    ->GetDimensions(dims);
  CF_CHECK(dims[0] == 64 && dims[1] == 32 && dims[2] == 32);
  f->PowerOfTwoOff();
  return EXIT_SUCCESS;
}

/// Combustor: exactly the two folded cells (39,0,0) and (39,31,0).
int CheckCombustor(const std::string& dir)
{
  auto comb = Reader(dir + "/combustor/combxyz.bin", dir + "/combustor/combq.bin");
  vtkNew<vtkCToCSpaceResample> fc;
  vtkImageData* img = Transform(fc, comb);
  CF_CHECK(img);
  Report("combustor", img);
  CF_CHECK(cftest::AllFinite(img));
  CF_CHECK(cftest::FieldCount(img, "FoldedCells") == 2);
  CF_CHECK(cftest::FieldCount(img, "DegenerateCells") == 0);
  // Texel (39.5, 0.5, 0.5) lies in cell (39,0,0): oversample by 2 to land inside cells.
  fc->SetSamplingFactor(2.0);
  fc->Update();
  img = vtkImageData::SafeDownCast(
    vtkMultiBlockDataSet::SafeDownCast(fc->GetOutputDataObject(0))->GetBlock(0));
  int dims[3];
  img->GetDimensions(dims);
  vtkDataArray* flags = img->GetPointData()->GetArray("QualityFlags");
  auto at = [&](int i, int j, int k)
  { return int(flags->GetTuple1((vtkIdType(k) * dims[1] + j) * dims[0] + i)); };
  CF_CHECK(at(79, 1, 1) & 4);
  CF_CHECK(at(79, 63, 1) & 4);
  CF_CHECK(!(at(77, 1, 1) & 4) && !(at(79, 3, 1) & 4) && !(at(79, 1, 3) & 4));
  CF_CHECK(cftest::AllFinite(img));
  return EXIT_SUCCESS;
}

/// Across the LOX post's seam the differences wrap: the duplicated seam texels carry equal
/// velocity.
int CheckLOXSeam(vtkImageData* img)
{
  int dims[3];
  img->GetDimensions(dims);
  vtkDataArray* vel = img->GetPointData()->GetArray("CSpaceVelocity");
  double worst = 0.0, vmax = 0.0;
  for (int k = 0; k < dims[2]; ++k)
    for (int i = 0; i < dims[0]; ++i)
      for (int c = 0; c < 3; ++c)
      {
        const double a = vel->GetComponent((vtkIdType(k) * dims[1]) * dims[0] + i, c);
        const double b = vel->GetComponent((vtkIdType(k) * dims[1] + dims[1] - 1) * dims[0] + i, c);
        worst = std::max(worst, std::abs(a - b));
        vmax = std::max(vmax, std::abs(a));
      }
  std::cout << "LOX post seam: max difference " << worst << " of " << vmax << std::endl;
  CF_CHECK(worst <= 1e-6 * vmax);
  return EXIT_SUCCESS;
}

/// A hole (IBlank 0) punched into the LOX post grid @p loxGrid is honoured.
int CheckLOXHole(vtkDataObject* loxGrid)
{
  vtkNew<vtkStructuredGrid> holed;
  holed->DeepCopy(loxGrid);
  vtkDataArray* ib = holed->GetPointData()->GetArray("IBlank");
  const vtkIdType node = (vtkIdType(10) * 76 + 30) * 38 + 12;
  ib->SetTuple1(node, 0);
  vtkNew<vtkCToCSpaceResample> fh;
  fh->SetInputData(holed);
  fh->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  fh->Update();
  vtkImageData* out = vtkImageData::SafeDownCast(fh->GetOutputDataObject(0));
  CF_CHECK(cftest::FieldCount(out, "BlankedNodes") == 1);
  CF_CHECK(out->GetPointData()->GetArray("ValidMask")->GetTuple1(node) == 0.0);
  return EXIT_SUCCESS;
}

/// LOX post: periodic j seam, IBlank read, negative IBlank valid.
int CheckLOXPost(const std::string& dir)
{
  auto lox = Reader(dir + "/lox_post/postxyz.bin", dir + "/lox_post/postq.bin");
  vtkNew<vtkCToCSpaceResample> fl;
  vtkDataObject* loxGrid = nullptr;
  vtkImageData* img = Transform(fl, lox, &loxGrid);
  CF_CHECK(img);
  Report("LOX post", img);
  CF_CHECK(vtkDataSet::SafeDownCast(loxGrid)->GetPointData()->GetArray("IBlank"));
  CF_CHECK(cftest::PeriodicAxis(img, 0) == 0 && cftest::PeriodicAxis(img, 1) == 1 &&
    cftest::PeriodicAxis(img, 2) == 0);
  CF_CHECK(cftest::FieldCount(img, "BlankedNodes") == 0);
  CF_CHECK(img->GetPointData()->GetArray("ValidMask")->GetRange()[0] == 1.0);
  CF_CHECK(cftest::AllFinite(img));
  CF_CHECK(cftest::FieldCount(img, "FoldedCells") == 0);
  if (CheckLOXSeam(img) != EXIT_SUCCESS || CheckLOXHole(loxGrid) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}

/**
 * The relative differences (into @p rel) of the index velocity of block @p b of the
 * two-block blunt fin (@p blockImg of @p blockGrid) against the single-block one (@p full of
 * @p fullGrid), at the interior nodes with a uniform stride of 3 on both sides along every axis.
 */
int CompareBlock(int b, vtkImageData* blockImg, vtkStructuredGrid* blockGrid, vtkImageData* full,
  vtkStructuredGrid* fullGrid, std::vector<double>& rel)
{
  const int jk[12] = { 0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 30, 31 };
  const int iBlock[2][8] = { { 0, 3, 6, 9, 12, 15, 18, 20 }, { 20, 23, 26, 29, 32, 35, 38, 39 } };
  vtkDataArray* ub = blockImg->GetPointData()->GetArray("CSpaceVelocity");
  vtkDataArray* sb = blockImg->GetFieldData()->GetArray("TextureVelocityScale");
  vtkDataArray* uf = full->GetPointData()->GetArray("CSpaceVelocity");
  vtkDataArray* sf = full->GetFieldData()->GetArray("TextureVelocityScale");
  for (int c = 1; c <= 9; ++c)
    for (int bj = 1; bj <= 9; ++bj)
      for (int a = 1; a <= 5; ++a)
      {
        const vtkIdType nb = (vtkIdType(c) * 12 + bj) * 8 + a;
        const vtkIdType nf = (vtkIdType(jk[c]) * 32 + jk[bj]) * 40 + iBlock[b][a];
        double xb[3], xf[3];
        blockGrid->GetPoint(nb, xb);
        fullGrid->GetPoint(nf, xf);
        CF_CHECK(
          std::abs(xb[0] - xf[0]) + std::abs(xb[1] - xf[1]) + std::abs(xb[2] - xf[2]) < 1e-5);
        double d2 = 0.0, n2 = 0.0;
        for (int q = 0; q < 3; ++q)
        {
          // Index velocity of the subsampled grid, in full-grid index units (stride 3).
          const double sub = 3.0 * ub->GetComponent(nb, q) / sb->GetTuple1(q);
          const double ref = uf->GetComponent(nf, q) / sf->GetTuple1(q);
          d2 += (sub - ref) * (sub - ref);
          n2 += ref * ref;
        }
        if (n2 > 0.0)
          rel.push_back(std::sqrt(d2 / n2));
      }
  return EXIT_SUCCESS;
}

/// Two-block blunt fin: multiblock output; the blocks agree with the single-block fin (@p f
/// on @p bfGrid).
int CheckTwoBlockBluntFin(const std::string& dir, vtkCToCSpaceResample* f, vtkDataObject* bfGrid)
{
  auto multi = Reader(
    dir + "/bluntfin_multiblock/multi-bin.xyz", dir + "/bluntfin_multiblock/multi-bin.q", true);
  vtkNew<vtkCToCSpaceResample> fm;
  fm->SetInputConnection(multi->GetOutputPort());
  fm->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  fm->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  fm->Update();
  auto mbOut = vtkMultiBlockDataSet::SafeDownCast(fm->GetOutputDataObject(0));
  CF_CHECK(mbOut && mbOut->GetNumberOfBlocks() == 2);
  // Their interface: block 0's i-max face is block 1's i-min face, node for node (12 x 12).
  vtkDataArray* table = mbOut->GetFieldData()->GetArray(curviflow::names::BlockInterfaces);
  CF_CHECK(table && table->GetNumberOfTuples() == 1 && table->GetNumberOfComponents() == 22);
  const int expected[22] = { 0, 1, 1, 0, 7, 0, 0, 7, 11, 11, 0, 0, 0, 0, 11, 11, 1, 2, 3, 0, 0, 0 };
  for (int c = 0; c < 22; ++c)
    CF_CHECK_MSG(table->GetComponent(0, c) == expected[c], "component " << c);
  CF_CHECK(mbOut->GetFieldData()->GetArray(curviflow::names::InterfaceNodes)->GetTuple1(0) == 144);
  std::cout << "two-block blunt fin: the interface i-max(0) = i-min(1), 144 nodes" << std::endl;
  f->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  f->Update();
  vtkImageData* full = vtkImageData::SafeDownCast(
    vtkMultiBlockDataSet::SafeDownCast(f->GetOutputDataObject(0))->GetBlock(0));
  auto fullGrid = vtkStructuredGrid::SafeDownCast(bfGrid);
  std::vector<double> rel;
  for (int b = 0; b < 2; ++b)
  {
    auto blockImg = vtkImageData::SafeDownCast(mbOut->GetBlock(b));
    auto blockGrid = vtkStructuredGrid::SafeDownCast(
      vtkMultiBlockDataSet::SafeDownCast(multi->GetOutputDataObject(0))->GetBlock(b));
    CF_CHECK(blockImg && blockGrid);
    int dims[3];
    blockImg->GetDimensions(dims);
    CF_CHECK(dims[0] == 8 && dims[1] == 12 && dims[2] == 12);
    CF_CHECK(cftest::AllFinite(blockImg));
    if (CompareBlock(b, blockImg, blockGrid, full, fullGrid, rel) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
  }
  std::sort(rel.begin(), rel.end());
  const double median = rel[rel.size() / 2], p90 = rel[rel.size() * 9 / 10];
  std::cout << "two-block blunt fin vs single block (" << rel.size()
            << " interior nodes): median relative difference " << median << ", 90th percentile "
            << p90 << ", max " << rel.back() << std::endl;
  // Stated tolerance: the subsample differences the grid with a 3x coarser stencil, so its
  // Jacobian carries a truncation error of a few percent on this strongly clustered grid.
  CF_CHECK_MSG(median <= 0.08 && p90 <= 0.12 && rel.back() <= 0.25,
    "median " << median << " p90 " << p90 << " max " << rel.back());
  return EXIT_SUCCESS;
}
}

int TestCSpaceRealData(int, char*[])
{
  const std::string dir = cftest::DataDirectory();
  if (dir.empty())
  {
    std::cout << "shared/data not found: skipping the real-data checks." << std::endl;
    return 125; // ctest SKIP_RETURN_CODE
  }
  auto bf = Reader(dir + "/bluntfin/bluntfinxyz.bin", dir + "/bluntfin/bluntfinq.bin");
  vtkNew<vtkCToCSpaceResample> f;
  vtkDataObject* bfGrid = nullptr;
  if (CheckBluntFin(bf, f, bfGrid) != EXIT_SUCCESS || CheckCombustor(dir) != EXIT_SUCCESS ||
    CheckLOXPost(dir) != EXIT_SUCCESS || CheckTwoBlockBluntFin(dir, f, bfGrid) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
