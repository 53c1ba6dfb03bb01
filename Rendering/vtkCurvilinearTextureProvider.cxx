// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearTextureProvider.h"

#include "vtkInformationObjectBaseKey.h"

vtkInformationKeyMacro(vtkCurvilinearTextureProvider, TEXTURE_PROVIDER, ObjectBase);

vtkCurvilinearTextureProvider::vtkCurvilinearTextureProvider() = default;
vtkCurvilinearTextureProvider::~vtkCurvilinearTextureProvider() = default;

void vtkCurvilinearTextureProvider::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
