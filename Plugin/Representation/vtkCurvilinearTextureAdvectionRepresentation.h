// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearTextureAdvectionRepresentation
 * @brief   ParaView representation of a curvilinear grid by texture advection
 *
 * Shows a vtkStructuredGrid (or a multi-block of them) as the slice mapper draws it: the grid's
 * point vectors (VectorsName) are resampled to C-Space (vtkCToCSpaceResample, SamplingFactor),
 * a noise or dye texture is advected NumberOfSteps steps (vtkOpenGLTextureAdvection, GPU with
 * CPU fall-back; noise spots or dye at the seeds of input port 1 re-injected every step and
 * fading, so that each leaves a streak along the flow) and the grid is sliced in P-Space
 * (vtkCurvilinearSliceMapper: Mode, Tau, ClusterSize). The texture's value gives the opacity
 * (TextureOpacity over [OpacityThreshold, 1]). The colour is ParaView's: coloured by a point
 * array, the colour transfer function maps that array (ParaView's legend shows it) and, with
 * the function's "opacity mapping" enabled, ParaView's opacity function of that array scales
 * the texture's opacity (focus on a range); not coloured by an array, the texture's value is
 * mapped by ParaView's colour and opacity functions as they are. With StepsPerFrame > 0 (and
 * the GPU backend) the advection, computing in the view's render window, is advanced by
 * StepsPerFrame steps before every render (REQUEST_RENDER) and the mapper draws its GPU
 * texture through its texture provider. The grid stays curvilinear: nothing
 * is tetrahedralized or resampled to a box.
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
class vtkColorTransferFunction;
class vtkCurviFlowOpacityFocus;
class vtkCurviFlowSeedRegionStage;
class vtkOpenGLTextureAdvection;
class vtkPiecewiseFunction;
class vtkVolume;
class vtkVolumeProperty;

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
  /// The step in the flow's own terms: body lengths per step at the reference speed
  /// (vtkTextureAdvection's BODY_LENGTHS_PER_STEP; default DefaultBodyLengthsPerStep).
  void SetBodyLengthsPerStep(double bodies);
  void SetInitialTexture(int texture);
  void SetScheme(int scheme);
  void SetBackend(int backend);
  /// Noise spots: 1 (default) along the no-slip walls and at the vortex cores, 0 everywhere.
  void SetSeedRegion(int region);
  void SetTimeStep(double dt);
  void SetContinuousInjection(bool inject);
  /// The trails' length in body lengths (TrailBodyLengths; 0: no fading).
  void SetTrailLength(double bodies);
  void SetSpotDensity(double density);
  void SetDyeRadius(double radius);
  ///@}

  ///@{
  /// The texture's opacity: 0 up to OpacityThreshold, rising to TextureOpacity at 1
  /// (defaults 0.05 and 0.9). Used when colouring by a grid array.
  void SetTextureOpacity(double opacity);
  void SetOpacityThreshold(double threshold);
  ///@}

  ///@{
  /// Forwarded to vtkCurvilinearSliceMapper.
  void SetMode(int mode);
  void SetTau(double tau);
  void SetClusterSize(int i, int j, int k);
  void SetSampleDistance(double distance);
  void SetStepsPerFrame(int steps);
  void SetShade(bool shade);
  void SetPreIntegration(bool on);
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

  /// The mapper's material from ParaView's (this->Property) and the colouring array.
  void UpdateTextureProperty();
  /// The texture's opacity function from TextureOpacity and OpacityThreshold.
  void BuildTextureOpacity();

  vtkSmartPointer<vtkDataObject> Cache;
  vtkSmartPointer<vtkDataObject> Seeds;
  vtkNew<vtkCToCSpaceResample> CSpace;
  vtkNew<vtkCurviFlowSeedRegionStage> Seeding;
  vtkNew<vtkCurviFlowOpacityFocus> Focus;
  vtkNew<vtkOpenGLTextureAdvection> Advection;
  vtkNew<vtkCurvilinearSliceMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> TextureProperty;
  vtkNew<vtkPiecewiseFunction> TextureOpacityFunction;
  vtkNew<vtkColorTransferFunction> TextureColors;
  std::string VectorsName;
  double TextureOpacity = 0.9;
  double OpacityThreshold = 0.05;
  bool WarnedCellColors = false;
  bool SeedAlongWalls = true;
  int StepsPerFrame = 0; ///< GPU steps advanced before each render (REQUEST_RENDER)

private:
  vtkCurvilinearTextureAdvectionRepresentation(
    const vtkCurvilinearTextureAdvectionRepresentation&) = delete;
  void operator=(const vtkCurvilinearTextureAdvectionRepresentation&) = delete;
};

#endif
