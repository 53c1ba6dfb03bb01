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

#include <cstdio>
#include <iostream>
#include <string>

#include <unistd.h> // for getpid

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

/// Writes @p data (as a multi-block) to @p file; false when VTK's writer fails.
bool Write(vtkDataObject* data, const std::string& file)
{
  vtkNew<vtkXMLMultiBlockDataWriter> w;
  curviflow::UseReadableDataMode(w);
  w->SetInputData(AsBlocks(data));
  w->SetFileName(file.c_str());
  return w->Write() == 1 && w->GetErrorCode() == 0 && vtksys::SystemTools::FileExists(file, true);
}
} // namespace

std::vector<std::string> SaveTextures(
  vtkDataObject* cspace, vtkDataObject* advected, vtkDataObject* grids, const std::string& dir)
{
  using vtksys::SystemTools;
  if (!SystemTools::MakeDirectory(dir))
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
  // Each .vtm and the folder of its pieces are written in a staging folder and moved into
  // @p dir once all are whole, the pieces first: a final .vtm always names whole pieces.
  const std::string staging = dir + "/.textures.partial-" + std::to_string(::getpid());
  SystemTools::RemoveADirectory(staging);
  const char* names[3] = { "textures", "grid-textures", "cspace" };
  vtkDataObject* data[3] = { advected, onGrid->GetOutputDataObject(0), cspace };
  std::vector<std::string> files;
  for (const char* name : names)
    files.push_back(dir + "/" + name + ".vtm");
  int failed = SystemTools::MakeDirectory(staging) ? -1 : 0;
  for (int f = 0; f < 3 && failed < 0; ++f)
    failed = Write(data[f], staging + "/" + names[f] + ".vtm") ? -1 : f;
  for (int f = 0; f < 3 && failed < 0; ++f)
  {
    const std::string pieces = dir + "/" + names[f];
    SystemTools::RemoveADirectory(pieces);
    if (SystemTools::FileIsDirectory(staging + "/" + names[f]) &&
      std::rename((staging + "/" + names[f]).c_str(), pieces.c_str()) != 0)
      failed = f;
  }
  for (int f = 0; f < 3 && failed < 0; ++f)
    if (std::rename((staging + "/" + names[f] + ".vtm").c_str(), files[f].c_str()) != 0)
      failed = f;
  SystemTools::RemoveADirectory(staging);
  if (failed >= 0)
  {
    std::cerr << "cannot write " << files[failed] << "\n";
    return {};
  }
  return files;
}

} // namespace cfrender
