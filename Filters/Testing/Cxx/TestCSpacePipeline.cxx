// SPDX-License-Identifier: BSD-3-Clause
// Pipeline behaviour of vtkCToCSpaceResample: blanking (IBlank, vtkGhostType), multiblock
// input, pipeline information, progress, thread-count determinism, manual periodicity,
// 2D grids, and a round trip through a .vti file.
#include "CSpaceTestUtilities.h"
#include "CurviFlowXMLWriting.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"

#include "vtkCallbackCommand.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"
#include "vtkTestUtilities.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"

#include <vector>

namespace
{
std::vector<double> Progress;
void OnProgress(vtkObject*, unsigned long, void*, void* data)
{
  Progress.push_back(*static_cast<double*>(data));
}

bool SameArrays(vtkImageData* a, vtkImageData* b)
{
  for (const char* name :
    { "CSpaceVelocity", "JacobianDeterminant", "ReciprocalCondition", "ValidMask", "QualityFlags" })
  {
    vtkDataArray* x = a->GetPointData()->GetArray(name);
    vtkDataArray* y = b->GetPointData()->GetArray(name);
    if (!x || !y || x->GetNumberOfTuples() != y->GetNumberOfTuples() ||
      x->GetNumberOfComponents() != y->GetNumberOfComponents())
      return false;
    for (vtkIdType t = 0; t < x->GetNumberOfTuples(); ++t)
      for (int c = 0; c < x->GetNumberOfComponents(); ++c)
        if (x->GetComponent(t, c) != y->GetComponent(t, c))
          return false;
  }
  return true;
}

/// Texels of @p img whose ValidMask is 0.
vtkIdType CountInvalid(vtkImageData* img)
{
  vtkDataArray* mask = img->GetPointData()->GetArray("ValidMask");
  vtkIdType invalid = 0;
  for (vtkIdType t = 0; t < mask->GetNumberOfTuples(); ++t)
    invalid += mask->GetTuple1(t) == 0.0;
  return invalid;
}

/// IBlank on @p grid (the input of @p f): 0 is a hole, negative values are valid fringe points.
int CheckIBlank(vtkStructuredGrid* grid, vtkCToCSpaceResample* f)
{
  vtkNew<vtkIntArray> iblank;
  iblank->SetName("IBlank");
  iblank->SetNumberOfTuples(grid->GetNumberOfPoints());
  iblank->FillValue(1);
  const vtkIdType hole = (vtkIdType(3) * 7 + 3) * 8 + 3, fringe = hole + 1;
  iblank->SetValue(hole, 0);
  iblank->SetValue(fringe, -1);
  grid->GetPointData()->AddArray(iblank);
  f->Update();
  vtkImageData* img = vtkImageData::SafeDownCast(f->GetOutputDataObject(0));
  CF_CHECK(cftest::FieldCount(img, "BlankedNodes") == 1);
  vtkDataArray* mask = img->GetPointData()->GetArray("ValidMask");
  CF_CHECK(mask->GetTuple1(hole) == 0.0 && mask->GetTuple1(fringe) == 1.0);
  CF_CHECK(mask->GetRange()[0] == 0.0);
  CF_CHECK(CountInvalid(img) == 1);
  CF_CHECK(img->GetPointData()->GetArray("CSpaceVelocity")->GetComponent(hole, 0) == 0.0);
  // Next to the hole the differences turn one-sided and stay exact on an affine grid.
  vtkDataArray* vel = img->GetPointData()->GetArray("CSpaceVelocity");
  vtkDataArray* ex = grid->GetPointData()->GetArray("ExactIndexVelocity");
  vtkDataArray* sc = img->GetFieldData()->GetArray("TextureVelocityScale");
  for (vtkIdType n : { hole - 1, hole + 1, hole - 8, hole + 56 })
    for (int a = 0; a < 3; ++a)
      CF_CHECK(std::abs(vel->GetComponent(n, a) / sc->GetTuple1(a) - ex->GetComponent(n, a)) <=
        1e-12 * std::abs(ex->GetComponent(n, a)) + 1e-13);
  // Oversampled: the hole invalidates every texel whose stencil touches it (3x3x3 texels).
  f->SetSamplingFactor(2.0);
  f->Update();
  const vtkIdType invalid = CountInvalid(vtkImageData::SafeDownCast(f->GetOutputDataObject(0)));
  CF_CHECK_MSG(invalid == 27, invalid);
  f->SetSamplingFactor(1.0);
  // Blanking off: everything valid.
  f->UseBlankingOff();
  f->Update();
  img = vtkImageData::SafeDownCast(f->GetOutputDataObject(0));
  CF_CHECK(img->GetPointData()->GetArray("ValidMask")->GetRange()[0] == 1.0);
  f->UseBlankingOn();
  return EXIT_SUCCESS;
}

/// vtkGhostType on @p grid: hidden points are holes, hidden cells invalidate their texels.
int CheckGhostArrays(vtkStructuredGrid* grid, vtkCToCSpaceResample* f)
{
  grid->GetPointData()->RemoveArray("IBlank");
  grid->AllocatePointGhostArray();
  grid->GetPointGhostArray()->SetValue(5, vtkDataSetAttributes::HIDDENPOINT);
  grid->AllocateCellGhostArray();
  const vtkIdType hiddenCell = (vtkIdType(2) * 6 + 2) * 7 + 2;
  grid->GetCellGhostArray()->SetValue(hiddenCell, vtkDataSetAttributes::HIDDENCELL);
  f->SetSamplingFactor(2.0);
  f->Update();
  vtkImageData* img = vtkImageData::SafeDownCast(f->GetOutputDataObject(0));
  CF_CHECK(cftest::FieldCount(img, "BlankedNodes") == 1);
  CF_CHECK(cftest::FieldCount(img, "HiddenCells") == 1);
  int td[3];
  img->GetDimensions(td);
  const vtkIdType inside = (vtkIdType(5) * td[1] + 5) * td[0] + 5; // xi = 2.5: cell (2,2,2)
  CF_CHECK(img->GetPointData()->GetArray("ValidMask")->GetTuple1(inside) == 0.0);
  CF_CHECK(img->GetPointData()->GetArray("ValidMask")->GetTuple1(inside + 4) == 1.0);
  f->SetSamplingFactor(1.0);
  return EXIT_SUCCESS;
}

/// Pipeline information: whole extent and spacing are known before execution.
int CheckPipelineInformation(vtkCToCSpaceResample* fc)
{
  fc->UpdateInformation();
  int ext[6];
  fc->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), ext);
  CF_CHECK(ext[1] == 18 && ext[3] == 48 && ext[5] == 6);
  return EXIT_SUCCESS;
}

/**
 * Re-execution refills the output arrays nobody else holds (same objects, new values, a newer
 * MTime), leaves an array a consumer holds untouched, and gives the same texture as a filter
 * that keeps no workspace.
 */
int CheckWorkspaceReuse()
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToSheared();
  src->SetDimensions(9, 8, 7);
  vtkNew<vtkCToCSpaceResample> keep, fresh;
  keep->SetInputConnection(src->GetOutputPort());
  fresh->SetInputConnection(src->GetOutputPort());
  fresh->KeepWorkspaceOff();
  keep->Update();
  auto out = vtkImageData::SafeDownCast(keep->GetOutputDataObject(0));
  vtkDataArray* first = out->GetPointData()->GetArray("JacobianDeterminant");
  const vtkMTimeType firstTime = first->GetMTime();
  const double before = first->GetTuple1(10);
  src->SetCaseToCylinder(); // same size, other geometry
  keep->Update();
  vtkDataArray* second = out->GetPointData()->GetArray("JacobianDeterminant");
  CF_CHECK(second == first && second->GetMTime() > firstTime);
  CF_CHECK(second->GetTuple1(10) != before);
  fresh->Update();
  CF_CHECK(SameArrays(out, vtkImageData::SafeDownCast(fresh->GetOutputDataObject(0))));
  // A consumer's reference: the next execution writes new arrays.
  vtkSmartPointer<vtkDataArray> held = second;
  const double heldValue = held->GetTuple1(10);
  src->SetCaseToSheared();
  keep->Update();
  CF_CHECK(out->GetPointData()->GetArray("JacobianDeterminant") != held.Get());
  CF_CHECK(held->GetTuple1(10) == heldValue);
  fresh->Update();
  CF_CHECK(SameArrays(out, vtkImageData::SafeDownCast(fresh->GetOutputDataObject(0))));
  return EXIT_SUCCESS;
}

/// Progress increasing and ending at 1, @p atLeast events.
int CheckProgressEvents(vtkCToCSpaceResample* fc, std::size_t atLeast)
{
  Progress.clear();
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(OnProgress);
  const unsigned long tag = fc->AddObserver(vtkCommand::ProgressEvent, cb);
  fc->Modified();
  fc->Update();
  fc->RemoveObserver(tag);
  CF_CHECK(Progress.size() >= atLeast);
  for (std::size_t i = 1; i < Progress.size(); ++i)
    CF_CHECK(Progress[i] >= Progress[i - 1]);
  CF_CHECK(Progress.back() == 1.0);
  return EXIT_SUCCESS;
}

/// Progress: every stage reports on a small grid, many events on a large one; then the
/// output's size and spacing.
int CheckProgress(vtkCToCSpaceResample* fc)
{
  vtkNew<vtkCurvilinearFlowSource> large;
  large->SetCaseToCylinder();
  large->SetDimensions(64, 64, 40);
  vtkNew<vtkCToCSpaceResample> fl;
  fl->SetInputConnection(large->GetOutputPort());
  CF_CHECK(CheckProgressEvents(fl, 20) == EXIT_SUCCESS);
  CF_CHECK(CheckProgressEvents(fc, 4) == EXIT_SUCCESS);
  vtkImageData* img = vtkImageData::SafeDownCast(fc->GetOutputDataObject(0));
  int dims[3];
  img->GetDimensions(dims);
  CF_CHECK(dims[0] == 19 && dims[1] == 49 && dims[2] == 7);
  double spacing[3];
  img->GetSpacing(spacing);
  CF_CHECK(std::abs(spacing[1] - 0.5) < 1e-15);
  return EXIT_SUCCESS;
}

/// Same result whatever the thread count; @p many keeps the result of all threads.
int CheckThreadCountDeterminism(vtkCToCSpaceResample* fc, vtkImageData* many)
{
  many->DeepCopy(fc->GetOutputDataObject(0));
  vtkSMPTools::Initialize(1);
  fc->Modified();
  fc->Update();
  CF_CHECK(SameArrays(many, vtkImageData::SafeDownCast(fc->GetOutputDataObject(0))));
  vtkSMPTools::Initialize(0);
  return EXIT_SUCCESS;
}

/// Manual periodicity equals the detected one (@p detected).
int CheckManualPeriodicity(vtkCToCSpaceResample* fc, vtkImageData* detected)
{
  fc->AutoDetectPeriodicityOff();
  fc->SetPeriodicAxes(0, 1, 0);
  fc->Update();
  CF_CHECK(SameArrays(detected, vtkImageData::SafeDownCast(fc->GetOutputDataObject(0))));
  fc->SetPeriodicAxes(0, 0, 0);
  fc->Update();
  CF_CHECK(cftest::PeriodicAxis(fc->GetOutputDataObject(0), 1) == 0);
  CF_CHECK(!SameArrays(detected, vtkImageData::SafeDownCast(fc->GetOutputDataObject(0))));
  fc->AutoDetectPeriodicityOn();
  return EXIT_SUCCESS;
}

/// Multiblock: one image per block, in the same structure, equal to the single results.
int CheckMultiblock(vtkCurvilinearFlowSource* src, vtkCurvilinearFlowSource* cyl)
{
  vtkNew<vtkMultiBlockDataSet> mb, inner;
  vtkNew<vtkStructuredGrid> g0, g1;
  src->Update();
  g0->DeepCopy(src->GetOutput());
  cyl->Update();
  g1->DeepCopy(cyl->GetOutput());
  mb->SetBlock(0, g0);
  inner->SetBlock(0, g1);
  mb->SetBlock(1, inner);
  vtkNew<vtkCToCSpaceResample> fm;
  fm->SetInputData(mb);
  fm->Update();
  auto outMB = vtkMultiBlockDataSet::SafeDownCast(fm->GetOutputDataObject(0));
  CF_CHECK(outMB && outMB->GetNumberOfBlocks() == 2);
  auto b0 = vtkImageData::SafeDownCast(outMB->GetBlock(0));
  auto innerOut = vtkMultiBlockDataSet::SafeDownCast(outMB->GetBlock(1));
  CF_CHECK(b0 && innerOut);
  auto b1 = vtkImageData::SafeDownCast(innerOut->GetBlock(0));
  CF_CHECK(b1);
  vtkNew<vtkCToCSpaceResample> single;
  single->SetInputData(g0);
  single->Update();
  CF_CHECK(SameArrays(b0, vtkImageData::SafeDownCast(single->GetOutputDataObject(0))));
  single->SetInputData(g1);
  single->Update();
  CF_CHECK(SameArrays(b1, vtkImageData::SafeDownCast(single->GetOutputDataObject(0))));
  CF_CHECK(cftest::PeriodicAxis(b1, 1) == 1);
  return EXIT_SUCCESS;
}

/// 2D grid: one texel along the flat axis, zero velocity along it.
int Check2DGrid(vtkCurvilinearFlowSource* cyl, vtkCToCSpaceResample* fc)
{
  cyl->SetDimensions(10, 25, 1);
  fc->SetSamplingFactor(1.0);
  fc->Update();
  vtkImageData* img = vtkImageData::SafeDownCast(fc->GetOutputDataObject(0));
  int dims[3];
  img->GetDimensions(dims);
  CF_CHECK(dims[0] == 10 && dims[1] == 25 && dims[2] == 1);
  CF_CHECK(img->GetPointData()->GetArray("CSpaceVelocity")->GetRange(2)[1] == 0.0);
  CF_CHECK(cftest::FieldCount(img, "RegularisedNodes") == 0);
  return EXIT_SUCCESS;
}

/// Round trip of @p fc's output through a .vti file keeps arrays and field data.
int CheckRoundTrip(vtkCToCSpaceResample* fc, int argc, char* argv[])
{
  vtkImageData* img = vtkImageData::SafeDownCast(fc->GetOutputDataObject(0));
  char* tmp = vtkTestUtilities::GetArgOrEnvOrDefault("-T", argc, argv, "VTK_TEMP_DIR", ".");
  const std::string file = std::string(tmp) + "/TestCSpacePipeline.vti";
  delete[] tmp;
  vtkNew<vtkXMLImageDataWriter> writer;
  curviflow::UseReadableDataMode(writer);
  writer->SetInputConnection(fc->GetOutputPort());
  writer->SetFileName(file.c_str());
  CF_CHECK(writer->Write() == 1);
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  CF_CHECK(SameArrays(img, reader->GetOutput()));
  CF_CHECK(cftest::PeriodicAxis(reader->GetOutput(), 1) == 1);
  return EXIT_SUCCESS;
}
}

int TestCSpacePipeline(int argc, char* argv[])
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToAffine();
  src->SetLinearFlow(true);
  src->SetDimensions(8, 7, 6);
  src->Update();

  // --- Blanking: IBlank, then vtkGhostType, on a copy of the affine grid.
  vtkNew<vtkStructuredGrid> grid;
  grid->DeepCopy(src->GetOutput());
  vtkNew<vtkCToCSpaceResample> f;
  f->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  f->SetInputData(grid);
  if (CheckIBlank(grid, f) != EXIT_SUCCESS || CheckGhostArrays(grid, f) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }

  // --- The cylinder, oversampled by 2: information, progress, threads, periodicity.
  vtkNew<vtkCurvilinearFlowSource> cyl;
  cyl->SetCaseToCylinder();
  cyl->SetDimensions(10, 25, 4);
  vtkNew<vtkCToCSpaceResample> fc;
  fc->SetInputConnection(cyl->GetOutputPort());
  fc->SetSamplingFactor(2.0);
  vtkNew<vtkImageData> many;
  if (CheckPipelineInformation(fc) != EXIT_SUCCESS || CheckProgress(fc) != EXIT_SUCCESS ||
    CheckThreadCountDeterminism(fc, many) != EXIT_SUCCESS ||
    CheckManualPeriodicity(fc, many) != EXIT_SUCCESS || CheckWorkspaceReuse() != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }

  // --- Multiblock, 2D grids, files.
  if (CheckMultiblock(src, cyl) != EXIT_SUCCESS || Check2DGrid(cyl, fc) != EXIT_SUCCESS ||
    CheckRoundTrip(fc, argc, argv) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
