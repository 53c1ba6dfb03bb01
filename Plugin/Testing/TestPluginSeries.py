# SPDX-License-Identifier: BSD-3-Clause
"""pvpython test of the representation on a time series: an analytic double gyre written by
curviflow-series as a .pvd, read by ParaView's own PVD reader, shown as "Curvilinear Texture
Advection". ParaView's animation time drives the advection through physical time:

- the report (PipelineReport) says the series was advected to the view's time;
- stepping the time forward continues the advection (the report says "continued") and changes
  the picture;
- stepping back restarts from the series' start (the documented policy: "from the start") and
  gives the picture of a fresh run to that time, within the image tolerance.

    pvpython TestPluginSeries.py PLUGIN_FILE CURVIFLOW_SERIES OUT_DIR
    CURVIFLOW_PLUGIN_TEST_ARGS="PLUGIN_FILE|CURVIFLOW_SERIES|OUT_DIR" \
        paraview --script=TestPluginSeries.py --exit
"""
import os
import re
import subprocess
import sys

try:
    import plugin_test_display  # noqa: F401 (holds the X display)
except ImportError:
    pass  # (the GUI, through --script: Qt holds its display)

from paraview.simple import (GetActiveViewOrCreate, GetAnimationScene, LoadPlugin,
                             PVDReader, Render, SaveScreenshot, Show, ColorBy, Delete)
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy

Size = [400, 300]
MinChanged = 0.01  # share of pixels a time step forward must change
MaxLevels = 8      # a pixel counts as different beyond this many levels
MaxShare = 0.01    # share of such pixels allowed between a restart and a fresh run


def fail(why):
    print("FAIL:", why)
    sys.exit(1)


def pixels(png):
    r = vtkPNGReader()
    r.SetFileName(png)
    r.Update()
    image = r.GetOutput()
    return vtk_to_numpy(image.GetPointData().GetScalars()).astype(int)


def differing(a, b):
    return float((abs(a - b).max(axis=1) > MaxLevels).mean())


def report_of(rep):
    rep.UpdatePropertyInformation()
    prop = rep.SMProxy.GetProperty("PipelineReport")
    return prop.GetElement(0) if prop and prop.GetNumberOfElements() else ""


def shot(view, rep, scene, time, out, name):
    if scene:
        scene.AnimationTime = time
    else:
        view.ViewTime = time  # (the GUI: what its time toolbar sets; a script's scene time hangs it)
    Render(view)
    png = os.path.join(out, name + ".png")
    SaveScreenshot(png, view, ImageResolution=Size)
    report = report_of(rep)
    line = next((l for l in report.splitlines() if l.startswith("unsteady:")), "")
    print(f"t = {time}: {line}", flush=True)
    if not line:
        fail(f"no unsteady line in the report at t = {time}:\n{report}")
    reached = re.search(r"advected (\S+) -> (\S+) ", line)
    if not reached or abs(float(reached.group(2)) - time) > 1e-9:
        fail(f"the report does not say the texture was advected to {time}: {line}")
    return pixels(png), line


def show(series, view):
    rep = Show(series, view)
    rep.Representation = "Curvilinear Texture Advection"
    rep.AdvectionBackend = "CPU"
    rep.TextureSamplingFactor = 2
    ColorBy(rep, ("POINTS", "Velocity", "Magnitude"))
    view.CameraPosition = [1.0, 0.5, 4.0]
    view.CameraFocalPoint = [1.0, 0.5, 0.1]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    return rep


def main():
    # The GUI (paraview --script=THIS --exit) passes no arguments: they come from the
    # environment, '|'-separated.
    args = [a for a in sys.argv[1:] if a]
    gui = not args and bool(os.environ.get("CURVIFLOW_PLUGIN_TEST_ARGS"))
    if gui:
        args = os.environ["CURVIFLOW_PLUGIN_TEST_ARGS"].split("|")
    if len(args) != 3:
        fail("usage: pvpython TestPluginSeries.py PLUGIN_FILE CURVIFLOW_SERIES OUT_DIR")
    plugin, writer, out = args
    os.makedirs(out, exist_ok=True)
    pvd = os.path.join(out, "gyre", "gyre.pvd")
    subprocess.run([writer, "--case", "double-gyre", "--dims", "41", "21", "3", "--steps", "11",
                    "--out", pvd], check=True, stdout=subprocess.DEVNULL)
    LoadPlugin(plugin, remote=False, ns=globals())
    series = PVDReader(FileName=pvd)
    scene = None if gui else GetAnimationScene()
    if not gui:
        scene.UpdateAnimationUsingDataTimeSteps()  # (the GUI's time keeper does; this call hangs it)
    if list(series.TimestepValues)[-1] != 5.0:
        fail(f"the PVD reader's times: {list(series.TimestepValues)}")
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = Size
    view.OrientationAxesVisibility = 0
    rep = show(series, view)
    early, _ = shot(view, rep, scene, 1.0, out, "series-t1")
    later, line = shot(view, rep, scene, 2.5, out, "series-t2.5")
    if "continued" not in line:
        fail(f"stepping forward did not continue the advection: {line}")
    changed = differing(early, later)
    print(f"t = 1 -> 2.5 changes {100 * changed:.1f} % of the pixels", flush=True)
    if changed < MinChanged:
        fail(f"stepping the time forward changed only {100 * changed:.2f} % of the pixels")
    back, line = shot(view, rep, scene, 1.0, out, "series-back-t1")
    if "from the start" not in line:
        fail(f"stepping back did not restart from the series' start: {line}")
    share = differing(early, back)
    print(f"back at t = 1: {100 * share:.2f} % of the pixels differ from the first run", flush=True)
    if share > MaxShare:
        fail(f"back at t = 1 the picture differs from the first run's in {100 * share:.2f} %")
    Delete(rep)
    print("PASS")


if __name__ == "__main__":
    main()
