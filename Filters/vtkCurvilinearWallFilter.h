// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearWallFilter
 * @brief   the body of a curvilinear CFD grid: its no-slip wall faces as a surface
 *
 * Body-fitted grids put solid walls on index faces (a fin on j = 0, a plate on k = 0, a post on
 * i = 0). This filter finds them from the flow: a quad of a boundary face is part of a wall when
 * the speed of the chosen vector array (default: the active vectors, or "Velocity") is at most
 * RelativeSpeedTolerance times the largest speed of the input at its four nodes (no-slip). Faces
 * can also be chosen by index (ForcedFaces) or excluded from detection (DetectedFaces). The
 * seam faces of periodic axes (O-grids) are never walls.
 *
 * Input: a vtkStructuredGrid or a vtkMultiBlockDataSet of them. Output: one vtkPolyData of
 * quads, with the input's point arrays at the used nodes, the cell arrays "WallFace" (0..5:
 * i-min, i-max, j-min, j-max, k-min, k-max) and "BlockIndex" (the block's flat leaf index,
 * 0 for a single grid), and field data "WallQuadsPerFace" (6 counts per block). Quads point
 * their normal out of the block, into the body, on a right-handed grid. An empty output is
 * valid: the data has no walls (or no vectors at rest).
 */
#ifndef vtkCurvilinearWallFilter_h
#define vtkCurvilinearWallFilter_h

#include "CurviFlowFiltersModule.h" // for export macro
#include "CurviFlowSetRange.h"      // for curviflowSetRangeMacro
#include "vtkPolyDataAlgorithm.h"

#include <vector> // for the block speeds

class vtkIdTypeArray;
class vtkStructuredGrid;

class CURVIFLOWFILTERS_EXPORT vtkCurvilinearWallFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkCurvilinearWallFilter* New();
  vtkTypeMacro(vtkCurvilinearWallFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Face bits of DetectedFaces / ForcedFaces.
  enum FaceBits
  {
    I_MIN = 1,
    I_MAX = 2,
    J_MIN = 4,
    J_MAX = 8,
    K_MIN = 16,
    K_MAX = 32,
    ALL_FACES = 63
  };

  ///@{
  /// Speed at rest, relative to the input's largest speed (default 1e-3).
  curviflowSetRangeMacro(RelativeSpeedTolerance, double, 0.0, 1.0, "");
  vtkGetMacro(RelativeSpeedTolerance, double);
  ///@}

  ///@{
  /// Faces searched for walls at rest (default ALL_FACES).
  curviflowSetRangeMacro(DetectedFaces, int, 0, ALL_FACES, "");
  vtkGetMacro(DetectedFaces, int);
  ///@}

  ///@{
  /// Faces taken whole as walls, whatever the flow (default none).
  curviflowSetRangeMacro(ForcedFaces, int, 0, ALL_FACES, "");
  vtkGetMacro(ForcedFaces, int);
  ///@}

protected:
  vtkCurvilinearWallFilter();
  ~vtkCurvilinearWallFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// The speed of every node of @p grid's vectors into @p speed (empty without vectors, when
  /// ForcedFaces alone chooses); false (with an error) for missing or ill-fitting vectors.
  bool BlockSpeeds(vtkStructuredGrid* grid, std::vector<double>& speed);
  /// The wall quads of @p grid (block @p block, node speeds @p speed, empty for none) into
  /// @p output, their counts per face into @p perFace.
  void AddBlock(vtkStructuredGrid* grid, int block, const std::vector<double>& speed,
    double threshold, vtkPolyData* output, vtkIdTypeArray* perFace);

  double RelativeSpeedTolerance = 1e-3;
  int DetectedFaces = ALL_FACES;
  int ForcedFaces = 0;

private:
  vtkCurvilinearWallFilter(const vtkCurvilinearWallFilter&) = delete;
  void operator=(const vtkCurvilinearWallFilter&) = delete;
};

#endif
