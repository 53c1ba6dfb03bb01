// SPDX-License-Identifier: BSD-3-Clause
// The largest difference of two textures' values, for tests that assert two routes give the
// same texture.
#ifndef CurviFlowTextureCompare_h
#define CurviFlowTextureCompare_h

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>

namespace cftest
{
/// The largest |a - b| of the active point scalars of two images, or of the blocks of two
/// multi-blocks of images (infinity when they do not match).
inline double MaxTextureDifference(vtkDataObject* a, vtkDataObject* b)
{
  auto* ma = vtkMultiBlockDataSet::SafeDownCast(a);
  auto* mb = vtkMultiBlockDataSet::SafeDownCast(b);
  if (ma || mb)
  {
    if (!ma || !mb || ma->GetNumberOfBlocks() != mb->GetNumberOfBlocks())
      return HUGE_VAL;
    double m = 0.0;
    for (unsigned int i = 0; i < ma->GetNumberOfBlocks(); ++i)
      m = std::max(m, MaxTextureDifference(ma->GetBlock(i), mb->GetBlock(i)));
    return m;
  }
  auto* ia = vtkImageData::SafeDownCast(a);
  auto* ib = vtkImageData::SafeDownCast(b);
  vtkDataArray* x = ia ? ia->GetPointData()->GetScalars() : nullptr;
  vtkDataArray* y = ib ? ib->GetPointData()->GetScalars() : nullptr;
  if (!x || !y || x->GetNumberOfTuples() != y->GetNumberOfTuples())
    return HUGE_VAL;
  double m = 0.0;
  for (vtkIdType i = 0; i < x->GetNumberOfTuples(); ++i)
    m = std::max(m, std::abs(x->GetTuple1(i) - y->GetTuple1(i)));
  return m;
}
} // namespace cftest

#endif
