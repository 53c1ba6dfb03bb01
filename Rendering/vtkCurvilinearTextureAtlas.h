// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearTextureAtlas
 * @brief   internal helper of vtkCurvilinearSliceMapper: several blocks' node arrays in one 3D
 *          texture, stacked along k
 *
 * Each block's array (component 0, or the magnitude of a vector array; non-finite values
 * become 0) occupies the layers [Z0(b), Z0(b) + dims_b[2]) of one single-channel float 3D
 * texture as wide and high as the widest block. Texture coordinates stay within a block's
 * texel centres, so linear filtering never mixes blocks. The texture is re-uploaded only when
 * the arrays, their modification time or the layout change; the context's 3D texture size
 * limit is queried once per context. Like vtkVolumeTexture for vtkOpenGLGPUVolumeRayCastMapper,
 * this class is not wrapped and lives inside the mapper.
 */
#ifndef vtkCurvilinearTextureAtlas_h
#define vtkCurvilinearTextureAtlas_h

#include "vtkSmartPointer.h" // for members
#include "vtkType.h"         // for vtkMTimeType

#include <array>
#include <string>
#include <vector>

#include "vtkCurvilinearSliceGeometry.h" // for Block

class vtkDataArray;
class vtkDataSet;
class vtkVolumeMapper;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class vtkCurvilinearTextureAtlas
{
public:
  /// One block: its array (one tuple per texel) and its texel dimensions.
  struct Block
  {
    vtkDataArray* Array = nullptr;
    std::array<int, 3> Dims{ { 1, 1, 1 } };
  };

  vtkCurvilinearTextureAtlas();
  ~vtkCurvilinearTextureAtlas();
  vtkCurvilinearTextureAtlas(const vtkCurvilinearTextureAtlas&) = delete;
  vtkCurvilinearTextureAtlas& operator=(const vtkCurvilinearTextureAtlas&) = delete;

  /**
   * Lay out @p blocks and upload their values when anything changed since the last upload
   * (the arrays, @p dataTime, the layout, @p magnitude, @p differences). With @p differences
   * each texel holds four floats, the value and its one-texel differences along the atlas' axes
   * (curviflow::PackValueAndDifferences), else one. False, with @p error saying why, when the
   * atlas exceeds the context's 3D texture size or the texture cannot be created.
   */
  bool Update(vtkOpenGLRenderWindow* window, const std::vector<Block>& blocks, bool magnitude,
    bool differences, vtkMTimeType dataTime, std::string& error);

  /**
   * Update with the point array @p name (its magnitude) of every block's grid at the blocks'
   * node dimensions. False, with @p error, when a grid lacks the array or Update fails.
   */
  bool UpdateNodeArray(vtkOpenGLRenderWindow* window,
    const std::vector<vtkCurvilinearSliceGeometry::Block>& blocks, const char* name,
    std::string& error);

  /// The texture (nullptr before the first successful Update).
  vtkTextureObject* GetTexture() const;
  /// Texels of the whole atlas.
  const int* GetDimensions() const { return this->Dims.data(); }
  /// First k-layer of block @p b.
  int GetFirstLayer(std::size_t b) const { return this->Z0[b]; }
  /// Range of the uploaded values (non-finite values counted as 0).
  const double* GetRange() const { return this->Range; }
  /// Time of the data in the texture (0: nothing uploaded).
  vtkMTimeType GetUploadTime() const { return this->UploadTime; }

  /// Component 0 (or, with @p magnitude, the magnitude) of every tuple of @p array as floats;
  /// non-finite values become 0 (what the atlas uploads).
  static void NodeValues(vtkDataArray* array, bool magnitude, std::vector<float>& values);

  /// The rendered point scalars of @p ds: the mapper's scalar selection, else the first array
  /// (@p cellFlag as vtkAbstractMapper::GetScalars).
  static vtkDataArray* RenderedScalars(vtkVolumeMapper* mapper, vtkDataSet* ds, int& cellFlag);

  /// A float texture object in @p window's context, clamped to its edges and linearly
  /// filtered: what every table and atlas of the mapper is (before its Create*FromRaw).
  static vtkSmartPointer<vtkTextureObject> NewClampedLinearTexture(vtkOpenGLRenderWindow* window);

  /// Release the texture in @p window's context and forget the upload.
  void ReleaseGraphicsResources(vtkWindow* window);

private:
  bool FitsContext(vtkOpenGLRenderWindow* window, std::string& error);
  void Upload(const std::vector<Block>& blocks, bool magnitude, std::vector<float>& values);

  vtkSmartPointer<vtkTextureObject> Texture;
  std::array<int, 3> Dims{ { 1, 1, 1 } };
  std::vector<int> Z0;
  double Range[2] = { 0.0, 1.0 };
  vtkMTimeType UploadTime = 0;
  std::vector<vtkDataArray*> Arrays; ///< the arrays in the texture (compared only)
  bool Magnitude = false;
  bool Differences = false;
  int MaximumSize = 0; ///< the context's GL_MAX_3D_TEXTURE_SIZE (0: not queried yet)
};

#endif
