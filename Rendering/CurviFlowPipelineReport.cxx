// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowPipelineReport.h"

#include "CurviFlowFieldContract.h"
#include "FlowScaleKernel.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkTextureAdvection.h"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <vector>

namespace curviflow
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

/// The report's name of an initial texture.
const char* TextureName(int texture)
{
  switch (texture)
  {
    case vtkTextureAdvection::DYE_SEEDS:
      return "dye at P-Space seeds";
    case vtkTextureAdvection::DYE_BOX:
      return "C-Space dye box";
    case vtkTextureAdvection::DYE_SPHERE:
      return "C-Space dye sphere";
    case vtkTextureAdvection::WHITE_NOISE:
      return "white noise";
    case vtkTextureAdvection::INPUT_TEXTURE:
      return "the given texture";
    default:
      return "sparse noise spots";
  }
}

/// The advection line (after "advection:").
std::string AdvectionLine(const PipelineReport& r)
{
  const double bodies = r.Dt * r.ReferenceSpeed / std::max(r.BodyLength, 1e-300);
  std::ostringstream s;
  s << r.Steps << " RK4 steps of dt = " << r.Dt << " (" << bodies
    << " body lengths per step at the reference speed: the run carries the dye " << r.Steps * bodies
    << " body lengths), sub-steps per texel mean " << r.SubStepMean << ", most " << r.SubStepMaximum
    << " (" << 100.0 * r.CappedFraction << " % of texels at the cap), on the " << r.Backend
    << r.Chosen << ", " << TextureName(r.InitialTexture) << ", " << SchemeName(r.Scheme);
  if (r.Pulse > 0)
    s << ", pulsed every " << r.Pulse << " steps";
  if (r.Scheme == vtkTextureAdvection::LEVEL_SET)
    s << " (sharp edges, no fading)";
  else if (r.Attenuation > 0.0)
    s << ", a trail of " << std::to_string(r.TrailBodies) << " body lengths (fading "
      << std::to_string(r.Attenuation) << " per step)";
  else
    s << ", no fading";
  return s.str();
}

/// The slicing line (after "slicing:").
std::string SlicingLine(const PipelineReport& r)
{
  std::ostringstream s;
  s << ModeName(r.Mode);
  if (r.Mode == vtkCurvilinearSliceMapper::CLUSTERED)
    s << " " << r.Cluster[0] << "x" << r.Cluster[1] << "x" << r.Cluster[2];
  if (r.Mode == vtkCurvilinearSliceMapper::BOUNDARY_SUBDIVISION)
    s << " depth " << r.Depth;
  if (r.Mode == vtkCurvilinearSliceMapper::ADAPTIVE)
  {
    s << " tau " << r.Tau << " px";
    if (r.FrameTimeTarget > 0.0)
      s << " (chosen for " << std::to_string(r.FrameTimeTarget) << " s a frame after "
        << r.TrialFrames << " trial frames: " << std::to_string(r.FrameTime) << " s)";
    s << ": " << r.AdaptiveClusters << " clusters, every grid node within " << std::setprecision(3)
      << r.AdaptiveDeviation << std::setprecision(6) << " px of where per cell draws it";
  }
  if (r.ShallowSlices > 0)
    s << " (less deep on " << r.ShallowSlices << " slices: within " << r.MaximumTriangles
      << " triangles per frame)";
  if (!r.ColorArray.empty())
    s << ", coloured by |" << r.ColorArray << "|";
  s << ", " << r.SlicesPerDiagonal << " slices per diagonal ("
    << (r.Mode == vtkCurvilinearSliceMapper::REFERENCE
           ? "exact: ray-cast point samples on the slice planes, unshaded"
           : r.PreIntegration ? "pre-integrated slabs"
           : r.Jittering      ? "one jittered sample each"
                              : "one sample each")
    << "), " << r.Triangles << " triangles in the last frame (cells left out: " << r.Culled
    << " outside the view, " << r.Skipped << " empty), blended "
    << (r.FloatBlending ? "in 32-bit floats" : "in the scene's framebuffer");
  return s.str();
}

/// The seeds line (after "seeds:").
std::string SeedsLine(const PipelineReport& r)
{
  if (r.InitialTexture == vtkTextureAdvection::DYE_SEEDS)
    return std::to_string(r.SeedsLocated) + " of " + std::to_string(r.SeedPoints) +
      " seed points located in the grid";
  if (!r.SeedRegion)
    return std::string(TextureName(r.InitialTexture)) + " in the whole grid (no seed region)";
  return r.Seeds.Summary();
}
} // namespace

const char* ModeName(int mode)
{
  switch (mode)
  {
    case vtkCurvilinearSliceMapper::CLUSTERED:
      return "clustered";
    case vtkCurvilinearSliceMapper::BOUNDARY_SUBDIVISION:
      return "boundary";
    case vtkCurvilinearSliceMapper::REFERENCE:
      return "reference";
    case vtkCurvilinearSliceMapper::ADAPTIVE:
      return "adaptive";
    default:
      return "percell";
  }
}

void PipelineReport::FromAdvection(vtkTextureAdvection* adv)
{
  this->Backend = adv->GetLastBackend();
  this->Steps = adv->GetNumberOfSteps();
  this->Dt = adv->GetLastTimeStep();
  this->ReferenceSpeed = adv->GetLastReferenceSpeed();
  this->BodyLength = adv->GetLastBodyLength();
  this->BodyFromWalls = adv->GetLastBodyFromWalls();
  this->Attenuation = adv->GetLastAttenuation();
  this->TrailBodies = adv->GetTrailBodyLengths();
  this->SubStepMean = adv->GetLastSubStepMean();
  this->SubStepMaximum = adv->GetLastSubStepMaximum();
  this->CappedFraction = adv->GetLastCappedFraction();
  this->InitialTexture = adv->GetInitialTexture();
  this->Scheme = adv->GetScheme();
  this->Pulse = adv->GetInjectionPeriod();
}

void PipelineReport::FromMapper(vtkCurvilinearSliceMapper* m)
{
  this->Mode = m->GetMode();
  m->GetClusterSize(this->Cluster);
  this->Depth = m->GetSubdivisionDepth();
  this->PreIntegration = m->GetPreIntegration();
  this->Jittering = m->GetUseJittering();
  this->FloatBlending = m->GetLastFloatingPointBlending();
  this->FrameTimeTarget = m->GetFrameTimeTarget();
  this->Triangles = m->GetLastTriangleCount();
  this->Culled = m->GetLastCulledCells();
  this->Skipped = m->GetLastSkippedCells();
  this->AdaptiveClusters = m->GetLastAdaptiveClusters();
  this->AdaptiveDeviation = m->GetLastAdaptiveDeviation();
  this->Tau = m->GetLastTau();
  this->FrameTime = m->GetLastFrameTime();
  this->ShallowSlices = m->GetLastShallowSlices();
  this->MaximumTriangles = m->GetMaximumSliceTriangles();
  this->GeometrySeconds = m->GetLastGeometryTime();
}

std::string PipelineReport::Text() const
{
  const bool several = this->Blocks > 1;
  std::ostringstream r;
  r << "grid (P-Space):   "
    << (several ? std::to_string(this->Blocks) + " blocks, first " : std::string())
    << this->GridDims[0] << " x " << this->GridDims[1] << " x " << this->GridDims[2] << " nodes"
    << this->Interfaces << "\n"
    << "texture (C-Space): " << (several ? "first block " : "") << this->TextureDims[0] << " x "
    << this->TextureDims[1] << " x " << this->TextureDims[2] << " texels, periodic "
    << this->Periodic[0] << this->Periodic[1] << this->Periodic[2] << "\n"
    << "c-space quality:  " << this->Quality << "\n"
    << "texture size:     " << this->Sizing.Summary() << "\n"
    << "flow scales:      reference speed " << this->ReferenceSpeed
    << " (the cells' volume-weighted median), body length " << this->BodyLength
    << (this->BodyFromWalls ? std::string(" (the walls along the mean flow)")
                            : " (the domain: no walls, or none " +
             std::to_string(int(100 * curviflow::MinimumBodyFraction)) +
             " % of it long along the mean flow)")
    << "\n"
    << "advection:        " << AdvectionLine(*this) << "\n"
    << "slicing:          " << SlicingLine(*this) << "\n"
    << "seeds:            " << SeedsLine(*this) << "\n";
  if (!this->Focus.empty())
    r << "focus:            " << this->Focus << "\n";
  if (!this->Unsteady.empty())
    r << "unsteady:         " << this->Unsteady << "\n";
  if (!this->Ranks.empty())
    r << "ranks:            " << this->Ranks << "\n";
  return r.str();
}

std::string CSpaceQualityOf(vtkDataObject* cspaceOutput)
{
  const char* counted[4] = { names::RegularisedNodes, names::DegenerateCells, names::FoldedCells,
    names::BlankedNodes };
  long long n[4] = { 0, 0, 0, 0 };
  for (vtkDataObject* image : LeavesOf(cspaceOutput))
    for (int c = 0; c < 4; ++c)
    {
      vtkDataArray* a = image->GetFieldData()->GetArray(counted[c]);
      n[c] += a && a->GetNumberOfTuples() > 0 ? static_cast<long long>(a->GetTuple1(0)) : 0;
    }
  std::ostringstream s;
  s << n[0] << " regularised nodes (singular lines), " << n[1] << " degenerate and " << n[2]
    << " folded cells, " << n[3] << " blanked nodes";
  return s.str();
}

/// ", N block interfaces (M nodes; ...)" from the C-Space output's field data ("" for one grid).
std::string InterfacesOf(vtkDataObject* cspaceOutput)
{
  vtkFieldData* fd = cspaceOutput ? cspaceOutput->GetFieldData() : nullptr;
  vtkDataArray* table = fd ? fd->GetArray(names::BlockInterfaces) : nullptr;
  vtkDataArray* nodes = fd ? fd->GetArray(names::InterfaceNodes) : nullptr;
  if (!table || !nodes || nodes->GetNumberOfTuples() < 1)
    return std::string();
  const vtkIdType n = table->GetNumberOfTuples();
  return ", " + std::to_string(n) + (n == 1 ? " block interface (" : " block interfaces (") +
    std::to_string(static_cast<long long>(nodes->GetTuple1(0))) +
    " nodes; advected as one field across them)";
}

/// The seeds that some block located (one on an interface is in both), of all seed points.
long long LocatedSeeds(vtkDataObject* advected, long long& points)
{
  std::vector<char> found;
  for (vtkDataObject* image : LeavesOf(advected))
  {
    vtkDataArray* xi = image->GetFieldData()->GetArray(names::SeedCSpaceCoordinates);
    for (vtkIdType s = 0; xi && s < xi->GetNumberOfTuples(); ++s)
    {
      found.resize(std::max<std::size_t>(found.size(), std::size_t(s) + 1), 0);
      found[s] = found[s] || xi->GetComponent(s, 0) >= 0.0;
    }
  }
  points = static_cast<long long>(found.size());
  return std::count(found.begin(), found.end(), 1);
}

std::string SeedsOutside(vtkDataSet* grid)
{
  double b[6];
  grid->GetBounds(b);
  std::ostringstream m;
  m << "the seeds lie entirely outside the grid (no seed located); the grid spans x [" << b[0]
    << ", " << b[1] << "], y [" << b[2] << ", " << b[3] << "], z [" << b[4] << ", " << b[5] << "]";
  return m.str();
}

} // namespace curviflow
