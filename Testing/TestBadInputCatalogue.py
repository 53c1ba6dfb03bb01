# SPDX-License-Identifier: BSD-3-Clause
"""The bad-input catalogue (issue 14), run from /usr/bin/python3 under an X server.

Every case of the catalogue with its expected outcome: the library from Python (an error or a
warning naming the problem, a failed request, no exception, no non-finite output), and the
command-line programs (a message naming the problem, a non-zero exit, and no "wrote:" for a
file that was not written). Cases with a dedicated test elsewhere are listed at the end with
that test's name (the README's catalogue table has them all).

usage: TestBadInputCatalogue.py CURVIFLOW_RENDER WORK_DIR
"""
import math
import os
import re
import shutil
import struct
import subprocess
import sys

from curviflow import (vtkCToCSpaceResample, vtkCurviFlowGPUContext, vtkCurvilinearFlowSource,
                       vtkCurvilinearSliceMapper, vtkTextureAdvection)
from vtkmodules.vtkCommonCore import (vtkCommand, vtkFloatArray, vtkPoints,
                                      vtkUnsignedCharArray)
from vtkmodules.vtkCommonDataModel import (vtkPiecewiseFunction, vtkStructuredGrid)
from vtkmodules.vtkIOXML import vtkXMLStructuredGridWriter
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer,
                                         vtkRenderWindow, vtkVolume, vtkVolumeProperty)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL render window)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401

# Hold this process's X display connection before the first window (see HoldDisplay).
vtkCurviFlowGPUContext.HoldDisplay()

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Examples",
                                "Testing"))
from picture_checks import pixels  # noqa: E402

RENDER, WORK = sys.argv[1], sys.argv[2]
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


class Messages:
    """Errors and warnings of a VTK object (and its executive), kept quiet."""

    def __init__(self, obj):
        self.errors, self.warnings = [], []
        for o in (obj, obj.GetExecutive()) if hasattr(obj, "GetExecutive") else (obj,):
            o.AddObserver(vtkCommand.ErrorEvent, self._error)
            o.AddObserver(vtkCommand.WarningEvent, self._warning)

    def _error(self, obj, event, data=None):
        self.errors.append(str(data))

    _error.CallDataType = 13  # VTK_STRING: the message

    def _warning(self, obj, event, data=None):
        self.warnings.append(str(data))

    _warning.CallDataType = 13

    def clear(self):
        self.errors.clear()
        self.warnings.clear()

    def said(self, pattern, warnings=False):
        return any(re.search(pattern, m) for m in (self.warnings if warnings else self.errors))


def cylinder(dims=(9, 17, 5)):
    src = vtkCurvilinearFlowSource()
    src.SetCaseToCylinder()
    src.SetDimensions(*dims)
    src.Update()
    grid = vtkStructuredGrid()
    grid.DeepCopy(src.GetOutput())
    return grid


def short_array(name, components, tuples, value=1.0, kind=vtkFloatArray):
    a = kind()
    a.SetName(name)
    a.SetNumberOfComponents(components)
    a.SetNumberOfTuples(tuples)
    a.Fill(value)
    return a


def setter_cases():
    """Setters refuse values out of their range with an error naming the setting; the value
    stays (VTK's clamp and plain set macros took them silently: issue 29)."""
    from curviflow import vtkCSpacePathAccuracy
    cases = [
        (vtkCToCSpaceResample, "OutputDimensions", (-5, -5, -5)),
        (vtkCToCSpaceResample, "SamplingFactor", (-3.0,)),
        (vtkCToCSpaceResample, "AxisSamplingFactors", (0.0, 1.0, 1.0)),
        (vtkCToCSpaceResample, "PeriodicAxes", (2, 0, 0)),
        (vtkTextureAdvection, "NumberOfSteps", (-10,)),
        (vtkTextureAdvection, "NumberOfSteps", (10000000,)),
        (vtkTextureAdvection, "SpotDensity", (5.0,)),
        (vtkCSpacePathAccuracy, "NumberOfSeeds", (-5,)),
        (vtkCurvilinearSliceMapper, "ClusterSize", (0, 0, 0)),
        (vtkCurvilinearFlowSource, "Dimensions", (0, 16, 16)),
    ]
    for cls, prop, value in cases:
        o = cls()
        before = getattr(o, "Get" + prop)()
        msgs = Messages(o)
        getattr(o, "Set" + prop)(*value)
        after = getattr(o, "Get" + prop)()
        check(msgs.said(prop + " .* is out of range") and after == before,
              "%s.Set%s%s: an error naming it, the value stays %s" % (cls.__name__, prop, value,
                                                                     before))


def nothing_produced_cases():
    """Filters that produce nothing say why (issue 29)."""
    from curviflow import vtkCSpacePathAccuracy, vtkCurvilinearWallFilter
    from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet

    def says(cls, data, pattern, warning):
        f = cls()
        f.SetInputData(data)
        if cls is vtkTextureAdvection:
            f.SetGridData(data)
        msgs = Messages(f)
        ok = f.GetExecutive().Update()
        return msgs.said(pattern, warnings=warning) and (warning or ok == 0)

    empty = vtkMultiBlockDataSet()
    check(says(vtkCurvilinearWallFilter, empty, "holds no structured grid", True),
          "walls: an empty multi-block is a warning (no walls)")
    check(says(vtkCSpacePathAccuracy, empty, "holds no structured grid", False),
          "accuracy: an empty multi-block is an error")
    check(says(vtkTextureAdvection, empty, "holds no C-Space texture", False),
          "advection: an empty multi-block is an error")
    check(says(vtkCurvilinearWallFilter, cylinder((9, 17, 1)), "has no cells along every axis",
               True), "walls: a 2D grid is a warning (no wall faces)")
    g = cylinder()
    v = g.GetPointData().GetArray("Velocity")
    for n in range(v.GetNumberOfTuples()):
        v.SetTuple3(n, math.nan, math.nan, math.nan)
    check(says(vtkCurvilinearWallFilter, g, "have a non-finite velocity", True),
          "walls: NaN velocities are a warning")


def library_cases():
    setter_cases()
    nothing_produced_cases()
    # vtkCToCSpaceResample: non-finite properties (VTK's clamp macros let NaN through): the
    # setter refuses them with an error naming the property, the value stays.
    for prop in ("SamplingFactor", "MaximumOutputMemory", "PeriodicTolerance"):
        f = vtkCToCSpaceResample()
        f.SetInputData(cylinder())
        msgs = Messages(f)
        before = getattr(f, "Get" + prop)()
        getattr(f, "Set" + prop)(float("nan"))
        check(msgs.said(prop + " nan is out of range") and getattr(f, "Get" + prop)() == before,
              "resample: a NaN %s is an error naming it (the value stays)" % prop)
    # Arrays shorter than the points: the velocity, IBlank, the ghost array.
    for what, add in (("velocity", lambda g: g.GetPointData().AddArray(
                          short_array("Velocity", 3, g.GetNumberOfPoints() - 5))),
                      ("IBlank", lambda g: g.GetPointData().AddArray(
                          short_array("IBlank", 1, g.GetNumberOfPoints() // 2))),
                      ("ghost", lambda g: g.GetPointData().AddArray(
                          short_array("vtkGhostType", 1, 3, 0.0, vtkUnsignedCharArray)))):
        g = cylinder()
        add(g)
        f = vtkCToCSpaceResample()
        f.SetInputData(g)
        f.SetInputArrayToProcess(0, 0, 0, 0, "Velocity")
        msgs = Messages(f)
        ok = f.GetExecutive().Update()
        check(ok == 0 and msgs.said(r"values for|tuples"),
              "resample: a %s array shorter than the points is an error" % what)
    # A grid without volume: a warning that says no cell can be drawn.
    g = cylinder()
    for n in range(g.GetNumberOfPoints()):
        x = g.GetPoint(n)
        g.GetPoints().SetPoint(n, x[0], x[1], 0.0)
    f = vtkCToCSpaceResample()
    f.SetInputData(g)
    msgs = Messages(f)
    f.Update()
    check(msgs.said("cells is degenerate", warnings=True),
          "resample: a coplanar 3D grid is a warning (no cell can be drawn)")

    # vtkTextureAdvection: non-finite and negative steps, short C-Space arrays, huge textures.
    cs = vtkCToCSpaceResample()
    cs.SetInputData(cylinder())
    cs.Update()
    for step in (float("nan"), float("inf"), -1.0):
        a = vtkTextureAdvection()
        a.SetInputConnection(cs.GetOutputPort())
        a.SetTimeStep(step)
        msgs = Messages(a)
        check(a.GetExecutive().Update() == 0 and msgs.said("TimeStep"),
              "advection: TimeStep %g is an error naming it" % step)
    for name in ("CSpaceVelocity", "ValidMask"):
        img = cs.GetOutputDataObject(0).NewInstance()
        img.DeepCopy(cs.GetOutputDataObject(0))
        old = img.GetPointData().GetArray(name)
        img.GetPointData().RemoveArray(name)
        img.GetPointData().AddArray(
            short_array(name, old.GetNumberOfComponents(), old.GetNumberOfTuples() - 7))
        a = vtkTextureAdvection()
        a.SetInputData(img)
        msgs = Messages(a)
        check(a.GetExecutive().Update() == 0 and msgs.said(name),
              "advection: a %s shorter than the texels is an error naming it" % name)
    a = vtkTextureAdvection()
    a.SetInputConnection(cs.GetOutputPort())
    a.SetMaximumMemory(1e-3)
    msgs = Messages(a)
    check(a.GetExecutive().Update() == 0 and msgs.said("MaximumMemory"),
          "advection: a texture above MaximumMemory is an error before anything is allocated")

    # vtkCurvilinearSliceMapper: a NaN sample distance; a deep subdivision within its budget.
    src = vtkCurvilinearFlowSource()
    src.SetCaseToCylinder()
    src.SetDimensions(9, 33, 5)
    cs2 = vtkCToCSpaceResample()
    cs2.SetInputConnection(src.GetOutputPort())
    adv = vtkTextureAdvection()
    adv.SetInputConnection(cs2.GetOutputPort())
    adv.SetNumberOfSteps(2)
    win, ren, vol, m = vtkRenderWindow(), vtkRenderer(), vtkVolume(), vtkCurvilinearSliceMapper()
    win.SetOffScreenRendering(1)
    win.SetSize(64, 64)
    win.AddRenderer(ren)
    ren.AddVolume(vol)
    vol.SetMapper(m)
    prop = vtkVolumeProperty()
    color, opacity = vtkColorTransferFunction(), vtkPiecewiseFunction()
    color.AddRGBPoint(0.0, 0.2, 0.3, 0.9)
    color.AddRGBPoint(1.0, 1.0, 0.9, 0.2)
    opacity.AddPoint(0.0, 0.0)
    opacity.AddPoint(1.0, 0.6)
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    vol.SetProperty(prop)
    m.SetInputConnection(src.GetOutputPort())
    m.SetTextureConnection(adv.GetOutputPort())
    msgs = Messages(m)
    m.SetSampleDistance(float("nan"))
    win.Render()
    check(msgs.said("SampleDistance") and m.GetLastTriangleCount() == 0,
          "mapper: a NaN SampleDistance is an error and nothing is drawn")
    m.SetSampleDistance(0.05)
    m.SetModeToBoundarySubdivision()
    m.SetSubdivisionDepth(8)
    m.SetMaximumSliceTriangles(20000)
    msgs.clear()
    ren.ResetCamera()
    win.Render()
    check(m.GetLastShallowSlices() > 0 and m.GetLastTriangleCount() <= 20000 and
          m.GetLastTriangleCount() > 0 and msgs.said("MaximumSliceTriangles", warnings=True),
          "mapper: SubdivisionDepth 8 stays within MaximumSliceTriangles (%d triangles, %d "
          "shallow slices) with a warning" % (m.GetLastTriangleCount(), m.GetLastShallowSlices()))
    # ADAPTIVE: a bad tau or frame-time target is an error and keeps the last value; a
    # picture is still drawn with the kept tau.
    m.SetModeToAdaptive()
    for bad in (0.0, -1.0, float("nan"), float("inf")):
        msgs.clear()
        m.SetTau(bad)
        check(msgs.said("Tau must be a positive, finite number") and m.GetTau() == 1.0,
              "mapper: Tau %r is an error, Tau stays 1" % bad)
    for bad in (-1.0, float("nan")):
        msgs.clear()
        m.SetFrameTimeTarget(bad)
        check(msgs.said("FrameTimeTarget must be") and m.GetFrameTimeTarget() == 0.0,
              "mapper: FrameTimeTarget %r is an error, it stays 0" % bad)
    win.Render()
    check(m.GetLastTriangleCount() > 0 and 0.0 < m.GetLastAdaptiveDeviation() <= 1.0,
          "mapper: ADAPTIVE draws with the kept tau (deviation %g px)"
          % m.GetLastAdaptiveDeviation())
    m.ReleaseGraphicsResources(win)


def write_grid(path, position, n=6):
    g = vtkStructuredGrid()
    g.SetDimensions(n, n, n)
    p, v = vtkPoints(), vtkFloatArray()
    p.SetDataTypeToDouble()  # (1e8 + 1 in single precision is 1e8)
    v.SetName("Velocity")
    v.SetNumberOfComponents(3)
    for k in range(n):
        for j in range(n):
            for i in range(n):
                p.InsertNextPoint(*position(i, j, k))
                v.InsertNextTuple3(1.0, 0.3 * math.sin(j), 0.2)
    g.SetPoints(p)
    g.GetPointData().AddArray(v)
    w = vtkXMLStructuredGridWriter()
    w.SetDataModeToBinary()  # ParaView 5.11 on Debian reads no appended data
    w.SetFileName(path)
    w.SetInputData(g)
    check(w.Write() == 1, "wrote the test grid " + os.path.basename(path))


def run(args, timeout=240):
    p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout)
    return p.returncode, p.stdout.decode("utf-8", "replace")


def program_cases():
    if os.path.isdir(WORK):
        shutil.rmtree(WORK)
    os.makedirs(WORK)
    w = lambda *p: os.path.join(WORK, *p)
    write_grid(w("point.vts"), lambda i, j, k: (1.0, 2.0, 3.0))
    write_grid(w("coplanar.vts"), lambda i, j, k: (i, j + 0.1 * i, 0.0))
    write_grid(w("box.vts"), lambda i, j, k: (i, j, k))
    write_grid(w("far.vts"), lambda i, j, k: (i + 1e8, j - 1e8, k + 1e8))
    a_file = w("a-file")
    open(a_file, "w").close()
    for d in ("png-dir/curviflow.png", "report-dir/render-report.txt", "tex-dir/cspace.vtm"):
        os.makedirs(w(d))
    small = ["--size", "64", "48", "--steps", "2", "--factor", "1"]
    # A PLOT3D grid whose header asks for 60000^3 nodes (VTK's reader aborted: exit 134); an
    # XML grid whose extents do.
    with open(w("huge.xyz"), "wb") as f:
        f.write(struct.pack("<6i", 12, 60000, 60000, 60000, 12, 0))
    with open(w("small.q"), "wb") as f:
        f.write(struct.pack("<12i", 12, 2, 2, 2, 12, 16, 0, 0, 0, 0, 16, 160))
    with open(w("box.vts")) as f:
        text = f.read()
    with open(w("huge.vts"), "w") as f:
        f.write(re.sub('Extent="[^"]*"', 'Extent="0 59999 0 59999 0 59999"', text))
    # (name, command, expected message; every case must exit non-zero without "wrote:")
    cases = [
        ("render --out is a file", [RENDER] + small + ["--out", a_file],
         "cannot create the output folder"),
        ("render --out cannot be made", [RENDER] + small + ["--out", "/proc/curviflow-out"],
         "cannot create the output folder"),
        ("render picture cannot be written", [RENDER] + small + ["--out", w("png-dir")],
         "cannot write .*curviflow.png"),
        ("render report cannot be written", [RENDER] + small + ["--out", w("report-dir")],
         "cannot write .*render-report.txt"),
        ("render C-Space texture cannot be written",
         [RENDER] + small + ["--out", w("tex-out"), "--save-textures", w("tex-dir")],
         "cannot write .*cspace.vtm"),
        ("PLOT3D header asks for 60000^3 nodes",
         [RENDER] + small + ["--xyz", w("huge.xyz"), "--q", w("small.q"), "--out", w("o")],
         r"huge.xyz is damaged or truncated: its header asks for 1 grid of 60000 x 60000 x 60000 "
         r"nodes \(Fortran records, little-endian, 3D\), at least 2.592e\+15 bytes, but the file "
         r"holds 24 bytes"),
        ("XML extents ask for 60000^3 nodes",
         [RENDER] + small + ["--data", w("huge.vts"), "--out", w("o")],
         r"huge.vts: its header asks for 2.16e\+14 nodes, which need .* GiB of memory to read, "
         r"more than this machine's"),
        ("--steps abc", [RENDER, "--steps", "abc"], "--steps needs an integer, not 'abc'"),
        ("--size --out X", [RENDER, "--size", "--out", "X"], "--size needs an integer"),
        ("--size 0 0", [RENDER, "--size", "0", "0"], r"--size \(width\) 0 is out of range"),
        ("--size 100000 100000", [RENDER, "--size", "100000", "100000"],
         r"--size \(width\) 100000 is out of range: give a value in \[16, 8192\]"),
        ("--steps -1", [RENDER, "--steps", "-1"], "--steps -1 is out of range"),
        ("--steps 1000000000", [RENDER, "--steps", "1000000000"], r"--steps 1e\+09 is out of range"),
        ("--samples 100000000", [RENDER, "--samples", "100000000"],
         r"--samples 1e\+08 is out of range"),
        ("--depth 9", [RENDER, "--mode", "boundary", "--depth", "9"], "--depth 9 is out of range"),
        ("--cluster 1000000 2 2", [RENDER, "--cluster", "1000000", "2", "2"],
         r"--cluster \(i\) 1e\+06 is out of range"),
        ("--factor 0", [RENDER, "--factor", "0"], "--factor 0 is out of range"),
        ("--zoom nan", [RENDER, "--zoom", "nan"], "--zoom needs a finite number"),
        ("--rake nan", [RENDER, "--rake", "nan", "0", "0", "1", "1", "1"],
         "--rake needs a finite number"),
        ("inverted --dye-box", [RENDER, "--dye-box", "5", "2", "0", "1", "0", "1"],
         "--dye-box is empty or inverted along axis 0"),
        ("--mode nonsense", [RENDER, "--mode", "nonsense"], "--mode"),
        ("--tau 0", [RENDER, "--mode", "adaptive", "--tau", "0"], "--tau 0 is out of range"),
        ("--tau nan", [RENDER, "--mode", "adaptive", "--tau", "nan"], "--tau needs a finite"),
        ("--frame-time -1", [RENDER, "--mode", "adaptive", "--frame-time", "-1"],
         "--frame-time -1 is out of range"),
        ("--frame-time without adaptive", [RENDER, "--frame-time", "0.5"],
         "--frame-time chooses the adaptive mode's tau: give --mode adaptive"),
        ("--backend fast", [RENDER, "--backend", "fast"], "--backend is auto, gpu or cpu, not 'fast'"),
        ("unknown option", [RENDER, "--no-such-option"], "unknown option '--no-such-option'"),
        ("all points identical", [RENDER, "--data", w("point.vts")] + small + ["--out",
                                                                              w("o-point")],
         "the grid has no volume: all 125 cells are degenerate"),
        ("a coplanar 3D grid", [RENDER, "--data", w("coplanar.vts")] + small + ["--out",
                                                                               w("o-plane")],
         "the grid has no volume"),
        ("a missing file", [RENDER, "--data", w("missing.vts")], "no such file"),
    ]
    for name, cmd, expected in cases:
        rc, out = run(cmd)
        check(rc != 0 and re.search(expected, out) is not None and "wrote:" not in out,
              "program: %s -> exit %d, says '%s'" % (name, rc, expected))
    # A missing parent folder is made; a grid far from the origin renders as at the origin.
    rc, out = run([RENDER] + small + ["--out", w("new", "deeper", "out")])
    check(rc == 0 and os.path.isfile(w("new", "deeper", "out", "curviflow.png")),
          "program: --out with missing parents is made (exit %d)" % rc)
    pictures = []
    for name in ("box", "far"):
        rc, out = run([RENDER, "--data", w(name + ".vts"), "--out", w("o-" + name),
                       "--backend", "cpu"] + small)
        check(rc == 0, "program: %s.vts renders (exit %d)" % (name, rc))
        pictures.append(pixels(w("o-" + name, "curviflow.png"))[0] if rc == 0 else [])
    if all(pictures):
        diff = sum(abs(a - b) for a, b in zip(*pictures)) / len(pictures[0])
        check(len(pictures[0]) == len(pictures[1]) and diff < 1.0,
              "program: a grid translated by 1e8 renders as at the origin (mean %.3f levels)"
              % diff)


library_cases()
program_cases()
print("\nelsewhere in the suite: Xvfb resets (Example-curviflow-render-xvfb-reset); reference "
      "cycles (TestGPUContext, Python-TestSliceMapper); std::bad_alloc (TestTextureAdvection); "
      "large coordinates in pictures (TestSliceMapperLargeCoordinates); random grids "
      "(TestFuzzPipeline); 1,000 frames (TestAnimationSoak)")
sys.exit(1 if failures else 0)
