// SPDX-License-Identifier: BSD-3-Clause
// vtkCurviFlowReader on a .pvd time series (issue 27), written by curviflow-series' writer
// (Examples/CurviFlowSeriesWriter.h): the time steps and range; the step read at a requested
// time (the last at or below it) equals the written analytic step exactly, with its
// DATA_TIME_STEP; only that step's file is read (a corrupt and a missing step fail their own
// requests, naming the step, while the others read); steps unlike step 0 (dimensions, block
// count) are errors; a one-step series works; empty, malformed, foreign, entry-less,
// non-increasing and incomplete .pvd files are errors; plain files publish no time. Through the
// unsteady chain (vtkGridMotionVelocity -> resample -> vtkUnsteadyTextureAdvection): the .pvd
// gives the texture of vtkCurvilinearFlowSource's series (a moving grid), and a missing step
// fails the update, naming the step, instead of hanging.
#include "CurviFlowSeriesWriter.h"
#include "CurviFlowTestMacros.h"
#include "UnsteadyFlows.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurviFlowReader.h"
#include "vtkCurvilinearFlowSource.h"
#include "vtkGridMotionVelocity.h"
#include "vtkUnsteadyTextureAdvection.h"

#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"
#include "vtkXMLMultiBlockDataWriter.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace curviflow;

namespace
{
/// The error events of an algorithm and its executive, collected.
class ErrorCatcher
{
public:
  explicit ErrorCatcher(vtkAlgorithm* o)
  {
    this->Command->SetClientData(&this->Messages);
    this->Command->SetCallback([](vtkObject*, unsigned long, void* data, void* text)
      { *static_cast<std::string*>(data) += text ? static_cast<const char*>(text) : ""; });
    o->AddObserver(vtkCommand::ErrorEvent, this->Command);
    o->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Command); // "returned failure"
  }
  std::string Messages;

private:
  vtkNew<vtkCallbackCommand> Command;
};

/// The outcome of one request of @p reader at time @p t.
struct Outcome
{
  bool Ok = false;
  std::string Error;  ///< GetLastError()
  std::string Events; ///< the error events
  vtkStructuredGrid* Grid = nullptr;
  double Time = std::nan("");
};

Outcome ReadAt(vtkCurviFlowReader* reader, double t)
{
  ErrorCatcher errors(reader);
  Outcome o;
  o.Ok = reader->UpdateTimeStep(t) != 0;
  o.Error = reader->GetLastError();
  o.Events = errors.Messages;
  vtkMultiBlockDataSet* out = reader->GetOutput();
  o.Grid = o.Ok ? vtkStructuredGrid::SafeDownCast(out->GetBlock(0)) : nullptr;
  if (o.Ok && out->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
    o.Time = out->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP());
  return o;
}

/// Largest difference of @p g's points, velocity and grid velocity from the analytic step.
double Difference(vtkStructuredGrid* g, const UnsteadyStepData& s)
{
  double worst = 0.0;
  vtkDataArray* v = g->GetPointData()->GetVectors();
  vtkDataArray* w = g->GetPointData()->GetArray("GridVelocity");
  if (!v || g->GetNumberOfPoints() != vtkIdType(s.Grid.Points.size() / 3) ||
    (w == nullptr) != s.GridVelocity.empty())
    return 1e300;
  for (vtkIdType n = 0; n < g->GetNumberOfPoints(); ++n)
    for (int c = 0; c < 3; ++c)
    {
      worst = std::max(worst, std::abs(g->GetPoint(n)[c] - s.Grid.Points[3 * n + c]));
      worst = std::max(worst, std::abs(v->GetComponent(n, c) - s.Grid.Velocity[3 * n + c]));
      if (w)
        worst = std::max(worst, std::abs(w->GetComponent(n, c) - s.GridVelocity[3 * n + c]));
    }
  return worst;
}

std::string WriteSeries(const std::string& out, const UnsteadyParameters& p, int steps)
{
  SeriesRequest r;
  r.Flow = p;
  r.Steps = steps;
  r.Spacing = 0.5;
  r.Out = out;
  return WriteUnsteadySeries(r);
}

int CheckTimes(const std::string& dir)
{
  const UnsteadyParameters p = UnsteadyParametersFor(UnsteadyCase::DoubleGyre, 9, 6, 3);
  const std::string written = WriteSeries(dir + "/gyre.pvd", p, 4);
  CF_CHECK_MSG(written.empty(), written);
  vtkNew<vtkCurviFlowReader> reader;
  reader->SetFileName((dir + "/gyre.pvd").c_str());
  CF_CHECK(reader->GetExecutive()->UpdateInformation() == 1);
  CF_CHECK(reader->GetNumberOfTimeSteps() == 4);
  CF_CHECK((reader->GetTimeSteps() == std::vector<double>{ 0.0, 0.5, 1.0, 1.5 }));
  vtkInformation* info = reader->GetOutputInformation(0);
  CF_CHECK(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) == 4);
  const double* range = info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  CF_CHECK(range && range[0] == 0.0 && range[1] == 1.5);
  // The step at a time: the last at or below it (within 1e-6 of the spacing), else the first.
  const double requests[][2] = { { -1.0, 0.0 }, { 0.0, 0.0 }, { 0.49, 0.0 }, { 0.5, 0.5 },
    { 0.5 - 1e-9, 0.5 }, { 1.2, 1.0 }, { 1.5, 1.5 }, { 9.0, 1.5 } };
  for (const auto& rq : requests)
  {
    const Outcome o = ReadAt(reader, rq[0]);
    CF_CHECK_MSG(o.Ok && o.Grid && o.Error.empty(), o.Error);
    const double d = Difference(o.Grid, GenerateUnsteadyStep(p, rq[1]));
    std::cout << "t = " << rq[0] << ": read step t = " << o.Time << ", differs from the analytic "
              << "step by " << d << std::endl;
    CF_CHECK(o.Time == rq[1] && d == 0.0);
  }
  // A moving grid with its grid velocity.
  const UnsteadyParameters rot = UnsteadyParametersFor(UnsteadyCase::RotatingGrid, 5, 17, 2);
  CF_CHECK(WriteSeries(dir + "/rotating.pvd", rot, 3).empty());
  vtkNew<vtkCurviFlowReader> moving;
  moving->SetFileName((dir + "/rotating.pvd").c_str());
  const Outcome o = ReadAt(moving, 1.0);
  CF_CHECK_MSG(o.Ok && o.Grid, o.Error);
  CF_CHECK(o.Time == 1.0 && Difference(o.Grid, GenerateUnsteadyStep(rot, 1.0)) == 0.0);
  // A plain file publishes no time, also after a series on the same reader.
  reader->SetFileName((dir + "/gyre_0002.vts").c_str());
  CF_CHECK(reader->GetExecutive()->Update() == 1 && reader->GetNumberOfTimeSteps() == 0);
  CF_CHECK(!reader->GetOutputInformation(0)->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  CF_CHECK(Difference(vtkStructuredGrid::SafeDownCast(reader->GetOutput()->GetBlock(0)),
             GenerateUnsteadyStep(p, 1.0)) == 0.0);
  return EXIT_SUCCESS;
}

/// A failed request whose error (and error event) says @p says.
bool FailsSaying(const Outcome& o, const std::string& says)
{
  std::cout << "refused: " << o.Error << std::endl;
  return !o.Ok && o.Error.find(says) != std::string::npos &&
    o.Events.find(says) != std::string::npos;
}

int CheckBrokenSteps(const std::string& dir)
{
  // Step 1 corrupt, step 2 missing: those requests fail, steps 0 and 3 read.
  const UnsteadyParameters p = UnsteadyParametersFor(UnsteadyCase::VortexStreet, 7, 9, 2);
  CF_CHECK(WriteSeries(dir + "/broken.pvd", p, 4).empty());
  std::ofstream(dir + "/broken_0001.vts") << "<VTKFile type=\"StructuredGrid\"> not a grid";
  CF_CHECK(std::remove((dir + "/broken_0002.vts").c_str()) == 0);
  vtkNew<vtkCurviFlowReader> reader;
  reader->SetFileName((dir + "/broken.pvd").c_str());
  Outcome o = ReadAt(reader, 1.5);
  CF_CHECK_MSG(o.Ok && Difference(o.Grid, GenerateUnsteadyStep(p, 1.5)) == 0.0, o.Error);
  CF_CHECK(FailsSaying(
    ReadAt(reader, 0.5), "step 1 (t = 0.5, file " + dir + "/broken_0001.vts): cannot read"));
  CF_CHECK(FailsSaying(ReadAt(reader, 1.0),
    "step 2 (t = 1, file " + dir + "/broken_0002.vts): no such file: " + dir + "/broken_0002.vts"));
  o = ReadAt(reader, 0.0);
  CF_CHECK_MSG(
    o.Ok && o.Time == 0.0 && Difference(o.Grid, GenerateUnsteadyStep(p, 0.0)) == 0.0, o.Error);
  return EXIT_SUCCESS;
}

void WritePVD(const std::string& path, const std::vector<std::string>& entries)
{
  std::ofstream f(path);
  f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const std::string& e : entries)
    f << "  <DataSet " << e << "/>\n";
  f << "</Collection>\n</VTKFile>\n";
}

int CheckUnlikeSteps(const std::string& dir)
{
  // Step 1: one more node along k (an absolute path); step 2: two blocks.
  CF_CHECK(
    WriteSeries(dir + "/tall.pvd", UnsteadyParametersFor(UnsteadyCase::DoubleGyre, 9, 6, 4), 1)
      .empty());
  vtkNew<vtkMultiBlockDataSet> two;
  const UnsteadyStepData s =
    GenerateUnsteadyStep(UnsteadyParametersFor(UnsteadyCase::DoubleGyre, 9, 6, 3), 0.0);
  two->SetBlock(0, UnsteadyStepGrid(s));
  two->SetBlock(1, UnsteadyStepGrid(s));
  vtkNew<vtkXMLMultiBlockDataWriter> w;
  UseReadableDataMode(w);
  w->SetInputData(two);
  w->SetFileName((dir + "/two.vtm").c_str());
  CF_CHECK(w->Write() == 1);
  WritePVD(dir + "/unlike.pvd",
    { "timestep=\"0\" file=\"gyre_0000.vts\"", "timestep=\"1\" file=\"" + dir + "/tall_0000.vts\"",
      "timestep=\"2\" file=\"two.vtm\"" });
  const std::string zero = "but step 0 (" + dir + "/gyre_0000.vts)";
  for (const bool zeroFirst : { false, true }) // step 0 from its header, or as read
  {
    vtkNew<vtkCurviFlowReader> reader;
    reader->SetFileName((dir + "/unlike.pvd").c_str());
    if (zeroFirst)
      CF_CHECK(ReadAt(reader, 0.0).Ok);
    CF_CHECK(FailsSaying(ReadAt(reader, 1.0),
      "step 1 (t = 1, file " + dir + "/tall_0000.vts): dataset 0 is 9 x 6 x 4 nodes, " +
        "but step 0's (" + dir + "/gyre_0000.vts) is 9 x 6 x 3 nodes"));
    CF_CHECK(FailsSaying(ReadAt(reader, 2.0),
      "step 2 (t = 2, file " + dir + "/two.vtm): 2 datasets, " + zero + " has 1"));
    CF_CHECK(ReadAt(reader, 0.0).Ok);
  }
  // One step: one time value, every request reads it.
  WritePVD(dir + "/one.pvd", { "timestep=\"2.5\" group=\"\" part=\"0\" file=\"gyre_0001.vts\"" });
  vtkNew<vtkCurviFlowReader> one;
  one->SetFileName((dir + "/one.pvd").c_str());
  for (const double t : { 0.0, 2.5, 100.0 })
  {
    const Outcome o = ReadAt(one, t);
    CF_CHECK_MSG(o.Ok && o.Time == 2.5, o.Error);
  }
  CF_CHECK(one->GetNumberOfTimeSteps() == 1 &&
    one->GetOutputInformation(0)->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) == 1);
  return EXIT_SUCCESS;
}

int CheckBadSeries(const std::string& dir)
{
  auto refused = [&](const std::string& name, const std::string& text, const std::string& says)
  {
    std::ofstream(dir + "/" + name) << text;
    vtkNew<vtkCurviFlowReader> reader;
    reader->SetFileName((dir + "/" + name).c_str());
    ErrorCatcher errors(reader);
    const bool info = reader->GetExecutive()->UpdateInformation() != 0;
    const bool data = reader->GetExecutive()->Update() != 0;
    std::cout << name << ": " << reader->GetLastError() << std::endl;
    return !info && !data && reader->GetNumberOfTimeSteps() == 0 &&
      std::string(reader->GetLastError()).find(says) != std::string::npos &&
      errors.Messages.find(says) != std::string::npos;
  };
  const std::string head = "<VTKFile type=\"Collection\"><Collection>";
  const std::string tail = "</Collection></VTKFile>";
  CF_CHECK(refused("empty.pvd", "", "the series " + dir + "/empty.pvd is empty"));
  CF_CHECK(refused("cut.pvd", head + "<DataSet timestep=\"0\" file=\"gyre_0000.vts\"/>",
    "is not well-formed XML"));
  CF_CHECK(
    refused("foreign.pvd", "<VTKFile type=\"StructuredGrid\"/>", "is not a ParaView collection"));
  CF_CHECK(refused("none.pvd", head + tail, "has no DataSet entry"));
  CF_CHECK(refused("same.pvd",
    head + "<DataSet timestep=\"0\" file=\"gyre_0000.vts\"/><DataSet timestep=\"0\" part=\"1\" " +
      "file=\"gyre_0001.vts\"/>" + tail,
    "the times of " + dir + "/same.pvd are not strictly increasing: step 0 (t = 0, file " + dir +
      "/gyre_0000.vts) and step 1 (t = 0, file " + dir +
      "/gyre_0001.vts) (several parts per time step are not supported)"));
  CF_CHECK(refused("down.pvd",
    head + "<DataSet timestep=\"1\" file=\"gyre_0000.vts\"/><DataSet timestep=\"0.5\" " +
      "file=\"gyre_0001.vts\"/>" + tail,
    "step 0 (t = 1, file " + dir + "/gyre_0000.vts) and step 1 (t = 0.5, file"));
  CF_CHECK(refused("notime.pvd", head + "<DataSet file=\"gyre_0000.vts\"/>" + tail,
    "DataSet entry 0 of " + dir + "/notime.pvd (file gyre_0000.vts) has no finite timestep"));
  CF_CHECK(refused("nan.pvd", head + "<DataSet timestep=\"nan\" file=\"gyre_0000.vts\"/>" + tail,
    "has no finite timestep ('nan')"));
  CF_CHECK(refused("nofile.pvd", head + "<DataSet timestep=\"0\"/>" + tail,
    "DataSet entry 0 of " + dir + "/nofile.pvd has no file attribute"));
  return EXIT_SUCCESS;
}
/// The unsteady chain on @p source's series: the texture (COORDINATES mode's lookup of a ramp)
/// into @p texture; false when the update fails.
bool AdvectSeries(vtkAlgorithm* source, std::vector<float>& texture)
{
  vtkNew<vtkGridMotionVelocity> motion;
  motion->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputConnection(motion->GetOutputPort());
  cspace->SetSamplingFactor(1.0);
  vtkNew<vtkUnsteadyTextureAdvection> adv;
  adv->SetInputConnection(cspace->GetOutputPort());
  adv->SetMode(vtkUnsteadyTextureAdvection::COORDINATES);
  if (!cspace->UpdateTimeStep(0.0))
    return false;
  vtkDataObject* first = cspace->GetOutputDataObject(0);
  vtkImageData* image = vtkImageData::SafeDownCast(first);
  if (auto* mb = vtkMultiBlockDataSet::SafeDownCast(first))
    image = vtkImageData::SafeDownCast(mb->GetBlock(0));
  if (!image)
    return false;
  vtkNew<vtkImageData> initial;
  initial->SetDimensions(image->GetDimensions());
  vtkNew<vtkFloatArray> ramp;
  ramp->SetNumberOfTuples(initial->GetNumberOfPoints());
  for (vtkIdType n = 0; n < ramp->GetNumberOfTuples(); ++n)
    ramp->SetValue(n, float(n % 97) / 97.0f);
  initial->GetPointData()->SetScalars(ramp);
  adv->SetInitialTextureData(initial);
  if (!adv->GetExecutive()->Update())
    return false;
  vtkDataArray* t = adv->GetOutput()->GetPointData()->GetScalars();
  texture.resize(t->GetNumberOfTuples());
  for (vtkIdType n = 0; n < t->GetNumberOfTuples(); ++n)
    texture[n] = float(t->GetComponent(n, 0));
  return true;
}

int CheckUnsteadyChain(const std::string& dir)
{
  // The rotating grid (moving, its grid velocity in the files) as a .pvd and from the source.
  const UnsteadyParameters p = UnsteadyParametersFor(UnsteadyCase::RotatingGrid, 9, 33, 3);
  CF_CHECK(WriteSeries(dir + "/turning.pvd", p, 5).empty());
  vtkNew<vtkCurviFlowReader> reader;
  reader->SetFileName((dir + "/turning.pvd").c_str());
  vtkNew<vtkCurvilinearFlowSource> source;
  source->SetCaseToRotatingGrid();
  source->SetDimensions(9, 33, 3);
  source->SetNumberOfTimeSteps(5);
  source->SetTimeStepSpacing(0.5);
  std::vector<float> fromFile, fromSource;
  CF_CHECK(AdvectSeries(reader, fromFile) && AdvectSeries(source, fromSource));
  CF_CHECK(fromFile.size() == fromSource.size() && !fromFile.empty());
  double worst = 0.0;
  for (std::size_t n = 0; n < fromFile.size(); ++n)
    worst = std::max(worst, double(std::abs(fromFile[n] - fromSource[n])));
  std::cout << "the .pvd and the source give the same texture to " << worst << std::endl;
  CF_CHECK_MSG(worst < 1e-4, "the .pvd's texture differs from the source's by " << worst);
  // A missing step: the update fails saying which (never a hang).
  CF_CHECK(std::remove((dir + "/turning_0003.vts").c_str()) == 0);
  vtkNew<vtkCurviFlowReader> broken;
  broken->SetFileName((dir + "/turning.pvd").c_str());
  ErrorCatcher errors(broken);
  CF_CHECK(!AdvectSeries(broken, fromFile));
  CF_CHECK_MSG(errors.Messages.find("step 3 (t = 1.5") != std::string::npos, errors.Messages);
  return EXIT_SUCCESS;
}
int CheckPlot3DMeta(const std::string& dir)
{
  // The double gyre as a .p3d (PLOT3D files, float32) and as a .pvd: the same times, the same
  // step at a time (to float precision), the same texture through the unsteady chain.
  const UnsteadyParameters p = UnsteadyParametersFor(UnsteadyCase::DoubleGyre, 21, 11, 3);
  CF_CHECK(WriteSeries(dir + "/gyre-p3d.p3d", p, 5).empty());
  CF_CHECK(WriteSeries(dir + "/gyre-pvd.pvd", p, 5).empty());
  vtkNew<vtkCurviFlowReader> meta;
  meta->SetFileName((dir + "/gyre-p3d.p3d").c_str());
  CF_CHECK(meta->GetExecutive()->UpdateInformation() == 1);
  CF_CHECK((meta->GetTimeSteps() == std::vector<double>{ 0.0, 0.5, 1.0, 1.5, 2.0 }));
  const Outcome o = ReadAt(meta, 1.2);
  CF_CHECK_MSG(o.Ok && o.Time == 1.0, o.Error);
  const double d = Difference(o.Grid, GenerateUnsteadyStep(p, 1.0));
  CF_CHECK_MSG(d < 1e-6, "the .p3d's step at t = 1 differs from the analytic one by " << d);
  vtkNew<vtkCurviFlowReader> pvd;
  pvd->SetFileName((dir + "/gyre-pvd.pvd").c_str());
  std::vector<float> a, b;
  CF_CHECK(AdvectSeries(meta, a) && AdvectSeries(pvd, b) && a.size() == b.size());
  double worst = 0.0;
  for (std::size_t n = 0; n < a.size(); ++n)
    worst = std::max(worst, double(std::abs(a[n] - b[n])));
  std::cout << "the .p3d and the .pvd give the same texture to " << worst << std::endl;
  CF_CHECK_MSG(worst < 1e-4, "the .p3d's texture differs from the .pvd's by " << worst);
  // A moving grid (a grid file per step, its velocity estimated from them) goes through too.
  CF_CHECK(
    WriteSeries(dir + "/turn.p3d", UnsteadyParametersFor(UnsteadyCase::RotatingGrid, 7, 17, 2), 3)
      .empty());
  vtkNew<vtkCurviFlowReader> turning;
  turning->SetFileName((dir + "/turn.p3d").c_str());
  CF_CHECK(AdvectSeries(turning, a));
  // A bare file name in the current folder reads too (VTK's meta reader wants the full path).
  const std::string here = vtksys::SystemTools::GetCurrentWorkingDirectory();
  CF_CHECK(vtksys::SystemTools::ChangeDirectory(dir).IsSuccess());
  vtkNew<vtkCurviFlowReader> bare;
  bare->SetFileName("gyre-p3d.p3d");
  const Outcome fromHere = ReadAt(bare, 1.0);
  vtksys::SystemTools::ChangeDirectory(here);
  CF_CHECK_MSG(fromHere.Ok && fromHere.Time == 1.0, fromHere.Error);
  return EXIT_SUCCESS;
}
int CheckQSeries(const std::string& dir)
{
  // The .p3d's files as a Q-file series on its grid file: VTK numbers plain Q files 0, 1, ...;
  // a .p3d listing the same files at those times gives the same texture. A missing file is
  // named.
  auto q = [&](int k) { return "gyre-p3d_000" + std::to_string(k) + ".q"; };
  vtkNew<vtkCurviFlowReader> files;
  files->SetFileName((dir + "/gyre-p3d_0000.xyz").c_str());
  files->SetQFileName((dir + "/" + q(0)).c_str());
  for (int k = 1; k < 5; ++k)
    files->AddQFileName((dir + "/" + q(k)).c_str());
  CF_CHECK(files->GetExecutive()->UpdateInformation() == 1);
  CF_CHECK((files->GetTimeSteps() == std::vector<double>{ 0.0, 1.0, 2.0, 3.0, 4.0 }));
  std::ofstream meta(dir + "/gyre-indices.p3d");
  meta << "{ \"functions\" : [ 200 ], \"filenames\" : [\n";
  for (int k = 0; k < 5; ++k)
    meta << "  { \"time\" : " << k << ", \"xyz\" : \"gyre-p3d_0000.xyz\", \"q\" : \"" << q(k)
         << "\" }" << (k < 4 ? ",\n" : "\n");
  meta << "] }\n";
  meta.close();
  vtkNew<vtkCurviFlowReader> indices;
  indices->SetFileName((dir + "/gyre-indices.p3d").c_str());
  std::vector<float> a, b;
  CF_CHECK(AdvectSeries(files, a) && AdvectSeries(indices, b) && a == b && !a.empty());
  std::cout << "the Q-file series gives the .p3d's texture exactly" << std::endl;
  vtkNew<vtkCurviFlowReader> missing;
  missing->SetFileName((dir + "/gyre-p3d_0000.xyz").c_str());
  missing->SetQFileName((dir + "/" + q(0)).c_str());
  missing->AddQFileName((dir + "/nothere.q").c_str());
  ErrorCatcher errors(missing);
  CF_CHECK(missing->GetExecutive()->UpdateInformation() == 0);
  CF_CHECK_MSG(std::string(missing->GetLastError()) == "no such file: " + dir + "/nothere.q",
    missing->GetLastError());
  return EXIT_SUCCESS;
}

int CheckCGNS(const std::string& dir)
{
  // The double gyre as one time-accurate CGNS file and as a .pvd: the same times, the same step
  // at a time, the same texture; the rotating grid (a grid per step, GridCoordinatesPointers,
  // with its grid velocity) as CGNS and as a .pvd: the same texture too.
  const UnsteadyParameters p = UnsteadyParametersFor(UnsteadyCase::DoubleGyre, 21, 11, 3);
  CF_CHECK(WriteSeries(dir + "/gyre.cgns", p, 5).empty());
  CF_CHECK(WriteSeries(dir + "/gyre-cgns.pvd", p, 5).empty());
  vtkNew<vtkCurviFlowReader> cgns;
  cgns->SetFileName((dir + "/gyre.cgns").c_str());
  CF_CHECK(cgns->GetExecutive()->UpdateInformation() == 1);
  CF_CHECK((cgns->GetTimeSteps() == std::vector<double>{ 0.0, 0.5, 1.0, 1.5, 2.0 }));
  const Outcome o = ReadAt(cgns, 1.2);
  CF_CHECK_MSG(o.Ok && o.Time == 1.0, o.Error);
  const double d = Difference(o.Grid, GenerateUnsteadyStep(p, 1.0));
  CF_CHECK_MSG(d < 1e-12, "the .cgns' step at t = 1 differs from the analytic one by " << d);
  vtkNew<vtkCurviFlowReader> pvd;
  pvd->SetFileName((dir + "/gyre-cgns.pvd").c_str());
  std::vector<float> a, b;
  CF_CHECK(AdvectSeries(cgns, a) && AdvectSeries(pvd, b) && a.size() == b.size());
  double worst = 0.0;
  for (std::size_t n = 0; n < a.size(); ++n)
    worst = std::max(worst, double(std::abs(a[n] - b[n])));
  const UnsteadyParameters q = UnsteadyParametersFor(UnsteadyCase::RotatingGrid, 9, 33, 3);
  CF_CHECK(WriteSeries(dir + "/turn.cgns", q, 5).empty());
  CF_CHECK(WriteSeries(dir + "/turn-cgns.pvd", q, 5).empty());
  vtkNew<vtkCurviFlowReader> turning, turningPVD;
  turning->SetFileName((dir + "/turn.cgns").c_str());
  turningPVD->SetFileName((dir + "/turn-cgns.pvd").c_str());
  CF_CHECK(AdvectSeries(turning, a) && AdvectSeries(turningPVD, b) && a.size() == b.size());
  double moving = 0.0;
  for (std::size_t n = 0; n < a.size(); ++n)
    moving = std::max(moving, double(std::abs(a[n] - b[n])));
  std::cout << "the .cgns and the .pvd give the same texture to " << worst << " (double gyre), "
            << moving << " (rotating grid)" << std::endl;
  CF_CHECK_MSG(worst < 1e-6 && moving < 1e-6, worst << ", " << moving);
  return EXIT_SUCCESS;
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string dir = vtksys::SystemTools::CollapseFullPath(argc > 1 ? argv[1] : ".");
  vtksys::SystemTools::MakeDirectory(dir);
  if (CheckTimes(dir) != EXIT_SUCCESS || CheckBrokenSteps(dir) != EXIT_SUCCESS ||
    CheckUnlikeSteps(dir) != EXIT_SUCCESS || CheckBadSeries(dir) != EXIT_SUCCESS ||
    CheckUnsteadyChain(dir) != EXIT_SUCCESS || CheckPlot3DMeta(dir) != EXIT_SUCCESS ||
    CheckQSeries(dir) != EXIT_SUCCESS || CheckCGNS(dir) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  std::cout << "series reader: all checks passed" << std::endl;
  return EXIT_SUCCESS;
}
