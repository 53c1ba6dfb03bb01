// SPDX-License-Identifier: BSD-3-Clause
#include "vtkUnsteadyTextureAdvection.h"

#include "CurviFlowFieldContract.h"
#include "CurviFlowThreads.h"
#include "TextureAdvectionKernel.h"

#include "vtkAlgorithmOutput.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkUnsteadyTextureAdvection);

namespace
{
/// The most steps one run may take (as vtkTextureAdvection's NumberOfSteps).
constexpr double MaximumRunSteps = 1e6;

/// The settings a run depends on: a request with other settings restarts (and one with an
/// initial texture of other values: InitialEquals).
struct RunKey
{
  std::vector<double> Values;
  std::vector<double> Times;
  bool operator==(const RunKey& o) const
  {
    return this->Values == o.Values && this->Times == o.Times;
  }
};

/// Whether @p data's point scalars are @p values (an upstream that executes again for the same
/// initial texture gives a new object of the same values).
bool InitialEquals(vtkDataObject* data, const std::vector<float>& values)
{
  vtkImageData* image = vtkImageData::SafeDownCast(data);
  vtkDataArray* s = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!s || s->GetNumberOfTuples() != static_cast<vtkIdType>(values.size()))
    return false;
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
  {
    if (static_cast<float>(s->GetComponent(i, 0)) != values[i])
      return false;
  }
  return true;
}

/// One stored step's C-Space velocity.
struct StoredField
{
  int Index = -1;
  curviflow::ImageAdvectionField Field;
};
}

/// The advected state kept between updates.
struct vtkUnsteadyTextureAdvection::Run
{
  RunKey Key;
  bool Initialised = false; ///< the initial texture is read (first delivered step)
  int Dims[3] = { 0, 0, 0 };
  bool Periodic[3] = { false, false, false };
  std::vector<float> Initial, Values, Scratch, Hat, Tilde, Coordinates, CoordinateScratch;
  double Start = 0.0, Time = 0.0, Target = 0.0, Step = 0.0;
  int Steps = 0;
  std::vector<StoredField> Fields; ///< at most two, by increasing index
  vtkSmartPointer<vtkImageData> Latest;
  // This update:
  int Next = -1;
  int StepsThisUpdate = 0, Read = 0, Resident = 0;
  bool Continued = false;

  const StoredField* Find(int index) const
  {
    for (const StoredField& s : this->Fields)
    {
      if (s.Index == index)
        return &s;
    }
    return nullptr;
  }
};

vtkUnsteadyTextureAdvection::vtkUnsteadyTextureAdvection()
  : MaximumSubSteps(curviflow::DefaultMaximumSubSteps)
  , SubStepTexels(curviflow::DefaultSubStepTexels)
{
  curviflow::UseThreadedSMPBackend(); // (its loops on threads: CurviFlowThreads.h)
  this->SetNumberOfInputPorts(2);
}

vtkUnsteadyTextureAdvection::~vtkUnsteadyTextureAdvection() = default;

void vtkUnsteadyTextureAdvection::RestartAdvection()
{
  this->State.reset();
  this->Modified();
}

int vtkUnsteadyTextureAdvection::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  if (port == 0) // a multi-block is refused with an error in RequestData
  {
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  }
  return 1;
}

int vtkUnsteadyTextureAdvection::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  this->InputTimes.clear();
  if (in->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    const int n = in->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    const double* t = in->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    this->InputTimes.assign(t, t + n);
  }
  for (std::size_t k = 1; k < this->InputTimes.size(); ++k)
  {
    if (!(this->InputTimes[k] > this->InputTimes[k - 1]))
    {
      vtkErrorMacro(<< "The stored times do not increase: step " << k - 1 << " at "
                    << this->InputTimes[k - 1] << ", step " << k << " at " << this->InputTimes[k]
                    << ".");
      return 0;
    }
  }
  return 1;
}

namespace
{
/// The largest k with times[k] <= t (0 before the first), at most the last interval's start.
int BracketStart(const std::vector<double>& times, double t)
{
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const int k = static_cast<int>(it - times.begin()) - 1;
  return std::max(0, std::min(k, static_cast<int>(times.size()) - 2));
}

}

bool vtkUnsteadyTextureAdvection::BeginUpdate(vtkInformationVector** inputs)
{
  const std::vector<double>& t = this->InputTimes;
  if (t.size() < 2)
  {
    vtkErrorMacro(<< "The input has " << t.size()
                  << " stored time step(s): the unsteady advection needs two or more (advect a "
                     "steady field with vtkTextureAdvection).");
    return false;
  }
  const double start = this->UseSeriesTimeRange ? t.front() : this->StartTime;
  const double end = this->UseSeriesTimeRange ? t.back() : this->EndTime;
  const double slack = curviflow::TimeSlack(t);
  if (start < t.front() - slack || end > t.back() + slack || end < start)
  {
    vtkErrorMacro(<< "The time range [" << start << ", " << end
                  << "] is not an interval inside the series' range [" << t.front() << ", "
                  << t.back() << "].");
    return false;
  }
  RunKey key;
  key.Values = { start, this->TimeStep, this->TexelsPerStep, double(this->Mode),
    double(this->Scheme), double(this->Integrator), this->Attenuation,
    double(this->ContinuousInjection), double(this->InjectionPeriod), double(this->InjectionSteps),
    this->InflowValue, double(this->MaximumSubSteps), this->SubStepTexels };
  key.Times = t;
  const bool keep = this->State && this->State->Initialised && this->State->Key == key &&
    end >= this->State->Time - slack &&
    InitialEquals(vtkDataObject::GetData(inputs[1], 0), this->State->Initial);
  if (!keep)
  {
    this->State.reset(new Run);
    this->State->Key = key;
    this->State->Start = this->State->Time = start;
    this->StartRun();
  }
  Run& r = *this->State;
  r.Continued = keep;
  r.Target = std::max(end, r.Time);
  r.StepsThisUpdate = r.Read = r.Resident = 0;
  // The first stored step needed: the bracket of the time reached, or the held one.
  const int k = BracketStart(t, r.Time);
  r.Next = !r.Find(k) ? k : (r.Time < r.Target - slack && !r.Find(k + 1) ? k + 1 : -1);
  return true;
}

int vtkUnsteadyTextureAdvection::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  curviflow::RequestWholeExtents(inputVector, 2);
  if (!this->BeginUpdate(inputVector))
  {
    this->State.reset();
    return 1; // RequestData reports the failure
  }
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  const Run& r = *this->State;
  const int index = r.Next >= 0 ? r.Next : (r.Fields.empty() ? 0 : r.Fields.back().Index);
  in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), this->InputTimes[index]);
  return 1;
}

namespace
{
/// The initial texture's values on @p dims texels, or an error.
bool ReadInitialTexture(
  vtkDataObject* data, const int dims[3], std::vector<float>& values, std::string& error)
{
  vtkImageData* image = vtkImageData::SafeDownCast(data);
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  const vtkIdType n = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  if (!scalars || scalars->GetNumberOfTuples() != n)
  {
    std::ostringstream os;
    os << "The initial texture (port 1) must be an image with point scalars on the C-Space "
          "image's "
       << dims[0] << " x " << dims[1] << " x " << dims[2] << " texels"
       << (image ? "" : " (none is set)") << ".";
    error = os.str();
    return false;
  }
  values.resize(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    values[i] = static_cast<float>(scalars->GetComponent(i, 0));
  }
  return true;
}

/// Run @p kernel(begin, end) over [0, n) in parallel.
template <typename Kernel>
void ForTexels(std::int64_t n, Kernel&& kernel)
{
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) { kernel(b, e); });
}
}

bool vtkUnsteadyTextureAdvection::TakeStoredStep(vtkDataObject* data, double requested)
{
  Run& r = *this->State;
  const std::vector<vtkDataObject*> leaves = curviflow::LeavesOf(data);
  vtkImageData* image = leaves.size() == 1 ? vtkImageData::SafeDownCast(leaves[0]) : nullptr;
  if (!image)
  {
    vtkErrorMacro(<< "The unsteady advection takes the C-Space image of one grid; a "
                  << (data ? data->GetClassName() : "missing input") << " of " << leaves.size()
                  << " blocks (a multi-block series) is not supported.");
    return false;
  }
  const std::vector<double>& t = this->InputTimes;
  const double slack = curviflow::TimeSlack(t);
  vtkInformation* dataInfo = data->GetInformation();
  const double delivered = dataInfo->Has(vtkDataObject::DATA_TIME_STEP())
    ? dataInfo->Get(vtkDataObject::DATA_TIME_STEP())
    : requested;
  const int index =
    static_cast<int>(std::lower_bound(t.begin(), t.end(), delivered - slack) - t.begin());
  if (index >= static_cast<int>(t.size()) || std::abs(t[index] - requested) > slack ||
    std::abs(delivered - requested) > slack)
  {
    vtkErrorMacro(<< "The upstream delivered time " << delivered << " for the stored step at "
                  << requested << ": it does not honour UPDATE_TIME_STEP.");
    return false;
  }
  r.Latest = image;
  if (r.Find(index))
  {
    return true;
  }
  // Only the bracket of the time reached is kept, and what is not is dropped before the new
  // field is made: at most two fields at any moment.
  const int k = BracketStart(t, r.Time);
  r.Fields.erase(std::remove_if(r.Fields.begin(), r.Fields.end(),
                   [k](const StoredField& s) { return s.Index < k || s.Index > k + 1; }),
    r.Fields.end());
  StoredField stored;
  stored.Index = index;
  std::string error;
  if (!curviflow::AdvectionFieldFromImage(image, stored.Field, error))
  {
    vtkErrorMacro(<< "Stored step " << index << " (time " << t[index] << "): " << error);
    return false;
  }
  const curviflow::AdvectionField& f = stored.Field.Field;
  if (!r.Initialised)
  {
    std::copy(f.Dims, f.Dims + 3, r.Dims);
    std::copy(f.Periodic, f.Periodic + 3, r.Periodic);
    if (!ReadInitialTexture(this->GetInputDataObject(1, 0), r.Dims, r.Initial, error))
    {
      vtkErrorMacro(<< error);
      return false;
    }
    r.Values = r.Initial;
    const double speed = curviflow::RobustTexelSpeed(image, stored.Field);
    const double spacing = t[1] - t[0];
    r.Step =
      this->TimeStep > 0.0 ? this->TimeStep : (speed > 0.0 ? this->TexelsPerStep / speed : spacing);
    if (!(r.Step > 0.0) || (r.Target - r.Start) / r.Step > MaximumRunSteps)
    {
      vtkErrorMacro(<< "A time step of " << r.Step << " would take more than " << MaximumRunSteps
                    << " steps over [" << r.Start << ", " << r.Target << "].");
      return false;
    }
    r.Initialised = true;
  }
  else if (!std::equal(f.Dims, f.Dims + 3, r.Dims) ||
    !std::equal(f.Periodic, f.Periodic + 3, r.Periodic))
  {
    vtkErrorMacro(<< "Stored step " << index << " (time " << t[index] << ") has " << f.Dims[0]
                  << " x " << f.Dims[1] << " x " << f.Dims[2]
                  << " texels or other periodic axes than the first step's " << r.Dims[0] << " x "
                  << r.Dims[1] << " x " << r.Dims[2] << ".");
    return false;
  }
  r.Fields.push_back(std::move(stored));
  std::sort(r.Fields.begin(), r.Fields.end(),
    [](const StoredField& a, const StoredField& b) { return a.Index < b.Index; });
  r.Resident = std::max(r.Resident, static_cast<int>(r.Fields.size()));
  ++r.Read;
  return true;
}

namespace
{
/// The valid mask of an interval: a texel counts where both bracketing steps hold it.
const std::uint8_t* IntervalMask(const curviflow::ImageAdvectionField& a,
  const curviflow::ImageAdvectionField& b, std::vector<std::uint8_t>& both)
{
  if (a.Valid.empty() || b.Valid.empty())
  {
    return a.Valid.empty() ? (b.Valid.empty() ? nullptr : b.Valid.data()) : a.Valid.data();
  }
  if (a.Valid == b.Valid)
  {
    return a.Valid.data();
  }
  both.resize(a.Valid.size());
  for (std::size_t i = 0; i < both.size(); ++i)
  {
    both[i] = a.Valid[i] && b.Valid[i] ? 1 : 0;
  }
  return both.data();
}
}

bool vtkUnsteadyTextureAdvection::AdvanceHeld()
{
  Run& r = *this->State;
  const std::vector<double>& t = this->InputTimes;
  const double slack = curviflow::TimeSlack(t);
  const bool coordinates = this->Mode == COORDINATES;
  const std::int64_t n = static_cast<std::int64_t>(r.Values.size());
  if (coordinates && r.Coordinates.empty())
  {
    r.Coordinates.resize(3 * r.Values.size());
    const std::int64_t ij = r.Dims[0] * std::int64_t(r.Dims[1]);
    for (std::int64_t i = 0; i < n; ++i)
    {
      r.Coordinates[3 * i] = float(i % r.Dims[0]);
      r.Coordinates[3 * i + 1] = float((i / r.Dims[0]) % r.Dims[1]);
      r.Coordinates[3 * i + 2] = float(i / ij);
    }
  }
  curviflow::AdvectionStepOptions o;
  o.Scheme = this->Scheme == MACCORMACK ? curviflow::AdvectionScheme::MacCormack
                                        : curviflow::AdvectionScheme::SemiLagrangian;
  o.Method = static_cast<curviflow::Integrator>(this->Integrator);
  o.InflowValue = static_cast<float>(this->InflowValue);
  o.Attenuation = static_cast<float>(this->Attenuation);
  o.InjectionPeriod = this->InjectionPeriod;
  o.InjectionSteps = this->InjectionSteps;
  o.SubSteps.MaximumSubSteps = this->MaximumSubSteps;
  o.SubSteps.MaximumTexels = this->SubStepTexels;
  std::vector<std::uint8_t> both;
  while (r.Time < r.Target - slack)
  {
    const int k = BracketStart(t, r.Time);
    const StoredField* a = r.Find(k);
    const StoredField* b = r.Find(k + 1);
    if (!a || !b)
    {
      r.Next = a ? k + 1 : k;
      return true;
    }
    curviflow::AdvectionField f = a->Field.Field;
    f.Valid = IntervalMask(a->Field, b->Field, both);
    f.LaterVelocity = b->Field.Field.Velocity;
    f.EarlierTime = t[k];
    f.LaterTime = t[k + 1];
    Interval interval;
    interval.Field = &f;
    interval.Earlier = &a->Field.Field;
    interval.Later = &b->Field.Field;
    interval.EarlierIndex = k;
    interval.LaterIndex = k + 1;
    interval.Initial = r.Initial.data();
    const double end = std::min(t[k + 1], r.Target);
    const int steps = std::max(1, static_cast<int>(std::ceil((end - r.Time) / r.Step - 1e-9)));
    const double h = (end - r.Time) / steps;
    const double from = r.Time;
    for (int i = 0; i < steps; ++i)
    {
      o.TimeStep = h;
      o.EndTime = i + 1 == steps ? end : from + (i + 1) * h;
      o.FirstStep = r.Steps;
      o.Injection = this->ContinuousInjection && o.InjectsAt(0) ? r.Initial.data() : nullptr;
      if (coordinates)
      {
        r.CoordinateScratch.resize(r.Coordinates.size());
        ForTexels(n,
          [&](std::int64_t b0, std::int64_t e0)
          {
            curviflow::AdvectCoordinateStep(f, r.Coordinates.data(), r.CoordinateScratch.data(), h,
              o.Method, b0, e0, o.SubSteps, o.EndTime);
          });
        r.Coordinates.swap(r.CoordinateScratch);
      }
      else if (!this->StepValues(interval, o, r.Values))
      {
        return false;
      }
      r.Time = o.EndTime;
      ++r.Steps;
      ++r.StepsThisUpdate;
      this->UpdateProgress((r.Time - r.Start) / std::max(r.Target - r.Start, slack));
      if (this->CheckAbort())
      {
        return false;
      }
    }
  }
  r.Next = -1;
  return true;
}

bool vtkUnsteadyTextureAdvection::StepValues(
  const Interval& interval, const curviflow::AdvectionStepOptions& o, std::vector<float>& values)
{
  Run& r = *this->State;
  const curviflow::AdvectionField& f = *interval.Field;
  const std::int64_t n = static_cast<std::int64_t>(values.size());
  r.Scratch.resize(values.size());
  if (o.Scheme == curviflow::AdvectionScheme::MacCormack)
  {
    r.Hat.resize(values.size());
    r.Tilde.resize(values.size());
    curviflow::MacCormackStep(f, values.data(), r.Hat.data(), r.Tilde.data(), r.Scratch.data(), o,
      [&](auto&& kernel) { ForTexels(n, kernel); });
  }
  else
  {
    ForTexels(n,
      [&](std::int64_t b0, std::int64_t e0)
      { curviflow::AdvectScalarStep(f, values.data(), r.Scratch.data(), o, b0, e0); });
  }
  values.swap(r.Scratch);
  return true;
}

bool vtkUnsteadyTextureAdvection::SyncValues(std::vector<float>&)
{
  return true;
}

void vtkUnsteadyTextureAdvection::FillOutput(vtkImageData* output)
{
  Run& r = *this->State;
  output->ShallowCopy(r.Latest);
  vtkNew<vtkFloatArray> texture;
  texture->SetName(curviflow::names::Texture);
  texture->SetNumberOfTuples(static_cast<vtkIdType>(r.Values.size()));
  float* out = texture->GetPointer(0);
  if (this->Mode == COORDINATES && !r.Coordinates.empty())
  {
    curviflow::AdvectionField f;
    std::copy(r.Dims, r.Dims + 3, f.Dims);
    std::copy(r.Periodic, r.Periodic + 3, f.Periodic);
    const float inflow = static_cast<float>(this->InflowValue);
    for (std::size_t i = 0; i < r.Values.size(); ++i)
    {
      const float* c = &r.Coordinates[3 * i];
      out[i] = c[0] < 0.0f ? inflow
                           : static_cast<float>(curviflow::SamplePadded(
                               f, r.Initial.data(), glm::dvec3(c[0], c[1], c[2]), inflow));
    }
    vtkNew<vtkFloatArray> coordinates;
    coordinates->SetName("TextureCoordinates");
    coordinates->SetNumberOfComponents(3);
    coordinates->SetNumberOfTuples(static_cast<vtkIdType>(r.Values.size()));
    std::copy(r.Coordinates.begin(), r.Coordinates.end(), coordinates->GetPointer(0));
    output->GetPointData()->AddArray(coordinates);
  }
  else
  {
    std::copy(r.Values.begin(), r.Values.end(), out);
  }
  output->GetPointData()->SetScalars(texture);
  vtkFieldData* fd = output->GetFieldData();
  vtkNew<vtkDoubleArray> step, interval;
  step->SetName("TimeStep");
  step->InsertNextValue(r.Step);
  interval->SetName("AdvectedTime");
  interval->InsertNextValue(r.Start);
  interval->InsertNextValue(r.Time);
  vtkNew<vtkIntArray> read;
  read->SetName("StoredStepsRead");
  read->InsertNextValue(r.Read);
  vtkNew<vtkStringArray> backend;
  backend->SetName(curviflow::names::AdvectionBackend);
  backend->InsertNextValue(this->BackendName());
  fd->AddArray(step);
  fd->AddArray(interval);
  fd->AddArray(read);
  fd->AddArray(backend);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), r.Time);
}

bool vtkUnsteadyTextureAdvection::ReadStoredStep(int index)
{
  const double t = this->InputTimes[index];
  vtkDataObject* data = curviflow::UpstreamAt(this, t);
  if (!data)
  {
    vtkErrorMacro(<< "Stored step " << index << " (time " << t << ") could not be read.");
    return false;
  }
  return this->TakeStoredStep(data, t);
}

int vtkUnsteadyTextureAdvection::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->State)
  {
    return 0; // BeginUpdate said why
  }
  Run& r = *this->State;
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  bool ok = this->TakeStoredStep(in->Get(vtkDataObject::DATA_OBJECT()),
              in->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())) &&
    this->AdvanceHeld();
  while (ok && r.Next >= 0)
  {
    ok = this->ReadStoredStep(r.Next) && this->AdvanceHeld();
  }
  ok = ok && (this->Mode == COORDINATES || this->SyncValues(r.Values));
  if (!ok)
  {
    this->State.reset();
    return 0;
  }
  this->FillOutput(vtkImageData::GetData(outputVector, 0));
  this->LastTimeStep = r.Step;
  this->LastStepsTaken = r.StepsThisUpdate;
  this->LastTotalSteps = r.Steps;
  this->LastTime = r.Time;
  this->LastStoredStepsRead = r.Read;
  this->LastContinued = r.Continued;
  this->LastResidentFields = r.Resident;
  return 1;
}

void vtkUnsteadyTextureAdvection::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UseSeriesTimeRange: " << this->UseSeriesTimeRange << "\n";
  os << indent << "StartTime: " << this->StartTime << "\n";
  os << indent << "EndTime: " << this->EndTime << "\n";
  os << indent << "TimeStep: " << this->TimeStep << "\n";
  os << indent << "TexelsPerStep: " << this->TexelsPerStep << "\n";
  os << indent << "Mode: " << this->Mode << "\n";
  os << indent << "Scheme: " << this->Scheme << "\n";
  os << indent << "Integrator: " << this->Integrator << "\n";
  os << indent << "Attenuation: " << this->Attenuation << "\n";
  os << indent << "ContinuousInjection: " << this->ContinuousInjection << "\n";
  os << indent << "InjectionPeriod: " << this->InjectionPeriod << "\n";
  os << indent << "InjectionSteps: " << this->InjectionSteps << "\n";
  os << indent << "InflowValue: " << this->InflowValue << "\n";
  os << indent << "MaximumSubSteps: " << this->MaximumSubSteps << "\n";
  os << indent << "SubStepTexels: " << this->SubStepTexels << "\n";
  os << indent << "LastTimeStep: " << this->LastTimeStep << "\n";
  os << indent << "LastStepsTaken: " << this->LastStepsTaken << "\n";
  os << indent << "LastTotalSteps: " << this->LastTotalSteps << "\n";
  os << indent << "LastTime: " << this->LastTime << "\n";
  os << indent << "LastStoredStepsRead: " << this->LastStoredStepsRead << "\n";
  os << indent << "LastContinued: " << this->LastContinued << "\n";
  os << indent << "LastResidentFields: " << this->LastResidentFields << "\n";
  os << indent << "InputTimes: " << this->InputTimes.size() << "\n";
  os << indent << "State: " << (this->State ? "advected" : "none") << "\n";
}
