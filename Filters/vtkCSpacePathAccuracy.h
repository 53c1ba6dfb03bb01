// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCSpacePathAccuracy
 * @brief   measure how far C-Space particle paths drift from P-Space streamlines
 *
 * The literature (Sadarjoen et al.; Kenwright and Lane) reports that tracing in C-Space is less
 * accurate than in P-Space on distorted grids, because the Jacobian is approximated. This
 * filter measures it on a given grid: from NumberOfSeeds reproducible seeds at interior nodes
 * (or the points of input 1), it integrates paths in C-Space (RK4 on vtkCToCSpaceResample's
 * field, one texel per node) and in P-Space (vtkStreamTracer, RK45 with MaximumError), both
 * for the same times, over PathLength cells, and compares the C-Space path mapped to P-Space
 * with the streamline point by point, in units of the local cell size (mean edge length).
 *
 * Output: the input grid with the cell array "CSpacePathDeviation" (the largest deviation
 * sampled in each cell, in cells; -1 where no path passed), and field data
 * "MedianDeviation", "P90Deviation", "MaximumDeviation", "NumberOfSamples", "NumberOfPaths"
 * and "MaximumDeviationCell" (i, j, k of the cell where the largest deviation was sampled).
 */
#ifndef vtkCSpacePathAccuracy_h
#define vtkCSpacePathAccuracy_h

#include "CurviFlowFiltersModule.h" // for export macro
#include "CurviFlowSetRange.h"      // for curviflowSetRangeMacro
#include "vtkStructuredGridAlgorithm.h"

class vtkDataArray;
class vtkPolyData;
namespace curviflow
{
struct ImageAdvectionField;
}

class CURVIFLOWFILTERS_EXPORT vtkCSpacePathAccuracy : public vtkStructuredGridAlgorithm
{
public:
  static vtkCSpacePathAccuracy* New();
  vtkTypeMacro(vtkCSpacePathAccuracy, vtkStructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Optional seed points in P-Space (port 1).
  void SetSeedConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSeedData(vtkDataObject* data) { this->SetInputData(1, data); }

  ///@{
  /// Number of built-in seeds at interior nodes (default 64) and their random seed.
  curviflowSetRangeMacro(NumberOfSeeds, int, 1, 100000, "");
  vtkGetMacro(NumberOfSeeds, int);
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /// Path length in cells (median cell size at the seeds; default 10).
  curviflowSetRangeMacro(PathLength, double, 1e-3, 1e6, "");
  vtkGetMacro(PathLength, double);
  ///@}

  ///@{
  /// Relative error bound of the P-Space RK45 reference (default 1e-7).
  curviflowSetRangeMacro(MaximumError, double, 1e-14, 1.0, "");
  vtkGetMacro(MaximumError, double);
  ///@}

protected:
  vtkCSpacePathAccuracy();
  ~vtkCSpacePathAccuracy() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  /// A composite input without a structured grid gets an error (the pipeline would run
  /// RequestData on none of its blocks and give an empty output without a word).
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// The C-Space field of @p grid (its active vectors), one texel per node; false with an
  /// error when the transformation fails.
  bool TransformToCSpace(vtkStructuredGrid* grid, curviflow::ImageAdvectionField& field);
  /// RK45 streamlines of @p vectors on @p grid from @p seeds, forward over @p length, into
  /// @p lines (with "IntegrationTime" and "SeedIds").
  void TraceReference(vtkStructuredGrid* grid, vtkDataArray* vectors, vtkPolyData* seeds,
    double length, vtkPolyData* lines);

  int NumberOfSeeds = 64;
  int Seed = 0;
  double PathLength = 10.0;
  double MaximumError = 1e-7;

private:
  vtkCSpacePathAccuracy(const vtkCSpacePathAccuracy&) = delete;
  void operator=(const vtkCSpacePathAccuracy&) = delete;
};

#endif
