// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearTextureAdvectionRepresentation
 * @brief   ParaView representation of a curvilinear grid by texture advection
 *
 * Shows a vtkStructuredGrid (or a multi-block of them) as the slice mapper draws it: the grid's
 * point vectors (VectorsName) are resampled to C-Space (vtkCToCSpaceResample, SamplingFactor),
 * a noise or dye texture is advected NumberOfSteps steps (vtkOpenGLTextureAdvection, GPU with
 * CPU fall-back) and the grid is sliced in P-Space (vtkCurvilinearSliceMapper: Mode, Tau,
 * ClusterSize) with the volume property of ParaView's colour and opacity editors applied to
 * the advected texture (values in [0, 1]). With StepsPerFrame > 0 (and the GPU backend) every
 * render advances the animation. The grid stays curvilinear: nothing is tetrahedralized or
 * resampled to a box.
 *
 * The data server delivers the grid; the texture is made where it is rendered. With several
 * pieces (MPI), each rank shows its own piece as a grid of its own.
 */
#ifndef vtkCurvilinearTextureAdvectionRepresentation_h
#define vtkCurvilinearTextureAdvectionRepresentation_h

#include "CurviFlowParaViewRepresentationModule.h" // for export macro
#include "vtkNew.h"                                // for vtkNew
#include "vtkVolumeRepresentation.h"

#include <string> // for the vectors' name

class vtkCToCSpaceResample;
class vtkCurvilinearSliceMapper;
class vtkOpenGLTextureAdvection;
class vtkVolume;

class CURVIFLOWPARAVIEWREPRESENTATION_EXPORT vtkCurvilinearTextureAdvectionRepresentation
  : public vtkVolumeRepresentation
{
public:
  static vtkCurvilinearTextureAdvectionRepresentation* New();
  vtkTypeMacro(vtkCurvilinearTextureAdvectionRepresentation, vtkVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  int ProcessViewRequest(
    vtkInformationRequestKey* request, vtkInformation* inInfo, vtkInformation* outInfo) override;
  void SetVisibility(bool visible) override;

  /// The point vectors advected along (default: the grid's active vectors).
  void SetVectorsName(const char* name);

  ///@{
  /// Forwarded to vtkCToCSpaceResample.
  void SetSamplingFactor(double factor);
  ///@}

  ///@{
  /// Forwarded to vtkOpenGLTextureAdvection.
  void SetNumberOfSteps(int steps);
  void SetTexelsPerStep(double texels);
  void SetInitialTexture(int texture);
  void SetScheme(int scheme);
  void SetBackend(int backend);
  ///@}

  ///@{
  /// Forwarded to vtkCurvilinearSliceMapper.
  void SetMode(int mode);
  void SetTau(double tau);
  void SetClusterSize(int i, int j, int k);
  void SetSampleDistance(double distance);
  void SetStepsPerFrame(int steps);
  void SetShade(bool shade);
  ///@}

  /// The internal mapper (for tests and statistics).
  vtkCurvilinearSliceMapper* GetSliceMapper() { return this->Mapper; }

protected:
  vtkCurvilinearTextureAdvectionRepresentation();
  ~vtkCurvilinearTextureAdvectionRepresentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

  vtkSmartPointer<vtkDataObject> Cache;
  vtkNew<vtkCToCSpaceResample> CSpace;
  vtkNew<vtkOpenGLTextureAdvection> Advection;
  vtkNew<vtkCurvilinearSliceMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  std::string VectorsName;

private:
  vtkCurvilinearTextureAdvectionRepresentation(
    const vtkCurvilinearTextureAdvectionRepresentation&) = delete;
  void operator=(const vtkCurvilinearTextureAdvectionRepresentation&) = delete;
};

#endif
