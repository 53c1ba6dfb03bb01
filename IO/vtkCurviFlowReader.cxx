// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurviFlowReader.h"

#include "CurviFlowFieldContract.h"
#include "CurviFlowReadGuard.h"

#include "vtkCGNSReader.h"
#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCellDataToPointData.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiBlockPLOT3DReader.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPlot3DMetaReader.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"
#include "vtkXMLMultiBlockDataReader.h"
#include "vtkXMLPStructuredGridReader.h"
#include "vtkXMLReader.h"
#include "vtkXMLStructuredGridReader.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <locale>
#include <new>
#include <sstream>

vtkStandardNewMacro(vtkCurviFlowReader);

namespace
{
/// A reader of the XML class @p R for @p path.
template <class R>
vtkSmartPointer<vtkAlgorithm> XMLReader(const std::string& path)
{
  auto r = vtkSmartPointer<R>::New();
  r->SetFileName(path.c_str());
  return r;
}

/**
 * A copy of @p grid whose point data holds the velocity @p name ("" for "Velocity" or the
 * active vectors) as the active vectors, moved from the cells when it is cell data.
 */
vtkSmartPointer<vtkStructuredGrid> WithVelocity(
  vtkStructuredGrid* grid, const std::string& name, std::string& error)
{
  auto copy = vtkSmartPointer<vtkStructuredGrid>::New();
  copy->ShallowCopy(grid);
  const std::string wanted = name.empty() ? "Velocity" : name;
  vtkDataArray* v = copy->GetPointData()->GetArray(wanted.c_str());
  if (!v && name.empty())
  {
    v = copy->GetPointData()->GetVectors();
  }
  if (!v && copy->GetCellData()->GetArray(wanted.c_str()))
  {
    vtkNew<vtkCellDataToPointData> toPoints;
    toPoints->SetInputData(copy);
    toPoints->ProcessAllArraysOff();
    toPoints->AddCellDataArray(wanted.c_str());
    toPoints->PassCellDataOn();
    toPoints->Update();
    copy->ShallowCopy(toPoints->GetOutput());
    v = copy->GetPointData()->GetArray(wanted.c_str());
  }
  if (!v || v->GetNumberOfComponents() != 3)
  {
    error = v ? "the array '" + wanted + "' has " + std::to_string(v->GetNumberOfComponents()) +
        " components, not 3"
              : "no point or cell array '" + wanted + "' (name the velocity: --array, VectorsName)";
    return nullptr;
  }
  copy->GetPointData()->SetVectors(v);
  return copy;
}

/// Why block @p b (@p leaf) of @p path cannot be advected ("" when it can).
std::string BlockProblem(vtkDataObject* leaf, int b, const std::string& path)
{
  const std::string block = "block " + std::to_string(b) + " of " + path;
  auto* grid = vtkStructuredGrid::SafeDownCast(leaf);
  if (!grid)
  {
    return block + " is a " + (leaf ? leaf->GetClassName() : std::string("null block")) +
      ", not a structured grid";
  }
  int d[3];
  grid->GetDimensions(d);
  if (grid->GetNumberOfPoints() == 0 || (d[0] < 2 && d[1] < 2 && d[2] < 2))
  {
    return block + " has no cell (" + std::to_string(d[0]) + " x " + std::to_string(d[1]) + " x " +
      std::to_string(d[2]) + " nodes)";
  }
  return std::string();
}
/// Collects the text of the first of a VTK object's error (and warning) events, its message
/// without the object's name, instead of printing them.
vtkSmartPointer<vtkCallbackCommand> MessageCollector(std::string& messages)
{
  auto c = vtkSmartPointer<vtkCallbackCommand>::New();
  c->SetClientData(&messages);
  c->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      std::string text = callData ? static_cast<const char*>(callData) : "";
      const std::size_t cut = text.rfind("): ");
      text = cut == std::string::npos ? text : text.substr(cut + 3);
      while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
        text.pop_back();
      std::string& first = *static_cast<std::string*>(clientData);
      first = first.empty() ? text : first;
    });
  return c;
}

/// @p text as a finite number (the C locale, nothing else in it), or false.
bool ParseTime(const char* text, double& t)
{
  if (!text)
  {
    return false;
  }
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  in >> t;
  std::string rest;
  return !in.fail() && !(in >> rest) && std::isfinite(t);
}

std::string TimeText(double t)
{
  std::ostringstream out;
  out.precision(10);
  out << t;
  return out.str();
}

/// The grid dimensions of each dataset of @p data (-1s for one that is not a structured grid).
std::vector<std::vector<int>> DatasetDimensions(vtkDataObject* data)
{
  std::vector<std::vector<int>> dims;
  for (vtkDataObject* leaf : curviflow::LeavesOf(data))
  {
    std::vector<int> d(3, -1);
    if (auto* g = vtkStructuredGrid::SafeDownCast(leaf))
      g->GetDimensions(d.data());
    dims.push_back(d);
  }
  return dims;
}

/// The grid dimensions of each dataset of @p path, from its header (.vts, .pvts) or its data
/// (.vtm), errors collected, not printed; false when they cannot be had.
bool FileDatasetDimensions(const std::string& path, std::vector<std::vector<int>>& dims)
{
  std::string messages;
  const vtkSmartPointer<vtkCallbackCommand> quiet = MessageCollector(messages);
  const std::string ext = curviflow::LowerExtension(path);
  if (!vtksys::SystemTools::FileExists(path, true) ||
    (ext != ".vts" && ext != ".pvts" && ext != ".vtm"))
  {
    return false;
  }
  vtkSmartPointer<vtkAlgorithm> reader = ext == ".vts" ? XMLReader<vtkXMLStructuredGridReader>(path)
    : ext == ".pvts" ? XMLReader<vtkXMLPStructuredGridReader>(path)
                     : XMLReader<vtkXMLMultiBlockDataReader>(path);
  reader->AddObserver(vtkCommand::ErrorEvent, quiet);
  reader->AddObserver(vtkCommand::WarningEvent, quiet);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  vtkXMLReader::SafeDownCast(reader)->SetParserErrorObserver(quiet);
  if (ext == ".vtm")
  {
    if (!reader->GetExecutive()->Update() || reader->GetErrorCode() != 0)
    {
      return false;
    }
    dims = DatasetDimensions(reader->GetOutputDataObject(0));
    return true;
  }
  vtkInformation* info = reader->GetOutputInformation(0);
  if (!reader->GetExecutive()->UpdateInformation() || reader->GetErrorCode() != 0 ||
    !info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return false;
  }
  int e[6];
  info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), e);
  dims = { { e[1] - e[0] + 1, e[3] - e[2] + 1, e[5] - e[4] + 1 } };
  return true;
}

std::string DimensionsText(const std::vector<int>& d)
{
  return d[0] < 0
    ? std::string("not a structured grid")
    : std::to_string(d[0]) + " x " + std::to_string(d[1]) + " x " + std::to_string(d[2]) + " nodes";
}
} // namespace

vtkCurviFlowReader::vtkCurviFlowReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkCurviFlowReader::~vtkCurviFlowReader() = default;

void vtkCurviFlowReader::SetBlocks(const std::vector<int>& blocks)
{
  if (blocks != this->Blocks)
  {
    this->Blocks = blocks;
    this->Modified();
  }
}

bool vtkCurviFlowReader::SetBlockList(const std::string& text)
{
  std::vector<int> blocks;
  std::stringstream in(text);
  std::string item;
  while (text != "all" && std::getline(in, item, ','))
  {
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || v < 0 || v > 1000000)
    {
      return false;
    }
    blocks.push_back(int(v));
  }
  this->SetBlocks(blocks);
  return true;
}

int vtkCurviFlowReader::Fail(const std::string& error)
{
  this->LastError = this->StepContext.empty() ? error : this->StepContext + ": " + error;
  vtkErrorMacro(<< this->LastError);
  return 0;
}

vtkSmartPointer<vtkDataObject> vtkCurviFlowReader::ReadFile(
  const std::string& path, const std::string& qPath)
{
  const std::string missing = !vtksys::SystemTools::FileExists(path, true) ? path
    : !qPath.empty() && !vtksys::SystemTools::FileExists(qPath, true)      ? qPath
                                                                           : std::string();
  if (path.empty() || !missing.empty())
  {
    this->Fail("no such file: " + missing);
    return nullptr;
  }
  const std::string ext = curviflow::LowerExtension(path);
  if (qPath.empty() && ext != ".vts" && ext != ".pvts" && ext != ".vtm" && ext != ".cgns")
  {
    this->Fail("unknown data file type '" + ext +
      "' (.vts, .pvts, .vtm, .cgns, a .pvd series; PLOT3D: a grid file with its solution file, "
      "QFileName; curviflow-render: --xyz and --q)");
    return nullptr;
  }
  vtkSmartPointer<vtkAlgorithm> reader;
  if (!qPath.empty())
  {
    auto r = vtkSmartPointer<vtkMultiBlockPLOT3DReader>::New();
    r->SetXYZFileName(path.c_str());
    r->SetQFileName(qPath.c_str());
    r->AutoDetectFormatOn();
    r->SetVectorFunctionNumber(200); // velocity = momentum / density
    reader = r;
  }
  else if (ext == ".vts")
    reader = XMLReader<vtkXMLStructuredGridReader>(path);
  else if (ext == ".pvts")
    reader = XMLReader<vtkXMLPStructuredGridReader>(path);
  else if (ext == ".vtm")
    reader = XMLReader<vtkXMLMultiBlockDataReader>(path);
  else
  {
    auto r = vtkSmartPointer<vtkCGNSReader>::New();
    r->SetFileName(path.c_str());
    r->UpdateInformation();
    r->EnableAllBases();
    r->EnableAllPointArrays();
    r->EnableAllCellArrays();
    reader = r;
  }
  std::string messages; // the reader's own errors, reported in ours
  const vtkSmartPointer<vtkCallbackCommand> collect = MessageCollector(messages);
  reader->AddObserver(vtkCommand::ErrorEvent, collect);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, collect);
  if (auto* xml = vtkXMLReader::SafeDownCast(reader))
  {
    xml->SetParserErrorObserver(collect); // the XML parser's message comes first
  }
  std::string error;
  if (!curviflow::ReadableSizes(reader, messages, path, qPath, error))
  {
    this->Fail(error);
    return nullptr;
  }
  bool updated = false;
  try
  {
    updated = reader->GetExecutive()->Update() != 0;
  }
  catch (const std::bad_alloc&)
  {
    messages += "out of memory";
  }
  vtkDataObject* data = reader->GetOutputDataObject(0);
  if (!updated || !data || reader->GetErrorCode() != 0)
  {
    this->Fail("cannot read " + path + (messages.empty() ? std::string() : " (" + messages + ")"));
    return nullptr;
  }
  return data;
}

int vtkCurviFlowReader::CollectBlocks(
  vtkDataObject* data, const std::string& path, vtkMultiBlockDataSet* output)
{
  const std::vector<vtkDataObject*> leaves = curviflow::LeavesOf(data);
  std::vector<int> keep = this->Blocks;
  if (keep.empty())
  {
    for (int b = 0; b < int(leaves.size()); ++b)
      keep.push_back(b);
  }
  for (const int b : keep)
  {
    if (b < 0 || b >= int(leaves.size()))
    {
      return this->Fail("block " + std::to_string(b) + " does not exist (" + path + " has " +
        std::to_string(leaves.size()) + ")");
    }
    std::string why = BlockProblem(leaves[b], b, path);
    vtkSmartPointer<vtkStructuredGrid> g = why.empty()
      ? WithVelocity(vtkStructuredGrid::SafeDownCast(leaves[b]), this->VectorsName, why)
      : nullptr;
    if (!g)
    {
      return this->Fail(why.rfind("block ", 0) == 0
          ? why
          : "block " + std::to_string(b) + " of " + path + ": " + why);
    }
    output->SetBlock(output->GetNumberOfBlocks(), g);
  }
  if (output->GetNumberOfBlocks() == 0)
  {
    return this->Fail(path + " holds no structured grid");
  }
  return 1;
}

int vtkCurviFlowReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->LastError.clear();
  this->Series.clear();
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  const std::string ext = curviflow::LowerExtension(this->FileName);
  if (ext == ".p3d" || (ext == ".cgns" && this->QFileName.empty()) ||
    (!this->QFileName.empty() && !this->MoreQFileNames.empty()))
  {
    return this->TimeReaderInformation(outInfo);
  }
  this->TimeReader = nullptr;
  if (curviflow::LowerExtension(this->FileName) != ".pvd")
  {
    return 1;
  }
  const std::string error = this->ParseSeries();
  if (!error.empty())
  {
    this->Series.clear();
    return this->Fail(error);
  }
  const std::vector<double> times = this->GetTimeSteps();
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), int(times.size()));
  const double range[2] = { times.front(), times.back() };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  return 1;
}

int vtkCurviFlowReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->LastError.clear();
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  if (!output)
  {
    return this->Fail("no output multi-block data set");
  }
  if (curviflow::LowerExtension(this->FileName) == ".pvd")
  {
    if (this->Series.empty())
    {
      return this->Fail("the series " + this->FileName + " has no readable time step");
    }
    const double t = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
      ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
      : this->Series.front().Time;
    const int index = this->SeriesIndex(t);
    if (!this->ReadSeriesStep(index, output))
    {
      output->Initialize();
      return 0;
    }
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), this->Series[index].Time);
    return 1;
  }
  if (this->TimeReader)
  {
    return this->ReadTimeReaderStep(
      outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
        ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
        : (this->Series.empty() ? 0.0 : this->Series.front().Time),
      output);
  }
  const vtkSmartPointer<vtkDataObject> data = this->ReadFile(this->FileName, this->QFileName);
  return data ? this->CollectBlocks(data, this->FileName, output) : 0;
}

namespace
{
/// PLOT3D's velocity, momentum / density, as "Velocity" on every leaf that has neither it nor
/// another choice (a .p3d without function 200).
void AddPlot3DVelocity(vtkDataObject* data)
{
  for (vtkDataObject* leaf : curviflow::LeavesOf(data))
  {
    auto* ds = vtkDataSet::SafeDownCast(leaf);
    vtkPointData* pd = ds ? ds->GetPointData() : nullptr;
    vtkDataArray* m = pd ? pd->GetArray("Momentum") : nullptr;
    vtkDataArray* rho = pd ? pd->GetArray("Density") : nullptr;
    if (!m || !rho || pd->GetArray("Velocity") || m->GetNumberOfComponents() != 3)
      continue;
    vtkNew<vtkFloatArray> v;
    v->SetName("Velocity");
    v->SetNumberOfComponents(3);
    v->SetNumberOfTuples(m->GetNumberOfTuples());
    for (vtkIdType i = 0; i < m->GetNumberOfTuples(); ++i)
      for (int c = 0; c < 3; ++c)
        v->SetComponent(i, c, m->GetComponent(i, c) / rho->GetComponent(i, 0));
    pd->AddArray(v);
  }
}
}

vtkSmartPointer<vtkAlgorithm> vtkCurviFlowReader::NewTimeReader()
{
  std::vector<std::string> files{ this->FileName };
  const bool qSeries = !this->QFileName.empty();
  if (qSeries)
  {
    files.push_back(this->QFileName);
    files.insert(files.end(), this->MoreQFileNames.begin(), this->MoreQFileNames.end());
  }
  for (const std::string& f : files)
  {
    if (!vtksys::SystemTools::FileExists(f, true))
    {
      this->Fail("no such file: " + f);
      return nullptr;
    }
  }
  if (qSeries)
  {
    auto r = vtkSmartPointer<vtkMultiBlockPLOT3DReader>::New();
    r->SetXYZFileName(this->FileName.c_str());
    for (std::size_t k = 1; k < files.size(); ++k)
      r->AddFileName(files[k].c_str());
    r->AutoDetectFormatOn();
    r->SetVectorFunctionNumber(200); // velocity = momentum / density
    return r;
  }
  if (curviflow::LowerExtension(this->FileName) == ".p3d")
  {
    // (The full path: vtkPlot3DMetaReader finds no grid for a bare relative file name.)
    auto meta = vtkSmartPointer<vtkPlot3DMetaReader>::New();
    meta->SetFileName(vtksys::SystemTools::CollapseFullPath(this->FileName).c_str());
    return meta;
  }
  auto cgns = vtkSmartPointer<vtkCGNSReader>::New();
  cgns->SetFileName(this->FileName.c_str());
  return cgns;
}

int vtkCurviFlowReader::TimeReaderInformation(vtkInformation* outInfo)
{
  this->TimeReader = nullptr;
  const vtkSmartPointer<vtkAlgorithm> reader = this->NewTimeReader();
  if (!reader)
    return 0;
  const bool cgns = reader->IsA("vtkCGNSReader") != 0;
  const bool qSeries = reader->IsA("vtkMultiBlockPLOT3DReader") != 0;
  std::string messages, error; // (the sizes a .p3d's files or the CGNS zones ask for, first)
  if (!qSeries && !curviflow::ReadableSizes(reader, messages, this->FileName, "", error))
    return this->Fail(error);
  const vtkSmartPointer<vtkCallbackCommand> collect = MessageCollector(messages);
  reader->AddObserver(vtkCommand::ErrorEvent, collect);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, collect);
  if (!reader->GetExecutive()->UpdateInformation() || !messages.empty())
    return this->Fail(std::string("cannot read the ") +
      (qSeries   ? "PLOT3D Q-file series on "
          : cgns ? "CGNS file "
                 : "PLOT3D meta file ") +
      this->FileName + (messages.empty() ? std::string() : " (" + messages + ")"));
  vtkInformation* info = reader->GetOutputInformation(0);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  const int n = info->Has(SDDP::TIME_STEPS()) ? info->Length(SDDP::TIME_STEPS()) : 0;
  if (cgns && n < 2)
    return 1; // (a steady CGNS file: read whole in RequestData)
  const double* t = n > 0 ? info->Get(SDDP::TIME_STEPS()) : nullptr;
  if (cgns)
  {
    auto* r = vtkCGNSReader::SafeDownCast(reader);
    r->EnableAllBases();
    r->EnableAllPointArrays();
    r->EnableAllCellArrays();
  }
  this->TimeReader = reader;
  for (int k = 0; k < n; ++k)
  {
    const int q = qSeries ? std::min(k, this->GetNumberOfQFileNames()) : -1;
    this->Series.push_back(
      { t[k], q < 0 ? this->FileName : (q == 0 ? this->QFileName : this->MoreQFileNames[q - 1]) });
  }
  if (n > 0)
  {
    outInfo->Set(SDDP::TIME_STEPS(), t, n);
    const double range[2] = { t[0], t[n - 1] };
    outInfo->Set(SDDP::TIME_RANGE(), range, 2);
  }
  return 1;
}

int vtkCurviFlowReader::CanReadFile(const char* name)
{
  return name && curviflow::IsReadableFileType(name) ? 1 : 0;
}

void vtkCurviFlowReader::AddQFileName(const char* name)
{
  this->MoreQFileNames.emplace_back(name ? name : "");
  this->Modified();
}

void vtkCurviFlowReader::RemoveAllQFileNames()
{
  if (!this->MoreQFileNames.empty())
    this->Modified();
  this->MoreQFileNames.clear();
}

const char* vtkCurviFlowReader::GetQFileName(int index) const
{
  return index >= 0 && index < this->GetNumberOfQFileNames() ? this->MoreQFileNames[index].c_str()
                                                             : nullptr;
}

int vtkCurviFlowReader::ReadTimeReaderStep(double t, vtkMultiBlockDataSet* output)
{
  const int index = this->Series.empty() ? -1 : this->SeriesIndex(t);
  const double time = index < 0 ? t : this->Series[index].Time;
  std::string messages;
  const vtkSmartPointer<vtkCallbackCommand> collect = MessageCollector(messages);
  this->TimeReader->AddObserver(vtkCommand::ErrorEvent, collect);
  this->TimeReader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, collect);
  const bool ok = this->TimeReader->UpdateTimeStep(time) != 0 && messages.empty();
  this->TimeReader->RemoveObserver(collect);
  this->TimeReader->GetExecutive()->RemoveObserver(collect);
  this->StepContext = index < 0 ? std::string()
                                : "step " + std::to_string(index) + " (t = " + TimeText(time) +
      ", " + this->Series[index].File + ")";
  int result = 0;
  if (!ok)
    this->Fail("cannot read" + (messages.empty() ? std::string() : " (" + messages + ")"));
  else
  {
    vtkSmartPointer<vtkDataObject> data =
      curviflow::OwnCopy(this->TimeReader->GetOutputDataObject(0));
    AddPlot3DVelocity(data);
    result = this->CollectBlocks(data, this->FileName, output);
  }
  this->StepContext.clear();
  if (result && index >= 0)
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), time);
  return result;
}

std::vector<double> vtkCurviFlowReader::GetTimeSteps()
{
  std::vector<double> times;
  for (const SeriesStep& step : this->Series)
    times.push_back(step.Time);
  return times;
}

std::string vtkCurviFlowReader::ParseSeries()
{
  const std::string& path = this->FileName;
  if (!this->QFileName.empty())
  {
    return "a .pvd series takes no QFileName (" + this->QFileName + ")";
  }
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    return "no such file: " + path;
  }
  if (vtksys::SystemTools::FileLength(path) == 0)
  {
    return "the series " + path + " is empty";
  }
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(path.c_str());
  std::string parserError;
  parser->AddObserver(vtkCommand::ErrorEvent, MessageCollector(parserError));
  if (!parser->Parse())
  {
    return "the series " + path + " is not well-formed XML" +
      (parserError.empty() ? std::string() : ": " + parserError);
  }
  vtkXMLDataElement* root = parser->GetRootElement();
  const char* type = root ? root->GetAttribute("type") : nullptr;
  vtkXMLDataElement* collection = root ? root->FindNestedElementWithName("Collection") : nullptr;
  if (!root || std::string(root->GetName()) != "VTKFile" || !type ||
    std::string(type) != "Collection" || !collection)
  {
    return "the series " + path +
      " is not a ParaView collection (<VTKFile type=\"Collection\"><Collection>...)";
  }
  const std::string folder =
    vtksys::SystemTools::GetFilenamePath(vtksys::SystemTools::CollapseFullPath(path));
  for (int e = 0; e < collection->GetNumberOfNestedElements(); ++e)
  {
    vtkXMLDataElement* entry = collection->GetNestedElement(e);
    if (std::string(entry->GetName()) != "DataSet")
    {
      continue;
    }
    const int index = int(this->Series.size());
    const char* file = entry->GetAttribute("file");
    const std::string which = "DataSet entry " + std::to_string(index) + " of " + path;
    double t = 0.0;
    if (!file || !*file)
    {
      return which + " has no file attribute";
    }
    if (!ParseTime(entry->GetAttribute("timestep"), t))
    {
      const char* text = entry->GetAttribute("timestep");
      return which + " (file " + file + ") has no finite timestep" +
        (text ? std::string(" ('") + text + "')" : std::string());
    }
    const std::string absolute = vtksys::SystemTools::FileIsFullPath(file)
      ? std::string(file)
      : vtksys::SystemTools::CollapseFullPath(file, folder);
    if (index > 0 && !(t > this->Series.back().Time))
    {
      const char* part = entry->GetAttribute("part");
      return "the times of " + path + " are not strictly increasing: step " +
        std::to_string(index - 1) + " (t = " + TimeText(this->Series.back().Time) + ", file " +
        this->Series.back().File + ") and step " + std::to_string(index) + " (t = " + TimeText(t) +
        ", file " + absolute + ")" +
        (part && std::string(part) != "0" ? " (several parts per time step are not supported)"
                                          : "");
    }
    this->Series.push_back({ t, absolute });
  }
  return this->Series.empty() ? "the series " + path + " has no DataSet entry" : std::string();
}

int vtkCurviFlowReader::SeriesIndex(double t) const
{
  double spacing = 0.0;
  for (std::size_t k = 1; k < this->Series.size(); ++k)
  {
    const double d = this->Series[k].Time - this->Series[k - 1].Time;
    spacing = k == 1 ? d : std::min(spacing, d);
  }
  const double tolerance = 1e-6 * spacing;
  int index = 0;
  for (std::size_t k = 1; k < this->Series.size(); ++k)
  {
    if (this->Series[k].Time <= t + tolerance)
    {
      index = int(k);
    }
  }
  return index;
}

std::string vtkCurviFlowReader::CompareWithStepZero(vtkDataObject* data, int index)
{
  const std::vector<std::vector<int>> dims = DatasetDimensions(data);
  const std::string& zero = this->Series.front().File;
  const std::string key = zero + "@" + std::to_string(vtksys::SystemTools::ModifiedTime(zero)) +
    "#" + std::to_string(vtksys::SystemTools::FileLength(zero));
  if (index == 0)
  {
    this->StepZeroDimensions = dims;
    this->StepZeroKey = key;
    return std::string();
  }
  if (this->StepZeroKey != key)
  {
    this->StepZeroKey.clear();
    this->StepZeroDimensions.clear();
    if (!FileDatasetDimensions(zero, this->StepZeroDimensions))
    {
      return std::string(); // step 0 unreadable: nothing to compare with
    }
    this->StepZeroKey = key;
  }
  const std::vector<std::vector<int>>& ref = this->StepZeroDimensions;
  if (dims.size() != ref.size())
  {
    return std::to_string(dims.size()) + " datasets, but step 0 (" + zero + ") has " +
      std::to_string(ref.size());
  }
  for (std::size_t b = 0; b < dims.size(); ++b)
  {
    if (dims[b] != ref[b])
    {
      return "dataset " + std::to_string(b) + " is " + DimensionsText(dims[b]) +
        ", but step 0's (" + zero + ") is " + DimensionsText(ref[b]);
    }
  }
  return std::string();
}

int vtkCurviFlowReader::ReadSeriesStep(int index, vtkMultiBlockDataSet* output)
{
  const SeriesStep& step = this->Series[index];
  this->StepContext =
    "step " + std::to_string(index) + " (t = " + TimeText(step.Time) + ", file " + step.File + ")";
  int ok = 0;
  if (curviflow::LowerExtension(step.File) == ".pvd")
  {
    this->Fail("a step of a series cannot be a series (.pvd)");
  }
  else if (const vtkSmartPointer<vtkDataObject> data = this->ReadFile(step.File, std::string()))
  {
    const std::string differs = this->CompareWithStepZero(data, index);
    ok = differs.empty() ? this->CollectBlocks(data, step.File, output) : this->Fail(differs);
  }
  this->StepContext.clear();
  return ok;
}

void vtkCurviFlowReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "QFileName: " << this->QFileName << "\n";
  os << indent << "MoreQFileNames: " << this->MoreQFileNames.size() << "\n";
  os << indent << "VectorsName: " << this->VectorsName << "\n";
  os << indent << "Blocks:";
  for (const int b : this->Blocks)
    os << " " << b;
  os << (this->Blocks.empty() ? " (all)\n" : "\n");
  os << indent << "LastError: " << this->LastError << "\n";
  os << indent << "NumberOfTimeSteps: " << this->Series.size() << "\n";
  os << indent << "TimeSteps:";
  for (const SeriesStep& step : this->Series)
    os << " " << step.Time;
  os << "\n";
  os << indent << "TimeReader (.p3d, unsteady .cgns): " << this->TimeReader.GetPointer() << "\n";
}
