// SPDX-License-Identifier: BSD-3-Clause
// curviflow-accuracy: how far do C-Space particle paths drift from P-Space RK45 streamlines?
// For each real data set found in DATA_DIR (default ../shared/data), runs vtkCSpacePathAccuracy
// with 64 seeds over 10 cells, prints median / 90th percentile / maximum deviation in cells and
// where the maximum is, and writes the per-cell map (cell array "CSpacePathDeviation") to
// OUT_DIR/<name>-accuracy.vts for ParaView.
//
//   build/bin/curviflow-accuracy [DATA_DIR] [OUT_DIR]
#include "CurviFlowData.h"
#include "CurviFlowXMLWriting.h"
#include "vtkCSpacePathAccuracy.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkStructuredGrid.h"
#include "vtkXMLStructuredGridWriter.h"

#include <cstdio>
#include <string>
#include <sys/stat.h>

int main(int argc, char* argv[])
{
  const std::string data = argc > 1 ? argv[1] : CURVIFLOW_DATA_DIR;
  const std::string out = argc > 2 ? argv[2] : "out";
  mkdir(out.c_str(), 0755);
  const char* sets[3][4] = { { "bluntfin", "blunt fin", "/bluntfin/bluntfinxyz.bin",
                               "/bluntfin/bluntfinq.bin" },
    { "combustor", "combustor", "/combustor/combxyz.bin", "/combustor/combq.bin" },
    { "loxpost", "LOX post", "/lox_post/postxyz.bin", "/lox_post/postq.bin" } };
  std::printf("%-10s %6s %8s %10s %10s %10s  %s\n", "data set", "paths", "samples", "median", "p90",
    "max", "cell of max (i,j,k)");
  int found = 0;
  for (const auto& set : sets)
  {
    vtkSmartPointer<vtkStructuredGrid> grid = cfdata::ReadPlot3D(data + set[2], data + set[3]);
    if (!grid)
    {
      std::printf("%-10s (not found in %s)\n", set[1], data.c_str());
      continue;
    }
    ++found;
    vtkNew<vtkCSpacePathAccuracy> acc;
    acc->SetInputData(grid);
    acc->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
    acc->SetNumberOfSeeds(64);
    acc->SetPathLength(10.0);
    acc->Update();
    vtkFieldData* fd = acc->GetOutput()->GetFieldData();
    auto get = [&](const char* name) { return fd->GetArray(name)->GetTuple1(0); };
    vtkDataArray* w = fd->GetArray("MaximumDeviationCell");
    std::printf("%-10s %6.0f %8.0f %10.4f %10.4f %10.4f  (%d,%d,%d)\n", set[1],
      get("NumberOfPaths"), get("NumberOfSamples"), get("MedianDeviation"), get("P90Deviation"),
      get("MaximumDeviation"), int(w->GetComponent(0, 0)), int(w->GetComponent(0, 1)),
      int(w->GetComponent(0, 2)));
    vtkNew<vtkXMLStructuredGridWriter> writer;
    curviflow::UseReadableDataMode(writer);
    writer->SetInputData(acc->GetOutput());
    writer->SetFileName((out + "/" + set[0] + "-accuracy.vts").c_str());
    writer->Write();
  }
  std::printf(
    "deviation in units of the local cell size (mean edge length); maps in %s/*-accuracy.vts\n",
    out.c_str());
  return found ? 0 : 1;
}
