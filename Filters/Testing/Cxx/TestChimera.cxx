// SPDX-License-Identifier: BSD-3-Clause
// Overlapping (Chimera) blocks: a box cut into two blocks that overlap by 3.5 cells with
// nodes that do not match (block 1 is offset by half a cell), in a uniform flow along x.
// Block 1's two upstream node layers are fringe nodes (IBlank -1: donor block 1, counted
// from 1, i.e. block 0). The resample finds every fringe node's donor (the donor position
// exact to 1e-9), and the advection carries a linear texture from block 0 into block 1: after
// 10 steps block 1 holds the whole box's texture at its own nodes (float round-off; a linear
// texture is transported exactly by trilinear lookups in a uniform flow), where advected
// alone its upstream part holds the inflow value. A fringe node outside every other block is
// an orphan: counted and warned. The GPU exchange gathers the same fringe texels
// (TestGPUBlockHalo).
#include "CurviFlowChimeraBlocks.h"
#include "CurviFlowFieldContract.h"
#include "CurviFlowTestMacros.h"
#include "vtkCToCSpaceResample.h"
#include "vtkTextureAdvection.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace curviflow;
using namespace cftest::chimera;

namespace
{
/// Largest difference of block 1's texture from the transported linear texture, as one field
/// or alone; -1 on failure.
double BlockOneError(vtkMultiBlockDataSet* grids, vtkMultiBlockDataSet* images, bool joined)
{
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputData(images);
  adv->SetInitialTextureData(LinearTextures(grids, images));
  adv->SetInitialTexture(vtkTextureAdvection::INPUT_TEXTURE);
  adv->SetNumberOfSteps(Steps);
  adv->SetTimeStep(TimeStep);
  adv->SetBlocksAsOneField(joined);
  adv->Update();
  auto* out = vtkMultiBlockDataSet::SafeDownCast(adv->GetOutputDataObject(0));
  auto* grid = vtkStructuredGrid::SafeDownCast(grids->GetBlock(1));
  vtkDataArray* t = out
    ? vtkImageData::SafeDownCast(out->GetBlock(1))->GetPointData()->GetArray(names::Texture)
    : nullptr;
  if (!t || t->GetNumberOfTuples() != grid->GetNumberOfPoints())
    return -1.0;
  double worst = 0.0;
  for (vtkIdType n = 0; n < t->GetNumberOfTuples(); ++n)
    worst = std::max(worst, std::abs(t->GetTuple1(n) - Texture(grid->GetPoint(n)[0] - Travel)));
  return worst;
}
} // namespace

int TestChimera(int, char*[])
{
  const vtkSmartPointer<vtkMultiBlockDataSet> grids = OverlappingBlocks();
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputData(grids);
  cspace->Update();
  auto* images = vtkMultiBlockDataSet::SafeDownCast(cspace->GetOutputDataObject(0));
  vtkFieldData* fd = images->GetFieldData();
  vtkDataArray* donors = fd->GetArray(names::ChimeraDonors);
  CF_CHECK(donors && donors->GetNumberOfComponents() == 6);
  const vtkIdType fringe = 2 * NodesY * NodesZ;
  double worstXi = 0.0;
  for (vtkIdType r = 0; r < donors->GetNumberOfTuples(); ++r)
  {
    double d[6];
    donors->GetTuple(r, d);
    const vtkIdType node = vtkIdType(d[1]);
    const int i = int(node % 11), j = int((node / 11) % NodesY), k = int(node / (11 * NodesY));
    CF_CHECK(d[0] == 1.0 && d[2] == 0.0 && i < 2);
    worstXi =
      std::max({ worstXi, std::abs(d[3] - (13.5 + i)), std::abs(d[4] - j), std::abs(d[5] - k) });
  }
  std::cout << "donors of the " << fd->GetArray(names::ChimeraFringeNodes)->GetTuple1(0)
            << " fringe nodes: " << donors->GetNumberOfTuples() << ", orphans "
            << fd->GetArray(names::ChimeraOrphans)->GetTuple1(0) << ", donor position off by "
            << worstXi << std::endl;
  CF_CHECK(donors->GetNumberOfTuples() == fringe && worstXi < 1e-9);
  CF_CHECK(fd->GetArray(names::ChimeraOrphans)->GetTuple1(0) == 0);

  const double joined = BlockOneError(grids, images, true);
  const double alone = BlockOneError(grids, images, false);
  std::cout << "block 1 after " << Steps << " steps: max difference from the transported "
            << "texture " << joined << " as one field, " << alone << " advected alone" << std::endl;
  CF_CHECK(joined >= 0.0 && joined < 1e-5);
  CF_CHECK(alone > 0.1);

  // A fringe block upstream of every other block: its fringe nodes are orphans.
  vtkNew<vtkMultiBlockDataSet> outside;
  outside->SetBlock(0, Block(0.0, 13, 0));
  outside->SetBlock(1, Block(-0.55, 5, 2));
  vtkNew<vtkTest::ErrorObserver> warnings;
  vtkNew<vtkCToCSpaceResample> orphan;
  orphan->AddObserver(vtkCommand::WarningEvent, warnings);
  orphan->SetInputData(outside);
  orphan->Update();
  vtkFieldData* ofd = orphan->GetOutputDataObject(0)->GetFieldData();
  std::cout << "fringe nodes outside every other block: "
            << ofd->GetArray(names::ChimeraOrphans)->GetTuple1(0)
            << " orphans; warning: " << warnings->GetWarningMessage() << std::endl;
  CF_CHECK(ofd->GetArray(names::ChimeraOrphans)->GetTuple1(0) == fringe);
  CF_CHECK(warnings->GetWarningMessage().find("fringe nodes") != std::string::npos);
  return EXIT_SUCCESS;
}
