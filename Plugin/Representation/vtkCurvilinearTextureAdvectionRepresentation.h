// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearTextureAdvectionRepresentation
 * @brief   ParaView representation of a curvilinear grid by texture advection
 *
 * Shows a vtkStructuredGrid (or a multi-block of them) through the library's
 * vtkCurviFlowPipeline, the same pipeline and defaults as curviflow-render and the Python
 * example: the grid's point vectors (VectorsName) resampled to C-Space, a noise or dye texture
 * advected (noise spots along the walls and at the vortex cores, or dye at the seeds of input
 * port 1, re-injected every step and fading, so that each leaves a streak along the flow) and
 * the grid sliced in P-Space. The properties map onto the pipeline (or, for a stage's own
 * settings, onto that stage). The texture's value gives the opacity (TextureOpacity over
 * [OpacityThreshold, 1]). The colour is ParaView's: coloured by a point array, the colour
 * transfer function maps that array (ParaView's legend shows it) and, with the function's
 * "opacity mapping" enabled, ParaView's opacity function of that array scales the texture's
 * opacity (vtkCurviFlowOpacityFocus); not coloured by an array, the texture's value is mapped
 * by ParaView's colour and opacity functions as they are. With StepsPerFrame > 0 every render
 * is preceded by the pipeline's Advance (on the GPU). The grid stays curvilinear: nothing is
 * tetrahedralized or resampled to a box.
 *
 * The data server delivers the grid; the texture is made where it is rendered. With several
 * pieces (MPI), each rank shows its own piece as a grid of its own.
 */
#ifndef vtkCurvilinearTextureAdvectionRepresentation_h
#define vtkCurvilinearTextureAdvectionRepresentation_h

#include "CurviFlowParaViewRepresentationModule.h" // for export macro
#include "vtkNew.h"                                // for vtkNew
#include "vtkVolumeRepresentation.h"

class vtkCurviFlowOpacityFocus;
class vtkCurviFlowPipeline;
class vtkCurvilinearSliceMapper;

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
  /// Onto vtkCurviFlowPipeline (SetTimeStep and SetContinuousInjection onto its advection).
  void SetSamplingFactor(double factor);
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
  /// Onto vtkCurvilinearSliceMapper (the distance: 0, the default, the pipeline's slices per
  /// diagonal) and the pipeline.
  void SetMode(int mode);
  void SetTau(double tau);
  void SetClusterSize(int i, int j, int k);
  void SetSampleDistance(double distance);
  void SetShade(bool shade);
  void SetPreIntegration(bool on);
  ///@}

  /// Advection steps before every render (0: a still picture; the animation pulses).
  void SetStepsPerFrame(int steps);

  /// The pipeline and its mapper (for tests and statistics).
  vtkCurviFlowPipeline* GetPipeline() { return this->Pipeline; }
  vtkCurvilinearSliceMapper* GetSliceMapper();

protected:
  vtkCurvilinearTextureAdvectionRepresentation();
  ~vtkCurvilinearTextureAdvectionRepresentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

  /// The pipeline's colours and opacity from ParaView's (this->Property) and the colouring
  /// array.
  void UpdateTextureProperty();

  vtkSmartPointer<vtkDataObject> Cache;
  vtkSmartPointer<vtkDataObject> Seeds;
  vtkNew<vtkCurviFlowPipeline> Pipeline;
  vtkNew<vtkCurviFlowOpacityFocus> Focus;
  int StepsPerFrame = 0;
  bool WarnedCellColors = false;

private:
  vtkCurvilinearTextureAdvectionRepresentation(
    const vtkCurvilinearTextureAdvectionRepresentation&) = delete;
  void operator=(const vtkCurvilinearTextureAdvectionRepresentation&) = delete;
};

#endif
