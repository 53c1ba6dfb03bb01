// SPDX-License-Identifier: BSD-3-Clause
// Benchmark: the advection stage's accuracy against its cost. For every data set, every
// integrator (Euler, RK2, RK4), storage precision (float32, float16, uint8) and texture
// oversampling factor (1, 2, 4 texels per cell, vtkCToCSpaceResample's SamplingFactor), the same
// physical time T is advected on the CPU kernels with one texel per step at the fastest texel
// (vtkTextureAdvection's default TexelsPerStep), and measured three ways:
//  - path error: the texture coordinates (COORDINATES mode) after T, looked up at seeds and
//    mapped to P-Space, against the RK45 streamlines of vtkStreamTracer traced back over T in
//    P-Space (the reference vtkCSpacePathAccuracy uses), in cells (mean edge of the seed's cell;
//    seeds whose streamline ends before T are left out, and a C-Space trace that leaves the
//    domain where the streamline did not is counted as lost);
//  - numerical diffusion: a dye blob (PROPERTY mode, semi-Lagrangian) after T, its spread
//    sqrt(sigma^2 - sigma_ref^2) in cells beyond the blob the coordinates carry without
//    diffusion (the same profile looked up at the origins of RK4, float32, factor 4), and its peak;
//  - CPU time per step (vtkSMPTools, median of the steps' total over runs), quantisation included.
// Writes OUT/advection.csv and OUT/advection.md; Utilities/Scripts/plot-advection-study.py
// draws the plots.
//
// Also the local sub-stepping's rows (SubStepStudy: OUT/substeps.md), on the LOX post and the
// synthetic delta wing too; --substeps makes only those.
//
//   build/bin/BenchAdvectionStudy [DATA_DIR] [OUT_DIR] [--substeps]
#include "CSpacePathKernel.h"
#include "CurviFlowData.h"
#include "CurviFlowFieldContract.h"
#include "CurviFlowGridPoints.h"
#include "CurviFlowThreads.h"
#include "TextureAdvectionKernel.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurvilinearFlowSource.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamTracer.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace
{
using curviflow::AdvectionField;
using curviflow::Integrator;
using curviflow::StructuredGrid;

constexpr int NumberOfSeeds = 64;
constexpr double PathCells = 6.0;       ///< T moves the fastest texel this many cells
constexpr double SpeedQuantile = 0.99;  ///< the field's speed scale (one texel per step there)
constexpr double BlobRadius = 2.5;      ///< cells
constexpr double BlobEdge = 0.5;        ///< cells, width of the blob's tanh edge
constexpr double ReferenceError = 1e-8; ///< RK45's relative error bound
constexpr int SeedHash = 7331;
const int Factors[] = { 1, 2, 4 };
const Integrator Integrators[] = { Integrator::Euler, Integrator::RK2, Integrator::RK4 };
const char* IntegratorNames[] = { "Euler", "RK2", "RK4" };
const char* PrecisionNames[] = { "float32", "float16", "uint8" };

/// The grid's points and its kernel view.
using Grid = curviflow::GridPoints;

/// One texture resolution's field.
struct Texture
{
  vtkSmartPointer<vtkImageData> Image;
  curviflow::ImageAdvectionField Field;
  double Scale[3] = { 1, 1, 1 }; ///< texels per node interval per axis
  double Speed = 0.0;            ///< SpeedQuantile of the texel speeds
};

bool MakeTexture(vtkStructuredGrid* grid, int factor, Texture& t)
{
  vtkNew<vtkCToCSpaceResample> cs;
  cs->SetInputData(grid);
  cs->SetSamplingFactor(factor);
  cs->Update();
  t.Image = vtkImageData::SafeDownCast(cs->GetOutputDataObject(0));
  std::string error;
  if (!t.Image || !curviflow::AdvectionFieldFromImage(t.Image, t.Field, error))
  {
    std::printf("  factor %d: %s\n", factor, error.c_str());
    return false;
  }
  int nd[3];
  grid->GetDimensions(nd);
  for (int a = 0; a < 3; ++a)
    t.Scale[a] = nd[a] > 1 ? double(t.Field.Field.Dims[a] - 1) / (nd[a] - 1) : 1.0;
  t.Speed = curviflow::TexelSpeedQuantile(t.Field.Field, nullptr, SpeedQuantile);
  return t.Speed > 0.0;
}

float Quantise(float v, int precision, double range)
{
  if (precision == 1)
    return curviflow::QuantiseHalf(v);
  if (precision == 2 && v >= 0.0f) // a coordinate marker (-1) is kept
    return float(curviflow::QuantiseUNorm8(float(v / range)) * range);
  return v;
}

/// Seeds: C-Space positions inside the grid, reproducible.
std::vector<glm::dvec3> Seeds(const int dims[3])
{
  return curviflow::InteriorSeeds(dims, NumberOfSeeds, SeedHash);
}

/// The P-Space origins of the seeds' particles a time @p t earlier (RK45 traced back); NaN where
/// the streamline ends before.
std::vector<glm::dvec3> ReferenceOrigins(
  vtkStructuredGrid* grid, const Grid& g, const std::vector<glm::dvec3>& seeds, double t)
{
  vtkNew<vtkPoints> pts;
  for (const glm::dvec3& s : seeds)
  {
    const glm::dvec3 x = curviflow::CSpaceToPSpace(g.View, s);
    pts->InsertNextPoint(x.x, x.y, x.z);
  }
  vtkNew<vtkPolyData> src;
  src->SetPoints(pts);
  vtkNew<vtkStreamTracer> tracer;
  tracer->SetInputData(grid);
  tracer->SetSourceData(src);
  tracer->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
    grid->GetPointData()->GetVectors()->GetName());
  tracer->SetIntegratorTypeToRungeKutta45();
  tracer->SetIntegrationDirectionToBackward();
  tracer->SetIntegrationStepUnit(vtkStreamTracer::CELL_LENGTH_UNIT);
  tracer->SetInitialIntegrationStep(0.05);
  tracer->SetMinimumIntegrationStep(1e-4);
  tracer->SetMaximumIntegrationStep(0.2);
  tracer->SetMaximumError(ReferenceError);
  tracer->SetMaximumNumberOfSteps(200000);
  tracer->SetMaximumPropagation(1e30);
  tracer->SetTerminalSpeed(1e-12);
  tracer->SetComputeVorticity(false);
  tracer->Update();
  vtkPolyData* lines = tracer->GetOutput();
  const double nan = std::nan("");
  std::vector<glm::dvec3> origins(seeds.size(), glm::dvec3(nan));
  vtkDataArray* times = lines->GetPointData()->GetArray("IntegrationTime");
  vtkDataArray* ids = lines->GetCellData()->GetArray("SeedIds");
  if (!times || !ids)
    return origins;
  vtkIdType npts;
  const vtkIdType* p;
  vtkIdType line = 0;
  for (lines->GetLines()->InitTraversal(); lines->GetLines()->GetNextCell(npts, p); ++line)
  {
    const auto s = static_cast<std::size_t>(ids->GetTuple1(line));
    for (vtkIdType q = 1; q < npts && s < seeds.size(); ++q)
    {
      const double t0 = std::fabs(times->GetTuple1(p[q - 1])),
                   t1 = std::fabs(times->GetTuple1(p[q]));
      if (t1 >= t && t1 > t0)
      {
        double a[3], b[3];
        lines->GetPoint(p[q - 1], a);
        lines->GetPoint(p[q], b);
        const double w = (t - t0) / (t1 - t0);
        origins[s] = (1.0 - w) * glm::dvec3(a[0], a[1], a[2]) + w * glm::dvec3(b[0], b[1], b[2]);
        break;
      }
    }
  }
  return origins;
}

/// Node coordinates of texel position @p p, periodic axes wrapped into the grid.
glm::dvec3 NodeOf(const Texture& tex, const StructuredGrid& g, glm::dvec3 p)
{
  for (int a = 0; a < 3; ++a)
  {
    p[a] /= tex.Scale[a];
    const double period = g.Dims[a] - 1.0;
    if (tex.Field.Field.Periodic[a] && period > 0.0)
      p[a] -= period * std::floor(p[a] / period);
  }
  return p;
}

/// Trilinear lookup of the 3-component coordinate texture at texel position @p p.
glm::dvec3 LookupCoordinates(const AdvectionField& f, const std::vector<float>& c, glm::dvec3 p)
{
  if (!curviflow::CanonicalPosition(f, p))
    return glm::dvec3(-1.0);
  std::int64_t idx[8];
  double w[8];
  const int n = curviflow::TrilinearCorners(f, p, idx, w);
  glm::dvec3 r(0.0);
  for (int q = 0; q < n; ++q)
  {
    const glm::dvec3 v(c[3 * idx[q]], c[3 * idx[q] + 1], c[3 * idx[q] + 2]);
    if (v.x < 0.0)
      return glm::dvec3(-1.0); // a lost trace
    r += w[q] * v;
  }
  return r;
}

double ElapsedSince(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// COORDINATES mode over @p steps of @p dt (back-traces sub-stepped by @p rule); returns the
/// seconds per step.
double AdvectCoordinates(const Texture& tex, Integrator m, int precision, int steps, double dt,
  std::vector<float>& coords, const curviflow::SubStepRule& rule = curviflow::SubStepRule())
{
  const AdvectionField& f = tex.Field.Field;
  const std::int64_t n = f.NumberOfTexels();
  coords.resize(3 * n);
  for (int k = 0; k < f.Dims[2]; ++k)
    for (int j = 0; j < f.Dims[1]; ++j)
      for (int i = 0; i < f.Dims[0]; ++i)
      {
        const std::int64_t t = f.Index(i, j, k);
        coords[3 * t] = float(i), coords[3 * t + 1] = float(j), coords[3 * t + 2] = float(k);
      }
  std::vector<float> next(3 * n);
  const double range = std::max({ f.Dims[0], f.Dims[1], f.Dims[2] }) - 1.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s)
  {
    vtkSMPTools::For(0, n,
      [&](vtkIdType b, vtkIdType e)
      {
        curviflow::AdvectCoordinateStep(f, coords.data(), next.data(), dt, m, b, e, rule);
        for (vtkIdType t = 3 * b; t < 3 * e; ++t)
          next[t] = Quantise(next[t], precision, range);
      });
    coords.swap(next);
  }
  return ElapsedSince(t0) / std::max(steps, 1);
}

/// The blob's profile at node position @p xi.
double Blob(const glm::dvec3& xi, const glm::dvec3& centre)
{
  return 0.5 * (1.0 - std::tanh((glm::length(xi - centre) - BlobRadius) / BlobEdge));
}

/// PROPERTY mode (semi-Lagrangian) of the blob over @p steps; returns the seconds per step.
double AdvectBlob(const Texture& tex, const StructuredGrid& g, const glm::dvec3& centre,
  Integrator m, int precision, int steps, double dt, std::vector<float>& v)
{
  const AdvectionField& f = tex.Field.Field;
  const std::int64_t n = f.NumberOfTexels();
  v.resize(n);
  for (int k = 0; k < f.Dims[2]; ++k)
    for (int j = 0; j < f.Dims[1]; ++j)
      for (int i = 0; i < f.Dims[0]; ++i)
        v[f.Index(i, j, k)] =
          Quantise(float(Blob(NodeOf(tex, g, glm::dvec3(i, j, k)), centre)), precision, 1.0);
  std::vector<float> next(n);
  curviflow::AdvectionStepOptions o;
  o.TimeStep = dt;
  o.Method = m;
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s)
  {
    vtkSMPTools::For(0, n,
      [&](vtkIdType b, vtkIdType e)
      {
        curviflow::AdvectScalarStep(f, v.data(), next.data(), o, b, e);
        for (vtkIdType t = b; t < e; ++t)
          next[t] = Quantise(next[t], precision, 1.0);
      });
    v.swap(next);
  }
  return ElapsedSince(t0) / std::max(steps, 1);
}

/// Spread of a blob texture: its mass and second central moment in node units (sum over axes).
struct Moments
{
  double Mass = 0.0, Sigma2 = 0.0, Peak = 0.0;
};

Moments BlobMoments(const Texture& tex, const StructuredGrid& g, const std::vector<float>& v)
{
  const AdvectionField& f = tex.Field.Field;
  Moments m;
  glm::dvec3 s1(0.0), s2(0.0);
  for (int k = 0; k < f.Dims[2]; ++k)
    for (int j = 0; j < f.Dims[1]; ++j)
      for (int i = 0; i < f.Dims[0]; ++i)
      {
        const double w = v[f.Index(i, j, k)];
        const glm::dvec3 x = NodeOf(tex, g, glm::dvec3(i, j, k));
        m.Mass += w, s1 += w * x, s2 += w * x * x, m.Peak = std::max(m.Peak, w);
      }
  if (m.Mass > 0.0)
  {
    const glm::dvec3 mean = s1 / m.Mass, var = s2 / m.Mass - mean * mean;
    m.Sigma2 = var.x + var.y + var.z;
  }
  return m;
}

/// The blob carried without diffusion: its profile looked up at the origins of @p coords.
std::vector<float> LagrangianBlob(const Texture& tex, const StructuredGrid& g,
  const std::vector<float>& coords, const glm::dvec3& centre)
{
  std::vector<float> v(coords.size() / 3);
  for (std::size_t t = 0; t < v.size(); ++t)
  {
    const glm::dvec3 o(coords[3 * t], coords[3 * t + 1], coords[3 * t + 2]);
    v[t] = o.x < 0.0 ? 0.0f : float(Blob(NodeOf(tex, g, o), centre));
  }
  return v;
}

struct Row
{
  std::string Data;
  int Factor = 1, Method = 0, Precision = 0;
  long long Texels = 0;
  int Steps = 0;
  double PathMedian = 0, PathP90 = 0, PathMax = 0;
  int Paths = 0, Lost = 0;
  double Spread = 0, Peak = 0, Mass = 0, PropertySeconds = 0, CoordinateSeconds = 0;
  int StepTexels = 1;    ///< texels the fastest texel moves per step
  bool SubSteps = false; ///< local sub-stepping (the advection's default rule) or one step
};

/// Steps of the sub-stepping rows: the fastest texel moves this many texels per step, over a
/// time in which it moves SubStepPathCells cells.
constexpr int SubStepStudyTexels[] = { 1, 4, 16 };
constexpr double SubStepPathCells = 24.0;

/// Path deviations (cells) of the coordinates at the seeds against the reference origins.
void PathErrors(const Texture& tex, const Grid& g, const std::vector<float>& coords,
  const std::vector<glm::dvec3>& seeds, const std::vector<glm::dvec3>& ref, Row& row)
{
  std::vector<double> d;
  for (std::size_t s = 0; s < seeds.size(); ++s)
  {
    if (std::isnan(ref[s].x))
      continue;
    const glm::dvec3 p = seeds[s] * glm::dvec3(tex.Scale[0], tex.Scale[1], tex.Scale[2]);
    const glm::dvec3 o = LookupCoordinates(tex.Field.Field, coords, p);
    double size = 1.0;
    curviflow::CellOfPosition(g.View, seeds[s], &size);
    if (o.x < 0.0)
    {
      ++row.Lost; // the C-Space trace left the domain where the P-Space one did not
      continue;
    }
    d.push_back(glm::length(curviflow::CSpaceToPSpace(g.View, NodeOf(tex, g.View, o)) - ref[s]) /
      std::max(size, 1e-300));
  }
  std::sort(d.begin(), d.end());
  row.Paths = int(d.size());
  const curviflow::SampleSummary summary = curviflow::SummaryOfSorted(d);
  row.PathMedian = summary.Median;
  row.PathP90 = summary.P90;
  row.PathMax = summary.Maximum;
}

void Study(const std::string& name, vtkStructuredGrid* grid, std::vector<Row>& rows)
{
  std::printf("%s\n", name.c_str());
  const Grid g(grid);
  Texture texs[3];
  for (int fi = 0; fi < 3; ++fi)
    if (!MakeTexture(grid, Factors[fi], texs[fi]))
      return;
  // T: the fastest texels (the speed quantile) move PathCells cells.
  const double nodeSpeed = texs[0].Speed / texs[0].Scale[0];
  const double T = PathCells / nodeSpeed;
  const std::vector<glm::dvec3> seeds = Seeds(g.View.Dims);
  const std::vector<glm::dvec3> ref = ReferenceOrigins(grid, g, seeds, T);
  glm::dvec3 centre;
  for (int a = 0; a < 3; ++a)
    centre[a] = 0.5 * (g.View.Dims[a] - 1);
  // The diffusion-free blob: RK4, float32, the finest texture.
  Texture& fine = texs[2];
  const int fineSteps = std::max(1, int(std::ceil(T * fine.Speed)));
  std::vector<float> coords, blob;
  AdvectCoordinates(fine, Integrator::RK4, 0, fineSteps, T / fineSteps, coords);
  const Moments exact = BlobMoments(fine, g.View, LagrangianBlob(fine, g.View, coords, centre));
  long long masked = 0;
  const curviflow::AdvectionField& coarse = texs[0].Field.Field;
  for (std::int64_t t = 0; coarse.Valid && t < coarse.NumberOfTexels(); ++t)
    masked += coarse.Valid[t] ? 0 : 1;
  std::printf("  %lld of %lld texels masked out by the resample (factor 1)\n", masked,
    (long long)coarse.NumberOfTexels());
  std::printf("  T %.4g, blob sigma %.3f cells without diffusion, mass %.4g\n", T,
    std::sqrt(exact.Sigma2), exact.Mass / (fine.Scale[0] * fine.Scale[1] * fine.Scale[2]));
  for (int fi = 0; fi < 3; ++fi)
    for (int m = 0; m < 3; ++m)
      for (int p = 0; p < 3; ++p)
      {
        const Texture& tex = texs[fi];
        Row r;
        r.Data = name, r.Factor = Factors[fi], r.Method = m, r.Precision = p;
        r.Texels = tex.Field.Field.NumberOfTexels();
        r.Steps = std::max(1, int(std::ceil(T * tex.Speed)));
        const double dt = T / r.Steps;
        r.CoordinateSeconds = AdvectCoordinates(tex, Integrators[m], p, r.Steps, dt, coords);
        PathErrors(tex, g, coords, seeds, ref, r);
        r.PropertySeconds = AdvectBlob(tex, g.View, centre, Integrators[m], p, r.Steps, dt, blob);
        const Moments mo = BlobMoments(tex, g.View, blob);
        const double cellTexels = tex.Scale[0] * tex.Scale[1] * tex.Scale[2];
        const double exactMass = exact.Mass / (fine.Scale[0] * fine.Scale[1] * fine.Scale[2]);
        r.Spread = std::sqrt(std::max(mo.Sigma2 - exact.Sigma2, 0.0));
        r.Peak = mo.Peak;
        r.Mass = exactMass > 0.0 ? mo.Mass / cellTexels / exactMass : 0.0;
        std::printf("  factor %d %-5s %-7s %3d steps: path median %.3g p90 %.3g max %.3g cells "
                    "(%d paths, %d lost), blob spread %.3g cells peak %.3f mass %.3f, %.3g s/step "
                    "(coordinates %.3g)\n",
          r.Factor, IntegratorNames[m], PrecisionNames[p], r.Steps, r.PathMedian, r.PathP90,
          r.PathMax, r.Paths, r.Lost, r.Spread, r.Peak, r.Mass, r.PropertySeconds,
          r.CoordinateSeconds);
        rows.push_back(r);
      }
}

/**
 * The local sub-stepping's accuracy and cost on @p grid (factor 1, RK4, float32): the time in
 * which the fastest texel moves SubStepPathCells cells, in steps of SubStepStudyTexels texels at
 * the fastest texel, each texel tracing back in one step or in the advection's default sub-steps;
 * path error against the P-Space streamlines.
 */
void SubStepStudy(const std::string& name, vtkStructuredGrid* grid, std::vector<Row>& rows)
{
  const Grid g(grid);
  Texture tex;
  if (!MakeTexture(grid, 1, tex))
    return;
  const double T = SubStepPathCells / (tex.Speed / tex.Scale[0]);
  const std::vector<glm::dvec3> seeds = Seeds(g.View.Dims);
  const std::vector<glm::dvec3> ref = ReferenceOrigins(grid, g, seeds, T);
  std::vector<float> coords;
  for (int k : SubStepStudyTexels)
    for (bool sub : { false, true })
    {
      Row r;
      r.Data = name, r.Method = 2, r.StepTexels = k, r.SubSteps = sub;
      r.Texels = tex.Field.Field.NumberOfTexels();
      r.Steps = std::max(1, int(std::ceil(T * tex.Speed / k)));
      curviflow::SubStepRule rule;
      rule.MaximumSubSteps = sub ? curviflow::DefaultMaximumSubSteps : 1;
      rule.MaximumTexels = curviflow::DefaultSubStepTexels;
      r.CoordinateSeconds =
        AdvectCoordinates(tex, Integrator::RK4, 0, r.Steps, T / r.Steps, coords, rule);
      PathErrors(tex, g, coords, seeds, ref, r);
      std::printf("  %-18s %2d texels a step, %-10s %4d steps: path median %.3g p90 %.3g max %.3g "
                  "cells (%d paths, %d lost), %.3g s/step\n",
        name.c_str(), k, sub ? "sub-steps" : "one step", r.Steps, r.PathMedian, r.PathP90,
        r.PathMax, r.Paths, r.Lost, r.CoordinateSeconds);
      rows.push_back(r);
    }
}

/// The sub-stepping rows as OUT/substeps.md.
bool WriteSubSteps(const std::string& out, const std::vector<Row>& rows)
{
  std::ofstream md(out + "/substeps.md");
  md << "| data | texels a step (fastest) | back-trace | steps | path median / p90 / max (cells) "
        "| paths (lost) | s/step |\n|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows)
  {
    char line[384];
    std::snprintf(line, sizeof(line),
      "| %s | %d | %s | %d | %.3g / %.3g / %.3g | %d (%d) | %.3g |\n", r.Data.c_str(), r.StepTexels,
      r.SubSteps ? "sub-steps" : "one step", r.Steps, r.PathMedian, r.PathP90, r.PathMax, r.Paths,
      r.Lost, r.CoordinateSeconds);
    md << line;
  }
  return bool(md);
}

bool Write(const std::string& out, const std::vector<Row>& rows)
{
  ::mkdir(out.c_str(), 0755);
  std::ofstream csv(out + "/advection.csv"), md(out + "/advection.md");
  csv << "data,factor,integrator,precision,texels,steps,path_median,path_p90,path_max,paths,lost,"
         "blob_spread,blob_peak,blob_mass,property_s_per_step,coordinate_s_per_step\n";
  md << "| data | factor | integrator | precision | texels | steps | path median / p90 / max "
        "(cells) | paths (lost) | blob spread (cells) | peak | mass | s/step (property) | s/step "
        "(coordinates) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows)
  {
    csv << "\"" << r.Data << "\"," << r.Factor << "," << IntegratorNames[r.Method] << ","
        << PrecisionNames[r.Precision] << "," << r.Texels << "," << r.Steps << "," << r.PathMedian
        << "," << r.PathP90 << "," << r.PathMax << "," << r.Paths << "," << r.Lost << ","
        << r.Spread << "," << r.Peak << "," << r.Mass << "," << r.PropertySeconds << ","
        << r.CoordinateSeconds << "\n";
    char line[512];
    std::snprintf(line, sizeof(line),
      "| %s | %d | %s | %s | %lld | %d | %.3g / %.3g / %.3g | %d (%d) | %.3g | %.3f | %.3f | %.3g "
      "| %.3g |\n",
      r.Data.c_str(), r.Factor, IntegratorNames[r.Method], PrecisionNames[r.Precision], r.Texels,
      r.Steps, r.PathMedian, r.PathP90, r.PathMax, r.Paths, r.Lost, r.Spread, r.Peak, r.Mass,
      r.PropertySeconds, r.CoordinateSeconds);
    md << line;
  }
  return bool(csv) && bool(md);
}
}

int main(int argc, char* argv[])
{
  curviflow::UseThreadedSMPBackend(); // (the library's default, reported below)
  const std::string dir = argc > 1 ? argv[1] : CURVIFLOW_DATA_DIR;
  const std::string out = argc > 2 ? argv[2] : "out/advection";
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  std::printf("threads: %d\n", vtkSMPTools::GetEstimatedNumberOfThreads());
  std::vector<Row> rows, subRows;
  const bool subStepsOnly = argc > 3 && std::string(argv[3]) == "--substeps";
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToPotentialCylinder();
  src->SetDimensions(33, 65, 17);
  src->Update();
  if (!subStepsOnly)
    Study("synthetic O-grid", src->GetOutput(), rows);
  SubStepStudy("synthetic O-grid", src->GetOutput(), subRows);
  vtkNew<vtkCurvilinearFlowSource> wing;
  wing->SetCaseToDeltaWingVortex();
  wing->SetDimensions(37, 65, 65);
  wing->Update();
  SubStepStudy("delta wing 1e4", wing->GetOutput(), subRows);
  const struct
  {
    const char *Name, *Xyz, *Q;
  } sets[] = { { "blunt fin", "/bluntfin/bluntfinxyz.bin", "/bluntfin/bluntfinq.bin" },
    { "combustor", "/combustor/combxyz.bin", "/combustor/combq.bin" },
    { "LOX post", "/lox_post/postxyz.bin", "/lox_post/postq.bin" } };
  for (const auto& s : sets)
  {
    vtkSmartPointer<vtkStructuredGrid> grid = cfdata::ReadPlot3D(dir + s.Xyz, dir + s.Q);
    if (grid && !subStepsOnly && std::string(s.Name) != "LOX post")
      Study(s.Name, grid, rows); // (the full study: the O-grid, the blunt fin, the combustor)
    if (grid)
      SubStepStudy(s.Name, grid, subRows);
    else
      std::printf("%s: not found in %s, skipped\n", s.Name, dir.c_str());
  }
  ::mkdir(out.c_str(), 0755);
  if (!WriteSubSteps(out, subRows))
  {
    std::fprintf(stderr, "cannot write %s/substeps.md\n", out.c_str());
    return 1;
  }
  if (subStepsOnly)
  {
    std::printf("wrote %s/substeps.md\n", out.c_str());
    return 0;
  }
  if (rows.empty() || !Write(out, rows))
  {
    std::fprintf(stderr, "cannot write %s/advection.csv and advection.md\n", out.c_str());
    return 1;
  }
  std::printf("wrote %s/advection.csv and %s/advection.md\n", out.c_str(), out.c_str());
  return 0;
}
