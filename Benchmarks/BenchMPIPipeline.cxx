// SPDX-License-Identifier: BSD-3-Clause
// vtkCurviFlowPipeline over MPI ranks (run it under mpiexec -np N with LP_NUM_THREADS=1; it
// runs vtkSMPTools on one thread per rank, on VTK_SMP_MAX_THREADS where set): a synthetic
// O-grid of about CELLS cells (argument 1, default 1e6) cut into slabs along k, one per rank; the
// pipeline (CPU, one texel per node, STEPS steps, argument 2, default 10) gathers the pieces to
// rank 0, which resamples and advects. Prints, on rank 0, one line per stage with its seconds and
// the bytes the ranks sent, the whole update's (the gather, then rank 0's resample and advection),
// and the peak resident memory of rank 0 and of the largest other rank:
//   "ranks N, cells C, S steps: gather G s (B MiB to rank 0), update U s (ok), peak RSS rank 0
//    M MiB, largest other R MiB"
// Ratios against one rank are the reader's (run it at 1, 2 and 4 ranks in one session).
#include "vtkCurviFlowGatherPieces.h"
#include "vtkCurviFlowPipeline.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkSMPTools.h"

#include "vtkExecutive.h"
#include "vtkExtractGrid.h"
#include "vtkMPIController.h"
#include "vtkNew.h"
#include "vtkStructuredGrid.h"
#include "vtkTimerLog.h"

#include <sys/resource.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace
{
double PeakMiB()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0; // (kilobytes on Linux)
}
}

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> c;
  c->Initialize(&argc, &argv, 0);
  vtkMultiProcessController::SetGlobalController(c);
  vtkSMPTools::Initialize(std::getenv("VTK_SMP_MAX_THREADS") ? 0 : 1); // (one thread per rank)
  const double cells = argc > 1 ? std::atof(argv[1]) : 1e6;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 10;
  const int n = c->GetNumberOfProcesses(), me = c->GetLocalProcessId();
  // An O-grid of ni x 4 ni x ni/2 nodes (about 2 ni^3 cells).
  const int ni = std::max(8, static_cast<int>(std::cbrt(cells / 2.0)));
  vtkNew<vtkCurvilinearFlowSource> source;
  source->SetCase(vtkCurvilinearFlowSource::CYLINDER);
  source->SetDimensions(ni, 4 * ni, ni / 2);
  vtkNew<vtkExtractGrid> piece;
  piece->SetInputConnection(source->GetOutputPort());
  const int kCells = ni / 2 - 1;
  piece->SetVOI(0, ni - 1, 0, 4 * ni - 1, kCells * me / n, kCells * (me + 1) / n);
  piece->Update();
  vtkNew<vtkStructuredGrid> mine;
  mine->ShallowCopy(piece->GetOutput());
  // The gather alone, then the whole update (which gathers again, then resamples and advects
  // on rank 0).
  vtkNew<vtkTimerLog> clock;
  vtkNew<vtkCurviFlowGatherPieces> gather;
  gather->SetController(c);
  gather->SetInputData(mine);
  c->Barrier();
  clock->StartTimer();
  gather->Update();
  c->Barrier();
  clock->StopTimer();
  const double gatherSeconds = clock->GetElapsedTime();
  gather->SetInputData(nullptr);
  vtkNew<vtkCurviFlowPipeline> p;
  p->SetController(c);
  p->SetInputData(mine);
  p->SetBackend(vtkCurviFlowPipeline::CPU);
  p->SetSamplingFactor(1.0);
  p->SetNumberOfSteps(steps);
  c->Barrier();
  clock->StartTimer();
  const bool ok = p->Update();
  c->Barrier();
  clock->StopTimer();
  const double update = clock->GetElapsedTime();
  const double peak = PeakMiB(), mineOthers = me == 0 ? 0.0 : peak;
  double others = 0.0;
  c->Reduce(&mineOthers, &others, 1, vtkCommunicator::MAX_OP, 0);
  // (points and the source's vectors: 6 floats a node, from every rank but the root)
  const double moved = (n - 1) * double(mine->GetNumberOfPoints()) * 6 * 4 / (1 << 20);
  if (me == 0)
  {
    std::cout << "ranks " << n << ", cells " << double(ni - 1) * (4 * ni - 1) * (ni / 2 - 1) << ", "
              << steps << " steps: gather " << gatherSeconds << " s (" << moved
              << " MiB to rank 0), update " << update << " s (" << (ok ? "ok" : p->GetLastError())
              << "), peak RSS rank 0 " << peak << " MiB, largest other " << others << " MiB\n";
  }
  vtkMultiProcessController::SetGlobalController(nullptr);
  c->Finalize();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
