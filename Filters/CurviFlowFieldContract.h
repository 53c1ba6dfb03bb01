// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowFieldContract.h
 * @brief The names of the arrays that the stages hand on, and the one conversion of a C-Space
 * image into the advection field.
 *
 * vtkCToCSpaceResample writes these arrays, vtkTextureAdvection, vtkCSpacePathAccuracy, the
 * slice mapper, the examples and the benchmarks read them; every reader goes through this
 * header, so a name or a rule changes in one place.
 */
#ifndef CurviFlowFieldContract_h
#define CurviFlowFieldContract_h

#include "CurviFlowFiltersModule.h" // for export macro
#include "TextureAdvectionKernel.h" // for AdvectionField
#include "vtkSmartPointer.h"        // for OwnCopy

#include <cmath>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataObject;
class vtkDataSet;
class vtkImageData;
class vtkStructuredGrid;

class vtkInformationVector;

namespace curviflow
{
namespace names
{
///@{
/// Point arrays of the C-Space image.
constexpr const char* CSpaceVelocity = "CSpaceVelocity";
constexpr const char* JacobianDeterminant = "JacobianDeterminant";
constexpr const char* ReciprocalCondition = "ReciprocalCondition";
constexpr const char* ValidMask = "ValidMask";
constexpr const char* QualityFlags = "QualityFlags";
///@}
///@{
/// Field data of the C-Space image (and of the advected texture, which keeps them).
constexpr const char* PeriodicAxes = "PeriodicAxes";
constexpr const char* GridDimensions = "GridDimensions";
constexpr const char* TextureVelocityScale = "TextureVelocityScale";
constexpr const char* GridOrientation = "GridOrientation";
///@}
///@{
/// Counts in the field data of the C-Space image (one value each).
constexpr const char* RegularisedNodes = "RegularisedNodes";
constexpr const char* BlankedNodes = "BlankedNodes";
constexpr const char* SanitisedNodes = "SanitisedNodes";
constexpr const char* DegenerateCells = "DegenerateCells";
constexpr const char* FoldedCells = "FoldedCells";
constexpr const char* HiddenCells = "HiddenCells";
///@}
///@{
/// Field data of the multiblock C-Space output: the block-to-block interfaces found from the
/// geometry (BlockConnectivityKernel), "BlockInterfaces" with one tuple of 22 named integers
/// per interface (BlockA, FaceA, BlockB, FaceB, RangeA[6], RangeB[6], Transform[3],
/// OriginB[3]; blocks are the non-empty leaves in traversal order, faces 0..5 imin..kmax), and
/// the counts "InterfaceNodes", "UnmatchedBlockFaces" and "RejectedBlockContacts".
constexpr const char* BlockInterfaces = "BlockInterfaces";
constexpr const char* InterfaceNodes = "InterfaceNodes";
constexpr const char* UnmatchedBlockFaces = "UnmatchedBlockFaces";
constexpr const char* RejectedBlockContacts = "RejectedBlockContacts";
/// Overlapping (Chimera) blocks (ChimeraDonorKernel): "ChimeraDonors", one tuple of 6
/// doubles per fringe node with a donor (Block, Node, Donor, XiI, XiJ, XiK: the donor block's
/// C-Space coordinate in node units), and the counts "ChimeraFringeNodes" and
/// "ChimeraOrphans" (fringe nodes without a donor cell).
constexpr const char* ChimeraDonors = "ChimeraDonors";
constexpr const char* ChimeraFringeNodes = "ChimeraFringeNodes";
constexpr const char* ChimeraOrphans = "ChimeraOrphans";
/// Field data of vtkTextureAdvection's multi-block output: the ghost layers of its halo
/// exchange (texels deep, 0 when the blocks were advected alone).
constexpr const char* HaloWidth = "HaloWidth";
///@}
///@{
/// Arrays of the advected texture: the point scalars "AdvectedTexture", and the field data
/// "AdvectionBackend" ("CPU" or "GPU") and, after P-Space seeding, "SeedCSpaceCoordinates"
/// (3 per seed, -1 -1 -1 when outside), "SeedsLocated" and "SeedsOutside".
constexpr const char* Texture = "AdvectedTexture";
constexpr const char* AdvectionBackend = "AdvectionBackend";
constexpr const char* SeedCSpaceCoordinates = "SeedCSpaceCoordinates";
constexpr const char* SeedsLocated = "SeedsLocated";
constexpr const char* SeedsOutside = "SeedsOutside";
///@}
}

/// An advection field with the storage its pointers refer to (move it, do not copy it).
struct CURVIFLOWFILTERS_EXPORT ImageAdvectionField
{
  AdvectionField Field;
  std::vector<float> Velocity;     ///< 3 per texel
  std::vector<std::uint8_t> Valid; ///< empty when the image has no ValidMask
  /// The largest speed of a texel in texels per time unit (max over axes of |u_a| T_a).
  double MaximumTexelSpeed = 0.0;

  ImageAdvectionField() = default;
  ImageAdvectionField(const ImageAdvectionField&) = delete;
  ImageAdvectionField& operator=(const ImageAdvectionField&) = delete;
  ImageAdvectionField(ImageAdvectionField&& other) noexcept;
  ImageAdvectionField& operator=(ImageAdvectionField&& other) noexcept;
};

/**
 * The advection field of a C-Space image: the velocity is "CSpaceVelocity", else the active
 * vectors (3 components, one tuple per texel, every value finite); the validity is "ValidMask"
 * (one value per texel, 0 = hole) when present; the periodic axes are PeriodicAxes(). False,
 * with @p error saying why, for anything else.
 */
CURVIFLOWFILTERS_EXPORT bool AdvectionFieldFromImage(
  vtkImageData* image, ImageAdvectionField& field, std::string& error);

/**
 * The structured grids of @p data: itself, or the leaves of a vtkMultiBlockDataSet in
 * traversal order (empty nodes skipped). False, with @p error naming the block, when a leaf is
 * not a vtkStructuredGrid (or @p data is neither).
 */
CURVIFLOWFILTERS_EXPORT bool StructuredLeaves(
  vtkDataObject* data, std::vector<vtkStructuredGrid*>& grids, std::string& error);

/**
 * Why the grids cannot be advected and sliced as a volume ("" when they can): a grid of one node
 * along an axis (2D: the slices need cells with volume), or the first grid without the point
 * vectors @p vectors ("": its active vectors).
 */
CURVIFLOWFILTERS_EXPORT std::string VolumeGridProblem(
  const std::vector<vtkStructuredGrid*>& grids, const std::string& vectors);

/**
 * Requests the whole extent of every connected input on ports 0 .. @p ports - 1 (the
 * RequestUpdateExtent of the stages whose inputs differ in extent: C-Space images, P-Space
 * grids, textures).
 */
CURVIFLOWFILTERS_EXPORT void RequestWholeExtents(vtkInformationVector** inputs, int ports);

/**
 * Executes the upstream of @p algorithm's input 0 for @p time (its output's UPDATE_TIME_STEP)
 * and returns that output, nullptr when it fails: how a stage that needs several stored steps
 * in one request reads those besides the request's own (a failure ends the request, where
 * VTK's CONTINUE_EXECUTING loop would repeat it forever).
 */
CURVIFLOWFILTERS_EXPORT vtkDataObject* UpstreamAt(vtkAlgorithm* algorithm, double time);

/// The slack of comparisons between the stored times @p times: 1e-9 of their span (at least
/// 1e-9; 0 for none).
CURVIFLOWFILTERS_EXPORT double TimeSlack(const std::vector<double>& times);

/// A copy of @p data of its own (a new object and tree, the leaves' arrays shared; nullptr for
/// nullptr): what a stage keeps of an upstream output that the next execution refills.
CURVIFLOWFILTERS_EXPORT vtkSmartPointer<vtkDataObject> OwnCopy(vtkDataObject* data);

/// @p data itself when it is not a vtkDataObjectTree (nothing for nullptr), else its
/// non-empty leaves in traversal order (the block order of the multi-block outputs); with
/// @p keepEmpty, the empty leaves too (as nullptr), so that a position names the same block
/// in every tree of one structure.
CURVIFLOWFILTERS_EXPORT std::vector<vtkDataObject*> LeavesOf(
  vtkDataObject* data, bool keepEmpty = false);

/**
 * Calls @p visit(leaf, index) on every leaf data set of @p output in LeavesOf's order: @p output
 * itself when it is a vtkDataSet, else a shallow copy put in each leaf's place first (a
 * composite's leaves after ShallowCopy are the input's objects), so that arrays added to them
 * stay in @p output. False as soon as @p visit returns false.
 */
CURVIFLOWFILTERS_EXPORT bool ForEachLeafCopy(
  vtkDataObject* output, const std::function<bool(vtkDataSet*, std::size_t)>& visit);

/// A floating-point property of a VTK class, by name, for FirstNonFinite.
struct NamedValue
{
  const char* Name;
  double Value;
};

/**
 * The name of the first of @p values that is not finite, or nullptr: VTK's clamp macros let
 * NaN through, so every class checks its floating-point properties before it uses them.
 */
inline const char* FirstNonFinite(std::initializer_list<NamedValue> values)
{
  for (const NamedValue& v : values)
  {
    if (!std::isfinite(v.Value))
      return v.Name;
  }
  return nullptr;
}

/// The seed-region value (vtkTextureAdvection's SeedRegionArrayName) of texels that are dyed
/// whole; other positive values take sparse noise spots.
constexpr float DenseSeedValue = 2.0f;
/// The quantile of the texel speeds that scales the automatic time step.
constexpr double RobustSpeedQuantile = 0.95;
/// The QualityFlags bit of a regularised node (a singular point of the grid map).
constexpr int RegularisedNodeFlag = 2;

/**
 * The speed (texels per time unit) that sets the automatic time step of @p image's field: the
 * RobustSpeedQuantile of the valid texels' speeds, leaving out texels flagged regularised in
 * "QualityFlags" (when the image has it), so that a singular line cannot set it; the fastest
 * texel where that quantile is 0; 0 for a zero field.
 */
CURVIFLOWFILTERS_EXPORT double RobustTexelSpeed(
  vtkImageData* image, const ImageAdvectionField& field);

/**
 * The periodic axes recorded in @p data's field data ("PeriodicAxes", 3 values, non-zero =
 * periodic), an axis counting only where @p dims (nodes or texels) has more than 2 along it.
 * False when @p data records none: then @p periodic is all false.
 */
CURVIFLOWFILTERS_EXPORT bool PeriodicAxes(vtkDataObject* data, const int dims[3], bool periodic[3]);
}

#endif
