// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearReferenceRenderer
 * @brief   internal helper of vtkCurvilinearSliceMapper: its REFERENCE mode, the exact picture
 *          ray-cast on the CPU (ReferenceRayCastKernel.h) and composited over the scene
 *
 * Each frame: the blocks' C-Space textures (the rendered scalars, as the slicer uploads them)
 * and grids go to the ray caster (rebuilt when they change), the scene's depth buffer ends the
 * rays at opaque geometry, the camera and the volume's matrix give every pixel's ray in model
 * coordinates, the samples lie on the slicer's planes and are classified through its transfer
 * table (colours from the colour array when the mapper colours by one); the picture is drawn
 * over the scene by the compositor. Shading, opacity modulation, gradient opacity,
 * pre-integration, jittering, cropping, clipping planes and the intensity projections do not
 * apply (the mapper warns).
 */
#ifndef vtkCurvilinearReferenceRenderer_h
#define vtkCurvilinearReferenceRenderer_h

#include "ReferenceRayCastKernel.h"      // for the ray caster
#include "vtkCurvilinearSliceGeometry.h" // for Block
#include "vtkType.h"                     // for vtkMTimeType

#include <glm/glm.hpp>

#include <string>
#include <vector>

class vtkCurvilinearSliceCompositor;
class vtkCurvilinearTransferTable;
class vtkOpenGLRenderWindow;
class vtkRenderer;
class vtkVolume;
class vtkVolumeMapper;

class vtkCurvilinearReferenceRenderer
{
public:
  /// The planes of the frame (model coordinates) and the classification.
  struct Request
  {
    glm::dvec3 Normal{ 0.0 };
    const std::vector<double>* Planes = nullptr;
    double ScalarRange[2] = { 0.0, 1.0 };
    const char* ColorArray = nullptr; ///< colour by this grid array's magnitude (or nullptr)
    glm::dvec3 Origin{ 0.0 };         ///< a point near the grid (the bounds' centre)
    double ColorRange[2] = { 0.0, 1.0 };
  };

  /**
   * Ray-cast @p blocks (the scalars @p mapper renders) for @p ren's camera and @p vol's matrix
   * and draw the picture with @p compositor. False, with @p error, when a block cannot be ray
   * cast (no scalars, not 3D) or the picture cannot be drawn.
   */
  bool Draw(vtkRenderer* ren, vtkVolume* vol, vtkOpenGLRenderWindow* window,
    const std::vector<vtkCurvilinearSliceGeometry::Block>& blocks, vtkVolumeMapper* mapper,
    const Request& request, const vtkCurvilinearTransferTable& transfer,
    vtkCurvilinearSliceCompositor& compositor, std::string& error);

  /// The last picture's statistics (samples inside a cell, found by walking / searching).
  const curviflow::ReferenceStatistics& GetStatistics() const { return this->Statistics; }

private:
  bool UpdateBlocks(const std::vector<vtkCurvilinearSliceGeometry::Block>& blocks,
    vtkVolumeMapper* mapper, const char* colorArray, std::string& error);
  curviflow::ReferenceRayCaster Caster;
  std::vector<std::vector<float>> Textures, Colors;
  std::vector<std::vector<double>> Points;
  std::vector<vtkMTimeType> Times;
  std::vector<void*> Arrays; ///< the scalar and colour arrays the textures came from
  curviflow::ReferenceStatistics Statistics;
};

#endif
