// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTextureSeeding.h"
#include "vtkTextureSeedingError.h"

#include "CurviFlowFieldContract.h"
#include "TextureAdvectionKernel.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

vtkStandardNewMacro(vtkTextureSeeding);

vtkTextureSeeding::vtkTextureSeeding()
{
  this->SetNumberOfInputPorts(3);
}

vtkTextureSeeding::~vtkTextureSeeding()
{
  this->SetSeedRegionArrayName(nullptr);
}

int vtkTextureSeeding::FillInputPortInformation(int port, vtkInformation* info)
{
  const char* types[3] = { "vtkImageData", "vtkStructuredGrid", "vtkPolyData" };
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), types[port]);
  if (port < 2)
  {
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  }
  if (port > 0)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkTextureSeeding::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  curviflow::RequestWholeExtents(inputVector, 3);
  return 1;
}

bool vtkTextureSeeding::SeedBlock(vtkImageData* image, vtkStructuredGrid* grid, vtkPolyData* seeds,
  std::vector<float>& texture, vtkFieldData* results)
{
  this->LastError.clear();
  std::vector<float> region;
  if (!this->ReadSeedRegion(image, region))
  {
    return false;
  }
  if (this->Texture == DYE_SEEDS)
  {
    if (!this->SeedDye(image, grid, seeds, texture, results))
    {
      return false;
    }
  }
  else
  {
    this->MakeTexture(image, region.empty() ? nullptr : region.data(), texture);
  }
  for (std::size_t t = 0; t < region.size(); ++t)
  {
    texture[t] *= std::min(region[t], 1.0f);
  }
  return true;
}

int vtkTextureSeeding::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* images = vtkDataObject::GetData(inputVector[0], 0);
  vtkDataObject* output = vtkDataObject::GetData(outputVector, 0);
  if (!images || !output)
  {
    return 0;
  }
  output->ShallowCopy(images);
  const std::vector<vtkDataObject*> outs = curviflow::LeavesOf(output);
  const std::vector<vtkDataObject*> grids =
    curviflow::LeavesOf(vtkDataObject::GetData(inputVector[1], 0));
  auto* seeds = vtkPolyData::GetData(inputVector[2], 0);
  auto* mb = vtkMultiBlockDataSet::SafeDownCast(output);
  if (outs.empty())
  {
    vtkErrorMacro("The input multi-block holds no C-Space texture: nothing to seed.");
    return 0;
  }
  for (std::size_t b = 0; b < outs.size(); ++b)
  {
    auto* image = vtkImageData::SafeDownCast(outs[b]);
    if (!image)
    {
      vtkErrorMacro("Block " << b << " is not a C-Space image.");
      return 0;
    }
    // A copy of each block (the input's point data stays as it is).
    auto copy = vtkSmartPointer<vtkImageData>::New();
    copy->ShallowCopy(image);
    std::vector<float> texture;
    auto* grid = b < grids.size() ? vtkStructuredGrid::SafeDownCast(grids[b]) : nullptr;
    if (!this->SeedBlock(copy, grid, seeds, texture, copy->GetFieldData()))
    {
      vtkErrorMacro(<< this->LastError);
      return 0;
    }
    vtkNew<vtkFloatArray> values;
    values->SetName(OutputArrayName);
    values->SetNumberOfValues(static_cast<vtkIdType>(texture.size()));
    std::copy(texture.begin(), texture.end(), values->GetPointer(0));
    copy->GetPointData()->AddArray(values);
    copy->GetPointData()->SetActiveScalars(OutputArrayName);
    if (mb)
      mb->SetBlock(static_cast<unsigned int>(b), copy);
    else
      output->ShallowCopy(copy);
  }
  return 1;
}

namespace
{
/// The period of each axis of @p image in xi units ((T - 1) * spacing), 0 where not periodic.
void PeriodsOf(vtkImageData* image, double period[3])
{
  int d[3];
  image->GetDimensions(d);
  bool periodic[3];
  curviflow::PeriodicAxes(image, d, periodic);
  const double* spacing = image->GetSpacing();
  for (int a = 0; a < 3; ++a)
  {
    period[a] = periodic[a] ? (d[a] - 1) * spacing[a] : 0.0;
  }
}
}

void vtkTextureSeeding::MakeSeamConsistent(vtkImageData* image, std::vector<float>& tex)
{
  const vtkIdType n = image->GetNumberOfPoints();
  int d[3];
  image->GetDimensions(d);
  bool periodic[3];
  curviflow::PeriodicAxes(image, d, periodic);
  for (int a = 0; a < 3; ++a)
  {
    if (!periodic[a])
    {
      continue;
    }
    for (vtkIdType t = 0; t < n; ++t)
    {
      const int c[3] = { int(t % d[0]), int((t / d[0]) % d[1]), int(t / (vtkIdType(d[0]) * d[1])) };
      if (c[a] == d[a] - 1)
      {
        int z[3] = { c[0], c[1], c[2] };
        z[a] = 0;
        tex[t] = tex[(vtkIdType(z[2]) * d[1] + z[1]) * d[0] + z[0]];
      }
    }
  }
}

void vtkTextureSeeding::SplatDye(
  vtkImageData* image, const double xi[3], std::vector<float>& tex) const
{
  int d[3];
  image->GetDimensions(d);
  const double* sp = image->GetSpacing();
  double period[3];
  PeriodsOf(image, period);
  const double r = this->DyeRadius;
  // Texel ranges per axis (in texel indices, before wrapping).
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    if (d[a] <= 1)
    {
      lo[a] = hi[a] = 0;
      continue;
    }
    lo[a] = int(std::floor((xi[a] - r) / sp[a]));
    hi[a] = int(std::ceil((xi[a] + r) / sp[a]));
    if (period[a] <= 0.0)
    {
      lo[a] = std::max(lo[a], 0);
      hi[a] = std::min(hi[a], d[a] - 1);
    }
  }
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i)
      {
        int t[3] = { i, j, k };
        double q = 0.0;
        for (int a = 0; a < 3; ++a)
        {
          const double o = (d[a] > 1 ? t[a] * sp[a] : 0.0) - xi[a];
          q += o * o;
          if (period[a] > 0.0)
          {
            const int p = d[a] - 1;
            t[a] = ((t[a] % p) + p) % p;
          }
        }
        if (q <= r * r)
        {
          tex[(vtkIdType(t[2]) * d[1] + t[1]) * d[0] + t[0]] = 1.0f;
        }
      }
}

bool vtkTextureSeeding::ReadSeedRegion(vtkImageData* image, std::vector<float>& region)
{
  region.clear();
  if (!this->SeedRegionArrayName || !*this->SeedRegionArrayName)
  {
    return true;
  }
  vtkDataArray* a = image->GetPointData()->GetArray(this->SeedRegionArrayName);
  if (!a || a->GetNumberOfComponents() != 1 || a->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    cfSeedError("The seed region '" << this->SeedRegionArrayName
                                    << "' is not a one-component point array of the C-Space "
                                       "image.");
    return false;
  }
  region.resize(a->GetNumberOfTuples());
  vtkIdType inside = 0;
  for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
  {
    const double value = a->GetTuple1(t);
    const float dense = curviflow::DenseSeedValue;
    region[t] = value >= dense ? dense : (value > 0.0 ? 1.0f : 0.0f);
    inside += region[t] > 0.0f;
  }
  if (inside == 0)
  {
    cfSeedError("The seed region '" << this->SeedRegionArrayName << "' holds no texel.");
    return false;
  }
  return true;
}

void vtkTextureSeeding::MakeSparseNoise(
  vtkImageData* image, const float* region, std::vector<float>& tex) const
{
  using curviflow::HashUniform;
  const vtkIdType n = image->GetNumberOfPoints();
  const std::uint64_t seed = static_cast<std::uint64_t>(static_cast<std::int64_t>(this->Seed));
  int d[3];
  image->GetDimensions(d);
  const double r = std::max(this->SpotRadius, 0.5);
  const double spotVolume = (4.0 / 3.0) * 3.14159265358979323846 * r * r * r;
  // Spot centres: anywhere, or at texels of the seed region (jittered by half a texel).
  std::vector<vtkIdType> inside;
  for (vtkIdType t = 0; region && t < n; ++t)
  {
    if (region[t] > 0.0f && region[t] < curviflow::DenseSeedValue)
    {
      inside.push_back(t);
    }
    else if (region[t] >= curviflow::DenseSeedValue)
    {
      tex[t] = 1.0f; // dyed whole
    }
  }
  if (region && inside.empty())
  {
    return; // (only texels dyed whole)
  }
  const double room = region ? double(inside.size()) : double(n);
  const vtkIdType spots =
    std::max<vtkIdType>(1, vtkIdType(std::llround(this->SpotDensity * room / spotVolume)));
  const int reach = int(std::ceil(r));
  for (vtkIdType s = 0; s < spots; ++s)
  {
    double c[3];
    if (region)
    {
      const vtkIdType t =
        inside[std::min<std::size_t>(inside.size() - 1, HashUniform(s, seed + 2) * inside.size())];
      const vtkIdType at[3] = { t % d[0], (t / d[0]) % d[1], t / (vtkIdType(d[0]) * d[1]) };
      for (int a = 0; a < 3; ++a)
      {
        c[a] =
          std::min(std::max(at[a] + HashUniform(3 * s + a, seed + 1) - 0.5, 0.0), double(d[a] - 1));
      }
    }
    else
    {
      for (int a = 0; a < 3; ++a)
      {
        c[a] = HashUniform(3 * s + a, seed + 1) * (d[a] - 1);
      }
    }
    for (int k = std::max(0, int(c[2]) - reach); k <= std::min(d[2] - 1, int(c[2]) + reach + 1);
         ++k)
      for (int j = std::max(0, int(c[1]) - reach); j <= std::min(d[1] - 1, int(c[1]) + reach + 1);
           ++j)
        for (int i = std::max(0, int(c[0]) - reach); i <= std::min(d[0] - 1, int(c[0]) + reach + 1);
             ++i)
        {
          const double q =
            (i - c[0]) * (i - c[0]) + (j - c[1]) * (j - c[1]) + (k - c[2]) * (k - c[2]);
          if (q <= r * r)
          {
            tex[(vtkIdType(k) * d[1] + j) * d[0] + i] = 1.0f;
          }
        }
  }
}

void vtkTextureSeeding::MakeTexture(
  vtkImageData* image, const float* region, std::vector<float>& tex) const
{
  using curviflow::HashUniform;
  const vtkIdType n = image->GetNumberOfPoints();
  tex.assign(n, 0.0f);
  const std::uint64_t seed = static_cast<std::uint64_t>(static_cast<std::int64_t>(this->Seed));
  switch (this->Texture)
  {
    case WHITE_NOISE:
      for (vtkIdType t = 0; t < n; ++t)
      {
        tex[t] = HashUniform(t, seed);
      }
      break;
    case SPARSE_NOISE:
      this->MakeSparseNoise(image, region, tex);
      break;
    case DYE_BOX:
    case DYE_SPHERE:
    {
      // Periodic axes (field data of vtkCToCSpaceResample) wrap: dye placed on a seam shows
      // on both sides of it. Period in xi units: (T - 1) * spacing.
      double period[3];
      PeriodsOf(image, period);
      // Signed offset of xi from the reference along an axis, by the minimum image.
      auto offset = [&](int a, double xi, double ref)
      {
        double o = xi - ref;
        if (period[a] > 0.0)
        {
          o -= period[a] * std::round(o / period[a]);
        }
        return o;
      };
      for (vtkIdType t = 0; t < n; ++t)
      {
        double xi[3];
        image->GetPoint(t, xi); // C-Space coordinates
        bool inside = true;
        if (this->Texture == DYE_BOX)
        {
          for (int a = 0; a < 3; ++a)
          {
            const double lo = this->DyeBox[2 * a], width = this->DyeBox[2 * a + 1] - lo;
            double o = xi[a] - lo; // position relative to the box start
            if (period[a] > 0.0)
            {
              o -= period[a] * std::floor((o + 1e-12) / period[a]);
            }
            inside = inside && o >= -1e-12 && o <= width + 1e-12;
          }
        }
        else
        {
          double q = 0.0;
          for (int a = 0; a < 3; ++a)
          {
            const double o = offset(a, xi[a], this->DyeCenter[a]);
            q += o * o;
          }
          inside = q <= this->DyeRadius * this->DyeRadius;
        }
        tex[t] = inside ? 1.0f : 0.0f;
      }
      break;
    }
    default:
      break;
  }
  MakeSeamConsistent(image, tex);
}

void vtkTextureSeeding::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* textures[6] = { "WhiteNoise", "SparseNoise", "DyeBox", "DyeSphere", "",
    "DyeSeeds" };
  os << indent << "Texture: " << textures[this->Texture] << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "SpotRadius: " << this->SpotRadius << "\n";
  os << indent << "SpotDensity: " << this->SpotDensity << "\n";
  os << indent << "DyeCenter: " << this->DyeCenter[0] << " " << this->DyeCenter[1] << " "
     << this->DyeCenter[2] << "\n";
  os << indent << "DyeRadius: " << this->DyeRadius << "\n";
  os << indent << "DyeBox:";
  for (double v : this->DyeBox)
    os << " " << v;
  os << "\n";
  os << indent << "SeedRegionArrayName: "
     << (this->SeedRegionArrayName ? this->SeedRegionArrayName : "(none)") << "\n";
}
