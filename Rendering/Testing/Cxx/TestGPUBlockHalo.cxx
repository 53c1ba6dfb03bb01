// SPDX-License-Identifier: BSD-3-Clause
// Texture advection over a multi-block grid as one field on the GPU (vtkGPUTextureAdvector's
// block atlas and exchange pass) equals the CPU reference (vtkTextureAdvection's halo
// exchange) within 1e-4: the rotating annulus cut into 2, 4 and 8 blocks of different index
// orientations, semi-Lagrangian and MacCormack; the level set with continuous injection;
// injection with fading and noise blending; float16 storage. The slice mapper's animation of
// the blocks continues on the GPU from the advection's atlas: its frames are the pictures of
// the CPU's textures after as many steps. Overlapping (Chimera) blocks: the fringe texels
// take their donors' values on the GPU as on the CPU. COORDINATES mode and the Lagrangian
// noise over blocks: the GPU's coordinate passes give the CPU's textures. The 4 blocks'
// picture equals the whole annulus's pixel for pixel. VTK's two-block blunt
// fin: the dye crosses the interface on the GPU as on the CPU (skipped, 125, without
// ../shared/data, after the synthetic checks; 125 too without a GPU context).
#include "CurviFlowAnnulusBlocks.h"
#include "CurviFlowChimeraBlocks.h"
#include "CurviFlowData.h"
#include "CurviFlowFieldContract.h"
#include "CurviFlowImageCompare.h"
#include "CurviFlowTestMacros.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkOpenGLTextureAdvection.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <string>

using namespace cftest::annulus;

namespace
{
constexpr double Tolerance = 1e-4;

/// The Texture array of block @p b of @p adv's output.
vtkDataArray* BlockTexture(vtkOpenGLTextureAdvection* adv, unsigned b)
{
  auto* out = vtkMultiBlockDataSet::SafeDownCast(adv->GetOutputDataObject(0));
  auto* img = out ? vtkImageData::SafeDownCast(out->GetBlock(b)) : nullptr;
  return img ? img->GetPointData()->GetArray(curviflow::names::Texture) : nullptr;
}

/// Texels of a comparison, and how many of them differ by more than Tolerance.
struct Mismatch
{
  vtkIdType Texels = 0;
  vtkIdType Off = 0;
};

/// Largest |GPU - CPU| over every block of @p adv's output (-1: the GPU did not run, -2: no
/// output); @p sum gets the GPU's total of block @p sumBlock, @p mismatch the texels off.
double GPUVersusCPU(vtkOpenGLTextureAdvection* adv, double* sum = nullptr, unsigned sumBlock = 0,
  Mismatch* mismatch = nullptr)
{
  adv->SetBackend(vtkOpenGLTextureAdvection::CPU);
  adv->Update();
  vtkNew<vtkMultiBlockDataSet> cpu;
  cpu->DeepCopy(adv->GetOutputDataObject(0));
  adv->SetBackend(vtkOpenGLTextureAdvection::GPU);
  adv->Update();
  if (std::strcmp(adv->GetLastBackend(), "GPU") != 0)
    return -1.0;
  double diff = 0.0;
  for (unsigned b = 0; b < cpu->GetNumberOfBlocks(); ++b)
  {
    auto* img = vtkImageData::SafeDownCast(cpu->GetBlock(b));
    vtkDataArray* c = img ? img->GetPointData()->GetArray(curviflow::names::Texture) : nullptr;
    vtkDataArray* g = BlockTexture(adv, b);
    if (!c || !g || c->GetNumberOfTuples() != g->GetNumberOfTuples())
      return -2.0;
    double total = 0.0;
    for (vtkIdType t = 0; t < c->GetNumberOfTuples(); ++t)
    {
      const double d = std::abs(c->GetTuple1(t) - g->GetTuple1(t));
      diff = std::max(diff, d);
      total += g->GetTuple1(t);
      if (mismatch)
      {
        mismatch->Texels += 1;
        mismatch->Off += d > Tolerance ? 1 : 0;
      }
    }
    if (sum && b == sumBlock)
      *sum = total;
  }
  return diff;
}

/// The annulus in @p n blocks, resampled, with its dye, into a GPU advection of 30 steps.
struct AnnulusRun
{
  std::vector<Block> Blocks;
  vtkNew<vtkCToCSpaceResample> CSpace;
  vtkSmartPointer<vtkMultiBlockDataSet> Dye;
  vtkNew<vtkOpenGLTextureAdvection> Advection;

  explicit AnnulusRun(int n)
  {
    this->CSpace->SetInputData(CutInto(n, this->Blocks));
    this->CSpace->Update();
    auto* images = vtkMultiBlockDataSet::SafeDownCast(this->CSpace->GetOutputDataObject(0));
    this->Dye = BlockDye(images, this->Blocks);
    this->Advection->SetInputData(images);
    this->Advection->SetInitialTextureData(this->Dye);
    this->Advection->SetInitialTexture(vtkTextureAdvection::INPUT_TEXTURE);
    this->Advection->SetNumberOfSteps(30);
    this->Advection->SetTimeStep(0.15); // about 1.5 texels per step along the angle
  }
};

int CheckAnnulus()
{
  for (const int n : { 2, 4, 8 })
  {
    AnnulusRun run(n);
    const double semi = GPUVersusCPU(run.Advection);
    std::cout << n << " blocks, semi-Lagrangian: GPU vs CPU " << semi << " (halo "
              << run.Advection->GetLastHaloWidth() << " texels)" << std::endl;
    if (semi == -1.0)
    {
      std::cout << "no GPU context: skipped" << std::endl;
      return 125;
    }
    CF_CHECK(semi >= 0.0 && semi <= Tolerance && run.Advection->GetLastHaloWidth() >= 2);
    if (n != 4)
      continue;
    vtkOpenGLTextureAdvection* adv = run.Advection;
    adv->SetSchemeToMacCormack();
    const double mac = GPUVersusCPU(adv);
    std::cout << "4 blocks, MacCormack: GPU vs CPU " << mac << std::endl;
    CF_CHECK(mac >= 0.0 && mac <= Tolerance);
    adv->SetSchemeToLevelSet();
    adv->SetContinuousInjection(true);
    const double levelSet = GPUVersusCPU(adv);
    std::cout << "4 blocks, level set with continuous injection: GPU vs CPU " << levelSet
              << std::endl;
    CF_CHECK(levelSet >= 0.0 && levelSet <= Tolerance);
    adv->SetSchemeToSemiLagrangian();
    adv->SetAttenuation(0.02);
    adv->SetNoiseBlend(0.1);
    const double blended = GPUVersusCPU(adv);
    std::cout << "4 blocks, injection, fading and noise blending: GPU vs CPU " << blended
              << std::endl;
    CF_CHECK(blended >= 0.0 && blended <= Tolerance);
    adv->SetNoiseBlend(0.0);
    adv->SetContinuousInjection(false);
    adv->SetAttenuation(0.0);
    adv->SetTexturePrecision(vtkTextureAdvection::FLOAT16);
    const double half = GPUVersusCPU(adv);
    std::cout << "4 blocks, float16 storage: GPU vs CPU " << half << std::endl;
    // GPU and CPU round to float16 each step, not always alike: at most one float16 spacing
    // of [0.5, 1) (2^-11) per step apart.
    CF_CHECK(half >= 0.0 && half <= 30.0 * std::ldexp(1.0, -11));
  }
  return EXIT_SUCCESS;
}

/**
 * COORDINATES mode over blocks: the GPU's coordinate steps and exchanges (passes 7 and 8)
 * give the CPU's texture, every texel's origin looked up alike; the Lagrangian noise over
 * blocks the CPU's noise (a texel whose origin lies within round-off of the midpoint of two
 * texels may take the other's noise: at most one in a thousand).
 */
int CheckCoordinates()
{
  constexpr int NoisePeriod = 12;
  for (const int n : { 2, 4, 8 })
  {
    AnnulusRun run(n);
    vtkOpenGLTextureAdvection* adv = run.Advection;
    adv->SetMode(vtkTextureAdvection::COORDINATES);
    const double coords = GPUVersusCPU(adv);
    std::cout << n << " blocks, COORDINATES mode: GPU vs CPU " << coords << std::endl;
    CF_CHECK(coords >= 0.0 && coords <= Tolerance);
    adv->SetNoiseResetInterval(NoisePeriod);
    Mismatch m;
    const double noise = GPUVersusCPU(adv, nullptr, 0, &m);
    std::cout << n << " blocks, Lagrangian noise: " << m.Off << " of " << m.Texels
              << " texels differ from the CPU's by more than " << Tolerance << " (largest " << noise
              << ")" << std::endl;
    CF_CHECK(noise >= 0.0 && m.Texels > 0 && m.Off * 1000 <= m.Texels);
  }
  return EXIT_SUCCESS;
}

/**
 * The annulus's blocks drawn by the slice mapper from @p textures (the advection's output,
 * uploaded by the mapper), or, with @p animation, from the advection's own atlas on the GPU
 * (its texture provider), which this caller moves into @p win, updates and advances by
 * @p steps before the render: the image (@p preIntegrate: pre-integrated slabs, else one
 * sample per slice; empty when the advection cannot advance).
 */
std::vector<unsigned char> DrawAnnulus(vtkRenderWindow* win, vtkDataObject* grids,
  vtkDataObject* textures, vtkOpenGLTextureAdvection* animation, int steps,
  bool preIntegrate = true)
{
  vtkNew<vtkCurvilinearSliceMapper> mapper;
  mapper->SetPreIntegration(preIntegrate);
  mapper->SetInputDataObject(grids);
  if (animation)
  {
    mapper->SetTextureConnection(animation->GetOutputPort());
    mapper->SetTextureProvider(animation->GetTextureProvider());
  }
  else
  {
    mapper->SetTextureData(textures);
  }
  mapper->SelectScalarArray(curviflow::names::Texture);
  mapper->SetScalarModeToUsePointFieldData();
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.1, 0.3, 1.0);
  color->AddRGBPoint(1.0, 1.0, 0.8, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.05);
  opacity->AddPoint(1.0, 0.8);
  vtkNew<vtkVolumeProperty> prop;
  prop->SetColor(color);
  prop->SetScalarOpacity(opacity);
  prop->SetInterpolationTypeToLinear();
  prop->SetScalarOpacityUnitDistance(0.2);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(prop);
  vtkNew<vtkRenderer> ren;
  ren->AddVolume(volume);
  win->GetRenderers()->RemoveAllItems();
  win->SetSize(200, 200);
  win->SetMultiSamples(0);
  win->AddRenderer(ren);
  ren->GetActiveCamera()->SetPosition(0.5, -1.0, 4.0);
  ren->GetActiveCamera()->SetFocalPoint(0, 0, 0);
  ren->ResetCamera();
  if (animation)
  {
    // The caller drives the animation: the advection computes in this window's context, and
    // is updated and advanced before the render.
    animation->SetRenderWindow(win);
    animation->Update();
    if (steps > 0 && !animation->AdvanceOnGPU(steps))
    {
      std::cerr << "AdvanceOnGPU: " << animation->GetGPUError() << std::endl;
      return {};
    }
  }
  win->Render();
  std::vector<unsigned char> image = cftest::Capture(win);
  mapper->SetTextureProvider(nullptr);
  return image;
}

/**
 * The picture of the annulus's 4 blocks advected as one field against the whole periodic
 * annulus's picture after the same steps, pixel by pixel, with one sample per slice and
 * pre-integrated: every channel within 2 levels and at most 2 % of them different at all
 * (the texture unit's filter-weight round-off, see below); no seam at the interfaces.
 */
int CheckPictureAgainstWhole()
{
  auto identity = [](const std::array<int, 3>& l) { return l; };
  auto grid = MakeGrid({ { RadialNodes, AngleNodes, AxialNodes } }, identity);
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputData(grid);
  cspace->Update();
  auto* image = vtkImageData::SafeDownCast(cspace->GetOutputDataObject(0));
  vtkNew<vtkOpenGLTextureAdvection> whole;
  whole->SetBackend(vtkOpenGLTextureAdvection::CPU);
  whole->SetInputData(image);
  whole->SetInitialTextureData(DyeImage(image, identity));
  whole->SetInitialTexture(vtkTextureAdvection::INPUT_TEXTURE);
  whole->SetNumberOfSteps(30);
  whole->SetTimeStep(0.15);
  whole->Update();
  AnnulusRun run(4);
  run.Advection->SetBackend(vtkOpenGLTextureAdvection::CPU);
  run.Advection->Update();
  vtkNew<vtkRenderWindow> win;
  vtkDataObject* grids = run.CSpace->GetInputDataObject(0, 0);
  for (const bool preIntegrate : { false, true })
  {
    const std::vector<unsigned char> one =
      DrawAnnulus(win, grid, whole->GetOutputDataObject(0), nullptr, 0, preIntegrate);
    const std::vector<unsigned char> blocks =
      DrawAnnulus(win, grids, run.Advection->GetOutputDataObject(0), nullptr, 0, preIntegrate);
    double mean;
    int max;
    cftest::Difference(one, blocks, mean, max);
    long off = 0;
    for (std::size_t p = 0; p < one.size() && p < blocks.size(); ++p)
      off += one[p] != blocks[p] ? 1 : 0;
    std::cout << "4 blocks as one field against the whole annulus, drawn "
              << (preIntegrate ? "pre-integrated" : "with one sample per slice") << ": covered "
              << cftest::Covered(one) << " pixels, difference mean " << mean << " max " << max
              << " (" << off << " channel values differ)" << std::endl;
    // The same cells, planes and texel values (to 4e-7); what differs is the round-off of
    // the texture coordinates (a block's texels sit elsewhere in its atlas than in the whole
    // periodic texture), which the texture unit's 8-bit filter weights (llvmpipe) turn into a
    // level or two where the dye has an edge, not along the interfaces.
    CF_CHECK(cftest::Covered(one) > 10000 && max <= 2 && off * 50 <= long(one.size()));
  }
  return EXIT_SUCCESS;
}

/**
 * The animation of the annulus's 4 blocks continues on the GPU, all blocks in the
 * advection's atlas: its first frame (no steps) is the picture of the output drawn as data,
 * and a frame 8 steps on is the picture of the CPU's 38 steps.
 */
int CheckAnimation()
{
  AnnulusRun run(4);
  vtkNew<vtkRenderWindow> win;
  vtkOpenGLTextureAdvection* adv = run.Advection;
  vtkDataObject* grids = run.CSpace->GetInputDataObject(0, 0);
  const std::vector<unsigned char> first = DrawAnnulus(win, grids, nullptr, adv, 0);
  CF_CHECK(adv->HoldsBlocksOnGPU());
  vtkNew<vtkMultiBlockDataSet> output;
  output->DeepCopy(adv->GetOutputDataObject(0));
  const std::vector<unsigned char> drawn = DrawAnnulus(win, grids, output, nullptr, 0);
  double mean = 0.0;
  int max = 0;
  cftest::Difference(first, drawn, mean, max);
  std::cout << "animation's first frame (the blocks' atlas on the GPU) against the output drawn "
            << "as data: covered pixels " << cftest::Covered(drawn) << ", mean " << mean << ", max "
            << max << std::endl;
  CF_CHECK(cftest::Covered(drawn) > 4000 && mean < 0.02 && max <= 2);
  const std::vector<unsigned char> later = DrawAnnulus(win, grids, nullptr, adv, 8);
  CF_CHECK(adv->GetAnimationSteps() == 8);
  vtkNew<vtkOpenGLTextureAdvection> cpu;
  cpu->SetBackend(vtkOpenGLTextureAdvection::CPU);
  cpu->SetInputConnection(run.CSpace->GetOutputPort());
  cpu->SetInitialTextureData(run.Dye);
  cpu->SetInitialTexture(vtkTextureAdvection::INPUT_TEXTURE);
  cpu->SetNumberOfSteps(38);
  cpu->SetTimeStep(0.15);
  cpu->Update();
  const std::vector<unsigned char> expected =
    DrawAnnulus(win, grids, cpu->GetOutputDataObject(0), nullptr, 0);
  double moved = 0.0;
  cftest::Difference(first, expected, moved, max);
  cftest::Difference(later, expected, mean, max);
  std::cout << "8 animated steps on the GPU against 38 CPU steps: mean " << mean << ", max " << max
            << " (the dye moved: " << moved << " from the first frame)" << std::endl;
  CF_CHECK(mean < 0.02 && max <= 2 && moved > 1.0);
  // Blocks advected alone: the GPU holds only the last one, so nothing continues there.
  adv->SetBlocksAsOneField(false);
  adv->Update();
  CF_CHECK(!adv->HoldsBlocksOnGPU() && !adv->AdvanceOnGPU(1));
  return EXIT_SUCCESS;
}

/// VTK's two-block blunt fin: dye over block 0 reaches block 1 on the GPU as on the CPU.
int CheckTwoBlockBluntFin()
{
  const std::string dir = cfdata::DataDirectory();
  vtkSmartPointer<vtkMultiBlockDataSet> mb = dir.empty()
    ? nullptr
    : cfdata::ReadPlot3DBlocks(
        dir + "/bluntfin_multiblock/multi-bin.xyz", dir + "/bluntfin_multiblock/multi-bin.q");
  if (!mb || mb->GetNumberOfBlocks() != 2)
  {
    std::cout << "two-block blunt fin not found: skipped" << std::endl;
    return 125;
  }
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputData(mb);
  cspace->Update();
  auto* images = vtkMultiBlockDataSet::SafeDownCast(cspace->GetOutputDataObject(0));
  vtkNew<vtkMultiBlockDataSet> dye;
  for (unsigned b = 0; b < 2; ++b)
    dye->SetBlock(b,
      DyeImage(vtkImageData::SafeDownCast(images->GetBlock(b)),
        [b](const std::array<int, 3>&)
        {
          return std::array<int, 3>{ { b == 0 ? 4 : 0, 5, 0 } }; // inside the dye box: 1
        }));
  vtkNew<vtkOpenGLTextureAdvection> adv;
  adv->SetInputData(images);
  adv->SetInitialTextureData(dye);
  adv->SetInitialTexture(vtkTextureAdvection::INPUT_TEXTURE);
  adv->SetNumberOfSteps(20);
  double crossed = 0.0;
  const double diff = GPUVersusCPU(adv, &crossed, 1);
  std::cout << "two-block blunt fin, 20 steps: GPU vs CPU " << diff << ", dye in block 1 "
            << crossed << std::endl;
  CF_CHECK(diff >= 0.0 && diff <= Tolerance && crossed > 5.0);
  return EXIT_SUCCESS;
}

/// Overlapping (Chimera) blocks: the exchange pass refreshes the fringe texels as the CPU does.
int CheckChimera()
{
  using namespace cftest::chimera;
  const vtkSmartPointer<vtkMultiBlockDataSet> grids = OverlappingBlocks();
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputData(grids);
  cspace->Update();
  auto* images = vtkMultiBlockDataSet::SafeDownCast(cspace->GetOutputDataObject(0));
  vtkNew<vtkOpenGLTextureAdvection> adv;
  adv->SetInputData(images);
  adv->SetInitialTextureData(LinearTextures(grids, images));
  adv->SetInitialTexture(vtkTextureAdvection::INPUT_TEXTURE);
  adv->SetNumberOfSteps(Steps);
  adv->SetTimeStep(TimeStep);
  const double diff = GPUVersusCPU(adv);
  std::cout << "overlapping (Chimera) blocks, " << Steps << " steps: GPU vs CPU " << diff
            << std::endl;
  CF_CHECK(diff >= 0.0 && diff <= Tolerance);
  return EXIT_SUCCESS;
}
}

int TestGPUBlockHalo(int, char*[])
{
  const int annulus = CheckAnnulus();
  if (annulus != EXIT_SUCCESS)
    return annulus;
  if (CheckCoordinates() != EXIT_SUCCESS || CheckPictureAgainstWhole() != EXIT_SUCCESS ||
    CheckAnimation() != EXIT_SUCCESS || CheckChimera() != EXIT_SUCCESS)
    return EXIT_FAILURE;
  return CheckTwoBlockBluntFin();
}
