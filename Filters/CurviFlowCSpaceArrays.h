// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowCSpaceArrays.h
 * @brief vtkCToCSpaceResample's output point arrays (private to the Filters module).
 */
#ifndef CurviFlowCSpaceArrays_h
#define CurviFlowCSpaceArrays_h

#include "CSpaceTransformKernel.h"
#include "CurviFlowFieldContract.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

namespace curviflow
{

template <typename ArrayT>
vtkSmartPointer<ArrayT> NewArray(const char* name, int components, vtkIdType tuples)
{
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  return a;
}

/// The point arrays of the C-Space image (see the class documentation).
struct TextureArrays
{
  bool Double = false;
  vtkSmartPointer<vtkDataArray> Velocity, Determinant, Condition;
  vtkSmartPointer<vtkUnsignedCharArray> Valid, Flags;

  /// New arrays, or the ones of @p previous (the output's point data before it was cleared)
  /// where @p reuse and nothing but @p previous holds an array of the same type and size.
  TextureArrays(bool dbl, vtkIdType numTexels, vtkPointData* previous, bool reuse)
    : Double(dbl)
  {
    namespace names = curviflow::names;
    if (dbl)
    {
      this->Velocity = Take<vtkDoubleArray>(previous, reuse, names::CSpaceVelocity, 3, numTexels);
      this->Determinant =
        Take<vtkDoubleArray>(previous, reuse, names::JacobianDeterminant, 1, numTexels);
      this->Condition =
        Take<vtkDoubleArray>(previous, reuse, names::ReciprocalCondition, 1, numTexels);
    }
    else
    {
      this->Velocity = Take<vtkFloatArray>(previous, reuse, names::CSpaceVelocity, 3, numTexels);
      this->Determinant =
        Take<vtkFloatArray>(previous, reuse, names::JacobianDeterminant, 1, numTexels);
      this->Condition =
        Take<vtkFloatArray>(previous, reuse, names::ReciprocalCondition, 1, numTexels);
    }
    this->Valid = Take<vtkUnsignedCharArray>(previous, reuse, names::ValidMask, 1, numTexels);
    this->Flags = Take<vtkUnsignedCharArray>(previous, reuse, names::QualityFlags, 1, numTexels);
  }

  template <typename ArrayT>
  static vtkSmartPointer<ArrayT> Take(
    vtkPointData* previous, bool reuse, const char* name, int components, vtkIdType tuples)
  {
    // Held by @p previous alone: reference count 1 (no consumer shares it).
    auto old = reuse ? ArrayT::SafeDownCast(previous->GetArray(name)) : nullptr;
    if (old && old->GetReferenceCount() == 1 && old->GetNumberOfComponents() == components &&
      old->GetNumberOfTuples() == tuples)
    {
      old->Modified();
      return old;
    }
    return NewArray<ArrayT>(name, components, tuples);
  }

  /// Resample texels [b, e) (ResampleTexels in the arrays' precision).
  void Resample(const curviflow::StructuredGrid& grid, const curviflow::NodeField& nodes,
    const std::uint8_t* cellFlags, const curviflow::TextureAxis axes[3], vtkIdType b, vtkIdType e)
  {
    std::uint8_t* pm = this->Valid->GetPointer(0);
    std::uint8_t* pf = this->Flags->GetPointer(0);
    if (this->Double)
    {
      curviflow::ResampleTexels<double>(grid, nodes, cellFlags, axes, b, e,
        static_cast<double*>(this->Velocity->GetVoidPointer(0)),
        static_cast<double*>(this->Determinant->GetVoidPointer(0)),
        static_cast<double*>(this->Condition->GetVoidPointer(0)), pm, pf);
    }
    else
    {
      curviflow::ResampleTexels<float>(grid, nodes, cellFlags, axes, b, e,
        static_cast<float*>(this->Velocity->GetVoidPointer(0)),
        static_cast<float*>(this->Determinant->GetVoidPointer(0)),
        static_cast<float*>(this->Condition->GetVoidPointer(0)), pm, pf);
    }
  }

  void AddTo(vtkPointData* pd) const
  {
    pd->SetVectors(this->Velocity);
    pd->AddArray(this->Determinant);
    pd->AddArray(this->Condition);
    pd->AddArray(this->Valid);
    pd->AddArray(this->Flags);
  }
};

} // namespace curviflow

#endif
