# SPDX-License-Identifier: BSD-3-Clause
"""The representation under MPI gives one process's picture (pvbatch under mpiexec, or pvpython
connected to an MPI pvserver). Three scenes, each with the advection on (CPU, 20 steps):

- the blunt fin (PLOT3D; ParaView's reader gives each rank a slab of the grid),
- the two-block fin (PLOT3D multi-grid: blocks and pieces together),
- an O-grid annulus cut along its angle into pieces whose boxes overlap (a .pvts this script
  writes, 6 pieces, so that the ranks hold different numbers of them, one rank none at 4+),
- a time series: the plugin's Curvilinear Flow Source's double gyre (11 stored steps, each
  rank generating its piece of each), advected through physical time to the animation time 2.

Each picture is written to OUT_DIR/<scene>-<LABEL>.png. With REFERENCE_DIR (the 1-rank run's
OUT_DIR) every picture is compared with the reference's: at most MaxLevels grey levels on any
pixel and under MaxShare of the pixels different at all, else the test fails.

    mpiexec -np N pvbatch TestPluginMPI.py PLUGIN_FILE DATA_DIR OUT_DIR LABEL [REFERENCE_DIR]
    pvpython TestPluginMPI.py --server HOST:PORT PLUGIN_FILE DATA_DIR OUT_DIR LABEL [REFERENCE_DIR]

The texture's size is fixed (TextureSamplingFactor 1: the scenes stay small; the automatic
size follows a rule that the load does not change, TestPluginSamePicture.py) and FXAA is off
(ParaView smooths each rank's image before compositing them, which changes edges by up to ~70
levels).
Exits 125 (skipped) without the data.
"""
import os
import sys

try:
    import plugin_test_display  # noqa: F401 (holds the X display: plugin_test_display.py)
except ImportError:
    pass

from TestPluginRepresentation import pixels  # noqa: E402 (the PNG's RGBA values)

MaxLevels = 2     # grey levels any pixel may differ by
MaxShare = 0.01   # share of pixels that may differ at all
Size = [240, 180]


def fail(why):
    print("FAIL:", why)
    sys.exit(1)


def annulus(out):
    """An O-grid annulus (periodic angle j, the longest axis) as a .pvts of 6 pieces cut along
    the angle: their bounding boxes overlap. Written by this (client) process."""
    from vtkmodules.vtkCommonDataModel import vtkStructuredGrid
    from vtkmodules.vtkCommonCore import vtkPoints, vtkFloatArray
    from vtkmodules.vtkIOParallelXML import vtkXMLPStructuredGridWriter
    import math
    ni, nj, nk = 12, 61, 8
    pts, vel = vtkPoints(), vtkFloatArray()
    vel.SetName("Velocity")
    vel.SetNumberOfComponents(3)
    for k in range(nk):
        for j in range(nj):
            t = 2 * math.pi * j / (nj - 1)
            for i in range(ni):
                r = 1.0 + 1.5 * (i / (ni - 1)) ** 1.5
                pts.InsertNextPoint(r * math.cos(t), r * math.sin(t), 0.25 * k)
                # a swirl with a radial and an axial part
                vel.InsertNextTuple3(-math.sin(t) + 0.2 * math.cos(t), math.cos(t) + 0.2 * math.sin(t),
                                     0.3 * math.sin(3 * t) * (1 - 0.5 * i / ni))
    g = vtkStructuredGrid()
    g.SetDimensions(ni, nj, nk)
    g.SetPoints(pts)
    g.GetPointData().AddArray(vel)
    path = os.path.join(out, "annulus.pvts")
    w = vtkXMLPStructuredGridWriter()
    w.SetFileName(path)
    w.SetInputData(g)
    w.SetController(None)  # (written here alone; under pvbatch the other ranks are not in Python)
    w.SetNumberOfPieces(6)
    w.SetStartPiece(0)
    w.SetEndPiece(5)
    if not w.Write():
        fail("cannot write " + path)
    return path


SeriesTime = 2.0  # the animation time the series scene is advected to


def scene(name, data, out, view):
    from paraview.simple import (PLOT3DReader, XMLPartitionedStructuredGridReader, Show,
                                 GetAnimationScene)
    if name == "series":
        src = CurvilinearFlowSource(Case=8, Dimensions=[41, 21, 3],  # noqa: F821 (the plugin's)
                                    NumberOfTimeSteps=11, TimeStepSpacing=0.5)
        scene = GetAnimationScene()
        scene.UpdateAnimationUsingDataTimeSteps()
        scene.AnimationTime = SeriesTime
    elif name == "annulus":
        src = XMLPartitionedStructuredGridReader(FileName=[annulus(out)])
    else:
        base = (os.path.join(data, "bluntfin", "bluntfin") if name == "fin"
                else os.path.join(data, "bluntfin_multiblock", "multi-bin"))
        xyz, q = (base + "xyz.bin", base + "q.bin") if name == "fin" else (base + ".xyz", base + ".q")
        src = PLOT3DReader(FileName=xyz, QFileName=[q], AutoDetectFormat=1)
        src.Functions = [200]
    rep = Show(src, view)
    rep.Representation = "Curvilinear Texture Advection"
    rep.AdvectionVectors = "Velocity"
    rep.AdvectionBackend = "CPU"
    rep.TextureSamplingFactor = 1
    rep.AdvectionSteps = 20
    view.ResetCamera()
    if name == "series":
        view.ViewTime = SeriesTime
    return src, rep


def main():
    args = sys.argv[1:]
    server = None
    if args and args[0] == "--server":
        server, args = args[1], args[2:]
    if len(args) not in (4, 5):
        sys.exit(__doc__)
    plugin, data, out, label = args[:4]
    reference = args[4] if len(args) == 5 else None
    if not os.path.exists(os.path.join(data, "bluntfin", "bluntfinxyz.bin")):
        print("SKIP: no blunt fin in", data)
        sys.exit(125)
    os.makedirs(out, exist_ok=True)
    from paraview.simple import (Connect, GetActiveViewOrCreate, Hide, LoadPlugin, Render,
                                 SaveScreenshot, servermanager)
    if server:
        host, port = server.split(":")
        Connect(host, int(port))
        LoadPlugin(plugin, remote=True, ns=globals())
    LoadPlugin(plugin, remote=False, ns=globals())
    ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
    print(f"{label}: {ranks} ranks")
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = Size
    view.OrientationAxesVisibility = 0
    view.UseFXAA = 0
    failures = []
    for name in ("fin", "two-block", "annulus", "series"):
        src, rep = scene(name, data, out, view)
        Render(view)
        rep.UpdatePropertyInformation()
        error = rep.GetProperty("PipelineError").GetData()
        if error:
            failures.append(f"{name}: {error}")
        if name == "series" and not server:  # (a client's representation runs no pipeline)
            report = rep.GetProperty("PipelineReport").GetData()
            line = next((l for l in report.splitlines() if l.startswith("unsteady:")), "")
            print(f"{name}: {line}")
            if f"-> {SeriesTime:g} " not in line:
                failures.append(f"{name}: not advected to t = {SeriesTime}: {line or report}")
        png = os.path.join(out, f"{name}-{label}.png")
        SaveScreenshot(png, view, ImageResolution=Size)
        Hide(src, view)
        a = pixels(png)[1]
        lit = float((abs(a[:, :3] - a[0, :3]).max(axis=1) > 8).mean())
        line = f"{name}: wrote {png} ({100 * lit:.1f} % lit)"
        if lit < 0.02:
            failures.append(f"{name}: only {100 * lit:.1f} % of the view lit")
        if reference:
            b = pixels(os.path.join(reference, f"{name}-1.png"))[1]
            d = abs(a[:, :3] - b[:, :3]).max(axis=1)
            share = float((d > 0).mean())
            line += f"; against one rank: max {d.max()} levels, {100 * share:.2f} % of pixels differ"
            if d.max() > MaxLevels or share >= MaxShare:
                failures.append(f"{name}: {ranks} ranks differ from one (max {d.max()} levels, "
                                f"{100 * share:.2f} % of pixels)")
        print(line)
    if failures:
        fail("; ".join(failures))
    print("PASS")


if __name__ == "__main__":
    main()
