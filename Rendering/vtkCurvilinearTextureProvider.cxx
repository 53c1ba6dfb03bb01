// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearTextureProvider.h"

vtkCurvilinearTextureProvider::vtkCurvilinearTextureProvider() = default;
vtkCurvilinearTextureProvider::~vtkCurvilinearTextureProvider() = default;

void vtkCurvilinearTextureProvider::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
