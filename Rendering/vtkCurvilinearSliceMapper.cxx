// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearSliceMapper.h"

#include "SliceGeometryKernel.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCurvilinearSliceFS.h"
#include "vtkCurvilinearSliceVS.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkStructuredGrid.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkCurvilinearSliceMapper);

vtkCurvilinearSliceMapper::vtkCurvilinearSliceMapper()
  : VBO(vtkSmartPointer<vtkOpenGLBufferObject>::New())
  , VAO(vtkSmartPointer<vtkOpenGLVertexArrayObject>::New())
{
  this->SetNumberOfInputPorts(2);
}

vtkCurvilinearSliceMapper::~vtkCurvilinearSliceMapper()
{
  this->ReleaseGraphicsResources(nullptr);
}

int vtkCurvilinearSliceMapper::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkStructuredGrid");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

void vtkCurvilinearSliceMapper::SetInputData(vtkDataSet* input)
{
  this->SetInputDataInternal(0, input);
}

void vtkCurvilinearSliceMapper::SetInputData(vtkImageData* input)
{
  this->SetInputDataInternal(0, input);
}

void vtkCurvilinearSliceMapper::SetInputData(vtkRectilinearGrid* input)
{
  this->SetInputDataInternal(0, reinterpret_cast<vtkDataObject*>(input));
}

void vtkCurvilinearSliceMapper::SetTextureData(vtkImageData* image)
{
  this->SetInputDataInternal(1, image);
}

namespace
{
vtkDataArray* Scalars(vtkDataSet* ds)
{
  vtkDataArray* s = ds->GetPointData()->GetScalars();
  if (!s && ds->GetPointData()->GetNumberOfArrays() > 0)
  {
    s = ds->GetPointData()->GetArray(0);
  }
  return s;
}
}

bool vtkCurvilinearSliceMapper::UpdateTextures(vtkRenderer* ren, vtkVolume* vol)
{
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  vtkStructuredGrid* grid = vtkStructuredGrid::SafeDownCast(this->GetInputDataObject(0, 0));
  vtkImageData* tex = this->GetNumberOfInputConnections(1)
    ? vtkImageData::SafeDownCast(this->GetInputDataObject(1, 0))
    : nullptr;
  int nd[3];
  grid->GetDimensions(nd);
  vtkDataSet* source = tex ? static_cast<vtkDataSet*>(tex) : static_cast<vtkDataSet*>(grid);
  vtkDataArray* s = Scalars(source);
  if (!s)
  {
    vtkErrorMacro(
      "Nothing to render: no C-Space texture on port 1 and no point scalars on the grid.");
    return false;
  }
  int td[3] = { nd[0], nd[1], nd[2] };
  if (tex)
  {
    tex->GetDimensions(td);
    for (int a = 0; a < 3; ++a)
    {
      if ((nd[a] == 1) != (td[a] == 1))
      {
        vtkErrorMacro("The texture's " << td[0] << "x" << td[1] << "x" << td[2]
                                       << " texels do not cover the grid's index space (" << nd[0]
                                       << "x" << nd[1] << "x" << nd[2] << " nodes).");
        return false;
      }
    }
  }
  const vtkMTimeType dataTime = std::max(source->GetMTime(), s->GetMTime());
  if (!this->VolumeTexture || dataTime > this->TextureTime)
  {
    const vtkIdType n = s->GetNumberOfTuples();
    std::vector<float> values(n);
    for (vtkIdType t = 0; t < n; ++t)
    {
      const double v = s->GetComponent(t, 0);
      values[t] = std::isfinite(v) ? static_cast<float>(v) : 0.0f;
    }
    if (!this->VolumeTexture)
    {
      this->VolumeTexture = vtkSmartPointer<vtkTextureObject>::New();
    }
    this->VolumeTexture->SetContext(renWin);
    this->VolumeTexture->SetWrapS(vtkTextureObject::ClampToEdge);
    this->VolumeTexture->SetWrapT(vtkTextureObject::ClampToEdge);
    this->VolumeTexture->SetWrapR(vtkTextureObject::ClampToEdge);
    this->VolumeTexture->SetMinificationFilter(vtkTextureObject::Linear);
    this->VolumeTexture->SetMagnificationFilter(vtkTextureObject::Linear);
    if (!this->VolumeTexture->Create3DFromRaw(td[0], td[1], td[2], 1, VTK_FLOAT, values.data()))
    {
      vtkErrorMacro("Cannot create the 3D texture of " << td[0] << "x" << td[1] << "x" << td[2]);
      return false;
    }
    this->TextureTime = dataTime;
  }
  vtkVolumeProperty* prop = vol->GetProperty();
  vtkColorTransferFunction* color = prop->GetRGBTransferFunction(0);
  vtkPiecewiseFunction* opacity = prop->GetScalarOpacity(0);
  const vtkMTimeType tfTime =
    std::max(prop->GetMTime(), std::max(color->GetMTime(), opacity->GetMTime()));
  if (!this->TransferTexture || tfTime > this->TransferTime)
  {
    double range[2];
    opacity->GetRange(range);
    if (!(range[1] > range[0]))
    {
      s->GetRange(range);
    }
    this->ScalarRange[0] = range[0];
    this->ScalarRange[1] = range[1] > range[0] ? range[1] : range[0] + 1.0;
    float rgb[3 * 256], a[256], rgba[4 * 256];
    color->GetTable(this->ScalarRange[0], this->ScalarRange[1], 256, rgb);
    opacity->GetTable(this->ScalarRange[0], this->ScalarRange[1], 256, a);
    for (int i = 0; i < 256; ++i)
    {
      rgba[4 * i] = rgb[3 * i];
      rgba[4 * i + 1] = rgb[3 * i + 1];
      rgba[4 * i + 2] = rgb[3 * i + 2];
      rgba[4 * i + 3] = a[i];
    }
    if (!this->TransferTexture)
    {
      this->TransferTexture = vtkSmartPointer<vtkTextureObject>::New();
    }
    this->TransferTexture->SetContext(renWin);
    this->TransferTexture->SetWrapS(vtkTextureObject::ClampToEdge);
    this->TransferTexture->SetWrapT(vtkTextureObject::ClampToEdge);
    this->TransferTexture->SetMinificationFilter(vtkTextureObject::Linear);
    this->TransferTexture->SetMagnificationFilter(vtkTextureObject::Linear);
    this->TransferTexture->Create2DFromRaw(256, 1, 4, VTK_FLOAT, rgba);
    this->TransferTime = tfTime;
  }
  return true;
}

void vtkCurvilinearSliceMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  using namespace curviflow;
  this->LastTriangleCount = 0;
  vtkStructuredGrid* grid = vtkStructuredGrid::SafeDownCast(this->GetInputDataObject(0, 0));
  if (!grid)
  {
    vtkErrorMacro("The input must be a vtkStructuredGrid.");
    return;
  }
  this->GetInputAlgorithm(0, 0)->Update();
  if (this->GetNumberOfInputConnections(1))
  {
    this->GetInputAlgorithm(1, 0)->Update();
  }
  grid = vtkStructuredGrid::SafeDownCast(this->GetInputDataObject(0, 0));
  if (!grid || grid->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("The structured grid is empty.");
    return;
  }
  if (!this->UpdateTextures(ren, vol))
  {
    return;
  }
  int nd[3];
  grid->GetDimensions(nd);
  int td[3];
  td[0] = this->VolumeTexture->GetWidth();
  td[1] = this->VolumeTexture->GetHeight();
  td[2] = this->VolumeTexture->GetDepth();

  // The grid's hexahedra depend only on the grid, the mode and the cluster size: build them
  // once, not every frame (only the slicing planes follow the camera).
  const int one[3] = { 1, 1, 1 };
  const int* cluster = this->Mode == CLUSTERED ? this->ClusterSize : one;
  const vtkMTimeType gridTime = grid->GetMTime();
  if (gridTime != this->HexahedraGridTime || this->Mode != this->HexahedraMode ||
    !std::equal(cluster, cluster + 3, this->HexahedraCluster))
  {
    this->GridPoints.resize(3 * grid->GetNumberOfPoints());
    for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
    {
      grid->GetPoint(p, &this->GridPoints[3 * p]);
    }
    StructuredGrid cells;
    std::copy(nd, nd + 3, cells.Dims);
    cells.Points = this->GridPoints.data();
    this->Hexahedra = GridHexahedra(cells, cluster);
    this->HexahedraGridTime = gridTime;
    this->HexahedraMode = this->Mode;
    std::copy(cluster, cluster + 3, this->HexahedraCluster);
  }
  StructuredGrid g;
  std::copy(nd, nd + 3, g.Dims);
  g.Points = this->GridPoints.data();

  // Slice geometry, back to front along the view direction (model coordinates).
  vtkCamera* cam = ren->GetActiveCamera();
  double pos[3], focal[3];
  cam->GetPosition(pos);
  cam->GetFocalPoint(focal);
  glm::dvec4 dirW(focal[0] - pos[0], focal[1] - pos[1], focal[2] - pos[2], 0.0);
  // Into model coordinates of the volume (normals transform with the inverse transpose; a
  // direction of planes n.x = d: n_model = M^T n_world).
  vtkMatrix4x4* m = vol->GetMatrix();
  glm::dvec3 n(0.0);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      n[c] += m->GetElement(r, c) * dirW[r];
    }
  }
  if (glm::length(n) == 0.0)
  {
    return;
  }
  n = glm::normalize(n);
  double lo, hi;
  DepthRange(g, n, lo, hi);
  const double spacing = this->SampleDistance > 0.0 ? this->SampleDistance : (hi - lo) / 256.0;
  if (!(spacing > 0.0))
  {
    return;
  }
  std::vector<double> planes;
  for (double d = hi - 0.5 * spacing; d > lo && planes.size() < 100000; d -= spacing)
  {
    planes.push_back(d); // farthest first
  }
  std::vector<SliceTriangles> slices;
  SliceHexahedra(this->Hexahedra, n, planes, slices);
  this->Vertices.clear();
  double scale[3];
  for (int a = 0; a < 3; ++a)
  {
    scale[a] = nd[a] > 1 ? double(td[a] - 1) / (nd[a] - 1) : 0.0;
  }
  for (const SliceTriangles& t : slices)
  {
    for (std::size_t v = 0; v < t.X.size(); ++v)
    {
      for (int a = 0; a < 3; ++a)
      {
        this->Vertices.push_back(static_cast<float>(t.X[v][a]));
      }
      for (int a = 0; a < 3; ++a)
      {
        this->Vertices.push_back(static_cast<float>((t.Xi[v][a] * scale[a] + 0.5) / td[a]));
      }
    }
  }
  const vtkIdType count = static_cast<vtkIdType>(this->Vertices.size() / 6);
  if (count == 0)
  {
    return;
  }

  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  vtkShaderProgram* prog =
    renWin->GetShaderCache()->ReadyShaderProgram(vtkCurvilinearSliceVS, vtkCurvilinearSliceFS, "");
  if (!prog)
  {
    vtkErrorMacro("The slice shader did not compile.");
    return;
  }
  this->VBO->Upload(this->Vertices, vtkOpenGLBufferObject::ArrayBuffer);
  this->VAO->Bind();
  this->VAO->AddAttributeArray(
    prog, this->VBO, "vertexMC", 0, 6 * sizeof(float), VTK_FLOAT, 3, false);
  this->VAO->AddAttributeArray(
    prog, this->VBO, "tcoordMC", 3 * sizeof(float), 6 * sizeof(float), VTK_FLOAT, 3, false);

  vtkMatrix4x4 *wcvc, *vcdc, *wcdc;
  vtkMatrix3x3* norm;
  vtkOpenGLCamera::SafeDownCast(cam)->GetKeyMatrices(ren, wcvc, norm, vcdc, wcdc);
  vtkNew<vtkMatrix4x4> mcdc;
  if (vol->GetIsIdentity())
  {
    mcdc->DeepCopy(wcdc);
  }
  else
  {
    vtkNew<vtkMatrix4x4> mcwc;
    vtkMatrix4x4::Transpose(vol->GetMatrix(), mcwc);
    vtkMatrix4x4::Multiply4x4(mcwc, wcdc, mcdc);
  }
  prog->SetUniformMatrix("MCDCMatrix", mcdc);
  this->VolumeTexture->Activate();
  this->TransferTexture->Activate();
  prog->SetUniformi("volumeTex", this->VolumeTexture->GetTextureUnit());
  prog->SetUniformi("transferTex", this->TransferTexture->GetTextureUnit());
  const float range[2] = { float(this->ScalarRange[0]), float(this->ScalarRange[1]) };
  prog->SetUniform2f("scalarRange", range);
  const double unit = std::max(vol->GetProperty()->GetScalarOpacityUnitDistance(0), 1e-30);
  prog->SetUniformf("opacityExponent", static_cast<float>(spacing / unit));

  vtkOpenGLState* state = renWin->GetState();
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depth(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable cull(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
  state->vtkglEnable(GL_BLEND);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(count));
  this->VolumeTexture->Deactivate();
  this->TransferTexture->Deactivate();
  this->VAO->Release();
  this->LastTriangleCount = count / 3;
}

void vtkCurvilinearSliceMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->VolumeTexture)
  {
    this->VolumeTexture->ReleaseGraphicsResources(window);
    this->VolumeTexture = nullptr;
  }
  if (this->TransferTexture)
  {
    this->TransferTexture->ReleaseGraphicsResources(window);
    this->TransferTexture = nullptr;
  }
  this->VBO->ReleaseGraphicsResources();
  this->VAO->ReleaseGraphicsResources();
  this->TextureTime = this->TransferTime = 0;
  this->Hexahedra.clear();
  this->HexahedraGridTime = 0;
}

void vtkCurvilinearSliceMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << (this->Mode == PER_CELL ? "PerCell" : "Clustered") << "\n";
  os << indent << "ClusterSize: " << this->ClusterSize[0] << " " << this->ClusterSize[1] << " "
     << this->ClusterSize[2] << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
}
