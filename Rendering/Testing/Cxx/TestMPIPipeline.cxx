// SPDX-License-Identifier: BSD-3-Clause
// vtkCurviFlowPipeline over MPI ranks (run by mpiexec with 1 to 4 ranks): every rank holds a
// piece of the grid, the pipeline gathers them to rank 0, which makes the one texture.
// - vtkCurviFlowGatherPieces: pieces of an O-grid cut along the angle (their boxes overlap)
//   and along k, sharing their face layers, one rank's piece empty (3 ranks and more), give
//   the whole grid on rank 0: the same extent, points and arrays bit for bit; a multi-block
//   whose ranks hold different numbers of blocks gives both blocks;
// - the pipeline on the pieces (CPU, 20 steps, the seed region, MacCormack): rank 0's texture
//   equals one process's on the whole grid, max |difference| 0 (the texture across every
//   piece face is the one-process texture); the other ranks' Update succeeds, draws nothing;
// - pieces with a gap between them fail on rank 0 with an error that says so, and no rank
//   hangs (every rank returns from the same number of collective calls);
// - a time series read piece by piece on the ranks (vtkCurvilinearFlowSource gives each rank
//   its sub-extent of every stored step): the double gyre on a static grid and the rotating
//   O-grid (a moving grid, its velocity estimated from the coordinates), advected to t = 1 by
//   Update, on to 2 by AdvanceTo (continued) and 2 steps more by Advance, every stored step
//   gathered from all ranks: rank 0's texture equals one process's, max |difference| 0;
// - a series whose last rank cannot make its piece beyond t = 1.7: AdvanceTo(2) fails on rank
//   0 with an error naming that rank and the time; one whose last rank cannot make it at all:
//   Update fails on rank 0 naming that rank; every rank returns (no hang).
#include "CurviFlowTestMacros.h"
#include "CurviFlowTextureCompare.h"
#include "vtkCurviFlowGatherPieces.h"
#include "vtkCurviFlowPipeline.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkOpenGLTextureAdvection.h"

#include "vtkCurvilinearSliceMapper.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkExtractGrid.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMPIController.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"
#include "vtkVolume.h"

#include <cstring>
#include <iostream>
#include <string>

namespace
{
vtkSmartPointer<vtkStructuredGrid> WholeGrid(int kase, int ni, int nj, int nk)
{
  vtkNew<vtkCurvilinearFlowSource> source;
  source->SetCase(kase);
  source->SetDimensions(ni, nj, nk);
  source->Update();
  auto grid = vtkSmartPointer<vtkStructuredGrid>::New();
  grid->ShallowCopy(source->GetOutput());
  return grid;
}

/**
 * Rank @p rank's piece of @p whole, cut along @p axis into @p pieces slabs that share their
 * face layers; with @p gap, neighbours do not share them (a layer of nodes is nobody's).
 * Ranks beyond @p pieces get an empty grid.
 */
vtkSmartPointer<vtkStructuredGrid> PieceOf(
  vtkStructuredGrid* whole, int axis, int rank, int pieces, bool gap = false)
{
  auto out = vtkSmartPointer<vtkStructuredGrid>::New();
  if (rank >= pieces)
    return out;
  int e[6];
  whole->GetExtent(e);
  const int lo = e[2 * axis], cells = e[2 * axis + 1] - e[2 * axis];
  e[2 * axis] = lo + cells * rank / pieces + (gap && rank > 0 ? 2 : 0);
  e[2 * axis + 1] = lo + cells * (rank + 1) / pieces;
  vtkNew<vtkExtractGrid> extract;
  extract->SetInputData(whole);
  extract->SetVOI(e);
  extract->Update();
  out->ShallowCopy(extract->GetOutput());
  return out;
}

/// Max |a - b| over the points and every point array; -1 when extents or arrays differ.
double GridDifference(vtkStructuredGrid* a, vtkStructuredGrid* b)
{
  int ea[6], eb[6];
  a->GetExtent(ea);
  b->GetExtent(eb);
  if (std::memcmp(ea, eb, sizeof(ea)) != 0 || a->GetNumberOfPoints() != b->GetNumberOfPoints())
    return -1.0;
  double d = 0.0;
  auto compare = [&d](vtkDataArray* x, vtkDataArray* y)
  {
    if (!x || !y || x->GetNumberOfValues() != y->GetNumberOfValues())
      return false;
    for (vtkIdType v = 0; v < x->GetNumberOfValues(); ++v)
      d =
        std::max(d, std::abs(x->GetVariantValue(v).ToDouble() - y->GetVariantValue(v).ToDouble()));
    return true;
  };
  if (!compare(a->GetPoints()->GetData(), b->GetPoints()->GetData()))
    return -1.0;
  for (int i = 0; i < b->GetPointData()->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* y = b->GetPointData()->GetArray(i);
    if (y && !compare(a->GetPointData()->GetArray(y->GetName()), y))
      return -1.0;
  }
  return d;
}

/// The pipeline's settings of this test: CPU, one texel per node, 20 steps.
void Configure(vtkCurviFlowPipeline* p)
{
  p->SetBackend(vtkCurviFlowPipeline::CPU);
  p->SetSamplingFactor(1.0);
  p->SetNumberOfSteps(20);
}

int CheckGather(vtkMultiProcessController* c, vtkStructuredGrid* whole)
{
  const int n = c->GetNumberOfProcesses(), me = c->GetLocalProcessId();
  const int pieces = n >= 3 ? n - 1 : n; // (3 ranks and more: the last holds nothing)
  for (int axis : { 1, 2 })
  {
    vtkNew<vtkCurviFlowGatherPieces> gather;
    gather->SetController(c);
    gather->SetInputData(PieceOf(whole, axis, me, pieces));
    CF_CHECK(gather->GetExecutive()->Update());
    auto* out = vtkStructuredGrid::SafeDownCast(gather->GetOutputDataObject(0));
    CF_CHECK(out);
    if (me == 0)
    {
      const double d = GridDifference(out, whole);
      std::cout << "gathered along axis " << axis << " from " << gather->GetLastContributingRanks()
                << " ranks: max |difference| " << d << "\n";
      CF_CHECK(d == 0.0 && gather->GetLastContributingRanks() == pieces);
    }
    else
      CF_CHECK(out->GetNumberOfPoints() == 0);
  }
  // Blocks: block 0 cut over the ranks; block 1 whole on rank 0, missing on the last rank
  // (whose multi-block has one block only).
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetNumberOfBlocks(me == n - 1 && n > 1 ? 1 : 2);
  blocks->SetBlock(0, PieceOf(whole, 2, me, n));
  if (blocks->GetNumberOfBlocks() == 2)
    blocks->SetBlock(1, me == 0 ? whole : nullptr);
  vtkNew<vtkCurviFlowGatherPieces> gather;
  gather->SetController(c);
  gather->SetInputData(blocks);
  CF_CHECK(gather->GetExecutive()->Update());
  auto* out = vtkMultiBlockDataSet::SafeDownCast(gather->GetOutputDataObject(0));
  CF_CHECK(out);
  if (me == 0)
  {
    CF_CHECK(out->GetNumberOfBlocks() == 2);
    for (unsigned int b = 0; b < 2; ++b)
    {
      auto* g = vtkStructuredGrid::SafeDownCast(out->GetBlock(b));
      CF_CHECK_MSG(g && GridDifference(g, whole) == 0.0, "block " << b);
    }
    std::cout << "multi-block with " << (n > 1 ? "different" : "the same")
              << " block counts on the ranks: both blocks whole\n";
  }
  return EXIT_SUCCESS;
}

int CheckPipeline(vtkMultiProcessController* c, vtkStructuredGrid* whole)
{
  const int n = c->GetNumberOfProcesses(), me = c->GetLocalProcessId();
  const int pieces = n >= 3 ? n - 1 : n;
  vtkNew<vtkCurviFlowPipeline> ranks;
  ranks->SetController(c);
  Configure(ranks);
  ranks->SetInputData(PieceOf(whole, 1, me, pieces));
  const bool ok = ranks->Update();
  CF_CHECK_MSG(ok, ranks->GetLastError());
  if (me != 0)
  {
    CF_CHECK(!ranks->GetVolume()->GetVisibility());
    CF_CHECK(ranks->Advance(4));
    return EXIT_SUCCESS;
  }
  vtkNew<vtkCurviFlowPipeline> alone;
  alone->SetController(nullptr);
  Configure(alone);
  alone->SetInputData(whole);
  CF_CHECK_MSG(alone->Update(), alone->GetLastError());
  const double d = cftest::MaxTextureDifference(
    ranks->GetAdvection()->GetOutputDataObject(0), alone->GetAdvection()->GetOutputDataObject(0));
  std::cout << "texture on " << n << " ranks against one process: max |difference| " << d << "\n"
            << ranks->GetReportText();
  CF_CHECK(d == 0.0 && ranks->GetVolume()->GetVisibility());
  CF_CHECK(std::string(ranks->GetReportText()).find("MPI ranks") != std::string::npos || n == 1);
  return EXIT_SUCCESS;
}

int CheckGap(vtkMultiProcessController* c, vtkStructuredGrid* whole)
{
  const int n = c->GetNumberOfProcesses(), me = c->GetLocalProcessId();
  if (n < 2)
    return EXIT_SUCCESS;
  vtkNew<vtkCurviFlowPipeline> p;
  p->SetController(c);
  Configure(p);
  p->SetInputData(PieceOf(whole, 2, me, n, true));
  const bool ok = p->Update();
  if (me == 0)
  {
    std::cout << "pieces with a gap: " << p->GetLastError() << "\n";
    CF_CHECK(!ok && std::string(p->GetLastError()).find("uncovered") != std::string::npos);
  }
  else
    CF_CHECK(ok);
  return EXIT_SUCCESS;
}

/// The series of these checks: case @p kase, 25 x 17 x 3 nodes, 6 stored steps 0.5 apart.
void SeriesSource(vtkCurvilinearFlowSource* s, int kase)
{
  s->SetCase(kase);
  s->SetDimensions(25, 17, 3);
  s->SetNumberOfTimeSteps(6);
  s->SetTimeStepSpacing(0.5);
}

/// The double gyre, except that rank @p Failing cannot make its piece beyond @p FailBeyond.
class FailingSource : public vtkCurvilinearFlowSource
{
public:
  static FailingSource* New();
  vtkTypeMacro(FailingSource, vtkCurvilinearFlowSource);
  int Failing = -1;
  double FailBeyond = 0.0;

protected:
  int RequestData(
    vtkInformation* request, vtkInformationVector** in, vtkInformationVector* out) override
  {
    vtkInformation* info = out->GetInformationObject(0);
    using SDDP = vtkStreamingDemandDrivenPipeline;
    const double t = info->Has(SDDP::UPDATE_TIME_STEP()) ? info->Get(SDDP::UPDATE_TIME_STEP()) : 0;
    if (t > this->FailBeyond &&
      vtkMultiProcessController::GetGlobalController()->GetLocalProcessId() == this->Failing)
    {
      vtkErrorMacro(<< "(on purpose) no piece at t = " << t);
      return 0;
    }
    return this->Superclass::RequestData(request, in, out);
  }
};
vtkStandardNewMacro(FailingSource);

/// The last rank fails beyond @p beyond: at the start (-1: Update fails) or later (1.7:
/// AdvanceTo(2) fails); rank 0 names the rank, every rank returns.
int CheckSeriesFailure(vtkMultiProcessController* c, double beyond)
{
  const int n = c->GetNumberOfProcesses(), me = c->GetLocalProcessId();
  if (n < 2)
    return EXIT_SUCCESS;
  vtkNew<FailingSource> source;
  SeriesSource(source, vtkCurvilinearFlowSource::DOUBLE_GYRE);
  source->Failing = n - 1;
  source->FailBeyond = beyond;
  vtkNew<vtkCurviFlowPipeline> p;
  p->SetController(c);
  Configure(p);
  p->SetAdvectionTime(1.0);
  p->SetInputConnection(source->GetOutputPort());
  const bool updated = p->Update();
  const std::string first = p->GetLastError();
  const bool advanced = p->AdvanceTo(2.0);
  if (me == 0)
  {
    const std::string error = beyond < 0 ? first : std::string(p->GetLastError());
    std::cout << "a rank without its piece beyond t = " << beyond << ": " << error << "\n";
    const std::string rank = beyond < 0
      ? "failed on MPI rank " + std::to_string(n - 1)
      : "rank " + std::to_string(n - 1) + " could not read its piece";
    CF_CHECK(updated == (beyond >= 0) && !advanced && error.find(rank) != std::string::npos);
  }
  return EXIT_SUCCESS;
}

/// The time series of case @p kase: rank 0's texture against one process's (see the top).
int CheckSeries(vtkMultiProcessController* c, int kase)
{
  const int me = c->GetLocalProcessId();
  vtkNew<vtkCurvilinearFlowSource> pieces, whole;
  for (vtkCurvilinearFlowSource* s : { pieces.GetPointer(), whole.GetPointer() })
  {
    SeriesSource(s, kase);
    s->SetWriteGridVelocity(false); // (a moving grid's velocity from its coordinates' steps)
  }
  vtkNew<vtkCurviFlowPipeline> ranks, alone;
  ranks->SetController(c);
  alone->SetController(nullptr);
  for (vtkCurviFlowPipeline* p : { ranks.GetPointer(), alone.GetPointer() })
  {
    Configure(p);
    p->SetAdvectionTime(1.0);
    p->SetInputConnection((p == ranks ? pieces : whole)->GetOutputPort());
  }
  // (Every call on every rank, whatever the last gave: they are collective.)
  bool ok = ranks->Update();
  ok = ranks->AdvanceTo(2.0) && ok;
  ok = ranks->Advance(2) && ok;
  CF_CHECK_MSG(ok, ranks->GetLastError());
  if (me != 0)
  {
    CF_CHECK(!ranks->GetVolume()->GetVisibility());
    return EXIT_SUCCESS;
  }
  CF_CHECK_MSG(
    alone->Update() && alone->AdvanceTo(2.0) && alone->Advance(2), alone->GetLastError());
  const double d = cftest::MaxTextureDifference(
    ranks->GetMapper()->GetInputDataObject(1, 0), alone->GetMapper()->GetInputDataObject(1, 0));
  const std::string report = ranks->GetReportText();
  std::cout << pieces->GetCaseAsString() << " series on " << c->GetNumberOfProcesses()
            << " ranks against one process: max |difference| " << d << "\n"
            << report;
  CF_CHECK(d == 0.0 && ranks->GetVolume()->GetVisibility());
  CF_CHECK(report.find("continued") != std::string::npos);
  // The grid drawn (a moving one at the time reached) is one process's too.
  auto* drawn = vtkStructuredGrid::SafeDownCast(ranks->GetMapper()->GetInputDataObject(0, 0));
  auto* drawnAlone = vtkStructuredGrid::SafeDownCast(alone->GetMapper()->GetInputDataObject(0, 0));
  CF_CHECK(drawn && drawnAlone && GridDifference(drawn, drawnAlone) == 0.0);
  const std::string all = std::to_string(c->GetNumberOfProcesses());
  CF_CHECK(c->GetNumberOfProcesses() == 1 ||
    report.find("stored steps gathered from " + all + " of " + all) != std::string::npos);
  return EXIT_SUCCESS;
}
}

int TestMPIPipeline(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv, 0);
  vtkMultiProcessController::SetGlobalController(controller);
  auto grid = WholeGrid(vtkCurvilinearFlowSource::CYLINDER, 20, 33, 12);
  int result = CheckGather(controller, grid);
  if (result == EXIT_SUCCESS)
    result = CheckPipeline(controller, grid);
  if (result == EXIT_SUCCESS)
    result = CheckGap(controller, grid);
  for (int kase :
    { vtkCurvilinearFlowSource::DOUBLE_GYRE, vtkCurvilinearFlowSource::ROTATING_GRID })
    if (result == EXIT_SUCCESS)
      result = CheckSeries(controller, kase);
  for (double beyond : { -1.0, 1.7 })
    if (result == EXIT_SUCCESS)
      result = CheckSeriesFailure(controller, beyond);
  // Every rank's verdict: one failure fails all (mpiexec's exit code is then non-zero).
  int worst = result;
  controller->AllReduce(&result, &worst, 1, vtkCommunicator::MAX_OP);
  if (controller->GetLocalProcessId() == 0)
    std::cout << (worst == EXIT_SUCCESS ? "PASS" : "FAIL") << " on "
              << controller->GetNumberOfProcesses() << " ranks\n";
  vtkMultiProcessController::SetGlobalController(nullptr);
  controller->Finalize();
  return worst;
}
