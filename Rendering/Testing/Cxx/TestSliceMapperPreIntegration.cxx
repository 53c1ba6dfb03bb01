// SPDX-License-Identifier: BSD-3-Clause
// Pre-integrated classification against one sample per slice, on what bands: a thin sheet of
// dye (a Gaussian of width 0.004 across the plane x + z = 0.4, tilted 45 degrees to the view,
// resolved by the 129 x 3 x 129 grid) seen through 24 slices, 4 times its thickness apart.
// Per-slice classification shows the sheet as a row of separate stripes along x; the slab integral
// shows one band. Measured: the high-frequency energy of the image along x (squared second
// differences of a row) must fall by at least a factor of 4, the total brightness stay within 10 %,
// and a constant texture give the same picture either way (the opacity law is unchanged).
// Jittering (UseJittering, per-slice classification) turns the stripes into per-pixel noise:
// averaged over a band of rows (the noise averages out, the stripes run across the rows) the
// energy must fall by at least a factor of 4, the brightness stay within 10 %, and a constant
// texture again give the same picture.
#include "CurviFlowImageCompare.h"
#include "CurviFlowSliceScene.h"
#include "CurviFlowTestMacros.h"
#include "vtkCurvilinearSliceMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <iostream>

namespace
{
const int W = 128;

vtkSmartPointer<vtkStructuredGrid> SheetGrid(bool constant)
{
  const int n[3] = { 9, 3, 9 }; // f is trilinear: exact on any grid
  auto grid = vtkSmartPointer<vtkStructuredGrid>::New();
  grid->SetDimensions(n);
  vtkNew<vtkPoints> pts;
  vtkNew<vtkFloatArray> f;
  f->SetName("f");
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
      {
        const double x = double(i) / (n[0] - 1), z = 0.5 * k / (n[2] - 1);
        pts->InsertNextPoint(x, double(j) / (n[1] - 1), z);
        f->InsertNextValue(constant ? 0.5f : float((x + z) / 1.5));
      }
  grid->SetPoints(pts);
  grid->GetPointData()->SetScalars(f);
  return grid;
}

struct Scene : cftest::SliceScene
{
  Scene()
    : cftest::SliceScene(W)
  {
    this->Color->RemoveAllPoints();
    this->Opacity->RemoveAllPoints();
    this->Color->AddRGBPoint(0.0, 1, 1, 1);
    this->Color->AddRGBPoint(1.0, 1, 1, 1);
    this->Opacity->AddPoint(0.0, 0.0);
    this->Opacity->AddPoint(0.49, 0.0);
    this->Opacity->AddPoint(0.5, 0.8);
    this->Opacity->AddPoint(0.51, 0.0);
    this->Opacity->AddPoint(1.0, 0.0);
    this->Property->SetScalarOpacityUnitDistance(0.02);
    this->Mapper->SetSampleDistance(0.5 / 24.0);
    cftest::FaceOnCamera(this->Renderer->GetActiveCamera(), 0.5, 0.5, 0.5);
  }
  std::vector<unsigned char> Render(bool preIntegrate, bool jitter = false)
  {
    this->Mapper->SetPreIntegration(preIntegrate);
    this->Mapper->SetUseJittering(jitter);
    this->Window->Render();
    return cftest::Capture(this->Window);
  }
};

/// Sum of squared second differences along x of the middle row (averaged over @p rows rows
/// about it), and the row's sum.
void RowEnergy(const std::vector<unsigned char>& img, double& energy, double& sum, int rows = 1)
{
  energy = sum = 0.0;
  const int y0 = W / 2 - rows / 2;
  for (int x = 1; x + 1 < W; ++x)
  {
    auto at = [&](int i)
    {
      double v = 0.0;
      for (int y = y0; y < y0 + rows; ++y)
        v += double(img[3 * (y * W + i)]);
      return v / rows;
    };
    const double d2 = at(x - 1) - 2.0 * at(x) + at(x + 1);
    energy += d2 * d2;
    sum += at(x);
  }
}
}

int TestSliceMapperPreIntegration(int, char*[])
{
  Scene s;
  s.Mapper->SetInputData(SheetGrid(false));
  const auto sliced = s.Render(false);
  const auto integrated = s.Render(true);
  double e0, s0, e1, s1;
  RowEnergy(sliced, e0, s0);
  RowEnergy(integrated, e1, s1);

  std::cout << "thin sheet: high-frequency energy per slice " << e0 << ", pre-integrated " << e1
            << " (ratio " << e0 / std::max(e1, 1e-9) << "); row brightness " << s0 << " / " << s1
            << std::endl;
  CF_CHECK(e0 > 0.0 && e0 >= 8.0 * e1);
  CF_CHECK(std::abs(s1 - s0) <= 0.1 * s0);
  // A constant texture: the slab integral is the per-slice classification.
  s.Mapper->SetInputData(SheetGrid(true));
  double mean;
  int max;
  cftest::Difference(s.Render(false), s.Render(true), mean, max);
  std::cout << "constant texture: mean |difference| " << mean << ", max " << max << std::endl;
  CF_CHECK(max <= 1);

  // Jittering, over a band of rows.
  constexpr int BandRows = 32;
  s.Mapper->SetInputData(SheetGrid(false));
  const auto jittered = s.Render(false, true);
  double eb, sb, ej, sj;
  RowEnergy(sliced, eb, sb, BandRows);
  RowEnergy(jittered, ej, sj, BandRows);
  std::cout << "jittered: band energy per slice " << eb << ", jittered " << ej << " (ratio "
            << eb / std::max(ej, 1e-9) << "); brightness " << sb << " / " << sj << std::endl;
  CF_CHECK(eb > 0.0 && eb >= 4.0 * ej);
  CF_CHECK(std::abs(sj - sb) <= 0.1 * sb);
  cftest::Difference(sliced, jittered, mean, max);
  CF_CHECK(max > 0); // it does jitter
  s.Mapper->SetInputData(SheetGrid(true));
  cftest::Difference(s.Render(false), s.Render(false, true), mean, max);
  std::cout << "constant texture, jittered: mean |difference| " << mean << ", max " << max
            << std::endl;
  CF_CHECK(max <= 1);
  return EXIT_SUCCESS;
}
