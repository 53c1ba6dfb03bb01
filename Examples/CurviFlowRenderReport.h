// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowRenderReport.h
 * @brief curviflow-render's report: what a run did and found, printed and written to
 * render-report.txt.
 */
#ifndef CurviFlowRenderReport_h
#define CurviFlowRenderReport_h

#include "CurviFlowRenderContext.h"
#include "CurviFlowRenderOptions.h"
#include "CurviFlowRenderSizing.h"
#include "CurviFlowSeedRegion.h"

#include "vtkType.h"

#include <string>
#include <vector>

class vtkCurvilinearSliceMapper;
class vtkImageData;
class vtkOpenGLTextureAdvection;

namespace cfrender
{
/// What a run did and found, for the report.
struct RunSummary
{
  std::string Label;             ///< the input
  int GridDims[3] = { 0, 0, 0 }; ///< its (first) grid's nodes
  std::size_t Blocks = 1;
  vtkImageData* Image = nullptr;
  const char* Backend = "";
  std::string Chosen;                                ///< why that backend (--backend auto)
  vtkIdType Triangles = 0, Culled = 0, Skipped = 0;  ///< slice triangles; cells left out
  vtkIdType ShallowSlices = 0, MaximumTriangles = 0; ///< boundary subdivision's budget
  int TrialFrames = 0;                               ///< --frame-time's, for a still
  vtkIdType AdaptiveClusters = 0;                    ///< adaptive: clusters, largest
  double AdaptiveDeviation = 0.0;                    ///< node deviation (px)
  double Tau = 0.0, FrameTime = 0.0;                 ///< adaptive: the last frame's
  std::vector<std::string> Written;
  double Dt = 0.0;
  double ReferenceSpeed = 0.0, BodyLength = 0.0, Attenuation = 0.0; ///< the flow's terms
  bool BodyFromWalls = false;
  double SubStepMean = 0.0, CappedFraction = 0.0;
  int SubStepMaximum = 0;
  int Scheme = 0;
  int Pulse = 0; ///< --pulse's period in effect (0: none)
  ContextReport Context;
  double WallViewShare = 0.0; ///< the walls' projected area in the view / their largest
  curviflow::SeedReport Seeds;
  long long SeedsLocated = 0; ///< of a rake
  std::string Focus;          ///< what --focus did
  SizingReport Sizing;
  std::string Interfaces; ///< ", N block interfaces (M nodes)" of a multiblock
  /// Wall-clock seconds: resample, advection, context (walls, outline), first frame, all
  /// frames, sizing the texture (measuring a step's cost).
  double Seconds[6] = { 0, 0, 0, 0, 0, 0 };
  double GeometrySeconds = 0.0; ///< the mapper's slice geometry in the last frame
  int InteractiveFrames = -1;   ///< drawn in the --interactive window (-1: none)
};

/// The report's text.
std::string Report(const Options& o, const RunSummary& run);

/// Fills the report's remaining fields of @p run, prints the report and writes it to
/// --out; false (with a message) when it cannot be written.
bool FinishReport(const Options& o, const std::vector<vtkImageData*>& images,
  vtkCurvilinearSliceMapper* mapper, vtkOpenGLTextureAdvection* adv, RunSummary& run);

} // namespace cfrender

#endif
