// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearTextureAdvectionRepresentation
 * @brief   ParaView representation of a curvilinear grid by texture advection
 *
 * Shows a vtkStructuredGrid (or a multi-block of them) through the library's
 * vtkCurviFlowPipeline, with its defaults (those of curviflow-render and the Python example);
 * ParaView's proxy sets the pipeline's properties on the pipeline itself (a sub-proxy given by
 * SetPipeline). The representation adds ParaView's part: the delivered grid and the dye seeds
 * (input port 1) feed the pipeline; ParaView's colouring is the pipeline's (ColorLike: by a
 * point array, its colour map with the texture's opacity, scaled by the array's opacity
 * function when the map's opacity mapping is on; else the texture's value mapped by the
 * functions); with StepsPerFrame > 0 every render is preceded by the pipeline's Advance. The
 * texture is made where the grid is rendered; with several pieces (MPI), the pipeline gathers
 * them to rank 0, which shows the whole grid as one process would (the other ranks draw
 * nothing of it).
 *
 * A time series (an input with two or more TIME_STEPS, e.g. ParaView's PVD reader) is advected
 * through physical time up to ParaView's animation time (the representation's update time):
 * the pipeline takes the representation's own input connection, whose producer it asks for
 * each stored step (vtkCurviFlowPipeline, CurviFlowUnsteadyStage.h). Stepping the time forward
 * continues the advection from where it is; a step back or a jump before it restarts from the
 * series' start (vtkUnsteadyTextureAdvection's policy), with the advection's progress.
 */
#ifndef vtkCurvilinearTextureAdvectionRepresentation_h
#define vtkCurvilinearTextureAdvectionRepresentation_h

#include "CurviFlowParaViewRepresentationModule.h" // for export macro
#include "vtkSmartPointer.h"                       // for members
#include "vtkVolumeRepresentation.h"

#include <string> // for members

class vtkAlgorithmOutput;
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

  ///@{
  /// The pipeline (ParaView's proxy gives its own, before the representation joins a view);
  /// the representation adds ParaView's colours, data delivery and animation.
  void SetPipeline(vtkCurviFlowPipeline* pipeline);
  vtkCurviFlowPipeline* GetPipeline();
  ///@}

  /// The slice mapper's tau (ADAPTIVE: every grid node within tau pixels of per cell), in
  /// [MinimumTau, MaximumTau] (else refused with an error).
  void SetTau(double tau);
  static constexpr double MinimumTau = 0.01, MaximumTau = 64.0;

  /// Advection steps before every render (0: a still picture; the animation pulses), at most
  /// MaximumStepsPerFrame (else refused with an error).
  void SetStepsPerFrame(int steps);
  static constexpr int MaximumStepsPerFrame = 100;

  /**
   * The camera that sees the body (curviflow-render's default view: curviflow::BodyCamera) for
   * the grid last delivered, in this view's renderer: position, focal point, view up and view
   * angle; all
   * zero before a grid was delivered or where it has no walls. ParaView's GUI moves the view's
   * camera there when a data set is first shown so (pqCurviFlowFirstView).
   */
  double* GetBodyView() VTK_SIZEHINT(10);

  /// The point vectors the pipeline advects in the grid last delivered (its AdvectionVectors,
  /// else "Velocity" where the grid has it, else its active vectors); "" before a grid.
  const char* GetAdvectedVectors();

  /// The pipeline's mapper (for tests and statistics).
  vtkCurvilinearSliceMapper* GetSliceMapper();

protected:
  vtkCurvilinearTextureAdvectionRepresentation();
  ~vtkCurvilinearTextureAdvectionRepresentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

  /// The pipeline's colours and opacity from ParaView's (this->Property) and its colouring
  /// array (a point array; a cell array is not supported: a warning, once).
  void UpdateTextureProperty();

  vtkSmartPointer<vtkDataObject> Cache;
  vtkSmartPointer<vtkDataObject> Seeds;
  /// A time series' connection (nullptr for data of one time) and the time to advect to.
  vtkSmartPointer<vtkAlgorithmOutput> SeriesInput;
  double SeriesTime = 0.0;
  vtkSmartPointer<vtkCurviFlowPipeline> Pipeline;
  int StepsPerFrame = 0;
  double BodyView[10] = { 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 };
  std::string AdvectedVectors;
  bool WarnedCellColors = false;

private:
  vtkCurvilinearTextureAdvectionRepresentation(
    const vtkCurvilinearTextureAdvectionRepresentation&) = delete;
  void operator=(const vtkCurvilinearTextureAdvectionRepresentation&) = delete;
};

#endif
