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
 * ends). The requested step comes through UPDATE_TIME_STEP; its neighbours are read by
 * executing the upstream for their times, the later one last so that the next step's request
 * finds it there (one read a step going forward), and at most three steps are cached (copies
 * of the upstream's output). A neighbour that cannot be read fails the request naming it
 * (vtkMultiTimeStepAlgorithm's CONTINUE_EXECUTING loop would repeat it forever). A grid whose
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
#include "vtkPassInputTypeAlgorithm.h"
#include "vtkSmartPointer.h" // for the cache

#include <map> // for the cache

#include <string> // for the array name
#include <vector> // for the times

class CURVIFLOWFILTERS_EXPORT vtkGridMotionVelocity : public vtkPassInputTypeAlgorithm
{
public:
  static vtkGridMotionVelocity* New();
  vtkTypeMacro(vtkGridMotionVelocity, vtkPassInputTypeAlgorithm);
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
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkGridMotionVelocity(const vtkGridMotionVelocity&) = delete;
  void operator=(const vtkGridMotionVelocity&) = delete;

  std::string GridVelocityArrayName = "GridVelocity";
  /// The stored step at or before @p time (0 before the first).
  int StepAt(double time) const;
  /// The cached copy of stored step @p index, read from upstream when missing (nullptr, with an
  /// error, when it cannot be).
  vtkDataObject* Step(int index);
  /// The output for the steps @p inputs (the stored times @p times; @p c the output's).
  bool Compute(const std::vector<vtkDataObject*>& inputs, const std::vector<double>& times,
    std::size_t c, vtkDataObject* output);

  std::vector<double> InputTimes;
  std::map<int, vtkSmartPointer<vtkDataObject>> Cache; ///< stored step -> its copy
  bool LastMoving = false;
  double LastGridSpeed = 0.0;
  bool LastFromArray = false;
};

#endif
