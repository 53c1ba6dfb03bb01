// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearTextureAtlas.h"

#include "vtkStructuredGrid.h"

#include "vtkAbstractMapper.h"

#include "vtkPointData.h"

#include "vtkDataSet.h"

#include "vtkVolumeMapper.h"

#include "ShadingBasisKernel.h"
#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkSMPTools.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>

namespace
{
/// Component 0, or the magnitude of the tuple, of every tuple; non-finite values become 0.
struct NodeValueWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, bool magnitude, float* out)
  {
    const auto tuples = vtk::DataArrayTupleRange(array);
    const int nc = tuples.GetTupleSize();
    for (const auto tuple : tuples)
    {
      double v = 0.0;
      if (magnitude && nc > 1)
      {
        for (int c = 0; c < nc; ++c)
        {
          const double x = static_cast<double>(tuple[c]);
          v += x * x;
        }
        v = std::sqrt(v);
      }
      else
      {
        v = static_cast<double>(tuple[0]);
      }
      *out++ = std::isfinite(v) ? static_cast<float>(v) : 0.0f;
    }
  }
};
}

void vtkCurvilinearTextureAtlas::NodeValues(
  vtkDataArray* array, bool magnitude, std::vector<float>& values)
{
  values.resize(static_cast<std::size_t>(array->GetNumberOfTuples()));
  NodeValueWorker worker;
  if (!vtkArrayDispatch::Dispatch::Execute(array, worker, magnitude, values.data()))
  {
    worker(array, magnitude, values.data());
  }
}

vtkCurvilinearTextureAtlas::vtkCurvilinearTextureAtlas() = default;
vtkCurvilinearTextureAtlas::~vtkCurvilinearTextureAtlas() = default;

vtkTextureObject* vtkCurvilinearTextureAtlas::GetTexture() const
{
  return this->Texture;
}

bool vtkCurvilinearTextureAtlas::FitsContext(vtkOpenGLRenderWindow* window, std::string& error)
{
  if (this->MaximumSize == 0)
  {
    window->MakeCurrent();
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxSize);
    this->MaximumSize = maxSize;
  }
  const int* d = this->Dims.data();
  if (d[0] <= this->MaximumSize && d[1] <= this->MaximumSize && d[2] <= this->MaximumSize)
  {
    return true;
  }
  error = "a " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]) +
    " 3D texture; this OpenGL allows " + std::to_string(this->MaximumSize) + " per axis.";
  return false;
}

void vtkCurvilinearTextureAtlas::Upload(
  const std::vector<Block>& blocks, bool magnitude, std::vector<float>& values)
{
  const int* ad = this->Dims.data();
  values.assign(std::size_t(ad[0]) * ad[1] * ad[2], 0.0f);
  std::vector<float> block;
  this->Range[0] = VTK_DOUBLE_MAX;
  this->Range[1] = -VTK_DOUBLE_MAX;
  NodeValueWorker worker;
  for (std::size_t b = 0; b < blocks.size(); ++b)
  {
    const int* d = blocks[b].Dims.data();
    vtkDataArray* array = blocks[b].Array;
    block.resize(static_cast<std::size_t>(array->GetNumberOfTuples()));
    if (!vtkArrayDispatch::Dispatch::Execute(array, worker, magnitude, block.data()))
    {
      worker(array, magnitude, block.data());
    }
    for (int k = 0; k < d[2]; ++k)
    {
      for (int j = 0; j < d[1]; ++j)
      {
        std::copy_n(&block[(std::size_t(k) * d[1] + j) * d[0]], d[0],
          &values[(std::size_t(this->Z0[b] + k) * ad[1] + j) * ad[0]]);
      }
    }
    const auto minMax = std::minmax_element(block.begin(), block.end());
    if (minMax.first != block.end())
    {
      this->Range[0] = std::min(this->Range[0], double(*minMax.first));
      this->Range[1] = std::max(this->Range[1], double(*minMax.second));
    }
  }
}

bool vtkCurvilinearTextureAtlas::Update(vtkOpenGLRenderWindow* window,
  const std::vector<Block>& blocks, bool magnitude, bool differences, vtkMTimeType dataTime,
  std::string& error)
{
  std::array<int, 3> dims{ { 1, 1, 0 } };
  std::vector<int> z0;
  std::vector<vtkDataArray*> arrays;
  for (const Block& b : blocks)
  {
    z0.push_back(dims[2]);
    dims[0] = std::max(dims[0], b.Dims[0]);
    dims[1] = std::max(dims[1], b.Dims[1]);
    dims[2] += b.Dims[2];
    arrays.push_back(b.Array);
  }
  const bool sameLayout = this->Texture && dims == this->Dims && z0 == this->Z0;
  this->Dims = dims;
  this->Z0 = z0;
  if (!this->FitsContext(window, error))
  {
    return false;
  }
  if (sameLayout && dataTime <= this->UploadTime && arrays == this->Arrays &&
    magnitude == this->Magnitude && differences == this->Differences)
  {
    return true;
  }
  std::vector<float> values, packed;
  this->Upload(blocks, magnitude, values);
  if (differences)
  {
    packed.resize(4 * values.size());
    vtkSMPTools::For(0, vtkIdType(values.size()),
      [&](vtkIdType begin, vtkIdType end) {
        curviflow::PackValueAndDifferences(values.data(), dims.data(), begin, end, packed.data());
      });
  }
  vtkSmartPointer<vtkTextureObject> tex = NewClampedLinearTexture(window);
  if (!tex->Create3DFromRaw(dims[0], dims[1], dims[2], differences ? 4 : 1, VTK_FLOAT,
        differences ? packed.data() : values.data()))
  {
    error = "Cannot create the 3D texture of " + std::to_string(dims[0]) + "x" +
      std::to_string(dims[1]) + "x" + std::to_string(dims[2]) + " texels.";
    this->Texture = nullptr;
    return false;
  }
  this->Texture = tex;
  this->UploadTime = dataTime;
  this->Arrays = arrays;
  this->Magnitude = magnitude;
  this->Differences = differences;
  return true;
}

vtkSmartPointer<vtkTextureObject> vtkCurvilinearTextureAtlas::NewClampedLinearTexture(
  vtkOpenGLRenderWindow* window)
{
  auto tex = vtkSmartPointer<vtkTextureObject>::New();
  tex->SetContext(window);
  tex->SetWrapS(vtkTextureObject::ClampToEdge);
  tex->SetWrapT(vtkTextureObject::ClampToEdge);
  tex->SetWrapR(vtkTextureObject::ClampToEdge);
  tex->SetMinificationFilter(vtkTextureObject::Linear);
  tex->SetMagnificationFilter(vtkTextureObject::Linear);
  return tex;
}

bool vtkCurvilinearTextureAtlas::UpdateNodeArray(vtkOpenGLRenderWindow* window,
  const std::vector<vtkCurvilinearSliceGeometry::Block>& blocks, const char* name,
  std::string& error)
{
  vtkMTimeType time = 0;
  std::vector<Block> atlasBlocks;
  for (const auto& blk : blocks)
  {
    vtkDataArray* a = blk.Grid->GetPointData()->GetArray(name);
    if (!a)
    {
      error = std::string("the grid has no point array '") + name + "'.";
      return false;
    }
    if (a->GetNumberOfTuples() != blk.Grid->GetNumberOfPoints())
    {
      error = std::string("the point array '") + name + "' has " +
        std::to_string(a->GetNumberOfTuples()) + " values for " +
        std::to_string(blk.Grid->GetNumberOfPoints()) + " points.";
      return false;
    }
    Block ab;
    ab.Array = a;
    std::copy(blk.Dims, blk.Dims + 3, ab.Dims.begin());
    atlasBlocks.push_back(ab);
    time = std::max({ time, a->GetMTime(), blk.Grid->GetMTime() });
  }
  if (!this->Update(window, atlasBlocks, true, false, time, error))
  {
    error = "the array's values need " + error;
    return false;
  }
  return true;
}

void vtkCurvilinearTextureAtlas::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
    this->Texture = nullptr;
  }
  this->UploadTime = 0;
  this->Arrays.clear();
  this->MaximumSize = 0;
}

vtkDataArray* vtkCurvilinearTextureAtlas::RenderedScalars(
  vtkVolumeMapper* m, vtkDataSet* ds, int& cellFlag)
{
  cellFlag = 0;
  vtkDataArray* s = vtkAbstractMapper::GetScalars(
    ds, m->GetScalarMode(), m->GetArrayAccessMode(), m->GetArrayId(), m->GetArrayName(), cellFlag);
  if (!s && m->GetScalarMode() == VTK_SCALAR_MODE_DEFAULT &&
    ds->GetPointData()->GetNumberOfArrays() > 0)
  {
    s = ds->GetPointData()->GetArray(0);
  }
  return s;
}
