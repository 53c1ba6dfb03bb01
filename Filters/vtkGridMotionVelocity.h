// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGridMotionVelocity
 * @brief   the fluid's velocity relative to a moving curvilinear grid, for the C-Space
 *          transform of a time series
 *
 * Input: a time series (TIME_STEPS) of a vtkStructuredGrid or a vtkMultiBlockDataSet of them,
 * with the lab-frame velocity as point vectors (input array 0, default the active vectors).
 * Output, for the requested time t_k (a stored step): the grid at t_k whose active point vectors
 * are "RelativeVelocity" = v - dx/dt at fixed index, so that vtkCToCSpaceResample's
 * u = M^-1 (v - dx/dt) is the C-Space velocity of the fluid relative to the grid and the texture
 * stays attached to the grid's index space. The grid's velocity dx/dt is the point array
 * GridVelocityArrayName (default "GridVelocity") when the data carries it (a solver's own grid
 * velocity: exact), else the central difference of the coordinates of the stored steps around
 * t_k (one-sided at the series' ends: second order in the steps' spacing inside, first at the
 * ends), requested with vtkMultiTimeStepAlgorithm (at most three steps cached). A grid whose
 * coordinates do not change is passed on as it is, with no relative array (its velocity made the
 * active vectors).
 *
 * Field data of every output grid: "GridMotion" (the largest |dx/dt| and 0 estimated / 1 from
 * the array). Bad input fails with an error naming the step: steps with other block counts or
 * dimensions, a grid velocity array without 3 components, a velocity missing.
 */
#ifndef vtkGridMotionVelocity_h
#define vtkGridMotionVelocity_h

#include "CurviFlowFiltersModule.h" // for export macro
#include "vtkMultiTimeStepAlgorithm.h"

#include <string> // for the array name
#include <vector> // for the times

class CURVIFLOWFILTERS_EXPORT vtkGridMotionVelocity : public vtkMultiTimeStepAlgorithm
{
public:
  static vtkGridMotionVelocity* New();
  vtkTypeMacro(vtkGridMotionVelocity, vtkMultiTimeStepAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The grid's own velocity array, used when the data carries it (default "GridVelocity").
  vtkSetStdStringFromCharMacro(GridVelocityArrayName);
  vtkGetCharFromStdStringMacro(GridVelocityArrayName);
  ///@}

  ///@{
  /// What the last update found: whether the grid moves, the largest grid speed, and whether
  /// it came from the grid velocity array.
  vtkGetMacro(LastMoving, bool);
  vtkGetMacro(LastGridSpeed, double);
  vtkGetMacro(LastFromArray, bool);
  ///@}

protected:
  vtkGridMotionVelocity();
  ~vtkGridMotionVelocity() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int Execute(vtkInformation* request, const std::vector<vtkSmartPointer<vtkDataObject>>& inputs,
    vtkInformationVector* outputVector) override;

private:
  vtkGridMotionVelocity(const vtkGridMotionVelocity&) = delete;
  void operator=(const vtkGridMotionVelocity&) = delete;

  std::string GridVelocityArrayName = "GridVelocity";
  std::vector<double> InputTimes;
  std::vector<double> RequestedTimes; ///< the stored times of this update's inputs
  int RequestedIndex = 0;             ///< the index of the step output
  bool LastMoving = false;
  double LastGridSpeed = 0.0;
  bool LastFromArray = false;
};

#endif
