// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowGPUVelocitySlots.h
 * @brief The stored time steps' C-Space velocities resident on the GPU for an unsteady
 * advection (vtkGPUTextureAdvector::UploadStoredVelocity).
 *
 * At most Capacity (3) RGBA32F 3D textures are resident, whatever the series' length: the two
 * steps that bracket the advected time and the next one. Each is keyed by its stored step's
 * index. A step already resident is not uploaded again (the earlier step of an interval is the
 * later one of the previous interval). A new step takes the slot used longest ago that is not
 * one of the steps to keep. Uploads go through a pixel buffer object: the host writes the texels
 * into the mapped buffer and the copy into the texture is queued behind the draws already
 * issued, so the host goes on (reading the next step) while the GPU still advects.
 */
#ifndef CurviFlowGPUVelocitySlots_h
#define CurviFlowGPUVelocitySlots_h

#include "vtkSmartPointer.h"

#include <cstdint>
#include <functional>
#include <string>

namespace curviflow
{
struct AdvectionField;
}
class vtkOpenGLRenderWindow;
class vtkPixelBufferObject;
class vtkTextureObject;
class vtkWindow;

namespace curviflow
{
/// The field's velocity and validity (1 valid, 0 hole) as 4 floats per texel into @p rgba: the
/// layout of the advection shader's velocity textures.
void PackVelocityRGBA(const AdvectionField& field, float* rgba);

class GPUVelocitySlots
{
public:
  /// The most velocity textures resident at once.
  static constexpr int Capacity = 3;
  /// Makes an empty RGBA32F texture of the field's dimensions (nullptr on failure).
  using TextureFactory = std::function<vtkSmartPointer<vtkTextureObject>()>;

  GPUVelocitySlots();
  ~GPUVelocitySlots();
  GPUVelocitySlots(const GPUVelocitySlots&) = delete;
  GPUVelocitySlots& operator=(const GPUVelocitySlots&) = delete;

  /**
   * Make stored step @p key (its velocity and validity in @p field) resident and return its
   * texture; the slots of @p keep (two keys, -1 for none) are not taken. nullptr with
   * @p error on failure.
   */
  vtkTextureObject* Upload(vtkOpenGLRenderWindow* context, long long key,
    const AdvectionField& field, const long long keep[2], const TextureFactory& make,
    std::string& error);
  /// The resident texture of step @p key (marked as used), or nullptr.
  vtkTextureObject* Find(long long key);
  /// The textures resident now.
  int Resident() const;
  /// The uploads since the last Clear.
  long long Uploads() const { return this->Count; }
  /// Forget every step (their textures released in @p window's context when given).
  void Clear(vtkWindow* window);

private:
  struct Slot
  {
    long long Key = -1;
    vtkSmartPointer<vtkTextureObject> Texture;
    unsigned long long Used = 0;
  };
  Slot Slots[Capacity];
  unsigned long long Clock = 0;
  long long Count = 0;
  vtkSmartPointer<vtkPixelBufferObject> Buffer;
};
}

#endif
