// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowSceneContext.h
 * @brief The context around the dense texture (vtkCurviFlowPipeline's AddContext, AddLegend
 * and FrameCamera): the body's walls (opaque, lit), the grid's outline, a colour legend,
 * orientation axes, the palette and the camera framed on the body.
 */
#ifndef CurviFlowSceneContext_h
#define CurviFlowSceneContext_h

#include "CurviFlowRenderingModule.h" // for export macro
#include "vtkSmartPointer.h"

#include <glm/glm.hpp>

#include <array>
#include <string>
#include <vector>

class vtkActor;
class vtkAlgorithm;
class vtkAlgorithmOutput;
class vtkDataObject;
class vtkDataSet;
class vtkRenderer;
class vtkRenderWindow;
class vtkScalarsToColors;

namespace curviflow
{

/// What the context shows and how.
struct ContextOptions
{
  std::string Palette = "paraview"; ///< paraview | white | dark
  bool Walls = true;                ///< detect no-slip walls and draw them
  int ForcedFaces = 0;              ///< vtkCurvilinearWallFilter face bits taken whole
  bool Outline = true;
  bool Axes = true;
  std::string VelocityArray = "Velocity";
};

/// The camera; unset vectors keep the framing's.
struct CameraOptions
{
  /// Elevation: DefaultElevation, or 0 where the framed view already balances several wall
  /// faces (a floor and a fin seen obliquely), unless given.
  double Azimuth = 0.0, Elevation = DefaultElevation, Zoom = 1.3;
  static constexpr double DefaultElevation = 25.0;
  bool HasElevation = false;
  bool HasFocalPoint = false, HasPosition = false, HasViewUp = false, Parallel = false;
  double FocalPoint[3] = { 0, 0, 0 }, Position[3] = { 0, 0, 1 }, ViewUp[3] = { 0, 0, 1 };
};

/// What the context found, for the report.
struct CURVIFLOWRENDERING_EXPORT ContextReport
{
  long long WallQuads = 0;
  std::array<long long, 6> QuadsPerFace{};
  double FrameBounds[6] = { 0, 0, 0, 0, 0, 0 }; ///< what the camera frames
  bool FramedOnWalls = false;
  /// The framed view (curviflow::ChooseBodyView): the camera looks along -Side, the direction
  /// perpendicular to the mean flow from which the walls are largest on the screen, from the
  /// fluid's side; Up is perpendicular to it and to the flow, so the flow runs across the
  /// screen. Valid when FramedOnWalls.
  double Up[3] = { 0, 0, 1 }, Side[3] = { 0, 1, 0 };
  std::vector<glm::dvec3> WallAreas; ///< the wall quads' area vectors
  double LargestWallArea = 0.0;      ///< their largest projected area over all directions
  int BalancedFaces = 0;             ///< the wall faces the framed view balances
  std::string Summary() const;
};

/// Palette colours: background, wall, outline, text.
struct Palette
{
  double Background[3], Wall[3], Outline[3], Text[3];
};

/// The palette named @p name; false for an unknown name.
CURVIFLOWRENDERING_EXPORT bool PaletteByName(const std::string& name, Palette& palette);

/**
 * The body of @p data (a vtkStructuredGrid or a multi-block of them): its no-slip walls (when
 * @p o asks for them; @p wallSearch is the vtkCurvilinearWallFilter that found them, nullptr
 * otherwise) and the view that frames them, into @p r. False (with @p error) when the wall
 * search fails.
 */
CURVIFLOWRENDERING_EXPORT bool FindBody(vtkDataObject* data, const ContextOptions& o,
  ContextReport& r, vtkSmartPointer<vtkAlgorithm>& wallSearch, std::string& error);

/**
 * Adds walls, outline and orientation axes for @p data (a vtkStructuredGrid or a multi-block
 * of them) to @p ren and sets its background; the report says what was found. False (with
 * @p error) when the wall search fails.
 */
CURVIFLOWRENDERING_EXPORT bool AddContext(vtkRenderer* ren, vtkDataObject* data,
  const ContextOptions& o, ContextReport& r, std::string& error);

/**
 * The no-slip walls of @p walls (a vtkCurvilinearWallFilter's output) drawn by @p actor:
 * opaque and lit, normals split at creases (the fin's junction with the plate), coloured
 * @p color. AddContext draws its walls so; vtkCurviFlowPipeline's GetWalls() is such an actor.
 */
CURVIFLOWRENDERING_EXPORT void ShowWalls(
  vtkActor* actor, vtkAlgorithmOutput* walls, const double color[3]);

/// A colour legend of @p colors titled @p title, in the palette's text colour.
CURVIFLOWRENDERING_EXPORT void AddLegend(
  vtkRenderer* ren, vtkScalarsToColors* colors, const std::string& title, const ContextOptions& o);

/// The vectors to advect: @p name when given, else "Velocity" where @p grid has it (or there is
/// no grid), else @p grid's active vectors ("" without them).
CURVIFLOWRENDERING_EXPORT std::string ResolveVectors(vtkDataSet* grid, const std::string& name);

/**
 * The camera that ConfigureCamera(ren, FindBody's report, CameraOptions()) gives for @p data
 * (the view that sees the body, curviflow-render's default) in @p view: position, focal point,
 * view up and view angle. @p ren's camera is left as it was. False without walls to frame, or when
 * the wall search fails (@p error).
 */
CURVIFLOWRENDERING_EXPORT bool BodyCamera(vtkRenderer* ren, vtkDataObject* data,
  const ContextOptions& o, double view[10], std::string& error);

/// The camera: framed on @p r's bounds, then the options' angles, zoom and vectors. Returns the
/// walls' projected area in the final view as a share of their largest (0 without walls).
CURVIFLOWRENDERING_EXPORT double ConfigureCamera(
  vtkRenderer* ren, const ContextReport& r, const CameraOptions& c);

} // namespace curviflow

#endif
