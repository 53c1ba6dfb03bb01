// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTextureToGrid.h"

#include "CurviFlowFieldContract.h"
#include "TextureAdvectionKernel.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"

#include <vector>

vtkStandardNewMacro(vtkTextureToGrid);

namespace
{
/// The texture of @p image sampled at the nodes of @p grid, or nullptr when it has none.
vtkSmartPointer<vtkFloatArray> SampleAtNodes(vtkImageData* image, vtkStructuredGrid* grid)
{
  vtkDataArray* values = image->GetPointData()->GetArray(curviflow::names::Texture);
  if (!values || values->GetNumberOfComponents() != 1)
  {
    return nullptr;
  }
  std::vector<float> texels(static_cast<std::size_t>(values->GetNumberOfTuples()));
  for (vtkIdType t = 0; t < values->GetNumberOfTuples(); ++t)
    texels[std::size_t(t)] = static_cast<float>(values->GetTuple1(t));
  curviflow::AdvectionField field;
  image->GetDimensions(field.Dims);
  int n[3];
  grid->GetDimensions(n);
  auto out = vtkSmartPointer<vtkFloatArray>::New();
  out->SetName(curviflow::names::Texture);
  out->SetNumberOfTuples(grid->GetNumberOfPoints());
  const int* t = field.Dims;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
      {
        const int node[3] = { i, j, k };
        glm::dvec3 p(0.0);
        for (int a = 0; a < 3; ++a)
          p[a] = n[a] > 1 && t[a] > 1 ? node[a] * double(t[a] - 1) / (n[a] - 1) : 0.0;
        bool valid = true;
        const double v = curviflow::SampleScalar(field, texels.data(), p, valid);
        out->SetValue((vtkIdType(k) * n[1] + j) * n[0] + i, static_cast<float>(v));
      }
  return out;
}
} // namespace

vtkTextureToGrid::vtkTextureToGrid()
{
  this->SetNumberOfInputPorts(2);
}

int vtkTextureToGrid::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(
    vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkStructuredGrid" : "vtkImageData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  return 1;
}

int vtkTextureToGrid::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  curviflow::RequestWholeExtents(inputVector, 2);
  return 1;
}

int vtkTextureToGrid::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* output = vtkDataObject::GetData(outputVector, 0);
  vtkDataObject* grids = vtkDataObject::GetData(inputVector[0], 0);
  vtkDataObject* textures = vtkDataObject::GetData(inputVector[1], 0);
  if (!output || !grids || !textures)
  {
    vtkErrorMacro("Needs the grid (input 0) and the advected texture (input 1).");
    return 0;
  }
  output->ShallowCopy(grids);
  const std::vector<vtkDataObject*> images = curviflow::LeavesOf(textures);
  const std::size_t blocks = curviflow::LeavesOf(output).size();
  if (blocks != images.size())
  {
    vtkErrorMacro(<< images.size() << " textures for " << blocks << " grid blocks.");
    return 0;
  }
  return curviflow::ForEachLeafCopy(output,
    [&](vtkDataSet* block, std::size_t b)
    {
      auto* grid = vtkStructuredGrid::SafeDownCast(block);
      auto* image = vtkImageData::SafeDownCast(images[b]);
      vtkSmartPointer<vtkFloatArray> sampled = grid && image ? SampleAtNodes(image, grid) : nullptr;
      if (!sampled)
      {
        vtkErrorMacro("Block " << b << " has no advected texture ('" << curviflow::names::Texture
                               << "') for its grid.");
        return false;
      }
      block->GetPointData()->AddArray(sampled);
      block->GetPointData()->SetActiveScalars(sampled->GetName());
      return true;
    });
}

void vtkTextureToGrid::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
