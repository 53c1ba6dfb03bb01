// SPDX-License-Identifier: BSD-3-Clause
// vtkCurvilinearSliceMapper against analytic pixel values on a box grid seen face-on with a
// parallel camera: the composited opacity of a constant field is 1 - (1 - a)^(L / unit) for
// any slice spacing (opacity correction); colouring by a second (vector) array maps its
// magnitude through the colour transfer function while the texture drives the opacity;
// cropping removes exactly the regions its flags drop; an unsupported blend mode is an error.
#include "CurviFlowImageCompare.h"
#include "CurviFlowTestMacros.h"
#include "vtkCurvilinearSliceMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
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
#include <iostream>
#include <sstream>

namespace
{
const double L = 0.5; // box depth along the view direction
const int W = 100;    // window size; the box [0,1]^2 fills it exactly
const double A = 0.3; // opacity per unit distance
const double U = 0.1; // unit distance

struct Scene
{
  vtkNew<vtkStructuredGrid> Grid;
  vtkNew<vtkCurvilinearSliceMapper> Mapper;
  vtkNew<vtkColorTransferFunction> Color;
  vtkNew<vtkPiecewiseFunction> Opacity;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkTest::ErrorObserver> Errors;
  Scene()
  {
    // A sheared-free box [0,1] x [0,1] x [0,L], 6 x 6 x 4 nodes, constant scalar 1 and a
    // vector (x, 0, 0) whose magnitude is x.
    const int n[3] = { 6, 6, 4 };
    this->Grid->SetDimensions(n[0], n[1], n[2]);
    vtkNew<vtkPoints> pts;
    vtkNew<vtkFloatArray> one, vec;
    one->SetName("one");
    vec->SetName("vec");
    vec->SetNumberOfComponents(3);
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
        {
          const double x = double(i) / (n[0] - 1);
          pts->InsertNextPoint(x, double(j) / (n[1] - 1), L * k / (n[2] - 1));
          one->InsertNextValue(1.0f);
          vec->InsertNextTuple3(x, 0.0, 0.0);
        }
    this->Grid->SetPoints(pts);
    this->Grid->GetPointData()->SetScalars(one);
    this->Grid->GetPointData()->AddArray(vec);
    this->Mapper->SetInputData(this->Grid);
    this->Color->AddRGBPoint(0.0, 1.0, 0.0, 0.0);
    this->Color->AddRGBPoint(1.0, 0.0, 0.0, 1.0);
    this->Opacity->AddPoint(0.0, 0.0);
    this->Opacity->AddPoint(1.0, A);
    this->Property->SetColor(this->Color);
    this->Property->SetScalarOpacity(this->Opacity);
    this->Property->SetScalarOpacityUnitDistance(U);
    this->Property->SetInterpolationTypeToLinear();
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Window->AddRenderer(this->Renderer);
    this->Window->SetSize(W, W);
    this->Window->SetMultiSamples(0);
    vtkCamera* cam = this->Renderer->GetActiveCamera();
    cam->ParallelProjectionOn();
    cam->SetPosition(0.5, 0.5, 5.0);
    cam->SetFocalPoint(0.5, 0.5, 0.0);
    cam->SetViewUp(0, 1, 0);
    cam->SetParallelScale(0.5);
    cam->SetClippingRange(1.0, 10.0);
    this->Mapper->AddObserver(vtkCommand::ErrorEvent, this->Errors);
  }
  std::vector<unsigned char> Render()
  {
    this->Window->Render();
    return cftest::Capture(this->Window);
  }
};

/// Channel c of the pixel at fractions (fx, fy) of the window.
int Pixel(const std::vector<unsigned char>& img, double fx, double fy, int c)
{
  const int x = int(fx * W), y = int(fy * W);
  return img[3 * (std::size_t(y) * W + x) + c];
}
}

int TestSliceMapperOptions(int, char*[])
{
  Scene s;
  const double alpha = 1.0 - std::pow(1.0 - A, L / U); // 0.8319
  // The colour at scalar 1 is blue: the blue channel is 255 alpha (premultiplied over black).
  for (double spacing : { 0.01, 0.05, 0.0025 })
  {
    s.Mapper->SetSampleDistance(spacing);
    const auto img = s.Render();
    const int blue = Pixel(img, 0.5, 0.5, 2), red = Pixel(img, 0.5, 0.5, 0);
    std::cout << "spacing " << spacing << ": " << s.Mapper->GetLastPlaneCount() << " planes, blue "
              << blue << " (analytic " << 255.0 * alpha << "), red " << red << std::endl;
    CF_CHECK(s.Mapper->GetLastPlaneCount() == int(std::lround(L / spacing)));
    CF_CHECK(std::abs(blue - 255.0 * alpha) <= 1.0 && red <= 1);
    CF_CHECK(s.Mapper->GetLastFloatingPointBlending());
    // Uniform over the box, background outside (the box fills the window exactly).
    CF_CHECK(std::abs(Pixel(img, 0.05, 0.95, 2) - blue) <= 1);
    CF_CHECK(!s.Errors->GetError());
  }

  // Colour by the magnitude of "vec" (= x): colour(x) = (1 - x, 0, x), opacity from "one".
  s.Mapper->SetSampleDistance(0.01);
  s.Mapper->SetColorArrayName("vec");
  {
    const auto img = s.Render();
    for (double fx : { 0.15, 0.5, 0.85 })
    {
      const double x = (int(fx * W) + 0.5) / W;
      const int red = Pixel(img, fx, 0.5, 0), blue = Pixel(img, fx, 0.5, 2);
      std::cout << "colour by |vec| at x = " << x << ": red " << red << " (analytic "
                << 255.0 * alpha * (1 - x) << "), blue " << blue << " (analytic "
                << 255.0 * alpha * x << ")" << std::endl;
      CF_CHECK(std::abs(red - 255.0 * alpha * (1 - x)) <= 1.0);
      CF_CHECK(std::abs(blue - 255.0 * alpha * x) <= 1.0);
    }
  }
  s.Mapper->SetColorArrayName("no such array");
  s.Render();
  CF_CHECK(s.Errors->GetError() &&
    s.Errors->GetErrorMessage().find("no point array 'no such array'") != std::string::npos);
  CF_CHECK(s.Mapper->GetLastTriangleCount() == 0);
  s.Errors->Clear();
  s.Mapper->SetColorArrayName(nullptr);

  // Cropping: keep the centre column (x, y in [0.3, 0.7], all z): outside it is background,
  // inside the image is unchanged.
  const auto full = s.Render();
  s.Mapper->CroppingOn();
  s.Mapper->SetCroppingRegionPlanes(0.3, 0.7, 0.3, 0.7, -1.0, 2.0);
  s.Mapper->SetCroppingRegionFlagsToSubVolume();
  {
    const auto img = s.Render();
    const long covered = cftest::Covered(img), all = cftest::Covered(full);
    std::cout << "cropped: " << covered << " of " << all << " pixels" << std::endl;
    CF_CHECK(all == W * W && std::abs(covered - 0.16 * W * W) <= 2 * 0.4 * W + 4);
    CF_CHECK(Pixel(img, 0.5, 0.5, 2) == Pixel(full, 0.5, 0.5, 2));
    CF_CHECK(Pixel(img, 0.2, 0.5, 2) == 0 && Pixel(img, 0.5, 0.8, 2) == 0);
  }
  // The inverted cross keeps the four corner columns only.
  s.Mapper->SetCroppingRegionFlagsToInvertedCross();
  {
    const auto img = s.Render();
    CF_CHECK(Pixel(img, 0.1, 0.1, 2) == Pixel(full, 0.1, 0.1, 2));
    CF_CHECK(Pixel(img, 0.5, 0.5, 2) == 0 && Pixel(img, 0.5, 0.1, 2) == 0);
  }
  s.Mapper->CroppingOff();

  // Unsupported blend mode: a clear error, nothing drawn.
  s.Mapper->SetBlendModeToMaximumIntensity();
  s.Render();
  CF_CHECK(
    s.Errors->GetError() && s.Errors->GetErrorMessage().find("not supported") != std::string::npos);
  CF_CHECK(s.Mapper->GetLastTriangleCount() == 0);
  std::ostringstream print;
  s.Mapper->Print(print);
  CF_CHECK(print.str().find("Mode: PerCell") != std::string::npos);
  return EXIT_SUCCESS;
}
