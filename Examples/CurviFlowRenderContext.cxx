// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowRenderContext.h"

#include "CurviFlowFieldContract.h"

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
#include <iostream>
#include <sstream>

namespace cfrender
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

/// Area-weighted normal sum, area and area-weighted centroid of each wall face's quads.
struct FaceGeometry
{
  double Normal[3] = { 0, 0, 0 }, Centroid[3] = { 0, 0, 0 }, Area = 0.0;
};

std::array<FaceGeometry, 6> WallFaceGeometry(vtkPolyData* walls)
{
  std::array<FaceGeometry, 6> faces;
  vtkDataArray* faceOf = walls->GetCellData()->GetArray("WallFace");
  for (vtkIdType c = 0; faceOf && c < walls->GetNumberOfCells(); ++c)
  {
    vtkCell* quad = walls->GetCell(c);
    double p[4][3];
    for (int k = 0; k < 4; ++k)
      walls->GetPoint(quad->GetPointId(k), p[k]);
    double d1[3], d2[3], n[3];
    vtkMath::Subtract(p[2], p[0], d1);
    vtkMath::Subtract(p[3], p[1], d2);
    vtkMath::Cross(d1, d2, n); // twice the quad's area vector
    const double area = 0.5 * vtkMath::Norm(n);
    FaceGeometry& f = faces[int(faceOf->GetTuple1(c))];
    for (int a = 0; a < 3; ++a)
    {
      f.Normal[a] += 0.5 * n[a];
      f.Centroid[a] += area * 0.25 * (p[0][a] + p[1][a] + p[2][a] + p[3][a]);
    }
    f.Area += area;
  }
  for (FaceGeometry& f : faces)
    for (int a = 0; f.Area > 0.0 && a < 3; ++a)
      f.Centroid[a] /= f.Area;
  return faces;
}

/// The mean direction of @p name over the blocks' nodes (zero when absent).
void MeanFlow(const std::vector<vtkStructuredGrid*>& blocks, const std::string& name, double m[3])
{
  m[0] = m[1] = m[2] = 0.0;
  for (vtkStructuredGrid* g : blocks)
  {
    vtkDataArray* v = g->GetPointData()->GetArray(name.c_str());
    for (vtkIdType n = 0; v && v->GetNumberOfComponents() == 3 && n < v->GetNumberOfTuples(); ++n)
    {
      double t[3];
      v->GetTuple(n, t);
      vtkMath::Add(m, t, m);
    }
  }
}

/// The framed view of ContextReport (Up, Side) from the wall surface.
void FrameOnWalls(vtkPolyData* walls, const std::vector<vtkStructuredGrid*>& blocks,
  const std::string& velocity, const double gridBounds[6], ContextReport& r)
{
  const std::array<FaceGeometry, 6> faces = WallFaceGeometry(walls);
  int floor = -1, body = -1;
  for (int f = 0; f < 6; ++f)
  {
    if (faces[f].Area <= 0.0)
      continue;
    floor = (floor < 0 || faces[f].Area > faces[floor].Area) ? f : floor;
    body = (body < 0 || faces[f].Area < faces[body].Area) ? f : body;
  }
  // Quads point into the body: up is the floor's normal reversed.
  for (int a = 0; a < 3; ++a)
    r.Up[a] = -faces[floor].Normal[a];
  if (vtkMath::Normalize(r.Up) == 0.0)
    r.Up[0] = 0.0, r.Up[1] = 0.0, r.Up[2] = 1.0;
  double flow[3];
  MeanFlow(blocks, velocity, flow);
  vtkMath::Cross(r.Up, flow, r.Side);
  if (vtkMath::Normalize(r.Side) == 0.0)
    vtkMath::Perpendiculars(r.Up, r.Side, flow, 0.0);
  // Look from the side of the body where the flow is (the grid's centre).
  double toFluid[3];
  for (int a = 0; a < 3; ++a)
    toFluid[a] = 0.5 * (gridBounds[2 * a] + gridBounds[2 * a + 1]) - faces[body].Centroid[a];
  if (vtkMath::Dot(toFluid, r.Side) < 0.0)
    vtkMath::MultiplyScalar(r.Side, -1.0);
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
    s << "no walls at rest found (showing the grid's outline; name faces with --walls)";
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

bool AddContext(vtkRenderer* ren, vtkDataObject* data, const ContextOptions& o, ContextReport& r)
{
  Palette p;
  PaletteByName(o.Palette, p);
  ren->SetBackground(p.Background);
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
  if (o.Walls)
  {
    vtkNew<vtkCurvilinearWallFilter> walls;
    walls->SetInputDataObject(data);
    walls->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, o.VelocityArray.c_str());
    walls->SetForcedFaces(o.ForcedFaces);
    if (!walls->GetExecutive()->Update())
    {
      std::cerr << "the wall search failed\n";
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
      vtkNew<vtkPolyDataNormals> normals;
      normals->SetInputData(surface);
      normals->SetFeatureAngle(WallFeatureAngle);
      normals->ConsistencyOn();
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(normals->GetOutputPort());
      mapper->ScalarVisibilityOff();
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(p.Wall);
      actor->GetProperty()->SetSpecular(0.25);
      actor->GetProperty()->SetSpecularPower(30.0);
      ren->AddActor(actor);
      surface->GetBounds(r.FrameBounds);
      r.FramedOnWalls = true;
      FrameOnWalls(surface, blocks, o.VelocityArray, bounds, r);
    }
  }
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

void ConfigureCamera(vtkRenderer* ren, const ContextReport& r, const CameraOptions& c)
{
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetParallelProjection(c.Parallel);
  if (r.FramedOnWalls)
  {
    // Across the flow, level with the floor, then the options' angles about the floor's normal
    // and up from it.
    cam->SetFocalPoint(0.0, 0.0, 0.0);
    cam->SetPosition(r.Side);
    cam->SetViewUp(r.Up);
  }
  ren->ResetCamera(const_cast<double*>(r.FrameBounds));
  cam->Azimuth(c.Azimuth);
  cam->Elevation(c.Elevation);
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
}

} // namespace cfrender
