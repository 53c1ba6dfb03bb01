// SPDX-License-Identifier: BSD-3-Clause
// vtkTextureAdvection (CPU backend): initial textures, property and coordinate advection,
// fading trails with injection, numerical diffusion, precision, thread-count determinism,
// the LOX post seam, and bad input.
#include "CSpaceTestUtilities.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkTextureAdvection.h"

#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"

#include <numeric>
#include <vector>

namespace
{
std::vector<float> Values(vtkTextureAdvection* adv)
{
  adv->Update();
  vtkDataArray* a = adv->GetOutput()->GetPointData()->GetArray("AdvectedTexture");
  std::vector<float> v(a ? a->GetNumberOfTuples() : 0);
  for (std::size_t t = 0; t < v.size(); ++t)
    v[t] = float(a->GetTuple1(t));
  return v;
}

double Variance(const std::vector<float>& v)
{
  double m = 0.0, q = 0.0;
  for (float x : v)
    m += x;
  m /= v.size();
  for (float x : v)
    q += (x - m) * (x - m);
  return q / v.size();
}

bool Fails(vtkTextureAdvection* adv, const std::string& expected)
{
  cftest::ErrorCatcher errors(adv);
  const int ok = adv->GetExecutive()->Update();
  const bool matched = errors.HasError() && errors.Message().find(expected) != std::string::npos;
  if (ok || !matched)
    std::cerr << "expected '" << expected << "', got " << ok << " '" << errors.Message() << "'\n";
  return !ok && matched;
}

constexpr double Pi = 3.14159265358979323846;

/// Zero steps: the initial white noise (into @p w0); reproducible from the seed.
int CheckInitialNoise(vtkTextureAdvection* adv, std::vector<float>& w0)
{
  adv->SetNumberOfSteps(0);
  adv->SetSeed(42);
  w0 = Values(adv);
  CF_CHECK(w0.size() == 17u * 65u * 9u);
  adv->SetSeed(43);
  CF_CHECK(Values(adv) != w0);
  adv->SetSeed(42);
  CF_CHECK(Values(adv) == w0);
  double mean = 0.0;
  for (float x : w0)
    mean += x;
  mean /= w0.size();
  CF_CHECK(std::abs(mean - 0.5) < 0.02 && std::abs(Variance(w0) - 1.0 / 12.0) < 0.01);
  return EXIT_SUCCESS;
}

/// Sparse noise covers about SpotDensity of the texels; dye sphere and box in xi units.
int CheckInitialDye(vtkTextureAdvection* adv)
{
  adv->SetInitialTexture(vtkTextureAdvection::SPARSE_NOISE);
  adv->SetSpotRadius(1.5);
  adv->SetSpotDensity(0.05);
  std::vector<float> v = Values(adv);
  double covered = 0.0;
  for (float x : v)
    covered += x;
  covered /= v.size();
  std::cout << "sparse noise covers " << covered << " of the texels (density 0.05)" << std::endl;
  CF_CHECK(covered > 0.02 && covered < 0.08);
  adv->SetInitialTexture(vtkTextureAdvection::DYE_BOX);
  adv->SetDyeBox(2.0, 4.0, 3.0, 6.0, 0.0, 4.0); // xi: 5 x 7 x 9 texels at spacing 0.5
  v = Values(adv);
  CF_CHECK(std::llround(std::accumulate(v.begin(), v.end(), 0.0)) == 5 * 7 * 9);
  adv->SetInitialTexture(vtkTextureAdvection::DYE_SPHERE);
  adv->SetDyeCenter(4.0, 10.0, 2.0);
  adv->SetDyeRadius(0.6); // the centre texel and its 6 face neighbours (0.5 away)
  v = Values(adv);
  CF_CHECK(std::llround(std::accumulate(v.begin(), v.end(), 0.0)) == 7);
  return EXIT_SUCCESS;
}

/// Rigid rotation: one revolution brings the blob back, in both modes.
int CheckRevolution(vtkTextureAdvection* adv)
{
  adv->SetDyeRadius(2.0);
  adv->SetNumberOfSteps(32);
  adv->SetTimeStep(2.0 * Pi / 32);
  const std::vector<float> blob0 = [&]
  {
    adv->SetNumberOfSteps(0);
    auto b = Values(adv);
    adv->SetNumberOfSteps(32);
    return b;
  }();
  for (int mode : { vtkTextureAdvection::PROPERTY, vtkTextureAdvection::COORDINATES })
  {
    adv->SetMode(mode);
    const std::vector<float> v = Values(adv);
    double diff = 0.0, mass0 = 0.0, mass1 = 0.0;
    for (std::size_t t = 0; t < v.size(); ++t)
    {
      diff += std::abs(v[t] - blob0[t]);
      mass0 += blob0[t];
      mass1 += v[t];
    }
    std::cout << (mode ? "coordinates" : "property") << " mode: L1 difference after one revolution "
              << diff / mass0 << " of the dye mass, mass ratio " << mass1 / mass0 << std::endl;
    CF_CHECK(diff / mass0 < (mode ? 0.35 : 0.9));
    for (float x : v)
      CF_CHECK(x >= 0.0f && x <= 1.0f);
  }
  return EXIT_SUCCESS;
}

/// Numerical diffusion: with steps of about half a texel, property advection blurs white
/// noise (initially @p w0) at every step; coordinate advection interpolates once, at the end.
int CheckDiffusion(vtkTextureAdvection* adv, const std::vector<float>& w0)
{
  adv->SetInitialTexture(vtkTextureAdvection::WHITE_NOISE);
  adv->SetTimeStep(2.0 * Pi / 128);
  adv->SetMode(vtkTextureAdvection::PROPERTY);
  const double varProperty = Variance(Values(adv));
  adv->SetMode(vtkTextureAdvection::COORDINATES);
  const double varCoords = Variance(Values(adv));
  std::cout << "noise variance after 32 steps: property " << varProperty << ", coordinates "
            << varCoords << " (initial " << Variance(w0) << ")" << std::endl;
  CF_CHECK(varCoords > 0.5 * Variance(w0) && varCoords > 4.0 * varProperty);
  return EXIT_SUCCESS;
}

/// Fading trail with continuous injection (streaklines): inside [0, 1], the source stays 1,
/// and the trail behind the source fades downstream.
int CheckFadingTrail(vtkTextureAdvection* adv)
{
  adv->SetMode(vtkTextureAdvection::PROPERTY);
  adv->SetInitialTexture(vtkTextureAdvection::DYE_SPHERE);
  adv->SetDyeRadius(1.0);
  adv->ContinuousInjectionOn();
  adv->SetAttenuation(0.05);
  adv->SetNumberOfSteps(40);
  adv->SetTimeStep(0.05);
  const std::vector<float> v = Values(adv);
  // Texel (i, j, k) = (8, 20, 4) is the sphere centre xi = (4, 10, 2); theta grows with j.
  auto at = [&](int i, int j, int k) { return v[(std::size_t(k) * 65 + j) * 17 + i]; };
  CF_CHECK(at(8, 20, 4) == 1.0f);
  const float near = at(8, 25, 4), far = at(8, 35, 4), behind = at(8, 15, 4);
  std::cout << "trail: " << near << " (5 texels downstream), " << far << " (15), " << behind
            << " (5 upstream)" << std::endl;
  CF_CHECK(near > far && far > 0.0f && behind == 0.0f);
  for (float x : v)
    CF_CHECK(x >= 0.0f && x <= 1.0f);
  adv->ContinuousInjectionOff();
  adv->SetAttenuation(0.0);
  return EXIT_SUCCESS;
}

/// Noise blending keeps a dense pattern in range.
int CheckNoiseBlend(vtkTextureAdvection* adv)
{
  adv->SetInitialTexture(vtkTextureAdvection::WHITE_NOISE);
  adv->SetNoiseBlend(0.1);
  const std::vector<float> v = Values(adv);
  for (float x : v)
    CF_CHECK(x >= 0.0f && x <= 1.0f);
  adv->SetNoiseBlend(0.0);
  return EXIT_SUCCESS;
}

/// Precision: 1000 steps of 1e-3 texel; uint8 stagnates, float32 moves.
int CheckPrecision(vtkTextureAdvection* adv)
{
  adv->SetInitialTexture(vtkTextureAdvection::DYE_SPHERE);
  adv->SetDyeRadius(3.0);
  adv->SetNumberOfSteps(200);
  const double texelTime = (2.0 * Pi / 64); // one texel along theta
  adv->SetTimeStep(1e-3 * texelTime);
  adv->SetNumberOfSteps(0);
  const std::vector<float> start = Values(adv);
  adv->SetNumberOfSteps(1000);
  adv->SetTexturePrecision(vtkTextureAdvection::UINT8);
  const std::vector<float> u8 = Values(adv);
  adv->SetTexturePrecision(vtkTextureAdvection::FLOAT32);
  const std::vector<float> f32 = Values(adv);
  double d8 = 0.0, d32 = 0.0;
  for (std::size_t t = 0; t < start.size(); ++t)
  {
    d8 += std::abs(u8[t] - start[t]);
    d32 += std::abs(f32[t] - start[t]);
  }
  std::cout << "1000 steps of 1e-3 texel: change float32 " << d32 << ", uint8 " << d8 << std::endl;
  CF_CHECK(d8 == 0.0 && d32 > 1.0);
  return EXIT_SUCCESS;
}

/// The same result whatever the thread count.
int CheckThreadCount(vtkTextureAdvection* adv)
{
  adv->SetNumberOfSteps(5);
  adv->SetTimeStep(0.1);
  adv->SetInitialTexture(vtkTextureAdvection::WHITE_NOISE);
  const std::vector<float> many = Values(adv);
  vtkSMPTools::Initialize(1);
  adv->Modified();
  CF_CHECK(Values(adv) == many);
  vtkSMPTools::Initialize(0);
  return EXIT_SUCCESS;
}

/// An initial texture from port 1, and its errors.
int CheckInputTexture(vtkTextureAdvection* adv)
{
  adv->SetNumberOfSteps(0);
  adv->Update();
  vtkNew<vtkImageData> tex;
  tex->CopyStructure(adv->GetOutput());
  vtkNew<vtkFloatArray> s;
  s->SetNumberOfTuples(tex->GetNumberOfPoints());
  for (vtkIdType t = 0; t < s->GetNumberOfTuples(); ++t)
    s->SetValue(t, float(t % 7) / 7.0f);
  tex->GetPointData()->SetScalars(s);
  adv->SetInitialTextureData(tex);
  adv->SetInitialTexture(vtkTextureAdvection::INPUT_TEXTURE);
  const std::vector<float> v = Values(adv);
  CF_CHECK(v[123] == float(123 % 7) / 7.0f);
  // Mismatched extent.
  vtkNew<vtkImageData> small;
  small->SetDimensions(4, 4, 4);
  vtkNew<vtkFloatArray> ss;
  ss->SetNumberOfTuples(64);
  ss->FillValue(0.0f);
  small->GetPointData()->SetScalars(ss);
  adv->SetInitialTextureData(small);
  CF_CHECK(Fails(adv, "initial texture has 4x4x4 texels"));
  adv->SetInputConnection(1, nullptr);
  CF_CHECK(Fails(adv, "no texture is connected to port 1"));
  adv->SetInitialTexture(vtkTextureAdvection::WHITE_NOISE);
  // Non-finite properties: the range setters refuse them (DyeRadius stays); those without a
  // range fail the request, not a texture of NaN.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  {
    cftest::ErrorCatcher refused(adv);
    const double before = adv->GetDyeRadius();
    adv->SetDyeRadius(nan);
    CF_CHECK(adv->GetDyeRadius() == before && refused.HasError() &&
      refused.Message().find("DyeRadius nan is out of range") != std::string::npos);
  }
  adv->SetAttenuation(std::numeric_limits<double>::infinity());
  adv->SetInflowValue(nan);
  CF_CHECK(Fails(adv, "The property InflowValue is not a finite number"));
  adv->SetInflowValue(0.0);
  adv->SetAttenuation(0.0);
  // The size guard: an error before anything is allocated.
  adv->SetMaximumMemory(0.1);
  CF_CHECK(Fails(adv, "texels needs about 0.455"));
  adv->SetMaximumMemory(4096.0);
  return EXIT_SUCCESS;
}

/// Bad C-Space input (a copy of @p cs's output): no velocity, non-finite velocity.
int CheckBadInput(vtkCToCSpaceResample* cs)
{
  cs->Update();
  vtkNew<vtkImageData> bad;
  bad->DeepCopy(cs->GetOutputDataObject(0));
  bad->GetPointData()->RemoveArray("CSpaceVelocity");
  vtkNew<vtkTextureAdvection> a2;
  a2->SetInputData(bad);
  CF_CHECK(Fails(a2, "no 3-component velocity"));
  bad->DeepCopy(cs->GetOutputDataObject(0));
  bad->GetPointData()->GetArray("CSpaceVelocity")->SetComponent(5, 1, std::nan(""));
  CF_CHECK(Fails(a2, "non-finite velocity"));
  return EXIT_SUCCESS;
}

/// Texel (i, j, k) of a texture of @p d texels.
float At(const std::vector<float>& x, const int d[3], int i, int j, int k)
{
  return x[(std::size_t(k) * d[1] + j) * d[0] + i];
}

/// The real flow of the LOX post (@p limg): after advection the duplicated seam texels agree
/// exactly (the seam is invisible) and the texture has moved.
int CheckLOXAdvection(vtkImageData* limg)
{
  int ld[3];
  limg->GetDimensions(ld);
  vtkNew<vtkTextureAdvection> la;
  la->SetInputData(limg);
  la->SetNumberOfSteps(0);
  const std::vector<float> n0 = Values(la);
  la->SetNumberOfSteps(10);
  la->SetTimeStep(0.2);
  const std::vector<float> n1 = Values(la);
  double seam = 0.0, moved = 0.0;
  for (int k = 0; k < ld[2]; ++k)
    for (int i = 0; i < ld[0]; ++i)
    {
      seam = std::max(seam, double(std::abs(At(n1, ld, i, 0, k) - At(n1, ld, i, ld[1] - 1, k))));
      for (int j = 0; j < ld[1]; ++j)
        moved += std::abs(At(n1, ld, i, j, k) - At(n0, ld, i, j, k));
    }
  std::cout << "LOX post: seam texel mismatch after advection " << seam << ", mean change "
            << moved / n1.size() << std::endl;
  CF_CHECK(seam == 0.0 && moved / n1.size() > 0.05);
  return EXIT_SUCCESS;
}

/// The LOX post geometry (its detected seam, @p limg) with a circumferential flow of -0.5
/// texel per step: dye placed at j = 3 crosses the seam and continues at j = 75 - 7 = 68, in
/// coordinate mode (texture coordinates unwrap across the seam; no diffusion).
int CheckSeamCrossing(vtkImageData* limg)
{
  int ld[3];
  limg->GetDimensions(ld);
  vtkNew<vtkImageData> swirl;
  swirl->DeepCopy(limg);
  vtkDataArray* sv = swirl->GetPointData()->GetArray("CSpaceVelocity");
  for (vtkIdType t = 0; t < sv->GetNumberOfTuples(); ++t)
    sv->SetTuple3(t, 0.0, -0.5 / ld[1], 0.0);
  vtkNew<vtkTextureAdvection> sa;
  sa->SetInputData(swirl);
  sa->SetInitialTexture(vtkTextureAdvection::DYE_SPHERE);
  sa->SetDyeCenter(20.0, 3.0, 19.0);
  sa->SetDyeRadius(1.5);
  sa->SetNumberOfSteps(20);
  sa->SetTimeStep(1.0);
  sa->SetMode(vtkTextureAdvection::COORDINATES);
  const std::vector<float> d1 = Values(sa);
  CF_CHECK(std::abs(At(d1, ld, 20, 68, 19) - 1.0f) < 1e-3f); // the dye centre, 10 texels on
  CF_CHECK(std::abs(At(d1, ld, 20, 3, 19)) < 1e-3f);         // gone from its start
  CF_CHECK(At(d1, ld, 20, 75, 19) == At(d1, ld, 20, 0, 19));
  return EXIT_SUCCESS;
}

/// Real data: dye crossing the LOX post's periodic seam continues on the other side.
int CheckLOXPost(const std::string& dir)
{
  auto lox = cfdata::ReadPlot3D(dir + "/lox_post/postxyz.bin", dir + "/lox_post/postq.bin");
  CF_CHECK(lox);
  vtkNew<vtkCToCSpaceResample> lc;
  lc->SetInputData(lox);
  lc->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  lc->Update();
  vtkImageData* limg = vtkImageData::SafeDownCast(lc->GetOutputDataObject(0));
  if (CheckLOXAdvection(limg) != EXIT_SUCCESS || CheckSeamCrossing(limg) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
}

int TestTextureAdvection(int, char*[])
{
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToCylinder();
  src->SetDimensions(9, 33, 5);
  vtkNew<vtkCToCSpaceResample> cs;
  cs->SetInputConnection(src->GetOutputPort());
  cs->SetSamplingFactor(2.0); // 17 x 65 x 9 texels, period 64 along theta
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputConnection(cs->GetOutputPort());

  // Each check starts from the settings the previous one left.
  std::vector<float> w0;
  if (CheckInitialNoise(adv, w0) != EXIT_SUCCESS || CheckInitialDye(adv) != EXIT_SUCCESS ||
    CheckRevolution(adv) != EXIT_SUCCESS || CheckDiffusion(adv, w0) != EXIT_SUCCESS ||
    CheckFadingTrail(adv) != EXIT_SUCCESS || CheckNoiseBlend(adv) != EXIT_SUCCESS ||
    CheckPrecision(adv) != EXIT_SUCCESS || CheckThreadCount(adv) != EXIT_SUCCESS ||
    CheckInputTexture(adv) != EXIT_SUCCESS || CheckBadInput(cs) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  const std::string dir = cftest::DataDirectory();
  if (!dir.empty() && CheckLOXPost(dir) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
