// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowRenderOptions.h
 * @brief curviflow-render's command line.
 */
#ifndef CurviFlowRenderOptions_h
#define CurviFlowRenderOptions_h

#include "CurviFlowPipelineDefaults.h" // for the defaults
#include "CurviFlowSceneContext.h"
#include "FlowScaleKernel.h" // for the run's defaults

#include <string>
#include <vector>

namespace cfrender
{
using curviflow::CameraOptions;
using curviflow::ContextOptions;
using curviflow::Palette;
using curviflow::PaletteByName;
namespace defaults = curviflow::defaults;

/// The command line (see Usage).
struct Options
{
  std::string Xyz, Q, Vts, Array, Out = "out", Mode = "percell";
  std::vector<std::string> MoreQ; ///< --q given again, or its pattern's further files
  int Cluster[3] = { 2, 2, 2 };
  int Samples = defaults::SlicesPerDiagonal, Steps = curviflow::DefaultRunSteps, Frames = 0,
      PerFrame = defaults::StepsPerFrame;
  std::vector<int> Blocks; ///< the blocks to show (empty: all)
  int Depth = 2, RakeSeeds = 7;
  double DyeRadius = defaults::DyeRadius, Spots = defaults::SpotDensity;
  std::string ColorArray;
  int Size[2] = { 600, 450 };
  std::string Scheme; ///< "" chooses by the initial texture
  int Pulse = -1;     ///< -1: defaults::AnimationPulse with --frames, else continuous
  /// The run in the flow's own terms (FlowScaleKernel.h): --dt body lengths per step at the
  /// reference speed (0: the run carries the dye DefaultRunBodies body lengths), --fade the
  /// trail's length in body lengths (0: no fading).
  double DtBodies = 0.0, TrailBodies = curviflow::DefaultTrailBodies;
  double Tau = 1.0, FrameTime = 0.0;
  /// The texture's size: --factor F (> 0) texels per cell, else from the screen within the
  /// memory budget (MiB) and the time budget (seconds of advection; 0: none).
  bool FactorGiven = false;
  double Factor = 0.0, MemoryBudget = defaults::MemoryBudget, TimeBudget = defaults::TimeBudget,
         PixelsPerTexel = defaults::PixelsPerTexel;
  bool Rake = false, DyeBox = false; ///< the last of --dye-box and --rake counts
  double Box[6] = { 0, 0, 0, 0, 0, 0 };
  double RakePoints[6] = { 0, 0, 0, 0, 0, 0 };
  std::string Movie;            ///< --movie FILE (.ogv): the frames as a movie too
  std::string Backend = "auto"; ///< --backend: auto, gpu or cpu
  std::string SaveTextures;     ///< --save-textures DIR: the advected textures for ParaView
  bool Interactive = false;     ///< a window to orbit in after the outputs are written
  double ExitAfter = 0.0;       ///< --exit-after S: close that window after S seconds
  bool Shade = true;            ///< gradient shading of the texture
  bool PreIntegration = true;   ///< pre-integrated classification (no slice banding)
  bool Jitter = false;          ///< jittered per-slice samples instead
  bool SeedEverywhere = false;  ///< noise spots in the whole grid, not along walls and cores
  std::string Focus;            ///< --focus q|vorticity: opacity modulated by a feature measure
  /// --time T0 T1: the interval of a time series advected (default: the whole series).
  bool TimeGiven = false;
  double Time[2] = { 0.0, 0.0 };
  ContextOptions Context;
  CameraOptions Camera;
};

void Usage();

/// Fills @p o from the command line; false when the program ends here, with @p exitCode.
bool ParseOptions(int argc, char* argv[], Options& o, int& exitCode);

} // namespace cfrender

#endif
