// SPDX-License-Identifier: BSD-3-Clause
// curviflow-cspace: the main job for now. Reads a curvilinear data set (PLOT3D xyz + q with
// auto-detection, or a .vts file) -- or, with no data argument, generates the embedded default
// (the paper's 16x16x16 cylinder with rigid rotation, axis and periodic seam included) --
// transforms it to C-Space with vtkCToCSpaceResample, and writes the C-Space image (.vti),
// the P-Space grid (.vts) and a short report.
#include "CurviFlowExampleIO.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkTextureAdvection.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiBlockPLOT3DReader.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"
#include "vtkTimerLog.h"
#include "vtkXMLImageDataWriter.h"
#include "vtkXMLStructuredGridReader.h"
#include "vtkXMLStructuredGridWriter.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <sys/stat.h>

namespace
{
void Usage()
{
  std::cerr
    << "usage: curviflow-cspace [options]\n"
       "  --xyz FILE --q FILE   PLOT3D grid and solution (formats auto-detected; velocity = fn "
       "200)\n"
       "  --vts FILE            a vtkStructuredGrid file with point vectors\n"
       "  --array NAME          vector array to transform (default: Velocity or active vectors)\n"
       "  --block N             block of a multiblock PLOT3D file (default 0)\n"
       "  --factor F            oversampling factor (default 1)\n"
       "  --dims I J K          explicit texture dimensions\n"
       "  --pow2                round texture dimensions up to powers of two (as the paper)\n"
       "  --steps N             texture-advection steps after the transform (default 24)\n"
       "  --out DIR             output folder (default out)\n"
       "  (no data argument: the embedded synthetic cylinder of the paper)\n";
}

long long Count(vtkImageData* img, const char* name)
{
  vtkDataArray* a = img->GetFieldData()->GetArray(name);
  return a ? std::llround(a->GetTuple1(0)) : -1;
}
}

int main(int argc, char* argv[])
{
  std::string xyz, q, vts, array, out = "out";
  int block = 0, dims[3] = { 0, 0, 0 };
  double factor = 1.0;
  bool pow2 = false;
  int steps = 24;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() { return cfexample::NextArgument(i, argc, argv, Usage); };
    if (a == "--xyz")
      xyz = next();
    else if (a == "--q")
      q = next();
    else if (a == "--vts")
      vts = next();
    else if (a == "--array")
      array = next();
    else if (a == "--block")
      block = std::atoi(next());
    else if (a == "--factor")
      factor = std::atof(next());
    else if (a == "--dims")
    {
      for (int c = 0; c < 3; ++c)
        dims[c] = std::atoi(next());
    }
    else if (a == "--pow2")
      pow2 = true;
    else if (a == "--steps")
      steps = std::atoi(next());
    else if (a == "--out")
      out = next();
    else
    {
      Usage();
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }
  if (xyz.empty() != q.empty())
  {
    std::cerr << "--xyz and --q go together\n";
    return 2;
  }

  // Input grid.
  std::string label;
  vtkSmartPointer<vtkStructuredGrid> grid =
    cfexample::ReadCurvilinearGrid(xyz, q, vts, block, label);
  if (xyz.empty() && vts.empty())
  {
    vtkNew<vtkCurvilinearFlowSource> src;
    src->SetCaseToPaperCylinder();
    src->SetDimensions(16, 16, 16);
    src->Update();
    grid = src->GetOutput();
    label = "embedded default: the paper's 16x16x16 cylinder (rigid rotation, axis r = 0, "
            "periodic seam)";
  }
  if (!grid || grid->GetNumberOfPoints() == 0)
  {
    std::cerr << "could not read a structured grid from " << label << "\n";
    return 1;
  }

  vtkNew<vtkCToCSpaceResample> filter;
  filter->SetInputData(grid);
  if (!array.empty() || grid->GetPointData()->GetArray("Velocity"))
  {
    filter->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, array.empty() ? "Velocity" : array.c_str());
  }
  filter->SetSamplingFactor(factor);
  filter->SetOutputDimensions(dims);
  filter->SetPowerOfTwo(pow2);
  vtkNew<cfexample::ProgressPrinter> progress;
  filter->AddObserver(vtkCommand::ProgressEvent, progress);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  if (!filter->GetExecutive()->Update())
  {
    std::cerr << "the C-Space transformation failed (see the error above)\n";
    return 1;
  }
  timer->StopTimer();
  vtkImageData* img = vtkImageData::SafeDownCast(filter->GetOutputDataObject(0));

  mkdir(out.c_str(), 0755);
  vtkNew<vtkXMLImageDataWriter> iw;
  iw->SetInputData(img);
  iw->SetFileName((out + "/cspace.vti").c_str());
  vtkNew<vtkXMLStructuredGridWriter> gw;
  gw->SetInputData(grid);
  gw->SetFileName((out + "/grid.vts").c_str());
  if (!iw->Write() || !gw->Write())
  {
    std::cerr << "cannot write into " << out << "\n";
    return 1;
  }

  // Report.
  int gd[3], td[3];
  grid->GetDimensions(gd);
  img->GetDimensions(td);
  vtkDataArray* vel = img->GetPointData()->GetArray("CSpaceVelocity");
  vtkDataArray* mask = img->GetPointData()->GetArray("ValidMask");
  vtkDataArray* per = img->GetFieldData()->GetArray("PeriodicAxes");
  vtkIdType valid = 0;
  double umax = 0.0;
  for (vtkIdType t = 0; t < vel->GetNumberOfTuples(); ++t)
  {
    valid += mask->GetTuple1(t) != 0.0;
    double texels = 0.0;
    for (int c = 0; c < 3; ++c)
      texels = std::max(texels, std::abs(vel->GetComponent(t, c)) * td[c]);
    umax = std::max(umax, texels);
  }
  std::ostringstream r;
  r << "CurviFlow C-Space transformation\n"
    << "input:                " << label << "\n"
    << "grid (P-Space):       " << gd[0] << " x " << gd[1] << " x " << gd[2] << " nodes\n"
    << "texture (C-Space):    " << td[0] << " x " << td[1] << " x " << td[2] << " texels\n"
    << "periodic axes (ijk):  " << per->GetTuple1(0) << " " << per->GetTuple1(1) << " "
    << per->GetTuple1(2) << "\n"
    << "regularised nodes:    " << Count(img, "RegularisedNodes") << "\n"
    << "degenerate cells:     " << Count(img, "DegenerateCells") << "\n"
    << "folded cells:         " << Count(img, "FoldedCells") << "\n"
    << "blanked nodes:        " << Count(img, "BlankedNodes") << "\n"
    << "valid texels:         " << valid << " of " << vel->GetNumberOfTuples() << "\n"
    << "max |u| (texels/time): " << umax
    << "  => one-texel (CFL) step dt = " << (umax > 0 ? 1.0 / umax : 0.0) << "\n";
  if (vtkDataArray* exact = grid->GetPointData()->GetArray("ExactIndexVelocity"))
  {
    if (td[0] == gd[0] && td[1] == gd[1] && td[2] == gd[2])
    {
      vtkDataArray* sc = img->GetFieldData()->GetArray("TextureVelocityScale");
      vtkDataArray* flags = img->GetPointData()->GetArray("QualityFlags");
      double err = 0.0, ref = 0.0;
      for (vtkIdType n = 0; n < grid->GetNumberOfPoints(); ++n)
      {
        if (int(flags->GetTuple1(n)) & 2)
          continue;
        for (int c = 0; c < 3; ++c)
        {
          if (sc->GetTuple1(c) == 0.0)
            continue;
          err = std::max(
            err, std::abs(vel->GetComponent(n, c) / sc->GetTuple1(c) - exact->GetComponent(n, c)));
          ref = std::max(ref, std::abs(exact->GetComponent(n, c)));
        }
      }
      r << "error vs analytic:    " << (ref > 0 ? err / ref : 0.0)
        << " (max relative, regular nodes; second-order central differences)\n";
    }
  }
  r << "transform time:       " << timer->GetElapsedTime() << " s\n";

  // Texture advection in C-Space (CPU reference): white noise with a fading dye trail
  // injected at the centre of the index space, one CFL step at a time.
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputData(img);
  adv->SetInitialTexture(vtkTextureAdvection::DYE_SPHERE);
  double center[3];
  for (int c = 0; c < 3; ++c)
    center[c] = 0.5 * (gd[c] - 1);
  adv->SetDyeCenter(center);
  adv->SetDyeRadius(0.08 * std::max({ gd[0], gd[1], gd[2] }));
  adv->ContinuousInjectionOn();
  adv->SetAttenuation(0.04);
  adv->SetNumberOfSteps(steps);
  adv->SetTimeStep(umax > 0 ? 1.0 / umax : 1.0);
  timer->StartTimer();
  adv->Update();
  timer->StopTimer();
  vtkNew<vtkXMLImageDataWriter> aw;
  aw->SetInputData(adv->GetOutput());
  aw->SetFileName((out + "/advected.vti").c_str());
  aw->Write();
  double range[2];
  adv->GetOutput()->GetPointData()->GetScalars()->GetRange(range);
  r << "texture advection:    " << steps << " RK4 steps of one CFL step (" << adv->GetLastBackend()
    << "), dye trail with 4 % fading per step, value range [" << range[0] << ", " << range[1]
    << "], " << timer->GetElapsedTime() << " s\n"
    << "wrote:                " << out << "/cspace.vti, " << out << "/advected.vti, " << out
    << "/grid.vts, " << out << "/report.txt\n";
  std::cout << r.str();
  std::ofstream(out + "/report.txt") << r.str();
  return 0;
}
