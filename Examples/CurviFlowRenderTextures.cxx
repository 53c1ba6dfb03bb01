// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowRenderTextures.h"

#include "CurviFlowFieldContract.h"

#include "CurviFlowXMLWriting.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"
#include "vtkXMLMultiBlockDataWriter.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace cfrender
{
namespace
{
/// The blocks of @p data: itself, or the blocks of a (flat) multi-block.
template <typename T>
std::vector<T*> BlocksOf(vtkDataObject* data)
{
  std::vector<T*> out;
  if (auto* mb = vtkMultiBlockDataSet::SafeDownCast(data))
  {
    for (unsigned int b = 0; b < mb->GetNumberOfBlocks(); ++b)
      out.push_back(T::SafeDownCast(mb->GetBlock(b)));
  }
  else
  {
    out.push_back(T::SafeDownCast(data));
  }
  return out;
}

/// The texture @p values (@p t texels per axis) sampled at the nodes of a grid of @p n nodes.
vtkSmartPointer<vtkFloatArray> SampleAtNodes(vtkDataArray* values, const int t[3], const int n[3])
{
  auto out = vtkSmartPointer<vtkFloatArray>::New();
  out->SetName(curviflow::names::Texture);
  out->SetNumberOfTuples(vtkIdType(n[0]) * n[1] * n[2]);
  auto at = [&](int i, int j, int k)
  { return values->GetTuple1((vtkIdType(k) * t[1] + j) * t[0] + i); };
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
      {
        const int node[3] = { i, j, k };
        int c[3];
        double f[3];
        for (int a = 0; a < 3; ++a)
        {
          const double p = n[a] > 1 && t[a] > 1 ? node[a] * double(t[a] - 1) / (n[a] - 1) : 0.0;
          c[a] = std::min(int(std::floor(p)), std::max(t[a] - 2, 0));
          f[a] = t[a] > 1 ? p - c[a] : 0.0;
        }
        double v = 0.0;
        for (int q = 0; q < 8; ++q)
        {
          const int o[3] = { q & 1, (q >> 1) & 1, q >> 2 };
          double w = 1.0;
          for (int a = 0; a < 3; ++a)
            w *= o[a] ? f[a] : 1.0 - f[a];
          if (w > 0.0)
            v += w * at(c[0] + o[0], c[1] + o[1], c[2] + o[2]);
        }
        out->SetValue((vtkIdType(k) * n[1] + j) * n[0] + i, float(v));
      }
  return out;
}

bool Write(vtkMultiBlockDataSet* data, const std::string& file)
{
  vtkNew<vtkXMLMultiBlockDataWriter> w;
  curviflow::UseReadableDataMode(w);
  w->SetInputData(data);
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
  vtkDataObject* advected, vtkDataObject* grids, const std::string& dir)
{
  if (!vtksys::SystemTools::MakeDirectory(dir))
  {
    std::cerr << "cannot create the texture folder " << dir << "\n";
    return {};
  }
  const std::vector<vtkImageData*> images = BlocksOf<vtkImageData>(advected);
  const std::vector<vtkStructuredGrid*> blocks = BlocksOf<vtkStructuredGrid>(grids);
  if (images.size() != blocks.size())
  {
    std::cerr << "--save-textures: " << images.size() << " textures for " << blocks.size()
              << " grid blocks\n";
    return {};
  }
  vtkNew<vtkMultiBlockDataSet> textures, sampled;
  for (std::size_t b = 0; b < images.size(); ++b)
  {
    vtkDataArray* values =
      images[b] ? images[b]->GetPointData()->GetArray(curviflow::names::Texture) : nullptr;
    if (!values || !blocks[b])
    {
      std::cerr << "--save-textures: block " << b << " has no advected texture\n";
      return {};
    }
    textures->SetBlock(unsigned(b), images[b]);
    int t[3], n[3];
    images[b]->GetDimensions(t);
    blocks[b]->GetDimensions(n);
    vtkNew<vtkStructuredGrid> g;
    g->ShallowCopy(blocks[b]);
    vtkSmartPointer<vtkFloatArray> s = SampleAtNodes(values, t, n);
    g->GetPointData()->AddArray(s);
    g->GetPointData()->SetActiveScalars(s->GetName());
    sampled->SetBlock(unsigned(b), g);
  }
  const std::string a = dir + "/textures.vtm", c = dir + "/grid-textures.vtm";
  if (!Write(textures, a) || !Write(sampled, c))
  {
    return {};
  }
  return { a, c };
}

} // namespace cfrender
