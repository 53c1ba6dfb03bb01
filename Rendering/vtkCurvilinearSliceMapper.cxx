// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearSliceMapper.h"

#include "BoundarySliceKernel.h"
#include "SliceGeometryKernel.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkCurvilinearSliceCompositeFS.h"
#include "vtkCurvilinearSliceFS.h"
#include "vtkCurvilinearSliceVS.h"
#include "vtkDataArray.h"
#include "vtkGPUTextureAdvector.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLTextureAdvection.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkStructuredGrid.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWeakPointer.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace
{
/// One grid block with its cached slicing geometry and its place in the texture atlases.
struct Block
{
  vtkStructuredGrid* Grid = nullptr;
  vtkImageData* Texture = nullptr;
  int Dims[3] = { 0, 0, 0 };
  std::vector<double> Points;
  double Period[3] = { 0, 0, 0 };
  vtkMTimeType GeometryTime = 0;
  int GeometryMode = -1;
  int GeometryCluster[3] = { 0, 0, 0 };
  std::vector<curviflow::Hexahedron> Hexahedra;
  std::unique_ptr<curviflow::BoundarySlicer> Boundary;
  int TexDims[3] = { 1, 1, 1 };
  int TexZ0 = 0;   ///< first k-layer of this block in the volume atlas
  int ColorZ0 = 0; ///< first k-layer in the colour atlas
  std::vector<curviflow::SliceTriangles> Slices;

  curviflow::StructuredGrid Kernel() const
  {
    curviflow::StructuredGrid g;
    std::copy(this->Dims, this->Dims + 3, g.Dims);
    g.Points = this->Points.data();
    for (int a = 0; a < 3; ++a)
    {
      g.Periodic[a] = this->Period[a] > 0.0;
    }
    return g;
  }
};

/// Values of component 0, or the magnitude of a vector array; non-finite values become 0.
void ArrayValues(vtkDataArray* s, bool magnitude, float* out)
{
  const int nc = s->GetNumberOfComponents();
  for (vtkIdType t = 0; t < s->GetNumberOfTuples(); ++t)
  {
    double v = 0.0;
    if (magnitude && nc > 1)
    {
      for (int c = 0; c < nc; ++c)
      {
        v += s->GetComponent(t, c) * s->GetComponent(t, c);
      }
      v = std::sqrt(v);
    }
    else
    {
      v = s->GetComponent(t, 0);
    }
    out[t] = std::isfinite(v) ? static_cast<float>(v) : 0.0f;
  }
}

/// Several blocks' 3D arrays stacked along k in one 3D texture: its size and each block's first
/// k-layer. Texture coordinates stay within a block's texel centres, so linear filtering never
/// mixes blocks.
struct Atlas
{
  int Dims[3] = { 1, 1, 0 };
  std::vector<int> Z0;
};

Atlas StackAlongK(const std::vector<const int*>& dims)
{
  Atlas a;
  for (const int* d : dims)
  {
    a.Z0.push_back(a.Dims[2]);
    a.Dims[0] = std::max(a.Dims[0], d[0]);
    a.Dims[1] = std::max(a.Dims[1], d[1]);
    a.Dims[2] += d[2];
  }
  return a;
}

/// The atlas values (component 0, or the magnitude) of each block's array, and the range of
/// those values (as uploaded: non-finite values are 0).
std::vector<float> AtlasValues(const Atlas& atlas, const std::vector<const int*>& dims,
  const std::vector<vtkDataArray*>& arrays, bool magnitude, double range[2])
{
  const int* ad = atlas.Dims;
  std::vector<float> values(std::size_t(ad[0]) * ad[1] * ad[2], 0.0f), block;
  range[0] = VTK_DOUBLE_MAX;
  range[1] = -VTK_DOUBLE_MAX;
  for (std::size_t b = 0; b < arrays.size(); ++b)
  {
    const int* d = dims[b];
    block.resize(arrays[b]->GetNumberOfTuples());
    ArrayValues(arrays[b], magnitude, block.data());
    for (int k = 0; k < d[2]; ++k)
      for (int j = 0; j < d[1]; ++j)
      {
        std::copy_n(&block[(std::size_t(k) * d[1] + j) * d[0]], d[0],
          &values[(std::size_t(atlas.Z0[b] + k) * ad[1] + j) * ad[0]]);
      }
    for (const float v : block)
    {
      range[0] = std::min(range[0], double(v));
      range[1] = std::max(range[1], double(v));
    }
  }
  return values;
}

/// "" when a 3D texture of @p dims fits this OpenGL, else the reason.
std::string TooLarge(const int dims[3])
{
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxSize);
  if (dims[0] <= maxSize && dims[1] <= maxSize && dims[2] <= maxSize)
  {
    return std::string();
  }
  return "a " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
    std::to_string(dims[2]) + " 3D texture; this OpenGL allows " + std::to_string(maxSize) +
    " per axis.";
}

vtkSmartPointer<vtkTextureObject> NewVolumeTexture(
  vtkOpenGLRenderWindow* renWin, const int dims[3], const float* values)
{
  auto tex = vtkSmartPointer<vtkTextureObject>::New();
  tex->SetContext(renWin);
  tex->SetWrapS(vtkTextureObject::ClampToEdge);
  tex->SetWrapT(vtkTextureObject::ClampToEdge);
  tex->SetWrapR(vtkTextureObject::ClampToEdge);
  tex->SetMinificationFilter(vtkTextureObject::Linear);
  tex->SetMagnificationFilter(vtkTextureObject::Linear);
  if (!tex->Create3DFromRaw(dims[0], dims[1], dims[2], 1, VTK_FLOAT, const_cast<float*>(values)))
  {
    return nullptr;
  }
  return tex;
}
}

struct vtkCurvilinearSliceMapper::vtkInternals
{
  std::vector<Block> Blocks;
  vtkSmartPointer<vtkTextureObject> VolumeTexture, ColorTexture, TransferTexture;
  vtkSmartPointer<vtkOpenGLBufferObject> VBO = vtkSmartPointer<vtkOpenGLBufferObject>::New();
  vtkSmartPointer<vtkOpenGLVertexArrayObject> VAO =
    vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
  vtkMTimeType TextureTime = 0, ColorTime = 0, TransferTime = 0;
  std::string ColorName;                    ///< the array in ColorTexture
  std::vector<vtkDataArray*> TextureArrays; ///< the arrays in VolumeTexture (compared only)
  int Atlas[3] = { 1, 1, 1 }, ColorAtlas[3] = { 1, 1, 1 };
  double ScalarRange[2] = { 0, 1 }, ColorRange[2] = { 0, 1 };
  double TableExponent = 1.0;              ///< opacity correction baked into the transfer table
  vtkShaderProgram* LastProgram = nullptr; ///< compared only
  double DataRange[2] = { 0, 1 }, ColorDataRange[2] = { 0, 1 };
  std::vector<float> Vertices;
  double WarnedSpacing = 0.0; ///< the last widened spacing warned about
  bool WarnedShade = false;
  vtkWeakPointer<vtkOpenGLRenderWindow> LastWindow; ///< whose context holds the GL objects
  GLuint Sampler = 0; ///< linear, clamp-to-edge: also for the advector's (nearest) textures
  vtkSmartPointer<vtkOpenGLTextureAdvection> Animation;

  /// What the stages of one Render() hand on to each other.
  struct Frame
  {
    bool ColorByArray = false;
    vtkTextureObject* VolumeTexture = nullptr; ///< the atlas or the animation's texture
    std::vector<double> Planes;                ///< slice offsets, farthest first
    double Spacing = 0.0;
    std::chrono::steady_clock::time_point GeometryStart;
    int Stride = 6;      ///< floats per vertex
    vtkIdType Count = 0; ///< vertices
  } F;
  // Floating-point accumulation: the slices are blended into an RGBA32F texture that shares
  // the scene's depth buffer, then composited over the scene once (8-bit blending of hundreds
  // of faint slices would quantise every slice's contribution).
  GLuint AccumFramebuffer = 0, ResolveFramebuffer = 0, AccumRenderbuffer = 0;
  GLuint AttachedDepth = 0;
  GLint AttachedDepthType = 0, AccumSamples = -1, Viewport[4] = { 0, 0, 0, 0 };
  vtkSmartPointer<vtkTextureObject> AccumTexture;
  std::unique_ptr<vtkOpenGLQuadHelper> Composite;
};

vtkStandardNewMacro(vtkCurvilinearSliceMapper);

vtkCurvilinearSliceMapper::vtkCurvilinearSliceMapper()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(2);
}

vtkCurvilinearSliceMapper::~vtkCurvilinearSliceMapper()
{
  this->ReleaseGraphicsResources(nullptr);
  this->SetColorArrayName(nullptr);
}

int vtkCurvilinearSliceMapper::FillInputPortInformation(int port, vtkInformation* info)
{
  // vtkDataObject, so that a composite input reaches the mapper whole (blocks are checked in
  // Render): vtkStructuredGrid or composites of them on port 0, images on port 1.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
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

void vtkCurvilinearSliceMapper::SetTextureData(vtkDataObject* texture)
{
  this->SetInputDataInternal(1, texture);
}

void vtkCurvilinearSliceMapper::SetAnimation(vtkOpenGLTextureAdvection* advection)
{
  if (this->Internals->Animation != advection)
  {
    this->Internals->Animation = advection;
    this->Modified();
  }
}

vtkOpenGLTextureAdvection* vtkCurvilinearSliceMapper::GetAnimation()
{
  return this->Internals->Animation;
}

double* vtkCurvilinearSliceMapper::GetBounds()
{
  double* b = this->Bounds; // (vtkAbstractMapper3D::GetBounds(double[6]) copies this member)
  vtkMath::UninitializeBounds(b);
  if (this->GetNumberOfInputConnections(0) == 0)
  {
    return b;
  }
  if (this->GetInputAlgorithm(0, 0))
  {
    this->GetInputAlgorithm(0, 0)->Update();
  }
  vtkDataObject* input = this->GetInputDataObject(0, 0);
  auto add = [&](vtkDataSet* ds)
  {
    if (!ds || ds->GetNumberOfPoints() == 0)
    {
      return;
    }
    double db[6];
    ds->GetBounds(db);
    if (!vtkMath::AreBoundsInitialized(b))
    {
      std::copy(db, db + 6, b);
      return;
    }
    for (int a = 0; a < 3; ++a)
    {
      b[2 * a] = std::min(b[2 * a], db[2 * a]);
      b[2 * a + 1] = std::max(b[2 * a + 1], db[2 * a + 1]);
    }
  };
  if (auto* cd = vtkCompositeDataSet::SafeDownCast(input))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cd->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      add(vtkDataSet::SafeDownCast(it->GetCurrentDataObject()));
    }
  }
  else
  {
    add(vtkDataSet::SafeDownCast(input));
  }
  return b;
}

namespace
{
/// The rendered point scalars of @p ds: the mapper's scalar selection, else the first array.
vtkDataArray* RenderedScalars(vtkVolumeMapper* m, vtkDataSet* ds, int& cellFlag)
{
  cellFlag = 0;
  vtkDataArray* s = vtkAbstractMapper::GetScalars(
    ds, m->GetScalarMode(), m->GetArrayAccessMode(), m->GetArrayId(), m->GetArrayName(), cellFlag);
  if (!s && m->GetScalarMode() == VTK_SCALAR_MODE_DEFAULT &&
    ds->GetPointData()->GetNumberOfArrays() > 0)
  {
    s = ds->GetPointData()->GetArray(0);
  }
  return s;
}
}

void vtkCurvilinearSliceMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  using namespace curviflow;
  vtkInternals& in = *this->Internals;
  this->LastTriangleCount = 0;
  this->LastPlaneCount = 0;
  this->LastBlockCount = 0;
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!renWin || this->GetNumberOfInputConnections(0) == 0)
  {
    vtkErrorMacro("No input grid (or no OpenGL render window).");
    return;
  }
  // GL objects live in one context: moving to another window releases them in the old one
  // (VTK releases them itself when a window closes).
  if (in.LastWindow != renWin)
  {
    if (vtkOpenGLRenderWindow* old = in.LastWindow)
    {
      old->MakeCurrent();
      this->ReleaseGraphicsResources(old);
      renWin->MakeCurrent();
    }
    in.LastWindow = renWin;
  }
  if (in.Animation && in.Animation->GetRenderWindow() != renWin)
  {
    in.Animation->SetRenderWindow(renWin); // the advection must share this context
  }
  this->GetInputAlgorithm(0, 0)->Update();
  if (this->GetNumberOfInputConnections(1))
  {
    this->GetInputAlgorithm(1, 0)->Update();
  }
  if (in.Animation && !this->GetNumberOfInputConnections(1))
  {
    in.Animation->Update();
  }
  const int blendMode = this->BlendMode;
  in.F = vtkInternals::Frame();
  if (blendMode != vtkVolumeMapper::COMPOSITE_BLEND &&
    blendMode != vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND &&
    blendMode != vtkVolumeMapper::MINIMUM_INTENSITY_BLEND)
  {
    vtkErrorMacro("Blend mode " << blendMode
                                << " is not supported: vtkCurvilinearSliceMapper composites, or "
                                   "projects the maximum or minimum intensity.");
    return;
  }

  if (!this->CollectBlocks() || !this->UpdateGeometry() || !this->UpdateVolumeTexture(renWin))
  {
    return;
  }
  // (The intensity projections classify the rendered scalar alone.)
  in.F.ColorByArray =
    this->ColorArrayName && *this->ColorArrayName && blendMode == vtkVolumeMapper::COMPOSITE_BLEND;
  if ((in.F.ColorByArray && !this->UpdateColorTexture(renWin)) || !this->SlicePlanes(ren, vol))
  {
    return;
  }
  if (vol->GetProperty()->GetShade(0) && !in.WarnedShade)
  {
    vtkWarningMacro("Shading (vtkVolumeProperty::ShadeOn) is not supported: rendering unshaded.");
    in.WarnedShade = true;
  }
  this->UpdateTransferTable(renWin, vol);
  if (this->PackVertices())
  {
    this->Draw(ren, vol, renWin);
  }
}

bool vtkCurvilinearSliceMapper::CollectBlocks()
{
  vtkInternals& in = *this->Internals;
  // Blocks: the grid, or every non-empty leaf of a composite, each with its texture.
  vtkDataObject* gridObject = this->GetInputDataObject(0, 0);
  vtkDataObject* texObject =
    this->GetNumberOfInputConnections(1) ? this->GetInputDataObject(1, 0) : nullptr;
  std::vector<std::pair<vtkDataObject*, vtkDataObject*>> leaves;
  if (auto* cd = vtkCompositeDataSet::SafeDownCast(gridObject))
  {
    auto* tcd = vtkCompositeDataSet::SafeDownCast(texObject);
    if (texObject && !tcd)
    {
      vtkErrorMacro("A multiblock grid needs a multiblock texture (one image per block).");
      return false;
    }
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cd->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      auto* ds = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
      if (ds && ds->GetNumberOfPoints() > 0)
      {
        leaves.emplace_back(ds, tcd ? tcd->GetDataSet(it) : nullptr);
        if (tcd && !leaves.back().second)
        {
          vtkErrorMacro("The multiblock texture has no image for grid block "
            << it->GetCurrentFlatIndex() << ".");
          return false;
        }
      }
    }
  }
  else
  {
    leaves.emplace_back(gridObject, texObject);
  }
  if (leaves.empty())
  {
    vtkErrorMacro("The input is empty: no grid block has points.");
    return false;
  }
  if (in.Animation && leaves.size() != 1)
  {
    vtkErrorMacro("Animation needs a single-block grid.");
    return false;
  }
  if (in.Blocks.size() != leaves.size())
  {
    in.Blocks.clear();
    in.Blocks.resize(leaves.size());
  }
  for (std::size_t b = 0; b < leaves.size(); ++b)
  {
    Block& blk = in.Blocks[b];
    blk.Grid = vtkStructuredGrid::SafeDownCast(leaves[b].first);
    if (!blk.Grid)
    {
      vtkErrorMacro("The input must be a vtkStructuredGrid or a multiblock of them, not a "
        << (leaves[b].first ? leaves[b].first->GetClassName() : "null") << ".");
      return false;
    }
    if (blk.Grid->GetNumberOfPoints() == 0)
    {
      vtkErrorMacro("The structured grid is empty.");
      return false;
    }
    blk.Texture = nullptr;
    if (leaves[b].second)
    {
      blk.Texture = vtkImageData::SafeDownCast(leaves[b].second);
      if (!blk.Texture)
      {
        vtkErrorMacro(
          "The texture must be a vtkImageData, not a " << leaves[b].second->GetClassName() << ".");
        return false;
      }
    }
  }
  this->LastBlockCount = static_cast<int>(in.Blocks.size());

  return true;
}

bool vtkCurvilinearSliceMapper::UpdateGeometry()
{
  using namespace curviflow;
  vtkInternals& in = *this->Internals;
  // Geometry per block, cached: depends only on the grid, the mode and the cluster size.
  const int one[3] = { 1, 1, 1 };
  const int* cluster = this->Mode == CLUSTERED ? this->ClusterSize : one;
  for (Block& blk : in.Blocks)
  {
    int nd[3];
    blk.Grid->GetDimensions(nd);
    const vtkMTimeType gridTime = blk.Grid->GetMTime();
    if (gridTime == blk.GeometryTime && this->Mode == blk.GeometryMode &&
      std::equal(cluster, cluster + 3, blk.GeometryCluster) && std::equal(nd, nd + 3, blk.Dims))
    {
      continue;
    }
    std::copy(nd, nd + 3, blk.Dims);
    blk.Points.resize(3 * blk.Grid->GetNumberOfPoints());
    for (vtkIdType p = 0; p < blk.Grid->GetNumberOfPoints(); ++p)
    {
      blk.Grid->GetPoint(p, &blk.Points[3 * p]);
      if (!std::isfinite(blk.Points[3 * p]) || !std::isfinite(blk.Points[3 * p + 1]) ||
        !std::isfinite(blk.Points[3 * p + 2]))
      {
        vtkErrorMacro("Grid point " << p << " is not finite.");
        blk.GeometryTime = 0;
        return false;
      }
    }
    StructuredGrid g = blk.Kernel();
    for (int a = 0; a < 3; ++a)
    {
      blk.Period[a] = DetectPeriodicAxis(g, a, 1e-6) ? nd[a] - 1 : 0.0;
    }
    blk.Hexahedra.clear();
    blk.Boundary.reset();
    if (this->Mode == BOUNDARY_SUBDIVISION)
    {
      g = blk.Kernel();
      blk.Boundary.reset(new BoundarySlicer);
      if (nd[0] < 2 || nd[1] < 2 || nd[2] < 2 || !blk.Boundary->Build(g))
      {
        vtkErrorMacro("Boundary subdivision needs 3D grid blocks (this block has "
          << nd[0] << "x" << nd[1] << "x" << nd[2] << " nodes).");
        blk.Boundary.reset();
        return false;
      }
    }
    else
    {
      // Hidden cells (blanked points, e.g. PLOT3D IBlank 0, or hidden-cell ghosts) are not
      // sliced.
      std::vector<std::uint8_t> hiddenCells;
      if (blk.Grid->HasAnyBlankCells() || blk.Grid->HasAnyBlankPoints())
      {
        hiddenCells.resize(blk.Grid->GetNumberOfCells());
        for (vtkIdType c = 0; c < blk.Grid->GetNumberOfCells(); ++c)
        {
          hiddenCells[c] = blk.Grid->IsCellVisible(c) ? 0 : 1;
        }
      }
      blk.Hexahedra = GridHexahedra(g, cluster, hiddenCells.empty() ? nullptr : hiddenCells.data());
    }
    blk.GeometryTime = gridTime;
    blk.GeometryMode = this->Mode;
    std::copy(cluster, cluster + 3, blk.GeometryCluster);
  }

  return true;
}

bool vtkCurvilinearSliceMapper::UpdateVolumeTexture(vtkOpenGLRenderWindow* renWin)
{
  vtkInternals& in = *this->Internals;
  // Textures: the rendered scalar of every block in one 3D texture (blocks stacked along k),
  // or the animation's GPU texture.
  if (in.Animation)
  {
    if (this->StepsPerFrame > 0 && !in.Animation->AdvanceOnGPU(this->StepsPerFrame))
    {
      vtkErrorMacro(
        "The animation cannot advance on the GPU: " << in.Animation->GetGPUError() << ".");
      return false;
    }
    in.F.VolumeTexture = in.Animation->GetAdvector()->GetCurrentTexture();
    if (!in.F.VolumeTexture)
    {
      vtkErrorMacro("The animation has no GPU texture (run it with the GPU backend).");
      return false;
    }
    Block& blk = in.Blocks[0];
    blk.TexDims[0] = in.F.VolumeTexture->GetWidth();
    blk.TexDims[1] = in.F.VolumeTexture->GetHeight();
    blk.TexDims[2] = in.F.VolumeTexture->GetDepth();
    blk.TexZ0 = 0;
    std::copy(blk.TexDims, blk.TexDims + 3, in.Atlas);
    in.DataRange[0] = 0.0;
    in.DataRange[1] = 1.0;
    return true;
  }
  vtkMTimeType dataTime = 0;
  std::vector<vtkDataArray*> scalars(in.Blocks.size(), nullptr);
  for (std::size_t b = 0; b < in.Blocks.size(); ++b)
  {
    Block& blk = in.Blocks[b];
    vtkDataSet* source =
      blk.Texture ? static_cast<vtkDataSet*>(blk.Texture) : static_cast<vtkDataSet*>(blk.Grid);
    int cellFlag = 0;
    scalars[b] = RenderedScalars(this, source, cellFlag);
    if (!scalars[b] || cellFlag)
    {
      vtkErrorMacro(
        "Nothing to render: no C-Space texture on port 1 and no point scalars on the grid"
        << (in.Blocks.size() > 1 ? " block " + std::to_string(b) : std::string()) << ".");
      return false;
    }
    std::copy(blk.Dims, blk.Dims + 3, blk.TexDims);
    if (blk.Texture)
    {
      blk.Texture->GetDimensions(blk.TexDims);
      for (int a = 0; a < 3; ++a)
      {
        if ((blk.Dims[a] == 1) != (blk.TexDims[a] == 1))
        {
          vtkErrorMacro("The texture's "
            << blk.TexDims[0] << "x" << blk.TexDims[1] << "x" << blk.TexDims[2]
            << " texels do not cover the grid's index space (" << blk.Dims[0] << "x" << blk.Dims[1]
            << "x" << blk.Dims[2] << " nodes).");
          return false;
        }
      }
    }
    if (scalars[b]->GetNumberOfTuples() !=
      vtkIdType(blk.TexDims[0]) * blk.TexDims[1] * blk.TexDims[2])
    {
      vtkErrorMacro("The rendered array has "
        << scalars[b]->GetNumberOfTuples() << " values for "
        << vtkIdType(blk.TexDims[0]) * blk.TexDims[1] * blk.TexDims[2] << " texels.");
      return false;
    }
    dataTime = std::max({ dataTime, source->GetMTime(), scalars[b]->GetMTime() });
  }
  std::vector<const int*> dims;
  for (const Block& blk : in.Blocks)
  {
    dims.push_back(blk.TexDims);
  }
  const Atlas atlas = StackAlongK(dims);
  for (std::size_t b = 0; b < in.Blocks.size(); ++b)
  {
    in.Blocks[b].TexZ0 = atlas.Z0[b];
  }
  const std::string tooLarge = TooLarge(atlas.Dims);
  if (!tooLarge.empty())
  {
    vtkErrorMacro("The textures need " << tooLarge);
    return false;
  }
  // (Re-)upload when the data changed, or another array was selected.
  if (!in.VolumeTexture || dataTime > in.TextureTime ||
    !std::equal(atlas.Dims, atlas.Dims + 3, in.Atlas) || scalars != in.TextureArrays)
  {
    const auto values = AtlasValues(atlas, dims, scalars, false, in.DataRange);
    in.VolumeTexture = NewVolumeTexture(renWin, atlas.Dims, values.data());
    if (!in.VolumeTexture)
    {
      vtkErrorMacro("Cannot create the 3D texture of " << atlas.Dims[0] << "x" << atlas.Dims[1]
                                                       << "x" << atlas.Dims[2] << " texels.");
      return false;
    }
    std::copy(atlas.Dims, atlas.Dims + 3, in.Atlas);
    in.TextureTime = dataTime;
    in.TextureArrays = scalars;
  }
  in.F.VolumeTexture = in.VolumeTexture;

  return true;
}

bool vtkCurvilinearSliceMapper::UpdateColorTexture(vtkOpenGLRenderWindow* renWin)
{
  vtkInternals& in = *this->Internals;
  // The colour array: node values of every block in a second atlas.
  vtkMTimeType colorTime = 0;
  std::vector<vtkDataArray*> arrays;
  std::vector<const int*> dims;
  for (const Block& blk : in.Blocks)
  {
    vtkDataArray* a = blk.Grid->GetPointData()->GetArray(this->ColorArrayName);
    if (!a)
    {
      vtkErrorMacro("The grid has no point array '" << this->ColorArrayName << "' to colour by.");
      return false;
    }
    arrays.push_back(a);
    dims.push_back(blk.Dims);
    colorTime = std::max({ colorTime, a->GetMTime(), blk.Grid->GetMTime() });
  }
  const Atlas atlas = StackAlongK(dims);
  for (std::size_t b = 0; b < in.Blocks.size(); ++b)
  {
    in.Blocks[b].ColorZ0 = atlas.Z0[b];
  }
  const std::string tooLarge = TooLarge(atlas.Dims);
  if (!tooLarge.empty())
  {
    vtkErrorMacro("The colour array's values need " << tooLarge);
    return false;
  }
  if (!in.ColorTexture || colorTime > in.ColorTime || in.ColorName != this->ColorArrayName ||
    !std::equal(atlas.Dims, atlas.Dims + 3, in.ColorAtlas))
  {
    const auto values = AtlasValues(atlas, dims, arrays, true, in.ColorDataRange);
    in.ColorTexture = NewVolumeTexture(renWin, atlas.Dims, values.data());
    if (!in.ColorTexture)
    {
      vtkErrorMacro("Cannot create the colour texture.");
      return false;
    }
    std::copy(atlas.Dims, atlas.Dims + 3, in.ColorAtlas);
    in.ColorName = this->ColorArrayName;
    in.ColorTime = colorTime;
  }

  return true;
}

bool vtkCurvilinearSliceMapper::SlicePlanes(vtkRenderer* ren, vtkVolume* vol)
{
  using namespace curviflow;
  vtkInternals& in = *this->Internals;
  // Slicing planes perpendicular to the view direction (in the volume's model coordinates:
  // planes n.x = d transform with n_model = M^T n_world), over the depth range of all blocks.
  vtkCamera* cam = ren->GetActiveCamera();
  double pos[3], focal[3];
  cam->GetPosition(pos);
  cam->GetFocalPoint(focal);
  vtkMatrix4x4* m = vol->GetMatrix();
  // The unit view direction in world coordinates, taken into model coordinates unnormalised:
  // then n.x is the world depth (up to a constant) of model point x, so that the slice
  // spacing, the clipping range and the opacity correction are in world units also under a
  // scaling volume matrix.
  const glm::dvec3 view(focal[0] - pos[0], focal[1] - pos[1], focal[2] - pos[2]);
  if (!(glm::length(view) > 0.0))
  {
    return false;
  }
  const glm::dvec3 unitView = glm::normalize(view);
  glm::dvec3 n(0.0);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      n[c] += m->GetElement(r, c) * unitView[r];
    }
  }
  if (!(glm::length(n) > 0.0))
  {
    return false;
  }
  double lo = VTK_DOUBLE_MAX, hi = -VTK_DOUBLE_MAX;
  for (const Block& blk : in.Blocks)
  {
    double l, h;
    DepthRange(blk.Kernel(), n, l, h);
    lo = std::min(lo, l);
    hi = std::max(hi, h);
  }
  double spacing = this->SampleDistance > 0.0 ? this->SampleDistance : (hi - lo) / 256.0;
  if (!(spacing > 0.0))
  {
    return false;
  }
  // Only the visible depth range: between the camera's near and far clipping planes (points
  // on the view axis at those distances, taken into model coordinates, give their offsets).
  {
    double range[2];
    cam->GetClippingRange(range);
    const double len = std::sqrt(vtkMath::Distance2BetweenPoints(pos, focal));
    vtkNew<vtkMatrix4x4> inverse;
    vtkMatrix4x4::Invert(m, inverse);
    double clip[2];
    for (int c = 0; c < 2; ++c)
    {
      double w[4] = { 0, 0, 0, 1 }, model[4];
      for (int a = 0; a < 3; ++a)
      {
        w[a] = pos[a] + range[c] * (focal[a] - pos[a]) / len;
      }
      inverse->MultiplyPoint(w, model);
      clip[c] = glm::dot(n, glm::dvec3(model[0], model[1], model[2]) / model[3]);
    }
    if (std::isfinite(clip[0]) && std::isfinite(clip[1]) && len > 0.0)
    {
      lo = std::max(lo, std::min(clip[0], clip[1]));
      hi = std::min(hi, std::max(clip[0], clip[1]));
    }
    if (!(hi > lo))
    {
      return false; // the grid lies outside the clipping range
    }
  }
  // At most MaximumNumberOfPlanes slices: a tiny SampleDistance widens to fit (the opacity
  // correction follows the spacing actually used).
  if ((hi - lo) / spacing > this->MaximumNumberOfPlanes)
  {
    const double wider = (hi - lo) / this->MaximumNumberOfPlanes;
    if (wider != in.WarnedSpacing)
    {
      vtkWarningMacro("A sample distance of "
        << spacing << " needs more than " << this->MaximumNumberOfPlanes
        << " slices (MaximumNumberOfPlanes); using " << wider << ".");
      in.WarnedSpacing = wider;
    }
    spacing = wider;
  }
  in.F.GeometryStart = std::chrono::steady_clock::now();
  std::vector<double> planes;
  for (double d = hi - 0.5 * spacing; d > lo; d -= spacing)
  {
    planes.push_back(d); // farthest first
  }
  this->LastPlaneCount = static_cast<int>(planes.size());
  for (std::size_t b = 0; b < in.Blocks.size(); ++b)
  {
    Block& blk = in.Blocks[b];
    if (blk.Boundary)
    {
      blk.Boundary->SliceAll(n, planes, this->SubdivisionDepth, blk.Slices);
      for (SliceTriangles& t : blk.Slices)
      {
        WrapPeriodic(t, blk.Period);
      }
    }
    else
    {
      SliceHexahedra(blk.Hexahedra, n, planes, blk.Slices);
    }
    this->UpdateProgress(0.5 * (b + 1) / in.Blocks.size());
  }
  in.F.Spacing = spacing;
  in.F.Planes.swap(planes);

  return true;
}

void vtkCurvilinearSliceMapper::UpdateTransferTable(vtkOpenGLRenderWindow* renWin, vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  // Transfer functions: colour (over the colour array's range when colouring by it) and
  // scalar opacity, each tabulated at 256 entries of one RGBA texture.
  vtkVolumeProperty* prop = vol->GetProperty();
  vtkColorTransferFunction* color = prop->GetRGBTransferFunction(0);
  vtkPiecewiseFunction* opacity = prop->GetScalarOpacity(0);
  const vtkMTimeType tfTime = std::max({ prop->GetMTime(), color->GetMTime(), opacity->GetMTime(),
    in.TextureTime, in.ColorTime, this->GetMTime() });
  // The opacity is corrected for the slice spacing in the table itself:
  // alpha' = 1 - (1 - alpha)^(spacing / unit distance); not for the intensity projections,
  // which classify one value per ray.
  const double unit = std::max(prop->GetScalarOpacityUnitDistance(0), 1e-30);
  const double exponent =
    this->BlendMode == vtkVolumeMapper::COMPOSITE_BLEND ? in.F.Spacing / unit : 1.0;
  if (!in.TransferTexture || tfTime > in.TransferTime || exponent != in.TableExponent)
  {
    double range[2];
    opacity->GetRange(range);
    if (!(range[1] > range[0]))
    {
      std::copy(in.DataRange, in.DataRange + 2, range);
    }
    in.ScalarRange[0] = range[0];
    in.ScalarRange[1] = range[1] > range[0] ? range[1] : range[0] + 1.0;
    std::copy(in.ScalarRange, in.ScalarRange + 2, in.ColorRange);
    if (in.F.ColorByArray)
    {
      color->GetRange(range);
      if (!(range[1] > range[0]))
      {
        std::copy(in.ColorDataRange, in.ColorDataRange + 2, range);
      }
      in.ColorRange[0] = range[0];
      in.ColorRange[1] = range[1] > range[0] ? range[1] : range[0] + 1.0;
    }
    float rgb[3 * 256], a[256], rgba[4 * 256];
    color->GetTable(in.ColorRange[0], in.ColorRange[1], 256, rgb);
    opacity->GetTable(in.ScalarRange[0], in.ScalarRange[1], 256, a);
    for (int i = 0; i < 256; ++i)
    {
      rgba[4 * i] = rgb[3 * i];
      rgba[4 * i + 1] = rgb[3 * i + 1];
      rgba[4 * i + 2] = rgb[3 * i + 2];
      rgba[4 * i + 3] = static_cast<float>(
        1.0 - std::pow(1.0 - std::min(std::max(double(a[i]), 0.0), 1.0), exponent));
    }
    if (!in.TransferTexture)
    {
      in.TransferTexture = vtkSmartPointer<vtkTextureObject>::New();
    }
    in.TransferTexture->SetContext(renWin);
    in.TransferTexture->SetWrapS(vtkTextureObject::ClampToEdge);
    in.TransferTexture->SetWrapT(vtkTextureObject::ClampToEdge);
    in.TransferTexture->SetMinificationFilter(vtkTextureObject::Linear);
    in.TransferTexture->SetMagnificationFilter(vtkTextureObject::Linear);
    in.TransferTexture->Create2DFromRaw(256, 1, 4, VTK_FLOAT, rgba);
    in.TransferTime = tfTime;
    in.TableExponent = exponent;
  }
}

bool vtkCurvilinearSliceMapper::PackVertices()
{
  using namespace curviflow;
  vtkInternals& in = *this->Internals;
  // Vertices, plane by plane and block by block within a plane: position, texture coordinate
  // in the volume atlas, and (colouring) in the colour atlas.
  const bool colorByArray = in.F.ColorByArray;
  const int stride = colorByArray ? 9 : 6;
  in.Vertices.clear();
  for (std::size_t k = 0; k < in.F.Planes.size(); ++k)
  {
    for (const Block& blk : in.Blocks)
    {
      const SliceTriangles& t = blk.Slices[k];
      double scale[3], offset[3], cscale[3], coffset[3];
      for (int a = 0; a < 3; ++a)
      {
        const double s = blk.Dims[a] > 1 ? double(blk.TexDims[a] - 1) / (blk.Dims[a] - 1) : 0.0;
        scale[a] = s / in.Atlas[a];
        offset[a] = (0.5 + (a == 2 ? blk.TexZ0 : 0)) / in.Atlas[a];
        cscale[a] = 1.0 / in.ColorAtlas[a];
        coffset[a] = (0.5 + (a == 2 ? blk.ColorZ0 : 0)) / in.ColorAtlas[a];
      }
      for (std::size_t v = 0; v < t.X.size(); ++v)
      {
        for (int a = 0; a < 3; ++a)
        {
          in.Vertices.push_back(static_cast<float>(t.X[v][a]));
        }
        for (int a = 0; a < 3; ++a)
        {
          in.Vertices.push_back(static_cast<float>(t.Xi[v][a] * scale[a] + offset[a]));
        }
        if (colorByArray)
        {
          for (int a = 0; a < 3; ++a)
          {
            in.Vertices.push_back(static_cast<float>(t.Xi[v][a] * cscale[a] + coffset[a]));
          }
        }
      }
    }
  }
  this->LastGeometryTime =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - in.F.GeometryStart).count();
  in.F.Stride = stride;
  in.F.Count = static_cast<vtkIdType>(in.Vertices.size() / stride);
  return in.F.Count > 0;
}

void vtkCurvilinearSliceMapper::Draw(
  vtkRenderer* ren, vtkVolume* vol, vtkOpenGLRenderWindow* renWin)
{
  vtkInternals& in = *this->Internals;
  std::string fragment = vtkCurvilinearSliceFS;
  vtkShaderProgram::Substitute(fragment, "//VTK::Cropping::Impl",
    this->Cropping ? "int r = region(positionMC.x, croppingPlanes[0], croppingPlanes[1]) +\n"
                     "    3 * region(positionMC.y, croppingPlanes[2], croppingPlanes[3]) +\n"
                     "    9 * region(positionMC.z, croppingPlanes[4], croppingPlanes[5]);\n"
                     "  if ((croppingFlags & (1 << r)) == 0)\n"
                     "  {\n"
                     "    discard;\n"
                     "  }\n"
                   : "");
  vtkShaderProgram* prog =
    renWin->GetShaderCache()->ReadyShaderProgram(vtkCurvilinearSliceVS, fragment.c_str(), "");
  if (!prog)
  {
    vtkErrorMacro("The slice shader did not compile.");
    return;
  }
  in.VBO->Upload(in.Vertices, vtkOpenGLBufferObject::ArrayBuffer);
  if (prog != in.LastProgram)
  {
    in.VAO->ShaderProgramChanged(); // the cropping variant or a re-created program
    in.LastProgram = prog;
  }
  in.VAO->Bind();
  in.VAO->AddAttributeArray(
    prog, in.VBO, "vertexMC", 0, in.F.Stride * sizeof(float), VTK_FLOAT, 3, false);
  in.VAO->AddAttributeArray(
    prog, in.VBO, "tcoordMC", 3 * sizeof(float), in.F.Stride * sizeof(float), VTK_FLOAT, 3, false);
  if (in.F.ColorByArray)
  {
    in.VAO->AddAttributeArray(prog, in.VBO, "ccoordMC", 6 * sizeof(float),
      in.F.Stride * sizeof(float), VTK_FLOAT, 3, false);
  }
  else
  {
    in.VAO->RemoveAttributeArray("ccoordMC");
  }

  vtkCamera* cam = ren->GetActiveCamera();
  vtkMatrix4x4 *wcvc, *vcdc, *wcdc;
  vtkMatrix3x3* norm;
  vtkOpenGLCamera::SafeDownCast(cam)->GetKeyMatrices(ren, wcvc, norm, vcdc, wcdc);
  vtkNew<vtkMatrix4x4> mcdc, mcvc;
  if (vol->GetIsIdentity())
  {
    mcdc->DeepCopy(wcdc);
    mcvc->DeepCopy(wcvc);
  }
  else
  {
    vtkNew<vtkMatrix4x4> mcwc;
    vtkMatrix4x4::Transpose(vol->GetMatrix(), mcwc);
    vtkMatrix4x4::Multiply4x4(mcwc, wcdc, mcdc);
    vtkMatrix4x4::Multiply4x4(mcwc, wcvc, mcvc);
  }
  prog->SetUniformMatrix("MCDCMatrix", mcdc);
  prog->SetUniformMatrix("MCVCMatrix", mcvc);
  // Perspective: the opacity of each fragment follows its ray's path between two slices.
  prog->SetUniformi("perspective", cam->GetParallelProjection() ? 0 : 1);
  if (!in.Sampler)
  {
    glGenSamplers(1, &in.Sampler);
    glSamplerParameteri(in.Sampler, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(in.Sampler, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(in.Sampler, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  }
  // The volume property's interpolation: nearest, or linear (also for cubic).
  const GLint filter = vol->GetProperty()->GetInterpolationType() == VTK_NEAREST_INTERPOLATION
    ? GL_NEAREST
    : GL_LINEAR;
  glSamplerParameteri(in.Sampler, GL_TEXTURE_MIN_FILTER, filter);
  glSamplerParameteri(in.Sampler, GL_TEXTURE_MAG_FILTER, filter);
  in.F.VolumeTexture->Activate();
  glBindSampler(in.F.VolumeTexture->GetTextureUnit(), in.Sampler);
  in.TransferTexture->Activate();
  prog->SetUniformi("volumeTex", in.F.VolumeTexture->GetTextureUnit());
  prog->SetUniformi("transferTex", in.TransferTexture->GetTextureUnit());
  if (in.F.ColorByArray)
  {
    in.ColorTexture->Activate();
    glBindSampler(in.ColorTexture->GetTextureUnit(), in.Sampler);
    prog->SetUniformi("colorTex", in.ColorTexture->GetTextureUnit());
  }
  else
  {
    prog->SetUniformi("colorTex", in.F.VolumeTexture->GetTextureUnit()); // unused, but valid
  }
  prog->SetUniformi("colorByArray", in.F.ColorByArray ? 1 : 0);
  const float range[2] = { float(in.ScalarRange[0]), float(in.ScalarRange[1]) };
  const float crange[2] = { float(in.ColorRange[0]), float(in.ColorRange[1]) };
  prog->SetUniform2f("scalarRange", range);
  prog->SetUniform2f("colorRange", crange);
  // Cropping: the 27 regions of the region planes (model coordinates), kept by their flags.
  float planesf[6];
  for (int c = 0; c < 6; ++c)
  {
    planesf[c] = static_cast<float>(this->CroppingRegionPlanes[c]);
  }
  prog->SetUniform1fv("croppingPlanes", 6, planesf);
  prog->SetUniformi("croppingFlags", this->Cropping ? this->CroppingRegionFlags : 0x7FFFFFF);

  vtkOpenGLState* state = renWin->GetState();
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depth(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable cull(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
  vtkOpenGLState::ScopedglClearColor clearColor(state);
  vtkOpenGLState::ScopedglScissor scissorBox(state);
  state->vtkglEnable(GL_BLEND);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  // Maximum / minimum intensity: the slices write the normalised scalar (1 - it for the
  // minimum) and a coverage flag into the floating-point buffer with GL_MAX; the composite
  // pass classifies the extreme value through the transfer functions.
  const int blendMode = this->BlendMode;
  const bool projection = blendMode != vtkVolumeMapper::COMPOSITE_BLEND;
  const int projectionKind =
    projection ? (blendMode == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND ? 2 : 1) : 0;
  prog->SetUniformi("projection", projectionKind);
  const bool accumulate =
    (this->FloatingPointBlending || projection) && this->BeginAccumulation(renWin);
  const bool draw = accumulate || !projection;
  if (!draw)
  {
    vtkErrorMacro("Maximum and minimum intensity projections need the scene in a framebuffer "
                  "object with a depth buffer.");
  }
  else
  {
    if (projection)
    {
      state->vtkglBlendEquation(GL_MAX);
    }
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(in.F.Count));
    if (projection)
    {
      state->vtkglBlendEquation(GL_FUNC_ADD);
    }
    if (accumulate)
    {
      this->EndAccumulation(renWin, projectionKind);
    }
  }
  this->LastFloatingPointBlending = accumulate;
  glBindSampler(in.F.VolumeTexture->GetTextureUnit(), 0);
  in.F.VolumeTexture->Deactivate();
  in.TransferTexture->Deactivate();
  if (in.F.ColorByArray)
  {
    glBindSampler(in.ColorTexture->GetTextureUnit(), 0);
    in.ColorTexture->Deactivate();
  }
  in.VAO->Release();
  if (!draw)
  {
    return;
  }
  this->LastTriangleCount = in.F.Count / 3;
  this->UpdateProgress(1.0);
}

bool vtkCurvilinearSliceMapper::BeginAccumulation(vtkOpenGLRenderWindow* renWin)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLState* state = renWin->GetState();
  // The scene's framebuffer must be a framebuffer object whose depth buffer can be shared (VTK
  // renders into one); otherwise the slices are blended directly into it. A multisampled scene
  // gets a multisampled RGBA32F colour buffer of the same sample count, resolved afterwards.
  GLint sceneFb = 0, samples = 0, type = GL_NONE, name = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &sceneFb);
  glGetIntegerv(GL_SAMPLES, &samples);
  if (sceneFb == 0)
  {
    return false;
  }
  samples = samples > 1 ? samples : 0;
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
  if (type != GL_RENDERBUFFER && type != GL_TEXTURE)
  {
    return false;
  }
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &name);
  glGetIntegerv(GL_VIEWPORT, in.Viewport);
  const int w = in.Viewport[0] + in.Viewport[2], h = in.Viewport[1] + in.Viewport[3];
  if (!in.AccumTexture || in.AccumTexture->GetWidth() != unsigned(w) ||
    in.AccumTexture->GetHeight() != unsigned(h))
  {
    in.AccumTexture = vtkSmartPointer<vtkTextureObject>::New();
    in.AccumTexture->SetContext(renWin);
    in.AccumTexture->SetMinificationFilter(vtkTextureObject::Nearest);
    in.AccumTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
    if (!in.AccumTexture->Create2D(w, h, 4, VTK_FLOAT, false))
    {
      in.AccumTexture = nullptr;
      return false;
    }
    in.AccumSamples = -1; // the multisampled buffer follows the size
  }
  if (!in.AccumFramebuffer)
  {
    glGenFramebuffers(1, &in.AccumFramebuffer);
  }
  state->PushFramebufferBindings();
  if (samples != in.AccumSamples)
  {
    // Colour target: the texture itself, or a multisampled renderbuffer resolved into it.
    state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, in.AccumFramebuffer);
    if (samples)
    {
      if (!in.AccumRenderbuffer)
      {
        glGenRenderbuffers(1, &in.AccumRenderbuffer);
      }
      glBindRenderbuffer(GL_RENDERBUFFER, in.AccumRenderbuffer);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA32F, w, h);
      glBindRenderbuffer(GL_RENDERBUFFER, 0);
      glFramebufferRenderbuffer(
        GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, in.AccumRenderbuffer);
      if (!in.ResolveFramebuffer)
      {
        glGenFramebuffers(1, &in.ResolveFramebuffer);
      }
      state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, in.ResolveFramebuffer);
      glFramebufferTexture2D(
        GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, in.AccumTexture->GetHandle(), 0);
      glDrawBuffer(GL_COLOR_ATTACHMENT0);
      state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, in.AccumFramebuffer);
    }
    else
    {
      glFramebufferTexture2D(
        GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, in.AccumTexture->GetHandle(), 0);
    }
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    in.AccumSamples = samples;
    in.AttachedDepth = 0;
  }
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, in.AccumFramebuffer);
  if (GLuint(name) != in.AttachedDepth || type != in.AttachedDepthType)
  {
    if (type == GL_RENDERBUFFER)
    {
      glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, name);
    }
    else
    {
      glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
        samples ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D, name, 0);
    }
    in.AttachedDepth = name;
    in.AttachedDepthType = type;
  }
  if (glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
  {
    state->PopFramebufferBindings();
    in.AccumSamples = -1;
    return false;
  }
  state->vtkglEnable(GL_SCISSOR_TEST);
  state->vtkglScissor(in.Viewport[0], in.Viewport[1], in.Viewport[2], in.Viewport[3]);
  state->vtkglClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  return true;
}

void vtkCurvilinearSliceMapper::EndAccumulation(vtkOpenGLRenderWindow* renWin, int projection)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLState* state = renWin->GetState();
  if (in.AccumSamples > 0)
  {
    // Resolve the samples into the texture.
    const GLint* v = in.Viewport;
    state->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, in.AccumFramebuffer);
    state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, in.ResolveFramebuffer);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glBlitFramebuffer(v[0], v[1], v[0] + v[2], v[1] + v[3], v[0], v[1], v[0] + v[2], v[1] + v[3],
      GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  state->PopFramebufferBindings();
  // Composite the accumulated (premultiplied) slices over the scene, pixel for pixel.
  if (!in.Composite)
  {
    in.Composite.reset(
      new vtkOpenGLQuadHelper(renWin, nullptr, vtkCurvilinearSliceCompositeFS, ""));
  }
  else
  {
    renWin->GetShaderCache()->ReadyShaderProgram(in.Composite->Program);
  }
  if (!in.Composite->Program)
  {
    vtkErrorMacro("The composite shader did not compile.");
    return;
  }
  state->vtkglDisable(GL_DEPTH_TEST);
  in.AccumTexture->Activate();
  in.Composite->Program->SetUniformi("accumTex", in.AccumTexture->GetTextureUnit());
  in.Composite->Program->SetUniformi("projection", projection);
  in.TransferTexture->Activate();
  in.Composite->Program->SetUniformi("transferTex", in.TransferTexture->GetTextureUnit());
  in.Composite->Render();
  in.TransferTexture->Deactivate();
  in.AccumTexture->Deactivate();
}

void vtkCurvilinearSliceMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  vtkInternals& in = *this->Internals;
  for (auto* tex : { &in.VolumeTexture, &in.ColorTexture, &in.TransferTexture })
  {
    if (*tex)
    {
      (*tex)->ReleaseGraphicsResources(window);
      *tex = nullptr;
    }
  }
  if (in.Sampler && window)
  {
    glDeleteSamplers(1, &in.Sampler);
  }
  in.Sampler = 0;
  if (window)
  {
    for (GLuint* fb : { &in.AccumFramebuffer, &in.ResolveFramebuffer })
    {
      if (*fb)
      {
        glDeleteFramebuffers(1, fb);
      }
    }
    if (in.AccumRenderbuffer)
    {
      glDeleteRenderbuffers(1, &in.AccumRenderbuffer);
    }
  }
  in.AccumFramebuffer = in.ResolveFramebuffer = in.AccumRenderbuffer = in.AttachedDepth = 0;
  in.AttachedDepthType = 0;
  in.AccumSamples = -1;
  if (in.AccumTexture)
  {
    in.AccumTexture->ReleaseGraphicsResources(window);
    in.AccumTexture = nullptr;
  }
  if (in.Composite)
  {
    in.Composite->ReleaseGraphicsResources(window);
    in.Composite.reset();
  }
  in.VBO->ReleaseGraphicsResources();
  in.VAO->ReleaseGraphicsResources();
  in.LastProgram = nullptr;
  in.TextureTime = in.ColorTime = in.TransferTime = 0;
  in.TextureArrays.clear();
  in.Blocks.clear();
  in.Vertices.clear();
  in.Vertices.shrink_to_fit();
  if (in.Animation && window)
  {
    in.Animation->ReleaseGraphicsResources(window);
  }
}

void vtkCurvilinearSliceMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* modes[] = { "PerCell", "Clustered", "BoundarySubdivision" };
  os << indent << "Mode: " << modes[this->Mode] << "\n";
  os << indent << "ClusterSize: " << this->ClusterSize[0] << " " << this->ClusterSize[1] << " "
     << this->ClusterSize[2] << "\n";
  os << indent << "SubdivisionDepth: " << this->SubdivisionDepth << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "MaximumNumberOfPlanes: " << this->MaximumNumberOfPlanes << "\n";
  os << indent << "ColorArrayName: " << (this->ColorArrayName ? this->ColorArrayName : "(none)")
     << "\n";
  os << indent << "Animation: " << this->Internals->Animation.GetPointer() << "\n";
  os << indent << "StepsPerFrame: " << this->StepsPerFrame << "\n";
  os << indent << "FloatingPointBlending: " << this->FloatingPointBlending << "\n";
  os << indent << "LastTriangleCount: " << this->LastTriangleCount << "\n";
  os << indent << "LastPlaneCount: " << this->LastPlaneCount << "\n";
  os << indent << "LastBlockCount: " << this->LastBlockCount << "\n";
  os << indent << "LastGeometryTime: " << this->LastGeometryTime << "\n";
}
