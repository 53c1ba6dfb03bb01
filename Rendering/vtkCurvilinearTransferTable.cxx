// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearTransferTable.h"

#include "PreIntegrationKernel.h"

#include "vtkColorTransferFunction.h"
#include "vtkCurvilinearTextureAtlas.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkCurvilinearTransferTable::vtkCurvilinearTransferTable() = default;
vtkCurvilinearTransferTable::~vtkCurvilinearTransferTable() = default;

vtkTextureObject* vtkCurvilinearTransferTable::GetTexture() const
{
  return this->Texture;
}

std::string vtkCurvilinearTransferTable::ShaderDeclaration()
{
  return "const float transferTableSize = " + std::to_string(TableSize) +
    ".0;\n"
    "vec2 transferTableCoordinate(float u)\n"
    "{\n"
    "  return vec2(u * ((transferTableSize - 1.0) / transferTableSize) +\n"
    "    0.5 / transferTableSize, 0.5);\n"
    "}\n"
    "vec2 preIntegratedCoordinate(float front, float back)\n"
    "{\n"
    "  return vec2(front, back) * ((transferTableSize - 1.0) / transferTableSize) +\n"
    "    0.5 / transferTableSize;\n"
    "}\n";
}

void vtkCurvilinearTransferTable::Update(vtkOpenGLRenderWindow* window,
  vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity, const double scalarRange[2],
  const double colorRange[2], double exponent, vtkMTimeType time, bool preIntegrate)
{
  const double ranges[4] = { scalarRange[0], scalarRange[1], colorRange[0], colorRange[1] };
  if (this->Texture && time <= this->BuildTime && exponent == this->Exponent &&
    std::equal(ranges, ranges + 4, this->Ranges) &&
    preIntegrate == (this->PreIntegrated != nullptr))
  {
    return;
  }
  std::vector<float> rgb(3 * TableSize), a(TableSize), rgba(4 * TableSize);
  color->GetTable(colorRange[0], colorRange[1], TableSize, rgb.data());
  opacity->GetTable(scalarRange[0], scalarRange[1], TableSize, a.data());
  for (int i = 0; i < TableSize; ++i)
  {
    rgba[4 * i] = rgb[3 * i];
    rgba[4 * i + 1] = rgb[3 * i + 1];
    rgba[4 * i + 2] = rgb[3 * i + 2];
    rgba[4 * i + 3] = static_cast<float>(
      1.0 - std::pow(1.0 - std::min(std::max(double(a[i]), 0.0), 1.0), exponent));
  }
  if (!this->Texture || this->Texture->GetContext() != window)
  {
    this->Texture = vtkCurvilinearTextureAtlas::NewClampedLinearTexture(window);
  }
  this->Texture->Create2DFromRaw(TableSize, 1, 4, VTK_FLOAT, rgba.data());
  this->Table = rgba;
  this->PreIntegrated = nullptr;
  if (preIntegrate)
  {
    std::vector<float> table = curviflow::PreIntegratedTable(rgb, a, exponent);
    this->PreIntegrated = vtkCurvilinearTextureAtlas::NewClampedLinearTexture(window);
    this->PreIntegrated->Create2DFromRaw(TableSize, TableSize, 4, VTK_FLOAT, table.data());
  }
  this->BuildTime = time;
  this->Exponent = exponent;
  std::copy(ranges, ranges + 4, this->Ranges);
}

vtkTextureObject* vtkCurvilinearTransferTable::UpdateGradientOpacity(
  vtkOpenGLRenderWindow* window, vtkPiecewiseFunction* gradient, double range[2])
{
  gradient->GetRange(range);
  if (!(range[1] > range[0]))
  {
    range[0] = 0.0;
    range[1] = 1.0;
  }
  if (this->Gradient && gradient->GetMTime() <= this->GradientTime)
  {
    return this->Gradient;
  }
  std::vector<float> table(TableSize);
  gradient->GetTable(range[0], range[1], TableSize, table.data());
  this->Gradient = vtkCurvilinearTextureAtlas::NewClampedLinearTexture(window);
  this->Gradient->Create2DFromRaw(TableSize, 1, 1, VTK_FLOAT, table.data());
  this->GradientTime = gradient->GetMTime();
  return this->Gradient;
}

void vtkCurvilinearTransferTable::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Gradient)
  {
    this->Gradient->ReleaseGraphicsResources(window);
    this->Gradient = nullptr;
  }
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
    this->Texture = nullptr;
  }
  if (this->PreIntegrated)
  {
    this->PreIntegrated->ReleaseGraphicsResources(window);
    this->PreIntegrated = nullptr;
  }
  this->BuildTime = 0;
}
