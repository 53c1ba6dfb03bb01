// SPDX-License-Identifier: BSD-3-Clause
// curviflow-series: an analytic unsteady flow (Kernels/UnsteadyFlows.h) written as a ParaView
// time series, DIR/NAME_0000.vts ... and DIR/NAME.pvd, for vtkCurviFlowReader, ParaView and
// the unsteady advection's tests (issue 27). --help lists the options.
#include "CurviFlowSeriesWriter.h"
#include "UnsteadyFlows.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
const char* const Usage =
  "usage: curviflow-series --case double-gyre|rotating-grid|vortex-street [--dims I J K]\n"
  "                        [--steps N] [--spacing DT] [--start T0] [--no-grid-velocity]\n"
  "                        --out DIR/NAME.pvd\n"
  "\n"
  "Writes an analytic unsteady flow on a curvilinear grid as a time series: DIR/NAME_0000.vts,\n"
  "DIR/NAME_0001.vts, ... (structured grids with the point vectors \"Velocity\", the lab-frame\n"
  "velocity, \"ExactIndexVelocity\", the exact C-Space velocity M^-1 (v - dX/dt), and for the\n"
  "moving grid \"GridVelocity\", dX/dt) and DIR/NAME.pvd, ParaView's collection of them with\n"
  "their times. Each file is written under a temporary name and renamed when complete.\n"
  "\n"
  "  --case NAME         double-gyre: Shadden et al.'s double gyre on [0,2]x[0,1]x[0,0.2], a "
  "static\n"
  "                      grid graded 100:1 toward the walls, period 10;\n"
  "                      rotating-grid: an annulus O-grid (r in [0.5, 2]) turning about z once\n"
  "                      in 10 time units, the fluid at rest;\n"
  "                      vortex-street: a Karman vortex street past a cylinder of radius 0.5 on\n"
  "                      an O-grid to radius 8 graded 100:1 toward the wall, period 5\n"
  "  --dims I J K        nodes along i, j, k (default 41 21 5; every one >= 2, J >= 3 for the\n"
  "                      O-grids, whose j is the angle)\n"
  "  --steps N           number of time steps (default 21)\n"
  "  --spacing DT        time between steps (default 0.5)\n"
  "  --start T0          time of the first step (default 0); step k is at T0 + k DT\n"
  "  --no-grid-velocity  leave out the GridVelocity array of the moving grid\n"
  "  --out DIR/NAME.pvd  the collection file; DIR is created when missing; DIR/NAME.p3d\n"
  "                      writes PLOT3D files (NAME_0000.q, ...; the grid NAME_0000.xyz,\n"
  "                      one per step for the moving grid, which has no GridVelocity there)\n"
  "                      and the PLOT3D meta file vtkPlot3DMetaReader reads; DIR/NAME.cgns\n"
  "                      one time-accurate CGNS file of every step (vtkCGNSReader reads it)\n"
  "  --help              this text\n"
  "\n"
  "Exit status: 0 written, 1 a file could not be written, 2 bad options.\n";

int BadOption(const std::string& why)
{
  std::fprintf(
    stderr, "curviflow-series: %s\n(curviflow-series --help lists the options)\n", why.c_str());
  return 2;
}

bool ParseInt(const char* text, long lo, long hi, int& v)
{
  char* end = nullptr;
  errno = 0;
  const long x = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || errno != 0 || x < lo || x > hi)
    return false;
  v = int(x);
  return true;
}

bool ParseDouble(const char* text, double& v)
{
  char* end = nullptr;
  const double x = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(x))
    return false;
  v = x;
  return true;
}

/// Parses @p argv into @p r; "" or why not.
std::string ParseOptions(int argc, char* argv[], curviflow::SeriesRequest& r, bool& help)
{
  bool haveCase = false;
  for (int a = 1; a < argc; ++a)
  {
    const std::string o = argv[a];
    const int left = argc - a - 1;
    if (o == "--help" || o == "-h")
      help = true;
    else if (o == "--no-grid-velocity")
      r.Flow.WriteGridVelocity = false;
    else if (o == "--case" && left >= 1)
    {
      const std::string name = argv[++a];
      haveCase = true;
      if (name == "double-gyre")
        r.Flow.Case = curviflow::UnsteadyCase::DoubleGyre;
      else if (name == "rotating-grid")
        r.Flow.Case = curviflow::UnsteadyCase::RotatingGrid;
      else if (name == "vortex-street")
        r.Flow.Case = curviflow::UnsteadyCase::VortexStreet;
      else
        return "unknown case '" + name + "' (double-gyre, rotating-grid, vortex-street)";
    }
    else if (o == "--dims" && left >= 3)
    {
      for (int c = 0; c < 3; ++c)
        if (!ParseInt(argv[++a], 2, 100000, r.Flow.Dims[c]))
          return std::string("--dims takes 3 integers in [2, 100000], not '") + argv[a] + "'";
    }
    else if (o == "--steps" && left >= 1)
    {
      if (!ParseInt(argv[++a], 1, 1000000, r.Steps))
        return std::string("--steps takes an integer in [1, 1000000], not '") + argv[a] + "'";
    }
    else if (o == "--spacing" && left >= 1)
    {
      if (!ParseDouble(argv[++a], r.Spacing) || !(r.Spacing > 0.0))
        return std::string("--spacing takes a finite number > 0, not '") + argv[a] + "'";
    }
    else if (o == "--start" && left >= 1)
    {
      if (!ParseDouble(argv[++a], r.Start))
        return std::string("--start takes a finite number, not '") + argv[a] + "'";
    }
    else if (o == "--out" && left >= 1)
      r.Out = argv[++a];
    else
      return "unknown option or missing value: '" + o + "'";
  }
  if (help)
    return std::string();
  if (!haveCase)
    return "--case is required";
  if (r.Out.empty())
    return "--out DIR/NAME.pvd is required";
  const std::size_t dot = r.Out.find_last_of('.');
  const std::size_t slash = r.Out.find_last_of('/');
  const std::string ext = dot == std::string::npos || (slash != std::string::npos && dot < slash)
    ? std::string()
    : r.Out.substr(dot);
  if (ext != ".pvd" && ext != ".p3d" && ext != ".cgns")
    return "--out must name a .pvd, .p3d or .cgns file (DIR/NAME.pvd), not '" + r.Out + "'";
  const std::string invalid = curviflow::ValidateUnsteadyParameters(r.Flow);
  return invalid.empty() ? std::string() : "bad --dims: " + invalid;
}
} // namespace

int main(int argc, char* argv[])
{
  curviflow::SeriesRequest r;
  bool help = false;
  const std::string bad = ParseOptions(argc, argv, r, help);
  if (help)
  {
    std::fputs(Usage, stdout);
    return 0;
  }
  if (!bad.empty())
    return BadOption(bad);
  const std::string error = curviflow::WriteUnsteadySeries(r);
  if (!error.empty())
  {
    std::fprintf(stderr, "curviflow-series: error: %s\n", error.c_str());
    return 1;
  }
  const curviflow::UnsteadyParameters& p = r.Flow;
  std::printf("wrote: %s: %d steps of %s (%d x %d x %d nodes), t = %g to %g (period %g)%s\n",
    r.Out.c_str(), r.Steps, curviflow::UnsteadyCaseName(p.Case), p.Dims[0], p.Dims[1], p.Dims[2],
    r.Start, r.Start + (r.Steps - 1) * r.Spacing, curviflow::UnsteadyPeriod(p),
    p.Case == curviflow::UnsteadyCase::RotatingGrid && p.WriteGridVelocity ? ", with GridVelocity"
                                                                           : "");
  return 0;
}
