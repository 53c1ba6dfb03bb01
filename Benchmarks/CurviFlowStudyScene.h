// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowStudyScene.h
 * @brief The slice benchmarks' scene: one volume with a blue-to-yellow colour table and a linear
 * opacity ramp in a render window without multisampling, and the median frame time after a
 * warm-up with the last frame's pixels (BenchSliceStudy, BenchSliceScaling, BenchSliceFragments);
 * the noise textures, the pixel coverage and the three slicings the frame-time benchmarks
 * compare (BenchSliceMapper too).
 */
#ifndef CurviFlowStudyScene_h
#define CurviFlowStudyScene_h

#include "CurviFlowData.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"
#include "vtkTextureAdvection.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

namespace cfstudy
{
/// Frames timed after the warm-up.
constexpr int TimedFrames = 3;
/// Degrees the study's camera is turned up and round from the default view.
constexpr double ViewTurn = 30.0;

struct Scene
{
  vtkNew<vtkColorTransferFunction> Color;
  vtkNew<vtkPiecewiseFunction> Opacity;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;

  explicit Scene(int width)
  {
    this->Color->AddRGBPoint(0.0, 0.2, 0.3, 0.9);
    this->Color->AddRGBPoint(1.0, 1.0, 0.85, 0.2);
    this->Opacity->AddPoint(0.0, 0.0);
    this->Opacity->AddPoint(1.0, 0.7);
    this->Property->SetColor(this->Color);
    this->Property->SetScalarOpacity(this->Opacity);
    this->Property->SetInterpolationTypeToLinear();
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Window->SetSize(width, width);
    this->Window->SetMultiSamples(0);
    this->Window->AddRenderer(this->Renderer);
  }

  /// The study's view of @p bounds: a parallel camera turned 30 degrees up and round, and an
  /// opacity unit distance of @p unitFraction of the bounds' diagonal.
  void ParallelView(const double bounds[6], double unitFraction)
  {
    vtkCamera* cam = this->Renderer->GetActiveCamera();
    cam->ParallelProjectionOn();
    this->Renderer->ResetCamera();
    cam->Elevation(ViewTurn);
    cam->Azimuth(ViewTurn);
    this->Renderer->ResetCamera();
    this->Property->SetScalarOpacityUnitDistance(unitFraction *
      std::sqrt(std::pow(bounds[1] - bounds[0], 2) + std::pow(bounds[3] - bounds[2], 2) +
        std::pow(bounds[5] - bounds[4], 2)));
  }

  /// Median seconds of @p frames frames after a warm-up (none for one frame); the last
  /// frame's pixels.
  double Time(std::vector<unsigned char>& pixels, int frames = TimedFrames)
  {
    if (frames > 1)
    {
      this->Window->Render();
    }
    std::vector<double> t;
    for (int f = 0; f < frames; ++f)
    {
      const auto t0 = std::chrono::steady_clock::now();
      this->Window->Render();
      t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    vtkNew<vtkUnsignedCharArray> rgb;
    this->Window->GetPixelData(
      0, 0, this->Window->GetSize()[0] - 1, this->Window->GetSize()[1] - 1, 0, rgb);
    pixels.assign(rgb->GetPointer(0), rgb->GetPointer(0) + rgb->GetNumberOfValues());
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
  }
};

/// A slicing of vtkCurvilinearSliceMapper: its mode and cluster size.
struct Slicing
{
  const char* Label;
  int Mode;
  int Cluster[3];
};
/// Per cell, 4x4x4 clusters and adaptive clusters (tau 1 px, the mapper's default).
inline const Slicing (&ThreeSlicings())[3]
{
  static const Slicing slicings[3] = { { "PerCell", vtkCurvilinearSliceMapper::PER_CELL,
                                         { 1, 1, 1 } },
    { "Clustered 4x4x4", vtkCurvilinearSliceMapper::CLUSTERED, { 4, 4, 4 } },
    { "Adaptive tau 1 px", vtkCurvilinearSliceMapper::ADAPTIVE, { 1, 1, 1 } } };
  return slicings;
}

/// The blunt fin of @p dataDir (@p bluntFin true), else the synthetic O-grid of as many nodes
/// (40x32x32); @p name says which.
inline vtkSmartPointer<vtkStructuredGrid> BluntFinOrOGrid(
  const std::string& dataDir, std::string& name, bool& bluntFin)
{
  vtkSmartPointer<vtkStructuredGrid> grid =
    cfdata::ReadPlot3D(dataDir + "/bluntfin/bluntfinxyz.bin", dataDir + "/bluntfin/bluntfinq.bin");
  bluntFin = grid != nullptr;
  name = bluntFin ? "blunt fin 40x32x32" : "synthetic O-grid 40x32x32 (no shared/data)";
  if (!grid)
  {
    vtkNew<vtkCurvilinearFlowSource> src;
    src->SetCaseToPotentialCylinder();
    src->SetDimensions(40, 32, 32);
    src->Update();
    grid = src->GetOutput();
  }
  return grid;
}

/// The texture of @p grid (one texel per node): 10 steps of dense white noise or sparse spots.
inline vtkSmartPointer<vtkImageData> NoiseTexture(vtkStructuredGrid* grid, bool sparse)
{
  vtkNew<vtkCToCSpaceResample> cs;
  cs->SetInputData(grid);
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputConnection(cs->GetOutputPort());
  adv->SetInitialTexture(
    sparse ? vtkTextureAdvection::SPARSE_NOISE : vtkTextureAdvection::WHITE_NOISE);
  adv->SetSpotDensity(0.01);
  adv->SetNumberOfSteps(10);
  adv->Update();
  return vtkSmartPointer<vtkImageData>(adv->GetOutput());
}

/// The share of @p rgb's pixels that are not background (a channel above 2 levels).
inline double Coverage(const std::vector<unsigned char>& rgb)
{
  std::size_t covered = 0;
  for (std::size_t p = 0; p + 2 < rgb.size(); p += 3)
  {
    covered += (rgb[p] > 2 || rgb[p + 1] > 2 || rgb[p + 2] > 2) ? 1 : 0;
  }
  return double(covered) / std::max<std::size_t>(rgb.size() / 3, 1);
}

} // namespace cfstudy

#endif
