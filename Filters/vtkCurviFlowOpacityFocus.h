// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurviFlowOpacityFocus
 * @brief   focus and context: a point array that scales the texture's opacity
 *
 * Passes its input (a vtkStructuredGrid or a composite of them) through and adds the point
 * array curviflow::FocusArrayName to copies of every leaf, which the slice mapper's opacity
 * modulation reads over [0, GetTop()]:
 * - Q_CRITERION or VORTICITY: the feature of the point vectors VectorsName (the Q-criterion
 *   where positive, or |vorticity|; curviflow::AddFocusArray), GetTop() its 95th percentile
 *   (the largest over the leaves); the request fails (GetLastError) without the vectors;
 * - ARRAY_FUNCTION: Function applied to the point array ArrayName (the magnitude of a vector
 *   array), clamped to [0, 1], GetTop() 1: a focus on a range of any array, as ParaView's
 *   opacity function of the colouring array; a leaf without the array gets none (a warning);
 * - NO_FOCUS (the default): the input as it is.
 */
#ifndef vtkCurviFlowOpacityFocus_h
#define vtkCurviFlowOpacityFocus_h

#include "CurviFlowFiltersModule.h" // for export macro
#include "CurviFlowSetRange.h"      // for curviflowSetRangeMacro
#include "vtkPassInputTypeAlgorithm.h"
#include "vtkSmartPointer.h" // for the function

#include <string> // for the names

class vtkDataSet;
class vtkPiecewiseFunction;

class CURVIFLOWFILTERS_EXPORT vtkCurviFlowOpacityFocus : public vtkPassInputTypeAlgorithm
{
public:
  static vtkCurviFlowOpacityFocus* New();
  vtkTypeMacro(vtkCurviFlowOpacityFocus, vtkPassInputTypeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum FeatureType
  {
    NO_FOCUS = 0,
    Q_CRITERION = 1,
    VORTICITY = 2,
    ARRAY_FUNCTION = 3
  };

  ///@{
  /// What the opacity is scaled by (default NO_FOCUS).
  curviflowSetRangeMacro(Feature, int, NO_FOCUS, ARRAY_FUNCTION, "");
  vtkGetMacro(Feature, int);
  ///@}

  ///@{
  /// The point vectors of the Q-criterion and the vorticity.
  vtkSetStdStringFromCharMacro(VectorsName);
  vtkGetCharFromStdStringMacro(VectorsName);
  ///@}

  ///@{
  /// ARRAY_FUNCTION: the point array mapped and the function mapping it (without either, no
  /// focus).
  vtkSetStdStringFromCharMacro(ArrayName);
  vtkGetCharFromStdStringMacro(ArrayName);
  void SetFunction(vtkPiecewiseFunction* function);
  vtkPiecewiseFunction* GetFunction();
  ///@}

  /// True when the output carries the focus array (after the last execution).
  bool IsActive() const { return this->Active; }
  /// The focus array's value of full opacity (after the last execution; 0: no focus).
  double GetTop() const { return this->Top; }
  /// Why the last execution failed ("" when it did not).
  const char* GetLastError() const { return this->LastError.c_str(); }
  /// What the last execution did to the opacity, in words ("" for NO_FOCUS), for reports.
  std::string Describe() const;

  vtkMTimeType GetMTime() override;

protected:
  vtkCurviFlowOpacityFocus() = default;
  ~vtkCurviFlowOpacityFocus() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// Adds the focus array to @p ds; false (with LastError for a failing feature) when not.
  bool AddFocus(vtkDataSet* ds);

  int Feature = NO_FOCUS;
  std::string VectorsName;
  std::string ArrayName;
  vtkSmartPointer<vtkPiecewiseFunction> Function;
  bool Active = false;
  double Top = 0.0;
  std::string LastError;

private:
  vtkCurviFlowOpacityFocus(const vtkCurviFlowOpacityFocus&) = delete;
  void operator=(const vtkCurviFlowOpacityFocus&) = delete;
};

#endif
