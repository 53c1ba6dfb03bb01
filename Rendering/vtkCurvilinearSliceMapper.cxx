// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearSliceMapper.h"

#include "CurviFlowFieldContract.h"
#include "CurviFlowThreads.h"
#include "vtkCurvilinearSliceMapperFrame.h"
#include "vtkCurvilinearSliceMapperInternals.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCurvilinearShadingBasis.h"
#include "vtkCurvilinearSliceCompositor.h"
#include "vtkCurvilinearSliceGeometry.h"
#include "vtkCurvilinearSliceProgram.h"
#include "vtkCurvilinearTextureAtlas.h"
#include "vtkCurvilinearTextureProvider.h"
#include "vtkCurvilinearTransferTable.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseKey.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkStructuredGrid.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

namespace
{
/// Smallest ScalarOpacityUnitDistance used in the opacity correction.
constexpr double MinimumUnitDistance = 1e-30;
constexpr int VertexStride = vtkCurvilinearSliceProgram::VertexStride;
constexpr int ColoredVertexStride = vtkCurvilinearSliceProgram::ColoredVertexStride;
/// Cropping flags that keep all 27 regions.
constexpr int AllCroppingRegions = 0x7FFFFFF;

/// The slice program's projection for @p blendMode: 0 composite, 1 maximum, 2 minimum intensity.
int ProjectionKind(int blendMode)
{
  return blendMode == vtkVolumeMapper::COMPOSITE_BLEND
    ? 0
    : (blendMode == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND ? 2 : 1);
}
}

vtkStandardNewMacro(vtkCurvilinearSliceMapper);

vtkCurvilinearSliceMapper::vtkCurvilinearSliceMapper()
  : Internals(new vtkInternals)
{
  curviflow::UseThreadedSMPBackend(); // (its loops on threads: CurviFlowThreads.h)
  this->SetNumberOfInputPorts(2);
}

vtkCurvilinearSliceMapper::~vtkCurvilinearSliceMapper()
{
  this->ReleaseGraphicsResources(nullptr);
  this->SetColorArrayName(nullptr);
  this->SetOpacityModulationArrayName(nullptr);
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

void vtkCurvilinearSliceMapper::SetTextureProvider(vtkCurvilinearTextureProvider* provider)
{
  if (this->Internals->Provider != provider)
  {
    this->Internals->Provider = provider;
    this->Modified();
  }
}

vtkCurvilinearTextureProvider* vtkCurvilinearSliceMapper::GetTextureProvider()
{
  return this->Internals->Provider;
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
  vtkCurvilinearSliceGeometry::Bounds(this->GetInputDataObject(0, 0), b);
  return b;
}

void vtkCurvilinearSliceMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  const auto start = std::chrono::steady_clock::now();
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
  const double* mr = this->OpacityModulationRange;
  if (const char* bad = curviflow::FirstNonFinite({ { "SampleDistance", this->SampleDistance },
        { "OpacityModulationRange", mr[0] }, { "OpacityModulationRange", mr[1] } }))
  {
    vtkErrorMacro("The property " << bad << " is not a finite number: nothing is drawn.");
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
  // The mapper's own inputs; a texture provider is only asked for its texture (below).
  this->GetInputAlgorithm(0, 0)->Update();
  if (this->GetNumberOfInputConnections(1))
  {
    this->GetInputAlgorithm(1, 0)->Update();
  }
  const int blendMode = this->BlendMode;
  if (blendMode != vtkVolumeMapper::COMPOSITE_BLEND &&
    blendMode != vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND &&
    blendMode != vtkVolumeMapper::MINIMUM_INTENSITY_BLEND)
  {
    vtkErrorMacro("Blend mode " << blendMode
                                << " is not supported: vtkCurvilinearSliceMapper composites, or "
                                   "projects the maximum or minimum intensity.");
    return;
  }
  this->ChooseFrameMode(renWin);
  Frame frame;
  const bool composite = blendMode == vtkVolumeMapper::COMPOSITE_BLEND;
  vtkVolumeProperty* property = vol->GetProperty();
  frame.Shade = property->GetShade(0) && composite && !this->LastPlain;
  frame.PreIntegrate = this->PreIntegration && composite && !this->LastPlain;
  frame.Jitter = this->UseJittering && composite && !frame.PreIntegrate;
  frame.GradientOpacity = composite && property->HasGradientOpacity(0);
  // (Shading and gradient opacity difference the texture: the atlas holds the differences.)
  frame.Differences = frame.Shade || frame.GradientOpacity;
  if (!this->CollectBlocks(ren, vol) || !this->UpdateVolumeTexture(renWin, frame))
  {
    return;
  }
  // (The intensity projections classify the rendered scalar alone.)
  frame.ColorByArray = this->ColorArrayName && *this->ColorArrayName && composite;
  frame.Modulate =
    this->OpacityModulationArrayName && *this->OpacityModulationArrayName && composite;
  if ((frame.ColorByArray && !this->UpdateNodeTexture(renWin, false)) ||
    (frame.Modulate && !this->UpdateNodeTexture(renWin, true)) ||
    !this->SlicePlanes(ren, vol, frame))
  {
    return;
  }
  std::string error; // the rows of M^-1, for shading, pre-integration, gradient opacity
  if ((frame.Shade || frame.PreIntegrate || frame.Jitter || frame.GradientOpacity) &&
    !in.Shading.Update(renWin, in.Geometry.Blocks(), frame.VolumeAtlas, frame.VolumeOrigin, error))
  {
    vtkErrorMacro("Shading: " << error << ".");
    return;
  }
  const int planes = this->ClippingPlanes ? this->ClippingPlanes->GetNumberOfItems() : 0;
  if (planes > vtkCurvilinearSliceProgram::MaximumClippingPlanes && !in.WarnedClipping)
  {
    vtkWarningMacro("Only " << vtkCurvilinearSliceProgram::MaximumClippingPlanes << " of " << planes
                            << " clipping planes are honoured.");
    in.WarnedClipping = true;
  }
  this->UpdateTransferTable(renWin, vol, frame);
  if (this->FrameMode() == REFERENCE)
  {
    this->DrawReference(ren, vol, renWin, frame);
  }
  else if (this->PackVertices(frame))
  {
    this->Draw(ren, vol, renWin, frame);
  }
  if (this->FrameMode() == ADAPTIVE && this->FrameTarget() > 0.0)
  {
    glFinish(); // (the frame's time includes its drawing)
    this->AdaptTau(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
}

bool vtkCurvilinearSliceMapper::CollectBlocks(vtkRenderer* ren, vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  std::string error;
  vtkDataObject* textures =
    this->GetNumberOfInputConnections(1) ? this->GetInputDataObject(1, 0) : nullptr;
  if (!in.Geometry.Collect(this->GetInputDataObject(0, 0), textures, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  if (in.Provider && !in.Provider->HoldsBlocks(in.Geometry.Blocks().size(), error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  this->LastBlockCount = static_cast<int>(in.Geometry.Blocks().size());
  // Geometry per block, cached: depends only on the grid, its periodic axes, the mode and the
  // cluster size.
  const int one[3] = { 1, 1, 1 };
  const int* cluster = this->FrameMode() == CLUSTERED ? this->ClusterSize : one;
  vtkDataObject* metaData = in.Provider ? in.Provider->GetTextureMetaData() : nullptr;
  vtkCurvilinearSliceGeometry::AdaptiveView adaptive;
  if (this->FrameMode() == ADAPTIVE)
  {
    adaptive.View = vtkCurvilinearSliceModelToPixels(ren, vol);
    adaptive.Tau = this->FrameTau();
  }
  if (!in.Geometry.Update(this->FrameMode(), cluster, metaData, error, &adaptive))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  this->LastAdaptiveClusters = 0;
  this->LastAdaptiveDeviation = 0.0;
  this->LastTau = this->FrameMode() == ADAPTIVE ? adaptive.Tau : 0.0;
  if (this->FrameMode() == ADAPTIVE)
  {
    for (const auto& blk : in.Geometry.Blocks())
    {
      this->LastAdaptiveClusters += blk.Adaptive.Clusters;
      this->LastAdaptiveDeviation =
        std::max(this->LastAdaptiveDeviation, blk.Adaptive.LargestDeviation);
    }
  }
  return true;
}

bool vtkCurvilinearSliceMapper::UpdateVolumeTexture(vtkOpenGLRenderWindow* renWin, Frame& frame)
{
  vtkInternals& in = *this->Internals;
  auto& blocks = in.Geometry.Blocks();
  // The provider's GPU texture, or the rendered scalar of every block in one atlas.
  this->LastTextureFromGPU = in.Provider != nullptr;
  if (in.Provider)
  {
    frame.Differences = false; // (the provider's texture holds the values alone)
    std::vector<std::array<int, 3>> texels;
    std::string error;
    frame.VolumeTexture =
      in.Provider->RequestBlocks(renWin, blocks.size(), frame.VolumeOrigin, texels, error);
    if (!frame.VolumeTexture)
    {
      vtkErrorMacro(<< error);
      return false;
    }
    in.ProviderDims = { { int(frame.VolumeTexture->GetWidth()),
      int(frame.VolumeTexture->GetHeight()), int(frame.VolumeTexture->GetDepth()) } };
    frame.VolumeAtlas = in.ProviderDims.data();
    for (std::size_t b = 0; b < blocks.size(); ++b)
    {
      std::copy(texels[b].begin(), texels[b].end(), blocks[b].TexDims);
    }
    return true;
  }
  vtkMTimeType dataTime = 0;
  std::vector<vtkCurvilinearTextureAtlas::Block> atlasBlocks(blocks.size());
  for (std::size_t b = 0; b < blocks.size(); ++b)
  {
    auto& blk = blocks[b];
    vtkDataSet* source =
      blk.Texture ? static_cast<vtkDataSet*>(blk.Texture) : static_cast<vtkDataSet*>(blk.Grid);
    int cellFlag = 0;
    vtkDataArray* scalars = vtkCurvilinearTextureAtlas::RenderedScalars(this, source, cellFlag);
    if (!scalars || cellFlag)
    {
      vtkErrorMacro(
        "Nothing to render: no C-Space texture on port 1 and no point scalars on the grid"
        << (blocks.size() > 1 ? " block " + std::to_string(b) : std::string()) << ".");
      return false;
    }
    std::string error;
    if (!blk.TakeTextureDims(error))
    {
      vtkErrorMacro(<< error);
      return false;
    }
    const vtkIdType texels = vtkIdType(blk.TexDims[0]) * blk.TexDims[1] * blk.TexDims[2];
    if (scalars->GetNumberOfTuples() != texels)
    {
      vtkErrorMacro("The rendered array has " << scalars->GetNumberOfTuples() << " values for "
                                              << texels << " texels.");
      return false;
    }
    atlasBlocks[b].Array = scalars;
    std::copy(blk.TexDims, blk.TexDims + 3, atlasBlocks[b].Dims.begin());
    dataTime = std::max({ dataTime, source->GetMTime(), scalars->GetMTime() });
  }
  this->LastTextureFromGPU = this->UseTextureOnGPU(renWin, atlasBlocks[0].Array, frame);
  if (this->LastTextureFromGPU)
  {
    frame.Differences = false;
    return true;
  }
  std::string error;
  if (!in.VolumeAtlas.Update(renWin, atlasBlocks, false, frame.Differences, dataTime, error))
  {
    vtkErrorMacro("The textures need " << error);
    return false;
  }
  frame.VolumeTexture = in.VolumeAtlas.GetTexture();
  frame.VolumeAtlas = in.VolumeAtlas.GetDimensions();
  std::copy(in.VolumeAtlas.GetRange(), in.VolumeAtlas.GetRange() + 2, frame.DataRange);
  for (std::size_t b = 0; b < blocks.size(); ++b)
  {
    frame.VolumeOrigin.push_back({ { 0, 0, in.VolumeAtlas.GetFirstLayer(b) } });
  }
  return true;
}

bool vtkCurvilinearSliceMapper::UseTextureOnGPU(
  vtkOpenGLRenderWindow* renWin, vtkDataArray* rendered, Frame& frame)
{
  // A single texture whose producer keeps its active scalars on the GPU, in this context.
  auto& blocks = this->Internals->Geometry.Blocks();
  vtkImageData* texture = blocks.size() == 1 ? blocks[0].Texture : nullptr;
  if (!texture || rendered != texture->GetPointData()->GetScalars())
  {
    return false;
  }
  auto* provider = vtkCurvilinearTextureProvider::SafeDownCast(
    texture->GetInformation()->Get(vtkCurvilinearTextureProvider::TEXTURE_PROVIDER()));
  vtkTextureObject* tex = provider ? provider->GetTextureOf(texture, renWin) : nullptr;
  if (!tex || int(tex->GetWidth()) != blocks[0].TexDims[0] ||
    int(tex->GetHeight()) != blocks[0].TexDims[1] || int(tex->GetDepth()) != blocks[0].TexDims[2])
  {
    return false;
  }
  frame.VolumeTexture = tex;
  frame.VolumeAtlas = blocks[0].TexDims;
  frame.VolumeOrigin.assign(1, { { 0, 0, 0 } });
  rendered->GetRange(frame.DataRange, 0);
  return true;
}

bool vtkCurvilinearSliceMapper::UpdateNodeTexture(vtkOpenGLRenderWindow* renWin, bool modulation)
{
  // The colour (or modulation) array: node values of every block in an atlas of its own.
  vtkInternals& in = *this->Internals;
  const char* name = modulation ? this->OpacityModulationArrayName : this->ColorArrayName;
  vtkCurvilinearTextureAtlas& atlas = modulation ? in.ModulationAtlas : in.ColorAtlas;
  std::string error;
  if (!atlas.UpdateNodeArray(renWin, in.Geometry.Blocks(), name, error))
  {
    vtkErrorMacro(<< (modulation ? "Opacity modulation: " : "Colour: ") << error);
    return false;
  }
  return true;
}

void vtkCurvilinearSliceMapper::UpdateTransferTable(
  vtkOpenGLRenderWindow* renWin, vtkVolume* vol, Frame& frame)
{
  vtkInternals& in = *this->Internals;
  // Transfer functions: colour (over the colour array's range when colouring by it) and
  // scalar opacity. The opacity is corrected for the slice spacing in the table itself; not
  // for the intensity projections, which classify one value per ray.
  vtkVolumeProperty* prop = vol->GetProperty();
  vtkColorTransferFunction* color = prop->GetRGBTransferFunction(0);
  vtkPiecewiseFunction* opacity = prop->GetScalarOpacity(0);
  const vtkMTimeType time = std::max({ prop->GetMTime(), color->GetMTime(), opacity->GetMTime(),
    in.VolumeAtlas.GetUploadTime(), in.ColorAtlas.GetUploadTime(), this->GetMTime() });
  const double unit = std::max(prop->GetScalarOpacityUnitDistance(0), MinimumUnitDistance);
  const double exponent =
    this->BlendMode == vtkVolumeMapper::COMPOSITE_BLEND ? frame.Spacing / unit : 1.0;
  // The ranges: the functions' own, else the data's.
  auto rangeOf = [](const double fn[2], const double data[2], double out[2])
  {
    const double* r = fn[1] > fn[0] ? fn : data;
    out[0] = r[0];
    out[1] = r[1] > r[0] ? r[1] : r[0] + 1.0;
  };
  double fnRange[2];
  opacity->GetRange(fnRange);
  rangeOf(fnRange, frame.DataRange, frame.ScalarRange);
  std::copy(frame.ScalarRange, frame.ScalarRange + 2, frame.ColorRange);
  if (frame.ColorByArray)
  {
    color->GetRange(fnRange);
    rangeOf(fnRange, in.ColorAtlas.GetRange(), frame.ColorRange);
  }
  in.Transfer.Update(renWin, color, opacity, frame.ScalarRange, frame.ColorRange, exponent, time,
    frame.PreIntegrate);
}

bool vtkCurvilinearSliceMapper::PackVertices(Frame& frame)
{
  using namespace curviflow;
  vtkInternals& in = *this->Internals;
  // Vertices, plane by plane and block by block within a plane: position, texture coordinate
  // in the volume atlas, and (colouring) in the colour atlas.
  // (The colour and modulation atlases hold node arrays of the same blocks: one layout.)
  const bool colorByArray = frame.ColorByArray || frame.Modulate;
  const vtkCurvilinearTextureAtlas& nodeAtlas =
    frame.ColorByArray ? in.ColorAtlas : in.ModulationAtlas;
  const int stride = colorByArray ? ColoredVertexStride : VertexStride;
  const int* atlas = frame.VolumeAtlas;
  const int* colorAtlas = nodeAtlas.GetDimensions();
  const auto& blocks = in.Geometry.Blocks();
  const double* bounds = this->GetBounds();
  for (int a = 0; a < 3; ++a)
  {
    frame.Shift[a] = 0.5 * (bounds[2 * a] + bounds[2 * a + 1]);
  }
  in.Vertices.clear();
  for (std::size_t k = 0; k < frame.Planes.size(); ++k)
  {
    for (std::size_t b = 0; b < blocks.size(); ++b)
    {
      const auto& blk = blocks[b];
      const SliceTriangles& t = blk.Slices[k];
      double scale[3], offset[3], cscale[3], coffset[3];
      const std::array<int, 3>& origin = frame.VolumeOrigin[b];
      const int cz0 = colorByArray ? nodeAtlas.GetFirstLayer(b) : 0;
      for (int a = 0; a < 3; ++a)
      {
        const double s = blk.Dims[a] > 1 ? double(blk.TexDims[a] - 1) / (blk.Dims[a] - 1) : 0.0;
        scale[a] = s / atlas[a];
        offset[a] = (0.5 + origin[a]) / atlas[a];
        cscale[a] = 1.0 / colorAtlas[a];
        coffset[a] = (0.5 + (a == 2 ? cz0 : 0)) / colorAtlas[a];
      }
      for (std::size_t v = 0; v < t.X.size(); ++v)
      {
        for (int a = 0; a < 3; ++a)
        {
          in.Vertices.push_back(static_cast<float>(t.X[v][a] - frame.Shift[a]));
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
    std::chrono::duration<double>(std::chrono::steady_clock::now() - frame.GeometryStart).count();
  frame.Count = static_cast<vtkIdType>(in.Vertices.size() / stride);
  return frame.Count > 0;
}

bool vtkCurvilinearSliceMapper::DrawSlices(
  vtkOpenGLRenderWindow* renWin, vtkShaderProgram* prog, const Frame& frame)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLState* state = renWin->GetState();
  // Maximum / minimum intensity: the slices write the normalised scalar (1 - it for the
  // minimum) and a coverage flag into the floating-point buffer with GL_MAX; the composite
  // pass classifies the extreme value through the transfer functions.
  const int projectionKind = ProjectionKind(this->BlendMode);
  const bool projection = projectionKind != 0;
  const bool accumulate =
    (this->FloatingPointBlending || projection) && in.Compositor.Begin(renWin);
  this->LastFloatingPointBlending = accumulate;
  if (!accumulate && projection)
  {
    vtkErrorMacro("Maximum and minimum intensity projections need the scene in a framebuffer "
                  "object with a depth buffer.");
    return false;
  }
  if (projection)
  {
    state->vtkglBlendEquation(GL_MAX);
  }
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(frame.Count));
  if (projection)
  {
    state->vtkglBlendEquation(GL_FUNC_ADD);
  }
  if (accumulate && !in.Compositor.End(renWin, projectionKind, in.Transfer.GetTexture()))
  {
    vtkErrorMacro("The composite shader did not compile.");
  }
  return true;
}

void vtkCurvilinearSliceMapper::Draw(
  vtkRenderer* ren, vtkVolume* vol, vtkOpenGLRenderWindow* renWin, const Frame& frame)
{
  vtkInternals& in = *this->Internals;
  const bool clipping = this->ClippingPlanes && this->ClippingPlanes->GetNumberOfItems() > 0;
  vtkCurvilinearSliceProgram::Textures textures;
  textures.GradientOpacity = frame.GradientOpacity
    ? in.Transfer.UpdateGradientOpacity(
        renWin, vol->GetProperty()->GetGradientOpacity(0), textures.GradientRange)
    : nullptr;
  const vtkCurvilinearSliceProgram::Variant variant{ this->Cropping != 0, clipping, frame.Shade,
    frame.PreIntegrate, frame.Jitter, frame.ColorByArray, frame.Modulate,
    textures.GradientOpacity != nullptr, !ren->GetActiveCamera()->GetParallelProjection(),
    ProjectionKind(this->BlendMode), frame.Differences };
  vtkShaderProgram* prog = in.Program.Ready(renWin, in.Vertices, variant);
  if (!prog)
  {
    vtkErrorMacro("The slice shader did not compile.");
    return;
  }
  in.Program.SetUniforms(prog, ren, vol, frame.Shift, this->CroppingRegionPlanes,
    this->Cropping ? this->CroppingRegionFlags : AllCroppingRegions, this->ClippingPlanes);
  textures.Volume = frame.VolumeTexture;
  textures.Transfer = in.Transfer.GetTexture();
  textures.Color = frame.ColorByArray ? in.ColorAtlas.GetTexture() : nullptr;
  textures.Modulation = frame.Modulate ? in.ModulationAtlas.GetTexture() : nullptr;
  if (frame.Modulate)
  {
    const double* r = this->OpacityModulationRange;
    const double* data = in.ModulationAtlas.GetRange();
    std::copy(r[1] > r[0] ? r : data, (r[1] > r[0] ? r : data) + 2, textures.ModulationRange);
  }
  if (frame.Shade)
  {
    in.Program.SetLighting(prog, ren, vol);
  }
  if (frame.PreIntegrate || frame.Jitter)
  {
    const double normal[3] = { frame.Normal.x, frame.Normal.y, frame.Normal.z };
    in.Program.SetSlabs(
      prog, normal, frame.Spacing, frame.VolumeAtlas, in.Geometry.TexelDims(), frame.VolumeOrigin);
    textures.PreIntegrated = frame.PreIntegrate ? in.Transfer.GetPreIntegratedTexture() : nullptr;
  }
  for (int a = 0;
       a < 3 && (frame.Shade || frame.PreIntegrate || frame.Jitter || frame.GradientOpacity); ++a)
  {
    textures.Basis[a] = in.Shading.GetTexture(a);
  }
  // The volume property's interpolation: nearest, or linear (also for cubic).
  textures.Nearest = vol->GetProperty()->GetInterpolationType() == VTK_NEAREST_INTERPOLATION;
  std::copy(frame.ScalarRange, frame.ScalarRange + 2, textures.ScalarRange);
  std::copy(frame.ColorRange, frame.ColorRange + 2, textures.ColorRange);
  in.Program.Bind(prog, textures);
  bool drawn = false;
  {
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
    drawn = this->DrawSlices(renWin, prog, frame);
  }
  in.Program.Unbind(textures);
  if (drawn)
  {
    this->LastTriangleCount = frame.Count / 3;
    this->UpdateProgress(1.0);
  }
}

void vtkCurvilinearSliceMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  vtkInternals& in = *this->Internals;
  in.VolumeAtlas.ReleaseGraphicsResources(window);
  in.ColorAtlas.ReleaseGraphicsResources(window);
  in.ModulationAtlas.ReleaseGraphicsResources(window);
  in.Transfer.ReleaseGraphicsResources(window);
  in.Compositor.ReleaseGraphicsResources(window);
  in.Program.ReleaseGraphicsResources(window);
  in.Shading.ReleaseGraphicsResources(window);
  in.Geometry.Clear();
  in.Vertices.clear();
  in.Vertices.shrink_to_fit();
  // VTK's contract: the provider hears that @p window's context goes away too (it releases
  // only what lives there).
  if (in.Provider && window)
  {
    in.Provider->ReleaseGraphicsResources(window);
  }
}

void vtkCurvilinearSliceMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* modes[] = { "PerCell", "Clustered", "BoundarySubdivision", "Reference", "Adaptive" };
  os << indent << "Mode: " << modes[this->Mode] << "\n";
  os << indent << "ClusterSize: " << this->ClusterSize[0] << " " << this->ClusterSize[1] << " "
     << this->ClusterSize[2] << "\n";
  os << indent << "Tau: " << this->Tau << "\n";
  os << indent << "FrameTimeTarget: " << this->FrameTimeTarget << "\n";
  os << indent << "InteractiveLevelOfDetail: " << this->InteractiveLevelOfDetail << "\n";
  os << indent << "LastInteractive: " << this->LastInteractive << "\n";
  os << indent << "InteractiveTau: " << this->InteractiveTau
     << ", InteractiveSpacing: " << this->InteractiveSpacing
     << ", InteractivePlain: " << this->InteractivePlain << "\n";
  os << indent << "LastPlain: " << this->LastPlain << "\n";
  os << indent << "SubdivisionDepth: " << this->SubdivisionDepth << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "SliceCountFromTexture: " << this->SliceCountFromTexture << "\n";
  os << indent << "LastSlicesFromTexture: " << this->LastSlicesFromTexture << "\n";
  os << indent << "MaximumNumberOfPlanes: " << this->MaximumNumberOfPlanes << "\n";
  os << indent << "ColorArrayName: " << (this->ColorArrayName ? this->ColorArrayName : "(none)")
     << "\n";
  os << indent << "OpacityModulationArrayName: "
     << (this->OpacityModulationArrayName ? this->OpacityModulationArrayName : "(none)") << "\n";
  os << indent << "OpacityModulationRange: " << this->OpacityModulationRange[0] << " "
     << this->OpacityModulationRange[1] << "\n";
  os << indent << "TextureProvider: " << this->Internals->Provider.GetPointer() << "\n";
  os << indent << "FloatingPointBlending: " << this->FloatingPointBlending << "\n";
  os << indent << "PreIntegration: " << this->PreIntegration << "\n";
  os << indent << "UseJittering: " << this->UseJittering << "\n";
  os << indent << "LastFloatingPointBlending: " << this->LastFloatingPointBlending << "\n";
  os << indent << "LastTriangleCount: " << this->LastTriangleCount << "\n";
  os << indent << "LastReferenceSamples: " << this->LastReferenceSamples << "\n";
  os << indent << "LastAdaptiveClusters: " << this->LastAdaptiveClusters << "\n";
  os << indent << "LastAdaptiveDeviation: " << this->LastAdaptiveDeviation << "\n";
  os << indent << "LastTau: " << this->LastTau << "\n";
  os << indent << "LastFrameTime: " << this->LastFrameTime << "\n";
  os << indent << "LastPlaneCount: " << this->LastPlaneCount << "\n";
  os << indent << "LastBlockCount: " << this->LastBlockCount << "\n";
  os << indent << "LastGeometryTime: " << this->LastGeometryTime << "\n";
  os << indent << "LastDroppedLoops: " << this->LastDroppedLoops << "\n";
  os << indent << "LastFailedFills: " << this->LastFailedFills << "\n";
  os << indent << "MaximumSliceTriangles: " << this->MaximumSliceTriangles << "\n";
  os << indent << "FrustumCulling: " << this->FrustumCulling << "\n";
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "LastCulledCells: " << this->LastCulledCells << "\n";
  os << indent << "LastSkippedCells: " << this->LastSkippedCells << "\n";
  os << indent << "LastShallowSlices: " << this->LastShallowSlices << "\n";
  os << indent << "LastTextureFromGPU: " << this->LastTextureFromGPU << "\n";
}
