// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowReadGuard.h"

#include "CurviFlowPlot3DHeader.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLPStructuredGridReader.h"
#include "vtkXMLStructuredGridReader.h"

#include "vtk_cgns.h"
#include VTK_CGNS(cgnslib.h)
#include VTK_CGNS(cgns_io.h)

#include <vtksys/SystemInformation.hxx>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <utility>
#include <vector>

namespace curviflow
{
namespace
{
/// The memory a node takes while it is read: VTK's points (and a PLOT3D solution's five
/// values), the velocity, CurviFlow's own copy of the points.
constexpr double ReadBytesPerNode = 64.0;

std::string Bytes(double b)
{
  std::ostringstream s;
  s.precision(3);
  s << b / (1024.0 * 1024.0 * 1024.0) << " GiB";
  return s.str();
}

/// The nodes of the whole extent in the header of .vts or .pvts @p path (its reader's
/// RequestInformation, which reads no data); 0 when the header cannot be read (the read
/// itself then says why).
double HeaderNodes(const std::string& path)
{
  vtkSmartPointer<vtkXMLReader> r;
  if (LowerExtension(path) == ".pvts")
    r = vtkSmartPointer<vtkXMLPStructuredGridReader>::New();
  else
    r = vtkSmartPointer<vtkXMLStructuredGridReader>::New();
  vtkNew<vtkCallbackCommand> quiet; // (the read that follows reports the file's errors)
  r->AddObserver(vtkCommand::ErrorEvent, quiet);
  r->AddObserver(vtkCommand::WarningEvent, quiet);
  r->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  r->SetParserErrorObserver(quiet);
  r->SetFileName(path.c_str());
  vtkInformation* info =
    r->GetExecutive()->UpdateInformation() ? r->GetExecutive()->GetOutputInformation(0) : nullptr;
  if (!info || !info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    return 0.0;
  int e[6];
  info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), e);
  double nodes = 1.0;
  for (int a = 0; a < 3; ++a)
    nodes *= e[2 * a + 1] >= e[2 * a] ? double(e[2 * a + 1]) - double(e[2 * a]) + 1.0 : 0.0;
  return nodes;
}

/// The .vts and .pvts files that .vtm @p path lists (relative to its folder).
std::vector<std::string> ListedGrids(const std::string& path)
{
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string dir = vtksys::SystemTools::GetFilenamePath(path);
  static const std::regex file("file=\"([^\"]+)\"");
  std::vector<std::string> grids;
  for (auto m = std::sregex_iterator(text.begin(), text.end(), file); m != std::sregex_iterator();
       ++m)
  {
    std::string f = (*m)[1];
    if (LowerExtension(f) != ".vts" && LowerExtension(f) != ".pvts")
      continue;
    grids.push_back(vtksys::SystemTools::FileIsFullPath(f) ? f : dir + "/" + f);
  }
  return grids;
}

/// False (with @p error) when the grids of XML file @p path ask for more than the memory.
bool XMLFitsMemory(const std::string& path, std::string& error)
{
  const bool listed = LowerExtension(path) == ".vtm";
  double nodes = 0.0;
  for (const std::string& grid : listed ? ListedGrids(path) : std::vector<std::string>{ path })
    nodes += HeaderNodes(grid);
  const double memory = MachineMemoryBytes();
  if (nodes * ReadBytesPerNode <= memory)
    return true;
  std::ostringstream s;
  s << path << (listed ? ": its blocks' headers ask for " : ": its header asks for ") << nodes
    << " nodes, which need " << Bytes(nodes * ReadBytesPerNode)
    << " of memory to read, more than this machine's " << Bytes(memory)
    << " (a damaged header, or a grid for a larger machine)";
  error = s.str();
  return false;
}

/// The PLOT3D files (grids, then solutions) that meta file @p path lists (relative to its
/// folder), each once.
std::vector<std::pair<std::string, bool>> ListedPlot3DFiles(const std::string& path)
{
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string dir = vtksys::SystemTools::GetFilenamePath(path);
  static const std::regex file("\"(xyz|q)\"\\s*:\\s*\"([^\"]+)\"");
  std::vector<std::pair<std::string, bool>> files;
  for (auto m = std::sregex_iterator(text.begin(), text.end(), file); m != std::sregex_iterator();
       ++m)
  {
    const std::string f = (*m)[2];
    const std::pair<std::string, bool> listed(
      vtksys::SystemTools::FileIsFullPath(f) || dir.empty() ? f : dir + "/" + f, (*m)[1] == "q");
    if (std::find(files.begin(), files.end(), listed) == files.end())
      files.push_back(listed);
  }
  return files;
}

/// False (with @p error) when a file that PLOT3D meta file @p path lists has a header that no
/// layout fits or that asks for more than the memory.
bool Plot3DMetaReadable(const std::string& path, std::string& error)
{
  const double memory = MachineMemoryBytes();
  for (const auto& listed : ListedPlot3DFiles(path))
  {
    const std::string why = ExplainPlot3DFile(listed.first, listed.second);
    if (!why.empty())
      error = path + ": " + why;
    if (!why.empty() ||
      !Plot3DFitsMemory(listed.first, listed.second, ReadBytesPerNode, memory, error))
      return false;
  }
  return true;
}

/**
 * False (with @p error) when CGNS file @p path cannot be opened (VTK 9.2's reader ends the
 * process then: cgio_error_exit), or when its zones ask for more nodes than the memory holds
 * or for sizes below 1 (a damaged file), read from the zones' headers (cg_zone_read: no data).
 */
bool CGNSFitsMemory(const std::string& path, std::string& error)
{
  int io = 0;
  if (cgio_open_file(path.c_str(), CGIO_MODE_READ, CGIO_FILE_NONE, &io) != CG_OK)
  {
    char why[CGIO_MAX_ERROR_LENGTH + 1] = "";
    cgio_error_message(why);
    error = "cannot open the CGNS file " + path + " (" + why + "): it is damaged or not CGNS";
    return false;
  }
  cgio_close_file(io);
  int fn = 0;
  if (cg_open(path.c_str(), CG_MODE_READ, &fn) != CG_OK)
    return true; // (the mid-level library is stricter than VTK's reader: VTK's says why)
  double nodes = 0.0;
  std::ostringstream largest, bad;
  double most = 0.0;
  int bases = 0;
  cg_nbases(fn, &bases);
  for (int b = 1; b <= bases; ++b)
  {
    char base[33] = "", zone[33] = "";
    int cellDim = 0, physDim = 0, zones = 0;
    if (cg_base_read(fn, b, base, &cellDim, &physDim) != CG_OK || cg_nzones(fn, b, &zones) != CG_OK)
      continue;
    for (int z = 1; z <= zones; ++z)
    {
      cgsize_t size[9] = { 0 };
      CGNS_ENUMT(ZoneType_t) type = CGNS_ENUMV(ZoneTypeNull);
      if (cg_zone_read(fn, b, z, zone, size) != CG_OK || cg_zone_type(fn, b, z, &type) != CG_OK)
        continue;
      const int axes = type == CGNS_ENUMV(Structured) ? std::min(std::max(cellDim, 1), 3) : 1;
      double n = 1.0;
      for (int a = 0; a < axes; ++a)
      {
        n *= static_cast<double>(size[a]);
        if (size[a] <= 0 && bad.str().empty())
          bad << "zone '" << zone << "' of base '" << base << "' has " << size[a]
              << " nodes along axis " << a;
      }
      nodes += std::max(n, 0.0);
      if (n > most)
      {
        most = n;
        largest.str("");
        largest << "zone '" << zone << "' of base '" << base << "': ";
        for (int a = 0; a < axes; ++a)
          largest << (a ? " x " : "") << size[a];
      }
    }
  }
  cg_close(fn);
  const double memory = MachineMemoryBytes();
  if (bad.str().empty() && nodes * ReadBytesPerNode <= memory)
    return true;
  std::ostringstream s;
  s << path << ": ";
  if (!bad.str().empty())
    s << "the CGNS file is damaged: its " << bad.str();
  else
    s << "its zones ask for " << nodes << " nodes (the largest, " << largest.str()
      << "), which need " << Bytes(nodes * ReadBytesPerNode) << " of memory to read, more than "
      << "this machine's " << Bytes(memory) << " (a damaged file, or a grid for a larger machine)";
  error = s.str();
  return false;
}

bool Plot3DReadable(vtkAlgorithm* reader, const std::string& messages, const std::string& xyz,
  const std::string& q, std::string& error)
{
  const double memory = MachineMemoryBytes();
  if (!Plot3DFitsMemory(xyz, false, ReadBytesPerNode, memory, error) ||
    !Plot3DFitsMemory(q, true, ReadBytesPerNode, memory, error))
    return false;
  // (Our own check first: VTK's detection reports through error events, which a process that
  // turned VTK's warning display off never gets, and reads on after it fails.)
  std::string why = ExplainPlot3DFile(xyz, false);
  if (why.empty())
    why = ExplainPlot3DFile(q, true);
  // (VTK's layout detection reads every file as binary: an ASCII one as garbage sizes.)
  for (const std::string& file : { xyz, q })
  {
    if (!why.empty())
      break;
    double size = 0.0;
    const std::vector<Plot3DLayout> layouts = Plot3DFileLayouts(file, size);
    if (!layouts.empty() && layouts.front().Ascii)
      why = file +
        " is an ASCII PLOT3D file, which the reader's layout detection (VTK 9.1's, "
        "for binary files) cannot read: convert it to binary PLOT3D or to .vts";
  }
  if (why.empty() && reader->GetExecutive()->UpdateInformation() && messages.empty())
    return true;
  error = (why.empty() ? "cannot read " + xyz : why) +
    (messages.empty() ? std::string() : " (" + messages + ")");
  return false;
}
} // namespace

double MachineMemoryBytes()
{
  vtksys::SystemInformation machine;
  return static_cast<double>(machine.GetHostMemoryTotal()) * 1024.0; // (KiB)
}

bool ReadableSizes(vtkAlgorithm* reader, const std::string& messages, const std::string& path,
  const std::string& q, std::string& error)
{
  if (!q.empty())
    return Plot3DReadable(reader, messages, path, q, error);
  const std::string ext = LowerExtension(path);
  if (ext == ".p3d")
    return Plot3DMetaReadable(path, error);
  if (ext == ".cgns")
    return CGNSFitsMemory(path, error);
  return (ext != ".vts" && ext != ".pvts" && ext != ".vtm") || XMLFitsMemory(path, error);
}

bool IsReadableFileType(const std::string& path)
{
  const std::string ext = LowerExtension(path);
  for (const char* known : { ".vts", ".pvts", ".vtm", ".cgns", ".pvd", ".p3d", ".xyz", ".q" })
    if (ext == known)
      return true;
  return IsPlot3DFile(path);
}

std::string LowerExtension(const std::string& path)
{
  return vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(path));
}

} // namespace curviflow
