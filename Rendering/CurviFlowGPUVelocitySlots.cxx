// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowGPUVelocitySlots.h"

#include "TextureAdvectionKernel.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkPixelBufferObject.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <limits>

namespace curviflow
{
void PackVelocityRGBA(const AdvectionField& field, float* rgba)
{
  const std::int64_t n = field.NumberOfTexels();
  for (std::int64_t t = 0; t < n; ++t)
  {
    std::copy_n(field.Velocity + 3 * t, 3, rgba + 4 * t);
    rgba[4 * t + 3] = (!field.Valid || field.Valid[t]) ? 1.0f : 0.0f;
  }
}

GPUVelocitySlots::GPUVelocitySlots() = default;

GPUVelocitySlots::~GPUVelocitySlots() = default;

vtkTextureObject* GPUVelocitySlots::Find(long long key)
{
  for (Slot& s : this->Slots)
  {
    if (s.Key == key && s.Texture)
    {
      s.Used = ++this->Clock;
      return s.Texture;
    }
  }
  return nullptr;
}

int GPUVelocitySlots::Resident() const
{
  int n = 0;
  for (const Slot& s : this->Slots)
  {
    n += s.Texture ? 1 : 0;
  }
  return n;
}

void GPUVelocitySlots::Clear(vtkWindow* window)
{
  for (Slot& s : this->Slots)
  {
    if (s.Texture && window)
    {
      s.Texture->ReleaseGraphicsResources(window);
    }
    s = Slot();
  }
  if (this->Buffer)
  {
    // (Frees the buffer in its context when that still exists; nothing when it is gone.)
    this->Buffer->SetContext(nullptr);
    this->Buffer = nullptr;
  }
  this->Count = 0;
}

vtkTextureObject* GPUVelocitySlots::Upload(vtkOpenGLRenderWindow* context, long long key,
  const AdvectionField& field, const long long keep[2], const TextureFactory& make,
  std::string& error)
{
  if (vtkTextureObject* resident = this->Find(key))
  {
    return resident;
  }
  // The slot used longest ago among those not kept.
  Slot* target = nullptr;
  for (Slot& s : this->Slots)
  {
    const bool kept = s.Texture && (s.Key == keep[0] || s.Key == keep[1]);
    if (!kept && (!target || s.Used < target->Used))
    {
      target = &s;
    }
  }
  if (!target)
  {
    error = "no free slot for another stored step's velocity";
    return nullptr;
  }
  if (!target->Texture)
  {
    target->Texture = make();
    if (!target->Texture)
    {
      error = "cannot create a velocity texture for a stored step";
      return nullptr;
    }
  }
  const std::int64_t n = field.NumberOfTexels();
  if (4 * n > std::numeric_limits<unsigned int>::max())
  {
    error = "a stored step's velocity is too large for one pixel buffer";
    return nullptr;
  }
  if (!this->Buffer)
  {
    this->Buffer = vtkSmartPointer<vtkPixelBufferObject>::New();
    this->Buffer->SetContext(context);
  }
  float* rgba = static_cast<float*>(
    this->Buffer->MapUnpackedBuffer(VTK_FLOAT, static_cast<unsigned int>(n), 4));
  if (!rgba)
  {
    error = "cannot map the pixel buffer for a stored step's velocity";
    return nullptr;
  }
  PackVelocityRGBA(field, rgba);
  this->Buffer->UnmapUnpackedBuffer();
  this->Buffer->Bind(vtkPixelBufferObject::UNPACKED_BUFFER);
  target->Texture->Activate();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, field.Dims[0], field.Dims[1], field.Dims[2], GL_RGBA,
    GL_FLOAT, nullptr);
  target->Texture->Deactivate();
  this->Buffer->UnBind();
  if (glGetError() != GL_NO_ERROR)
  {
    error = "uploading a stored step's velocity failed";
    target->Key = -1;
    return nullptr;
  }
  target->Key = key;
  target->Used = ++this->Clock;
  ++this->Count;
  return target->Texture;
}
}
