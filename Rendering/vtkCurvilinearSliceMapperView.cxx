// SPDX-License-Identifier: BSD-3-Clause
// vtkCurvilinearSliceMapper and the view: the slicing planes over the visible depth range, the
// cells each frame leaves out (frustum culling, empty-space skipping; SliceCullingKernel.h),
// and the slices of the rest.
#include "vtkCurvilinearSliceMapper.h"

#include "vtkCurvilinearSliceMapperFrame.h"
#include "vtkCurvilinearSliceMapperInternals.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderer.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

namespace
{
/// Planes per depth range when SampleDistance is not set.
constexpr double DefaultPlanesPerDepthRange = 256.0;
/// Cell flags of vtkCurvilinearSliceGeometry::Block::Skip.
constexpr std::uint8_t Culled = 1, Skipped = 2;
/// Slabs beyond its slice that a fragment's samples may reach (pre-integration's back
/// sample, a jittered sample), with room for oblique rays.
constexpr double SampleSlabs = 2.0;
/// SliceCountFromTexture: samples per texel along the view.
constexpr double SamplesPerTexel = 2.0;
/// A margin beyond this many texels (degenerate cells) covers any texture.
constexpr double MaximumMarginTexels = 1 << 20;

/// The camera's frustum planes (inward normals) in the volume's model coordinates.
std::vector<std::array<double, 4>> ModelFrustum(vtkRenderer* ren, vtkVolume* vol)
{
  double world[24];
  ren->GetActiveCamera()->GetFrustumPlanes(ren->GetTiledAspectRatio(), world);
  vtkMatrix4x4* m = vol->GetMatrix(); // world = m model
  std::vector<std::array<double, 4>> planes(6);
  for (int p = 0; p < 6; ++p)
  {
    const double* w = world + 4 * p;
    for (int c = 0; c < 3; ++c)
    {
      planes[p][c] =
        w[0] * m->GetElement(0, c) + w[1] * m->GetElement(1, c) + w[2] * m->GetElement(2, c);
    }
    planes[p][3] =
      w[0] * m->GetElement(0, 3) + w[1] * m->GetElement(1, 3) + w[2] * m->GetElement(2, 3) + w[3];
  }
  return planes;
}

/// The points of @p f as (x, y) pairs.
std::vector<std::pair<double, double>> FunctionPoints(vtkPiecewiseFunction* f)
{
  std::vector<std::pair<double, double>> points;
  for (int p = 0; f && p < f->GetSize(); ++p)
  {
    double node[4];
    f->GetNodeValue(p, node);
    points.emplace_back(node[0], node[1]);
  }
  return points;
}
}

curviflow::ScreenProjection vtkCurvilinearSliceModelToPixels(vtkRenderer* ren, vtkVolume* vol)
{
  vtkNew<vtkMatrix4x4> clip;
  vtkMatrix4x4::Multiply4x4(ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
                              ren->GetTiledAspectRatio(), -1, 1),
    vol->GetMatrix(), clip);
  curviflow::ScreenProjection view;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      view.ModelToClip[c][r] = clip->GetElement(r, c); // (GLM: column, row)
    }
  }
  const int* size = ren->GetSize();
  view.Width = std::max(size[0], 1);
  view.Height = std::max(size[1], 1);
  return view;
}

bool vtkCurvilinearSliceMapper::PlaneRange(vtkRenderer* ren, vtkVolume* vol, Frame& frame)
{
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
  double lo, hi;
  in.Geometry.DepthRange(n, lo, hi);
  // Only the visible depth range: between the camera's near and far clipping planes (points
  // on the view axis at those distances, taken into model coordinates, give their offsets).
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
  frame.Normal = n;
  frame.Spacing =
    this->SampleDistance > 0.0 ? this->SampleDistance : (hi - lo) / DefaultPlanesPerDepthRange;
  if (!(frame.Spacing > 0.0))
  {
    return false;
  }
  this->LastSlicesFromTexture = false;
  if (this->SampleDistance <= 0.0 && this->SliceCountFromTexture)
  {
    // (Planes n.x = d lie |n| units of d apart per model length along n.)
    const double direction[3] = { n.x, n.y, n.z };
    const double texelSpacing =
      glm::length(n) / (SamplesPerTexel * this->MostTexelsPerDepth(direction));
    this->LastSlicesFromTexture = texelSpacing > frame.Spacing;
    frame.Spacing = std::max(frame.Spacing, texelSpacing);
  }
  if (this->LastInteractive)
  {
    frame.Spacing *= this->InteractiveSpacing; // (the level of detail's sampling)
  }
  if (std::isfinite(clip[0]) && std::isfinite(clip[1]) && len > 0.0)
  {
    lo = std::max(lo, std::min(clip[0], clip[1]));
    hi = std::min(hi, std::max(clip[0], clip[1]));
  }
  frame.Lo = lo;
  frame.Hi = hi;
  return hi > lo; // false: the grid lies outside the clipping range
}

bool vtkCurvilinearSliceMapper::SlicePlanes(vtkRenderer* ren, vtkVolume* vol, Frame& frame)
{
  vtkInternals& in = *this->Internals;
  if (!this->PlaneRange(ren, vol, frame))
  {
    return false;
  }
  // At most MaximumNumberOfPlanes slices: a tiny SampleDistance widens to fit, one beyond the
  // depth is one slice (the opacity correction follows the spacing actually used).
  const double lo = frame.Lo, hi = frame.Hi;
  if ((hi - lo) / frame.Spacing > this->MaximumNumberOfPlanes)
  {
    const double wider = (hi - lo) / this->MaximumNumberOfPlanes;
    if (wider != in.WarnedSpacing)
    {
      vtkWarningMacro("A sample distance of "
        << frame.Spacing << " needs more than " << this->MaximumNumberOfPlanes
        << " slices (MaximumNumberOfPlanes); using " << wider << ".");
      in.WarnedSpacing = wider;
    }
    frame.Spacing = wider;
  }
  frame.Spacing = std::min(frame.Spacing, hi - lo);
  frame.GeometryStart = std::chrono::steady_clock::now();
  for (double d = hi - 0.5 * frame.Spacing; d > lo; d -= frame.Spacing)
  {
    frame.Planes.push_back(d); // farthest first
  }
  this->LastPlaneCount = static_cast<int>(frame.Planes.size());
  if (this->FrameMode() == REFERENCE)
  {
    return true; // (rays, not slices)
  }
  this->CullCells(ren, vol, frame);
  const double blocks = static_cast<double>(in.Geometry.Blocks().size());
  const std::size_t planeTriangles = std::size_t(std::max<vtkIdType>(
    1, this->MaximumSliceTriangles / std::max<vtkIdType>(1, vtkIdType(frame.Planes.size()))));
  const curviflow::BoundarySliceStatistics stats =
    in.Geometry.Slice(frame.Normal, frame.Planes, this->SubdivisionDepth, planeTriangles,
      [&](std::size_t b) { this->UpdateProgress(0.5 * (b + 1) / blocks); });
  this->LastDroppedLoops = static_cast<vtkIdType>(stats.DroppedLoops);
  this->LastFailedFills = static_cast<vtkIdType>(stats.FailedFills);
  this->LastShallowSlices = static_cast<vtkIdType>(stats.ShallowPlanes);
  if (stats.ShallowPlanes && stats.ShallowPlanes != in.WarnedShallow)
  {
    vtkWarningMacro("Boundary subdivision: " << stats.ShallowPlanes << " of " << frame.Planes.size()
                                             << " slices were refined less than SubdivisionDepth "
                                             << this->SubdivisionDepth
                                             << " times: more would exceed MaximumSliceTriangles ("
                                             << this->MaximumSliceTriangles << " per frame).");
    in.WarnedShallow = stats.ShallowPlanes;
  }
  if ((stats.DroppedLoops && stats.DroppedLoops != in.WarnedDropped) ||
    (stats.FailedFills && stats.FailedFills != in.WarnedFailed))
  {
    vtkWarningMacro("Boundary subdivision: "
      << stats.DroppedLoops << " contour loops could not be closed (open boundary) and "
      << stats.FailedFills
      << " slices could not be filled exactly (folded boundary); the picture may miss parts "
         "of those slices (PER_CELL slices every cell).");
    in.WarnedDropped = stats.DroppedLoops;
    in.WarnedFailed = stats.FailedFills;
  }
  return true;
}

void vtkCurvilinearSliceMapper::CullCells(vtkRenderer* ren, vtkVolume* vol, const Frame& frame)
{
  vtkInternals& in = *this->Internals;
  auto& blocks = in.Geometry.Blocks();
  this->LastCulledCells = this->LastSkippedCells = 0;
  // Skipping needs the values drawn (not an animation's, on the GPU) and composite blending.
  const bool skip =
    this->EmptySpaceSkipping && !in.Provider && this->BlendMode == vtkVolumeMapper::COMPOSITE_BLEND;
  const std::vector<std::array<double, 4>> frustum =
    this->FrustumCulling ? ModelFrustum(ren, vol) : std::vector<std::array<double, 4>>();
  vtkPiecewiseFunction* opacity = vol->GetProperty()->GetScalarOpacity(0);
  const std::vector<std::pair<double, double>> points = FunctionPoints(opacity);
  const bool clamping = opacity && opacity->GetClamping();
  // The transfer table samples the function at TableSize values over its range (the data's
  // where the function has none) and interpolates between them: a value range is empty when
  // the function is zero from the entry at or below its low end to the one at or above its
  // high end.
  double lo = frame.DataRange[0], hi = frame.DataRange[1];
  double fn[2] = { 0.0, 0.0 };
  if (opacity)
  {
    opacity->GetRange(fn);
  }
  if (fn[1] > fn[0])
  {
    lo = fn[0];
    hi = fn[1];
  }
  hi = hi > lo ? hi : lo + 1.0;
  const double entry = (hi - lo) / (vtkCurvilinearTransferTable::TableSize - 1);
  auto empty = [&](double min, double max)
  {
    const double e0 = std::floor((std::min(std::max(min, lo), hi) - lo) / entry);
    const double e1 = std::ceil((std::min(std::max(max, lo), hi) - lo) / entry);
    return min <= max && curviflow::ZeroOver(points, clamping, lo + e0 * entry, lo + e1 * entry);
  };
  const bool beyond = this->PreIntegration || this->UseJittering;
  const double slab = SampleSlabs * frame.Spacing / std::max(glm::length(frame.Normal), 1e-300);
  in.Bricks.resize(blocks.size());
  in.BrickSources.resize(blocks.size(), { nullptr, 0 });
  for (std::size_t b = 0; b < blocks.size(); ++b)
  {
    auto& blk = blocks[b];
    blk.Skip.assign(blk.Hexahedra.size(), 0);
    vtkDataArray* values = nullptr;
    if (skip && !blk.Hexahedra.empty())
    {
      int cellFlag = 0;
      vtkDataSet* source =
        blk.Texture ? static_cast<vtkDataSet*>(blk.Texture) : static_cast<vtkDataSet*>(blk.Grid);
      values = vtkCurvilinearTextureAtlas::RenderedScalars(this, source, cellFlag);
      const std::array<int, 3> dims{ { blk.TexDims[0], blk.TexDims[1], blk.TexDims[2] } };
      const vtkIdType n = vtkIdType(dims[0]) * dims[1] * dims[2];
      values = values && !cellFlag && values->GetNumberOfTuples() == n ? values : nullptr;
      if (values && in.BrickSources[b] != std::make_pair(values, values->GetMTime()))
      {
        std::vector<float> v(static_cast<std::size_t>(n));
        for (vtkIdType t = 0; t < n; ++t)
        {
          v[t] = static_cast<float>(values->GetComponent(t, 0));
        }
        in.Bricks[b].Build(v.data(), dims);
        in.BrickSources[b] = { values, values->GetMTime() };
      }
    }
    if (frustum.empty() && !values)
    {
      continue;
    }
    const std::array<int, 3> nodes{ { blk.Dims[0], blk.Dims[1], blk.Dims[2] } };
    const std::array<int, 3> texels{ { blk.TexDims[0], blk.TexDims[1], blk.TexDims[2] } };
    vtkSMPTools::For(0, static_cast<vtkIdType>(blk.Hexahedra.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType h = begin; h < end; ++h)
        {
          const curviflow::Hexahedron& hex = blk.Hexahedra[h];
          if (!frustum.empty() && curviflow::OutsidePlanes(hex, frustum))
          {
            blk.Skip[h] = Culled;
            continue;
          }
          if (!values)
          {
            continue;
          }
          const double reach = beyond ? slab * curviflow::TexelsPerLength(hex, nodes, texels) : 0.0;
          const int margin = 1 + int(std::ceil(std::min(reach, MaximumMarginTexels)));
          std::array<int, 3> lo, hi;
          curviflow::TexelBox(hex, nodes, texels, margin, lo, hi);
          double min, max;
          in.Bricks[b].Range(lo, hi, min, max);
          if (empty(min, max))
          {
            blk.Skip[h] = Skipped;
          }
        }
      });
    for (const std::uint8_t f : blk.Skip)
    {
      this->LastCulledCells += f == Culled ? 1 : 0;
      this->LastSkippedCells += f == Skipped ? 1 : 0;
    }
  }
}

double vtkCurvilinearSliceMapper::MostTexelsPerDepth(const double direction[3]) const
{
  const glm::dvec3 n = glm::normalize(glm::dvec3(direction[0], direction[1], direction[2]));
  double most = 0.0;
  for (const auto& blk : this->Internals->Geometry.Blocks())
  {
    if (blk.Hexahedra.empty())
    {
      return std::numeric_limits<double>::infinity(); // (boundary subdivision: no cells)
    }
    const std::array<int, 3> nodes = { { blk.Dims[0], blk.Dims[1], blk.Dims[2] } };
    const std::array<int, 3> texels = { { blk.TexDims[0], blk.TexDims[1], blk.TexDims[2] } };
    vtkSMPThreadLocal<double> local(0.0);
    vtkSMPTools::For(0, static_cast<vtkIdType>(blk.Hexahedra.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        double& m = local.Local();
        for (vtkIdType h = begin; h < end; ++h)
        {
          m = std::max(m, curviflow::TexelsPerDepth(blk.Hexahedra[h], n, nodes, texels));
        }
      });
    for (const double m : local)
    {
      most = std::max(most, m);
    }
  }
  return most;
}
