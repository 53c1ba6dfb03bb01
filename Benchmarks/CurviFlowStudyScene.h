// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowStudyScene.h
 * @brief The slice benchmarks' scene: one volume with a blue-to-yellow colour table and a linear
 * opacity ramp in a render window without multisampling, and the median frame time after a
 * warm-up with the last frame's pixels (BenchSliceStudy, BenchSliceScaling).
 */
#ifndef CurviFlowStudyScene_h
#define CurviFlowStudyScene_h

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <cmath>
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

} // namespace cfstudy

#endif
