// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearSliceMapper
 * @brief   volume mapper for curvilinear grids by viewport-aligned slicing in P-Space
 *
 * Input 0: the P-Space vtkStructuredGrid. Input 1 (optional): a C-Space texture, a
 * vtkImageData over the grid's index space (e.g. vtkTextureAdvection's output) whose active
 * point scalars are rendered; without it, the grid's active point scalars are rendered (a
 * general curvilinear volume renderer). Slices perpendicular to the view direction, spaced by
 * SampleDistance over the grid's depth range, are cut through every cell (PER_CELL) or through
 * clusters of ClusterSize cells (CLUSTERED) by SliceGeometryKernel, textured with their
 * C-Space coordinates, classified by the vtkVolumeProperty's colour and scalar-opacity
 * transfer functions (opacity corrected for the sample distance against
 * ScalarOpacityUnitDistance) and blended back to front, depth-tested against the opaque
 * geometry already drawn.
 *
 * Not (yet) covered: the BoundarySubdivision mode, multiblock inputs, colouring by a second
 * scalar, cropping, per-frame animation with the GPU advector.
 */
#ifndef vtkCurvilinearSliceMapper_h
#define vtkCurvilinearSliceMapper_h

#include "CurviFlowRenderingModule.h" // for export macro
#include "vtkNew.h"                   // for members
#include "vtkSmartPointer.h"          // for members
#include "vtkVolumeMapper.h"

#include <vector> // for members

namespace curviflow
{
struct Hexahedron;
}
class vtkImageData;
class vtkOpenGLBufferObject;
class vtkOpenGLVertexArrayObject;
class vtkStructuredGrid;
class vtkTextureObject;
class vtkWindow;

class CURVIFLOWRENDERING_EXPORT vtkCurvilinearSliceMapper : public vtkVolumeMapper
{
public:
  static vtkCurvilinearSliceMapper* New();
  vtkTypeMacro(vtkCurvilinearSliceMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ModeType
  {
    PER_CELL = 0,
    CLUSTERED = 1
  };

  ///@{
  /// PER_CELL (default, accurate) or CLUSTERED (fast: ClusterSize cells per hexahedron).
  vtkSetClampMacro(Mode, int, PER_CELL, CLUSTERED);
  vtkGetMacro(Mode, int);
  vtkSetVector3Macro(ClusterSize, int);
  vtkGetVector3Macro(ClusterSize, int);
  ///@}

  ///@{
  /// Distance between slices in world units; <= 0 (default) uses the depth range / 256.
  vtkSetMacro(SampleDistance, double);
  vtkGetMacro(SampleDistance, double);
  ///@}

  /// The grid (vtkVolumeMapper's SetInputData rejects structured grids).
  void SetInputData(vtkDataSet* input) override;
  void SetInputData(vtkImageData* input) override;
  void SetInputData(vtkRectilinearGrid* input) override;

  /// The C-Space texture (port 1).
  void SetTextureConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetTextureData(vtkImageData* image);

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

  /// Number of slice triangles drawn by the last Render().
  vtkGetMacro(LastTriangleCount, vtkIdType);

protected:
  vtkCurvilinearSliceMapper();
  ~vtkCurvilinearSliceMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  bool UpdateTextures(vtkRenderer* ren, vtkVolume* vol);

  int Mode = PER_CELL;
  int ClusterSize[3] = { 2, 2, 2 };
  double SampleDistance = 0.0;
  vtkIdType LastTriangleCount = 0;
  double ScalarRange[2] = { 0, 1 };

  vtkSmartPointer<vtkTextureObject> VolumeTexture;
  vtkSmartPointer<vtkTextureObject> TransferTexture;
  vtkSmartPointer<vtkOpenGLBufferObject> VBO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> VAO;
  vtkMTimeType TextureTime = 0;
  vtkMTimeType TransferTime = 0;
  std::vector<float> Vertices;
  // Cached slicing input: the grid's points and hexahedra (per cell or clustered).
  std::vector<double> GridPoints;
  std::vector<curviflow::Hexahedron> Hexahedra;
  vtkMTimeType HexahedraGridTime = 0;
  int HexahedraMode = -1;
  int HexahedraCluster[3] = { 0, 0, 0 };

private:
  vtkCurvilinearSliceMapper(const vtkCurvilinearSliceMapper&) = delete;
  void operator=(const vtkCurvilinearSliceMapper&) = delete;
};

#endif
