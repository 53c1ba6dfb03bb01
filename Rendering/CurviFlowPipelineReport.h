// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowPipelineReport.h
 * @brief What vtkCurviFlowPipeline chose and found (texture size, backend, step, flow scales,
 * sub-steps, seeding, slicing), as values and as the report's text.
 */
#ifndef CurviFlowPipelineReport_h
#define CurviFlowPipelineReport_h

#include "CurviFlowRenderingModule.h" // for export macro
#include "CurviFlowSeedRegion.h"      // for the seeds' report
#include "CurviFlowTextureBudget.h"   // for the sizing's report

#include "vtkType.h"

#include <string>

class vtkCurvilinearSliceMapper;
class vtkDataObject;
class vtkDataSet;
class vtkTextureAdvection;

namespace curviflow
{
/// What a vtkCurviFlowPipeline update and its last frame did and found.
struct CURVIFLOWRENDERING_EXPORT PipelineReport
{
  int GridDims[3] = { 0, 0, 0 };    ///< the (first) grid's nodes
  int TextureDims[3] = { 0, 0, 0 }; ///< the (first) block's texels
  bool Periodic[3] = { false, false, false };
  std::size_t Blocks = 0;
  std::string Interfaces; ///< ", N block interfaces (M nodes; ...)" of a multi-block, or ""
  std::string Quality;    ///< the C-Space transformation's counts (CSpaceQualityOf)
  SizingReport Sizing;
  std::string Backend; ///< the backend that ran ("CPU", "GPU")
  std::string Chosen;  ///< why that backend (automatic choice)
  int Steps = 0;
  double Dt = 0.0;
  double ReferenceSpeed = 0.0, BodyLength = 0.0, Attenuation = 0.0, TrailBodies = 0.0;
  bool BodyFromWalls = false;
  double SubStepMean = 0.0, CappedFraction = 0.0;
  int SubStepMaximum = 0;
  int InitialTexture = 0; ///< vtkTextureAdvection::InitialTextureType
  int Scheme = 0;         ///< vtkTextureAdvection::SchemeType
  int Pulse = 0;          ///< injection pulse period (0: every step)
  bool SeedRegion = false;
  SeedReport Seeds;
  long long SeedsLocated = 0, SeedPoints = 0; ///< dye at P-Space seeds
  std::string Focus;                          ///< what the focus did ("" without one)
  std::string Unsteady; ///< the advection through a time series ("" without one)
  std::string Ranks;    ///< what the MPI ranks did ("" with one)
  // The slicing (the mapper's settings and its last frame).
  int Mode = 0; ///< vtkCurvilinearSliceMapper::ModeType
  int Cluster[3] = { 2, 2, 2 };
  int Depth = 2;
  int SlicesPerDiagonal = 0;
  bool PreIntegration = false, Jittering = false;
  bool FloatBlending = false; ///< the last frame accumulated its slices in 32-bit floats
  std::string ColorArray;
  double FrameTimeTarget = 0.0;
  int TrialFrames = 0; ///< SettleFrameTime's
  vtkIdType Triangles = 0, Culled = 0, Skipped = 0;
  vtkIdType ShallowSlices = 0, MaximumTriangles = 0;
  vtkIdType AdaptiveClusters = 0;
  double AdaptiveDeviation = 0.0, Tau = 0.0, FrameTime = 0.0, GeometrySeconds = 0.0;
  /// Wall-clock seconds of the last update: resample, sizing, advection.
  double ResampleSeconds = 0.0, SizingSeconds = 0.0, AdvectionSeconds = 0.0;

  /// The advection's choices and statistics of its last update (backend, step, scales, ...).
  void FromAdvection(vtkTextureAdvection* advection);
  /// The mapper's settings and its last frame's statistics.
  void FromMapper(vtkCurvilinearSliceMapper* mapper);

  /// The report's lines: grid, texture, its quality, texture size, flow scales, advection, slicing,
  /// seeds and (with a focus) focus, each ending in a newline.
  std::string Text() const;
};

/// ", N block interfaces (M nodes; ...)" from the C-Space output's field data ("" for one grid).
CURVIFLOWRENDERING_EXPORT std::string InterfacesOf(vtkDataObject* cspaceOutput);
/// "N regularised nodes (singular lines), N degenerate and N folded cells, N blanked nodes"
/// summed over the blocks of the C-Space output.
CURVIFLOWRENDERING_EXPORT std::string CSpaceQualityOf(vtkDataObject* cspaceOutput);
/// The seeds that some block of the advection's output located (one on an interface is in
/// both), of all seed points (@p points).
CURVIFLOWRENDERING_EXPORT long long LocatedSeeds(vtkDataObject* advected, long long& points);
/// Why seeds that all lie outside @p grid cannot be drawn, with the grid's extent.
CURVIFLOWRENDERING_EXPORT std::string SeedsOutside(vtkDataSet* grid);

/// The report's name of a vtkCurvilinearSliceMapper mode ("percell", "clustered", ...).
CURVIFLOWRENDERING_EXPORT const char* ModeName(int mode);
} // namespace curviflow

#endif
