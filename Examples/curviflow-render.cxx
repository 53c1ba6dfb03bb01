// SPDX-License-Identifier: BSD-3-Clause
// curviflow-render: the main job. Reads a curvilinear data set (PLOT3D xyz + q with
// auto-detection, or a .vts file) -- or, with no data argument, the embedded synthetic case --
// and runs P-Space -> C-Space resampling, texture advection and viewport-aligned slicing
// offscreen, writing a PNG (or, with --frames, a PNG sequence of the moving flow) and a report.
#include "CurviFlowExampleIO.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkOpenGLTextureAdvection.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiBlockPLOT3DReader.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLStructuredGridReader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace
{
void Usage()
{
  std::cerr
    << "usage: curviflow-render [options]\n"
       "  --xyz FILE --q FILE     PLOT3D grid and solution (auto-detected; velocity = fn 200)\n"
       "  --vts FILE              a vtkStructuredGrid file with point vectors\n"
       "  --array NAME            vector array (default Velocity or the active vectors)\n"
       "  --block N|all           block of a multi-block PLOT3D file (default all)\n"
       "  --mode percell|clustered|boundary  slicing mode (default percell)\n"
       "  --cluster A B C         cells per cluster (default 2 2 2)\n"
       "  --depth N               boundary-subdivision depth (default 2)\n"
       "  --color ARRAY           colour by this grid array (its magnitude; opacity: the dye)\n"
       "  --samples N             slices over the depth range (default 256)\n"
       "  --factor F              C-Space oversampling factor (default 1)\n"
       "  --steps N               advection steps before the first frame (default 120)\n"
       "  --dt C                  time step in CFL units (default 3; any step is stable)\n"
       "  --rake X0 Y0 Z0 X1 Y1 Z1  dye rake in P-Space (default for your data: sparse noise\n"
       "                          spots re-injected every step, streaks along the flow)\n"
       "  --spots F               fraction of texels that are noise spots (default 0.02)\n"
       "  --dye-box I0 I1 J0 J1 K0 K1  dye box in C-Space (node-index units) instead of a rake\n"
       "  --seeds N               seed points along the rake (default 7)\n"
       "  --dye-radius R          dye radius around each seed, index units (default 1.0)\n"
       "  --fade A                per-step fading of the dye trail (default 0.012)\n"
       "  --azimuth D --elevation D --zoom Z   camera (defaults 0 25 1.3)\n"
       "  --size W H              image size (default 600 450)\n"
       "  --frames N              write N frames, advancing --steps-per-frame steps each\n"
       "  --steps-per-frame K     (default 4)\n"
       "  --out DIR               output folder (default out)\n";
}

}

int main(int argc, char* argv[])
{
  std::string xyz, q, vts, array, out = "out", mode = "percell";
  int cluster[3] = { 2, 2, 2 }, samples = 256, steps = 120, frames = 0, perFrame = 4;
  int block = -1, depth = 2, rakeSeeds = 7; // block -1: all blocks
  double dyeRadius = 1.0, spots = 0.02;
  std::string colorArray;
  int size[2] = { 600, 450 };
  double factor = 1.0, dtCfl = 3.0, fade = 0.012, azimuth = 0.0, elevation = 25.0, zoom = 1.3;
  bool rake = false, dyeBox = false;
  double box[6] = { 0, 0, 0, 0, 0, 0 };
  double rakePts[6] = { 0, 0, 0, 0, 0, 0 };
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
    else if (a == "--mode")
      mode = next();
    else if (a == "--seeds")
      rakeSeeds = std::atoi(next());
    else if (a == "--dye-radius")
      dyeRadius = std::atof(next());
    else if (a == "--spots")
      spots = std::atof(next());
    else if (a == "--block")
    {
      const std::string b = next();
      block = b == "all" ? -1 : std::atoi(b.c_str());
    }
    else if (a == "--depth")
      depth = std::atoi(next());
    else if (a == "--color")
      colorArray = next();
    else if (a == "--cluster")
      for (int c = 0; c < 3; ++c)
        cluster[c] = std::atoi(next());
    else if (a == "--samples")
      samples = std::atoi(next());
    else if (a == "--factor")
      factor = std::atof(next());
    else if (a == "--steps")
      steps = std::atoi(next());
    else if (a == "--dt")
      dtCfl = std::atof(next());
    else if (a == "--dye-box")
    {
      dyeBox = true; // the last of --dye-box and --rake counts
      rake = false;
      for (double& b : box)
        b = std::atof(next());
    }
    else if (a == "--rake")
    {
      rake = true;
      dyeBox = false;
      for (double& v : rakePts)
        v = std::atof(next());
    }
    else if (a == "--fade")
      fade = std::atof(next());
    else if (a == "--azimuth")
      azimuth = std::atof(next());
    else if (a == "--elevation")
      elevation = std::atof(next());
    else if (a == "--zoom")
      zoom = std::atof(next());
    else if (a == "--size")
    {
      size[0] = std::atoi(next());
      size[1] = std::atoi(next());
    }
    else if (a == "--frames")
      frames = std::atoi(next());
    else if (a == "--steps-per-frame")
      perFrame = std::atoi(next());
    else if (a == "--out")
      out = next();
    else
    {
      Usage();
      return (a == "--help" || a == "-h") ? 0 : 2;
    }
  }
  if (xyz.empty() != q.empty() ||
    (mode != "percell" && mode != "clustered" && mode != "boundary") || samples < 2 || depth < 0 ||
    depth > 8 || rakeSeeds < 1 || !(dyeRadius > 0))
  {
    Usage();
    return 2;
  }

  // The grid.
  std::string label;
  vtkSmartPointer<vtkStructuredGrid> grid;
  // Several blocks of a PLOT3D file go to the mapper together (global planes, one picture);
  // each is resampled and advected on its own (in C-Space dye boxes: a P-Space rake needs a
  // single block).
  vtkSmartPointer<vtkMultiBlockDataSet> multi;
  if (!xyz.empty() && block < 0)
  {
    multi = cfdata::ReadPlot3DBlocks(xyz, q);
    label = xyz;
    if (multi && multi->GetNumberOfBlocks() == 1)
    {
      grid = vtkStructuredGrid::SafeDownCast(multi->GetBlock(0));
      multi = nullptr;
    }
    else if (multi && rake)
    {
      std::cerr << "a P-Space rake needs one block: add --block N (this file has "
                << multi->GetNumberOfBlocks() << " blocks)\n";
      return 2;
    }
  }
  else
  {
    grid = cfexample::ReadCurvilinearGrid(xyz, q, vts, std::max(block, 0), label);
  }
  if (multi)
  {
    grid = vtkStructuredGrid::SafeDownCast(multi->GetBlock(0)); // for the defaults below
  }
  if (xyz.empty() && vts.empty())
  {
    vtkNew<vtkCurvilinearFlowSource> src;
    src->SetCaseToPotentialCylinder();
    src->SetInnerRadius(0.5);
    src->SetOuterRadius(2.5);
    src->SetHeight(1.0);
    src->SetDimensions(33, 97, 9);
    src->Update();
    grid = src->GetOutput();
    label = "embedded default: potential flow around a circular cylinder on a 33x97x9 O-grid";
    if (!rake && !dyeBox)
    {
      // A rake of dye upstream of the cylinder, across the flow.
      rake = true;
      const double pts[6] = { -2.0, -1.4, 0.5, -2.0, 1.4, 0.5 };
      std::copy(pts, pts + 6, rakePts);
    }
  }
  if (!grid || grid->GetNumberOfPoints() == 0)
  {
    std::cerr << "could not read a structured grid from " << label << "\n";
    return 1;
  }
  vtkNew<cfexample::ProgressPrinter> progress;

  // P-Space -> C-Space.
  vtkNew<vtkCToCSpaceResample> cspace;
  vtkDataObject* input = multi ? static_cast<vtkDataObject*>(multi) : grid.GetPointer();
  cspace->SetInputData(input);
  if (!array.empty() || grid->GetPointData()->GetArray("Velocity"))
    cspace->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, array.empty() ? "Velocity" : array.c_str());
  cspace->SetSamplingFactor(factor);
  cspace->AddObserver(vtkCommand::ProgressEvent, progress);
  if (!cspace->GetExecutive()->Update())
  {
    std::cerr << "the C-Space transformation failed\n";
    return 1;
  }
  // The grid blocks and their C-Space images.
  std::vector<vtkStructuredGrid*> grids;
  std::vector<vtkImageData*> images;
  if (multi)
  {
    auto* out = vtkMultiBlockDataSet::SafeDownCast(cspace->GetOutputDataObject(0));
    for (unsigned int b = 0; b < multi->GetNumberOfBlocks(); ++b)
    {
      auto* g = vtkStructuredGrid::SafeDownCast(multi->GetBlock(b));
      auto* i = out ? vtkImageData::SafeDownCast(out->GetBlock(b)) : nullptr;
      if (g && i)
      {
        grids.push_back(g);
        images.push_back(i);
      }
    }
  }
  else
  {
    grids.push_back(grid);
    images.push_back(vtkImageData::SafeDownCast(cspace->GetOutputDataObject(0)));
  }
  if (images.empty() || !images[0])
  {
    std::cerr << "the C-Space transformation gave no image\n";
    return 1;
  }
  vtkImageData* img = images[0];
  int td[3], gd[3];
  img->GetDimensions(td);
  grid->GetDimensions(gd);
  double umax = 0.0; // the fastest texel of all blocks sets the CFL step
  for (vtkImageData* image : images)
  {
    int d[3];
    image->GetDimensions(d);
    vtkDataArray* vel = image->GetPointData()->GetArray("CSpaceVelocity");
    for (vtkIdType t = 0; t < vel->GetNumberOfTuples(); ++t)
      for (int c = 0; c < 3; ++c)
        umax = std::max(umax, std::abs(vel->GetComponent(t, c)) * d[c]);
  }
  const double dt = dtCfl * (umax > 0 ? 1.0 / umax : 1.0);

  // Texture advection (GPU when a context is usable, else the CPU).
  vtkNew<vtkOpenGLTextureAdvection> adv;
  adv->SetInputConnection(cspace->GetOutputPort()); // a multiblock is advected block by block
  vtkNew<vtkPolyData> seeds;
  if (rake)
  {
    // Separate seed points along the rake (vertices, not a line: a line would be sampled
    // densely into one sheet of dye): each leaves its own streak.
    vtkNew<vtkPoints> p;
    vtkNew<vtkCellArray> v;
    for (int s = 0; s < rakeSeeds; ++s)
    {
      const double w = rakeSeeds > 1 ? s / (rakeSeeds - 1.0) : 0.5;
      p->InsertNextPoint(rakePts[0] + w * (rakePts[3] - rakePts[0]),
        rakePts[1] + w * (rakePts[4] - rakePts[1]), rakePts[2] + w * (rakePts[5] - rakePts[2]));
      const vtkIdType id = s;
      v->InsertNextCell(1, &id);
    }
    seeds->SetPoints(p);
    seeds->SetVerts(v);
    adv->SetGridData(grid);
    adv->SetSeedData(seeds);
    adv->SetInitialTexture(vtkTextureAdvection::DYE_SEEDS);
    adv->SetDyeRadius(dyeRadius);
  }
  else
  {
    if (dyeBox)
    {
      adv->SetInitialTexture(vtkTextureAdvection::DYE_BOX);
      adv->SetDyeBox(box);
    }
    else
    {
      // The dense texture: sparse noise spots, re-injected every step, each leaving a fading
      // streak along the flow, in every block.
      adv->SetInitialTexture(vtkTextureAdvection::SPARSE_NOISE);
      adv->SetSpotDensity(spots);
    }
  }
  adv->ContinuousInjectionOn();
  adv->SetAttenuation(fade);
  adv->SetTimeStep(dt);
  adv->SetNumberOfSteps(steps);
  adv->AddObserver(vtkCommand::ProgressEvent, progress);
  adv->Update();

  // The picture.
  vtkNew<vtkCurvilinearSliceMapper> mapper;
  mapper->SetInputDataObject(input);
  mapper->SetTextureConnection(adv->GetOutputPort());
  mapper->SetMode(mode == "percell" ? vtkCurvilinearSliceMapper::PER_CELL
      : mode == "clustered"         ? vtkCurvilinearSliceMapper::CLUSTERED
                                    : vtkCurvilinearSliceMapper::BOUNDARY_SUBDIVISION);
  mapper->SetClusterSize(cluster);
  mapper->SetSubdivisionDepth(depth);
  double bounds[6];
  mapper->GetBounds(bounds); // all blocks
  const double diag = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  mapper->SetSampleDistance(diag / samples);
  vtkNew<vtkColorTransferFunction> color;
  if (!colorArray.empty())
  {
    // Colour by a grid array (its magnitude), cool to warm over its range.
    vtkDataArray* c = grid->GetPointData()->GetArray(colorArray.c_str());
    if (!c)
    {
      std::cerr << "the grid has no point array '" << colorArray << "'\n";
      return 1;
    }
    double cr[2];
    c->GetRange(cr, c->GetNumberOfComponents() > 1 ? -1 : 0);
    color->AddRGBPoint(cr[0], 0.23, 0.30, 0.75);
    color->AddRGBPoint(0.5 * (cr[0] + cr[1]), 0.87, 0.87, 0.87);
    color->AddRGBPoint(cr[1], 0.71, 0.02, 0.15);
    mapper->SetColorArrayName(colorArray.c_str());
  }
  else
  {
    color->AddRGBPoint(0.0, 0.05, 0.15, 0.6);
    color->AddRGBPoint(0.5, 0.2, 0.8, 0.9);
    color->AddRGBPoint(1.0, 1.0, 0.95, 0.6);
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.05, 0.0);
  opacity->AddPoint(1.0, 0.9);
  vtkNew<vtkVolumeProperty> prop;
  prop->SetColor(color);
  prop->SetScalarOpacity(opacity);
  prop->SetInterpolationTypeToLinear();
  prop->SetScalarOpacityUnitDistance(diag / 100.0);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(prop);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0.02, 0.02, 0.05);
  ren->AddVolume(volume);
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->SetSize(size[0], size[1]);
  win->AddRenderer(ren);
  adv->SetRenderWindow(win);
  ren->ResetCamera();
  ren->GetActiveCamera()->Azimuth(azimuth);
  ren->GetActiveCamera()->Elevation(elevation);
  ren->GetActiveCamera()->OrthogonalizeViewUp();
  ren->GetActiveCamera()->Zoom(zoom);
  ren->ResetCameraClippingRange();
  mkdir(out.c_str(), 0755);
  auto save = [&](const std::string& file)
  {
    win->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(win);
    grab->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> w;
    w->SetInputConnection(grab->GetOutputPort());
    w->SetFileName(file.c_str());
    w->Write();
  };
  std::vector<std::string> written;
  if (frames <= 0)
  {
    save(out + "/curviflow.png");
    written.push_back(out + "/curviflow.png");
  }
  // Frames: the mapper advances the GPU advection perFrame steps per frame (the texture stays
  // on the GPU); on the CPU backend every frame re-runs the advection with more steps.
  // (The mapper animates single grids; blocks re-run their advection per frame.)
  const bool onGPU = std::string(adv->GetLastBackend()) == "GPU" && !multi;
  if (frames > 0 && onGPU)
  {
    mapper->SetAnimation(adv);
    mapper->SetStepsPerFrame(0); // the first frame shows the state after --steps
  }
  for (int f = 0; f < frames; ++f)
  {
    if (onGPU)
      mapper->SetStepsPerFrame(f == 0 ? 0 : perFrame);
    else
      adv->SetNumberOfSteps(steps + f * perFrame);
    char name[64];
    std::snprintf(name, sizeof(name), "/curviflow-%04d.png", f);
    save(out + name);
    written.push_back(out + name);
    std::cerr << "\rframe " << f + 1 << "/" << frames << std::flush;
  }
  if (frames > 0)
    std::cerr << "\n";

  std::ostringstream r;
  r << "CurviFlow render\n"
    << "input:            " << label << "\n"
    << "grid (P-Space):   "
    << (grids.size() > 1 ? std::to_string(grids.size()) + " blocks, first " : "") << gd[0] << " x "
    << gd[1] << " x " << gd[2] << " nodes\n"
    << "texture (C-Space): " << td[0] << " x " << td[1] << " x " << td[2] << " texels, periodic "
    << img->GetFieldData()->GetArray("PeriodicAxes")->GetTuple1(0)
    << img->GetFieldData()->GetArray("PeriodicAxes")->GetTuple1(1)
    << img->GetFieldData()->GetArray("PeriodicAxes")->GetTuple1(2) << "\n"
    << "advection:        " << steps << " RK4 steps of " << dtCfl << " CFL on the "
    << adv->GetLastBackend()
    << (rake        ? ", P-Space rake of dye"
           : dyeBox ? ", C-Space dye box"
                    : ", sparse noise spots")
    << ", fading " << fade << " per step\n"
    << "slicing:          " << mode
    << (mode == "clustered" ? " " + std::to_string(cluster[0]) + "x" + std::to_string(cluster[1]) +
             "x" + std::to_string(cluster[2])
                            : std::string())
    << (mode == "boundary" ? " depth " + std::to_string(depth) : std::string())
    << (colorArray.empty() ? std::string() : ", coloured by |" + colorArray + "|") << ", "
    << samples << " slices per diagonal, " << mapper->GetLastTriangleCount()
    << " triangles in the last frame\n"
    << "wrote:            ";
  for (const auto& w : written)
    r << w << " ";
  r << out << "/render-report.txt\n";
  std::cout << r.str();
  std::ofstream(out + "/render-report.txt") << r.str();
  return 0;
}
