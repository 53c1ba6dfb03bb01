// SPDX-License-Identifier: BSD-3-Clause
// vtkCurvilinearSliceMapper on bad input: no texture and no scalar, a texture that does not
// cover the grid's index space, an empty grid, a non-structured input, multiblock mismatches,
// a non-finite point, boundary subdivision of a 2D grid. Each
// gives an error and draws nothing; none crashes. Then a valid setup renders.
#include "CurviFlowSliceScene.h"
#include "CurviFlowTestMacros.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkCurvilinearSliceMapper.h"

#include "vtkColorTransferFunction.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"
#include "vtkTestErrorObserver.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <string>

namespace
{
struct Scene : cftest::SliceScene
{
  vtkNew<vtkTest::ErrorObserver> Errors;
  Scene()
  {
    this->Mapper->AddObserver(vtkCommand::ErrorEvent, this->Errors);
    this->Mapper->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Errors);
  }
  /// Render; true when an error containing @p expected was reported and nothing was drawn.
  bool Fails(const std::string& expected)
  {
    this->Errors->Clear();
    this->Renderer->ResetCamera();
    this->Window->Render();
    const bool ok = this->Errors->GetError() &&
      this->Errors->GetErrorMessage().find(expected) != std::string::npos &&
      this->Mapper->GetLastTriangleCount() == 0;
    if (!ok)
      std::cerr << "expected '" << expected << "', got '" << this->Errors->GetErrorMessage()
                << "', triangles " << this->Mapper->GetLastTriangleCount() << std::endl;
    return ok;
  }
};

/// No texture and no scalar on the grid.
int TestNoTextureNoScalar(vtkCurvilinearFlowSource* src)
{
  Scene s;
  vtkNew<vtkStructuredGrid> g;
  g->DeepCopy(src->GetOutput());
  g->GetPointData()->Initialize();
  s.Mapper->SetInputData(g);
  CF_CHECK(s.Fails("Nothing to render"));
  return EXIT_SUCCESS;
}

/// A texture that does not cover the grid's index space (flat where the grid is not).
int TestTextureNotCoveringGrid(vtkCurvilinearFlowSource* src)
{
  Scene s;
  s.Mapper->SetInputData(src->GetOutput());
  vtkNew<vtkImageData> tex;
  tex->SetDimensions(8, 17, 1);
  vtkNew<vtkFloatArray> v;
  v->SetNumberOfTuples(8 * 17);
  v->FillValue(0.5f);
  tex->GetPointData()->SetScalars(v);
  s.Mapper->SetTextureData(tex);
  CF_CHECK(s.Fails("do not cover the grid"));
  return EXIT_SUCCESS;
}

/// An empty grid.
int TestEmptyGrid(vtkCurvilinearFlowSource*)
{
  Scene s;
  vtkNew<vtkStructuredGrid> empty;
  s.Mapper->SetInputData(empty);
  CF_CHECK(s.Fails("empty"));
  return EXIT_SUCCESS;
}

/// A non-structured input.
int TestNonStructuredInput(vtkCurvilinearFlowSource*)
{
  Scene s;
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 4, 4);
  s.Mapper->SetInputData(static_cast<vtkDataSet*>(image.GetPointer()));
  CF_CHECK(s.Fails("vtkStructuredGrid"));
  return EXIT_SUCCESS;
}

/// A multiblock grid with a single image as its texture, and with a block that is not a
/// structured grid.
int TestMultiBlockMismatch(vtkCurvilinearFlowSource* src)
{
  Scene s;
  vtkNew<vtkMultiBlockDataSet> mb;
  mb->SetNumberOfBlocks(2);
  mb->SetBlock(0, src->GetOutput());
  mb->SetBlock(1, src->GetOutput());
  s.Mapper->SetInputDataObject(mb);
  vtkNew<vtkImageData> tex;
  tex->SetDimensions(8, 17, 4);
  vtkNew<vtkFloatArray> v;
  v->SetNumberOfTuples(8 * 17 * 4);
  v->FillValue(0.5f);
  tex->GetPointData()->SetScalars(v);
  s.Mapper->SetTextureData(tex);
  CF_CHECK(s.Fails("needs a multiblock texture"));
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 4, 4);
  mb->SetBlock(1, image);
  s.Mapper->RemoveAllInputConnections(1);
  CF_CHECK(s.Fails("vtkStructuredGrid or a multiblock of them"));
  return EXIT_SUCCESS;
}

/// A non-finite grid point.
int TestNonFinitePoint(vtkCurvilinearFlowSource* src)
{
  Scene s;
  vtkNew<vtkStructuredGrid> g;
  g->DeepCopy(src->GetOutput());
  g->GetPoints()->SetPoint(5, std::nan(""), 0.0, 0.0);
  s.Mapper->SetInputData(g);
  CF_CHECK(s.Fails("is not finite"));
  // A NaN property (VTK's set macros pass it): an error naming it, nothing drawn.
  vtkNew<vtkStructuredGrid> good;
  good->DeepCopy(src->GetOutput());
  s.Mapper->SetInputData(good);
  s.Mapper->SetSampleDistance(std::nan(""));
  CF_CHECK(s.Fails("The property SampleDistance is not a finite number"));
  s.Mapper->SetSampleDistance(0.0);
  s.Mapper->SetOpacityModulationRange(0.0, std::nan(""));
  CF_CHECK(s.Fails("The property OpacityModulationRange is not a finite number"));
  s.Mapper->SetOpacityModulationRange(0.0, 0.0);
  // A colour array shorter than the points (it was read past its end).
  vtkNew<vtkFloatArray> scalars;
  scalars->SetNumberOfTuples(good->GetNumberOfPoints());
  scalars->FillValue(0.5f);
  good->GetPointData()->SetScalars(scalars);
  vtkNew<vtkFloatArray> shortArray;
  shortArray->SetName("Short");
  shortArray->SetNumberOfTuples(good->GetNumberOfPoints() - 5);
  shortArray->FillValue(1.0f);
  good->GetPointData()->AddArray(shortArray);
  s.Mapper->SetColorArrayName("Short");
  CF_CHECK(s.Fails("the point array 'Short' has"));
  s.Mapper->SetColorArrayName(nullptr);
  return EXIT_SUCCESS;
}

/// A flat (2D) grid: boundary subdivision, per-cell slicing and the reference refuse it.
int TestFlatBoundarySubdivision(vtkCurvilinearFlowSource*)
{
  Scene s;
  vtkNew<vtkCurvilinearFlowSource> flat;
  flat->SetCaseToCylinder();
  flat->SetDimensions(8, 17, 1);
  flat->Update();
  vtkNew<vtkStructuredGrid> g;
  g->DeepCopy(flat->GetOutput());
  vtkNew<vtkFloatArray> one;
  one->SetNumberOfTuples(g->GetNumberOfPoints());
  one->FillValue(1.0f);
  g->GetPointData()->SetScalars(one);
  s.Mapper->SetInputData(g);
  s.Mapper->SetModeToBoundarySubdivision();
  CF_CHECK(s.Fails("needs 3D grid blocks"));
  // Per cell it would draw nothing: an error too, not a blank picture.
  s.Mapper->SetMode(vtkCurvilinearSliceMapper::PER_CELL);
  CF_CHECK(s.Fails("Slicing needs 3D grid blocks: this block has 8x17x1 nodes"));
  // The exact reference refuses it as well.
  s.Mapper->SetModeToReference();
  CF_CHECK(s.Fails("Slicing needs 3D grid blocks: this block has 8x17x1 nodes"));
  return EXIT_SUCCESS;
}

/// And a valid one renders: the grid's own scalar (no texture), per cell then clustered.
int TestValidInputRenders(vtkCurvilinearFlowSource* src)
{
  Scene s;
  vtkNew<vtkStructuredGrid> g;
  g->DeepCopy(src->GetOutput());
  vtkNew<vtkFloatArray> r;
  r->SetName("radius");
  r->SetNumberOfTuples(g->GetNumberOfPoints());
  for (vtkIdType p = 0; p < g->GetNumberOfPoints(); ++p)
  {
    double x[3];
    g->GetPoint(p, x);
    r->SetValue(p, float(std::sqrt(x[0] * x[0] + x[1] * x[1]) / 2.0));
  }
  g->GetPointData()->SetScalars(r);
  s.Mapper->SetInputData(g);
  s.Renderer->ResetCamera();
  s.Window->Render();
  const vtkIdType perCell = s.Mapper->GetLastTriangleCount();
  s.Mapper->SetMode(vtkCurvilinearSliceMapper::CLUSTERED);
  s.Mapper->SetClusterSize(7, 4, 3);
  s.Window->Render();
  const vtkIdType clustered = s.Mapper->GetLastTriangleCount();
  std::cout << "triangles: per cell " << perCell << ", clustered 7x4x3 " << clustered << std::endl;
  CF_CHECK(!s.Errors->GetError() && perCell > 4 * clustered && clustered > 0);
  s.Mapper->ReleaseGraphicsResources(s.Window);
  s.Window->Render(); // resources are re-created
  CF_CHECK(s.Mapper->GetLastTriangleCount() == clustered);
  return EXIT_SUCCESS;
}
}

int TestSliceMapperBadInput(int, char*[])
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToCylinder();
  src->SetDimensions(8, 17, 4);
  src->Update();

  for (int (*test)(vtkCurvilinearFlowSource*) : { TestNoTextureNoScalar, TestTextureNotCoveringGrid,
         TestEmptyGrid, TestNonStructuredInput, TestMultiBlockMismatch, TestNonFinitePoint,
         TestFlatBoundarySubdivision, TestValidInputRenders })
    if (test(src) != EXIT_SUCCESS)
      return EXIT_FAILURE;
  return EXIT_SUCCESS;
}
