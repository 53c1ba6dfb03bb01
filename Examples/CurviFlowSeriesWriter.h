// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowSeriesWriter.h
 * @brief An analytic unsteady flow (Kernels/UnsteadyFlows.h) written as a ParaView time
 * series: one .vts per step and the .pvd collection. curviflow-series' writer, shared with
 * the series reader's test (Testing/TestSeriesReader.cxx). Header-only.
 */
#ifndef CurviFlowSeriesWriter_h
#define CurviFlowSeriesWriter_h

#include "CurviFlowXMLWriting.h"
#include "UnsteadyFlows.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"
#include "vtkXMLStructuredGridWriter.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <locale>
#include <sstream>
#include <string>
#include <vector>

namespace curviflow
{
namespace series
{
inline vtkSmartPointer<vtkDoubleArray> Vectors(const char* name, const std::vector<double>& v)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size() / 3));
  std::copy(v.begin(), v.end(), a->GetPointer(0));
  return a;
}

/// @p text with the XML attribute specials escaped.
inline std::string XMLEscaped(const std::string& text)
{
  std::string out;
  for (const char c : text)
  {
    out += c == '&' ? "&amp;"
      : c == '<'    ? "&lt;"
      : c == '>'    ? "&gt;"
      : c == '"'    ? "&quot;"
                    : std::string(1, c);
  }
  return out;
}

/// The time @p t as text that reads back as the same double.
inline std::string ExactText(double t)
{
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.precision(17);
  out << t;
  return out.str();
}
} // namespace series

/**
 * The step @p s as a vtkStructuredGrid: point arrays "Velocity" (the lab-frame velocity, the
 * active vectors), "ExactIndexVelocity" and, when the step has it, "GridVelocity"; field data
 * "TimeValue" (the step's time, VTK's XML readers' convention).
 */
inline vtkSmartPointer<vtkStructuredGrid> UnsteadyStepGrid(const UnsteadyStepData& s)
{
  auto grid = vtkSmartPointer<vtkStructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetData(series::Vectors("Points", s.Grid.Points));
  grid->SetDimensions(s.Grid.Dims[0], s.Grid.Dims[1], s.Grid.Dims[2]);
  grid->SetPoints(points);
  grid->GetPointData()->SetVectors(series::Vectors("Velocity", s.Grid.Velocity));
  grid->GetPointData()->AddArray(series::Vectors("ExactIndexVelocity", s.Grid.ExactIndexVelocity));
  if (!s.GridVelocity.empty())
  {
    grid->GetPointData()->AddArray(series::Vectors("GridVelocity", s.GridVelocity));
  }
  vtkNew<vtkDoubleArray> time;
  time->SetName("TimeValue");
  time->InsertNextValue(s.Time);
  grid->GetFieldData()->AddArray(time);
  return grid;
}

/// What curviflow-series writes.
struct SeriesRequest
{
  UnsteadyParameters Flow;
  int Steps = 21;                   ///< number of time steps, >= 1
  double Spacing = 0.5;             ///< time between steps, > 0
  double Start = 0.0;               ///< time of step 0; step k at Start + k Spacing
  std::string Out;                  ///< DIR/NAME.pvd; the steps are DIR/NAME_0000.vts, ...
  std::vector<std::string> Written; ///< the files written (filled by WriteUnsteadySeries)
};

/// The step of @p r at time @p t into @p step; "" or why it cannot be made.
inline std::string MakeStep(const SeriesRequest& r, double t, UnsteadyStepData& step)
{
  step = GenerateUnsteadyStep(r.Flow, t);
  return step.Grid.Error.empty() ? std::string()
                                 : std::string("cannot generate the ") +
      UnsteadyCaseName(r.Flow.Case) + " case: " + step.Grid.Error;
}

/// Writes @p bytes to @p path through a temporary name renamed when complete; false on failure.
inline bool WriteWhole(const std::string& path, const std::string& bytes)
{
  const std::string temporary = path + ".tmp";
  std::ofstream f(temporary, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  f.close();
  if (!f || std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    return false;
  }
  return true;
}

/// PLOT3D binary (C, little-endian, 32-bit, one 3D grid, no blanking): the grid file of
/// @p s (dims, then x, y, z) or, with @p solution, its solution file (dims, Mach, alpha, Re,
/// time, then density 1, the momentum = the velocity, and an energy of 2.5 + |v|^2 / 2).
inline std::string Plot3DBytes(const UnsteadyStepData& s, bool solution)
{
  std::ostringstream b;
  auto put = [&b](auto v) { b.write(reinterpret_cast<const char*>(&v), sizeof(v)); };
  for (int a = 0; a < 3; ++a)
    put(std::int32_t(s.Grid.Dims[a]));
  const std::size_t n = s.Grid.Points.size() / 3;
  const std::vector<double>& x = solution ? s.Grid.Velocity : s.Grid.Points;
  if (solution)
  {
    for (const float v : { 0.0f, 0.0f, 0.0f, float(s.Time) })
      put(v);
    for (std::size_t i = 0; i < n; ++i)
      put(1.0f);
  }
  for (int c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < n; ++i)
      put(float(x[3 * i + c]));
  for (std::size_t i = 0; solution && i < n; ++i)
  {
    const double* v = &x[3 * i];
    put(float(2.5 + 0.5 * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2])));
  }
  return b.str();
}

/// WriteUnsteadySeries for a DIR/NAME.p3d: PLOT3D files NAME_0000.q ... (and NAME_0000.xyz, one
/// per step for a moving grid, else one) and the meta file listing them with their times.
inline std::string WritePlot3DSeries(
  SeriesRequest& r, const std::string& prefix, const std::string& name)
{
  std::ostringstream meta;
  meta << "{\n  \"auto-detect-format\" : false,\n  \"format\" : \"binary\",\n"
       << "  \"byte-order\" : \"little\",\n  \"precision\" : 32,\n  \"multi-grid\" : false,\n"
       << "  \"language\" : \"C\",\n  \"blanking\" : false,\n  \"2D\" : false,\n"
       << "  \"functions\" : [ 200 ],\n  \"filenames\" : [\n";
  const bool moving = r.Flow.Case == UnsteadyCase::RotatingGrid;
  for (int k = 0; k < r.Steps; ++k)
  {
    const double t = r.Start + k * r.Spacing;
    UnsteadyStepData step;
    const std::string bad = MakeStep(r, t, step);
    if (!bad.empty())
      return bad;
    char number[32];
    std::snprintf(number, sizeof(number), "_%04d", moving ? k : 0);
    const std::string xyz = name + number + ".xyz";
    std::snprintf(number, sizeof(number), "_%04d.q", k);
    const std::string q = name + number;
    if ((moving || k == 0) && !WriteWhole(prefix + xyz, Plot3DBytes(step, false)))
      return "cannot write " + prefix + xyz;
    if (!WriteWhole(prefix + q, Plot3DBytes(step, true)))
      return "cannot write " + prefix + q;
    if (moving || k == 0)
      r.Written.push_back(prefix + xyz);
    r.Written.push_back(prefix + q);
    meta << "    { \"time\" : " << series::ExactText(t) << ", \"xyz\" : \"" << xyz
         << "\", \"q\" : \"" << q << "\" }" << (k + 1 < r.Steps ? ",\n" : "\n");
  }
  meta << "  ]\n}\n";
  if (!WriteWhole(r.Out, meta.str()))
    return "cannot write " + r.Out;
  r.Written.push_back(r.Out);
  return std::string();
}

/// WriteUnsteadySeries for a DIR/NAME.cgns (CurviFlowCGNSSeriesWriter.h).
inline std::string WriteCGNSSeries(SeriesRequest& r);

/**
 * Writes @p r's steps (for a .p3d output PLOT3D files: WritePlot3DSeries; for a .cgns output
 * one time-accurate CGNS file: WriteCGNSSeries; else each a
 * vtkXMLStructuredGridWriter file in CurviFlow's readable binary
 * mode, UseReadableDataMode) and the .pvd listing them with their times, each file first
 * under a temporary name (FILE.tmp) renamed when complete; creates DIR when missing. Returns
 * "" on success, else why not (the first failure; the temporary file removed, nothing written
 * after it).
 */
inline std::string WriteUnsteadySeries(SeriesRequest& r)
{
  r.Written.clear();
  const std::string& out = r.Out;
  const bool plot3d = out.size() >= 5 && out.compare(out.size() - 4, 4, ".p3d") == 0;
  const bool cgns = out.size() >= 6 && out.compare(out.size() - 5, 5, ".cgns") == 0;
  if (!plot3d && !cgns && (out.size() < 5 || out.compare(out.size() - 4, 4, ".pvd") != 0))
  {
    return "the output must be a .pvd, .p3d or .cgns file (DIR/NAME.pvd), not '" + out + "'";
  }
  if (r.Steps < 1 || !(r.Spacing > 0.0) || !std::isfinite(r.Spacing) || !std::isfinite(r.Start))
  {
    return "need at least 1 step and a finite time spacing > 0";
  }
  const std::string dir = vtksys::SystemTools::GetFilenamePath(out);
  const std::string name = vtksys::SystemTools::GetFilenameWithoutLastExtension(out);
  if (name.empty())
  {
    return "the output '" + out + "' has no name before .pvd";
  }
  if (!dir.empty() && !vtksys::SystemTools::FileIsDirectory(dir) &&
    !vtksys::SystemTools::MakeDirectory(dir))
  {
    return "cannot create the folder " + dir;
  }
  const std::string prefix = dir.empty() ? std::string() : dir + "/";
  if (plot3d)
  {
    return WritePlot3DSeries(r, prefix, name);
  }
  if (cgns)
  {
    return WriteCGNSSeries(r);
  }
  std::ostringstream pvd;
  pvd << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (int k = 0; k < r.Steps; ++k)
  {
    const double t = r.Start + k * r.Spacing;
    UnsteadyStepData step;
    const std::string bad = MakeStep(r, t, step);
    if (!bad.empty())
      return bad;
    char number[32];
    std::snprintf(number, sizeof(number), "_%04d.vts", k);
    const std::string file = name + number, path = prefix + file, temporary = path + ".tmp";
    std::string messages;
    vtkNew<vtkCallbackCommand> collect;
    collect->SetClientData(&messages);
    collect->SetCallback([](vtkObject*, unsigned long, void* data, void* text)
      { *static_cast<std::string*>(data) += text ? static_cast<const char*>(text) : ""; });
    vtkNew<vtkXMLStructuredGridWriter> writer;
    writer->AddObserver(vtkCommand::ErrorEvent, collect);
    UseReadableDataMode(writer);
    writer->SetInputData(UnsteadyStepGrid(step));
    writer->SetFileName(temporary.c_str());
    if (writer->Write() != 1 || writer->GetErrorCode() != 0 ||
      std::rename(temporary.c_str(), path.c_str()) != 0)
    {
      std::remove(temporary.c_str());
      return "cannot write " + path + (messages.empty() ? std::string() : ": " + messages);
    }
    r.Written.push_back(path);
    pvd << "    <DataSet timestep=\"" << series::ExactText(t) << "\" group=\"\" part=\"0\" file=\""
        << series::XMLEscaped(file) << "\"/>\n";
  }
  pvd << "  </Collection>\n</VTKFile>\n";
  const std::string temporary = out + ".tmp";
  {
    std::ofstream f(temporary, std::ios::binary | std::ios::trunc);
    f << pvd.str();
    f.close();
    if (!f || std::rename(temporary.c_str(), out.c_str()) != 0)
    {
      std::remove(temporary.c_str());
      return "cannot write " + out;
    }
  }
  r.Written.push_back(out);
  return std::string();
}
} // namespace curviflow

#include "CurviFlowCGNSSeriesWriter.h" // (WriteCGNSSeries; it includes this file first)

#endif
