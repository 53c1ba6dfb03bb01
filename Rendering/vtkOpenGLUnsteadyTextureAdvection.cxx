// SPDX-License-Identifier: BSD-3-Clause
#include "vtkOpenGLUnsteadyTextureAdvection.h"

#include "TextureAdvectionKernel.h"
#include "vtkGPUTextureAdvector.h"

#include "vtkObjectFactory.h"
#include "vtkRenderWindow.h"

vtkStandardNewMacro(vtkOpenGLUnsteadyTextureAdvection);

vtkOpenGLUnsteadyTextureAdvection::vtkOpenGLUnsteadyTextureAdvection()
  : Advector(vtkSmartPointer<vtkGPUTextureAdvector>::New())
{
}

vtkOpenGLUnsteadyTextureAdvection::~vtkOpenGLUnsteadyTextureAdvection()
{
  this->ReleaseGraphicsResources(this->Advector->GetRenderWindow());
}

void vtkOpenGLUnsteadyTextureAdvection::SetRenderWindow(vtkRenderWindow* window)
{
  if (window && window == this->Advector->GetRenderWindow())
  {
    return; // (the same context: the GPU state stays)
  }
  this->Advector->SetRenderWindow(window);
  this->RestartAdvection(); // (the values on the GPU went with the old context)
}

vtkRenderWindow* vtkOpenGLUnsteadyTextureAdvection::GetRenderWindow()
{
  return this->Advector->GetRenderWindow();
}

vtkGPUTextureAdvector* vtkOpenGLUnsteadyTextureAdvection::GetAdvector()
{
  return this->Advector;
}

void vtkOpenGLUnsteadyTextureAdvection::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Advector->ReleaseGraphicsResources(window);
  if (this->ValuesOnGPU)
  {
    this->RestartAdvection();
  }
  this->ValuesOnGPU = false;
}

void vtkOpenGLUnsteadyTextureAdvection::StartRun()
{
  this->ValuesOnGPU = false;
  this->RunOnCPU = this->Backend == CPU || this->GetMode() == COORDINATES;
  this->LastResidentTextures = 0;
  this->LastVelocityUploads = 0;
}

const char* vtkOpenGLUnsteadyTextureAdvection::BackendName() const
{
  return this->ValuesOnGPU ? "GPU" : "CPU";
}

bool vtkOpenGLUnsteadyTextureAdvection::PrepareGPU(
  const Interval& in, const curviflow::AdvectionStepOptions& o, const std::vector<float>& values)
{
  vtkGPUTextureAdvector* gpu = this->Advector;
  const long long keep[2] = { in.EarlierIndex, in.LaterIndex };
  if (!this->ValuesOnGPU)
  {
    gpu->ForgetStoredVelocities(); // (a new run: the steps may hold other data)
  }
  if (!gpu->UploadStoredVelocity(in.EarlierIndex, *in.Earlier, keep) ||
    !gpu->UploadStoredVelocity(in.LaterIndex, *in.Later, keep) ||
    !gpu->BindInterval(in.EarlierIndex, in.Field->EarlierTime, in.LaterIndex, in.Field->LaterTime))
  {
    return false;
  }
  if (!this->ValuesOnGPU)
  {
    gpu->SetHardwareInterpolation(false);
    gpu->SetTexturePrecision(vtkTextureAdvection::FLOAT32);
    if (!gpu->SetValues(values.data(), o.InflowValue) ||
      !gpu->SetInjection(this->GetContinuousInjection() ? in.Initial : nullptr))
    {
      return false;
    }
  }
  return true;
}

bool vtkOpenGLUnsteadyTextureAdvection::StepValues(
  const Interval& in, const curviflow::AdvectionStepOptions& o, std::vector<float>& values)
{
  if (this->RunOnCPU)
  {
    return this->Superclass::StepValues(in, o, values);
  }
  vtkGPUTextureAdvector* gpu = this->Advector;
  curviflow::AdvectionStepOptions step = o;
  step.Injection = nullptr; // (the injection texture, at the steps o.InjectsAt says)
  const bool ok = gpu->Initialize() && this->PrepareGPU(in, o, values) && gpu->Advance(1, step);
  if (ok)
  {
    this->ValuesOnGPU = true;
    this->LastResidentTextures = gpu->GetResidentStoredVelocities();
    this->LastVelocityUploads = gpu->GetStoredVelocityUploads();
    return true;
  }
  if (!this->ValuesOnGPU)
  {
    vtkWarningMacro("GPU unsteady advection is not available (" << gpu->GetLastError()
                                                                << "); using the CPU backend.");
    this->RunOnCPU = true;
    return this->Superclass::StepValues(in, o, values);
  }
  vtkErrorMacro(<< "The GPU unsteady advection failed in the middle of a run ("
                << gpu->GetLastError() << ").");
  this->ValuesOnGPU = false;
  return false;
}

bool vtkOpenGLUnsteadyTextureAdvection::SyncValues(std::vector<float>& values)
{
  if (!this->ValuesOnGPU)
  {
    return true;
  }
  if (!this->Advector->Download(values.data()))
  {
    vtkErrorMacro(<< "The GPU values could not be read back (" << this->Advector->GetLastError()
                  << ").");
    this->ValuesOnGPU = false;
    return false;
  }
  return true;
}

void vtkOpenGLUnsteadyTextureAdvection::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Backend: " << (this->Backend == CPU ? "CPU" : "GPU") << "\n";
  os << indent << "RenderWindow: " << this->Advector->GetRenderWindow() << "\n";
  os << indent << "ValuesOnGPU: " << this->ValuesOnGPU << "\n";
  os << indent << "RunOnCPU: " << this->RunOnCPU << "\n";
  os << indent << "LastResidentTextures: " << this->LastResidentTextures << "\n";
  os << indent << "LastVelocityUploads: " << this->LastVelocityUploads << "\n";
}
