// SPDX-License-Identifier: BSD-3-Clause
// The consumer project's program: the paper's cylinder resampled to C-Space through the
// installed library; prints the texture's size and exits 0 when it is the grid's.
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"

#include "vtkImageData.h"
#include "vtkNew.h"

#include <iostream>

int main()
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToPaperCylinder();
  src->SetDimensions(8, 9, 10);
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputConnection(src->GetOutputPort());
  cspace->Update();
  int dims[3] = { 0, 0, 0 };
  if (auto* image = vtkImageData::SafeDownCast(cspace->GetOutputDataObject(0)))
  {
    image->GetDimensions(dims);
  }
  std::cout << "C-Space texture " << dims[0] << " x " << dims[1] << " x " << dims[2] << "\n";
  return dims[0] == 8 && dims[1] == 9 && dims[2] == 10 ? 0 : 1;
}
