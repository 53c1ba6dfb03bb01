// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowTextureLook.h"

#include "CurviFlowPipelineDefaults.h"

#include "CurviFlowSeedRegion.h"
#include "vtkCurviFlowOpacityFocus.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkExecutive.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkStructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <algorithm>

namespace curviflow
{
namespace
{
/// A saturated rainbow ("jet", as CFD codes colour speed) over [lo, hi]: no light grey that
/// the lit walls would swallow.
void Jet(vtkColorTransferFunction* color, double lo, double hi)
{
  constexpr double jet[6][4] = { { 0.0, 0.0, 0.0, 0.56 }, { 0.125, 0.0, 0.0, 1.0 },
    { 0.375, 0.0, 1.0, 1.0 }, { 0.625, 1.0, 1.0, 0.0 }, { 0.875, 1.0, 0.0, 0.0 },
    { 1.0, 0.5, 0.0, 0.0 } };
  double first[6];
  if (color->GetSize() == 6 && color->GetNodeValue(0, first) && first[0] == lo &&
    color->GetNodeValue(5, first) && first[0] == hi)
    return; // (as it is: no new transfer table)
  color->RemoveAllPoints();
  for (const auto& p : jet)
    color->AddRGBPoint(lo + p[0] * (hi - lo), p[1], p[2], p[3]);
}

/// The dye's colours over the texture's values in [0, 1].
void DyeColors(vtkColorTransferFunction* color)
{
  double first[6];
  if (color->GetSize() == 3 && color->GetNodeValue(0, first) && first[0] == 0.0 && first[1] == 0.05)
    return; // (as it is)
  color->RemoveAllPoints();
  color->AddRGBPoint(0.0, 0.05, 0.15, 0.6);
  color->AddRGBPoint(0.5, 0.2, 0.8, 0.9);
  color->AddRGBPoint(1.0, 1.0, 0.95, 0.6);
}

/// The opacity ramp: 0 up to @p threshold, rising to @p top at 1.
void Ramp(vtkPiecewiseFunction* opacity, double threshold, double top)
{
  double node[4];
  if (opacity->GetSize() == 3 && opacity->GetNodeValue(1, node) == 1 && node[0] == threshold &&
    opacity->GetNodeValue(2, node) == 1 && node[1] == top)
    return; // (as it is)
  opacity->RemoveAllPoints();
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(threshold, 0.0);
  opacity->AddPoint(1.0, top);
}
} // namespace

TextureLook::TextureLook() = default;
TextureLook::~TextureLook() = default;

bool TextureLook::Apply(const std::vector<vtkStructuredGrid*>& grids, const LookSettings& s,
  vtkVolumeProperty* property, std::string& error)
{
  if (!s.ColorArray.empty())
  {
    // Colour by a grid array (its magnitude) over its range in all blocks.
    double range[2] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
    for (vtkStructuredGrid* g : grids)
    {
      vtkDataArray* c = g->GetPointData()->GetArray(s.ColorArray.c_str());
      if (!c)
      {
        error = "The grid has no point array '" + s.ColorArray + "'.";
        return false;
      }
      double cr[2];
      c->GetRange(cr, c->GetNumberOfComponents() > 1 ? -1 : 0);
      range[0] = std::min(range[0], cr[0]);
      range[1] = std::max(range[1], cr[1]);
    }
    if (!s.Colors)
      Jet(this->Colors, range[0], range[1]);
  }
  else if (!s.Colors)
  {
    DyeColors(this->Colors);
  }
  vtkColorTransferFunction* colors = s.Colors ? s.Colors : this->Colors.GetPointer();
  if (property->GetRGBTransferFunction(0) != colors)
    property->SetColor(colors);
  if (!s.Opacity)
    Ramp(this->Opacity, s.OpacityThreshold, s.TextureOpacity);
  vtkPiecewiseFunction* opacity = s.Opacity ? s.Opacity : this->Opacity.GetPointer();
  if (property->GetScalarOpacity(0) != opacity)
    property->SetScalarOpacity(opacity);
  return true;
}

Coloring ColoringOf(vtkVolumeProperty* property, const std::string& pointArray)
{
  Coloring c;
  auto* colors =
    vtkDiscretizableColorTransferFunction::SafeDownCast(property->GetRGBTransferFunction(0));
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  const bool byArray = !pointArray.empty();
  c.ColorArray = pointArray;
  c.Colors = colors;
  c.Opacity = byArray || !colors ? nullptr : opacity;
  c.Focus = byArray && colors && colors->GetEnableOpacityMapping() ? opacity : nullptr;
  return c;
}
void TextureLook::SetMaterial(vtkVolumeProperty* property)
{
  property->SetInterpolationTypeToLinear();
  property->SetAmbient(defaults::ShadeAmbient);
  property->SetDiffuse(defaults::ShadeDiffuse);
  property->SetSpecular(defaults::ShadeSpecular);
  property->SetSpecularPower(defaults::ShadeSpecularPower);
}

bool TextureLook::ApplyFocus(vtkCurviFlowOpacityFocus* stage, vtkCurvilinearSliceMapper* mapper,
  vtkAlgorithmOutput* grid, std::string& summary, std::string& error)
{
  summary.clear();
  stage->SetInputConnection(grid);
  const bool none = stage->GetFeature() == vtkCurviFlowOpacityFocus::NO_FOCUS;
  mapper->SetInputConnection(none ? grid : stage->GetOutputPort());
  if (none)
  {
    mapper->SetOpacityModulationArrayName(nullptr);
    return true;
  }
  if (!stage->GetExecutive()->Update())
  {
    error = std::string("The focus failed: ") + stage->GetLastError();
    return false;
  }
  mapper->SetOpacityModulationArrayName(stage->IsActive() ? FocusArrayName : nullptr);
  mapper->SetOpacityModulationRange(0.0, stage->IsActive() ? stage->GetTop() : 1.0);
  summary = stage->Describe();
  return true;
}
} // namespace curviflow
