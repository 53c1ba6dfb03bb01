// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowUnsteadyStage.h"

#include "CurviFlowFieldContract.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCommand.h"
#include "vtkCurviFlowGatherPieces.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkExecutive.h"
#include "vtkGridMotionVelocity.h"
#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkOpenGLTextureAdvection.h"
#include "vtkOpenGLUnsteadyTextureAdvection.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTemporalInterpolator.h"
#include "vtkTextureAdvection.h"
#include "vtkTimerLog.h"
#include "vtkTrivialProducer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

namespace curviflow
{
namespace
{
/// Keeps the last error message of the stages it observes.
class LastError : public vtkCommand
{
public:
  static LastError* New() { return new LastError; }
  std::string Message; ///< the messages, in order, without VTK's file and object prefix
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    std::string m = data ? static_cast<const char*>(data) : "";
    const std::size_t body = m.find("): ");
    m = body == std::string::npos ? m : m.substr(body + 3);
    while (!m.empty() && (m.back() == '\n' || m.back() == ' '))
      m.pop_back();
    this->Message += (this->Message.empty() ? "" : "; ") + m;
  }
};

/// Whether two data objects hold the same leaves, points and point arrays, value for value (a
/// producer that re-executes for the same time gives new objects of the same content).
bool SameContent(vtkDataObject* a, vtkDataObject* b)
{
  const std::vector<vtkDataObject*> la = LeavesOf(a), lb = LeavesOf(b);
  if (!a || !b || la.size() != lb.size())
    return false;
  auto same = [](vtkDataArray* x, vtkDataArray* y)
  {
    return x && y && x->GetDataType() == y->GetDataType() &&
      x->GetNumberOfValues() == y->GetNumberOfValues() &&
      (x == y ||
        std::memcmp(x->GetVoidPointer(0), y->GetVoidPointer(0),
          x->GetNumberOfValues() * x->GetDataTypeSize()) == 0);
  };
  for (std::size_t n = 0; n < la.size(); ++n)
  {
    auto* ga = vtkPointSet::SafeDownCast(la[n]);
    auto* gb = vtkPointSet::SafeDownCast(lb[n]);
    if (!ga || !gb || !ga->GetPoints() || !gb->GetPoints() ||
      !same(ga->GetPoints()->GetData(), gb->GetPoints()->GetData()) ||
      ga->GetPointData()->GetNumberOfArrays() != gb->GetPointData()->GetNumberOfArrays())
      return false;
    for (int k = 0; k < ga->GetPointData()->GetNumberOfArrays(); ++k)
    {
      vtkDataArray* x = ga->GetPointData()->GetArray(k);
      if (x && !same(x, gb->GetPointData()->GetArray(x->GetName())))
        return false;
    }
  }
  return true;
}

/// The resample settings that shape the texture, from @p from onto @p to.
void CopyResampleSettings(vtkCToCSpaceResample* from, vtkCToCSpaceResample* to)
{
  to->SetOutputDimensions(from->GetOutputDimensions());
  to->SetSamplingFactor(from->GetSamplingFactor());
  to->SetAxisSamplingFactors(from->GetAxisSamplingFactors());
  to->SetPowerOfTwo(from->GetPowerOfTwo());
  to->SetSingularityTolerance(from->GetSingularityTolerance());
  to->SetDegenerateCellTolerance(from->GetDegenerateCellTolerance());
  to->SetAutoDetectPeriodicity(from->GetAutoDetectPeriodicity());
  to->SetPeriodicTolerance(from->GetPeriodicTolerance());
  to->SetPeriodicAxes(from->GetPeriodicAxes());
  to->SetUseBlanking(from->GetUseBlanking());
  to->SetBlankingArrayName(from->GetBlankingArrayName());
  to->SetSanitizeNonFiniteVectors(from->GetSanitizeNonFiniteVectors());
  to->SetOutputPrecision(from->GetOutputPrecision());
  to->SetMaximumOutputMemory(from->GetMaximumOutputMemory());
}
}

UnsteadyStage::UnsteadyStage()
{
  this->Gather->SetController(nullptr);
  this->Gather->ServeTimesOn();
  this->CSpace->SetInputConnection(this->Motion->GetOutputPort());
  this->CSpace->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
  this->Advection->SetInputConnection(this->CSpace->GetOutputPort());
}

UnsteadyStage::~UnsteadyStage() = default;

void UnsteadyStage::SetController(vtkMultiProcessController* controller)
{
  if (this->Gather->GetController() != controller)
    this->Gather->SetController(controller);
}

bool UnsteadyStage::IsDistributed() const
{
  vtkMultiProcessController* c = this->Gather->GetController();
  return c && c->GetNumberOfProcesses() > 1;
}

vtkAlgorithmOutput* UnsteadyStage::Source(vtkAlgorithmOutput* input)
{
  if (!this->IsDistributed())
    return input;
  this->Gather->SetInputConnection(input);
  return this->Gather->GetOutputPort();
}

void UnsteadyStage::Synchronize(vtkAlgorithmOutput* input)
{
  if (!this->IsDistributed())
    return;
  if (this->Gather->IsHelperRank())
  {
    this->Gather->SetInputConnection(input);
    this->Gather->ServeRoot();
  }
  else
    this->Gather->EndServing();
}

bool UnsteadyStage::Detect(vtkAlgorithmOutput* input)
{
  this->Times.clear();
  vtkAlgorithm* producer = input ? input->GetProducer() : nullptr;
  if (!producer)
    return false;
  producer->UpdateInformation();
  vtkInformation* info = producer->GetOutputInformation(input->GetIndex());
  using SDDP = vtkStreamingDemandDrivenPipeline;
  if (info && info->Has(SDDP::TIME_STEPS()))
  {
    const double* t = info->Get(SDDP::TIME_STEPS());
    this->Times.assign(t, t + info->Length(SDDP::TIME_STEPS()));
  }
  return this->IsSeries();
}

void UnsteadyStage::Interval(const UnsteadySettings& s, double range[2]) const
{
  range[0] = s.WholeSeries ? this->Times.front() : s.Range[0];
  range[1] = s.WholeSeries ? this->Times.back() : s.Range[1];
}

vtkAlgorithmOutput* UnsteadyStage::StartGrid(
  vtkAlgorithmOutput* input, double start, std::string& error)
{
  vtkAlgorithm* producer = input->GetProducer();
  if (producer != this->StartProducer || producer->GetMTime() != this->StartState ||
    start != this->StartTime || !this->Start->GetOutputDataObject(0))
  {
    // (Under MPI this rank's piece: the pipeline gathers the start grid.)
    vtkMultiProcessController* c = this->Gather->GetController();
    const bool split = this->IsDistributed();
    if (!producer->UpdateTimeStep(
          start, split ? c->GetLocalProcessId() : -1, split ? c->GetNumberOfProcesses() : 1))
    {
      error = "The input's pipeline failed at the start time " + std::to_string(start) + ".";
      return nullptr;
    }
    // (A producer that re-executes, or one behind a post filter, gives new objects: the held
    // copy stays when it holds the same, so that the steady stages do not run again.)
    vtkDataObject* data = producer->GetOutputDataObject(input->GetIndex());
    if (start != this->StartTime || !SameContent(data, this->Start->GetOutputDataObject(0)))
      this->Start->SetOutput(OwnCopy(data));
    this->StartProducer = producer;
    this->StartState = producer->GetMTime();
    this->StartTime = start;
  }
  return this->Start->GetOutputPort();
}

bool UnsteadyStage::Configure(
  const UnsteadySettings& s, vtkCToCSpaceResample* like, std::string& error)
{
  double range[2];
  this->Interval(s, range);
  if (!(std::isfinite(range[0]) && std::isfinite(range[1]) && range[0] <= range[1]))
  {
    error = "The time range (" + std::to_string(range[0]) + ", " + std::to_string(range[1]) +
      ") is not an interval.";
    return false;
  }
  if (s.Vectors.empty())
    this->Motion->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
  else
    this->Motion->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, s.Vectors.c_str());
  CopyResampleSettings(like, this->CSpace);
  vtkOpenGLUnsteadyTextureAdvection* adv = this->Advection;
  adv->UseSeriesTimeRangeOff();
  adv->SetStartTime(range[0]);
  adv->SetEndTime(std::min(std::max(s.To, range[0]), range[1]));
  adv->SetContinuousInjection(s.ContinuousInjection);
  if (vtkTextureAdvection* steady = s.Steady)
  {
    adv->SetTimeStep(steady->GetLastTimeStep());
    adv->SetAttenuation(steady->GetLastAttenuation());
    adv->SetScheme(steady->GetScheme() == vtkTextureAdvection::SEMI_LAGRANGIAN
        ? vtkUnsteadyTextureAdvection::SEMI_LAGRANGIAN
        : vtkUnsteadyTextureAdvection::MACCORMACK); // (no level set through time)
    adv->SetInjectionPeriod(steady->GetInjectionPeriod());
    adv->SetInjectionSteps(steady->GetInjectionSteps());
  }
  // The steady advection's backend and context (a change restarts the run).
  vtkOpenGLTextureAdvection* gpu = vtkOpenGLTextureAdvection::SafeDownCast(s.Steady);
  const int backend = gpu && gpu->GetBackend() == vtkOpenGLTextureAdvection::GPU
    ? vtkOpenGLUnsteadyTextureAdvection::GPU
    : vtkOpenGLUnsteadyTextureAdvection::CPU;
  if (backend != adv->GetBackend())
  {
    adv->SetBackend(backend);
    adv->RestartAdvection();
  }
  if (gpu && gpu->GetRenderWindow())
    adv->SetRenderWindow(gpu->GetRenderWindow());
  return true;
}

bool UnsteadyStage::Advect(vtkAlgorithmOutput* input, const UnsteadySettings& s,
  vtkCToCSpaceResample* like, vtkDataObject* initial, vtkCurvilinearSliceMapper* mapper,
  std::string& error)
{
  vtkNew<vtkTimerLog> clock;
  clock->StartTimer();
  vtkAlgorithmOutput* source = this->Source(input);
  this->Motion->SetInputConnection(source);
  if (!this->Configure(s, like, error))
    return false;
  vtkOpenGLUnsteadyTextureAdvection* adv = this->Advection;
  if (adv->GetInputDataObject(1, 0) != initial)
    adv->SetInitialTextureData(initial);
  vtkNew<LastError> errors;
  vtkAlgorithm* stages[5] = { input->GetProducer(), this->Gather, this->Motion, this->CSpace, adv };
  for (vtkAlgorithm* a : stages)
    a->AddObserver(vtkCommand::ErrorEvent, errors);
  const bool ok = adv->GetExecutive()->Update() != 0;
  for (vtkAlgorithm* a : stages)
    a->RemoveObserver(errors);
  if (!ok)
  {
    error = "The unsteady advection failed: " +
      (errors->Message.empty() ? std::string("a stage failed") : errors->Message);
    return false;
  }
  this->Moving = this->Motion->GetLastMoving();
  if (this->Moving)
  {
    // The moving grid at the time reached, between its stored steps.
    this->Interpolator->SetInputConnection(source);
    if (!this->Interpolator->UpdateTimeStep(adv->GetLastTime()))
    {
      error = "The grid could not be interpolated to the time reached.";
      return false;
    }
    vtkDataObject* moved = this->Interpolator->GetOutputDataObject(0);
    const std::vector<vtkDataObject*> leaves = LeavesOf(moved);
    this->Current->SetOutput(OwnCopy(leaves.size() == 1 ? leaves[0] : moved));
  }
  mapper->SetTextureProvider(nullptr);
  mapper->SetTextureConnection(this->TexturePort());
  if (s.GridToMapper && this->Moving)
    mapper->SetInputConnection(this->Current->GetOutputPort());
  clock->StopTimer();
  this->Seconds = clock->GetElapsedTime();
  return true;
}

vtkAlgorithmOutput* UnsteadyStage::TexturePort()
{
  return this->Advection->GetOutputPort();
}

std::string UnsteadyStage::Summary() const
{
  if (!this->IsSeries())
    return "";
  vtkOpenGLUnsteadyTextureAdvection* adv = this->Advection;
  std::ostringstream s;
  s << this->Times.size() << " stored steps in [" << this->Times.front() << ", "
    << this->Times.back() << "]; advected " << adv->GetStartTime() << " -> " << adv->GetLastTime()
    << " in " << adv->GetLastTotalSteps() << " steps of at most " << adv->GetLastTimeStep()
    << " (this update " << adv->GetLastStepsTaken() << " steps, " << adv->GetLastStoredStepsRead()
    << " stored steps read, " << (adv->GetLastContinued() ? "continued" : "from the start")
    << ", at most " << adv->GetLastResidentFields() << " fields held; on the "
    << adv->GetLastBackend()
    << (std::strcmp(adv->GetLastBackend(), "GPU") == 0
           ? ", " + std::to_string(adv->GetLastResidentTextures()) + " stored steps resident"
           : std::string())
    << "); the grid "
    << (!this->Moving
           ? std::string("is static")
           : std::string("moves (up to ") + std::to_string(this->Motion->GetLastGridSpeed()) +
             (this->Motion->GetLastFromArray() ? ", the data's grid velocity)"
                                               : ", estimated from its coordinates)"));
  if (this->IsDistributed())
    s << "; the stored steps gathered from " << this->Gather->GetLastContributingRanks() << " of "
      << this->Gather->GetController()->GetNumberOfProcesses() << " MPI ranks";
  return s.str();
}
}
