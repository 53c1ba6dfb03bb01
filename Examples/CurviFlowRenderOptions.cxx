// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowRenderOptions.h"
#include "vtkCurviFlowReader.h"

#include "CurviFlowExampleIO.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>

#include <vtksys/Glob.hxx>

namespace cfrender
{
namespace
{
using cfexample::NumberParser;

/// Largest --depth of the boundary subdivision.
constexpr int MaximumDepth = 8;

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

/// Face bits of a comma-separated list such as "jmin,kmin"; -1 for an unknown name.
int FaceBits(const std::string& list)
{
  static const char* names[6] = { "imin", "imax", "jmin", "jmax", "kmin", "kmax" };
  int bits = 0;
  std::stringstream s(Lower(list));
  std::string item;
  while (std::getline(s, item, ','))
  {
    const auto at = std::find(names, names + 6, item);
    if (at == names + 6)
    {
      return -1;
    }
    bits |= 1 << int(at - names);
  }
  return bits;
}

/// Accepted ranges of the numeric options (beyond them a run is empty, fails in the window
/// system, or runs for hours without a word).
using namespace curviflow::limits;
constexpr int MaximumFrames = 100000;
constexpr int MinimumSize = 16, MaximumSize = 8192;
constexpr int MaximumRakeSeeds = 10000;

/// The first option value out of its range, as a message naming the option and the range;
/// "" when all are valid.
std::string Problem(const Options& o)
{
  auto range = [](const char* option, double v, double lo, double hi) -> std::string
  {
    if (v >= lo && v <= hi)
      return std::string();
    std::ostringstream m;
    m << option << " " << v << " is out of range: give a value in [" << lo << ", " << hi << "]";
    return m.str();
  };
  const std::string checks[] = { range("--steps", o.Steps, 0, MaximumSteps),
    range("--frames", o.Frames, 0, MaximumFrames),
    range("--steps-per-frame", o.PerFrame, 0, MaximumSteps),
    range("--samples", o.Samples, 2, MaximumSlicesPerDiagonal),
    range("--depth", o.Depth, 0, MaximumDepth),
    range("--size (width)", o.Size[0], MinimumSize, MaximumSize),
    range("--size (height)", o.Size[1], MinimumSize, MaximumSize),
    range("--cluster (i)", o.Cluster[0], 1, MaximumClusterSize),
    range("--cluster (j)", o.Cluster[1], 1, MaximumClusterSize),
    range("--cluster (k)", o.Cluster[2], 1, MaximumClusterSize),
    range("--seeds", o.RakeSeeds, 1, MaximumRakeSeeds),
    range("--dye-radius", o.DyeRadius, 1e-3, MaximumDyeRadius), range("--spots", o.Spots, 0.0, 1.0),
    range("--fade", o.TrailBodies, 0.0, MaximumTrailBodyLengths),
    o.DtBodies == 0.0 ? std::string() : range("--dt", o.DtBodies, 1e-6, MaximumBodyLengthsPerStep),
    range("--tau", o.Tau, 1e-6, 1e6), range("--frame-time", o.FrameTime, 0.0, 1e6),
    o.FactorGiven ? range("--factor", o.Factor, 1e-3, MaximumSamplingFactor) : std::string(),
    range("--memory-budget", o.MemoryBudget, 1.0, 1e7),
    range("--time-budget", o.TimeBudget, 0.0, 1e7),
    range("--pixels-per-texel", o.PixelsPerTexel, 1e-3, 1e3),
    range("--zoom", o.Camera.Zoom, 1e-6, 1e6) };
  for (const std::string& c : checks)
  {
    if (!c.empty())
      return c;
  }
  if (o.Backend != "auto" && o.Backend != "gpu" && o.Backend != "cpu")
    return "--backend is auto, gpu or cpu, not '" + o.Backend + "'";
  if (o.TimeGiven && !(o.Time[0] <= o.Time[1]))
    return "--time T0 T1: T0 must not come after T1";
  if (o.Xyz.empty() != o.Q.empty())
    return "--xyz and --q go together";
  if (!(o.Mode == "percell" || o.Mode == "clustered" || o.Mode == "boundary" ||
        o.Mode == "reference" || o.Mode == "adaptive"))
    return "--mode '" + o.Mode + "' is not percell, clustered, adaptive, boundary or reference";
  if (o.FrameTime > 0.0 && o.Mode != "adaptive")
    return "--frame-time chooses the adaptive mode's tau: give --mode adaptive with it";
  if (!(o.Scheme.empty() || o.Scheme == "semilagrangian" || o.Scheme == "maccormack" ||
        o.Scheme == "levelset"))
    return "--scheme '" + o.Scheme + "' is not semilagrangian, maccormack or levelset";
  if (!(o.Focus.empty() || o.Focus == "q" || o.Focus == "vorticity"))
    return "--focus '" + o.Focus + "' is not q or vorticity";
  for (int a = 0; o.DyeBox && a < 3; ++a)
  {
    if (!(o.Box[2 * a] < o.Box[2 * a + 1]))
      return "--dye-box is empty or inverted along axis " + std::to_string(a) +
        " (give lo < hi for i, j and k)";
  }
  if (o.Rake && o.RakePoints[0] == o.RakePoints[3] && o.RakePoints[1] == o.RakePoints[4] &&
    o.RakePoints[2] == o.RakePoints[5] && o.RakeSeeds > 1)
    return "--rake has two equal end points (give --seeds 1 for one seed)";
  if (!o.Movie.empty() && o.Frames <= 0)
    return "--movie needs --frames N";
  return std::string();
}

/// The options of the camera and the context; false when @p a is none of them.
bool ParseViewOption(const std::string& a, const std::function<const char*()>& next, Options& o,
  bool& bad, NumberParser& num)
{
  auto triple = [&](double* v)
  {
    for (int c = 0; c < 3; ++c)
      v[c] = num.Real(a, next());
  };
  CameraOptions& c = o.Camera;
  if (a == "--azimuth")
    c.Azimuth = num.Real(a, next());
  else if (a == "--elevation")
  {
    c.Elevation = num.Real(a, next());
    c.HasElevation = true;
  }
  else if (a == "--zoom")
    c.Zoom = num.Real(a, next());
  else if (a == "--focal-point")
    triple(c.FocalPoint), c.HasFocalPoint = true;
  else if (a == "--position")
    triple(c.Position), c.HasPosition = true;
  else if (a == "--view-up")
    triple(c.ViewUp), c.HasViewUp = true;
  else if (a == "--parallel")
    c.Parallel = true;
  else if (a == "--palette")
  {
    o.Context.Palette = Lower(next());
    Palette p;
    bad = bad || !PaletteByName(o.Context.Palette, p);
  }
  else if (a == "--walls")
  {
    const std::string w = Lower(next());
    o.Context.Walls = w != "none";
    const int bits = (w == "auto" || w == "none") ? 0 : FaceBits(w);
    bad = bad || bits < 0;
    o.Context.ForcedFaces = std::max(bits, 0);
  }
  else if (a == "--no-outline")
    o.Context.Outline = false;
  else if (a == "--no-axes")
    o.Context.Axes = false;
  else if (a == "--no-shade")
    o.Shade = false;
  else if (a == "--no-preintegration")
    o.PreIntegration = false;
  else if (a == "--jitter")
    o.Jitter = true, o.PreIntegration = false;
  else
    return false;
  return true;
}

/// The options of the texture and its advection; false when @p a is none of them.
bool ParseTextureOption(
  const std::string& a, const std::function<const char*()>& next, Options& o, NumberParser& num)
{
  if (a == "--seeds")
    o.RakeSeeds = num.Integer(a, next());
  else if (a == "--dye-radius")
    o.DyeRadius = num.Real(a, next());
  else if (a == "--spots")
    o.Spots = num.Real(a, next());
  else if (a == "--factor")
    o.Factor = num.Real(a, next()), o.FactorGiven = true;
  else if (a == "--memory-budget")
    o.MemoryBudget = num.Real(a, next());
  else if (a == "--time-budget")
    o.TimeBudget = num.Real(a, next());
  else if (a == "--pixels-per-texel")
    o.PixelsPerTexel = num.Real(a, next());
  else if (a == "--steps")
    o.Steps = num.Integer(a, next());
  else if (a == "--dt")
    o.DtBodies = num.Real(a, next());
  else if (a == "--scheme")
    o.Scheme = Lower(next());
  else if (a == "--pulse")
    o.Pulse = num.Integer(a, next());
  else if (a == "--dye-box")
  {
    o.DyeBox = true;
    o.Rake = false;
    for (double& b : o.Box)
      b = num.Real(a, next());
  }
  else if (a == "--rake")
  {
    o.Rake = true;
    o.DyeBox = false;
    for (double& v : o.RakePoints)
      v = num.Real(a, next());
  }
  else if (a == "--fade")
    o.TrailBodies = num.Real(a, next());
  else if (a == "--tau")
    o.Tau = num.Real(a, next());
  else if (a == "--frame-time")
    o.FrameTime = num.Real(a, next());
  else if (a == "--seed-everywhere")
    o.SeedEverywhere = true;
  else if (a == "--focus")
    o.Focus = Lower(next());
  else
    return false;
  return true;
}

/// Input, slicing and output options; false when @p a is none of them.
/// --q FILE: the first solution file, then the next ones of a series; a FILE with * or ?
/// stands for the files it matches, in name order.
void AddSolutionFiles(const std::string& arg, Options& o)
{
  std::vector<std::string> files{ arg };
  if (arg.find_first_of("*?") != std::string::npos)
  {
    vtksys::Glob glob;
    glob.FindFiles(arg);
    files = glob.GetFiles();
    std::sort(files.begin(), files.end());
    if (files.empty())
      files.push_back(arg); // (reported as missing by the reader)
  }
  for (const std::string& f : files)
  {
    if (o.Q.empty())
      o.Q = f;
    else
      o.MoreQ.push_back(f);
  }
}

bool ParseJobOption(
  const std::string& a, const std::function<const char*()>& next, Options& o, NumberParser& num)
{
  if (a == "--xyz")
    o.Xyz = next();
  else if (a == "--q")
    AddSolutionFiles(next(), o);
  else if (a == "--vts" || a == "--data" || a == "--p3d")
    o.Vts = next();
  else if (a == "--array")
    o.Array = next();
  else if (a == "--mode")
    o.Mode = Lower(next());
  else if (a == "--block" || a == "--blocks")
  {
    const std::string b = next();
    vtkNew<vtkCurviFlowReader> blocks;
    if (b.empty() || !blocks->SetBlockList(b))
      num.Fail(a, b.c_str(), "a block number, a list such as 0,2, or all");
    o.Blocks = blocks->GetBlocks();
  }
  else if (a == "--depth")
    o.Depth = num.Integer(a, next());
  else if (a == "--color")
    o.ColorArray = next();
  else if (a == "--cluster")
    for (int c = 0; c < 3; ++c)
      o.Cluster[c] = num.Integer(a, next());
  else if (a == "--samples")
    o.Samples = num.Integer(a, next());
  else if (a == "--size")
  {
    o.Size[0] = num.Integer(a, next());
    o.Size[1] = num.Integer(a, next());
  }
  else if (a == "--frames")
    o.Frames = num.Integer(a, next());
  else if (a == "--time")
  {
    o.TimeGiven = true;
    for (double& t : o.Time)
      t = num.Real(a, next());
  }
  else if (a == "--steps-per-frame")
    o.PerFrame = num.Integer(a, next());
  else if (a == "--out")
    o.Out = next();
  else if (a == "--backend")
    o.Backend = next();
  else if (a == "--movie")
    o.Movie = next();
  else if (a == "--save-textures")
    o.SaveTextures = next();
  else if (a == "--interactive")
    o.Interactive = true;
  else if (a == "--exit-after")
    o.ExitAfter = num.Real(a, next());
  else
    return false;
  return true;
}
} // namespace

void Usage()
{
  const Options d; // (the defaults, most of them the pipeline's)
  std::cerr
    << "usage: curviflow-render [options]\n"
       "  --xyz FILE --q FILE     PLOT3D grid and solution (auto-detected; velocity = fn 200);\n"
       "                          --q again or a quoted 'flow_*.q': a Q-file series\n"
       "  --data FILE, --p3d FILE structured grids with a velocity: .vts, .pvts, .vtm or\n"
       "                          .cgns (every zone; cell data moved to the points); a time\n"
       "                          series: .pvd (of .vts/.pvts/.vtm), .p3d (PLOT3D meta file)\n"
       "                          or a time-accurate .cgns (two or more TimeValues)\n"
       "  --array NAME            vector array (default Velocity or the active vectors)\n"
       "  --blocks N,M,..|all     blocks of a multi-block file to show (default all)\n"
       "  --mode percell|clustered|adaptive|boundary|reference  slicing mode (default\n"
       "                          percell); adaptive: the fewest clusters that draw every\n"
       "                          grid node within --tau pixels of where percell does;\n"
       "                          reference: the exact picture, ray-cast on the CPU (slow)\n"
       "  --cluster A B C         cells per cluster (default "
    << d.Cluster[0] << " " << d.Cluster[1] << " " << d.Cluster[2]
    << ")\n"
       "  --tau T                 adaptive: the pixels a grid node may move (default "
    << d.Tau
    << ")\n"
       "  --frame-time S          adaptive: choose tau frame by frame for S seconds a frame\n"
       "                          (from --tau; a still picture takes trial frames first)\n"
       "  --depth N               boundary-subdivision depth (default "
    << d.Depth
    << ")\n"
       "  --color ARRAY|dye       colour by this grid array (its magnitude; opacity: the dye),\n"
       "                          with a legend (default for your data: the velocity), or by\n"
       "                          the dye (the embedded default's)\n"
       "  --samples N             slices per diagonal of the data's bounds (default "
    << d.Samples
    << ")\n"
       "  --factor F              texels per cell along every axis (default: from the screen,\n"
       "                          a texel per pixel of the cells' projected size, within the\n"
       "                          budgets below; 1 is one texel per node)\n"
       "  --pixels-per-texel P    screen pixels per texel when sized from the screen (default "
    << d.PixelsPerTexel
    << ")\n"
       "  --memory-budget MIB     memory of all textures together (default "
    << d.MemoryBudget
    << "); a texture\n"
       "                          above it is scaled down (from the screen) or refused (--factor)\n"
       "  --time-budget S         seconds of advection the screen-sized texture may take,\n"
       "                          at a nominal cost of a step (the same every run) (default "
    << d.TimeBudget
    << ";\n"
       "                          0: no limit)\n"
       "  --backend B             auto (default: the nominally faster of the two; both\n"
       "                          continue frames), gpu or cpu\n"
       "  --steps N               advection steps before the first frame (default "
    << d.Steps
    << ")\n"
       "  --dt D                  body lengths per step at the flow's reference speed (its\n"
       "                          volume-weighted median; the body: the no-slip walls along\n"
       "                          the mean flow, or the domain); default: the run carries the\n"
       "                          dye "
    << curviflow::DefaultRunBodies
    << " body lengths; each texel traces in sub-steps of at\n"
       "                          most one texel of its own travel (any step is stable)\n"
       "  --scheme S              semilagrangian|maccormack|levelset (default: levelset for a\n"
       "                          dye box, maccormack for a rake and noise spots)\n"
       "  --rake X0 Y0 Z0 X1 Y1 Z1  dye rake in P-Space (default for your data: sparse noise\n"
       "                          spots re-injected every step, streaks along the flow)\n"
       "  --spots F               fraction of texels that are noise spots (default "
    << d.Spots
    << ") of\n"
       "                          the seed region (default: a layer 1-3 nodes off the no-slip\n"
       "                          walls and the 2 % of nodes of largest Q-criterion, the\n"
       "                          vortex cores)\n"
       "  --seed-everywhere       noise spots in the whole grid instead\n"
       "  --focus q|vorticity     focus and context: the texture's opacity scaled by the\n"
       "                          Q-criterion (positive part) or the vorticity magnitude, up to\n"
       "                          its 95th percentile, so it fades where the flow does little\n"
       "  --dye-box I0 I1 J0 J1 K0 K1  dye box in C-Space (node-index units) instead of a rake\n"
       "  --seeds N               seed points along the rake (default "
    << d.RakeSeeds
    << ")\n"
       "  --dye-radius R          dye radius around each seed, index units (default "
    << d.DyeRadius
    << ")\n"
       "  --fade B                the dye trail's length in body lengths: it fades to 1/e\n"
       "                          over B body lengths of travel (default "
    << d.TrailBodies
    << "; 0: no fading)\n"
       "  --pulse N               inject the dye in the first N/2 steps of every N, so bands\n"
       "                          travel (default "
    << defaults::AnimationPulse
    << " with --frames, else 0: every step)\n"
       "  --walls auto|none|FACES the body: no-slip walls found from the flow (auto, default),\n"
       "                          none, or index faces taken whole besides, e.g. jmin,kmin\n"
       "  --palette paraview|white|dark  background and context colours (default paraview)\n"
       "  --no-outline --no-axes  leave out the grid's outline / the orientation axes\n"
       "  --no-shade              no gradient shading of the texture (default: lit)\n"
       "  --no-preintegration     one sample per slice (default: pre-integrated slabs)\n"
       "  --jitter                one jittered sample per slice: banding becomes fine noise\n"
       "                          (instead of pre-integrated slabs)\n"
       "  --azimuth D --elevation D --zoom Z   camera, framed on the walls (defaults 0, 25 -- 0\n"
       "                          where the view balances several wall faces -- and 1.3)\n"
       "  --focal-point X Y Z --position X Y Z --view-up X Y Z  camera vectors\n"
       "  --parallel              parallel projection\n"
       "  --size W H              image size (default "
    << d.Size[0] << " " << d.Size[1]
    << ")\n"
       "  --frames N              write N frames, advancing --steps-per-frame steps each\n"
       "  --steps-per-frame K     (default "
    << d.PerFrame
    << "); a time series: frames spaced evenly in\n"
       "                          physical time over the interval advected\n"
       "  --time T0 T1            a time series (.pvd, .p3d, .cgns, Q files): from T0 to T1\n"
       "                          (default: through the whole series)\n"
       "  --movie FILE.ogv        the frames also as an Ogg Theora movie (needs --frames)\n"
       "  --save-textures DIR     the advected C-Space textures (textures.vtm of .vti), the\n"
       "                          grid with the texture at its nodes (grid-textures.vtm of .vts)\n"
       "                          and the C-Space velocity with its quality flags (cspace.vtm)\n"
       "  --interactive           then a window to orbit in (trackball camera), the flow moving\n"
       "                          --steps-per-frame steps per frame (needs a display)\n"
       "  --exit-after S          close it after S s, writing its last frame interactive-last.png\n"
       "  --out DIR               output folder (default out)\n";
}

bool ParseOptions(int argc, char* argv[], Options& o, int& exitCode)
{
  bool bad = false;
  NumberParser num;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const std::function<const char*()> next = [&]()
    { return cfexample::NextArgument(i, argc, argv, Usage); };
    if (a == "--help" || a == "-h")
    {
      Usage();
      exitCode = 0;
      return false;
    }
    if (!ParseJobOption(a, next, o, num) && !ParseTextureOption(a, next, o, num) &&
      !ParseViewOption(a, next, o, bad, num))
    {
      std::cerr << "curviflow-render: unknown option '" << a << "' (see --help)\n";
      exitCode = 2;
      return false;
    }
  }
  if (!num.Error.empty())
  {
    std::cerr << "curviflow-render: " << num.Error << "\n";
    exitCode = 2;
    return false;
  }
  const char* display = std::getenv("DISPLAY");
  if (o.Interactive && !(display && *display))
  {
    std::cerr << "curviflow-render: --interactive needs a display (DISPLAY is not set)\n";
    exitCode = 2;
    return false;
  }
  const std::string problem = bad ? "an unknown --palette or --walls name" : Problem(o);
  if (!problem.empty())
  {
    std::cerr << "curviflow-render: " << problem << " (see --help)\n";
    exitCode = 2;
    return false;
  }
  return true;
}

} // namespace cfrender
