// SPDX-License-Identifier: BSD-3-Clause
// Strict image comparison for CurviFlow's image regression tests. VTK's own metric ignores
// per-pixel colour differences below a large threshold, which lets a 20 % darker image pass;
// this check compares every pixel of the render window with the baseline given by -V.
#ifndef CurviFlowImageCompare_h
#define CurviFlowImageCompare_h

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkTestUtilities.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace cftest
{
/**
 * Runs VTK's regression test (which writes the test image and handles -V) and then a strict
 * per-pixel comparison with the baseline: mean absolute difference per channel <= maxMean and
 * at most maxBadFraction of the pixels differing by more than 32 levels. EXIT_SUCCESS or
 * EXIT_FAILURE.
 */
inline int CompareWithBaseline(
  vtkRenderWindow* win, int argc, char* argv[], double maxMean = 0.5, double maxBadFraction = 0.002)
{
  const int vtkResult = vtkRegressionTester::Test(argc, argv, win, 10.0);
  std::string baseline;
  for (int i = 0; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "-V") == 0)
    {
      baseline = argv[i + 1];
    }
  }
  if (baseline.empty())
  {
    std::cerr << "no baseline (-V) given" << std::endl;
    return EXIT_FAILURE;
  }
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(baseline.c_str());
  reader->Update();
  vtkImageData* a = grab->GetOutput();
  vtkImageData* b = reader->GetOutput();
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1] || b->GetNumberOfScalarComponents() < 3)
  {
    std::cerr << "baseline size or format differs" << std::endl;
    return EXIT_FAILURE;
  }
  const int ca = a->GetNumberOfScalarComponents(), cb = b->GetNumberOfScalarComponents();
  auto* pa = static_cast<unsigned char*>(a->GetScalarPointer());
  auto* pb = static_cast<unsigned char*>(b->GetScalarPointer());
  double sum = 0.0;
  long bad = 0;
  const long n = long(da[0]) * da[1];
  for (long p = 0; p < n; ++p)
  {
    int worst = 0;
    for (int c = 0; c < 3; ++c)
    {
      const int d = std::abs(int(pa[ca * p + c]) - int(pb[cb * p + c]));
      sum += d;
      worst = std::max(worst, d);
    }
    bad += worst > 32 ? 1 : 0;
  }
  const double mean = sum / (3.0 * n), badFraction = double(bad) / n;
  std::cout << "image vs baseline: mean |difference| " << mean << " levels, " << 100.0 * badFraction
            << " % of pixels off by more than 32" << std::endl;
  if (vtkResult != vtkRegressionTester::PASSED || mean > maxMean || badFraction > maxBadFraction)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}

/// A parallel camera looking down -z at the square [x - s, x + s] x [y - s, y + s] of the
/// plane z = 0 (the face-on view of the analytic pixel tests), from z = 5.
inline void FaceOnCamera(vtkCamera* cam, double x, double y, double s)
{
  cam->ParallelProjectionOn();
  cam->SetPosition(x, y, 5.0);
  cam->SetFocalPoint(x, y, 0.0);
  cam->SetViewUp(0, 1, 0);
  cam->SetParallelScale(s);
  cam->SetClippingRange(1.0, 10.0);
}

/// The render window's back buffer as RGB bytes, row 0 at the bottom.
inline std::vector<unsigned char> Capture(vtkRenderWindow* win)
{
  const int* size = win->GetSize();
  std::vector<unsigned char> rgb(std::size_t(size[0]) * size[1] * 3);
  unsigned char* p = win->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0);
  std::copy(p, p + rgb.size(), rgb.begin());
  delete[] p;
  return rgb;
}

/// Mean and maximum absolute difference per channel of two captures of the same size.
inline void Difference(
  const std::vector<unsigned char>& a, const std::vector<unsigned char>& b, double& mean, int& max)
{
  mean = 0.0;
  max = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
  {
    const int d = std::abs(int(a[i]) - int(b[i]));
    mean += d;
    max = std::max(max, d);
  }
  mean /= std::max<std::size_t>(a.size(), 1);
  if (a.size() != b.size())
  {
    max = 256;
  }
}

/// Pixels whose channels are not all below @p level (not background black).
inline long Covered(const std::vector<unsigned char>& a, int level = 2)
{
  long n = 0;
  for (std::size_t i = 0; i + 2 < a.size(); i += 3)
  {
    n += (a[i] >= level || a[i + 1] >= level || a[i + 2] >= level) ? 1 : 0;
  }
  return n;
}
}

#endif
