// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearShadingBasis
 * @brief   internal helper of vtkCurvilinearSliceMapper: the P-Space gradients of the C-Space
 *          coordinates, grad_x xi_a (rows of M^-1), as three RGB 3D textures laid out like the
 *          volume atlas
 *
 * Gradient shading differences the C-Space texture one texel either way along each axis; the
 * texel at tc holds row a scaled by s_a / 2 (s_a = texels per node step), so that the shader's
 * sum over a of (difference along a) * row a is the texture's P-Space gradient (M^-T grad_xi f,
 * ShadingBasisKernel.h): the light is right on stretched and sheared cells. Rebuilt when a
 * block's grid, texel size or the layout change.
 */
#ifndef vtkCurvilinearShadingBasis_h
#define vtkCurvilinearShadingBasis_h

#include "vtkCurvilinearSliceGeometry.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <array>
#include <string>
#include <vector>

class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class vtkCurvilinearShadingBasis
{
public:
  vtkCurvilinearShadingBasis();
  ~vtkCurvilinearShadingBasis();
  vtkCurvilinearShadingBasis(const vtkCurvilinearShadingBasis&) = delete;
  vtkCurvilinearShadingBasis& operator=(const vtkCurvilinearShadingBasis&) = delete;

  /**
   * The rows for @p blocks (their TexDims) in an atlas of @p atlas texels with block b's first
   * texel at @p origin[b]; uploaded when anything changed. False, with @p error, when a texture
   * cannot be created.
   */
  bool Update(vtkOpenGLRenderWindow* window,
    const std::vector<vtkCurvilinearSliceGeometry::Block>& blocks, const int atlas[3],
    const std::vector<std::array<int, 3>>& origin, std::string& error);

  /// Row @p a (0..2) of every texel (nullptr before the first successful Update).
  vtkTextureObject* GetTexture(int a) const { return this->Rows[a]; }

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  std::array<vtkSmartPointer<vtkTextureObject>, 3> Rows;
  std::array<int, 3> Dims{ { 0, 0, 0 } };
  std::vector<std::array<int, 3>> Origin;
  std::vector<std::array<int, 3>> TexDims;
  std::vector<vtkMTimeType> GridTimes;
};

#endif
