// SPDX-License-Identifier: BSD-3-Clause
// Benchmark: vtkCToCSpaceResample against what a user does today to get a uniform grid,
// VTK's vtkResampleToImage on the same grid at the same output size, measured in one run.
// Prints the median wall time of each, their ratio, and the fraction of texels that carry
// flow (the box resampling wastes texels outside the body-fitted grid).
//
//   build/bin/BenchCToCSpaceResample [DATA_DIR]   (default: ../shared/data next to the source)
#include "CurviFlowBenchTiming.h"
#include "CurviFlowData.h"
#include "CurviFlowThreads.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"

#include "vtkCharArray.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkResampleToImage.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace
{

double ValidFraction(vtkDataArray* mask)
{
  if (!mask)
    return 1.0;
  vtkIdType n = 0;
  for (vtkIdType i = 0; i < mask->GetNumberOfTuples(); ++i)
    n += mask->GetTuple1(i) != 0.0;
  return double(n) / mask->GetNumberOfTuples();
}

void Bench(const char* name, vtkStructuredGrid* grid, bool pow2)
{
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputData(grid);
  if (grid->GetPointData()->GetArray("Velocity"))
    cspace->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  cspace->SetPowerOfTwo(pow2);
  cspace->Update(); // warm-up
  vtkImageData* img = vtkImageData::SafeDownCast(cspace->GetOutputDataObject(0));
  int dims[3];
  img->GetDimensions(dims);
  const double tC = cfbench::MedianSeconds(7,
    [&]
    {
      cspace->Modified();
      cspace->Update();
    });
  const double validC = ValidFraction(img->GetPointData()->GetArray("ValidMask"));

  vtkNew<vtkResampleToImage> box;
  box->SetInputDataObject(grid);
  box->UseInputBoundsOn();
  box->SetSamplingDimensions(dims);
  box->Update(); // warm-up
  const double tB = cfbench::MedianSeconds(3,
    [&]
    {
      box->Modified();
      box->Update();
    });
  const double validB =
    ValidFraction(box->GetOutput()->GetPointData()->GetArray("vtkValidPointMask"));

  int nd[3];
  grid->GetDimensions(nd);
  std::printf("%-28s %3dx%3dx%3d -> %3dx%3dx%3d  CToCSpace %7.3f ms  ResampleToImage %7.3f ms  "
              "speed-up %6.1fx  texels with flow %5.1f%% vs %5.1f%%\n",
    name, nd[0], nd[1], nd[2], dims[0], dims[1], dims[2], 1e3 * tC, 1e3 * tB, tB / tC, 100 * validC,
    100 * validB);
}

}

int main(int argc, char* argv[])
{
  curviflow::UseThreadedSMPBackend(); // (the library's default, reported below)
  const std::string data = argc > 1 ? argv[1] : CURVIFLOW_DATA_DIR;
  std::printf("CurviFlow benchmark: vtkCToCSpaceResample vs vtkResampleToImage (same grid, same "
              "output size), %d threads (%s), median of 7 / 3 runs\n",
    vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend());
  struct Case
  {
    const char* name;
    const char* xyz;
    const char* q;
  };
  const Case cases[] = { { "blunt fin", "/bluntfin/bluntfinxyz.bin", "/bluntfin/bluntfinq.bin" },
    { "combustor", "/combustor/combxyz.bin", "/combustor/combq.bin" },
    { "LOX post", "/lox_post/postxyz.bin", "/lox_post/postq.bin" } };
  for (const Case& c : cases)
  {
    auto grid = cfdata::ReadPlot3D(data + c.xyz, data + c.q);
    if (!grid)
    {
      std::printf("%-28s (data not found in %s: skipped)\n", c.name, data.c_str());
      continue;
    }
    Bench(c.name, grid, false);
    Bench((std::string(c.name) + " (pow2)").c_str(), grid, true);
  }
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToPotentialCylinder();
  src->SetDimensions(64, 129, 32);
  src->Update();
  Bench("synthetic O-grid cylinder", src->GetOutput(), false);
  return 0;
}
