# SPDX-License-Identifier: BSD-3-Clause
"""The plugin with data it cannot use, in pvpython and in the GUI (issue 29, item 7): image
data, an unstructured grid, polydata, a 2D structured grid, an empty multi-block and a grid
without vectors.

- The representation: not offered (image data, an unstructured grid, polydata), or offered
  and drawing nothing with the reason in PipelineError (a 2D grid, a grid without vectors, an
  empty multi-block where ParaView offers it).
- Every filter of the plugin on each of them that it cannot use (the filters on C-Space
  textures: a structured grid too; image data is their input type, wrong for the advection
  without C-Space velocities; a 2D grid only for the walls, the C-Space transform and the path
  study work in 2D C-Space): the update produces no output cells and the process's error
  output shows an error (or, for the walls of a flat or empty input, a warning) naming the
  filter's class or the wrong input type; nothing crashes (a signal ends the process and fails
  the test).
- Files whose headers ask for impossible sizes (a PLOT3D grid of 60000^3 nodes, a .p3d meta
  file listing it, a .vts whose extents say 60000^3), which ParaView's own readers allocate and
  abort on: the plugin's CurviFlow Reader is among the readers ParaView offers for them and
  fails each with an error naming what the header asks for; the process goes on.
  OpenDataFile still picks ParaView's reader for a .vts (the plugin changes no default). With
  DATA_DIR, the reader gives the blunt fin (PLOT3D) to the representation.

    pvpython TestPluginWrongData.py PLUGIN_FILE [DATA_DIR]
    CURVIFLOW_PLUGIN_TEST_ARGS="PLUGIN_FILE[|DATA_DIR]" paraview --script=TestPluginWrongData.py --exit
"""
import os
import re
import struct
import sys
import tempfile

try:
    import plugin_test_display  # noqa: F401 (holds the X display: plugin_test_display.py)
except ImportError:
    pass  # (the GUI, through --script: Qt holds its display)

from paraview import servermanager
from paraview.simple import (Delete, GetActiveViewOrCreate, Hide, LoadPlugin, OpenDataFile,
                             PassArrays, ProgrammableSource, Render, SaveData, Show, Sphere,
                             Tetrahedralize, Wavelet)

Representation = "Curvilinear Texture Advection"

# The plugin's filters (paraview.simple names), the VTK class that must be named, and the
# input port the wrong data goes to.
Filters = [("CurvilinearToCSpace", "vtkCToCSpaceResample"),
           ("TextureSeeding", "vtkTextureSeeding"),
           ("TextureAdvection", "vtkOpenGLTextureAdvection"),
           ("CSpacePathAccuracy", "vtkCSpacePathAccuracy"),
           ("CurvilinearWalls", "vtkCurvilinearWallFilter")]


def fail(why):
    print("FAIL:", why, flush=True)
    os._exit(1)  # (pvpython 5.11 crashes in its teardown after sys.exit once a view rendered)


def flow_source(**kw):
    return globals()["CurvilinearFlowSource"](**kw)


def wrong_inputs():
    """(name, source, whether the representation may be offered, the reason PipelineError
    gives when it is)."""
    bare = PassArrays(Input=flow_source())
    bare.PointDataArrays = []
    return [("image data", Wavelet(), False, None),
            ("an unstructured grid", Tetrahedralize(Input=Wavelet()), False, None),
            ("polydata", Sphere(), False, None),
            ("a 2D grid", flow_source(Dimensions=[16, 16, 1]), True, "2D"),
            ("a grid without vectors", bare, True, "vectors"),
            ("an empty multi-block",
             ProgrammableSource(OutputDataSetType="vtkMultiblockDataSet", Script="pass"), True,
             "no structured grid")]


def check_representation(view, name, source, offered, why):
    rep = Show(source, view)
    available = rep.GetProperty("Representation").Available
    if Representation not in available:
        print(f"{name}: the representation is not offered", flush=True)
    elif not offered:
        fail(f"the representation is offered for {name}")
    else:
        rep.Representation = Representation
        Render(view)
        rep.UpdatePropertyInformation()
        error = rep.SMProxy.GetProperty("PipelineError").GetElement(0)
        print(f"{name}: the representation says '{error}'", flush=True)
        if why.lower() not in error.lower():
            fail(f"{name}: PipelineError does not say why ('{why}'): '{error}'")
    Hide(source, view)


def output_cells(proxy):
    info = proxy.GetDataInformation().DataInformation
    return info.GetNumberOfCells()


class Messages:
    """What the process writes to its standard error (where VTK's output window and ParaView's
    log put errors and warnings) while the block runs, in .text."""

    def __enter__(self):
        sys.stderr.flush()
        self.file = tempfile.TemporaryFile()
        self.saved = os.dup(2)
        os.dup2(self.file.fileno(), 2)
        return self

    def __exit__(self, *exc):
        sys.stderr.flush()
        os.dup2(self.saved, 2)
        os.close(self.saved)
        self.file.seek(0)
        self.text = self.file.read().decode(errors="replace")
        self.file.close()
        sys.stderr.write(self.text)
        return False


def check_filter(label, cls, name, source):
    """The filter @p label on @p source: no cells out, a message naming @p cls."""
    with Messages() as messages:
        proxy = getattr(servermanager.filters, label)(Input=source)
        proxy.UpdatePipeline()
        cells = output_cells(proxy)
        Delete(proxy)
    text = messages.text
    first = next((line for line in text.splitlines() if line.strip()), "")
    print(f"{label} on {name}: {cells} cells; {first[:160]}", flush=True)
    if cells:
        fail(f"{label} on {name}: {cells} output cells from data it cannot use")
    if cls not in text and "Input for connection" not in text:
        fail(f"{label} on {name}: no message naming {cls}:\n{text}")


def hostile_files(folder):
    """(file, Q file, what the error must say) for headers that ask for impossible sizes."""
    with open(os.path.join(folder, "huge.xyz"), "wb") as f:
        f.write(struct.pack("<6i", 12, 60000, 60000, 60000, 12, 0))
    with open(os.path.join(folder, "small.q"), "wb") as f:
        f.write(struct.pack("<12i", 12, 2, 2, 2, 12, 16, 0, 0, 0, 0, 16, 160))
    with open(os.path.join(folder, "huge.p3d"), "w") as f:
        f.write('{ "auto-detect-format" : true, "filenames" : [\n'
                '  { "time" : 0, "xyz" : "huge.xyz", "q" : "small.q" } ] }\n')
    small = os.path.join(folder, "small.vts")
    SaveData(small, proxy=flow_source(Dimensions=[6, 5, 4]))
    with open(small, "rb") as f:
        text = f.read()
    with open(os.path.join(folder, "huge.vts"), "wb") as f:
        f.write(re.sub(rb'Extent="[^"]*"', b'Extent="0 59999 0 59999 0 59999"', text))
    asks = "header asks for 1 grid of 60000 x 60000 x 60000 nodes"
    return [("huge.xyz", "small.q", asks), ("huge.p3d", "", asks),
            ("huge.vts", "", "its header asks for 2.16e+14 nodes")]


def check_reader(folder, data):
    """The CurviFlow Reader on hostile files, beside ParaView's readers; on the blunt fin."""
    factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
    session = servermanager.ActiveConnection.Session
    for name, q, says in hostile_files(folder):
        path = os.path.join(folder, name)
        offered = factory.GetReaders(path, session)
        labels = [offered.GetString(i) for i in range(2, offered.GetNumberOfStrings(), 3)]
        if "CurviFlow Reader" not in labels:
            fail(f"ParaView does not offer the CurviFlow Reader for {name}: {labels}")
        with Messages() as messages:
            reader = globals()["CurviFlowReader"](
                FileName=path, QFileName=os.path.join(folder, q) if q else "")
            reader.UpdatePipeline()
            cells = output_cells(reader)
            Delete(reader)
        print(f"CurviFlow Reader on {name} (offered: {', '.join(labels)}): {cells} cells",
              flush=True)
        if cells or says not in messages.text:
            fail(f"{name}: {cells} cells, no error saying '{says}':\n{messages.text}")
    default = OpenDataFile(os.path.join(folder, "small.vts"))
    if default.GetXMLName() == "zCurviFlowReader":
        fail("OpenDataFile picks the plugin's reader for a .vts")
    print(f"OpenDataFile(small.vts): {default.GetXMLName()}", flush=True)
    Delete(default)
    xyz = os.path.join(data or "", "bluntfin", "bluntfinxyz.bin")
    if not data or not os.path.exists(xyz):
        print("(no blunt fin: the reader on real data not tried)", flush=True)
        return
    fin = globals()["CurviFlowReader"](FileName=xyz, QFileName=xyz.replace("xyz.bin", "q.bin"))
    view = GetActiveViewOrCreate("RenderView")
    rep = Show(fin, view)
    rep.Representation = Representation
    Render(view)
    rep.UpdatePropertyInformation()
    error = rep.SMProxy.GetProperty("PipelineError").GetElement(0)
    cells = output_cells(fin)
    print(f"CurviFlow Reader on the blunt fin: {cells} cells, PipelineError '{error}'", flush=True)
    if cells != 39 * 31 * 31 or error:
        fail("the blunt fin through the CurviFlow Reader")
    Hide(fin, view)
    Delete(fin)


def main():
    if len(sys.argv) < 2 and os.environ.get("CURVIFLOW_PLUGIN_TEST_ARGS"):
        sys.argv = ["paraview"] + os.environ["CURVIFLOW_PLUGIN_TEST_ARGS"].split("|")
    if len(sys.argv) not in (2, 3):
        sys.exit("usage: TestPluginWrongData.py PLUGIN_FILE [DATA_DIR]")
    LoadPlugin(sys.argv[1], remote=False, ns=globals())
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [240, 180]
    with tempfile.TemporaryDirectory() as folder:
        check_reader(folder, sys.argv[2] if len(sys.argv) == 3 else None)
    cases = wrong_inputs()
    for name, source, offered, why in cases:
        check_representation(view, name, source, offered, why)
    # The filters on C-Space textures: a structured grid is wrong data for them; image data is
    # their input type (the seeding makes noise on any image), wrong for the advection without
    # C-Space velocities. A 2D grid is the C-Space transform's and the path study's input too
    # (2D C-Space), wrong for the walls (no faces bound a volume).
    grid = flow_source(Dimensions=[12, 10, 10])
    cases.append(("a grid (not a C-Space texture)", grid, True, None))
    others = ("an unstructured grid", "polydata", "an empty multi-block")
    on_grids = ("image data", "a grid without vectors") + others
    wrong = {"CurvilinearToCSpace": on_grids, "CSpacePathAccuracy": on_grids,
             "CurvilinearWalls": on_grids + ("a 2D grid",),
             "TextureSeeding": others + ("a grid (not a C-Space texture)",),
             "TextureAdvection": others + ("image data", "a grid (not a C-Space texture)")}
    for name, source, _, _ in cases:
        for label, cls in Filters:
            if name in wrong[label]:
                check_filter(label, cls, name, source)
    print("PASS", flush=True)


if __name__ == "__main__":
    main()
