// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowPipelineInput.h
 * @brief vtkCurviFlowPipeline's input: the grid its stages read, from the input connection
 * (a time series' start, a multi-block of one grid as that grid, the contract checked) and,
 * under MPI (pvbatch, pvserver, a VTK program with a vtkMPIController), made whole on the root
 * rank from every rank's piece (vtkCurviFlowGatherPieces), the dye seeds too. The root
 * resamples, advects and draws the one texture; the other ranks ("helpers") draw nothing, so
 * that any compositing of the ranks' images gives the root's picture, the one a single
 * process makes.
 *
 * Update is collective under MPI: every rank of the controller calls it, in the same order
 * (it gathers before anything that could fail on one rank only).
 */
#ifndef CurviFlowPipelineInput_h
#define CurviFlowPipelineInput_h

#include "CurviFlowRenderingModule.h" // for export macro
#include "vtkNew.h"                   // for members
#include "vtkSmartPointer.h"          // for members
#include "vtkType.h"                  // for vtkMTimeType

#include <cstdint> // for std::uint64_t
#include <string>
#include <vector>

class vtkAlgorithmOutput;
class vtkCurviFlowGatherPieces;
class vtkDataObject;
class vtkMultiProcessController;
class vtkStructuredGrid;
class vtkTextureSeeding;
class vtkTrivialProducer;

namespace curviflow
{
class UnsteadyStage;

class CURVIFLOWRENDERING_EXPORT PipelineInput
{
public:
  PipelineInput();
  ~PipelineInput();
  PipelineInput(const PipelineInput&) = delete;
  PipelineInput& operator=(const PipelineInput&) = delete;

  /// The ranks (default vtkMultiProcessController::GetGlobalController(); nullptr: one).
  void SetController(vtkMultiProcessController* controller);
  vtkMultiProcessController* GetController() const;
  /// More than one rank.
  bool IsDistributed() const;
  /// Distributed and not the root (rank 0): the pipeline draws nothing here.
  bool IsHelper() const;

  /// Where a time series starts for the steady stages (UseSeriesTimeRange, TimeRange[0]).
  struct SeriesStart
  {
    bool WholeSeries = true;
    double Time = 0.0;
  };

  /**
   * The grid from @p in (updated; a series' grid at @p start; on the root the ranks' pieces
   * made whole, and @p seeding's seeds likewise): a vtkStructuredGrid, or a multi-block of
   * them, that satisfies the volume contract for @p vectors (VectorsName; "": automatic).
   * nullptr with @p error when it fails; nullptr without an error on a helper rank.
   */
  vtkDataObject* Update(vtkAlgorithmOutput* in, UnsteadyStage& series, const SeriesStart& start,
    vtkTextureSeeding* seeding, const std::string& vectors, std::string& error);

  /// What the stages read after Update: a producer of the data Update checked (of its only
  /// grid when that is a composite of one).
  vtkAlgorithmOutput* GetGridPort() const { return this->GridPort; }
  /// The grids (the blocks) after Update.
  const std::vector<vtkStructuredGrid*>& GetGrids() const { return this->Grids; }

  /// What the ranks did in the last gather ("" with one rank), for the report.
  std::string Summary() const;

private:
  /// The grid and the seeds gathered (collective), when either changed on any rank; the
  /// gathered grid's port, or nullptr with @p error (on the root, and on a rank whose input
  /// @p failed). When a rank's input failed, nobody gathers and the root names that rank.
  vtkAlgorithmOutput* Gather(
    vtkAlgorithmOutput* in, vtkTextureSeeding* seeding, bool failed, std::string& error);

  /// What a gather last read from a port: another port, or other content (a new object or a
  /// modification whose content fingerprint differs), gathers again.
  struct Stamp
  {
    vtkAlgorithmOutput* Port = nullptr;
    vtkDataObject* Data = nullptr;
    vtkMTimeType Time = 0;
    std::uint64_t Hash = 0;
    /// Whether @p port holds other content than was taken (the same content in another object
    /// is taken as it is); the content read is kept fingerprinted for Take, which hashes only
    /// what Changed did not.
    bool Changed(vtkAlgorithmOutput* port);
    void Take(vtkAlgorithmOutput* port);
  };
  /// @p gather run on @p in (collective), its output into @p result, @p stamp taken; "" or
  /// @p what followed by the gather's error.
  std::string Regather(vtkCurviFlowGatherPieces* gather, vtkAlgorithmOutput* in,
    vtkTrivialProducer* result, Stamp& stamp, const char* what);
  Stamp GridStamp, SeedStamp;
  vtkAlgorithmOutput* SeedSource = nullptr; ///< the seeds given to the seeding
  std::string GridError, SeedError;

  vtkSmartPointer<vtkMultiProcessController> Controller;
  vtkNew<vtkCurviFlowGatherPieces> GridGather;
  vtkNew<vtkCurviFlowGatherPieces> SeedGather;
  vtkNew<vtkTrivialProducer> GatheredGrid, GatheredSeeds; ///< what the stages read
  vtkNew<vtkTrivialProducer> Checked; ///< the data Update checked (a composite's only grid)
  vtkNew<vtkTrivialProducer> NoSeeds; ///< a rank's seeds when others have some and it none
  vtkNew<vtkTrivialProducer> NoGrid;  ///< a rank's grid when its series failed at the start
  vtkAlgorithmOutput* GridPort = nullptr;
  std::vector<vtkStructuredGrid*> Grids;
};

} // namespace curviflow

#endif
