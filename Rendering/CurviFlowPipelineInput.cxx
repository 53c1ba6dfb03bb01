// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowPipelineInput.h"

#include "CurviFlowFieldContract.h"
#include "CurviFlowSceneContext.h"
#include "CurviFlowUnsteadyStage.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCellData.h"
#include "vtkCurviFlowGatherPieces.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkMultiProcessController.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStructuredGrid.h"
#include "vtkTextureSeeding.h"
#include "vtkTrivialProducer.h"

#include <cstdint>
#include <cstring>
#include <sstream>

namespace curviflow
{
namespace
{
/// FNV-1a over @p bytes bytes at @p data, continuing @p hash.
std::uint64_t Mix(std::uint64_t hash, const void* data, std::size_t bytes)
{
  const auto* b = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i)
    hash = (hash ^ b[i]) * 1099511628211ull;
  return hash;
}

std::uint64_t MixArray(std::uint64_t hash, vtkDataArray* a)
{
  if (!a)
    return Mix(hash, "-", 1);
  if (const char* name = a->GetName())
    hash = Mix(hash, name, std::strlen(name));
  const vtkIdType values = a->GetNumberOfValues();
  hash = Mix(hash, &values, sizeof(values));
  return Mix(hash, a->GetVoidPointer(0), static_cast<std::size_t>(values) * a->GetDataTypeSize());
}

/**
 * A fingerprint of @p data's content: every leaf's extent, points and point and cell arrays,
 * byte for byte. Equal for a new object that holds the same (ParaView delivers one to the
 * ranks' piece producers at an update that changed nothing).
 */
std::uint64_t ContentHash(vtkDataObject* data)
{
  std::uint64_t hash = 1469598103934665603ull;
  for (vtkDataObject* leaf : LeavesOf(data))
  {
    auto* set = vtkDataSet::SafeDownCast(leaf);
    if (!set)
    {
      hash = Mix(hash, "?", 1);
      continue;
    }
    if (auto* grid = vtkStructuredGrid::SafeDownCast(set))
      hash = Mix(hash, grid->GetExtent(), 6 * sizeof(int));
    if (auto* points = vtkPointSet::SafeDownCast(set))
      hash = MixArray(hash, points->GetPoints() ? points->GetPoints()->GetData() : nullptr);
    for (vtkDataSetAttributes* attributes :
      { static_cast<vtkDataSetAttributes*>(set->GetPointData()),
        static_cast<vtkDataSetAttributes*>(set->GetCellData()) })
      for (int i = 0; i < attributes->GetNumberOfArrays(); ++i)
        hash = MixArray(hash, attributes->GetArray(i));
  }
  return hash;
}
} // namespace

PipelineInput::PipelineInput()
{
  vtkNew<vtkPolyData> none;
  this->NoSeeds->SetOutput(none);
  vtkNew<vtkStructuredGrid> noGrid;
  this->NoGrid->SetOutput(noGrid);
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

PipelineInput::~PipelineInput() = default;

void PipelineInput::SetController(vtkMultiProcessController* controller)
{
  this->Controller = controller;
  this->GridGather->SetController(controller);
  this->SeedGather->SetController(controller);
}

vtkMultiProcessController* PipelineInput::GetController() const
{
  return this->Controller;
}

bool PipelineInput::IsDistributed() const
{
  return this->Controller && this->Controller->GetNumberOfProcesses() > 1;
}

bool PipelineInput::IsHelper() const
{
  return this->GridGather->IsHelperRank();
}

vtkDataObject* PipelineInput::Update(vtkAlgorithmOutput* in, UnsteadyStage& series,
  const SeriesStart& start, vtkTextureSeeding* seeding, const std::string& vectors,
  std::string& error)
{
  vtkAlgorithm* producer = in ? in->GetProducer() : nullptr;
  if (!producer)
  {
    error = "No input: give a vtkStructuredGrid or a multi-block of them.";
    return nullptr;
  }
  series.SetController(this->Controller);
  bool failed = false;
  if (series.Detect(in)) // (the steady stages see the grid at the start, as data of its own)
  {
    in = series.StartGrid(in, start.WholeSeries ? series.GetTimes().front() : start.Time, error);
    failed = !in;
    in = in ? in : (this->IsDistributed() ? this->NoGrid->GetOutputPort() : nullptr);
    producer = in ? in->GetProducer() : nullptr;
  }
  // Under MPI every rank takes part in the gather (collective), whatever its own piece gave.
  const bool updated = !failed && producer && producer->GetExecutive()->Update(in->GetIndex());
  if (producer && this->IsDistributed())
    in = this->Gather(in, seeding, !updated, error);
  if (!updated || !in)
  {
    if (error.empty())
      error = "The input's pipeline failed.";
    return nullptr;
  }
  if (this->IsHelper())
    return nullptr; // (no error: the root draws)
  vtkDataObject* data = in->GetProducer()->GetOutputDataObject(in->GetIndex());
  this->Grids.clear();
  if (!StructuredLeaves(data, this->Grids, error) || this->Grids.empty() ||
    this->Grids[0]->GetNumberOfPoints() == 0)
  {
    if (error.empty())
      error = "The input holds no structured grid with points.";
    return nullptr;
  }
  error = VolumeGridProblem(this->Grids, ResolveVectors(this->Grids[0], vectors));
  if (!error.empty())
    return nullptr;
  // The stages read what was checked here, held by a producer of its own: the input's producer
  // may hold other data by the time a stage runs (ParaView's piece producer, between the
  // view's update and render requests). A composite of one grid (a PLOT3D file's single block)
  // is that grid: one field, which animates on the GPU as one texture.
  vtkDataObject* checked =
    data->IsA("vtkCompositeDataSet") && this->Grids.size() == 1 ? this->Grids[0] : data;
  if (this->Checked->GetOutputDataObject(0) != checked)
    this->Checked->SetOutput(checked);
  this->GridPort = this->Checked->GetOutputPort();
  return checked;
}

bool PipelineInput::Stamp::Changed(vtkAlgorithmOutput* port)
{
  vtkDataObject* data = port ? port->GetProducer()->GetOutputDataObject(port->GetIndex()) : nullptr;
  if (port == this->Port && data == this->Data && (!data || data->GetMTime() == this->Time))
    return false;
  if (port != this->Port || !data || !this->Data)
    return true;
  const std::uint64_t hash = ContentHash(data);
  const bool changed = hash != this->Hash;
  this->Data = data; // (the content now read: Take finds it fingerprinted)
  this->Time = data->GetMTime();
  this->Hash = hash;
  return changed;
}

void PipelineInput::Stamp::Take(vtkAlgorithmOutput* port)
{
  vtkDataObject* data = port ? port->GetProducer()->GetOutputDataObject(port->GetIndex()) : nullptr;
  if (!data || data != this->Data || data->GetMTime() != this->Time)
    this->Hash = data ? ContentHash(data) : 0;
  this->Port = port;
  this->Data = data;
  this->Time = data ? data->GetMTime() : 0;
}

std::string PipelineInput::Regather(vtkCurviFlowGatherPieces* gather, vtkAlgorithmOutput* in,
  vtkTrivialProducer* result, Stamp& stamp, const char* what)
{
  gather->SetInputConnection(in);
  gather->Modified();
  const bool ok = gather->GetExecutive()->Update();
  result->SetOutput(gather->GetOutputDataObject(0));
  stamp.Take(in);
  return ok ? std::string() : std::string(what) + gather->GetLastError() + ".";
}

vtkAlgorithmOutput* PipelineInput::Gather(
  vtkAlgorithmOutput* in, vtkTextureSeeding* seeding, bool failed, std::string& error)
{
  // The seeds the caller gave the seeding (its seed port, unless that reads the gathered ones).
  vtkAlgorithmOutput* seeds =
    seeding->GetNumberOfInputConnections(2) > 0 ? seeding->GetInputConnection(2, 0) : nullptr;
  if (seeds && seeds == this->GatheredSeeds->GetOutputPort())
    seeds = this->SeedSource;
  this->SeedSource = seeds;
  if (seeds)
    seeds->GetProducer()->GetExecutive()->Update(seeds->GetIndex());
  // Whether to gather again is decided by all ranks together (an input that changed on any of
  // them), never by each rank's own pipeline: the gathers are collective.
  // A rank whose input failed fails the request on every rank (the highest such, plus one).
  const int me = this->Controller->GetLocalProcessId();
  const int local[4] = { this->GridStamp.Changed(in), this->SeedStamp.Changed(seeds), seeds ? 1 : 0,
    failed ? me + 1 : 0 };
  int any[4] = { 0, 0, 0, 0 };
  this->Controller->AllReduce(local, any, 4, vtkCommunicator::MAX_OP);
  if (any[3])
  {
    if (!failed && !this->IsHelper())
      error = "The input's pipeline failed on MPI rank " + std::to_string(any[3] - 1) + ".";
    else if (failed && error.empty())
      error = "The input's pipeline failed.";
    this->GridStamp = Stamp(); // (the next request gathers whatever it finds)
    this->SeedStamp = Stamp();
    return nullptr;
  }
  if (any[0])
    this->GridError = this->Regather(this->GridGather, in, this->GatheredGrid, this->GridStamp,
      "The grid's pieces on the MPI ranks do not make a whole grid: ");
  if (any[2] && any[1])
    this->SeedError = this->Regather(this->SeedGather,
      seeds ? seeds : this->NoSeeds->GetOutputPort(), this->GatheredSeeds, this->SeedStamp,
      "The seeds' pieces on the MPI ranks cannot be gathered: ");
  if (any[2])
    seeding->SetSeedConnection(this->GatheredSeeds->GetOutputPort());
  error = this->IsHelper()     ? std::string()
    : !this->GridError.empty() ? this->GridError
                               : (any[2] ? this->SeedError : std::string());
  // The stages read producers of the results, so that their requests never re-execute a
  // gather on one rank alone.
  return error.empty() ? this->GatheredGrid->GetOutputPort() : nullptr;
}

std::string PipelineInput::Summary() const
{
  if (!this->IsDistributed())
    return std::string();
  std::ostringstream s;
  s << "the grid gathered from " << this->GridGather->GetLastContributingRanks() << " of "
    << this->Controller->GetNumberOfProcesses() << " MPI ranks to rank 0, which advects and draws";
  return s.str();
}

} // namespace curviflow
