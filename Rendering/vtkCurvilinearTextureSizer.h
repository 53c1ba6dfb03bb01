// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearTextureSizer
 * @brief   C-Space texture sizes that resolve what the screen shows, within a memory budget
 *
 * For a structured grid (or a composite of them) seen through a camera on a viewport, the
 * edges of the grid along each index axis are projected to the screen; the EdgeQuantile of
 * their lengths (over the edges with both ends inside the view) is the screen size of a cell
 * along that axis, and the texture takes that size divided by PixelsPerTexel as its sampling
 * factor along the axis, clamped to [1, MaximumSamplingFactor]: never fewer texels than nodes.
 *
 * All blocks together must fit MemoryBudget (MiB) at BytesPerTexel bytes per texel (every
 * texture the pipeline keeps of a texel: the C-Space image, the advection's textures and the
 * mapper's) and, when set, MaximumTexels (a caller's time budget): the factors are scaled
 * down together until they do, and BudgetLimited says so. One texel per node above the
 * memory budget is an error, as is an explicit factor above it (CheckBudget); one texel per
 * node above MaximumTexels alone is taken (BudgetLimited: the time budget decided).
 *
 * Hand the result to vtkCToCSpaceResample::SetAxisSamplingFactors.
 */
#ifndef vtkCurvilinearTextureSizer_h
#define vtkCurvilinearTextureSizer_h

#include "CurviFlowRenderingModule.h" // for export macro
#include "CurviFlowSetRange.h"        // for curviflowSetRangeMacro
#include "vtkObject.h"

class vtkCamera;
class vtkDataObject;
class vtkRenderer;

class CURVIFLOWRENDERING_EXPORT vtkCurvilinearTextureSizer : public vtkObject
{
public:
  static vtkCurvilinearTextureSizer* New();
  vtkTypeMacro(vtkCurvilinearTextureSizer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Screen pixels per texel the texture resolves (default 1).
  curviflowSetRangeMacro(PixelsPerTexel, double, 0.1, 100.0, "");
  vtkGetMacro(PixelsPerTexel, double);
  ///@}

  ///@{
  /// Quantile of the projected edge lengths taken as a cell's screen size (default 0.9).
  curviflowSetRangeMacro(EdgeQuantile, double, 0.0, 1.0, "");
  vtkGetMacro(EdgeQuantile, double);
  ///@}

  ///@{
  /// Largest sampling factor per axis (default 16).
  curviflowSetRangeMacro(MaximumSamplingFactor, double, 1.0, 1000.0, "");
  vtkGetMacro(MaximumSamplingFactor, double);
  ///@}

  ///@{
  /// Memory of all the scene's textures together, in MiB (default 512).
  curviflowSetRangeMacro(MemoryBudget, double, 0.0, 1e9, "");
  vtkGetMacro(MemoryBudget, double);
  ///@}

  ///@{
  /// Bytes kept per texel over all textures (default 128: the C-Space image's 22, the GPU
  /// advection's up to 44, the mapper's up to 48, and the advected texture's copies).
  curviflowSetRangeMacro(BytesPerTexel, double, 1.0, 1e6, "");
  vtkGetMacro(BytesPerTexel, double);
  ///@}

  ///@{
  /// A further cap on the texels of all blocks together, e.g. from a time budget; 0: none
  /// (default 0).
  curviflowSetRangeMacro(MaximumTexels, vtkIdType, 0, VTK_ID_MAX, "");
  vtkGetMacro(MaximumTexels, vtkIdType);
  ///@}

  /**
   * The factors for @p input (a vtkStructuredGrid or a composite of them) seen by
   * @p renderer's active camera on its viewport. False with an error for input without a
   * structured grid, a renderer of zero size, or a grid whose one texel per node already
   * exceeds the budget. No visible edge along an axis gives factor 1 there (a warning when
   * no edge is visible at all).
   */
  bool Compute(vtkDataObject* input, vtkRenderer* renderer);
  /// The same for @p camera on a viewport of @p width x @p height pixels.
  bool Compute(vtkDataObject* input, vtkCamera* camera, int width, int height);

  /**
   * True when textures of @p factor texels per cell along every axis (an explicit
   * override) fit the budget; false with an error naming the size and the budget.
   * TexelCount holds their texels afterwards.
   */
  bool CheckBudget(vtkDataObject* input, double factor);

  ///@{
  /// The result of the last Compute (TexelCount: or CheckBudget).
  vtkGetVector3Macro(AxisSamplingFactors, double);
  vtkGetVector3Macro(PixelsPerCell, double);
  vtkGetMacro(TexelCount, vtkIdType);
  vtkGetMacro(BudgetLimited, bool);
  ///@}

  /// MiB of the textures of @p texels texels at BytesPerTexel.
  double MemoryOf(vtkIdType texels) const;

protected:
  vtkCurvilinearTextureSizer() = default;
  ~vtkCurvilinearTextureSizer() override = default;

  /// The largest number of texels the budgets allow.
  vtkIdType TexelLimit() const;

  double PixelsPerTexel = 1.0;
  double EdgeQuantile = 0.9;
  double MaximumSamplingFactor = 16.0;
  double MemoryBudget = 512.0;
  double BytesPerTexel = 128.0;
  vtkIdType MaximumTexels = 0;
  double AxisSamplingFactors[3] = { 1.0, 1.0, 1.0 };
  double PixelsPerCell[3] = { 0.0, 0.0, 0.0 };
  vtkIdType TexelCount = 0;
  bool BudgetLimited = false;

private:
  vtkCurvilinearTextureSizer(const vtkCurvilinearTextureSizer&) = delete;
  void operator=(const vtkCurvilinearTextureSizer&) = delete;
};

#endif
