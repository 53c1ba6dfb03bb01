// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearTransferTable
 * @brief   internal helper of vtkCurvilinearSliceMapper: the colour and opacity transfer
 *          functions tabulated in one RGBA float texture
 *
 * Modelled on vtkOpenGLVolumeOpacityTable: TableSize entries, rgb = the colour transfer
 * function over the colour range, a = the scalar opacity over the scalar range raised to the
 * opacity-correction exponent, alpha' = 1 - (1 - alpha)^exponent. Rebuilt only when the
 * functions, the ranges or the exponent change. The GLSL gets the size through the
 * "//VTK::TransferTable::Dec" replacement (ShaderDeclaration()), so C++ and shaders agree.
 * With pre-integration a second, 2D table holds the slab between a front and a back sample.
 */
#ifndef vtkCurvilinearTransferTable_h
#define vtkCurvilinearTransferTable_h

#include "vtkSmartPointer.h" // for member
#include "vtkType.h"         // for vtkMTimeType

#include <string>
#include <vector>

class vtkColorTransferFunction;
class vtkOpenGLRenderWindow;
class vtkPiecewiseFunction;
class vtkTextureObject;
class vtkWindow;

class vtkCurvilinearTransferTable
{
public:
  /// Entries of the table.
  static constexpr int TableSize = 256;

  vtkCurvilinearTransferTable();
  ~vtkCurvilinearTransferTable();
  vtkCurvilinearTransferTable(const vtkCurvilinearTransferTable&) = delete;
  vtkCurvilinearTransferTable& operator=(const vtkCurvilinearTransferTable&) = delete;

  /**
   * Tabulate @p color over @p colorRange and @p opacity over @p scalarRange (opacity raised to
   * @p exponent as above) unless nothing changed since the last call: @p time is the newest
   * modification time of everything the table depends on.
   */
  void Update(vtkOpenGLRenderWindow* window, vtkColorTransferFunction* color,
    vtkPiecewiseFunction* opacity, const double scalarRange[2], const double colorRange[2],
    double exponent, vtkMTimeType time, bool preIntegrate);

  vtkTextureObject* GetTexture() const;
  /// The table itself (TableSize RGBA entries, opacity raised to the exponent): the CPU
  /// reference renderer's classification.
  const std::vector<float>& GetTable() const { return this->Table; }
  /// The TableSize x TableSize pre-integrated table (PreIntegrationKernel.h; x = front sample,
  /// y = back sample) of the last Update with @p preIntegrate, else nullptr.
  vtkTextureObject* GetPreIntegratedTexture() const { return this->PreIntegrated; }

  /**
   * The gradient opacity function tabulated (TableSize x 1, red) over its own range (or
   * [0, 1] when that is empty) into @p range; rebuilt when @p gradient changed.
   */
  vtkTextureObject* UpdateGradientOpacity(
    vtkOpenGLRenderWindow* window, vtkPiecewiseFunction* gradient, double range[2]);

  /// GLSL declarations for "//VTK::TransferTable::Dec": the table size and the lookup of a
  /// normalised value u in [0, 1] at the centre of its entry.
  static std::string ShaderDeclaration();

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  vtkSmartPointer<vtkTextureObject> Texture;
  std::vector<float> Table;
  vtkSmartPointer<vtkTextureObject> PreIntegrated;
  vtkSmartPointer<vtkTextureObject> Gradient;
  vtkMTimeType GradientTime = 0;
  vtkMTimeType BuildTime = 0;
  double Exponent = 1.0;
  double Ranges[4] = { 0.0, 0.0, 0.0, 0.0 };
};

#endif
