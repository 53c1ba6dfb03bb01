// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowScalarCylinder.h
 * @brief Tests' cylinder grid moved and scaled in double precision, with a smooth point
 * scalar "s" of the untransformed points, the volume property it is rendered with, and a scene
 * that renders it; the pictures of a transformed grid are compared with the untransformed one's.
 */
#ifndef CurviFlowScalarCylinder_h
#define CurviFlowScalarCylinder_h

#include "vtkColorTransferFunction.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <array>
#include <cmath>

namespace cftest
{
/// The cylinder of @p dims nodes with double points x * @p scale + @p shift and "s".
inline vtkSmartPointer<vtkStructuredGrid> ScalarCylinder(
  const std::array<int, 3>& dims, double scale, const std::array<double, 3>& shift)
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToCylinder();
  src->SetDimensions(dims[0], dims[1], dims[2]);
  src->Update();
  auto grid = vtkSmartPointer<vtkStructuredGrid>::New();
  grid->DeepCopy(src->GetOutput());
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> s;
  s->SetName("s");
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
  {
    double x[3];
    src->GetOutput()->GetPoint(p, x);
    s->InsertNextValue(float(0.5 + 0.5 * std::sin(4.0 * x[0]) * std::cos(3.0 * x[1] + x[2])));
    pts->InsertNextPoint(x[0] * scale + shift[0], x[1] * scale + shift[1], x[2] * scale + shift[2]);
  }
  grid->SetPoints(pts);
  grid->GetPointData()->AddArray(s);
  return grid;
}

/// Blue to yellow, opacity 0.05 to 0.6 per @p unit, linear interpolation.
inline void ScalarCylinderProperty(vtkVolumeProperty* prop, double unit)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.1, 0.3, 1.0);
  color->AddRGBPoint(1.0, 1.0, 0.8, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.05);
  opacity->AddPoint(1.0, 0.6);
  prop->SetColor(color);
  prop->SetScalarOpacity(opacity);
  prop->SetInterpolationTypeToLinear();
  prop->SetScalarOpacityUnitDistance(unit);
}
/// An offscreen window of @p size pixels with one renderer showing point array @p array of
/// @p grid through a slice mapper with ScalarCylinderProperty (@p unit).
struct ScalarScene
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkCurvilinearSliceMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;

  ScalarScene(vtkDataObject* grid, const char* array, double unit, int size)
  {
    this->Mapper->SetInputDataObject(grid);
    this->Mapper->SelectScalarArray(array);
    this->Mapper->SetScalarModeToUsePointFieldData();
    ScalarCylinderProperty(this->Property, unit);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Window->SetSize(size, size);
    this->Window->SetMultiSamples(0);
    this->Window->SetOffScreenRendering(1);
    this->Window->AddRenderer(this->Renderer);
  }
};
} // namespace cftest

#endif
