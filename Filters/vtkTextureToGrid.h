// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkTextureToGrid
 * @brief   the advected C-Space texture at the P-Space grid's nodes
 *
 * Input 0: the grid (a vtkStructuredGrid or a multi-block of them, as the advection's grid);
 * input 1 (SetTextureConnection): the advected texture (vtkTextureAdvection's output: a
 * vtkImageData, or a multi-block of them in the same block order, with the point scalars
 * "AdvectedTexture"). The output is the grid (shallow copies) with the texture sampled at
 * every node as its active point scalars "AdvectedTexture": trilinear in texel space at
 * p = xi (T - 1) / (N - 1) (TextureAdvectionKernel's SampleScalar), so that the texture can be
 * shown and probed on the grid as any point array (a texture at one texel per node is copied
 * exactly). The request fails (with an error) when the blocks do not match or a block has no
 * texture.
 */
#ifndef vtkTextureToGrid_h
#define vtkTextureToGrid_h

#include "CurviFlowFiltersModule.h" // for export macro
#include "vtkPassInputTypeAlgorithm.h"

class vtkDataSet;

class CURVIFLOWFILTERS_EXPORT vtkTextureToGrid : public vtkPassInputTypeAlgorithm
{
public:
  static vtkTextureToGrid* New();
  vtkTypeMacro(vtkTextureToGrid, vtkPassInputTypeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The advected texture (input port 1).
  void SetTextureConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkTextureToGrid();
  ~vtkTextureToGrid() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTextureToGrid(const vtkTextureToGrid&) = delete;
  void operator=(const vtkTextureToGrid&) = delete;
};

#endif
