// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowPlot3DHeader.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace curviflow
{
namespace
{
/// The most grids a multi-grid header may count (more: not a PLOT3D header).
constexpr long long MaximumGrids = 100000;
/// The most nodes along an axis (PLOT3D stores them as 32-bit integers).
constexpr long long MaximumNodes = 2147483647LL;
/// The bytes of a file read for its header (a multi-grid header of MaximumGrids 3D grids).
constexpr std::size_t HeaderRead = 12 * MaximumGrids + 64;
/// The fewest bytes of an ASCII value ("0" and a separator).
constexpr double AsciiValueBytes = 2.0;

/// 32-bit integers of a binary header in one byte order.
struct Cursor
{
  const std::string& Bytes;
  bool Big;
  std::size_t Pos = 0;
  bool Int(long long& v)
  {
    if (this->Pos + 4 > this->Bytes.size())
      return false;
    std::uint32_t raw = 0;
    for (int b = 0; b < 4; ++b)
    {
      const auto byte = static_cast<std::uint32_t>(
        static_cast<unsigned char>(this->Bytes[this->Pos + (this->Big ? b : 3 - b)]));
      raw = (raw << 8) | byte;
    }
    v = static_cast<std::int32_t>(raw);
    this->Pos += 4;
    return true;
  }
  /// A Fortran record marker that must hold @p expected.
  bool Marker(long long expected)
  {
    long long m = 0;
    return this->Int(m) && m == expected;
  }
};

bool ReadGrids(Cursor& c, long long grids, int dims, bool counts, Plot3DLayout& l)
{
  const long long ints = grids * dims;
  if (counts && !c.Marker(4 * ints))
    return false;
  for (long long g = 0; g < grids; ++g)
  {
    std::array<long long, 3> n = { 1, 1, 1 };
    for (int a = 0; a < dims; ++a)
    {
      if (!c.Int(n[a]) || n[a] < 1 || n[a] > MaximumNodes)
        return false;
    }
    l.Grids.push_back(n);
  }
  return !counts || c.Marker(4 * ints);
}

bool ReadBinary(const std::string& bytes, Plot3DLayout& l)
{
  Cursor c{ bytes, l.BigEndian };
  long long grids = 1;
  if (l.MultiGrid)
  {
    if ((l.ByteCounts && !c.Marker(4)) || !c.Int(grids) || grids < 1 || grids > MaximumGrids ||
      (l.ByteCounts && !c.Marker(4)))
      return false;
  }
  if (!ReadGrids(c, grids, l.Dimensions, l.ByteCounts, l))
    return false;
  l.HeaderBytes = static_cast<double>(c.Pos);
  return true;
}

/// True when the first bytes of @p bytes read as ASCII numbers.
bool LooksAscii(const std::string& bytes)
{
  const std::size_t n = std::min<std::size_t>(bytes.size(), 256);
  for (std::size_t i = 0; i < n; ++i)
  {
    const char ch = bytes[i];
    if (!std::isdigit(static_cast<unsigned char>(ch)) &&
      !std::isspace(static_cast<unsigned char>(ch)) &&
      std::string("+-.eEdD").find(ch) == std::string::npos)
      return false;
  }
  return n > 0;
}

bool ReadAscii(const std::string& bytes, Plot3DLayout& l)
{
  const char* start = bytes.c_str();
  const char* at = start;
  auto next = [&](long long& v)
  {
    char* end = nullptr;
    v = std::strtoll(at, &end, 10);
    const bool ok = end != at && (*end == '\0' || std::isspace(static_cast<unsigned char>(*end)));
    at = end;
    return ok;
  };
  long long grids = 1;
  if (l.MultiGrid && (!next(grids) || grids < 1 || grids > MaximumGrids))
    return false;
  for (long long g = 0; g < grids; ++g)
  {
    std::array<long long, 3> n = { 1, 1, 1 };
    for (int a = 0; a < l.Dimensions; ++a)
    {
      if (!next(n[a]) || n[a] < 1 || n[a] > MaximumNodes)
        return false;
    }
    l.Grids.push_back(n);
  }
  l.HeaderBytes = static_cast<double>(at - start);
  return true;
}

std::string Bytes(double b)
{
  std::ostringstream s;
  if (b < 1e12)
    s << static_cast<long long>(b) << " bytes";
  else
    s << std::scientific << std::setprecision(3) << b << " bytes";
  return s.str();
}
} // namespace

double Plot3DLayout::Nodes() const
{
  double nodes = 0.0;
  for (const auto& n : this->Grids)
    nodes += static_cast<double>(n[0]) * static_cast<double>(n[1]) * static_cast<double>(n[2]);
  return nodes;
}

double Plot3DLayout::MinimumBytes(bool solution) const
{
  const double perValue = this->Ascii ? AsciiValueBytes : 4.0;
  const double records = this->ByteCounts ? 8.0 : 0.0;
  const double values = solution ? this->Dimensions + 2.0 : this->Dimensions;
  double bytes = this->HeaderBytes;
  for (const auto& n : this->Grids)
  {
    const double nodes =
      static_cast<double>(n[0]) * static_cast<double>(n[1]) * static_cast<double>(n[2]);
    bytes += records + values * nodes * perValue;
    if (solution)
      bytes += records + 4.0 * perValue; // (the free stream: Mach, alpha, Re, time)
  }
  return bytes;
}

double Plot3DLayout::ExactBytes(int precision, bool blanking) const
{
  const double records = this->ByteCounts ? 8.0 : 0.0;
  double bytes = this->HeaderBytes;
  for (const auto& n : this->Grids)
  {
    const double nodes =
      static_cast<double>(n[0]) * static_cast<double>(n[1]) * static_cast<double>(n[2]);
    bytes += records + nodes * (this->Dimensions * precision + (blanking ? 4.0 : 0.0));
  }
  return bytes;
}

bool Plot3DLayout::Matches(double size, bool solution) const
{
  if (this->Ascii || solution)
    return this->MinimumBytes(solution) <= size;
  for (int precision : { 4, 8 })
    for (bool blanking : { false, true })
      if (this->ExactBytes(precision, blanking) == size)
        return true;
  return false;
}

std::string Plot3DLayout::Describe() const
{
  std::ostringstream s;
  const auto& n = this->Grids.front();
  const std::string dims = std::to_string(n[0]) + " x " + std::to_string(n[1]) +
    (this->Dimensions == 3 ? " x " + std::to_string(n[2]) : std::string());
  if (this->Grids.size() == 1)
    s << "1 grid of " << dims << " nodes";
  else
    s << this->Grids.size() << " grids, the first of " << dims << " nodes, " << this->Nodes()
      << " in all";
  s << " (" << (this->Ascii ? "ASCII" : this->ByteCounts ? "Fortran records" : "C binary");
  if (!this->Ascii)
    s << ", " << (this->BigEndian ? "big" : "little") << "-endian";
  s << ", " << this->Dimensions << "D)";
  return s.str();
}

std::vector<Plot3DLayout> Plot3DLayouts(const std::string& bytes)
{
  std::vector<Plot3DLayout> layouts;
  const bool ascii = LooksAscii(bytes);
  for (int big = 0; big < (ascii ? 1 : 2); ++big)
    for (int counts = 0; counts < (ascii ? 1 : 2); ++counts)
      for (int multi = 0; multi < 2; ++multi)
        for (int dims : { 3, 2 })
        {
          Plot3DLayout l;
          l.Ascii = ascii;
          l.BigEndian = big != 0;
          l.ByteCounts = counts != 0;
          l.MultiGrid = multi != 0;
          l.Dimensions = dims;
          if (ascii ? ReadAscii(bytes, l) : ReadBinary(bytes, l))
            layouts.push_back(l);
        }
  return layouts;
}

std::vector<Plot3DLayout> Plot3DFileLayouts(const std::string& path, double& size)
{
  size = static_cast<double>(vtksys::SystemTools::FileLength(path));
  std::ifstream in(path, std::ios::binary);
  std::string head(HeaderRead, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return Plot3DLayouts(head);
}

bool IsPlot3DFile(const std::string& path)
{
  double size = 0.0;
  const std::vector<Plot3DLayout> layouts = Plot3DFileLayouts(path, size);
  return std::any_of(layouts.begin(), layouts.end(),
    [size](const Plot3DLayout& l) { return l.Matches(size, false) || l.Matches(size, true); });
}

namespace
{
/// The 32-bit integer at byte @p offset of @p in (false when the file is shorter).
bool IntAt(std::ifstream& in, double offset, bool big, long long& v)
{
  in.clear();
  in.seekg(static_cast<std::streamoff>(offset));
  std::string bytes(4, '\0');
  if (!in.read(&bytes[0], 4))
    return false;
  Cursor c{ bytes, big };
  return c.Int(v);
}

/**
 * Why the Fortran records of binary grid file @p path (of @p size bytes, layout @p l) do not
 * hold its grids at any precision and IBlank whose size matches ("" when they do): each grid's
 * record starts and ends with a marker of its length (VTK 9.1 asserts on a wrong one and
 * aborts the process). Records of 2^31 bytes or more (split by Fortran) are not checked.
 */
std::string GridRecordProblem(const std::string& path, const Plot3DLayout& l, double size)
{
  std::ifstream in(path, std::ios::binary);
  std::string problem;
  for (int precision : { 4, 8 })
    for (bool blanking : { false, true })
    {
      if (l.ExactBytes(precision, blanking) != size)
        continue;
      double offset = l.HeaderBytes;
      std::string here;
      for (std::size_t g = 0; g < l.Grids.size() && here.empty(); ++g)
      {
        const auto& n = l.Grids[g];
        const double length =
          static_cast<double>(n[0]) * n[1] * n[2] * (l.Dimensions * precision + (blanking ? 4 : 0));
        long long lead = 0, trail = 0;
        if (length < 2147483647.0 &&
          (!IntAt(in, offset, l.BigEndian, lead) ||
            !IntAt(in, offset + 4.0 + length, l.BigEndian, trail) || lead != length ||
            trail != length))
          here = "the record of grid " + std::to_string(g) + " is marked " + std::to_string(lead) +
            " and " + std::to_string(trail) + " bytes where its " + l.Describe() + " need " +
            std::to_string(static_cast<long long>(length));
        offset += length + 8.0;
      }
      if (here.empty())
        return std::string();
      problem = here;
    }
  return problem;
}
} // namespace

std::string ExplainPlot3DFile(const std::string& path, bool solution)
{
  double size = 0.0;
  const std::vector<Plot3DLayout> layouts = Plot3DFileLayouts(path, size);
  const std::string file =
    "the PLOT3D " + std::string(solution ? "solution" : "grid") + " file " + path;
  if (layouts.empty())
    return file + " is damaged or not a PLOT3D file: no header reads consistently (" + Bytes(size) +
      ")";
  std::string records;
  for (const Plot3DLayout& l : layouts)
  {
    if (!l.Matches(size, solution))
      continue;
    const std::string problem =
      solution || !l.ByteCounts ? std::string() : GridRecordProblem(path, l, size);
    if (problem.empty())
      return std::string();
    records = problem;
  }
  if (!records.empty())
    return file + " is damaged: " + records;
  // Record markers that match are the strongest evidence of the layout meant; without them,
  // the layout whose size is nearest the file's.
  const auto distance = [&](const Plot3DLayout& c)
  { return std::abs(std::log(c.MinimumBytes(solution) / std::max(size, 1.0))); };
  const Plot3DLayout* l = nullptr;
  for (const Plot3DLayout& c : layouts)
  {
    const bool better = !l || (c.ByteCounts && !l->ByteCounts) ||
      (c.ByteCounts == l->ByteCounts && distance(c) < distance(*l));
    l = better ? &c : l;
  }
  if (l->MinimumBytes(solution) <= size) // (a binary grid file longer than its header says)
    return file + " is damaged: its length matches no layout of its header, e.g. " + l->Describe() +
      " needs exactly " + Bytes(l->ExactBytes(4, false)) + " (single precision) or " +
      Bytes(l->ExactBytes(8, false)) + " (double), with IBlank more, but the file holds " +
      Bytes(size);
  return file + " is damaged or truncated: " +
    (l->ByteCounts ? "its header asks for "
                   : "read in any layout its header asks for more than the file holds, e.g. ") +
    l->Describe() + ", at least " + Bytes(l->MinimumBytes(solution)) + ", but the file holds " +
    Bytes(size);
}

bool Plot3DFitsMemory(const std::string& path, bool solution, double bytesPerNode,
  double memoryBytes, std::string& error)
{
  double size = 0.0;
  const Plot3DLayout* fits = nullptr;
  const std::vector<Plot3DLayout> layouts = Plot3DFileLayouts(path, size);
  for (const Plot3DLayout& l : layouts)
  {
    if (l.Matches(size, solution) && (!fits || l.Nodes() < fits->Nodes()))
      fits = &l;
  }
  if (!fits || fits->Nodes() * bytesPerNode <= memoryBytes)
    return true;
  error = "the PLOT3D " + std::string(solution ? "solution" : "grid") + " file " + path +
    " holds " + fits->Describe() + ", which needs " + Bytes(fits->Nodes() * bytesPerNode) +
    " of memory to read, more than this machine's " + Bytes(memoryBytes);
  return false;
}

} // namespace curviflow
