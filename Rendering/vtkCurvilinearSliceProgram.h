// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearSliceProgram
 * @brief   internal helper of vtkCurvilinearSliceMapper: the slice shader (composed from
 *          Rendering/glsl with //VTK:: replacements), its vertex buffer and its texture bindings
 *
 * Ready() composes and readies the fragment shader (the transfer table's declarations, and the
 * cropping test only when cropping), uploads the packed slice vertices (position, volume
 * texture coordinate, and the colour atlas coordinate when colouring by an array) and binds
 * them to the program. SetUniforms() sets the camera, perspective and cropping uniforms;
 * Bind() / Unbind() the textures, sampled through one sampler object with the volume
 * property's interpolation (a texture provider's own filter does not apply).
 */
#ifndef vtkCurvilinearSliceProgram_h
#define vtkCurvilinearSliceProgram_h

#include "vtkSmartPointer.h" // for members

#include <array>
#include <vector>

class vtkOpenGLBufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkPlaneCollection;
class vtkRenderer;
class vtkShaderProgram;
class vtkTextureObject;
class vtkVolume;
class vtkWindow;

class vtkCurvilinearSliceProgram
{
public:
  /// Floats per vertex: position and texture coordinate, plus the colour atlas coordinate.
  static constexpr int VertexStride = 6;
  static constexpr int ColoredVertexStride = 9;

  /// The textures of one draw.
  struct Textures
  {
    vtkTextureObject* Volume = nullptr;
    vtkTextureObject* Transfer = nullptr;
    vtkTextureObject* Color = nullptr;           ///< nullptr: the volume texture colours too
    vtkTextureObject* Modulation = nullptr;      ///< opacity modulation (node atlas; nullptr: none)
    vtkTextureObject* GradientOpacity = nullptr; ///< the property's (nullptr: none)
    double GradientRange[2] = { 0.0, 1.0 };
    double ModulationRange[2] = { 0.0, 1.0 };
    bool Nearest = false; ///< nearest instead of linear interpolation
    double ScalarRange[2] = { 0.0, 1.0 };
    double ColorRange[2] = { 0.0, 1.0 };
    /// Shading: the rows of vtkCurvilinearShadingBasis (all nullptr: unshaded).
    vtkTextureObject* Basis[3] = { nullptr, nullptr, nullptr };
    /// Pre-integration: the slab table (nullptr: per-slice classification).
    vtkTextureObject* PreIntegrated = nullptr;
  };

  /// Lights the shader honours (the first ones switched on).
  static constexpr int MaximumLights = 6;

  vtkCurvilinearSliceProgram();
  ~vtkCurvilinearSliceProgram();
  vtkCurvilinearSliceProgram(const vtkCurvilinearSliceProgram&) = delete;
  vtkCurvilinearSliceProgram& operator=(const vtkCurvilinearSliceProgram&) = delete;

  /// What the fragment shader is composed of for a draw.
  struct Variant
  {
    bool Cropping = false;
    bool Clipping = false;
    bool Shading = false;
    bool PreIntegration = false;
    bool Jitter = false;
    bool Color = false;           ///< coloured by the array (Textures::Color)
    bool Modulation = false;      ///< opacity modulation (Textures::Modulation)
    bool GradientOpacity = false; ///< Textures::GradientOpacity
    bool Perspective = false;     ///< a perspective camera
    int Projection = 0;           ///< 0 composite, 1 maximum, 2 minimum intensity
    /// Textures::Volume holds the value and its one-texel differences (four channels,
    /// curviflow::PackValueAndDifferences): the gradient is one fetch, not six.
    bool Differences = false;
    /// Whether the vertices carry node-atlas coordinates (for the colour or the modulation).
    bool NodeAtlasCoordinates() const { return this->Color || this->Modulation; }
  };

  /// The program for this draw with @p vertices uploaded and bound; nullptr when the shader
  /// does not compile.
  vtkShaderProgram* Ready(
    vtkOpenGLRenderWindow* window, const std::vector<float>& vertices, const Variant& variant);

  /// Camera matrices (model to view and to display), the perspective flag, cropping (the
  /// region planes in model coordinates and the flags of the regions kept) and the clipping
  /// planes (world coordinates, at most MaximumClippingPlanes; nullptr for none), for
  /// vertices uploaded as model coordinates minus @p shift (all in double until here).
  void SetUniforms(vtkShaderProgram* program, vtkRenderer* ren, vtkVolume* vol,
    const double shift[3], const double croppingPlanes[6], int croppingFlags,
    vtkPlaneCollection* clippingPlanes);

  /// Clipping planes the shader honours (as VTK's own OpenGL mappers).
  static constexpr int MaximumClippingPlanes = 6;

  /// Shading: the renderer's lights (directions in view coordinates, colour times intensity)
  /// and the volume property's material.
  void SetLighting(vtkShaderProgram* program, vtkRenderer* ren, vtkVolume* vol);

  /// Blocks whose atlas box the pre-integration's back sample is kept in (more: unclamped).
  static constexpr int MaximumClampedBlocks = 64;

  /**
   * Pre-integration and jittering: the slices' normal (model coordinates) and spacing (model
   * units), and the blocks' texel boxes in the atlas (@p atlas texels; block b has @p texDims[b]
   * texels from texel @p origin[b]).
   */
  void SetSlabs(vtkShaderProgram* program, const double normal[3], double spacing,
    const int atlas[3], const std::vector<std::array<int, 3>>& texDims,
    const std::vector<std::array<int, 3>>& origin);

  void Bind(vtkShaderProgram* program, const Textures& textures);
  void Unbind(const Textures& textures);

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  vtkSmartPointer<vtkOpenGLBufferObject> VBO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> VAO;
  vtkShaderProgram* LastProgram = nullptr; ///< compared only
  unsigned int Sampler = 0;
};

#endif
