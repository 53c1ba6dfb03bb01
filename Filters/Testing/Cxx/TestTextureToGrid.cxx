// SPDX-License-Identifier: BSD-3-Clause
// vtkTextureToGrid, the advected texture at the grid's nodes:
// - a texture linear in texel space is reproduced exactly (trilinear) at every node,
//   p = xi (T - 1) / (N - 1), for a texture of one texel per node (a copy) and of 2.5 texels
//   per cell, on one grid and on a two-block multi-block (each block its own texture);
// - the advection's own output on a real resample round-trips: at one texel per node the
//   node values equal the texels exactly;
// - bad input fails: a block without the texture, fewer textures than blocks.
#include "CurviFlowFieldContract.h"
#include "CurviFlowTestMacros.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkTextureAdvection.h"
#include "vtkTextureToGrid.h"

#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace
{
constexpr double A = 0.25, B = -0.5, C = 1.5, D = 0.125;

/// A texture of @p t texels with the value A i + B j + C k + D at texel (i, j, k).
vtkSmartPointer<vtkImageData> LinearTexture(const int t[3])
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(t[0], t[1], t[2]);
  vtkNew<vtkFloatArray> v;
  v->SetName(curviflow::names::Texture);
  v->SetNumberOfTuples(image->GetNumberOfPoints());
  for (int k = 0; k < t[2]; ++k)
    for (int j = 0; j < t[1]; ++j)
      for (int i = 0; i < t[0]; ++i)
        v->SetValue((vtkIdType(k) * t[1] + j) * t[0] + i, float(A * i + B * j + C * k + D));
  image->GetPointData()->SetScalars(v);
  return image;
}

/// The largest difference of @p grid's node values from the linear texture at p(node).
double LinearError(vtkStructuredGrid* grid, const int t[3])
{
  vtkDataArray* s = grid->GetPointData()->GetScalars();
  if (!s || std::string(s->GetName()) != curviflow::names::Texture)
    return 1e30;
  int n[3];
  grid->GetDimensions(n);
  double worst = 0.0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
      {
        const double p[3] = { i * (t[0] - 1.0) / (n[0] - 1), j * (t[1] - 1.0) / (n[1] - 1),
          k * (t[2] - 1.0) / (n[2] - 1) };
        const double want = A * p[0] + B * p[1] + C * p[2] + D;
        worst =
          std::max(worst, std::abs(s->GetTuple1((vtkIdType(k) * n[1] + j) * n[0] + i) - want));
      }
  return worst;
}

vtkSmartPointer<vtkStructuredGrid> Grid(int i, int j, int k)
{
  vtkNew<vtkCurvilinearFlowSource> source;
  source->SetCaseToCylinder();
  source->SetDimensions(i, j, k);
  source->Update();
  return source->GetOutput();
}
} // namespace

int TestTextureToGrid(int, char*[])
{
  // One grid: a copy at one texel per node, exact trilinear at 2.5 texels per cell.
  vtkSmartPointer<vtkStructuredGrid> grid = Grid(9, 13, 5);
  const int same[3] = { 9, 13, 5 }, finer[3] = { 21, 31, 11 };
  for (const int* t : { same, finer })
  {
    vtkNew<vtkTextureToGrid> sample;
    sample->SetInputData(grid);
    sample->SetInputData(1, LinearTexture(t));
    sample->Update();
    auto* out = vtkStructuredGrid::SafeDownCast(sample->GetOutput());
    const double e = out ? LinearError(out, t) : 1e30;
    std::cout << "one grid, texture " << t[0] << "x" << t[1] << "x" << t[2] << ": " << e << "\n";
    CF_CHECK(e < 1e-5);
    CF_CHECK(!grid->GetPointData()->GetArray(curviflow::names::Texture)); // (input untouched)
  }
  // Two blocks, each with its own texture.
  vtkNew<vtkMultiBlockDataSet> grids, textures;
  grids->SetBlock(0, grid);
  grids->SetBlock(1, Grid(5, 7, 3));
  const int second[3] = { 9, 13, 5 };
  textures->SetBlock(0, LinearTexture(finer));
  textures->SetBlock(1, LinearTexture(second));
  vtkNew<vtkTextureToGrid> blocks;
  blocks->SetInputData(grids);
  blocks->SetInputData(1, textures);
  blocks->Update();
  auto* mb = vtkMultiBlockDataSet::SafeDownCast(blocks->GetOutputDataObject(0));
  CF_CHECK(mb && mb->GetNumberOfBlocks() == 2);
  const double e0 = LinearError(vtkStructuredGrid::SafeDownCast(mb->GetBlock(0)), finer);
  const double e1 = LinearError(vtkStructuredGrid::SafeDownCast(mb->GetBlock(1)), second);
  std::cout << "two blocks: " << e0 << ", " << e1 << "\n";
  CF_CHECK(e0 < 1e-5 && e1 < 1e-5);

  // The advection's output at one texel per node: the node values are the texels.
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputData(grid);
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputConnection(cspace->GetOutputPort());
  adv->SetNumberOfSteps(3);
  vtkNew<vtkTextureToGrid> round;
  round->SetInputData(grid);
  round->SetTextureConnection(adv->GetOutputPort());
  round->Update();
  vtkDataArray* texels = adv->GetOutput()->GetPointData()->GetArray(curviflow::names::Texture);
  vtkDataArray* nodes = vtkStructuredGrid::SafeDownCast(round->GetOutput())
                          ->GetPointData()
                          ->GetArray(curviflow::names::Texture);
  CF_CHECK(texels && nodes && texels->GetNumberOfTuples() == nodes->GetNumberOfTuples());
  double worst = 0.0;
  for (vtkIdType n = 0; n < nodes->GetNumberOfTuples(); ++n)
    worst = std::max(worst, std::abs(nodes->GetTuple1(n) - texels->GetTuple1(n)));
  std::cout << "advected texture at one texel per node: max |node - texel| " << worst << "\n";
  CF_CHECK(worst == 0.0);

  // Bad input.
  vtkObject::GlobalWarningDisplayOff();
  vtkNew<vtkImageData> bare;
  bare->SetDimensions(9, 13, 5);
  vtkNew<vtkTextureToGrid> noTexture;
  noTexture->SetInputData(grid);
  noTexture->SetInputData(1, bare);
  CF_CHECK(noTexture->GetExecutive()->Update() == 0);
  vtkNew<vtkTextureToGrid> tooFew;
  tooFew->SetInputData(grids);
  tooFew->SetInputData(1, LinearTexture(finer));
  CF_CHECK(tooFew->GetExecutive()->Update() == 0);
  return EXIT_SUCCESS;
}
