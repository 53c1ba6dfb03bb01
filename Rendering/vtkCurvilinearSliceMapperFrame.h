// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkCurvilinearSliceMapperFrame.h
 * @brief vtkCurvilinearSliceMapper's per-Render state (private to the mapper).
 */
#ifndef vtkCurvilinearSliceMapperFrame_h
#define vtkCurvilinearSliceMapperFrame_h

#include "vtkCurvilinearSliceMapper.h"

#include <glm/vec3.hpp>

#include <chrono>
#include <vector>

class vtkTextureObject;

/// What the stages of one Render() hand on to each other.
struct vtkCurvilinearSliceMapper::Frame
{
  bool ColorByArray = false;
  bool Modulate = false; ///< opacity scaled by OpacityModulationArrayName
  double ModulationRange[2] = { 0.0, 1.0 };
  bool Shade = false;        ///< gradient shading (vtkVolumeProperty::ShadeOn, composite blending)
  bool PreIntegrate = false; ///< pre-integrated classification (composite blending)
  bool Jitter = false;       ///< jittered samples (UseJittering, per-slice classification)
  bool GradientOpacity = false; ///< the volume property's gradient opacity
  bool Differences = false;     ///< VolumeTexture holds the values' differences (the atlas' own)
  vtkTextureObject* VolumeTexture = nullptr;    ///< the atlas or the provider's texture
  const int* VolumeAtlas = nullptr;             ///< texels of VolumeTexture
  double DataRange[2] = { 0.0, 1.0 };           ///< of the values in VolumeTexture
  std::vector<std::array<int, 3>> VolumeOrigin; ///< first texel of each block in VolumeTexture
  glm::dvec3 Normal{ 0.0 };                     ///< plane normal in model coordinates
  double Lo = 0.0, Hi = 0.0;                    ///< visible depth range
  std::vector<double> Planes;                   ///< slice offsets, farthest first
  double Spacing = 0.0;
  /// Subtracted from the vertices before they become floats (the bounds' centre), so that a
  /// grid far from the origin keeps float precision relative to its size.
  double Shift[3] = { 0.0, 0.0, 0.0 };
  double ScalarRange[2] = { 0.0, 1.0 }, ColorRange[2] = { 0.0, 1.0 };
  std::chrono::steady_clock::time_point GeometryStart;
  vtkIdType Count = 0; ///< vertices
};

#endif
