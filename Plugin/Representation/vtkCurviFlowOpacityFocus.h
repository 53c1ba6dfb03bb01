// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurviFlowOpacityFocus
 * @brief   the representation's focus: a point array of opacities from a transfer function
 *
 * Passes its input (a vtkStructuredGrid or a composite of them) through and, when a Function
 * and an ArrayName are set, adds the point array OutputArrayName to every leaf data set:
 * Function applied to the named point array (the magnitude of a vector array), so that the
 * slice mapper can scale the texture's opacity by it (vtkCurvilinearSliceMapper's opacity
 * modulation). A leaf without the array gets no output array (the mapper then reports it).
 * Internal to vtkCurvilinearTextureAdvectionRepresentation.
 */
#ifndef vtkCurviFlowOpacityFocus_h
#define vtkCurviFlowOpacityFocus_h

#include "CurviFlowParaViewRepresentationModule.h" // for export macro
#include "vtkPassInputTypeAlgorithm.h"
#include "vtkSmartPointer.h" // for the function

#include <string> // for the array's name

class vtkPiecewiseFunction;

class CURVIFLOWPARAVIEWREPRESENTATION_EXPORT vtkCurviFlowOpacityFocus
  : public vtkPassInputTypeAlgorithm
{
public:
  static vtkCurviFlowOpacityFocus* New();
  vtkTypeMacro(vtkCurviFlowOpacityFocus, vtkPassInputTypeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The name of the opacity array added.
  static constexpr const char* OutputArrayName = "CurviFlowOpacityFocus";

  ///@{
  /// The point array mapped and the function mapping it (nullptr or an empty name: no focus).
  void SetArrayName(const std::string& name);
  const std::string& GetArrayName() const { return this->ArrayName; }
  void SetFunction(vtkPiecewiseFunction* function);
  vtkPiecewiseFunction* GetFunction() { return this->Function; }
  ///@}

  /// True when the output carries the opacity array.
  bool IsActive() const { return this->Function && !this->ArrayName.empty(); }

  vtkMTimeType GetMTime() override;

protected:
  vtkCurviFlowOpacityFocus() = default;
  ~vtkCurviFlowOpacityFocus() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string ArrayName;
  vtkSmartPointer<vtkPiecewiseFunction> Function;

private:
  vtkCurviFlowOpacityFocus(const vtkCurviFlowOpacityFocus&) = delete;
  void operator=(const vtkCurviFlowOpacityFocus&) = delete;
};

#endif
