// SPDX-License-Identifier: BSD-3-Clause
// curviflow-cspace: the main job for now. Reads a curvilinear data set (PLOT3D xyz + q with
// auto-detection, or a .vts file) -- or, with no data argument, generates the embedded default
// (the paper's 16x16x16 cylinder with rigid rotation, axis and periodic seam included) --
// transforms it to C-Space with vtkCToCSpaceResample, and writes the C-Space image (.vti),
// the P-Space grid (.vts) and a short report.
#include "CSpaceTransformKernel.h" // for the quality flag bits
#include "CurviFlowExampleIO.h"
#include "CurviFlowFieldContract.h"
#include "CurviFlowXMLWriting.h"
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

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
/// The dye sphere's radius as a fraction of the largest grid dimension.
constexpr double DyeRadiusFraction = 0.08;
/// Fading of the dye trail per step (the report says 4 %).
constexpr double DyeFading = 0.04;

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

/// The command line (see Usage).
struct Options
{
  std::string Xyz, Q, Vts, Array, Out = "out";
  int Block = 0;
  int Dims[3] = { 0, 0, 0 };
  double Factor = 1.0;
  bool PowerOfTwo = false;
  int Steps = 24;
};

/// Fills @p o from the command line; false when the program ends here, with @p exitCode.
bool ParseOptions(int argc, char* argv[], Options& o, int& exitCode)
{
  cfexample::NumberParser num;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() { return cfexample::NextArgument(i, argc, argv, Usage); };
    if (a == "--xyz")
      o.Xyz = next();
    else if (a == "--q")
      o.Q = next();
    else if (a == "--vts")
      o.Vts = next();
    else if (a == "--array")
      o.Array = next();
    else if (a == "--block")
      o.Block = num.Integer(a, next());
    else if (a == "--factor")
      o.Factor = num.Real(a, next());
    else if (a == "--dims")
    {
      for (int c = 0; c < 3; ++c)
        o.Dims[c] = num.Integer(a, next());
    }
    else if (a == "--pow2")
      o.PowerOfTwo = true;
    else if (a == "--steps")
      o.Steps = num.Integer(a, next());
    else if (a == "--out")
      o.Out = next();
    else
    {
      Usage();
      exitCode = a == "--help" || a == "-h" ? 0 : 2;
      return false;
    }
  }
  if (o.Xyz.empty() != o.Q.empty())
  {
    std::cerr << "--xyz and --q go together\n";
    exitCode = 2;
    return false;
  }
  if (num.Error.empty() && !(o.Factor > 0.0 && o.Steps >= 0 && o.Block >= 0))
  {
    num.Error = "--factor must be positive, --steps and --block at least 0";
  }
  if (!num.Error.empty())
  {
    std::cerr << "curviflow-cspace: " << num.Error << "\n";
    exitCode = 2;
    return false;
  }
  return true;
}

/// The grid of the command line, or the embedded default when it names no data.
vtkSmartPointer<vtkStructuredGrid> LoadGrid(const Options& o, std::string& label)
{
  vtkSmartPointer<vtkStructuredGrid> grid =
    cfexample::ReadCurvilinearGrid(o.Xyz, o.Q, o.Vts, o.Block, label);
  if (o.Xyz.empty() && o.Vts.empty())
  {
    vtkNew<vtkCurvilinearFlowSource> src;
    src->SetCaseToPaperCylinder();
    src->SetDimensions(16, 16, 16);
    src->Update();
    grid = src->GetOutput();
    label = "embedded default: the paper's 16x16x16 cylinder (rigid rotation, axis r = 0, "
            "periodic seam)";
  }
  return grid;
}

/// Runs @p filter on @p grid as the options say; false (with a message) when it fails.
bool Transform(
  vtkStructuredGrid* grid, const Options& o, vtkCToCSpaceResample* filter, double& seconds)
{
  filter->SetInputData(grid);
  if (!o.Array.empty() || grid->GetPointData()->GetArray("Velocity"))
  {
    filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
      o.Array.empty() ? "Velocity" : o.Array.c_str());
  }
  filter->SetSamplingFactor(o.Factor);
  filter->SetOutputDimensions(o.Dims);
  filter->SetPowerOfTwo(o.PowerOfTwo);
  vtkNew<cfexample::ProgressPrinter> progress;
  filter->AddObserver(vtkCommand::ProgressEvent, progress);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  if (!filter->GetExecutive()->Update())
  {
    std::cerr << "the C-Space transformation failed (see the error above)\n";
    return false;
  }
  timer->StopTimer();
  seconds = timer->GetElapsedTime();
  return true;
}

/// Writes the C-Space image and the P-Space grid into @p out; false when it cannot.
bool WriteTransform(vtkImageData* img, vtkStructuredGrid* grid, const std::string& out)
{
  if (!vtksys::SystemTools::MakeDirectory(out))
  {
    std::cerr << "cannot create the output folder " << out << "\n";
    return false;
  }
  vtkNew<vtkXMLImageDataWriter> iw;
  curviflow::UseReadableDataMode(iw);
  iw->SetInputData(img);
  iw->SetFileName((out + "/cspace.vti").c_str());
  vtkNew<vtkXMLStructuredGridWriter> gw;
  curviflow::UseReadableDataMode(gw);
  gw->SetInputData(grid);
  gw->SetFileName((out + "/grid.vts").c_str());
  // (VTK 9.1's XML writers return 1 after "Error opening output file": the error code says.)
  if (!iw->Write() || iw->GetErrorCode() != 0 || !gw->Write() || gw->GetErrorCode() != 0)
  {
    std::cerr << "cannot write into " << out << "\n";
    return false;
  }
  return true;
}

/**
 * The maximum relative error of the C-Space velocity against the grid's analytic
 * "ExactIndexVelocity" over the regular nodes; negative when there is none to compare (no
 * analytic velocity, or texels that are not the nodes).
 */
double AnalyticError(vtkStructuredGrid* grid, vtkImageData* img)
{
  namespace names = curviflow::names;
  int gd[3], td[3];
  grid->GetDimensions(gd);
  img->GetDimensions(td);
  vtkDataArray* exact = grid->GetPointData()->GetArray("ExactIndexVelocity");
  if (!exact || td[0] != gd[0] || td[1] != gd[1] || td[2] != gd[2])
  {
    return -1.0;
  }
  vtkDataArray* vel = img->GetPointData()->GetArray(names::CSpaceVelocity);
  vtkDataArray* sc = img->GetFieldData()->GetArray(names::TextureVelocityScale);
  vtkDataArray* flags = img->GetPointData()->GetArray(names::QualityFlags);
  double err = 0.0, ref = 0.0;
  for (vtkIdType n = 0; n < grid->GetNumberOfPoints(); ++n)
  {
    if (int(flags->GetTuple1(n)) & curviflow::TexelRegularised)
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
  return ref > 0 ? err / ref : 0.0;
}

/**
 * The report of the transformation into @p r; @p umax gets the largest texel speed (texels
 * per time unit). False (with a message) when the image holds no advection field.
 */
bool ReportTransform(vtkStructuredGrid* grid, vtkImageData* img, const std::string& label,
  std::ostringstream& r, double& umax)
{
  namespace names = curviflow::names;
  curviflow::ImageAdvectionField field;
  std::string error;
  if (!curviflow::AdvectionFieldFromImage(img, field, error))
  {
    std::cerr << error << "\n";
    return false;
  }
  const int* td = field.Field.Dims;
  const bool* periodic = field.Field.Periodic;
  const vtkIdType texels = img->GetNumberOfPoints();
  const vtkIdType valid = field.Valid.empty()
    ? texels
    : std::count_if(field.Valid.begin(), field.Valid.end(), [](std::uint8_t v) { return v != 0; });
  umax = field.MaximumTexelSpeed;
  int gd[3];
  grid->GetDimensions(gd);
  r << "CurviFlow C-Space transformation\n"
    << "input:                " << label << "\n"
    << "grid (P-Space):       " << gd[0] << " x " << gd[1] << " x " << gd[2] << " nodes\n"
    << "texture (C-Space):    " << td[0] << " x " << td[1] << " x " << td[2] << " texels\n"
    << "periodic axes (ijk):  " << periodic[0] << " " << periodic[1] << " " << periodic[2] << "\n"
    << "regularised nodes:    " << Count(img, names::RegularisedNodes) << "\n"
    << "degenerate cells:     " << Count(img, names::DegenerateCells) << "\n"
    << "folded cells:         " << Count(img, names::FoldedCells) << "\n"
    << "blanked nodes:        " << Count(img, names::BlankedNodes) << "\n"
    << "valid texels:         " << valid << " of " << texels << "\n"
    << "max |u| (texels/time): " << umax
    << "  => one-texel (CFL) step dt = " << (umax > 0 ? 1.0 / umax : 0.0) << "\n";
  const double analytic = AnalyticError(grid, img);
  if (analytic >= 0.0)
  {
    r << "error vs analytic:    " << analytic
      << " (max relative, regular nodes; second-order central differences)\n";
  }
  return true;
}

/**
 * Texture advection in C-Space (CPU reference): white noise with a fading dye trail
 * injected at the centre of the index space, one CFL step (1 / @p umax) at a time. Writes the
 * advected texture and reports into @p r; false (with a message) when either fails.
 */
bool AdvectAndReport(
  vtkImageData* img, vtkStructuredGrid* grid, const Options& o, double umax, std::ostringstream& r)
{
  int gd[3];
  grid->GetDimensions(gd);
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputData(img);
  adv->SetInitialTexture(vtkTextureAdvection::DYE_SPHERE);
  double center[3];
  for (int c = 0; c < 3; ++c)
    center[c] = 0.5 * (gd[c] - 1);
  adv->SetDyeCenter(center);
  adv->SetDyeRadius(DyeRadiusFraction * std::max({ gd[0], gd[1], gd[2] }));
  adv->ContinuousInjectionOn();
  adv->SetAttenuation(DyeFading);
  adv->SetNumberOfSteps(o.Steps);
  adv->SetTimeStep(umax > 0 ? 1.0 / umax : 1.0);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  if (!adv->GetExecutive()->Update())
  {
    std::cerr << "the texture advection failed\n";
    return false;
  }
  timer->StopTimer();
  vtkNew<vtkXMLImageDataWriter> aw;
  curviflow::UseReadableDataMode(aw);
  aw->SetInputData(adv->GetOutput());
  aw->SetFileName((o.Out + "/advected.vti").c_str());
  if (!aw->Write() || aw->GetErrorCode() != 0)
  {
    std::cerr << "cannot write " << o.Out << "/advected.vti\n";
    return false;
  }
  double range[2];
  adv->GetOutput()->GetPointData()->GetScalars()->GetRange(range);
  const std::string& out = o.Out;
  r << "texture advection:    " << o.Steps << " RK4 steps of one CFL step ("
    << adv->GetLastBackend() << "), dye trail with 4 % fading per step, value range [" << range[0]
    << ", " << range[1] << "], " << timer->GetElapsedTime() << " s\n"
    << "wrote:                " << out << "/cspace.vti, " << out << "/advected.vti, " << out
    << "/grid.vts, " << out << "/report.txt\n";
  return true;
}
}

int main(int argc, char* argv[])
{
  Options o;
  int exitCode = 0;
  if (!ParseOptions(argc, argv, o, exitCode))
  {
    return exitCode;
  }
  std::string label;
  vtkSmartPointer<vtkStructuredGrid> grid = LoadGrid(o, label);
  if (!grid || grid->GetNumberOfPoints() == 0)
  {
    std::cerr << "could not read a structured grid from " << label << "\n";
    return 1;
  }
  vtkNew<vtkCToCSpaceResample> filter;
  double transformSeconds = 0.0;
  if (!Transform(grid, o, filter, transformSeconds))
  {
    return 1;
  }
  vtkImageData* img = vtkImageData::SafeDownCast(filter->GetOutputDataObject(0));
  std::ostringstream r;
  double umax = 0.0;
  if (!WriteTransform(img, grid, o.Out) || !ReportTransform(grid, img, label, r, umax))
  {
    return 1;
  }
  r << "transform time:       " << transformSeconds << " s\n";
  if (!AdvectAndReport(img, grid, o, umax, r))
  {
    return 1;
  }
  return cfexample::WriteReport(r.str(), o.Out + "/report.txt") ? 0 : 1;
}
