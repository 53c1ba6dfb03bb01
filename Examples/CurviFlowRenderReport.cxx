// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowRenderReport.h"

#include "CurviFlowExampleIO.h"
#include "CurviFlowFieldContract.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkImageData.h"
#include "vtkOpenGLTextureAdvection.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace cfrender
{
namespace
{
/// The report's name of a vtkTextureAdvection scheme.
const char* SchemeName(int scheme)
{
  return scheme == vtkTextureAdvection::LEVEL_SET
    ? "level-set dye"
    : (scheme == vtkTextureAdvection::MACCORMACK ? "MacCormack" : "semi-Lagrangian");
}

}

std::string Report(const Options& o, const RunSummary& run)
{
  int td[3];
  const int* gd = run.GridDims;
  run.Image->GetDimensions(td);
  bool periodic[3];
  curviflow::PeriodicAxes(run.Image, td, periodic);
  std::ostringstream adaptive;
  if (o.Mode == "adaptive")
  {
    adaptive << " tau " << run.Tau << " px"
             << (o.FrameTime > 0.0 ? " (chosen for " + std::to_string(o.FrameTime) +
                      " s a frame after " + std::to_string(run.TrialFrames) +
                      " trial frames: " + std::to_string(run.FrameTime) + " s)"
                                   : std::string())
             << ": " << run.AdaptiveClusters << " clusters, every grid node within "
             << std::setprecision(3) << run.AdaptiveDeviation << " px of where per cell draws it";
  }
  std::ostringstream r;
  r << "CurviFlow render\n"
    << "input:            " << run.Label << "\n"
    << "grid (P-Space):   "
    << (run.Blocks > 1 ? std::to_string(run.Blocks) + " blocks, first " : "") << gd[0] << " x "
    << gd[1] << " x " << gd[2] << " nodes" << run.Interfaces << "\n"
    << "texture (C-Space): " << (run.Blocks > 1 ? "first block " : "") << td[0] << " x " << td[1]
    << " x " << td[2] << " texels, periodic " << periodic[0] << periodic[1] << periodic[2] << "\n"
    << "texture size:     " << run.Sizing.Summary() << "\n"
    << "flow scales:      reference speed " << run.ReferenceSpeed
    << " (the cells' volume-weighted median), body length " << run.BodyLength
    << (run.BodyFromWalls ? " (the walls along the mean flow)" : " (the domain: no walls)") << "\n"
    << "advection:        " << o.Steps << " RK4 steps of dt = " << run.Dt << " ("
    << run.Dt * run.ReferenceSpeed / std::max(run.BodyLength, 1e-300)
    << " body lengths per step at the reference speed: the run carries the dye "
    << o.Steps * run.Dt * run.ReferenceSpeed / std::max(run.BodyLength, 1e-300)
    << " body lengths), sub-steps per texel mean " << run.SubStepMean << ", most "
    << run.SubStepMaximum << " (" << 100.0 * run.CappedFraction
    << " % of texels at the cap), on the " << run.Backend << run.Chosen
    << (o.Rake        ? ", P-Space rake of dye"
           : o.DyeBox ? ", C-Space dye box"
                      : ", sparse noise spots")
    << ", " << SchemeName(run.Scheme)
    << (run.Pulse > 0 ? ", pulsed every " + std::to_string(run.Pulse) + " steps" : std::string())
    << (run.Scheme == vtkTextureAdvection::LEVEL_SET ? std::string(" (sharp edges, no fading)")
           : run.Attenuation > 0.0 ? ", a trail of " + std::to_string(o.TrailBodies) +
             " body lengths (fading " + std::to_string(run.Attenuation) + " per step)"
                                   : std::string(", no fading"))
    << "\n"
    << "slicing:          " << o.Mode
    << (o.Mode == "clustered" ? " " + std::to_string(o.Cluster[0]) + "x" +
             std::to_string(o.Cluster[1]) + "x" + std::to_string(o.Cluster[2])
                              : std::string())
    << (o.Mode == "boundary" ? " depth " + std::to_string(o.Depth) : std::string())
    << adaptive.str()
    << (run.ShallowSlices > 0 ? " (less deep on " + std::to_string(run.ShallowSlices) +
             " slices: within " + std::to_string(run.MaximumTriangles) + " triangles per frame)"
                              : std::string())
    << (o.ColorArray.empty() ? std::string() : ", coloured by |" + o.ColorArray + "|") << ", "
    << o.Samples << " slices per diagonal ("
    << (o.Mode == "reference" ? "exact: ray-cast point samples on the slice planes, unshaded"
           : o.PreIntegration ? "pre-integrated slabs"
           : o.Jitter         ? "one jittered sample each"
                              : "one sample each")
    << "), " << run.Triangles << " triangles in the last frame (cells left out: " << run.Culled
    << " outside the view, " << run.Skipped << " empty)\n"
    << "context:          " << run.Context.Summary()
    << (run.WallViewShare > 0.0 ? "; the view shows the walls at " +
             std::to_string(int(100.0 * run.WallViewShare + 0.5)) +
             " % of their largest projected area, the mean flow across the screen"
                                : std::string())
    << "\n"
    << "seeds:            "
    << (o.Rake ? std::to_string(run.SeedsLocated) + " of " + std::to_string(o.RakeSeeds) +
             " rake seeds located in the grid"
           : (o.DyeBox || o.SeedEverywhere) ? std::string("as the options say")
                                            : run.Seeds.Summary())
    << "\n"
    << (run.Focus.empty() ? std::string() : "focus:            " + run.Focus + "\n")
    << "timings (s):      resample " << run.Seconds[0] << ", sizing " << run.Seconds[5]
    << ", advection " << run.Seconds[1] << ", walls and outline " << run.Seconds[2]
    << ", first frame " << run.Seconds[3] << " (slice geometry " << run.GeometrySeconds
    << "), all frames " << run.Seconds[4] << "\n"
    << (run.InteractiveFrames >= 0
           ? "interactive:      " + std::to_string(run.InteractiveFrames) + " frames drawn\n"
           : std::string())
    << "wrote:            ";
  for (const auto& w : run.Written)
    r << w << " ";
  r << o.Out << "/render-report.txt\n";
  return r.str();
}

bool FinishReport(const Options& o, const std::vector<vtkImageData*>& images,
  vtkCurvilinearSliceMapper* mapper, vtkOpenGLTextureAdvection* adv, RunSummary& run)
{
  run.Blocks = images.size();
  run.Image = images[0];
  run.Backend = adv->GetLastBackend();
  run.Triangles = mapper->GetLastTriangleCount();
  run.Culled = mapper->GetLastCulledCells();
  run.Skipped = mapper->GetLastSkippedCells();
  run.AdaptiveClusters = mapper->GetLastAdaptiveClusters();
  run.AdaptiveDeviation = mapper->GetLastAdaptiveDeviation();
  run.Tau = mapper->GetLastTau();
  run.FrameTime = mapper->GetLastFrameTime();
  run.ShallowSlices = mapper->GetLastShallowSlices();
  run.MaximumTriangles = mapper->GetMaximumSliceTriangles();
  run.GeometrySeconds = mapper->GetLastGeometryTime();
  run.Dt = adv->GetLastTimeStep();
  run.ReferenceSpeed = adv->GetLastReferenceSpeed();
  run.BodyLength = adv->GetLastBodyLength();
  run.BodyFromWalls = adv->GetLastBodyFromWalls();
  run.Attenuation = adv->GetLastAttenuation();
  run.SubStepMean = adv->GetLastSubStepMean();
  run.SubStepMaximum = adv->GetLastSubStepMaximum();
  run.CappedFraction = adv->GetLastCappedFraction();
  run.Scheme = adv->GetScheme();
  return cfexample::WriteReport(Report(o, run), o.Out + "/render-report.txt");
}

} // namespace cfrender
