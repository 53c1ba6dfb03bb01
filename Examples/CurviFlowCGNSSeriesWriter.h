// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowCGNSSeriesWriter.h
 * @brief curviflow-series' unsteady CGNS file: one time-accurate file of every step, written
 * with VTK's bundled CGNS library (the SIDS layout vtkCGNSReader reads as a series).
 *
 * One base ("Base", SimulationType TimeAccurate) with one structured zone ("Zone"):
 * - the grid at the first time ("GridCoordinates"); a moving grid also has one
 *   GridCoordinates_t node per later step ("GridCoordinates0001", ...);
 * - one vertex FlowSolution_t node per step ("FlowSolution0000", ...): VelocityX/Y/Z (the
 *   lab-frame velocity) and, for a moving grid with it, GridVelocityX/Y/Z;
 * - BaseIterativeData with NumberOfSteps and TimeValues, and ZoneIterativeData with
 *   FlowSolutionPointers (and GridCoordinatesPointers for a moving grid).
 */
#ifndef CurviFlowCGNSSeriesWriter_h
#define CurviFlowCGNSSeriesWriter_h

#include "CurviFlowSeriesWriter.h"

#include "vtk_cgns.h"
#include VTK_CGNS(cgnslib.h)

#include <cstdio>
#include <string>
#include <vector>

namespace curviflow
{
namespace series
{
/// The SIDS name of step @p k's node with prefix @p prefix ("FlowSolution0003").
inline std::string StepNodeName(const char* prefix, int k)
{
  char number[16];
  std::snprintf(number, sizeof(number), "%04d", k);
  return prefix + std::string(number);
}

/// Component @p c of the 3-vectors @p v.
inline std::vector<double> Component(const std::vector<double>& v, int c)
{
  std::vector<double> out(v.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = v[3 * i + c];
  return out;
}

/// A Character array of @p names, each padded to 32 characters (CGNS' pointer lists).
inline bool WriteNames(const char* array, const std::vector<std::string>& names)
{
  std::string text;
  for (const std::string& n : names)
    text += n + std::string(32 - n.size(), ' ');
  cgsize_t dims[2] = { 32, static_cast<cgsize_t>(names.size()) };
  return cg_array_write(array, CGNS_ENUMV(Character), 2, dims, text.data()) == CG_OK;
}

/// Step @p k of the open file @p fn (base 1, zone 1): its grid node (moving grids, k > 0)
/// and its solution; false when a call fails.
inline bool WriteCGNSStep(int fn, int k, const UnsteadyStepData& step, bool moving)
{
  static const char* const coord[3] = { "CoordinateX", "CoordinateY", "CoordinateZ" };
  static const char* const vel[3] = { "VelocityX", "VelocityY", "VelocityZ" };
  static const char* const grid[3] = { "GridVelocityX", "GridVelocityY", "GridVelocityZ" };
  int index = 0, sol = 0, node = 0;
  if (k == 0 || moving)
  {
    if (k > 0 &&
      (cg_grid_write(fn, 1, 1, StepNodeName("GridCoordinates", k).c_str(), &node) != CG_OK ||
        cg_goto(fn, 1, "Zone_t", 1, "GridCoordinates_t", node, "end") != CG_OK))
      return false;
    cgsize_t dims[3] = { step.Grid.Dims[0], step.Grid.Dims[1], step.Grid.Dims[2] };
    for (int c = 0; c < 3; ++c)
    {
      const std::vector<double> x = Component(step.Grid.Points, c);
      const bool ok = k == 0
        ? cg_coord_write(fn, 1, 1, CGNS_ENUMV(RealDouble), coord[c], x.data(), &index) == CG_OK
        : cg_array_write(coord[c], CGNS_ENUMV(RealDouble), 3, dims, x.data()) == CG_OK;
      if (!ok)
        return false;
    }
  }
  if (cg_sol_write(fn, 1, 1, StepNodeName("FlowSolution", k).c_str(), CGNS_ENUMV(Vertex), &sol) !=
    CG_OK)
    return false;
  for (int c = 0; c < 3; ++c)
  {
    const std::vector<double> v = Component(step.Grid.Velocity, c);
    if (cg_field_write(fn, 1, 1, sol, CGNS_ENUMV(RealDouble), vel[c], v.data(), &index) != CG_OK)
      return false;
    if (!step.GridVelocity.empty())
    {
      const std::vector<double> g = Component(step.GridVelocity, c);
      if (cg_field_write(fn, 1, 1, sol, CGNS_ENUMV(RealDouble), grid[c], g.data(), &index) != CG_OK)
        return false;
    }
  }
  return true;
}

/// The iterative data: the times, and the steps' solution (and grid) node names.
inline bool WriteCGNSTimes(int fn, const std::vector<double>& times, bool moving)
{
  const int n = static_cast<int>(times.size());
  std::vector<std::string> solutions, grids;
  for (int k = 0; k < n; ++k)
  {
    solutions.push_back(StepNodeName("FlowSolution", k));
    grids.push_back(k == 0 ? std::string("GridCoordinates") : StepNodeName("GridCoordinates", k));
  }
  cgsize_t count = n;
  return cg_simulation_type_write(fn, 1, CGNS_ENUMV(TimeAccurate)) == CG_OK &&
    cg_biter_write(fn, 1, "BaseIterativeData", n) == CG_OK &&
    cg_goto(fn, 1, "BaseIterativeData_t", 1, "end") == CG_OK &&
    cg_array_write("TimeValues", CGNS_ENUMV(RealDouble), 1, &count, times.data()) == CG_OK &&
    cg_ziter_write(fn, 1, 1, "ZoneIterativeData") == CG_OK &&
    cg_goto(fn, 1, "Zone_t", 1, "ZoneIterativeData_t", 1, "end") == CG_OK &&
    WriteNames("FlowSolutionPointers", solutions) &&
    (!moving || WriteNames("GridCoordinatesPointers", grids));
}
} // namespace series

/**
 * WriteUnsteadySeries for a DIR/NAME.cgns (@p r.Out): every step in one time-accurate CGNS
 * file (see the file comment), written under a temporary name renamed when complete. "" or why
 * not.
 */
inline std::string WriteCGNSSeries(SeriesRequest& r)
{
  const std::string temporary = r.Out + ".tmp";
  const bool moving = r.Flow.Case == UnsteadyCase::RotatingGrid;
  UnsteadyStepData first;
  std::string bad = MakeStep(r, r.Start, first);
  if (!bad.empty())
    return bad;
  int fn = 0, base = 0, zone = 0;
  const int* d = first.Grid.Dims;
  cgsize_t size[9] = { d[0], d[1], d[2], d[0] - 1, d[1] - 1, d[2] - 1, 0, 0, 0 };
  if (cg_open(temporary.c_str(), CG_MODE_WRITE, &fn) != CG_OK)
    return "cannot write " + r.Out + " (" + cg_get_error() + ")";
  bool ok = cg_base_write(fn, "Base", 3, 3, &base) == CG_OK &&
    cg_zone_write(fn, base, "Zone", size, CGNS_ENUMV(Structured), &zone) == CG_OK;
  std::vector<double> times;
  for (int k = 0; k < r.Steps && ok; ++k)
  {
    const double t = r.Start + k * r.Spacing;
    UnsteadyStepData step;
    bad = k == 0 ? std::string() : MakeStep(r, t, step);
    ok = bad.empty() && series::WriteCGNSStep(fn, k, k == 0 ? first : step, moving);
    times.push_back(t);
  }
  ok = ok && series::WriteCGNSTimes(fn, times, moving);
  const std::string why = ok ? std::string() : std::string(cg_get_error());
  ok = cg_close(fn) == CG_OK && ok;
  if (!ok || std::rename(temporary.c_str(), r.Out.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    return !bad.empty() ? bad : "cannot write " + r.Out + (why.empty() ? "" : " (" + why + ")");
  }
  r.Written.push_back(r.Out);
  return std::string();
}
} // namespace curviflow

#endif
