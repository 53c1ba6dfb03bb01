// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowProgressStages.h
 * @brief Parallel stages of a filter that report progress and honour aborts (private to the
 * Filters module).
 */
#ifndef CurviFlowProgressStages_h
#define CurviFlowProgressStages_h

#include "vtkAlgorithm.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <functional>

namespace curviflow
{
/// A progress stage reports at most this many times.
constexpr vtkIdType MaximumProgressChunks = 20;
/// Fewest items per progress chunk: a parallel loop costs tens of microseconds to start.
constexpr vtkIdType MinimumChunkItems = 1 << 15;

/**
 * Runs the parallel work of a stage over [0, count) in at most MaximumProgressChunks chunks,
 * reporting progress from @p from to @p to (fractions of the whole transform) mapped into
 * [p0, p1]. Run is false when the algorithm was aborted.
 */
class ProgressStages
{
public:
  ProgressStages(vtkAlgorithm* algorithm, double p0, double p1)
    : Algorithm(algorithm)
    , P0(p0)
    , P1(p1)
  {
  }

  bool Run(vtkIdType count, double from, double to,
    const std::function<void(vtkIdType, vtkIdType)>& work) const
  {
    const vtkIdType chunks =
      std::max<vtkIdType>(1, std::min<vtkIdType>(count / MinimumChunkItems, MaximumProgressChunks));
    for (vtkIdType c = 0; c < chunks; ++c)
    {
      const vtkIdType b = count * c / chunks, e = count * (c + 1) / chunks;
      vtkSMPTools::For(b, e, [&](vtkIdType bb, vtkIdType ee) { work(bb, ee); });
      this->Algorithm->UpdateProgress(
        this->P0 + (this->P1 - this->P0) * (from + (to - from) * double(c + 1) / chunks));
      if (this->Algorithm->GetAbortExecute())
      {
        return false;
      }
    }
    return true;
  }

private:
  vtkAlgorithm* Algorithm;
  double P0;
  double P1;
};
} // namespace curviflow

#endif
