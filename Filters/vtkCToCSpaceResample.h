// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCToCSpaceResample
 * @brief   transform a curvilinear flow field from P-Space to C-Space and resample it onto a
 *          uniform texture
 *
 * Input: a vtkStructuredGrid with point vectors (chosen with SetInputArrayToProcess(0, ...),
 * default: the active point vectors), or a vtkMultiBlockDataSet of structured grids (as
 * vtkMultiBlockPLOT3DReader produces), which gives a vtkMultiBlockDataSet of images with the
 * same block structure.
 *
 * Per node, the Jacobian M = dx/d(i,j,k) is computed by central differences (second-order
 * one-sided at boundaries and next to holes, wrapping across periodic seams) and the velocity
 * becomes u = M^-1 v in index space. Nodes whose reciprocal condition number
 * 3/(|M|_F |M^-1|_F) is below SingularityTolerance (coincident points, collapsed lines,
 * coincident faces) use a Tikhonov-regularised inverse; they are counted and flagged, and the
 * output never holds NaN or Inf. Grids one node thick along an axis are handled as 2D.
 *
 * Output: a vtkImageData of the grid's index space, OutputDimensions texels (or
 * round(SamplingFactor f_a (N-1)) + 1 with the AxisSamplingFactors f_a, optionally rounded up to a
 * power of two), trilinearly resampled. Image coordinates are C-Space coordinates: origin 0,
 * spacing (N-1)/(T-1), so texel 0 sits on node 0 and texel T-1 on node N-1 (a periodic axis keeps
 * its duplicated seam texel). Point arrays:
 * - "CSpaceVelocity" (active vectors): u in normalised texture units per time unit,
 *   u_s = u (T-1)/((N-1) T), so that an advection step is s <- s - dt u_s(s);
 * - "JacobianDeterminant": det M (interpolated), "ReciprocalCondition": the minimum over the
 *   interpolated nodes, in [0, 1];
 * - "ValidMask" (uint8): 0 where the texel touches a hole (PLOT3D IBlank 0, hidden points or
 *   cells of vtkGhostType, sanitised velocities); its velocity is 0;
 * - "QualityFlags" (uint8 bits): 1 blanked, 2 regularised node, 4 folded cell, 8 degenerate
 *   cell, 16 sanitised node.
 * Field data: "PeriodicAxes", "GridDimensions", "TextureVelocityScale" (u_s / u per axis),
 * "GridOrientation" (+1 right-handed, -1 left-handed), and the counts "RegularisedNodes",
 * "BlankedNodes", "SanitisedNodes", "DegenerateCells", "FoldedCells", "HiddenCells".
 *
 * A multiblock output's field data lists the block-to-block interfaces found from the
 * geometry (faces whose nodes coincide within PeriodicTolerance, with the index map between
 * the blocks; names::BlockInterfaces in CurviFlowFieldContract.h). Across an interface the
 * Jacobian takes central differences with the neighbour's nodes, so the C-Space velocity is
 * as accurate at a block face as inside and continuous across it.
 *
 * Periodic axes are detected when the first and last planes coincide within
 * PeriodicTolerance times the bounding-box diagonal (AutoDetectPeriodicity), or set with
 * PeriodicAxes. Negative IBlank values (fringe points) are valid; only 0 is a hole. For a
 * multi-block input with fringe points (overlapping, Chimera blocks) the output's field data
 * gets each fringe node's donor, the cell of another block that holds it ("ChimeraDonors",
 * ChimeraDonorKernel.h; a warning counts the fringe nodes without one), which
 * vtkTextureAdvection uses to carry the texture from block to block.
 *
 * Bad input fails the request with an error: not a structured grid, no or non-3-component
 * vector array, fewer than two nodes along every axis, non-finite coordinates, non-finite
 * vectors (unless SanitizeNonFiniteVectors, which turns them into counted holes), an output
 * larger than MaximumOutputMemory, a floating-point property that is not finite.
 */
#ifndef vtkCToCSpaceResample_h
#define vtkCToCSpaceResample_h

#include "CurviFlowFiltersModule.h" // for export macro
#include "CurviFlowSetRange.h"      // for curviflowSetRangeMacro
#include "vtkDataObjectAlgorithm.h"

#include <array>   // for the ghost layers
#include <cstdint> // for std::uint8_t
#include <vector>  // for the node buffers

class vtkDataArray;
class vtkImageData;
class vtkStructuredGrid;

class CURVIFLOWFILTERS_EXPORT vtkCToCSpaceResample : public vtkDataObjectAlgorithm
{
public:
  static vtkCToCSpaceResample* New();
  vtkTypeMacro(vtkCToCSpaceResample, vtkDataObjectAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Texels per axis, at most 65536; an entry 0 is derived from SamplingFactor (default 0 0 0).
  curviflowSetVector3RangeMacro(OutputDimensions, int, 0, 1 << 16, "");
  vtkGetVector3Macro(OutputDimensions, int);
  ///@}

  ///@{
  /// Oversampling factor for derived dimensions: T = round(factor (N-1)) + 1 (default 1).
  curviflowSetRangeMacro(SamplingFactor, double, 1e-3, 1e3, "");
  vtkGetMacro(SamplingFactor, double);
  ///@}

  ///@{
  /**
   * Per-axis factors multiplying SamplingFactor, T_a = round(SamplingFactor f_a (N_a-1)) + 1
   * (default 1 1 1); vtkCurvilinearTextureSizer derives them from the screen.
   */
  curviflowSetVector3RangeMacro(AxisSamplingFactors, double, 1e-3, 1e3, "");
  vtkGetVector3Macro(AxisSamplingFactors, double);
  ///@}

  ///@{
  /// Round derived and explicit dimensions up to powers of two, as the paper (default off).
  vtkSetMacro(PowerOfTwo, bool);
  vtkGetMacro(PowerOfTwo, bool);
  vtkBooleanMacro(PowerOfTwo, bool);
  ///@}

  ///@{
  /// Relative threshold on the reciprocal condition number below which a node's Jacobian is
  /// regularised (default 1e-7, about float precision of the grid coordinates).
  curviflowSetRangeMacro(SingularityTolerance, double, 0.0, 1.0, "");
  vtkGetMacro(SingularityTolerance, double);
  ///@}

  ///@{
  /// Scaled corner Jacobian below which a cell is degenerate, or folded when its sign is
  /// opposite to the grid's orientation (default 1e-6).
  curviflowSetRangeMacro(DegenerateCellTolerance, double, 0.0, 1.0, "");
  vtkGetMacro(DegenerateCellTolerance, double);
  ///@}

  ///@{
  /// Detect periodic axes from coinciding first and last planes (default on).
  vtkSetMacro(AutoDetectPeriodicity, bool);
  vtkGetMacro(AutoDetectPeriodicity, bool);
  vtkBooleanMacro(AutoDetectPeriodicity, bool);
  ///@}

  ///@{
  /// Seam tolerance relative to the grid's bounding-box diagonal (default 1e-6); with a
  /// multiblock input also the tolerance of the block-to-block interfaces (relative to all
  /// blocks' diagonal), put on the output's field data (names::BlockInterfaces).
  curviflowSetRangeMacro(PeriodicTolerance, double, 0.0, 1.0, "");
  vtkGetMacro(PeriodicTolerance, double);
  ///@}

  ///@{
  /// Periodic axes used when AutoDetectPeriodicity is off (default 0 0 0).
  curviflowSetVector3RangeMacro(PeriodicAxes, int, 0, 1, "");
  vtkGetVector3Macro(PeriodicAxes, int);
  ///@}

  ///@{
  /// Honour the blanking point array (PLOT3D IBlank, 0 = hole) and vtkGhostType (default on).
  vtkSetMacro(UseBlanking, bool);
  vtkGetMacro(UseBlanking, bool);
  vtkBooleanMacro(UseBlanking, bool);
  vtkSetStringMacro(BlankingArrayName);
  vtkGetStringMacro(BlankingArrayName);
  ///@}

  ///@{
  /// Treat nodes with non-finite velocity as counted holes instead of failing (default off).
  vtkSetMacro(SanitizeNonFiniteVectors, bool);
  vtkGetMacro(SanitizeNonFiniteVectors, bool);
  vtkBooleanMacro(SanitizeNonFiniteVectors, bool);
  ///@}

  ///@{
  /// vtkAlgorithm::SINGLE_PRECISION (default, a GPU texture) or DOUBLE_PRECISION.
  curviflowSetRangeMacro(OutputPrecision, int, SINGLE_PRECISION, DOUBLE_PRECISION, "");
  vtkGetMacro(OutputPrecision, int);
  ///@}

  ///@{
  /// Size guard: largest output image in MiB (default 4096).
  curviflowSetRangeMacro(MaximumOutputMemory, double, 0.0, 1e12, "");
  vtkGetMacro(MaximumOutputMemory, double);
  ///@}

  ///@{
  /**
   * Keep the scratch memory of an execution (about 170 bytes per grid node) for the next one,
   * and refill output arrays nobody else holds, so that re-executing on a grid of the same
   * size (a new time step, another texture size) maps no new memory (default on). Off frees
   * the scratch memory after each execution.
   */
  vtkSetMacro(KeepWorkspace, bool);
  vtkGetMacro(KeepWorkspace, bool);
  vtkBooleanMacro(KeepWorkspace, bool);
  ///@}

protected:
  vtkCToCSpaceResample();
  ~vtkCToCSpaceResample() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Transform one grid into @p output; progress runs from @p p0 to @p p1. @p ghosts: the
  /// grid's ghost layers across block interfaces (central differences there), or nullptr.
  bool TransformGrid(vtkStructuredGrid* grid, vtkImageData* output, double p0, double p1,
    const std::array<std::vector<double>, 6>* ghosts = nullptr);
  void ComputeTexelCounts(const int nodes[3], int texels[3]) const;
  /// False with an error when a floating-point property is not finite (VTK's clamp macros let
  /// NaN through) or an axis sampling factor is not positive.
  bool CheckProperties();
  /// The grid's dimensions and its vector array to transform; nullptr with an error when the
  /// grid is empty, has fewer than 2 nodes along every axis, or has no fitting vector array.
  vtkDataArray* CheckGrid(vtkStructuredGrid* grid, int dims[3]);
  /// The texel counts for @p dims nodes; false with an error when the output would exceed
  /// MaximumOutputMemory.
  bool CheckOutputSize(const int dims[3], int texels[3]);
  struct Workspace;
  /// Coordinates and @p vectors of every node as doubles (3 per node) into @p ws, with the
  /// points' bounding-box diagonal and whether every velocity is finite; false with an error
  /// when a coordinate is not finite.
  bool ReadNodes(vtkStructuredGrid* grid, vtkDataArray* vectors, Workspace& ws);
  /**
   * Node flags: blanked nodes (blanking array 0 or hidden points, with UseBlanking) and
   * sanitised ones (non-finite velocity, then set to 0, with SanitizeNonFiniteVectors; an
   * error and false without), with their counts.
   */
  bool FlagNodes(vtkStructuredGrid* grid, std::vector<double>& velocity, bool velocityFinite,
    std::vector<std::uint8_t>& nodeFlags, vtkIdType& blanked, vtkIdType& sanitised);
  /// Flag the hidden cells of the grid's ghost array (with UseBlanking); their count.
  vtkIdType FlagHiddenCells(vtkStructuredGrid* grid, std::vector<std::uint8_t>& cellFlags) const;

  /// Scratch memory of TransformGrid, kept between executions when KeepWorkspace is on.
  Workspace* Scratch;

  int OutputDimensions[3] = { 0, 0, 0 };
  double SamplingFactor = 1.0;
  double AxisSamplingFactors[3] = { 1.0, 1.0, 1.0 };
  bool PowerOfTwo = false;
  double SingularityTolerance = 1e-7;
  double DegenerateCellTolerance = 1e-6;
  bool AutoDetectPeriodicity = true;
  double PeriodicTolerance = 1e-6;
  int PeriodicAxes[3] = { 0, 0, 0 };
  bool UseBlanking = true;
  char* BlankingArrayName = nullptr;
  bool SanitizeNonFiniteVectors = false;
  int OutputPrecision = SINGLE_PRECISION;
  double MaximumOutputMemory = 4096.0;
  bool KeepWorkspace = true;

private:
  vtkCToCSpaceResample(const vtkCToCSpaceResample&) = delete;
  void operator=(const vtkCToCSpaceResample&) = delete;
};

#endif
