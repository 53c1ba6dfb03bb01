// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearTextureSizer.h"

#include "CurviFlowFieldContract.h"
#include "TextureSizeKernel.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkCurvilinearTextureSizer);

namespace
{
constexpr double BytesPerMiB = 1024.0 * 1024.0;

std::vector<std::array<int, 3>> NodeCounts(const std::vector<vtkStructuredGrid*>& grids)
{
  std::vector<std::array<int, 3>> nodes;
  for (vtkStructuredGrid* g : grids)
  {
    std::array<int, 3> n;
    g->GetDimensions(n.data());
    nodes.push_back(n);
  }
  return nodes;
}
} // namespace

vtkIdType vtkCurvilinearTextureSizer::TexelLimit() const
{
  const double byMemory = this->MemoryBudget * BytesPerMiB / this->BytesPerTexel;
  vtkIdType limit = static_cast<vtkIdType>(
    std::min(byMemory, static_cast<double>(std::numeric_limits<vtkIdType>::max() / 2)));
  if (this->MaximumTexels > 0)
    limit = std::min(limit, this->MaximumTexels);
  return limit;
}

double vtkCurvilinearTextureSizer::MemoryOf(vtkIdType texels) const
{
  return static_cast<double>(texels) * this->BytesPerTexel / BytesPerMiB;
}

bool vtkCurvilinearTextureSizer::Compute(vtkDataObject* input, vtkRenderer* renderer)
{
  if (!renderer || !renderer->GetActiveCamera())
  {
    vtkErrorMacro("Compute needs a renderer with a camera.");
    return false;
  }
  const int* size = renderer->GetSize();
  return this->Compute(input, renderer->GetActiveCamera(), size[0], size[1]);
}

bool vtkCurvilinearTextureSizer::Compute(
  vtkDataObject* input, vtkCamera* camera, int width, int height)
{
  if (const char* bad = curviflow::FirstNonFinite(
        { { "PixelsPerTexel", this->PixelsPerTexel }, { "EdgeQuantile", this->EdgeQuantile },
          { "MaximumSamplingFactor", this->MaximumSamplingFactor },
          { "MemoryBudget", this->MemoryBudget }, { "BytesPerTexel", this->BytesPerTexel } }))
  {
    vtkErrorMacro("The property " << bad << " is not a finite number.");
    return false;
  }
  std::vector<vtkStructuredGrid*> grids;
  std::string error;
  if (!curviflow::StructuredLeaves(input, grids, error) || grids.empty())
  {
    vtkErrorMacro("The input holds no structured grid" << (error.empty() ? "" : ": ") << error);
    return false;
  }
  if (!camera || width <= 0 || height <= 0)
  {
    vtkErrorMacro("A camera and a viewport of positive size are needed (got "
      << width << " x " << height << " pixels).");
    return false;
  }
  curviflow::ScreenView view;
  vtkMatrix4x4* m =
    camera->GetCompositeProjectionTransformMatrix(double(width) / height, -1.0, 1.0);
  std::copy(&m->Element[0][0], &m->Element[0][0] + 16, view.WorldToDevice);
  view.Width = width;
  view.Height = height;
  curviflow::ProjectedEdges edges;
  std::vector<double> xyz;
  for (vtkStructuredGrid* g : grids)
  {
    int dims[3];
    g->GetDimensions(dims);
    const vtkIdType n = g->GetNumberOfPoints();
    xyz.resize(3 * static_cast<std::size_t>(n));
    for (vtkIdType id = 0; id < n; ++id)
      g->GetPoint(id, &xyz[3 * id]);
    edges.Add(xyz.data(), dims, view);
  }
  const std::array<double, 3> pixels = edges.Quantile(this->EdgeQuantile);
  std::copy(pixels.begin(), pixels.end(), this->PixelsPerCell);
  if (edges.Pixels[0].empty() && edges.Pixels[1].empty() && edges.Pixels[2].empty())
  {
    vtkWarningMacro("No cell edge of the grid is inside the view: one texel per node.");
  }
  const auto nodes = NodeCounts(grids);
  const vtkIdType limit = this->TexelLimit();
  const curviflow::TextureSizing sizing = curviflow::SizeTextures(
    nodes, pixels, this->PixelsPerTexel, this->MaximumSamplingFactor, limit);
  std::copy(sizing.Factors.begin(), sizing.Factors.end(), this->AxisSamplingFactors);
  this->TexelCount = sizing.Texels;
  this->BudgetLimited = sizing.Limited;
  this->Modified();
  // Only the memory budget can stop the run: one texel per node above MaximumTexels (the
  // caller's time budget) is taken as it is, and BudgetLimited says the budget decided.
  if (this->MemoryOf(sizing.Texels) > this->MemoryBudget)
  {
    vtkErrorMacro("One texel per grid node already needs "
      << sizing.Texels << " texels (" << this->MemoryOf(sizing.Texels)
      << " MiB of textures), above the memory budget of " << this->MemoryBudget << " MiB ("
      << this->BytesPerTexel << " bytes per texel).");
    return false;
  }
  this->BudgetLimited = this->BudgetLimited || sizing.Texels > limit;
  return true;
}

bool vtkCurvilinearTextureSizer::CheckBudget(vtkDataObject* input, double factor)
{
  if (!std::isfinite(factor) || factor <= 0.0 || !std::isfinite(this->MemoryBudget))
  {
    vtkErrorMacro("A sampling factor of " << factor << " (budget " << this->MemoryBudget
                                          << " MiB) is no texture size.");
    return false;
  }
  std::vector<vtkStructuredGrid*> grids;
  std::string error;
  if (!curviflow::StructuredLeaves(input, grids, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  const auto nodes = NodeCounts(grids);
  vtkIdType texels = 0;
  for (const auto& n : nodes)
    texels += curviflow::TexelsAt(n, { { factor, factor, factor } });
  this->TexelCount = texels;
  const double mib = this->MemoryOf(texels);
  if (mib > this->MemoryBudget)
  {
    vtkErrorMacro("A sampling factor of " << factor << " needs " << texels << " texels, " << mib
                                          << " MiB of textures at " << this->BytesPerTexel
                                          << " bytes per texel, above the memory budget of "
                                          << this->MemoryBudget << " MiB.");
    return false;
  }
  return true;
}

void vtkCurvilinearTextureSizer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PixelsPerTexel: " << this->PixelsPerTexel << "\n";
  os << indent << "EdgeQuantile: " << this->EdgeQuantile << "\n";
  os << indent << "MaximumSamplingFactor: " << this->MaximumSamplingFactor << "\n";
  os << indent << "MemoryBudget: " << this->MemoryBudget << " MiB\n";
  os << indent << "BytesPerTexel: " << this->BytesPerTexel << "\n";
  os << indent << "MaximumTexels: " << this->MaximumTexels << "\n";
  os << indent << "AxisSamplingFactors: " << this->AxisSamplingFactors[0] << " "
     << this->AxisSamplingFactors[1] << " " << this->AxisSamplingFactors[2] << "\n";
  os << indent << "PixelsPerCell: " << this->PixelsPerCell[0] << " " << this->PixelsPerCell[1]
     << " " << this->PixelsPerCell[2] << "\n";
  os << indent << "TexelCount: " << this->TexelCount << "\n";
  os << indent << "BudgetLimited: " << this->BudgetLimited << "\n";
}
