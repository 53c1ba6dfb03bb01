// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearSliceGeometry
 * @brief   internal helper of vtkCurvilinearSliceMapper: the grid blocks, their cached slicing
 *          geometry, and the slices of one frame
 *
 * Collect() takes the mapper's inputs apart into blocks (a vtkStructuredGrid, or every
 * non-empty leaf of a composite, each with its C-Space image where one is given).
 * Update() (re)builds what depends only on a block's points, its periodic axes, the mode and
 * the cluster size (ADAPTIVE: also the view and τ, for which only the clusters are chosen
 * again): the hexahedra to cut (PER_CELL, CLUSTERED; hidden cells left out) or the
 * boundary slicer (BOUNDARY_SUBDIVISION). A block's periodic axes are those recorded in its
 * texture's field data ("PeriodicAxes": the resample's choice, a user's override included);
 * where no texture records them, they are detected from the points with the resample's default
 * tolerance. Slice() cuts every block by the frame's planes.
 */
#ifndef vtkCurvilinearSliceGeometry_h
#define vtkCurvilinearSliceGeometry_h

#include "AdaptiveClusterKernel.h" // for ScreenProjection, AdaptiveStatistics
#include "BoundarySliceKernel.h"   // for BoundarySlicer, BoundarySliceStatistics
#include "SliceGeometryKernel.h"   // for Hexahedron, SliceTriangles
#include "vtkType.h"               // for vtkMTimeType

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

class vtkDataObject;
class vtkImageData;
class vtkStructuredGrid;

class vtkCurvilinearSliceGeometry
{
public:
  /// Relative tolerance of periodicity detection where no texture records the axes (the
  /// resample's default PeriodicTolerance).
  static constexpr double PeriodicTolerance = 1e-6;

  /// One grid block with its cached slicing geometry and its place in the texture atlases.
  struct Block
  {
    vtkStructuredGrid* Grid = nullptr;
    vtkImageData* Texture = nullptr;
    int Dims[3] = { 0, 0, 0 };
    std::vector<double> Points;
    double Period[3] = { 0, 0, 0 }; ///< node units along periodic axes, else 0
    vtkMTimeType GeometryTime = 0;
    int GeometryMode = -1;
    int GeometryCluster[3] = { 0, 0, 0 };
    /// ADAPTIVE: the view and τ the clusters were chosen for, and what the choice found.
    curviflow::ScreenProjection GeometryView;
    double GeometryTau = 0.0;
    curviflow::AdaptiveStatistics Adaptive;
    std::vector<curviflow::Hexahedron> Hexahedra;
    std::vector<std::uint8_t> Hidden; ///< per cell, nonzero: blanked or ghost (empty: none)
    std::unique_ptr<curviflow::BoundarySlicer> Boundary;
    int TexDims[3] = { 1, 1, 1 };
    std::vector<curviflow::SliceTriangles> Slices; ///< one per plane of the frame
    /// Per hexahedron, 1 when this frame leaves it out (culled or skipped); empty: none.
    std::vector<std::uint8_t> Skip;

    curviflow::StructuredGrid Kernel() const;
    /// TexDims from the texture (the grid's nodes without one); false, with @p error, when
    /// the texture does not cover the grid's index space (flat along other axes).
    bool TakeTextureDims(std::string& error);
  };

  /// The blocks of @p grids (with the images of @p textures, which may be nullptr). False,
  /// with @p error, for anything but structured grids and images that match them.
  bool Collect(vtkDataObject* grids, vtkDataObject* textures, std::string& error);

  /// ADAPTIVE mode's request: the view the clusters are chosen for, and τ in pixels.
  struct AdaptiveView
  {
    curviflow::ScreenProjection View;
    double Tau = 1.0;
  };

  /**
   * Rebuild what changed for @p mode (the mapper's ModeType) and @p cluster (ADAPTIVE:
   * @p adaptive's view and τ; the clusters are chosen again when either changes). @p metaData:
   * the data whose field data records the periodic axes where a block has no texture of its
   * own (the texture provider's), or nullptr.
   */
  bool Update(int mode, const int cluster[3], vtkDataObject* metaData, std::string& error,
    const AdaptiveView* adaptive = nullptr);

  /// Bounds of all non-empty blocks of @p data (a data set or a composite); uninitialized
  /// (vtkMath::UninitializeBounds) when there are none.
  static void Bounds(vtkDataObject* data, double bounds[6]);

  /// Depth range n.x over all blocks.
  void DepthRange(const glm::dvec3& n, double& lo, double& hi) const;

  /// Cut every block by planes n.x = planes[k] into Block::Slices; @p progress(b) after block
  /// b. A boundary-subdivided plane of a block refines to at most @p planeTriangles
  /// triangles. Returns the boundary subdivision's statistics, summed over the blocks.
  template <typename Progress>
  curviflow::BoundarySliceStatistics Slice(const glm::dvec3& n, const std::vector<double>& planes,
    int subdivisionDepth, std::size_t planeTriangles, Progress&& progress);

  /// Each block's TexDims.
  std::vector<std::array<int, 3>> TexelDims() const;
  std::vector<Block>& Blocks() { return this->List; }
  const std::vector<Block>& Blocks() const { return this->List; }

  void Clear() { this->List.clear(); }

private:
  bool UpdateBlock(Block& blk, int mode, const int cluster[3], vtkDataObject* metaData,
    std::string& error, const AdaptiveView* adaptive);
  /// ADAPTIVE: @p blk's clusters for @p adaptive's view and τ (its points and Hidden current).
  static void ChooseClusters(Block& blk, const AdaptiveView& adaptive);
  curviflow::BoundarySliceStatistics SliceBlock(Block& blk, const glm::dvec3& n,
    const std::vector<double>& planes, int subdivisionDepth, std::size_t planeTriangles);

  std::vector<Block> List;
};

template <typename Progress>
curviflow::BoundarySliceStatistics vtkCurvilinearSliceGeometry::Slice(const glm::dvec3& n,
  const std::vector<double>& planes, int subdivisionDepth, std::size_t planeTriangles,
  Progress&& progress)
{
  curviflow::BoundarySliceStatistics total;
  for (std::size_t b = 0; b < this->List.size(); ++b)
  {
    total += this->SliceBlock(this->List[b], n, planes, subdivisionDepth, planeTriangles);
    progress(b);
  }
  return total;
}

#endif
