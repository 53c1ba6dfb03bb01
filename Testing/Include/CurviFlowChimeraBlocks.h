// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowChimeraBlocks.h
 * @brief Tests' overlapping (Chimera) box blocks in a uniform flow along x, with fringe node
 * layers (IBlank -1) and a linear texture that the flow transports exactly; shared by the CPU
 * and GPU Chimera tests.
 */
#ifndef CurviFlowChimeraBlocks_h
#define CurviFlowChimeraBlocks_h

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"

namespace cftest
{
namespace chimera
{
constexpr int NodesY = 6, NodesZ = 5, Steps = 10;
constexpr double Spacing = 0.1, TimeStep = 0.05; // half a cell per step
constexpr double Travel = Steps * TimeStep;

/// A box block of @p nx nodes from x0 along x (unit velocity along x), IBlank -1 on its first
/// @p fringe node layers, 1 elsewhere.
inline vtkSmartPointer<vtkStructuredGrid> Block(double x0, int nx, int fringe)
{
  auto g = vtkSmartPointer<vtkStructuredGrid>::New();
  g->SetDimensions(nx, NodesY, NodesZ);
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> v;
  v->SetName("Velocity");
  v->SetNumberOfComponents(3);
  vtkNew<vtkIntArray> iblank;
  iblank->SetName("IBlank");
  for (int k = 0; k < NodesZ; ++k)
    for (int j = 0; j < NodesY; ++j)
      for (int i = 0; i < nx; ++i)
      {
        p->InsertNextPoint(x0 + Spacing * i, 0.2 * j, 0.25 * k);
        v->InsertNextTuple3(1.0, 0.0, 0.0);
        iblank->InsertNextValue(i < fringe ? -1 : 1);
      }
  g->SetPoints(p);
  g->GetPointData()->SetVectors(v);
  g->GetPointData()->AddArray(iblank);
  return g;
}

/// The linear texture.
inline double Texture(double x)
{
  return 0.25 * (x + 1.0);
}

/// The linear texture on @p image's texels (one per node of @p grid).
inline vtkSmartPointer<vtkImageData> Linear(vtkImageData* image, vtkStructuredGrid* grid)
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->CopyStructure(image);
  vtkNew<vtkFloatArray> s;
  s->SetNumberOfTuples(grid->GetNumberOfPoints());
  for (vtkIdType n = 0; n < grid->GetNumberOfPoints(); ++n)
    s->SetValue(n, float(Texture(grid->GetPoint(n)[0])));
  img->GetPointData()->SetScalars(s);
  return img;
}

/// Block 0 over x in [-0.5, 1.2] and block 1 over [0.85, 1.85], offset by half a cell, its
/// first two node layers fringe (the inflow at x = -0.5 reaches 10 cells in 10 steps: not to
/// block 1).
inline vtkSmartPointer<vtkMultiBlockDataSet> OverlappingBlocks()
{
  auto grids = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  grids->SetBlock(0, Block(-0.5, 18, 0));
  grids->SetBlock(1, Block(0.85, 11, 2));
  return grids;
}

/// The linear texture on every block of @p images (C-Space images of @p grids).
inline vtkSmartPointer<vtkMultiBlockDataSet> LinearTextures(
  vtkMultiBlockDataSet* grids, vtkMultiBlockDataSet* images)
{
  auto initial = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  for (unsigned b = 0; b < grids->GetNumberOfBlocks(); ++b)
    initial->SetBlock(b,
      Linear(vtkImageData::SafeDownCast(images->GetBlock(b)),
        vtkStructuredGrid::SafeDownCast(grids->GetBlock(b))));
  return initial;
}
} // namespace chimera
} // namespace cftest

#endif
