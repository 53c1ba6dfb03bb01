// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkTextureSeeding
 * @brief   the initial texture of a texture advection: noise, sparse spots, dye boxes and
 *          spheres in C-Space, dye at P-Space seeds, within a seed region
 *
 * Input 0: C-Space images of vtkCToCSpaceResample (an image, or a flat multi-block of them);
 * input 1 (optional, for DYE_SEEDS): the P-Space grid they came from (a vtkStructuredGrid, or
 * the multi-block of the same blocks); input 2 (optional, for DYE_SEEDS): P-Space seeds
 * (vtkPolyData points and lines, e.g. a rake). Output: the images with the texture Texture
 * selects as the active point scalars "InitialTexture" (one value per texel in [0, 1]; zero
 * outside SeedRegionArrayName's region), and for DYE_SEEDS the field data
 * "SeedCSpaceCoordinates", "SeedsLocated" and "SeedsOutside" of every block. Connected to
 * vtkTextureAdvection's initial-texture port (port 1, InitialTexture INPUT_TEXTURE) it is that
 * advection's seeding, as vtkStreamTracer takes its seeds on a source port; the advection's
 * built-in InitialTexture kinds are this class too (the advection configures one from its own
 * properties), so a texture is the same either way.
 *
 * Errors (a missing grid or seeds for DYE_SEEDS, another grid than the image's, a seed region
 * that is missing or empty) fail the request with a message (GetLastError()).
 */
#ifndef vtkTextureSeeding_h
#define vtkTextureSeeding_h

#include "CurviFlowFiltersModule.h" // for export macro
#include "CurviFlowSetRange.h"      // for curviflowSetRangeMacro
#include "vtkPassInputTypeAlgorithm.h"

#include <string> // for the error
#include <vector> // for the texture

class vtkDataArray;
class vtkFieldData;
class vtkImageData;
class vtkPolyData;
class vtkStructuredGrid;
namespace curviflow
{
class StructuredCellLocator;
}

class CURVIFLOWFILTERS_EXPORT vtkTextureSeeding : public vtkPassInputTypeAlgorithm
{
public:
  static vtkTextureSeeding* New();
  vtkTypeMacro(vtkTextureSeeding, vtkPassInputTypeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The textures (the values of vtkTextureAdvection::InitialTextureType).
  enum TextureType
  {
    WHITE_NOISE = 0,
    SPARSE_NOISE = 1,
    DYE_BOX = 2,
    DYE_SPHERE = 3,
    DYE_SEEDS = 5
  };

  ///@{
  /// The texture (default SPARSE_NOISE).
  curviflowSetRangeMacro(Texture, int, WHITE_NOISE, DYE_SEEDS, "");
  vtkGetMacro(Texture, int);
  ///@}
  ///@{
  /// The noise's random seed, the spots' radius (texels) and density (the share of the
  /// region's texels a spot starts at), the dye sphere's centre and the dye's radius (C-Space
  /// node units), the dye box (C-Space, lo hi per axis).
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  curviflowSetRangeMacro(SpotRadius, double, 0.0, 1e6, "");
  vtkGetMacro(SpotRadius, double);
  curviflowSetRangeMacro(SpotDensity, double, 0.0, 1.0, "");
  vtkGetMacro(SpotDensity, double);
  vtkSetVector3Macro(DyeCenter, double);
  vtkGetVector3Macro(DyeCenter, double);
  curviflowSetRangeMacro(DyeRadius, double, 0.0, 1e30, "");
  vtkGetMacro(DyeRadius, double);
  vtkSetVector6Macro(DyeBox, double);
  vtkGetVector6Macro(DyeBox, double);
  ///@}
  ///@{
  /// Where seeds may go: a one-component point array of the C-Space images (default none:
  /// everywhere); texels of at least DenseSeedValue (CurviFlowFieldContract.h) are dyed whole.
  vtkSetStringMacro(SeedRegionArrayName);
  vtkGetStringMacro(SeedRegionArrayName);
  ///@}

  ///@{
  /// The P-Space grid (port 1) and the seeds (port 2) of DYE_SEEDS.
  void SetGridConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetGridData(vtkDataObject* data) { this->SetInputData(1, data); }
  void SetSeedConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }
  void SetSeedData(vtkDataObject* data) { this->SetInputData(2, data); }
  ///@}

  /**
   * The texture of one block into @p texture (one value per texel of @p image): @p grid and
   * @p seeds are that block's (DYE_SEEDS; nullptr otherwise), and DYE_SEEDS puts its results
   * into @p results. False, with GetLastError(), on bad input.
   */
  bool SeedBlock(vtkImageData* image, vtkStructuredGrid* grid, vtkPolyData* seeds,
    std::vector<float>& texture, vtkFieldData* results);
  /// Why the last request or SeedBlock failed.
  const std::string& GetLastError() const { return this->LastError; }

  /// A periodic axis keeps a duplicated seam texel (T-1 == 0): make @p tex agree there.
  static void MakeSeamConsistent(vtkImageData* image, std::vector<float>& tex);

  /// The defaults of the spots and the dye (vtkTextureAdvection's built-in textures too).
  static constexpr double DefaultSpotRadius = 1.5;
  static constexpr double DefaultSpotDensity = 0.01;
  static constexpr double DefaultDyeRadius = 1.0;

  /// The name of the output's texture array.
  static constexpr const char* OutputArrayName = "InitialTexture";

protected:
  vtkTextureSeeding();
  ~vtkTextureSeeding() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// Each input whole (the images' extent is not the grid's).
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// The built-in noise and C-Space dye textures.
  void MakeTexture(vtkImageData* image, const float* region, std::vector<float>& texture) const;
  /// SPARSE_NOISE spots into @p texture (zeroed before), inside @p region when given.
  void MakeSparseNoise(vtkImageData* image, const float* region, std::vector<float>& texture) const;
  /// The seed region of @p image as 0/1 (or DenseSeedValue) per texel into @p region (empty
  /// without a name); false with an error when it is missing, malformed or empty.
  bool ReadSeedRegion(vtkImageData* image, std::vector<float>& region);
  /// Dye at P-Space @p seeds located in @p grid; false with an error on bad input.
  bool SeedDye(vtkImageData* image, vtkStructuredGrid* grid, vtkPolyData* seeds,
    std::vector<float>& tex, vtkFieldData* results);
  /// Dye along the lines of @p seeds, whose points' C-Space positions are @p coords where
  /// @p found: each segment bisected until the dye spheres overlap.
  void SeedLines(vtkImageData* image, const curviflow::StructuredCellLocator& locator,
    vtkPolyData* seeds, vtkDataArray* coords, const std::vector<char>& found,
    std::vector<float>& tex) const;
  /// Dye along the part of the P-Space segment @p a - @p b that lies in @p locator's grid.
  void SeedPartialSegment(vtkImageData* image, const curviflow::StructuredCellLocator& locator,
    const double a[3], const double b[3], std::vector<float>& tex) const;
  /// Splat a dye sphere of DyeRadius at C-Space position @p xi (periodic axes wrap).
  void SplatDye(vtkImageData* image, const double xi[3], std::vector<float>& tex) const;

  int Texture = SPARSE_NOISE;
  int Seed = 0;
  double SpotRadius = DefaultSpotRadius;
  double SpotDensity = DefaultSpotDensity;
  double DyeCenter[3] = { 0, 0, 0 };
  double DyeRadius = DefaultDyeRadius;
  double DyeBox[6] = { 0, 1, 0, 1, 0, 1 };
  char* SeedRegionArrayName = nullptr;
  std::string LastError;

private:
  vtkTextureSeeding(const vtkTextureSeeding&) = delete;
  void operator=(const vtkTextureSeeding&) = delete;
};

#endif
