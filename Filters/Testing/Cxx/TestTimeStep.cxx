// SPDX-License-Identifier: BSD-3-Clause
// vtkTextureAdvection's time step: by default (TimeStep 0) one texel per step for the
// 95th-percentile texel speed of the valid, unregularised texels, so that the paper's
// cylinder, whose axis r = 0 is a singular line of regularised nodes, moves its median texel
// between 0.5 and 5 texels per step (the fastest texel alone would freeze it); the step used
// is reported; a negative or non-finite step is an error; a zero field, a step that moves
// nothing and one that flushes the texture out get warnings naming the problem. Pulsed
// injection enters the source in the steps it should.
#include "CSpaceTestUtilities.h"
#include "CurviFlowFieldContract.h"
#include "CurviFlowTestMacros.h"
#include "TextureAdvectionKernel.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkTextureAdvection.h"

#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <string>

namespace
{
/// The cylinder with its axis, resampled (16 x 16 x 16 texels).
vtkImageData* PaperCylinder(vtkCToCSpaceResample* cs, vtkCurvilinearFlowSource* src)
{
  src->SetCaseToPaperCylinder();
  cs->SetInputConnection(src->GetOutputPort());
  cs->Update();
  return vtkImageData::SafeDownCast(cs->GetOutputDataObject(0));
}

/// The paper cylinder's C-Space image with its velocity set to zero.
vtkSmartPointer<vtkImageData> StillCylinder()
{
  vtkNew<vtkCurvilinearFlowSource> src;
  vtkNew<vtkCToCSpaceResample> cs;
  auto still = vtkSmartPointer<vtkImageData>::New();
  still->DeepCopy(PaperCylinder(cs, src));
  still->GetPointData()->GetArray(curviflow::names::CSpaceVelocity)->Fill(0.0);
  return still;
}

int CheckAutomaticStep()
{
  vtkNew<vtkCurvilinearFlowSource> src;
  vtkNew<vtkCToCSpaceResample> cs;
  vtkImageData* img = PaperCylinder(cs, src);
  curviflow::ImageAdvectionField field;
  std::string error;
  CF_CHECK(curviflow::AdvectionFieldFromImage(img, field, error));
  const double median = curviflow::TexelSpeedQuantile(field.Field, nullptr, 0.5);

  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputConnection(cs->GetOutputPort());
  adv->SetNumberOfSteps(20);
  adv->Update();
  const double dt = adv->GetLastTimeStep();
  const double medianPerStep = median * dt;
  const double fastestRule = 3.0 / field.MaximumTexelSpeed; // 3 CFL of the fastest texel
  std::cout << "automatic step " << dt << ": the median texel moves " << medianPerStep
            << " texels per step (3 CFL of the fastest texel: " << median * fastestRule << ")\n";
  CF_CHECK(medianPerStep >= 0.5 && medianPerStep <= 5.0);
  vtkDataArray* reported = adv->GetOutput()->GetFieldData()->GetArray("TimeStep");
  CF_CHECK(reported && reported->GetTuple1(0) == dt);

  adv->SetTimeStep(0.25); // a given step is used as it is
  adv->Update();
  CF_CHECK(adv->GetLastTimeStep() == 0.25);
  return EXIT_SUCCESS;
}

int CheckBadSteps()
{
  vtkNew<vtkCurvilinearFlowSource> src;
  vtkNew<vtkCToCSpaceResample> cs;
  PaperCylinder(cs, src);
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputConnection(cs->GetOutputPort());
  cftest::ErrorCatcher errors(adv);
  for (double bad :
    { -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity() })
  {
    errors.Clear();
    adv->SetTimeStep(bad);
    CF_CHECK(!adv->GetExecutive()->Update());
    CF_CHECK(errors.Message().find("is not a time step") != std::string::npos);
  }
  errors.Clear();
  adv->SetTimeStep(1e-9); // moves nothing
  adv->SetNumberOfSteps(10);
  CF_CHECK(adv->GetExecutive()->Update());
  CF_CHECK(errors.Algorithm->GetWarning() &&
    errors.Algorithm->GetWarningMessage().find("hardly move") != std::string::npos);
  errors.Clear();
  adv->SetTimeStep(1e3); // the cylinder's flow turns round its periodic axis: nothing leaves
  CF_CHECK(adv->GetExecutive()->Update());
  CF_CHECK(!errors.Algorithm->GetWarning());

  vtkNew<vtkCurvilinearFlowSource> channel; // through-flow: a long run flushes the texture out
  channel->SetCaseToBoundaryLayer();
  vtkNew<vtkCToCSpaceResample> cs2;
  cs2->SetInputConnection(channel->GetOutputPort());
  vtkNew<vtkTextureAdvection> through;
  through->SetInputConnection(cs2->GetOutputPort());
  through->SetNumberOfSteps(200);
  cftest::ErrorCatcher flush(through);
  CF_CHECK(through->GetExecutive()->Update());
  CF_CHECK(flush.Algorithm->GetWarning() &&
    flush.Algorithm->GetWarningMessage().find("leaves the domain") != std::string::npos);
  flush.Clear();
  through->SetNumberOfSteps(4); // four texels of the 95th-percentile texel: no warning
  CF_CHECK(through->GetExecutive()->Update());
  CF_CHECK(!flush.Algorithm->GetWarning());
  return EXIT_SUCCESS;
}

int CheckZeroField()
{
  vtkSmartPointer<vtkImageData> still = StillCylinder();
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputData(still);
  cftest::ErrorCatcher errors(adv);
  CF_CHECK(adv->GetExecutive()->Update());
  CF_CHECK(errors.Algorithm->GetWarning() &&
    errors.Algorithm->GetWarningMessage().find("zero everywhere") != std::string::npos);
  errors.Clear(); // an empty dye set (a box beyond the texture) is said too
  adv->SetInitialTexture(vtkTextureAdvection::DYE_BOX);
  adv->SetDyeBox(100.0, 110.0, 100.0, 110.0, 100.0, 110.0);
  CF_CHECK(adv->GetExecutive()->Update());
  CF_CHECK(errors.Algorithm->GetWarning() &&
    errors.Algorithm->GetWarningMessage().find("dye set is empty") != std::string::npos);
  return EXIT_SUCCESS;
}

/// Pulsed injection: the source enters in the first 2 of every 4 steps only (a still field
/// with fading 1/2 shows it: 1 after an injecting step, halved after each other one).
int CheckPulsedInjection()
{
  vtkSmartPointer<vtkImageData> still = StillCylinder();
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputData(still);
  adv->SetInitialTexture(vtkTextureAdvection::DYE_BOX);
  adv->SetDyeBox(4.0, 8.0, 4.0, 8.0, 4.0, 8.0);
  adv->SetContinuousInjection(true);
  adv->SetAttenuation(0.5);
  adv->SetInjectionPeriod(4);
  adv->SetInjectionSteps(2);
  adv->SetTimeStep(1.0);
  const double expected[] = { 1.0, 1.0, 1.0, 0.5, 0.25, 1.0, 1.0, 0.5 }; // after 0..7 steps
  for (int steps = 0; steps < 8; ++steps)
  {
    adv->SetNumberOfSteps(steps);
    adv->Update();
    const double v =
      adv->GetOutput()->GetPointData()->GetScalars()->GetTuple1((vtkIdType(6) * 16 + 6) * 16 + 6);
    CF_CHECK_MSG(std::abs(v - expected[steps]) < 1e-6, steps << " steps: " << v);
  }
  return EXIT_SUCCESS;
}
}

int TestTimeStep(int, char*[])
{
  if (CheckAutomaticStep() != EXIT_SUCCESS || CheckBadSteps() != EXIT_SUCCESS ||
    CheckZeroField() != EXIT_SUCCESS || CheckPulsedInjection() != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
