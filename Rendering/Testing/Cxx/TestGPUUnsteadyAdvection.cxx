// SPDX-License-Identifier: BSD-3-Clause
// The unsteady advection on the GPU (vtkOpenGLUnsteadyTextureAdvection) equals the CPU
// reference (vtkUnsteadyTextureAdvection) within 1e-4 through whole series of the analytic
// unsteady flows: the double gyre on a graded grid (semi-Lagrangian RK4 and Euler, MacCormack,
// continuous injection with fading, pulsed injection), and the vortex street round its O-grid
// (a periodic axis). Going on: a run continued in two updates equals one run, on the GPU too.
// Memory: a 40-step series keeps at most three stored steps' velocities on the GPU and uploads
// each stored step once. Through vtkCurviFlowPipeline: the series advects on the backend asked
// for, and the GPU's texture equals the CPU's.
#include "CurviFlowTestMacros.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurviFlowPipeline.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkGPUTextureAdvector.h"
#include "vtkGridMotionVelocity.h"
#include "vtkOpenGLUnsteadyTextureAdvection.h"

#include "vtkAlgorithmOutput.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace
{
constexpr double Tolerance = 1e-4;

/// Source -> motion -> C-Space -> the unsteady advection (GPU class, either backend).
struct Chain
{
  vtkNew<vtkCurvilinearFlowSource> Source;
  vtkNew<vtkGridMotionVelocity> Motion;
  vtkNew<vtkCToCSpaceResample> CSpace;
  vtkNew<vtkOpenGLUnsteadyTextureAdvection> Advection;
  vtkNew<vtkImageData> Initial;
  Chain(int caseType, int ni, int nj, int nk, int steps, double spacing)
  {
    this->Source->SetCase(caseType);
    this->Source->SetDimensions(ni, nj, nk);
    this->Source->SetNumberOfTimeSteps(steps);
    this->Source->SetTimeStepSpacing(spacing);
    this->Motion->SetInputConnection(this->Source->GetOutputPort());
    this->CSpace->SetInputConnection(this->Motion->GetOutputPort());
    this->Advection->SetInputConnection(this->CSpace->GetOutputPort());
  }
  /// A dye pattern on the C-Space texture's texels: bands along i and j, a box of 1s.
  bool Start()
  {
    this->CSpace->UpdateTimeStep(0.0);
    vtkImageData* image = vtkImageData::SafeDownCast(this->CSpace->GetOutputDataObject(0));
    if (!image)
      return false;
    int t[3];
    image->GetDimensions(t);
    this->Initial->SetDimensions(t);
    vtkNew<vtkFloatArray> dye;
    dye->SetNumberOfTuples(image->GetNumberOfPoints());
    for (vtkIdType n = 0; n < image->GetNumberOfPoints(); ++n)
    {
      const int i = int(n % t[0]), j = int((n / t[0]) % t[1]);
      const bool box = std::abs(i - t[0] / 3) < 3 && std::abs(j - t[1] / 2) < 3;
      dye->SetValue(n, box ? 1.0f : float(0.5 + 0.5 * std::sin(0.7 * i) * std::cos(0.45 * j)));
    }
    this->Initial->GetPointData()->SetScalars(dye);
    this->Advection->SetInitialTextureData(this->Initial);
    return true;
  }
  bool Update() { return this->Advection->GetExecutive()->Update() != 0; }
  std::string Backend()
  {
    vtkStringArray* b = vtkStringArray::SafeDownCast(
      this->Advection->GetOutput()->GetFieldData()->GetAbstractArray("AdvectionBackend"));
    return b ? b->GetValue(0) : "";
  }
  std::vector<float> Values()
  {
    vtkDataArray* s = this->Advection->GetOutput()->GetPointData()->GetScalars();
    std::vector<float> v(s ? s->GetNumberOfTuples() : 0);
    for (std::size_t n = 0; n < v.size(); ++n)
      v[n] = static_cast<float>(s->GetComponent(vtkIdType(n), 0));
    return v;
  }
};

/// Largest |GPU - CPU| after a whole-series run (negative: the GPU did not run; 1e30: failed).
double GPUVersusCPU(Chain& c)
{
  c.Advection->SetBackend(vtkOpenGLUnsteadyTextureAdvection::CPU);
  c.Advection->RestartAdvection();
  if (!c.Update() || c.Backend() != "CPU")
    return 1e30;
  const std::vector<float> cpu = c.Values();
  c.Advection->SetBackend(vtkOpenGLUnsteadyTextureAdvection::GPU);
  c.Advection->RestartAdvection();
  if (!c.Update())
    return 1e30;
  if (c.Backend() != "GPU")
    return -1.0;
  const std::vector<float> gpu = c.Values();
  if (gpu.size() != cpu.size() || cpu.empty())
    return 1e30;
  double diff = 0.0, moved = 0.0;
  const float* initial =
    vtkFloatArray::SafeDownCast(c.Initial->GetPointData()->GetScalars())->GetPointer(0);
  for (std::size_t n = 0; n < cpu.size(); ++n)
  {
    diff = std::max(diff, double(std::abs(gpu[n] - cpu[n])));
    moved = std::max(moved, double(std::abs(cpu[n] - initial[n])));
  }
  // (A texture that did not move would compare equal without testing anything.)
  return moved > 0.05 ? diff : 1e30;
}

/// The pipeline's advected series texture on @p backend into @p values; its report's unsteady
/// line into @p line.
bool PipelineTexture(int backend, std::vector<float>& values, std::string& line)
{
  vtkNew<vtkCurvilinearFlowSource> source;
  source->SetCaseToDoubleGyre();
  source->SetDimensions(41, 21, 3);
  source->SetNumberOfTimeSteps(5);
  source->SetTimeStepSpacing(0.5);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(160, 120);
  window->SetOffScreenRendering(1);
  vtkNew<vtkRenderer> ren;
  window->AddRenderer(ren);
  vtkNew<vtkCurviFlowPipeline> p;
  p->SetInputConnection(source->GetOutputPort());
  p->SetRenderer(ren);
  p->SetBackend(backend);
  p->SetSamplingFactor(1.0);
  if (!p->Update())
  {
    std::cerr << p->GetLastError() << "\n";
    return false;
  }
  const std::string report = p->GetReportText();
  const std::size_t at = report.find("unsteady:");
  line = at == std::string::npos ? "" : report.substr(at, report.find('\n', at) - at);
  vtkAlgorithmOutput* port = p->GetMapper()->GetInputConnection(1, 0);
  vtkImageData* image =
    port ? vtkImageData::SafeDownCast(port->GetProducer()->GetOutputDataObject(0)) : nullptr;
  vtkDataArray* s = image ? image->GetPointData()->GetScalars() : nullptr;
  values.resize(s ? s->GetNumberOfTuples() : 0);
  for (std::size_t n = 0; n < values.size(); ++n)
    values[n] = static_cast<float>(s->GetComponent(vtkIdType(n), 0));
  return !values.empty();
}

int CheckPipeline()
{
  std::vector<float> cpu, gpu;
  std::string cpuLine, gpuLine;
  CF_CHECK(PipelineTexture(vtkCurviFlowPipeline::CPU, cpu, cpuLine));
  CF_CHECK(PipelineTexture(vtkCurviFlowPipeline::GPU, gpu, gpuLine));
  std::cout << "pipeline, CPU: " << cpuLine << "\npipeline, GPU: " << gpuLine << "\n";
  CF_CHECK(cpuLine.find("on the CPU") != std::string::npos);
  CF_CHECK(gpuLine.find("on the GPU, 3 stored steps resident") != std::string::npos);
  CF_CHECK(cpu.size() == gpu.size());
  double diff = 0.0;
  for (std::size_t n = 0; n < cpu.size(); ++n)
    diff = std::max(diff, double(std::abs(cpu[n] - gpu[n])));
  std::cout << "pipeline texture, GPU - CPU: " << diff << "\n";
  CF_CHECK(diff <= Tolerance);
  return EXIT_SUCCESS;
}

int CheckCase(Chain& c, const char* what, bool& skipped)
{
  const double d = GPUVersusCPU(c);
  if (d < 0.0)
  {
    skipped = true;
    return EXIT_SUCCESS;
  }
  std::cout << what << ": GPU - CPU " << d << " in " << c.Advection->GetLastTotalSteps()
            << " steps\n";
  CF_CHECK_MSG(d <= Tolerance, what << ": " << d);
  return EXIT_SUCCESS;
}
}

int TestGPUUnsteadyAdvection(int, char*[])
{
  bool skipped = false;
  Chain gyre(vtkCurvilinearFlowSource::DOUBLE_GYRE, 41, 21, 3, 9, 0.5);
  CF_CHECK(gyre.Start());
  gyre.Advection->SetTimeStep(0.1);
  CF_CHECK(CheckCase(gyre, "double gyre, semi-Lagrangian RK4", skipped) == EXIT_SUCCESS);
  if (skipped)
  {
    std::cout << "No GPU context: skipped.\n";
    return 125;
  }
  gyre.Advection->SetIntegrator(0);
  CF_CHECK(CheckCase(gyre, "double gyre, Euler", skipped) == EXIT_SUCCESS);
  gyre.Advection->SetIntegrator(2);
  gyre.Advection->SetScheme(vtkUnsteadyTextureAdvection::MACCORMACK);
  CF_CHECK(CheckCase(gyre, "double gyre, MacCormack", skipped) == EXIT_SUCCESS);
  gyre.Advection->SetContinuousInjection(true);
  gyre.Advection->SetAttenuation(0.05);
  CF_CHECK(CheckCase(gyre, "double gyre, injection and fading", skipped) == EXIT_SUCCESS);
  gyre.Advection->SetInjectionPeriod(6);
  gyre.Advection->SetInjectionSteps(2);
  CF_CHECK(CheckCase(gyre, "double gyre, pulsed injection", skipped) == EXIT_SUCCESS);

  Chain street(vtkCurvilinearFlowSource::VORTEX_STREET, 17, 49, 3, 7, 0.25);
  CF_CHECK(street.Start());
  CF_CHECK(CheckCase(street, "vortex street (periodic axis)", skipped) == EXIT_SUCCESS);
  CF_CHECK(!skipped);

  // Continuation on the GPU: the first half, then the rest, equals one run.
  vtkOpenGLUnsteadyTextureAdvection* adv = gyre.Advection;
  adv->UseSeriesTimeRangeOff();
  adv->SetStartTime(0.0);
  adv->SetEndTime(4.0);
  adv->RestartAdvection();
  CF_CHECK(gyre.Update());
  const std::vector<float> whole = gyre.Values();
  const int wholeSteps = adv->GetLastTotalSteps();
  adv->RestartAdvection();
  adv->SetEndTime(2.0);
  CF_CHECK(gyre.Update());
  adv->SetEndTime(4.0);
  CF_CHECK(gyre.Update() && adv->GetLastContinued() && gyre.Backend() == "GPU");
  CF_CHECK(adv->GetLastTotalSteps() == wholeSteps && adv->GetLastStepsTaken() < wholeSteps);
  const std::vector<float> halves = gyre.Values();
  double diff = 0.0;
  for (std::size_t n = 0; n < whole.size(); ++n)
    diff = std::max(diff, double(std::abs(whole[n] - halves[n])));
  std::cout << "continued in two updates vs one run: " << diff << "\n";
  CF_CHECK(diff <= 1e-6);

  // Memory: 40 stored steps, at most three resident, each uploaded once.
  Chain longSeries(vtkCurvilinearFlowSource::DOUBLE_GYRE, 21, 11, 3, 40, 0.1);
  CF_CHECK(longSeries.Start());
  CF_CHECK(longSeries.Update() && longSeries.Backend() == "GPU");
  vtkOpenGLUnsteadyTextureAdvection* a = longSeries.Advection;
  std::cout << "40 stored steps: " << a->GetLastResidentTextures() << " resident, "
            << a->GetLastVelocityUploads() << " uploads, " << a->GetLastStoredStepsRead()
            << " read\n";
  CF_CHECK(a->GetLastResidentTextures() == 3 && a->GetLastVelocityUploads() == 40);
  CF_CHECK(a->GetAdvector()->GetResidentStoredVelocities() <= 3);
  return CheckPipeline();
}
