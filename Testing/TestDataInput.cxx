// SPDX-License-Identifier: BSD-3-Clause
// The library's reader (vtkCurviFlowReader) of the data files: a two-block annulus written as a
// two-zone CGNS file (VTK's bundled CGNS library) and as a .vtm reads back as the same two
// structured grids with the same velocity, and gives the same advected texture (exactly);
// a velocity stored as cell data is moved to the points (a linear field: exact at interior
// nodes); a .pvts of two pieces reads as one grid; the block set is chosen; a block of
// another type, a block without cells, a missing velocity and an unknown extension are errors
// that name the problem; headers that ask for impossible sizes (PLOT3D binary, multi-grid
// and ASCII; an XML extent, and a .vtm listing it) fail with what they ask for, before
// anything is allocated.
#include "CurviFlowFieldContract.h"
#include "CurviFlowPlot3DHeader.h"
#include "CurviFlowTestMacros.h"
#include "CurviFlowXMLWriting.h"
#include "vtkCToCSpaceResample.h"
#include "vtkCurviFlowReader.h"
#include "vtkTextureAdvection.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStructuredGrid.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLMultiBlockDataWriter.h"
#include "vtkXMLPStructuredGridWriter.h"
#include "vtkXMLStructuredGridWriter.h"
#include "vtk_cgns.h"
#include <vtksys/SystemTools.hxx>
#include VTK_CGNS(cgnslib.h)

#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

namespace
{
/// One structured grid (Multi null), or several as a flat multi-block (Grid: the first).
struct DataInput
{
  vtkSmartPointer<vtkStructuredGrid> Grid;
  vtkSmartPointer<vtkMultiBlockDataSet> Multi;
};

/// @p path through vtkCurviFlowReader (the blocks @p blocks, the velocity @p vectors).
bool ReadDataFile(const std::string& path, const std::vector<int>& blocks,
  const std::string& vectors, DataInput& out, std::string& error)
{
  vtkNew<vtkCurviFlowReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetVectorsName(vectors.c_str());
  reader->SetBlocks(blocks);
  const bool ok = reader->GetExecutive()->Update() != 0;
  error = reader->GetLastError();
  vtkMultiBlockDataSet* all = reader->GetOutput();
  out.Grid = ok ? vtkStructuredGrid::SafeDownCast(all->GetBlock(0)) : nullptr;
  out.Multi = ok && all->GetNumberOfBlocks() > 1 ? all : nullptr;
  return ok && error.empty();
}

/// Half @p half (0 or 1) of an annulus in rotation: 9 radii, 17 angles over pi, 3 heights.
vtkSmartPointer<vtkStructuredGrid> HalfAnnulus(int half)
{
  const double pi = std::acos(-1.0);
  auto g = vtkSmartPointer<vtkStructuredGrid>::New();
  g->SetDimensions(9, 17, 3);
  vtkNew<vtkPoints> p;
  vtkNew<vtkDoubleArray> v;
  v->SetName("Velocity");
  v->SetNumberOfComponents(3);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 17; ++j)
      for (int i = 0; i < 9; ++i)
      {
        const double r = 0.5 + 1.5 * i / 8.0, t = pi * (half + j / 16.0);
        p->InsertNextPoint(r * std::cos(t), r * std::sin(t), 0.5 * k);
        v->InsertNextTuple3(-r * std::sin(t), r * std::cos(t), 0.0);
      }
  g->SetPoints(p);
  g->GetPointData()->SetVectors(v);
  return g;
}

/// @p grids as zones of one CGNS base, velocity at the vertices; false when a call fails.
bool WriteCGNS(const std::string& path, const std::vector<vtkStructuredGrid*>& grids)
{
  int fn = 0, base = 0;
  if (cg_open(path.c_str(), CG_MODE_WRITE, &fn) != CG_OK ||
    cg_base_write(fn, "Base", 3, 3, &base) != CG_OK)
    return false;
  for (std::size_t z = 0; z < grids.size(); ++z)
  {
    int d[3];
    grids[z]->GetDimensions(d);
    cgsize_t size[9] = { d[0], d[1], d[2], d[0] - 1, d[1] - 1, d[2] - 1, 0, 0, 0 };
    int zone = 0, index = 0, sol = 0;
    const std::string name = "Zone" + std::to_string(z + 1);
    if (cg_zone_write(fn, base, name.c_str(), size, CGNS_ENUMV(Structured), &zone) != CG_OK ||
      cg_sol_write(fn, base, zone, "FlowSolution", CGNS_ENUMV(Vertex), &sol) != CG_OK)
      return false;
    const vtkIdType n = grids[z]->GetNumberOfPoints();
    vtkDataArray* u = grids[z]->GetPointData()->GetVectors();
    const char* coord[3] = { "CoordinateX", "CoordinateY", "CoordinateZ" };
    const char* vel[3] = { "VelocityX", "VelocityY", "VelocityZ" };
    for (int c = 0; c < 3; ++c)
    {
      std::vector<double> x(n), w(n);
      for (vtkIdType q = 0; q < n; ++q)
      {
        x[q] = grids[z]->GetPoint(q)[c];
        w[q] = u->GetComponent(q, c);
      }
      if (cg_coord_write(fn, base, zone, CGNS_ENUMV(RealDouble), coord[c], x.data(), &index) !=
          CG_OK ||
        cg_field_write(fn, base, zone, sol, CGNS_ENUMV(RealDouble), vel[c], w.data(), &index) !=
          CG_OK)
        return false;
    }
  }
  return cg_close(fn) == CG_OK;
}

/// The advected texture of @p data's blocks (white noise of a fixed seed, 10 steps).
std::vector<std::vector<float>> Advect(vtkMultiBlockDataSet* data)
{
  vtkNew<vtkCToCSpaceResample> cspace;
  cspace->SetInputData(data);
  vtkNew<vtkTextureAdvection> adv;
  adv->SetInputConnection(cspace->GetOutputPort());
  adv->SetNumberOfSteps(10);
  adv->Update();
  std::vector<std::vector<float>> out;
  auto* mb = vtkMultiBlockDataSet::SafeDownCast(adv->GetOutputDataObject(0));
  for (unsigned int b = 0; mb && b < mb->GetNumberOfBlocks(); ++b)
  {
    vtkDataArray* t = vtkImageData::SafeDownCast(mb->GetBlock(b))
                        ->GetPointData()
                        ->GetArray(curviflow::names::Texture);
    out.emplace_back();
    for (vtkIdType q = 0; q < t->GetNumberOfTuples(); ++q)
      out.back().push_back(float(t->GetTuple1(q)));
  }
  return out;
}

int CheckCGNSAgainstVTM(const std::string& dir)
{
  vtkSmartPointer<vtkStructuredGrid> halves[2] = { HalfAnnulus(0), HalfAnnulus(1) };
  CF_CHECK(WriteCGNS(dir + "/annulus.cgns", { halves[0], halves[1] }));
  vtkNew<vtkMultiBlockDataSet> mb;
  mb->SetBlock(0, halves[0]);
  mb->SetBlock(1, halves[1]);
  vtkNew<vtkXMLMultiBlockDataWriter> w;
  curviflow::UseReadableDataMode(w);
  w->SetInputData(mb);
  w->SetFileName((dir + "/annulus.vtm").c_str());
  CF_CHECK(w->Write() == 1 && w->GetErrorCode() == 0);
  DataInput cgns, vtm;
  std::string error;
  CF_CHECK_MSG(ReadDataFile(dir + "/annulus.cgns", {}, "", cgns, error), error);
  CF_CHECK_MSG(ReadDataFile(dir + "/annulus.vtm", {}, "", vtm, error), error);
  CF_CHECK(cgns.Multi && vtm.Multi && cgns.Multi->GetNumberOfBlocks() == 2 &&
    vtm.Multi->GetNumberOfBlocks() == 2);
  double worst = 0.0;
  for (unsigned int b = 0; b < 2; ++b)
  {
    auto* a = vtkStructuredGrid::SafeDownCast(cgns.Multi->GetBlock(b));
    auto* c = vtkStructuredGrid::SafeDownCast(vtm.Multi->GetBlock(b));
    CF_CHECK(a->GetNumberOfPoints() == c->GetNumberOfPoints());
    vtkDataArray* ua = a->GetPointData()->GetVectors();
    vtkDataArray* uc = c->GetPointData()->GetVectors();
    CF_CHECK(ua && uc);
    for (vtkIdType q = 0; q < a->GetNumberOfPoints(); ++q)
      for (int k = 0; k < 3; ++k)
        worst = std::max({ worst, std::abs(a->GetPoint(q)[k] - c->GetPoint(q)[k]),
          std::abs(ua->GetComponent(q, k) - uc->GetComponent(q, k)) });
  }
  const auto ta = Advect(cgns.Multi), tc = Advect(vtm.Multi);
  CF_CHECK(ta.size() == 2 && ta == tc);
  std::cout << "CGNS (2 zones) and .vtm: points and velocity differ by " << worst
            << ", advected textures equal" << std::endl;
  CF_CHECK(worst == 0.0);
  // The block set: block 1 alone is one grid.
  DataInput one;
  CF_CHECK(ReadDataFile(dir + "/annulus.cgns", { 1 }, "", one, error) && !one.Multi &&
    one.Grid->GetNumberOfPoints() == halves[1]->GetNumberOfPoints());
  return EXIT_SUCCESS;
}

int CheckCellDataAndPieces(const std::string& dir)
{
  // A box with a linear velocity at the cell centres only.
  vtkNew<vtkStructuredGrid> box;
  box->SetDimensions(6, 5, 4);
  vtkNew<vtkPoints> p;
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 6; ++i)
        p->InsertNextPoint(i, 2.0 * j, 0.5 * k);
  box->SetPoints(p);
  vtkNew<vtkDoubleArray> u;
  u->SetName("Momentum");
  u->SetNumberOfComponents(3);
  for (vtkIdType c = 0; c < box->GetNumberOfCells(); ++c)
  {
    double b[6];
    box->GetCellBounds(c, b);
    const double x = 0.5 * (b[0] + b[1]), y = 0.5 * (b[2] + b[3]), z = 0.5 * (b[4] + b[5]);
    u->InsertNextTuple3(1.0 + x, 2.0 * y, x + z);
  }
  box->GetCellData()->AddArray(u);
  vtkNew<vtkXMLStructuredGridWriter> w;
  curviflow::UseReadableDataMode(w);
  w->SetInputData(box);
  w->SetFileName((dir + "/cells.vts").c_str());
  CF_CHECK(w->Write() == 1);
  DataInput in;
  std::string error;
  CF_CHECK_MSG(ReadDataFile(dir + "/cells.vts", {}, "Momentum", in, error), error);
  vtkDataArray* v = in.Grid->GetPointData()->GetVectors();
  CF_CHECK(v && std::string(v->GetName()) == "Momentum");
  const vtkIdType node = (2 * 5 + 2) * 6 + 3; // interior node (3, 2, 2) at (3, 4, 1)
  CF_CHECK(std::abs(v->GetComponent(node, 0) - 4.0) < 1e-12 &&
    std::abs(v->GetComponent(node, 1) - 8.0) < 1e-12 &&
    std::abs(v->GetComponent(node, 2) - 4.0) < 1e-12);
  // Two pieces of one grid.
  vtkNew<vtkXMLPStructuredGridWriter> pw;
  curviflow::UseReadableDataMode(pw);
  pw->SetInputData(HalfAnnulus(0));
  pw->SetFileName((dir + "/half.pvts").c_str());
  pw->SetNumberOfPieces(2);
  pw->SetStartPiece(0);
  pw->SetEndPiece(1);
  CF_CHECK(pw->Write() == 1);
  DataInput pieces;
  CF_CHECK_MSG(ReadDataFile(dir + "/half.pvts", {}, "", pieces, error), error);
  CF_CHECK(!pieces.Multi && pieces.Grid->GetNumberOfPoints() == 9 * 17 * 3);
  std::cout << "cell data moved to the points (linear field exact), .pvts of 2 pieces read as "
            << pieces.Grid->GetNumberOfPoints() << " nodes" << std::endl;
  return EXIT_SUCCESS;
}

int CheckBadInput(const std::string& dir)
{
  auto fails = [&](const std::string& file, const std::string& vectors, const std::string& says)
  {
    DataInput in;
    std::string error;
    const bool ok = ReadDataFile(file, {}, vectors, in, error);
    std::cout << file << ": " << error << std::endl;
    return !ok && error.find(says) != std::string::npos;
  };
  vtkNew<vtkMultiBlockDataSet> mixed;
  mixed->SetBlock(0, HalfAnnulus(0));
  vtkNew<vtkUnstructuredGrid> ug;
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(0, 0, 0);
  ug->SetPoints(pts);
  mixed->SetBlock(1, ug);
  vtkNew<vtkStructuredGrid> flat;
  flat->SetDimensions(1, 1, 1);
  vtkNew<vtkPoints> one;
  one->InsertNextPoint(0, 0, 0);
  flat->SetPoints(one);
  vtkNew<vtkMultiBlockDataSet> empty;
  empty->SetBlock(0, flat);
  for (const auto& f :
    { std::make_pair(mixed.Get(), "/mixed.vtm"), std::make_pair(empty.Get(), "/empty.vtm") })
  {
    vtkNew<vtkXMLMultiBlockDataWriter> w;
    curviflow::UseReadableDataMode(w);
    w->SetInputData(f.first);
    w->SetFileName((dir + f.second).c_str());
    CF_CHECK(w->Write() == 1);
  }
  CF_CHECK(fails(dir + "/mixed.vtm", "", "is a vtkUnstructuredGrid, not a structured grid"));
  CF_CHECK(fails(dir + "/empty.vtm", "", "has no cell"));
  CF_CHECK(fails(dir + "/annulus.vtm", "Pressure", "no point or cell array 'Pressure'"));
  CF_CHECK(fails(dir + "/annulus.txt", "", "no such file"));
  std::ofstream(dir + "/notes.txt") << "not a grid\n";
  CF_CHECK(fails(dir + "/notes.txt", "", "unknown data file type '.txt'"));
  // The types ParaView's reader factory is told this reader reads: by extension, else PLOT3D.
  CF_CHECK(vtkNew<vtkCurviFlowReader>()->CanReadFile((dir + "/notes.txt").c_str()) == 0);
  CF_CHECK(vtkNew<vtkCurviFlowReader>()->CanReadFile("a/b.VTS") == 1);
  CF_CHECK(vtkNew<vtkCurviFlowReader>()->CanReadFile(nullptr) == 0);
  return EXIT_SUCCESS;
}
/// Writes 32-bit integers in one byte order.
struct IntWriter
{
  std::ofstream Out;
  bool Big;
  void operator()(std::initializer_list<std::int32_t> values)
  {
    for (std::int32_t v : values)
    {
      const auto u = static_cast<std::uint32_t>(v);
      for (int b = 0; b < 4; ++b)
        this->Out.put(static_cast<char>((u >> (this->Big ? 24 - 8 * b : 8 * b)) & 0xff));
    }
  }
};

/// @p xyz (PLOT3D with @p q, or another file) read through vtkCurviFlowReader: fails with
/// @p says in the error (else says why).
bool Plot3DFails(const std::string& xyz, const std::string& q, const std::string& says)
{
  vtkNew<vtkCurviFlowReader> reader;
  reader->SetFileName(xyz.c_str());
  reader->SetQFileName(q.c_str());
  const bool ok = reader->GetExecutive()->Update() != 0;
  std::cout << xyz << ": " << reader->GetLastError() << std::endl;
  return !ok && std::string(reader->GetLastError()).find(says) != std::string::npos;
}

/**
 * Headers that ask for impossible sizes (VTK 9.1's readers allocated them and aborted the
 * process): each read fails with a message naming what the header asks for, before anything
 * is allocated. The header reader on the shared data's layouts (when @p data has them).
 */
int CheckHostileHeaders(const std::string& dir, const std::string& data)
{
  const std::string q = dir + "/small.q";
  {
    IntWriter w{ std::ofstream(dir + "/huge.xyz", std::ios::binary), false };
    w({ 12, 60000, 60000, 60000, 12, 0 });
    IntWriter big{ std::ofstream(dir + "/huge-multi.xyz", std::ios::binary), true };
    big({ 2, 5000, 5000, 5000, 5000, 5000, 5000, 0, 0 });
    IntWriter s{ std::ofstream(q, std::ios::binary), false };
    s({ 12, 2, 2, 2, 12, 16, 0, 0, 0, 0, 16, 160 });
    std::ofstream(dir + "/huge-ascii.xyz") << "100000 100000 100000\n0.0 0.5 1.0\n";
  }
  CF_CHECK(Plot3DFails(dir + "/huge.xyz", q,
    "its header asks for 1 grid of 60000 x 60000 x 60000 nodes (Fortran records, "
    "little-endian, 3D), at least 2.592e+15 bytes, but the file holds 24 bytes"));
  CF_CHECK(Plot3DFails(
    dir + "/huge-multi.xyz", q, "read in any layout its header asks for more than the file holds"));
  CF_CHECK(Plot3DFails(dir + "/huge-ascii.xyz", q, "1 grid of 100000 x 100000 nodes (ASCII, 2D)"));
  // A PLOT3D meta file (.p3d) that lists the damaged grid.
  std::ofstream(dir + "/huge.p3d")
    << "{ \"auto-detect-format\" : true, \"functions\" : [ 200 ], \"filenames\" : [\n"
    << "  { \"time\" : 0, \"xyz\" : \"huge.xyz\", \"q\" : \"small.q\" } ] }\n";
  CF_CHECK(Plot3DFails(dir + "/huge.p3d", "",
    "huge.p3d: the PLOT3D grid file " + dir +
      "/huge.xyz is damaged or truncated: its header "
      "asks for 1 grid of 60000 x 60000 x 60000 nodes"));
  // A CGNS file whose zone says 60000^3 nodes (and has no coordinates).
  int fn = 0, base = 0, zone = 0;
  const cgsize_t sizes[9] = { 60000, 60000, 60000, 59999, 59999, 59999, 0, 0, 0 };
  CF_CHECK(cg_open((dir + "/huge.cgns").c_str(), CG_MODE_WRITE, &fn) == CG_OK &&
    cg_base_write(fn, "Base", 3, 3, &base) == CG_OK &&
    cg_zone_write(fn, base, "Zone", sizes, CGNS_ENUMV(Structured), &zone) == CG_OK &&
    cg_close(fn) == CG_OK);
  CF_CHECK(Plot3DFails(dir + "/huge.cgns", "",
    "its zones ask for 2.16e+14 nodes (the largest, zone 'Zone' of base 'Base': 60000 x 60000 x "
    "60000), which need 1.29e+07 GiB of memory to read"));
  // An XML grid whose extents say 60000^3 nodes; a .vtm that lists it.
  vtkNew<vtkXMLStructuredGridWriter> w;
  curviflow::UseReadableDataMode(w);
  w->SetInputData(HalfAnnulus(0));
  w->SetFileName((dir + "/small.vts").c_str());
  CF_CHECK(w->Write() == 1);
  std::ifstream in(dir + "/small.vts");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(dir + "/huge.vts") << std::regex_replace(
    text, std::regex("Extent=\"[^\"]*\""), "Extent=\"0 59999 0 59999 0 59999\"");
  std::ofstream(dir + "/huge.vtm")
    << "<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\">"
    << "<vtkMultiBlockDataSet><DataSet index=\"0\" file=\"huge.vts\"/>"
    << "</vtkMultiBlockDataSet></VTKFile>\n";
  DataInput none;
  std::string error;
  CF_CHECK(!ReadDataFile(dir + "/huge.vts", {}, "", none, error) &&
    error.find("its header asks for 2.16e+14 nodes") != std::string::npos);
  std::cout << error << std::endl;
  CF_CHECK(!ReadDataFile(dir + "/huge.vtm", {}, "", none, error) &&
    error.find("its blocks' headers ask for 2.16e+14 nodes") != std::string::npos);
  std::cout << error << std::endl;
  // The layouts of the shared data's headers.
  const std::string fin = data + "/bluntfin/bluntfinxyz.bin";
  if (vtksys::SystemTools::FileExists(fin, true))
  {
    double size = 0.0;
    bool found = false;
    for (const curviflow::Plot3DLayout& l : curviflow::Plot3DFileLayouts(fin, size))
      found = found ||
        (l.BigEndian && !l.ByteCounts && !l.MultiGrid && l.Dimensions == 3 &&
          l.Grids[0] == std::array<long long, 3>{ 40, 32, 32 } && l.ExactBytes(4, false) == size);
    CF_CHECK(found);
    CF_CHECK(!curviflow::Plot3DFitsMemory(fin, false, 64.0, 1e3, error) &&
      error.find("more than this machine's 1000 bytes") != std::string::npos);
    CF_CHECK(curviflow::Plot3DFitsMemory(fin, false, 64.0, 1e12, error));
    CF_CHECK(curviflow::ExplainPlot3DFile(fin, false).empty());
    for (const char* multi :
      { "/bluntfin_multiblock/multi-bin.xyz", "/bluntfin_multiblock/multi-ascii.xyz" })
    {
      found = false;
      for (const curviflow::Plot3DLayout& l : curviflow::Plot3DFileLayouts(data + multi, size))
        found = found || (l.MultiGrid && l.Grids.size() == 2 && l.Matches(size, false));
      CF_CHECK(found && curviflow::ExplainPlot3DFile(data + multi, false).empty());
    }
    // No shared file is refused (binary grids: their exact length; solutions, OVERFLOW's too).
    for (const char* grid :
      { "/bluntfin/bluntfinxyz.bin", "/bluntfin_multiblock/multi-bin.xyz",
        "/bluntfin_multiblock/multi-bin-C.xyz", "/combustor/combxyz.bin", "/lox_post/postxyz.bin" })
    {
      CF_CHECK_MSG(curviflow::ExplainPlot3DFile(data + grid, false).empty(), grid);
      // ParaView's reader factory offers the CurviFlow Reader for them (any extension).
      CF_CHECK_MSG(vtkNew<vtkCurviFlowReader>()->CanReadFile((data + grid).c_str()) == 1, grid);
    }
    for (const char* q : { "/bluntfin/bluntfinq.bin", "/bluntfin_multiblock/multi-bin.q",
           "/bluntfin_multiblock/multi-bin-C.q", "/bluntfin_multiblock/multi-bin-oflow.q",
           "/combustor/combq.bin", "/lox_post/postq.bin" })
      CF_CHECK_MSG(curviflow::ExplainPlot3DFile(data + q, true).empty(), q);
    // The blunt fin with 4 bytes more, and with its third dimension's high byte flipped (a
    // fuzz case that VTK read on after its failed detection and aborted).
    std::ifstream original(fin, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(original)), std::istreambuf_iterator<char>());
    std::ofstream(dir + "/padded.xyz", std::ios::binary) << bytes << "abcd";
    bytes[9] = static_cast<char>(bytes[9] ^ 0x20);
    std::ofstream(dir + "/flipped.xyz", std::ios::binary) << bytes;
    const std::string finQ = data + "/bluntfin/bluntfinq.bin";
    CF_CHECK(Plot3DFails(dir + "/padded.xyz", finQ, "its length matches no layout of its header"));
    CF_CHECK(Plot3DFails(dir + "/flipped.xyz", finQ, "is damaged"));
    std::cout << "the shared PLOT3D headers read as their layouts" << std::endl;
  }
  return EXIT_SUCCESS;
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string dir = argc > 1 ? argv[1] : ".";
  const std::string data = argc > 2 ? argv[2] : "";
  if (CheckCGNSAgainstVTM(dir) != EXIT_SUCCESS || CheckCellDataAndPieces(dir) != EXIT_SUCCESS ||
    CheckBadInput(dir) != EXIT_SUCCESS || CheckHostileHeaders(dir, data) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
