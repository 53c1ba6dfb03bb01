// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearShadingBasis.h"

#include "ShadingBasisKernel.h"
#include "vtkCurvilinearTextureAtlas.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkSMPTools.h"
#include "vtkStructuredGrid.h"
#include "vtkTextureObject.h"

namespace
{
/// Relative singularity tolerance of the rows (vtkCToCSpaceResample's default).
constexpr double SingularityTolerance = 1e-7;
}

vtkCurvilinearShadingBasis::vtkCurvilinearShadingBasis() = default;
vtkCurvilinearShadingBasis::~vtkCurvilinearShadingBasis() = default;

bool vtkCurvilinearShadingBasis::Update(vtkOpenGLRenderWindow* window,
  const std::vector<vtkCurvilinearSliceGeometry::Block>& blocks, const int atlas[3],
  const std::vector<std::array<int, 3>>& origin, std::string& error)
{
  std::vector<std::array<int, 3>> texDims;
  std::vector<vtkMTimeType> times;
  for (const auto& blk : blocks)
  {
    texDims.push_back({ { blk.TexDims[0], blk.TexDims[1], blk.TexDims[2] } });
    times.push_back(blk.Grid->GetMTime());
  }
  const std::array<int, 3> dims{ { atlas[0], atlas[1], atlas[2] } };
  if (this->Rows[0] && dims == this->Dims && origin == this->Origin && texDims == this->TexDims &&
    times == this->GridTimes)
  {
    return true;
  }
  const std::size_t atlasTexels = std::size_t(dims[0]) * dims[1] * dims[2];
  std::vector<float> rows[3];
  for (auto& r : rows)
  {
    r.assign(3 * atlasTexels, 0.0f);
  }
  std::vector<double> nodeRows;
  std::vector<float> texel;
  for (std::size_t b = 0; b < blocks.size(); ++b)
  {
    const auto& blk = blocks[b];
    const curviflow::StructuredGrid grid = blk.Kernel();
    nodeRows.resize(9 * std::size_t(grid.NumberOfNodes()));
    vtkSMPTools::For(0, grid.NumberOfNodes(),
      [&](vtkIdType s, vtkIdType e)
      { curviflow::NodeInverseJacobianRows(grid, SingularityTolerance, s, e, nodeRows.data()); });
    curviflow::TextureAxis axes[3];
    double scale[3];
    for (int a = 0; a < 3; ++a)
    {
      axes[a].Nodes = blk.Dims[a];
      axes[a].Texels = blk.TexDims[a];
      scale[a] = (blk.Dims[a] > 1 && blk.TexDims[a] > 1)
        ? 0.5 * double(blk.TexDims[a] - 1) / double(blk.Dims[a] - 1)
        : 0.0;
    }
    const vtkIdType n = vtkIdType(blk.TexDims[0]) * blk.TexDims[1] * blk.TexDims[2];
    texel.resize(9 * std::size_t(n));
    vtkSMPTools::For(0, n,
      [&](vtkIdType s, vtkIdType e) {
        curviflow::TexelInverseJacobianRows(grid, nodeRows.data(), axes, scale, s, e, texel.data());
      });
    const int* d = blk.TexDims;
    for (vtkIdType t = 0; t < n; ++t)
    {
      const int i = int(t % d[0]), j = int((t / d[0]) % d[1]),
                k = int(t / (vtkIdType(d[0]) * d[1]));
      const std::array<int, 3>& o = origin[b];
      const std::size_t at = (std::size_t(o[2] + k) * dims[1] + (o[1] + j)) * dims[0] + (o[0] + i);
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c)
          rows[a][3 * at + c] = texel[9 * t + 3 * a + c];
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    vtkSmartPointer<vtkTextureObject> tex =
      vtkCurvilinearTextureAtlas::NewClampedLinearTexture(window);
    if (!tex->Create3DFromRaw(dims[0], dims[1], dims[2], 3, VTK_FLOAT, rows[a].data()))
    {
      error = "cannot create the shading textures of " + std::to_string(dims[0]) + "x" +
        std::to_string(dims[1]) + "x" + std::to_string(dims[2]) + " texels";
      this->Rows = {};
      return false;
    }
    this->Rows[a] = tex;
  }
  this->Dims = dims;
  this->Origin = origin;
  this->TexDims = texDims;
  this->GridTimes = times;
  return true;
}

void vtkCurvilinearShadingBasis::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& r : this->Rows)
  {
    if (r)
    {
      r->ReleaseGraphicsResources(window);
    }
    r = nullptr;
  }
  this->GridTimes.clear();
}
