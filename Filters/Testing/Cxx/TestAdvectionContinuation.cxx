// SPDX-License-Identifier: BSD-3-Clause
// vtkTextureAdvection's continuation (ContinuedSteps, CurviFlowAdvectionState.h): a run that
// only asks for more steps starts from the last run's texture, and its texture equals, bit for
// bit, a run of as many steps from the start. On the annulus O-grid in rotation: the
// semi-Lagrangian, MacCormack and level-set schemes, continuous and pulsed injection with fading,
// noise blending, float16 storage, in one continuation and in several; NumberOfSteps raised
// continues too. A changed setting, a modified input, fewer steps than the kept texture shows and
// COORDINATES mode start over (NumberOfSteps from the initial texture). A multi-block cut into 4
// blocks, as one field and alone, continues alike. The continued runs look up the departure
// points (CacheDepartures), the fresh runs they are compared with trace every step; points that
// do not fit in MaximumMemory are left out.
#include "CSpaceTestUtilities.h"
#include "CurviFlowAnnulusBlocks.h"
#include "CurviFlowFieldContract.h"
#include "vtkCToCSpaceResample.h"
#include "vtkTextureAdvection.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

using namespace curviflow;
using namespace cftest::annulus;

namespace
{
/// What a case sets besides the scheme.
struct Settings
{
  int Scheme = vtkTextureAdvection::SEMI_LAGRANGIAN;
  bool Inject = false; ///< continuous injection with fading
  int Pulse = 0;       ///< injection period (half of it injects)
  double Noise = 0.0;  ///< NoiseBlend
  bool Half = false;   ///< FLOAT16 storage
  bool Coordinates = false;
  double Attenuation = -1.0; ///< (negative: 0.02 with Inject, else 0)
};

void Configure(vtkTextureAdvection* adv, const Settings& s, int steps)
{
  adv->SetInitialTexture(vtkTextureAdvection::INPUT_TEXTURE);
  adv->SetMode(s.Coordinates ? vtkTextureAdvection::COORDINATES : vtkTextureAdvection::PROPERTY);
  adv->SetNumberOfSteps(steps);
  adv->SetTimeStep(0.15); // about 1.5 texels per step along the angle
  adv->SetScheme(s.Scheme);
  adv->SetContinuousInjection(s.Inject || s.Pulse > 0);
  adv->SetInjectionPeriod(s.Pulse);
  adv->SetInjectionSteps(s.Pulse / 2);
  const bool levelSet = s.Scheme == vtkTextureAdvection::LEVEL_SET;
  adv->SetAttenuation(s.Attenuation >= 0.0 ? s.Attenuation : (s.Inject && !levelSet ? 0.02 : 0.0));
  adv->SetNoiseBlend(levelSet ? 0.0 : s.Noise);
  adv->SetTexturePrecision(s.Half ? vtkTextureAdvection::FLOAT16 : vtkTextureAdvection::FLOAT32);
}

/// The texture values of @p adv's output (every block's, one after another).
std::vector<float> Values(vtkTextureAdvection* adv)
{
  std::vector<float> v;
  std::vector<vtkImageData*> images;
  vtkDataObject* out = adv->GetOutputDataObject(0);
  if (auto* mb = vtkMultiBlockDataSet::SafeDownCast(out))
  {
    for (unsigned b = 0; b < mb->GetNumberOfBlocks(); ++b)
      images.push_back(vtkImageData::SafeDownCast(mb->GetBlock(b)));
  }
  else
    images.push_back(vtkImageData::SafeDownCast(out));
  for (vtkImageData* img : images)
  {
    vtkDataArray* t = img ? img->GetPointData()->GetArray(names::Texture) : nullptr;
    for (vtkIdType n = 0; t && n < t->GetNumberOfTuples(); ++n)
      v.push_back(static_cast<float>(t->GetTuple1(n)));
  }
  return v;
}

/// Largest |a - b| (infinite when the sizes differ or either is empty).
double Difference(const std::vector<float>& a, const std::vector<float>& b)
{
  if (a.size() != b.size() || a.empty())
    return INFINITY;
  double worst = 0.0;
  for (std::size_t n = 0; n < a.size(); ++n)
    worst = std::max(worst, double(std::abs(a[n] - b[n])));
  return worst;
}

/// The annulus' C-Space image and its initial dye (whole, or cut into @p blocks blocks).
struct Input
{
  vtkSmartPointer<vtkDataObject> Images;
  vtkSmartPointer<vtkDataObject> Dye;
  explicit Input(int blocks)
  {
    vtkNew<vtkCToCSpaceResample> cspace;
    std::vector<Block> cut;
    if (blocks > 1)
      cspace->SetInputData(CutInto(blocks, cut));
    else
      cspace->SetInputData(MakeGrid({ { RadialNodes, AngleNodes, AxialNodes } },
        [](const std::array<int, 3>& l) { return l; }));
    cspace->Update();
    this->Images = cspace->GetOutputDataObject(0);
    if (blocks > 1)
      this->Dye = BlockDye(vtkMultiBlockDataSet::SafeDownCast(this->Images), cut);
    else
      this->Dye = DyeImage(
        vtkImageData::SafeDownCast(this->Images), [](const std::array<int, 3>& l) { return l; });
  }
  void Connect(vtkTextureAdvection* adv) const
  {
    adv->SetInputData(this->Images);
    adv->SetInitialTextureData(this->Dye);
  }
};

/// A new filter on @p in with @p s, run for @p steps steps (with departure points when
/// @p cache).
vtkSmartPointer<vtkTextureAdvection> Run(
  const Input& in, const Settings& s, int steps, bool joined = true, bool cache = true)
{
  auto adv = vtkSmartPointer<vtkTextureAdvection>::New();
  in.Connect(adv);
  Configure(adv, s, steps);
  adv->SetBlocksAsOneField(joined);
  adv->SetCacheDepartures(cache);
  adv->Update();
  return adv;
}

/// A fresh filter's texture after @p steps steps, every step tracing (no departure points).
std::vector<float> Fresh(const Input& in, const Settings& s, int steps, bool joined = true)
{
  const vtkSmartPointer<vtkTextureAdvection> adv = Run(in, s, steps, joined, false);
  return adv->GetLastDeparturesCached() ? std::vector<float>() : Values(adv);
}

/// @p first steps, then continued by each of @p more in turn: every continued texture equals
/// the fresh one of as many steps.
int CheckContinues(
  const Input& in, const Settings& s, int first, const std::vector<int>& more, bool joined = true)
{
  const vtkSmartPointer<vtkTextureAdvection> adv = Run(in, s, first, joined);
  CF_CHECK(!adv->GetLastContinued() && adv->GetLastNumberOfSteps() == first);
  CF_CHECK(adv->GetLastDeparturesCached() == !s.Coordinates);
  int total = first;
  for (int m : more)
  {
    total += m;
    adv->SetContinuedSteps(total - first);
    adv->Update();
    CF_CHECK_MSG(adv->GetLastContinued() && adv->GetLastNumberOfSteps() == total &&
        adv->GetLastDeparturesCached(),
      "scheme " << s.Scheme << ", " << total << " steps");
    const double d = Difference(Values(adv), Fresh(in, s, total, joined));
    CF_CHECK_MSG(d == 0.0,
      "scheme " << s.Scheme << ": continued to " << total << " steps, " << d
                << " from the fresh run");
  }
  return EXIT_SUCCESS;
}

int CheckSchemes(const Input& in)
{
  using A = vtkTextureAdvection;
  std::vector<Settings> cases(7);
  cases[1].Scheme = cases[2].Scheme = cases[6].Scheme = A::MACCORMACK;
  cases[3].Scheme = A::LEVEL_SET;
  cases[1].Inject = cases[3].Inject = true;
  cases[4].Pulse = cases[2].Pulse = 6; // (a continuation starts inside a pulse: step 10)
  cases[5].Noise = cases[6].Noise = 0.1;
  cases[6].Half = true;
  for (const Settings& s : cases)
  {
    if (CheckContinues(in, s, 10, { 15 }) || CheckContinues(in, s, 4, { 1, 7, 13 }))
      return EXIT_FAILURE;
  }
  std::cout << "7 settings: continued textures equal the fresh ones (max |difference| 0)\n";
  return EXIT_SUCCESS;
}

/// NumberOfSteps raised continues; a changed setting, a modified input, fewer steps and
/// COORDINATES mode start over.
int CheckRestarts(const Input& in)
{
  Settings s;
  s.Scheme = vtkTextureAdvection::MACCORMACK;
  s.Inject = true;
  const vtkSmartPointer<vtkTextureAdvection> adv = Run(in, s, 10);
  adv->SetNumberOfSteps(18);
  adv->Update();
  CF_CHECK(adv->GetLastContinued() && adv->GetLastNumberOfSteps() == 18);
  CF_CHECK(Difference(Values(adv), Fresh(in, s, 18)) == 0.0);

  // A changed setting: NumberOfSteps from the start, ContinuedSteps not used.
  adv->SetContinuedSteps(5);
  adv->SetAttenuation(0.05);
  adv->Update();
  CF_CHECK(!adv->GetLastContinued() && adv->GetLastNumberOfSteps() == 18);
  Settings faded = s;
  faded.Attenuation = 0.05;
  CF_CHECK(Difference(Values(adv), Fresh(in, faded, 18)) == 0.0);
  // Steps only: continued again (18 -> 23).
  adv->SetContinuedSteps(6);
  adv->Update();
  CF_CHECK(adv->GetLastContinued() && adv->GetLastNumberOfSteps() == 24);

  // A modified input.
  in.Images->Modified();
  adv->SetContinuedSteps(7);
  adv->Update();
  CF_CHECK(!adv->GetLastContinued() && adv->GetLastNumberOfSteps() == 18);

  // Fewer steps than the kept texture shows.
  adv->SetContinuedSteps(0);
  adv->SetNumberOfSteps(12);
  adv->Update();
  CF_CHECK(!adv->GetLastContinued() && adv->GetLastNumberOfSteps() == 12);

  // COORDINATES mode never continues.
  Settings c;
  c.Coordinates = true;
  const vtkSmartPointer<vtkTextureAdvection> coords = Run(in, c, 10);
  coords->SetContinuedSteps(5);
  coords->Update();
  CF_CHECK(!coords->GetLastContinued() && coords->GetLastNumberOfSteps() == 10);
  CF_CHECK(Difference(Values(coords), Fresh(in, c, 10)) == 0.0);
  std::cout << "restarts: a changed setting, a modified input, fewer steps, COORDINATES mode\n";
  return EXIT_SUCCESS;
}

/// Departure points that do not fit in MaximumMemory are not kept: every step traces, to the
/// same texture.
int CheckDepartureMemory(const Input& in)
{
  Settings s;
  s.Scheme = vtkTextureAdvection::MACCORMACK;
  s.Inject = true;
  auto adv = vtkSmartPointer<vtkTextureAdvection>::New();
  in.Connect(adv);
  Configure(adv, s, 12);
  const double texels = double(vtkImageData::SafeDownCast(in.Images)->GetNumberOfPoints());
  // Room for the working memory (48 bytes a texel), not for the points besides (48 more).
  adv->SetMaximumMemory(texels * 72.0 / 1048576.0);
  adv->Update();
  CF_CHECK(!adv->GetLastDeparturesCached() && Values(adv) == Fresh(in, s, 12));
  adv->SetMaximumMemory(texels * 96.0 / 1048576.0);
  adv->Update();
  CF_CHECK(adv->GetLastDeparturesCached() && Values(adv) == Fresh(in, s, 12));
  std::cout << "departure points: left out where MaximumMemory has no room, the same texture\n";
  return EXIT_SUCCESS;
}

int CheckBlocks()
{
  const Input in(4);
  Settings s;
  s.Scheme = vtkTextureAdvection::MACCORMACK;
  s.Pulse = 6;
  s.Noise = 0.1;
  Settings level;
  level.Scheme = vtkTextureAdvection::LEVEL_SET;
  for (bool joined : { true, false })
  {
    if (CheckContinues(in, s, 10, { 15 }, joined) || CheckContinues(in, level, 5, { 9 }, joined))
      return EXIT_FAILURE;
  }
  std::cout << "4 blocks, as one field and alone: continued textures equal the fresh ones\n";
  return EXIT_SUCCESS;
}
} // namespace

int TestAdvectionContinuation(int, char*[])
{
  const Input whole(1);
  if (CheckSchemes(whole) || CheckRestarts(whole) || CheckDepartureMemory(whole) || CheckBlocks())
    return EXIT_FAILURE;
  return EXIT_SUCCESS;
}
