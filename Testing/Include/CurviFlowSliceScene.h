// SPDX-License-Identifier: BSD-3-Clause
// A small scene around one vtkCurvilinearSliceMapper, shared by the mapper's tests: a blue to
// red colour map, opacity 0 to 0.5 over [0, 1], linear interpolation, a square window.
#ifndef CurviFlowSliceScene_h
#define CurviFlowSliceScene_h

#include "CurviFlowImageCompare.h"
#include "vtkColorTransferFunction.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <vector>

namespace cftest
{
struct SliceScene
{
  vtkNew<vtkCurvilinearSliceMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkColorTransferFunction> Color;
  vtkNew<vtkPiecewiseFunction> Opacity;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;

  explicit SliceScene(int size = 64)
  {
    this->Color->AddRGBPoint(0.0, 0, 0, 1);
    this->Color->AddRGBPoint(1.0, 1, 0, 0);
    this->Opacity->AddPoint(0.0, 0.0);
    this->Opacity->AddPoint(1.0, 0.5);
    this->Property->SetColor(this->Color);
    this->Property->SetScalarOpacity(this->Opacity);
    this->Property->SetInterpolationTypeToLinear();
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Window->AddRenderer(this->Renderer);
    this->Window->SetSize(size, size);
  }

  /// Reset the camera, render, and capture the window's pixels.
  std::vector<unsigned char> Render()
  {
    this->Renderer->ResetCamera();
    this->Window->Render();
    return Capture(this->Window);
  }
};
}

#endif
