// SPDX-License-Identifier: BSD-3-Clause
// The benchmarks' timing: the median wall time of repeated runs.
#ifndef CurviFlowBenchTiming_h
#define CurviFlowBenchTiming_h

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace cfbench
{
/// Median wall time in seconds of @p runs calls of @p work.
inline double MedianSeconds(int runs, const std::function<void()>& work)
{
  std::vector<double> t;
  for (int r = 0; r < runs; ++r)
  {
    const auto t0 = std::chrono::steady_clock::now();
    work();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}
} // namespace cfbench

#endif
