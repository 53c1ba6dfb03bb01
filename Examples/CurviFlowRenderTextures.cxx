// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowRenderTextures.h"

#include "CurviFlowXMLWriting.h"
#include "vtkTextureToGrid.h"

#include "vtkExecutive.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkXMLMultiBlockDataWriter.h"

#include <vtksys/SystemTools.hxx>

#include <iostream>

namespace cfrender
{
namespace
{
/// @p data (a block, or a multi-block) as a multi-block.
vtkSmartPointer<vtkMultiBlockDataSet> AsBlocks(vtkDataObject* data)
{
  if (auto* mb = vtkMultiBlockDataSet::SafeDownCast(data))
    return mb;
  auto mb = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  mb->SetBlock(0, data);
  return mb;
}

bool Write(vtkDataObject* data, const std::string& file)
{
  vtkNew<vtkXMLMultiBlockDataWriter> w;
  curviflow::UseReadableDataMode(w);
  w->SetInputData(AsBlocks(data));
  w->SetFileName(file.c_str());
  if (w->Write() != 1 || w->GetErrorCode() != 0 || !vtksys::SystemTools::FileExists(file, true))
  {
    std::cerr << "cannot write " << file << "\n";
    return false;
  }
  return true;
}
} // namespace

std::vector<std::string> SaveTextures(
  vtkDataObject* cspace, vtkDataObject* advected, vtkDataObject* grids, const std::string& dir)
{
  if (!vtksys::SystemTools::MakeDirectory(dir))
  {
    std::cerr << "cannot create the texture folder " << dir << "\n";
    return {};
  }
  vtkNew<vtkTextureToGrid> onGrid;
  onGrid->SetInputData(grids);
  onGrid->SetInputData(1, advected);
  if (!onGrid->GetExecutive()->Update())
  {
    std::cerr << "--save-textures: the texture could not be put on the grid (see above)\n";
    return {};
  }
  const std::string a = dir + "/textures.vtm", c = dir + "/grid-textures.vtm";
  const std::string v = dir + "/cspace.vtm";
  if (!Write(advected, a) || !Write(onGrid->GetOutputDataObject(0), c) || !Write(cspace, v))
  {
    return {};
  }
  return { a, c, v };
}

} // namespace cfrender
