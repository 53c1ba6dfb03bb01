// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurviFlowGatherPieces
 * @brief   the pieces of a distributed curvilinear grid (or multi-block of them, or dye
 *          seeds) made whole on one rank
 *
 * Under MPI (ParaView's pvbatch and pvserver, a VTK program with a vtkMPIController) every rank
 * holds a piece: a structured extent of each block (ParaView's readers split along an axis,
 * with or without ghost layers), or no part of a block at all. This filter gives the root rank
 * (RootRank, default 0) the whole grid: per block, the union of the pieces' extents, every node
 * and cell at its place in that extent, with the pieces' points, point and cell arrays (ghost
 * markers dropped; a node two pieces share takes either's value, which are the same). The other
 * ranks get an empty object of the input's type. Poly data (P-Space seeds) is appended.
 *
 * The request is collective: every rank of the controller must execute it. Ranks may hold
 * different numbers of blocks (the missing ones count as empty pieces) and empty pieces. A
 * block's pieces must tile its extent's box (the union of their extents, no gap) and carry the
 * same arrays; else the request fails on the root with an error that says which block and why.
 *
 * A time series whose times the root's consumers ask for one after another (an unsteady
 * advection) is gathered with ServeTimes on: each execution on the root first tells the other
 * ranks the time it gathers (one broadcast), and they take part through ServeRoot() until the
 * root calls EndServing(). Each rank then asks its input for its own piece (piece = rank of the
 * number of ranks, no ghost layers) at that time.
 *
 * Without a controller, or with one process, the output is the input (shallow).
 */
#ifndef vtkCurviFlowGatherPieces_h
#define vtkCurviFlowGatherPieces_h

#include "CurviFlowFiltersModule.h" // for export macro
#include "CurviFlowSetRange.h"      // for curviflowSetRangeMacro
#include "vtkDataObjectAlgorithm.h"

#include <string> // for the error

class vtkMultiProcessController;

class CURVIFLOWFILTERS_EXPORT vtkCurviFlowGatherPieces : public vtkDataObjectAlgorithm
{
public:
  static vtkCurviFlowGatherPieces* New();
  vtkTypeMacro(vtkCurviFlowGatherPieces, vtkDataObjectAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The ranks (default vtkMultiProcessController::GetGlobalController()).
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  ///@{
  /// The rank that gets the whole data (default 0); clamped to the controller's ranks.
  curviflowSetRangeMacro(RootRank, int, 0, VTK_INT_MAX, "");
  vtkGetMacro(RootRank, int);
  ///@}

  /// True where this process has more than one rank and is not the root (its output is empty).
  bool IsHelperRank();

  /// Ranks that held a non-empty piece in the last request (on the root; 1 without MPI).
  vtkGetMacro(LastContributingRanks, int);

  ///@{
  /**
   * Gather a time series request by request (default off): on the root each execution tells
   * the other ranks its time first; they must be in ServeRoot() (not Update) meanwhile.
   */
  vtkSetMacro(ServeTimes, bool);
  vtkGetMacro(ServeTimes, bool);
  vtkBooleanMacro(ServeTimes, bool);
  ///@}

  /**
   * On a helper rank with ServeTimes: take part in each of the root's executions (this rank's
   * input updated at the root's time, its piece gathered) until the root calls EndServing().
   * False when this rank's input failed at one of the times; the root's request then fails,
   * naming the rank and the time. Returns at once on the root and without several ranks.
   */
  bool ServeRoot();
  /// On the root with ServeTimes: let the ranks in ServeRoot() return (a no-op elsewhere).
  void EndServing();

  /// Why the last request failed on this rank ("" when it did not).
  const char* GetLastError() { return this->LastError.c_str(); }

protected:
  vtkCurviFlowGatherPieces();
  ~vtkCurviFlowGatherPieces() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  /// The output is of the input's type.
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// With ServeTimes: this rank's piece at the requested time.
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The collective part of a request: @p input's pieces made whole into @p output on the root.
  int GatherInto(vtkDataObject* input, vtkDataObject* output);

  vtkMultiProcessController* Controller = nullptr;
  int RootRank = 0;
  bool ServeTimes = false;
  int LastContributingRanks = 1;
  std::string LastError;

private:
  vtkCurviFlowGatherPieces(const vtkCurviFlowGatherPieces&) = delete;
  void operator=(const vtkCurviFlowGatherPieces&) = delete;
};

#endif
