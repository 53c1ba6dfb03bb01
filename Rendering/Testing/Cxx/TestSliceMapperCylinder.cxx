// SPDX-License-Identifier: BSD-3-Clause
// The paper's Fig. 3: a dye trail advected in C-Space on the synthetic cylinder (a straight
// line there) rendered in P-Space by vtkCurvilinearSliceMapper (per cell): a circular arc.
// An opaque sphere in front of part of the trail must occlude it. Image regression test.
#include "CurviFlowImageCompare.h"
#include "vtkCToCSpaceResample.h"
#include "vtkColorTransferFunction.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkCurvilinearSliceMapper.h"
#include "vtkTextureAdvection.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <iostream>

int TestSliceMapperCylinder(int argc, char* argv[])
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToCylinder();
  src->SetInnerRadius(0.4);
  src->SetOuterRadius(1.0);
  src->SetHeight(0.4);
  src->SetDimensions(16, 49, 6);
  vtkNew<vtkCToCSpaceResample> cs;
  cs->SetInputConnection(src->GetOutputPort());
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputConnection(cs->GetOutputPort());
  adv->SetInitialTexture(vtkTextureAdvection::DYE_BOX);
  adv->SetDyeBox(4.0, 10.0, 0.0, 2.0, 0.0, 5.0);
  adv->ContinuousInjectionOn();
  adv->SetAttenuation(0.03);
  adv->SetNumberOfSteps(60);
  adv->SetTimeStep(2.0 * 3.14159265358979323846 / 96.0); // half a revolution in 48 steps
  adv->SetIntegrator(vtkTextureAdvection::RK4);

  vtkNew<vtkCurvilinearSliceMapper> mapper;
  mapper->SetInputConnection(src->GetOutputPort());
  mapper->SetTextureConnection(adv->GetOutputPort());
  mapper->SetSampleDistance(0.01);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.1, 0.2, 0.9);
  color->AddRGBPoint(0.5, 0.9, 0.9, 0.2);
  color->AddRGBPoint(1.0, 1.0, 0.3, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.05, 0.02);
  opacity->AddPoint(1.0, 0.9);
  vtkNew<vtkVolumeProperty> prop;
  prop->SetColor(color);
  prop->SetScalarOpacity(opacity);
  prop->SetInterpolationTypeToLinear();
  prop->SetScalarOpacityUnitDistance(0.05);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(prop);

  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(0.0, -0.7, 0.6);
  sphere->SetRadius(0.18);
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(32);
  vtkNew<vtkPolyDataMapper> sm;
  sm->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> ball;
  ball->SetMapper(sm);
  ball->GetProperty()->SetColor(0.8, 0.8, 0.8);

  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0.0, 0.0, 0.0);
  ren->AddVolume(volume);
  ren->AddActor(ball);
  vtkNew<vtkRenderWindow> win;
  win->SetSize(300, 300);
  win->AddRenderer(ren);
  win->SetMultiSamples(0);
  ren->GetActiveCamera()->SetPosition(0.0, 0.0, 5.0);
  ren->GetActiveCamera()->SetFocalPoint(0.0, 0.0, 0.2);
  ren->GetActiveCamera()->SetViewUp(0.0, 1.0, 0.0);
  ren->ResetCamera();
  win->Render();
  std::cout << "slice triangles: " << mapper->GetLastTriangleCount() << std::endl;
  if (mapper->GetLastTriangleCount() == 0)
  {
    return EXIT_FAILURE;
  }
  return cftest::CompareWithBaseline(win, argc, argv);
}
