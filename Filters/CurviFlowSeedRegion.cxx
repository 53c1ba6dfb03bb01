// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowSeedRegion.h"

#include "CurviFlowFieldContract.h"
#include "CurviFlowFlowScales.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkGradientFilter.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>
#include <vector>

namespace curviflow
{
namespace
{
std::vector<double> NodeSpeeds(vtkDataArray* v)
{
  std::vector<double> s(v->GetNumberOfTuples());
  for (vtkIdType n = 0; n < v->GetNumberOfTuples(); ++n)
  {
    double t[3];
    v->GetTuple(n, t);
    s[n] = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  }
  return s;
}

/**
 * A feature measure of the flow at every node, from vtkGradientFilter: the Q-criterion's
 * positive part (@p vorticity false) or the vorticity magnitude; non-finite values are 0.
 */
std::vector<double> FeatureMeasure(
  vtkStructuredGrid* grid, const std::string& velocity, bool vorticity)
{
  vtkNew<vtkGradientFilter> gradient;
  gradient->SetInputData(grid);
  gradient->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, velocity.c_str());
  gradient->ComputeGradientOff();
  gradient->SetComputeQCriterion(!vorticity);
  gradient->SetComputeVorticity(vorticity);
  const char* name = vorticity ? "Vorticity" : "QCriterion";
  gradient->SetVorticityArrayName("Vorticity");
  gradient->SetQCriterionArrayName("QCriterion");
  gradient->Update();
  vtkDataArray* f = vtkDataSet::SafeDownCast(gradient->GetOutput())->GetPointData()->GetArray(name);
  std::vector<double> values(grid->GetNumberOfPoints(), 0.0);
  for (vtkIdType n = 0; f && n < grid->GetNumberOfPoints(); ++n)
  {
    double t[3] = { 0.0, 0.0, 0.0 };
    f->GetTuple(n, t);
    const double v =
      vorticity ? std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]) : std::max(t[0], 0.0);
    values[n] = std::isfinite(v) ? v : 0.0;
  }
  return values;
}

/// Per node: 1 where Q is positive and among the largest @p fraction of all nodes; the
/// smallest Q taken into @p qMin.
std::vector<char> VortexCores(
  vtkStructuredGrid* grid, const std::string& velocity, double fraction, double& qMin)
{
  const std::vector<double> q = FeatureMeasure(grid, velocity, false);
  std::vector<char> core(q.size(), 0);
  qMin = 0.0;
  std::vector<double> positive;
  std::copy_if(q.begin(), q.end(), std::back_inserter(positive), [](double v) { return v > 0.0; });
  const std::size_t take =
    std::min(positive.size(), std::size_t(std::ceil(fraction * grid->GetNumberOfPoints())));
  if (take == 0)
  {
    return core;
  }
  std::nth_element(positive.begin(), positive.end() - take, positive.end());
  qMin = *(positive.end() - take);
  for (std::size_t n = 0; n < q.size(); ++n)
  {
    core[n] = q[n] >= qMin ? 1 : 0;
  }
  return core;
}

/**
 * Per node: 1 in the layer over a wall node (a boundary node at rest, speed <= @p rest) that
 * lies within @p fraction of the grid's bounding-box diagonal of it along the grid line
 * leaving the wall, from the first node off the wall on (the wall itself does not move).
 */
std::vector<char> WallLayer(vtkStructuredGrid* grid, const int dims[3],
  const std::vector<double>& speed, double rest, double fraction)
{
  std::vector<char> layer(grid->GetNumberOfPoints(), 0);
  const double reach = fraction * grid->GetLength();
  auto index = [&](const int ijk[3])
  { return (vtkIdType(ijk[2]) * dims[1] + ijk[1]) * dims[0] + ijk[0]; };
  for (int face = 0; face < 6; ++face)
  {
    const int a = face / 2, u = (a + 1) % 3, w = (a + 2) % 3;
    if (dims[a] < 2)
      continue;
    const int step = face % 2 ? -1 : 1;
    int ijk[3];
    for (ijk[w] = 0; ijk[w] < dims[w]; ++ijk[w])
      for (ijk[u] = 0; ijk[u] < dims[u]; ++ijk[u])
      {
        ijk[a] = face % 2 ? dims[a] - 1 : 0;
        const vtkIdType wallNode = index(ijk);
        if (!(speed[wallNode] <= rest))
          continue;
        double x0[3];
        grid->GetPoint(wallNode, x0);
        for (int m = 1; m < dims[a]; ++m)
        {
          int at[3] = { ijk[0], ijk[1], ijk[2] };
          at[a] += step * m;
          const vtkIdType n = index(at);
          double x[3];
          grid->GetPoint(n, x);
          const double d = std::sqrt(vtkMath::Distance2BetweenPoints(x, x0));
          if (m > 1 && d > reach)
            break;
          layer[n] = speed[n] > rest ? 1 : 0;
        }
      }
  }
  return layer;
}
/**
 * Per node: 1 in a ball round the upstream end of each of the largest core components (the
 * connected sets of @p core nodes, 6-neighbours in index space, of at least MinimumCoreNodes):
 * where a vortex starts, so that the dye released there winds round the core downstream. The
 * ball's radius is the component's mean cross-section radius in node units (its nodes over pi
 * times its longest index extent), at least one node; the upstream end is the node furthest
 * against the mean flow @p flow. @p starts gets the number of balls.
 */
std::vector<char> CoreStarts(vtkStructuredGrid* grid, const int dims[3],
  const std::vector<char>& core, const double flow[3], const SeedOptions& o, long long& starts)
{
  const vtkIdType n = grid->GetNumberOfPoints();
  std::vector<int> label(n, -1);
  std::vector<std::vector<vtkIdType>> components;
  auto ijk = [&](vtkIdType t, int at[3])
  {
    at[0] = int(t % dims[0]);
    at[1] = int((t / dims[0]) % dims[1]);
    at[2] = int(t / (vtkIdType(dims[0]) * dims[1]));
  };
  for (vtkIdType seed = 0; seed < n; ++seed)
  {
    if (!core[seed] || label[seed] >= 0)
      continue;
    components.emplace_back();
    std::vector<vtkIdType> stack{ seed };
    label[seed] = int(components.size() - 1);
    while (!stack.empty())
    {
      const vtkIdType t = stack.back();
      stack.pop_back();
      components.back().push_back(t);
      int at[3];
      ijk(t, at);
      for (int a = 0; a < 6; ++a)
      {
        int nb[3] = { at[0], at[1], at[2] };
        nb[a / 2] += a % 2 ? 1 : -1;
        if (nb[a / 2] < 0 || nb[a / 2] >= dims[a / 2])
          continue;
        const vtkIdType m = (vtkIdType(nb[2]) * dims[1] + nb[1]) * dims[0] + nb[0];
        if (core[m] && label[m] < 0)
        {
          label[m] = label[seed];
          stack.push_back(m);
        }
      }
    }
  }
  std::sort(components.begin(), components.end(),
    [](const std::vector<vtkIdType>& a, const std::vector<vtkIdType>& b)
    { return a.size() > b.size(); });
  std::vector<char> ball(n, 0);
  starts = 0;
  for (const auto& c : components)
  {
    if (starts >= o.MaximumCoreStarts || c.size() < std::size_t(o.MinimumCoreNodes))
      break;
    vtkIdType start = c[0];
    double lowest = 0.0;
    int lo[3] = { dims[0], dims[1], dims[2] }, hi[3] = { -1, -1, -1 };
    for (std::size_t k = 0; k < c.size(); ++k)
    {
      double x[3];
      grid->GetPoint(c[k], x);
      const double along = vtkMath::Dot(x, flow);
      if (k == 0 || along < lowest)
      {
        lowest = along;
        start = c[k];
      }
      int at[3];
      ijk(c[k], at);
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], at[a]);
        hi[a] = std::max(hi[a], at[a]);
      }
    }
    const int extent = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1 });
    const double radius = std::max(1.0, std::sqrt(double(c.size()) / (vtkMath::Pi() * extent)));
    const int reach = int(std::ceil(radius));
    int s[3];
    ijk(start, s);
    for (int k = std::max(0, s[2] - reach); k <= std::min(dims[2] - 1, s[2] + reach); ++k)
      for (int j = std::max(0, s[1] - reach); j <= std::min(dims[1] - 1, s[1] + reach); ++j)
        for (int i = std::max(0, s[0] - reach); i <= std::min(dims[0] - 1, s[0] + reach); ++i)
        {
          const double d2 = double(i - s[0]) * (i - s[0]) + double(j - s[1]) * (j - s[1]) +
            double(k - s[2]) * (k - s[2]);
          if (d2 <= radius * radius)
            ball[(vtkIdType(k) * dims[1] + j) * dims[0] + i] = 1;
        }
    ++starts;
  }
  return ball;
}

} // namespace

std::string SeedReport::Summary() const
{
  std::ostringstream s;
  if (this->WallTexels + this->CoreTexels == 0)
  {
    s << "no walls at rest and no vortex core found: seeds everywhere";
    return s.str();
  }
  s << this->WallTexels << " texels along the walls, " << this->CoreTexels
    << " at vortex cores (Q >= " << this->CoreQ << "), dye at the start of " << this->CoreStarts
    << (this->CoreStarts == 1 ? " core (" : " cores (") << this->StartTexels << " texels), of "
    << this->Texels;
  return s.str();
}

bool AddSeedRegion(vtkStructuredGrid* grid, vtkImageData* image, const SeedOptions& o,
  SeedReport& report, std::string& error)
{
  vtkDataArray* v = grid->GetPointData()->GetArray(o.VelocityArray.c_str());
  if (!v || v->GetNumberOfComponents() != 3)
  {
    error = "seeding: the grid has no vector array '" + o.VelocityArray + "'";
    return false;
  }
  int dims[3];
  grid->GetDimensions(dims);
  const std::vector<double> speed = NodeSpeeds(v);
  const double maxSpeed = *std::max_element(speed.begin(), speed.end());
  const double rest = o.RelativeSpeedTolerance * maxSpeed;
  double qMin = 0.0;
  const std::vector<char> core = VortexCores(grid, o.VelocityArray, o.CoreFraction, qMin);
  report.CoreQ = report.CoreTexels > 0 ? std::min(report.CoreQ, qMin) : qMin;

  const std::vector<char> layer = WallLayer(grid, dims, speed, rest, o.WallLayerFraction);
  double flow[3];
  MeanFlowDirection({ grid }, o.VelocityArray, flow);
  long long starts = 0;
  const std::vector<char> ball = CoreStarts(grid, dims, core, flow, o, starts);
  report.CoreStarts += starts;
  vtkNew<vtkFloatArray> region;
  region->SetName(SeedRegionName);
  region->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType t = 0; t < image->GetNumberOfPoints(); ++t)
  {
    double xi[3];
    image->GetPoint(t, xi); // C-Space: node-index units
    int nearest[3];
    for (int a = 0; a < 3; ++a)
      nearest[a] = std::min(std::max(int(std::lround(xi[a])), 0), dims[a] - 1);
    const vtkIdType n = (vtkIdType(nearest[2]) * dims[1] + nearest[1]) * dims[0] + nearest[0];
    const bool wall = layer[n] != 0;
    const bool atCore = !wall && core[n];
    // (DenseSeedValue: dye everywhere there, not spots.)
    region->SetValue(t, ball[n] ? DenseSeedValue : (wall || atCore ? 1.0f : 0.0f));
    report.WallTexels += wall;
    report.CoreTexels += atCore;
    report.StartTexels += ball[n] ? 1 : 0;
  }
  report.Texels += image->GetNumberOfPoints();
  image->GetPointData()->AddArray(region);
  return true;
}

double AddFocusArray(
  vtkStructuredGrid* grid, const std::string& velocity, const std::string& kind, std::string& error)
{
  constexpr double TopQuantile = 0.95;
  if (kind != "q" && kind != "vorticity")
  {
    error = "focus: unknown feature '" + kind + "' (q or vorticity)";
    return -1.0;
  }
  if (!grid->GetPointData()->GetArray(velocity.c_str()))
  {
    error = "focus: the grid has no vector array '" + velocity + "'";
    return -1.0;
  }
  std::vector<double> values = FeatureMeasure(grid, velocity, kind == "vorticity");
  vtkNew<vtkFloatArray> focus;
  focus->SetName(FocusArrayName);
  focus->SetNumberOfTuples(grid->GetNumberOfPoints());
  for (std::size_t n = 0; n < values.size(); ++n)
  {
    focus->SetValue(vtkIdType(n), float(values[n]));
  }
  grid->GetPointData()->AddArray(focus);
  if (values.empty())
  {
    return 0.0;
  }
  const auto at = values.begin() + std::ptrdiff_t(TopQuantile * (values.size() - 1));
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

} // namespace curviflow
