// SPDX-License-Identifier: BSD-3-Clause
// Benchmark: the cost of advecting a multi-block grid as one field (ghost layers refreshed
// from the neighbours after every pass, BlockHaloKernel.h) against the same blocks advected
// alone and against the whole grid in one block, on the CPU and on the GPU (one atlas of all
// blocks, the exchange as a pass: vtkGPUTextureAdvector::SetBlocks), in one run. The grid is the
// synthetic O-grid cylinder (periodic in its angle) cut along the angle with vtkExtractGrid;
// the resample of the blocks (with the interfaces found and central differences across
// them) is timed against the whole grid's too. Prints median wall times and ratios.
//
//   xvfb-run -a build/bin/BenchBlockHalo   (without a display: the CPU rows only)
#include "CurviFlowBenchTiming.h"
#include "CurviFlowThreads.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkOpenGLTextureAdvection.h"

#include "vtkExtractGrid.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <vector>

namespace
{
constexpr int Runs = 5;
constexpr int Steps = 20;

/// Seconds of Steps steps of @p data's texture (an image or a multi-block of images) on the
/// CPU or the GPU; -1 when the GPU did not run.
double AdvectSeconds(vtkDataObject* data, bool joined, int& halo, bool gpu = false)
{
  vtkNew<vtkOpenGLTextureAdvection> adv;
  adv->SetBackend(gpu ? vtkOpenGLTextureAdvection::GPU : vtkOpenGLTextureAdvection::CPU);
  adv->SetInputData(data);
  adv->SetNumberOfSteps(Steps);
  adv->SetBlocksAsOneField(joined);
  adv->Update();
  halo = adv->GetLastHaloWidth();
  if (gpu && std::strcmp(adv->GetLastBackend(), "GPU") != 0)
  {
    return -1.0;
  }
  return cfbench::MedianSeconds(Runs,
    [&]
    {
      adv->Modified();
      adv->Update();
    });
}

/// Seconds of the resample of @p data, and its output.
/// Median time of re-executing a resample of @p data (its workspace and interface search kept
/// between executions; @p keep false: every execution starts afresh).
double ResampleSeconds(vtkDataObject* data, vtkSmartPointer<vtkDataObject>& out, bool keep = true)
{
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetKeepWorkspace(keep);
  cspace->SetInputData(data);
  cspace->Update();
  const double t = cfbench::MedianSeconds(Runs,
    [&]
    {
      cspace->Modified();
      cspace->Update();
    });
  out = cspace->GetOutputDataObject(0);
  return t;
}
}

int main()
{
  curviflow::UseThreadedSMPBackend();   // (the library's default, reported below)
  vtkObject::GlobalWarningDisplayOff(); // blocks advected alone leak texture at the interfaces
  std::printf("CurviFlow benchmark: multi-block advection as one field (halo exchange) vs blocks "
              "alone vs the whole grid, CPU (%d threads, %s) and GPU, %d steps, median of %d "
              "runs\n",
    vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend(), Steps, Runs);
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToPotentialCylinder();
  src->SetDimensions(33, 129, 17);
  src->Update();
  vtkSmartPointer<vtkDataObject> wholeImage;
  const double resampleWhole = ResampleSeconds(src->GetOutput(), wholeImage);
  int halo = 0;
  const double whole = AdvectSeconds(wholeImage, true, halo);
  std::printf("%-10s resample %8.4f s  advection %8.4f s (%.1f ns per texel-step)\n", "1 block",
    resampleWhole, whole, 1e9 * whole / (Steps * 33.0 * 129 * 17));
  const double wholeGPU = AdvectSeconds(wholeImage, true, halo, true);
  if (wholeGPU > 0.0)
  {
    std::printf("%-10s GPU advection %8.4f s (%.1f ns per texel-step)\n", "1 block", wholeGPU,
      1e9 * wholeGPU / (Steps * 33.0 * 129 * 17));
  }
  for (const int n : { 2, 4, 8 })
  {
    vtkNew<vtkMultiBlockDataSet> mb;
    const int span = 128 / n;
    for (int b = 0; b < n; ++b)
    {
      vtkNew<vtkExtractGrid> cut;
      cut->SetInputConnection(src->GetOutputPort());
      cut->SetVOI(0, 32, b * span, (b + 1) * span, 0, 16);
      cut->Update();
      auto block = vtkSmartPointer<vtkStructuredGrid>::New();
      block->DeepCopy(cut->GetOutput());
      mb->SetBlock(b, block);
    }
    vtkSmartPointer<vtkDataObject> images, single;
    const double resample = ResampleSeconds(mb, images);
    const double fresh = ResampleSeconds(mb, single, false);
    double resampleAlone = 0.0; // each block on its own: no interfaces, one-sided faces
    for (int b = 0; b < n; ++b)
    {
      resampleAlone += ResampleSeconds(mb->GetBlock(b), single);
    }
    int width = 0, none = 0;
    const double joined = AdvectSeconds(images, true, width);
    const double alone = AdvectSeconds(images, false, none);
    std::printf("%d blocks   resample %8.4f s (%.2fx the whole grid's, %.2fx the blocks "
                "resampled alone; afresh every time %.2fx)  advection as one field %8.4f s (halo "
                "%d texels: %.2fx blocks alone, %.2fx the whole grid), alone %8.4f s\n",
      n, resample, resample / resampleWhole, resample / resampleAlone, fresh / resampleAlone,
      joined, width, joined / alone, joined / whole, alone);
    const double joinedGPU = wholeGPU > 0.0 ? AdvectSeconds(images, true, width, true) : -1.0;
    const double aloneGPU = joinedGPU > 0.0 ? AdvectSeconds(images, false, none, true) : -1.0;
    if (joinedGPU > 0.0 && aloneGPU > 0.0)
    {
      std::printf("%d blocks   GPU advection as one field %8.4f s (%.2fx blocks alone, %.2fx the "
                  "whole grid), alone %8.4f s\n",
        n, joinedGPU, joinedGPU / aloneGPU, joinedGPU / wholeGPU, aloneGPU);
    }
  }
  return 0;
}
