// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearTextureProvider.h"

#include "vtkInformationObjectBaseKey.h"
#include "vtkTextureObject.h"

vtkInformationKeyMacro(vtkCurvilinearTextureProvider, TEXTURE_PROVIDER, ObjectBase);

vtkCurvilinearTextureProvider::vtkCurvilinearTextureProvider() = default;
vtkCurvilinearTextureProvider::~vtkCurvilinearTextureProvider() = default;

namespace
{
/// True when a texture holding @p held blocks serves a grid of @p blocks; else @p error.
bool SameBlockCount(std::size_t held, std::size_t blocks, std::string& error)
{
  if (held != blocks)
  {
    error = "The texture provider's texture holds " + std::to_string(held) +
      " block(s) for a grid of " + std::to_string(blocks) +
      " (a GPU advection holds several when it advected them as one field on the GPU).";
    return false;
  }
  return true;
}
}

bool vtkCurvilinearTextureProvider::HoldsBlocks(std::size_t blocks, std::string& error)
{
  std::vector<std::array<int, 3>> origin, texels;
  return SameBlockCount(this->GetBlockLayout(origin, texels) ? origin.size() : 1, blocks, error);
}

vtkTextureObject* vtkCurvilinearTextureProvider::RequestBlocks(vtkOpenGLRenderWindow* window,
  std::size_t blocks, std::vector<std::array<int, 3>>& origin,
  std::vector<std::array<int, 3>>& texels, std::string& error)
{
  vtkTextureObject* tex = this->RequestTexture(window);
  if (!tex)
  {
    error = this->GetLastError();
    return nullptr;
  }
  if (!this->GetBlockLayout(origin, texels))
  {
    origin.assign(1, { { 0, 0, 0 } });
    texels.assign(1, { { int(tex->GetWidth()), int(tex->GetHeight()), int(tex->GetDepth()) } });
  }
  return SameBlockCount(origin.size(), blocks, error) ? tex : nullptr;
}

void vtkCurvilinearTextureProvider::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
