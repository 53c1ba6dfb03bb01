// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowTextureLook.h
 * @brief The texture's colours and opacity for vtkCurviFlowPipeline: its own functions (a
 * saturated rainbow over a colouring array's range, or the dye's colours, and the opacity
 * ramp), or the caller's; and how a volume property coloured the way ParaView colours (a
 * discretizable colour function with or without opacity mapping) maps onto those settings.
 */
#ifndef CurviFlowTextureLook_h
#define CurviFlowTextureLook_h

#include "CurviFlowRenderingModule.h" // for export macro
#include "vtkNew.h"

#include <string>
#include <vector>

class vtkAlgorithmOutput;
class vtkColorTransferFunction;
class vtkCurviFlowOpacityFocus;
class vtkCurvilinearSliceMapper;
class vtkPiecewiseFunction;
class vtkStructuredGrid;
class vtkVolumeProperty;

namespace curviflow
{
/// What colours the texture (vtkCurviFlowPipeline's settings of its look).
struct LookSettings
{
  std::string ColorArray;                     ///< a point array's magnitude ("": the texture)
  double TextureOpacity = 0.9;                ///< the opacity at the texture's value 1
  double OpacityThreshold = 0.05;             ///< transparent below
  vtkColorTransferFunction* Colors = nullptr; ///< the caller's (nullptr: the look's own)
  vtkPiecewiseFunction* Opacity = nullptr;    ///< the caller's (nullptr: the opacity ramp)
};

/// The look's own transfer functions, kept from one update to the next (unchanged settings
/// leave them, and the mapper's transfer tables, as they are).
class CURVIFLOWRENDERING_EXPORT TextureLook
{
public:
  TextureLook();
  ~TextureLook();
  /**
   * Sets @p property's colour and scalar opacity functions from @p s; ColorArray's range is
   * that over all @p grids. False (with @p error) when a grid lacks the colour array.
   */
  bool Apply(const std::vector<vtkStructuredGrid*>& grids, const LookSettings& s,
    vtkVolumeProperty* property, std::string& error);

  /**
   * The opacity focus @p stage (its feature and arrays set) on @p grid for @p mapper: the
   * mapper reads the stage's output and modulates its opacity by the focus array over
   * [0, top], or reads @p grid itself for NO_FOCUS. @p summary says what the focus did. False
   * (with @p error) when the stage fails.
   */
  /// Linear interpolation and the shading material (CurviFlowPipelineDefaults.h) on @p property.
  static void SetMaterial(vtkVolumeProperty* property);

  static bool ApplyFocus(vtkCurviFlowOpacityFocus* stage, vtkCurvilinearSliceMapper* mapper,
    vtkAlgorithmOutput* grid, std::string& summary, std::string& error);

private:
  vtkNew<vtkColorTransferFunction> Colors;
  vtkNew<vtkPiecewiseFunction> Opacity;
};

/// A volume property's colouring as the pipeline's settings (ColorLike).
struct Coloring
{
  std::string ColorArray;                     ///< the point array coloured by, or ""
  vtkColorTransferFunction* Colors = nullptr; ///< nullptr: the pipeline's own
  vtkPiecewiseFunction* Opacity = nullptr;    ///< nullptr: the texture's opacity ramp
  vtkPiecewiseFunction* Focus = nullptr;      ///< the array's opacity function, or nullptr
};

/**
 * ParaView's colouring of @p property (its first component's functions) and of the point
 * array @p pointArray (empty: none): by an array, its colour function and the texture's
 * opacity, scaled by the array's opacity function when the colour function (a
 * vtkDiscretizableColorTransferFunction) maps opacity; not by an array, the functions map the
 * texture's value; without a discretizable colour function (a solid colour), the pipeline's.
 */
CURVIFLOWRENDERING_EXPORT Coloring ColoringOf(
  vtkVolumeProperty* property, const std::string& pointArray);
} // namespace curviflow

#endif
