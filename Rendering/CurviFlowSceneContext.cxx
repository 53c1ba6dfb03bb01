// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowSceneContext.h"

#include "BodyViewKernel.h"
#include "CurviFlowFieldContract.h"
#include "CurviFlowFlowScales.h"

#include "vtkCurvilinearWallFilter.h"

#include "vtkActor.h"
#include "vtkAxesActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCaptionActor2D.h"
#include "vtkCell.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkMath.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkScalarsToColors.h"
#include "vtkStructuredGrid.h"
#include "vtkTextProperty.h"

#include <cmath>
#include <sstream>

namespace curviflow
{
namespace
{
/// Corner viewport of the orientation axes (fractions of the window).
constexpr double AxesViewport[4] = { 0.0, 0.0, 0.16, 0.2 };
/// Feature angle (degrees) above which the wall normals split: the fin/plate junction stays
/// a crease.
constexpr double WallFeatureAngle = 50.0;

/// The structured blocks of @p data (none when a leaf is not one: the resample said so).
std::vector<vtkStructuredGrid*> Blocks(vtkDataObject* data)
{
  std::vector<vtkStructuredGrid*> blocks;
  std::string error;
  return curviflow::StructuredLeaves(data, blocks, error) ? blocks
                                                          : std::vector<vtkStructuredGrid*>();
}

/**
 * The 12 index edges of @p g as polylines through its nodes, in double precision (VTK 9.1's
 * vtkStructuredGridOutlineFilter writes single-precision points: a grid translated by 1e8
 * got an outline 8 units off).
 */
void AddOutline(vtkStructuredGrid* g, vtkPoints* points, vtkCellArray* lines)
{
  int d[3];
  g->GetDimensions(d);
  for (int a = 0; a < 3; ++a)
  {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    for (int e = 0; e < 4; ++e)
    {
      int ijk[3];
      ijk[b] = (e & 1) ? d[b] - 1 : 0;
      ijk[c] = (e & 2) ? d[c] - 1 : 0;
      lines->InsertNextCell(d[a]);
      for (ijk[a] = 0; ijk[a] < d[a]; ++ijk[a])
      {
        lines->InsertCellPoint(points->InsertNextPoint(
          g->GetPoint(ijk[0] + vtkIdType(d[0]) * (ijk[1] + vtkIdType(d[1]) * ijk[2]))));
      }
    }
  }
}

/// Keeps the axes renderer's camera looking from the main camera's direction.
void SyncAxesCamera(vtkObject* caller, unsigned long, void* clientData, void*)
{
  auto main = static_cast<vtkRenderer*>(caller);
  auto axes = static_cast<vtkRenderer*>(clientData);
  vtkCamera* from = main->GetActiveCamera();
  vtkCamera* to = axes->GetActiveCamera();
  double dir[3];
  from->GetDirectionOfProjection(dir);
  to->SetFocalPoint(0.0, 0.0, 0.0);
  to->SetPosition(-3.0 * dir[0], -3.0 * dir[1], -3.0 * dir[2]);
  to->SetViewUp(from->GetViewUp());
  axes->ResetCameraClippingRange();
}

/// The framed view of ContextReport (Up, Side, wall areas) from the wall surface: the body
/// seen from where it is largest on the screen with the flow across it (BodyViewKernel).
void FrameOnWalls(vtkPolyData* walls, const std::vector<vtkStructuredGrid*>& blocks,
  const std::string& velocity, const double gridBounds[6], ContextReport& r)
{
  r.WallAreas.clear();
  std::vector<std::vector<glm::dvec3>> faces(6);
  vtkDataArray* faceOf = walls->GetCellData()->GetArray("WallFace");
  glm::dvec3 centroid(0.0);
  double total = 0.0;
  for (vtkIdType c = 0; c < walls->GetNumberOfCells(); ++c)
  {
    vtkCell* quad = walls->GetCell(c);
    if (quad->GetNumberOfPoints() != 4)
      continue;
    glm::dvec3 p[4];
    for (int k = 0; k < 4; ++k)
      walls->GetPoint(quad->GetPointId(k), &p[k][0]);
    const glm::dvec3 area = 0.5 * glm::cross(p[2] - p[0], p[3] - p[1]);
    r.WallAreas.push_back(area);
    faces[faceOf ? std::min(std::max(int(faceOf->GetTuple1(c)), 0), 5) : 0].push_back(area);
    centroid += glm::length(area) * 0.25 * (p[0] + p[1] + p[2] + p[3]);
    total += glm::length(area);
  }
  if (total > 0.0)
    centroid /= total;
  double flow[3];
  curviflow::MeanFlowDirection(blocks, velocity, flow);
  const glm::dvec3 centre(0.5 * (gridBounds[0] + gridBounds[1]),
    0.5 * (gridBounds[2] + gridBounds[3]), 0.5 * (gridBounds[4] + gridBounds[5]));
  const curviflow::BodyView view =
    curviflow::ChooseBodyView(faces, glm::dvec3(flow[0], flow[1], flow[2]), centre - centroid);
  for (int a = 0; a < 3; ++a)
  {
    r.Side[a] = view.Direction[a];
    r.Up[a] = view.Up[a];
  }
  r.LargestWallArea = view.Largest;
  r.BalancedFaces = view.Faces;
}

void AddAxes(vtkRenderer* ren, const Palette& p)
{
  vtkRenderWindow* win = ren->GetRenderWindow();
  vtkNew<vtkRenderer> corner;
  corner->SetViewport(AxesViewport[0], AxesViewport[1], AxesViewport[2], AxesViewport[3]);
  corner->SetLayer(1);
  corner->InteractiveOff();
  vtkNew<vtkAxesActor> axes;
  axes->SetShaftTypeToCylinder();
  axes->SetTotalLength(1.0, 1.0, 1.0);
  for (vtkCaptionActor2D* c : { axes->GetXAxisCaptionActor2D(), axes->GetYAxisCaptionActor2D(),
         axes->GetZAxisCaptionActor2D() })
  {
    c->GetCaptionTextProperty()->SetColor(p.Text[0], p.Text[1], p.Text[2]);
    c->GetCaptionTextProperty()->ShadowOff();
  }
  corner->AddActor(axes);
  if (win)
  {
    win->SetNumberOfLayers(2);
    win->AddRenderer(corner);
  }
  vtkNew<vtkCallbackCommand> sync;
  sync->SetCallback(SyncAxesCamera);
  sync->SetClientData(corner.GetPointer());
  ren->AddObserver(vtkCommand::StartEvent, sync);
}
} // namespace

std::string ContextReport::Summary() const
{
  static const char* faceNames[6] = { "i-min", "i-max", "j-min", "j-max", "k-min", "k-max" };
  std::ostringstream s;
  if (this->WallQuads == 0)
  {
    s << "no walls at rest found (showing the grid's outline; name the wall faces to draw them)";
    return s.str();
  }
  s << this->WallQuads << " wall quads (";
  bool first = true;
  for (int f = 0; f < 6; ++f)
  {
    if (this->QuadsPerFace[f] > 0)
    {
      s << (first ? "" : ", ") << faceNames[f] << " " << this->QuadsPerFace[f];
      first = false;
    }
  }
  s << "), camera framed on them";
  return s.str();
}

bool PaletteByName(const std::string& name, Palette& p)
{
  // ParaView's default: blue-grey background, light walls; white for print; dark for slides.
  if (name == "paraview")
  {
    p = { { 0.32, 0.34, 0.43 }, { 0.85, 0.85, 0.85 }, { 0.9, 0.9, 0.9 }, { 1.0, 1.0, 1.0 } };
  }
  else if (name == "white")
  {
    p = { { 1.0, 1.0, 1.0 }, { 0.72, 0.72, 0.74 }, { 0.2, 0.2, 0.2 }, { 0.0, 0.0, 0.0 } };
  }
  else if (name == "dark")
  {
    p = { { 0.02, 0.02, 0.05 }, { 0.6, 0.6, 0.62 }, { 0.55, 0.55, 0.6 }, { 0.9, 0.9, 0.9 } };
  }
  else
  {
    return false;
  }
  return true;
}

void ShowWalls(vtkActor* actor, vtkAlgorithmOutput* walls, const double color[3])
{
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(walls);
  normals->SetFeatureAngle(WallFeatureAngle);
  normals->ConsistencyOn();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  mapper->ScalarVisibilityOff();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(color[0], color[1], color[2]);
  actor->GetProperty()->SetSpecular(0.25);
  actor->GetProperty()->SetSpecularPower(30.0);
}

bool FindBody(vtkDataObject* data, const ContextOptions& o, ContextReport& r,
  vtkSmartPointer<vtkAlgorithm>& wallSearch, std::string& error)
{
  const std::vector<vtkStructuredGrid*> blocks = Blocks(data);
  // (Merged from empty: a start of { 1, -1, ... } pulled every grid's box towards the origin,
  // and a grid far from it was framed from afar.)
  double bounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (vtkStructuredGrid* g : blocks)
  {
    double b[6];
    g->GetBounds(b);
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = std::min(bounds[2 * a], b[2 * a]);
      bounds[2 * a + 1] = std::max(bounds[2 * a + 1], b[2 * a + 1]);
    }
  }
  std::copy(bounds, bounds + 6, r.FrameBounds);
  wallSearch = nullptr;
  if (!o.Walls)
    return true;
  vtkNew<vtkCurvilinearWallFilter> walls;
  walls->SetInputDataObject(data);
  walls->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, o.VelocityArray.c_str());
  walls->SetForcedFaces(o.ForcedFaces);
  if (!walls->GetExecutive()->Update())
  {
    error = "the wall search failed";
    return false;
  }
  vtkPolyData* surface = walls->GetOutput();
  r.WallQuads = surface->GetNumberOfCells();
  if (auto perFace =
        vtkIdTypeArray::SafeDownCast(surface->GetFieldData()->GetArray("WallQuadsPerFace")))
  {
    for (vtkIdType b = 0; b < perFace->GetNumberOfTuples(); ++b)
      for (int f = 0; f < 6; ++f)
        r.QuadsPerFace[f] += perFace->GetTypedComponent(b, f);
  }
  if (r.WallQuads > 0)
  {
    surface->GetBounds(r.FrameBounds);
    r.FramedOnWalls = true;
    FrameOnWalls(surface, blocks, o.VelocityArray, bounds, r);
  }
  wallSearch = walls;
  return true;
}

bool AddContext(vtkRenderer* ren, vtkDataObject* data, const ContextOptions& o, ContextReport& r,
  std::string& error)
{
  Palette p;
  PaletteByName(o.Palette, p);
  ren->SetBackground(p.Background);
  vtkSmartPointer<vtkAlgorithm> walls;
  if (!FindBody(data, o, r, walls, error))
    return false;
  if (walls && r.WallQuads > 0)
  {
    vtkNew<vtkActor> actor;
    ShowWalls(actor, walls->GetOutputPort(), p.Wall);
    ren->AddActor(actor);
  }
  const std::vector<vtkStructuredGrid*> blocks = Blocks(data);
  if (o.Outline || r.WallQuads == 0)
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> lines;
    for (vtkStructuredGrid* g : blocks)
    {
      AddOutline(g, points, lines);
    }
    vtkNew<vtkPolyData> outlines;
    outlines->SetPoints(points);
    outlines->SetLines(lines);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(outlines);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(p.Outline);
    actor->GetProperty()->SetOpacity(0.6);
    actor->GetProperty()->LightingOff();
    ren->AddActor(actor);
  }
  if (o.Axes)
  {
    AddAxes(ren, p);
  }
  return true;
}

void AddLegend(
  vtkRenderer* ren, vtkScalarsToColors* colors, const std::string& title, const ContextOptions& o)
{
  Palette p;
  PaletteByName(o.Palette, p);
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(colors);
  bar->SetTitle(title.c_str());
  bar->SetNumberOfLabels(5);
  bar->SetOrientationToVertical();
  // At the right edge with the labels on its left, so that none is cut off.
  bar->SetPosition(0.84, 0.1);
  bar->SetWidth(0.14);
  bar->SetHeight(0.8);
  bar->SetTextPositionToPrecedeScalarBar();
  bar->SetLabelFormat("%.3g");
  bar->UnconstrainedFontSizeOn();
  for (vtkTextProperty* t : { bar->GetTitleTextProperty(), bar->GetLabelTextProperty() })
  {
    t->SetColor(p.Text[0], p.Text[1], p.Text[2]);
    t->ShadowOff();
    t->ItalicOff();
    t->BoldOff();
    t->SetFontSize(14);
  }
  ren->AddActor2D(bar);
}

double ConfigureCamera(vtkRenderer* ren, const ContextReport& r, const CameraOptions& c)
{
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetParallelProjection(c.Parallel);
  if (r.FramedOnWalls)
  {
    // The body where it is largest on the screen, the flow across it; then the options' angles
    // (the elevation turns the view about the flow, the azimuth towards it).
    cam->SetFocalPoint(0.0, 0.0, 0.0);
    cam->SetPosition(r.Side);
    cam->SetViewUp(r.Up);
  }
  ren->ResetCamera(const_cast<double*>(r.FrameBounds));
  cam->Azimuth(c.Azimuth);
  // (A view that balances several faces is oblique already: no default elevation on top.)
  cam->Elevation(r.FramedOnWalls && r.BalancedFaces >= 2 && !c.HasElevation ? 0.0 : c.Elevation);
  cam->OrthogonalizeViewUp();
  if (c.HasFocalPoint)
    cam->SetFocalPoint(c.FocalPoint);
  if (c.HasPosition)
    cam->SetPosition(c.Position);
  if (c.HasViewUp)
    cam->SetViewUp(c.ViewUp);
  if (c.HasFocalPoint || c.HasPosition || c.HasViewUp)
    cam->OrthogonalizeViewUp();
  cam->Zoom(c.Zoom);
  ren->ResetCameraClippingRange();
  if (r.FramedOnWalls && r.LargestWallArea > 0.0)
  {
    double d[3];
    cam->GetDirectionOfProjection(d);
    return curviflow::ProjectedArea(r.WallAreas, glm::dvec3(d[0], d[1], d[2])) / r.LargestWallArea;
  }
  return 0.0;
}

std::string ResolveVectors(vtkDataSet* grid, const std::string& name)
{
  if (!name.empty())
    return name;
  vtkPointData* pd = grid ? grid->GetPointData() : nullptr;
  if (!pd || pd->GetArray("Velocity"))
    return "Velocity";
  vtkDataArray* v = pd->GetVectors();
  return v && v->GetName() ? v->GetName() : std::string();
}

bool BodyCamera(vtkRenderer* ren, vtkDataObject* data, const ContextOptions& o, double view[10],
  std::string& error)
{
  ContextReport r;
  vtkSmartPointer<vtkAlgorithm> walls;
  if (!ren || !data || !FindBody(data, o, r, walls, error) || !r.FramedOnWalls)
    return false;
  vtkCamera* cam = ren->GetActiveCamera();
  vtkNew<vtkCamera> kept;
  kept->DeepCopy(cam);
  ConfigureCamera(ren, r, CameraOptions());
  cam->GetPosition(view);
  cam->GetFocalPoint(view + 3);
  cam->GetViewUp(view + 6);
  view[9] = cam->GetViewAngle();
  cam->DeepCopy(kept);
  ren->ResetCameraClippingRange();
  return true;
}

} // namespace curviflow
