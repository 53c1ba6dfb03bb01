// SPDX-License-Identifier: BSD-3-Clause
// Multiblock input: every block is cut by the same global planes and the blocks are drawn
// plane by plane, so a grid split into blocks renders exactly as the whole grid: the same
// triangles and the same image (up to texture-filter rounding in the shared texture atlas).
// Synthetic: a cylinder grid split along j, with textures given and with textures advected
// (the halves as one field across their interface, vtkTextureAdvection's BlocksAsOneField). Real
// data (when present): VTK's two-block blunt fin against the single blunt fin subsampled onto the
// same nodes, and its picture against the baseline (image regression test; skipped without the
// data, after the synthetic part).
#include "CurviFlowData.h"
#include "CurviFlowFieldContract.h"
#include "CurviFlowImageCompare.h"
#include "CurviFlowTestMacros.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkTextureAdvection.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiBlockPLOT3DReader.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkStructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <iostream>
#include <vector>

namespace
{
namespace names = curviflow::names;

/// Nodes idx[0] x idx[1] x idx[2] of @p g (point arrays copied) as a new grid.
vtkSmartPointer<vtkStructuredGrid> Subgrid(vtkStructuredGrid* g, const std::vector<int> idx[3])
{
  int nd[3];
  g->GetDimensions(nd);
  auto out = vtkSmartPointer<vtkStructuredGrid>::New();
  out->SetDimensions(int(idx[0].size()), int(idx[1].size()), int(idx[2].size()));
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  out->GetPointData()->CopyAllocate(g->GetPointData());
  vtkIdType q = 0;
  for (int k : idx[2])
    for (int j : idx[1])
      for (int i : idx[0])
      {
        const vtkIdType p = (vtkIdType(k) * nd[1] + j) * nd[0] + i;
        pts->InsertNextPoint(g->GetPoint(p));
        out->GetPointData()->CopyData(g->GetPointData(), p, q++);
      }
  out->SetPoints(pts);
  return out;
}

/// A C-Space texture "s" over the cylinder grid's nodes j0..j1, twice as fine as the grid along
/// every axis: texel (a, b, c) lies at xi = (a / 2, j0 + b / 2, c / 2).
vtkSmartPointer<vtkImageData> Texture(int ni, int j0, int j1, int nk)
{
  auto tex = vtkSmartPointer<vtkImageData>::New();
  const int d[3] = { 2 * ni - 1, 2 * (j1 - j0) + 1, 2 * nk - 1 };
  tex->SetDimensions(d[0], d[1], d[2]);
  vtkNew<vtkFloatArray> v;
  v->SetName("s");
  for (int c = 0; c < d[2]; ++c)
    for (int b = 0; b < d[1]; ++b)
      for (int a = 0; a < d[0]; ++a)
        v->InsertNextValue(float(
          0.5 + 0.5 * std::sin(0.7 * a) * std::cos(0.25 * (2 * j0 + b)) * std::cos(0.45 * c)));
  tex->GetPointData()->SetScalars(v);
  return tex;
}

/// @p initial (C-Space textures of @p grid at twice the grid's resolution) advected 20 steps
/// through @p grid's C-Space velocity; a multi-block as one field.
vtkSmartPointer<vtkDataObject> Advected(
  vtkDataObject* grid, vtkDataObject* initial, bool joined = true)
{
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputData(grid);
  cspace->SetSamplingFactor(2.0);
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputConnection(cspace->GetOutputPort());
  adv->SetInitialTextureData(initial);
  adv->SetInitialTexture(vtkTextureAdvection::INPUT_TEXTURE);
  adv->SetNumberOfSteps(20);
  adv->SetTexelsPerStep(2.0);
  adv->SetBlocksAsOneField(joined);
  adv->Update();
  return adv->GetOutputDataObject(0);
}

std::vector<int> Range(int a, int b, int step = 1)
{
  std::vector<int> r;
  for (int i = a; i <= b; i += step)
    r.push_back(i);
  return r;
}

/// Renders @p input (grid or multiblock) with the point scalar @p array; returns the image.
std::vector<unsigned char> Render(vtkRenderWindow* win, vtkDataObject* input, const char* array,
  double lo, double hi, double unit, const double view[3], vtkIdType& triangles, int& blocks,
  vtkDataObject* texture)
{
  vtkNew<vtkCurvilinearSliceMapper> mapper;
  mapper->SetInputDataObject(input);
  if (texture)
  {
    mapper->SetTextureData(texture);
  }
  mapper->SelectScalarArray(array);
  mapper->SetScalarModeToUsePointFieldData();
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(lo, 0.1, 0.3, 1.0);
  color->AddRGBPoint(hi, 1.0, 0.8, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(lo, 0.05);
  opacity->AddPoint(hi, 0.6);
  vtkNew<vtkVolumeProperty> prop;
  prop->SetColor(color);
  prop->SetScalarOpacity(opacity);
  prop->SetInterpolationTypeToLinear();
  prop->SetScalarOpacityUnitDistance(unit);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(prop);
  vtkNew<vtkRenderer> ren;
  ren->AddVolume(volume);
  win->GetRenderers()->RemoveAllItems();
  win->SetSize(200, 200);
  win->SetMultiSamples(0);
  win->AddRenderer(ren);
  ren->GetActiveCamera()->SetPosition(view);
  ren->GetActiveCamera()->SetFocalPoint(0, 0, 0);
  ren->GetActiveCamera()->SetViewUp(0, 0, 1);
  ren->ResetCamera();
  win->Render();
  triangles = mapper->GetLastTriangleCount();
  blocks = mapper->GetLastBlockCount();
  return cftest::Capture(win);
}

/// EXIT_SUCCESS when the whole and the split input give the same image.
int SameImage(vtkRenderWindow* win, vtkDataObject* whole, vtkDataObject* split, const char* array,
  double lo, double hi, double unit, const double view[3], const char* what,
  vtkDataObject* wholeTexture = nullptr, vtkDataObject* splitTexture = nullptr)
{
  vtkIdType t1, t2;
  int b1, b2;
  const auto a = Render(win, whole, array, lo, hi, unit, view, t1, b1, wholeTexture);
  const auto b =
    Render(win, split, array, lo, hi, unit, view, t2, b2, splitTexture); // left in the window
  double mean;
  int max;
  cftest::Difference(a, b, mean, max);
  std::cout << what << ": blocks " << b1 << " / " << b2 << ", triangles " << t1 << " / " << t2
            << ", covered pixels " << cftest::Covered(a) << ", image difference mean " << mean
            << " max " << max << std::endl;
  CF_CHECK_MSG(b1 == 1 && b2 == 2, what);
  CF_CHECK_MSG(t1 == t2 && t1 > 0, what);
  CF_CHECK_MSG(cftest::Covered(a) > 4000, what);
  CF_CHECK_MSG(mean < 0.02 && max <= 2, what);
  return EXIT_SUCCESS;
}
}

int TestSliceMapperMultiBlock(int argc, char* argv[])
{
  vtkNew<vtkRenderWindow> win;
  // A cylinder grid and its two halves along j (they share the j = 24 plane).
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToCylinder();
  src->SetInnerRadius(0.4);
  src->SetOuterRadius(1.0);
  src->SetHeight(0.6);
  src->SetDimensions(12, 49, 8);
  src->Update();
  vtkStructuredGrid* whole = src->GetOutput();
  vtkNew<vtkFloatArray> s;
  s->SetName("s");
  for (vtkIdType p = 0; p < whole->GetNumberOfPoints(); ++p)
  {
    double x[3];
    whole->GetPoint(p, x);
    s->InsertNextValue(float(0.5 + 0.5 * std::sin(4.0 * x[0]) * std::cos(3.0 * x[1] + x[2])));
  }
  whole->GetPointData()->AddArray(s);
  const std::vector<int> lower[3] = { Range(0, 11), Range(0, 24), Range(0, 7) };
  const std::vector<int> upper[3] = { Range(0, 11), Range(24, 48), Range(0, 7) };
  vtkNew<vtkMultiBlockDataSet> split;
  split->SetNumberOfBlocks(2);
  split->SetBlock(0, Subgrid(whole, lower));
  split->SetBlock(1, Subgrid(whole, upper));
  // Bounds of all blocks, through both GetBounds signatures.
  {
    vtkNew<vtkCurvilinearSliceMapper> m;
    m->SetInputDataObject(split);
    double b[6], w[6];
    m->GetBounds(b);
    whole->GetBounds(w);
    const double* p = m->GetBounds();
    for (int c = 0; c < 6; ++c)
      CF_CHECK(std::abs(b[c] - w[c]) < 1e-12 && p[c] == b[c]);
  }
  const double side[3] = { 1.0, -2.0, 1.5 };
  if (SameImage(win, whole, split, "s", 0.0, 1.0, 0.1, side, "cylinder split along j") !=
    EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  // The same with C-Space textures twice as fine as the grid: one per block, stacked in one
  // 3D texture by the mapper.
  vtkNew<vtkMultiBlockDataSet> textures;
  textures->SetNumberOfBlocks(2);
  textures->SetBlock(0, Texture(12, 0, 24, 8));
  textures->SetBlock(1, Texture(12, 24, 48, 8));
  if (SameImage(win, whole, split, "s", 0.0, 1.0, 0.1, side, "cylinder split along j, textures",
        Texture(12, 0, 48, 8), textures) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }

  // The textures advected, the whole grid's alone and the halves' as one field across their
  // interface: the same picture.
  if (SameImage(win, whole, split, names::Texture, 0.0, 1.0, 0.1, side,
        "cylinder split along j, advected as one field", Advected(whole, Texture(12, 0, 48, 8)),
        Advected(split, textures)) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  {
    // (The halves advected alone show their interface: the check above can fail.)
    vtkIdType t;
    int b;
    const auto one = Render(win, whole, names::Texture, 0.0, 1.0, 0.1, side, t, b,
      Advected(whole, Texture(12, 0, 48, 8)));
    const auto alone = Render(
      win, split, names::Texture, 0.0, 1.0, 0.1, side, t, b, Advected(split, textures, false));
    double mean;
    int max;
    cftest::Difference(one, alone, mean, max);
    std::cout << "cylinder split along j, advected alone: image difference mean " << mean << " max "
              << max << std::endl;
    CF_CHECK(max > 2);
  }

  // VTK's two-block blunt fin against the blunt fin subsampled onto the same nodes.
  const std::string dir = cfdata::DataDirectory();
  auto fin = cfdata::ReadPlot3D(dir + "/bluntfin/bluntfinxyz.bin", dir + "/bluntfin/bluntfinq.bin");
  if (!fin || !cfdata::FileExists(dir + "/bluntfin_multiblock/multi-bin.xyz"))
  {
    std::cout << "real data not found: two-block part skipped" << std::endl;
    return 125;
  }
  vtkNew<vtkMultiBlockPLOT3DReader> reader;
  reader->SetXYZFileName((dir + "/bluntfin_multiblock/multi-bin.xyz").c_str());
  reader->SetQFileName((dir + "/bluntfin_multiblock/multi-bin.q").c_str());
  reader->AutoDetectFormatOn();
  reader->Update();
  std::vector<int> sub[3];
  for (int i = 0; i <= 18; i += 3)
    sub[0].push_back(i);
  for (int i = 20; i <= 38; i += 3)
    sub[0].push_back(i);
  sub[0].push_back(39);
  for (int a = 1; a < 3; ++a)
  {
    sub[a] = Range(0, 30, 3);
    sub[a].push_back(31);
  }
  auto single = Subgrid(fin, sub);
  const double above[3] = { -0.6, -1.0, 1.2 };
  CF_CHECK(reader->GetOutput()->GetNumberOfBlocks() == 2);
  if (SameImage(win, single, reader->GetOutput(), "Density", 0.2, 5.0, 1.0, above,
        "two-block blunt fin") != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  // The two-block picture as an image regression test.
  return cftest::CompareWithBaseline(win, argc, argv);
}
