# SPDX-License-Identifier: BSD-3-Clause
"""The first click in ParaView: a data set opened, its representation switched to "Curvilinear
Texture Advection" and nothing else (ParaView's camera, the representation's defaults: the
texture sized from the view, the walls drawn; in the GUI the plugin moves the camera to the
body as curviflow-render frames it), on every shared data set and on a synthetic
graded grid (the plugin's Curvilinear Flow Source: the delta wing, graded 1e4 : 1 towards the
wing, a singular apex line, two leading-edge vortices). For each, asserts what a viewer needs:

- the body: the walls change at least MinWalls of the view (against the same view without them);
- the flow: the texture (walls off) lights at least MinLit of the view;
- no blocks: the texture at its default size and twice as fine, both at BlockSteps steps,
  averaged over Cell x Cell pixel tiles: over the tiles lit in either, their mean difference is
  at most MaxBlockRatio of their mean signal (the noise's spots move with the texture's size,
  the picture's structure must not; 0.34 to 0.72 at the defaults, 0.87 to 0.99 for a texture of
  0.25 or 0.5 texels per cell against one twice as fine, measured 2026-12-24 on the 2-core VM);
- the representation says what it chose (the PipelineReport property);
- in the GUI, the camera is the representation's BodyView (the view that sees the body);
- the same defaults as curviflow-render: on the blunt fin at one texel per cell on the CPU, the
  two reports give the same texture, flow scales, step, trail and seeds.

Writes OUT_DIR/first-click-CASE.png (the first picture) and OUT_DIR/streamtracer-CASE.png
(ParaView's Stream Tracer at its defaults, the same view, to look at beside it).

    pvpython TestPluginFirstClick.py PLUGIN_FILE DATA_DIR OUT_DIR CURVIFLOW_RENDER [CASE ...]
    CURVIFLOW_PLUGIN_TEST_ARGS="PLUGIN_FILE|DATA_DIR|OUT_DIR|CURVIFLOW_RENDER" \\
        paraview --script=TestPluginFirstClick.py --exit

Without the shared data only the synthetic grid runs.
"""
import os
import re
import sys

import numpy as np

try:
    import plugin_test_display  # noqa: F401 (holds the X display: plugin_test_display.py)
except ImportError:
    pass  # (the GUI, through --script: Qt holds its display)

from paraview.simple import (Delete, GetActiveViewOrCreate, Hide, LoadPlugin, PLOT3DReader,
                             Render, ResetCamera, SaveScreenshot, Show, StreamTracer)

Size = [480, 360]
MinWalls = 0.05       # share of the view the walls must change
MinLit = 0.05         # share of the view the texture must light
MaxLevels = 8         # a pixel differs beyond this many levels in a channel
Cell = 32             # the tiles (pixels) over which the block check averages
MaxBlockRatio = 0.8   # the tiles' mean difference over their mean signal, against twice as fine
BlockSteps = 20       # the steps of the two block-check pictures (the test's time)
GUI = False           # run by the GUI (its components frame the body)

# (name, PLOT3D grid, PLOT3D solution) under DATA_DIR
PLOT3D = [("bluntfin", "bluntfin/bluntfinxyz.bin", "bluntfin/bluntfinq.bin"),
          ("combustor", "combustor/combxyz.bin", "combustor/combq.bin"),
          ("loxpost", "lox_post/postxyz.bin", "lox_post/postq.bin"),
          ("twoblockfin", "bluntfin_multiblock/multi-bin.xyz", "bluntfin_multiblock/multi-bin.q")]


def fail(why):
    print("FAIL:", why, flush=True)
    if not os.environ.get("CURVIFLOW_FIRST_CLICK_MEASURE"):  # (measuring: go on)
        sys.exit(1)


def pixels(png):
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    r = vtkPNGReader()
    r.SetFileName(png)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    return vtk_to_numpy(img.GetPointData().GetScalars()).astype(float).reshape(h, w, -1)[:, :, :3]


def differs(a, b):
    """The share of pixels where @p a and @p b differ beyond MaxLevels."""
    return float((abs(a - b).max(axis=2) > MaxLevels).mean())


def lit(a):
    """The share of pixels unlike the corner's background."""
    return float((abs(a - a[0, 0]).max(axis=2) > MaxLevels).mean())


def tiles(a):
    h, w = (a.shape[0] // Cell) * Cell, (a.shape[1] // Cell) * Cell
    return a[:h, :w].reshape(h // Cell, Cell, w // Cell, Cell, 3).mean(axis=(1, 3))


def open_case(name, data):
    """The case's reader (None when its files are missing)."""
    if name == "deltawing":
        return globals()["CurvilinearFlowSource"](  # (the plugin's source)
Case="Delta wing with leading-edge vortices",
                                     Dimensions=[21, 33, 33], WallGradingRatio=1e4)
    for case, xyz, q in PLOT3D:
        if case == name:
            xyz, q = os.path.join(data, xyz), os.path.join(data, q)
            if not (os.path.exists(xyz) and os.path.exists(q)):
                return None
            reader = PLOT3DReader(FileName=xyz, QFileName=[q], AutoDetectFormat=1)
            reader.Functions = [200]  # (velocity)
            return reader
    fail("no case " + name)


def shot(view, out, name):
    Render(view)
    png = os.path.join(out, name + ".png")
    SaveScreenshot(png, view, ImageResolution=Size)
    return png


def report_of(rep):
    rep.UpdatePropertyInformation()
    prop = rep.SMProxy.GetProperty("PipelineReport")
    return prop.GetElement(0) if prop and prop.GetNumberOfElements() else ""


def first_click(name, source, out):
    view = GetActiveViewOrCreate("RenderView")  # (the GUI's: a view in its layout)
    view.ViewSize = Size
    rep = Show(source, view)
    ResetCamera(view)  # (as Apply does for the first data set shown)
    Render(view)
    rep.Representation = "Curvilinear Texture Advection"
    rep.UpdatePropertyInformation()
    body = [float(v) for v in rep.GetProperty("BodyView")]
    if GUI:
        # The GUI's component moved the camera to the body (the view curviflow-render frames).
        camera = [float(v) for v in list(view.CameraPosition) + list(view.CameraFocalPoint)]
        if not any(body) or max(abs(a - b) for a, b in zip(camera, body[:6])) > 1e-6:
            fail(f"{name}: the GUI did not move the camera to the body view {body}: {camera}")
    first = pixels(shot(view, out, "first-click-" + name))
    report = report_of(rep)
    size = re.search(r"texture \(C-Space\): ([^\n]*)", report)
    factors = re.search(r"texture size: +factors ([0-9.e+-]+) x ([0-9.e+-]+) x ([0-9.e+-]+)",
                        report)
    if not size or not factors:
        fail(f"{name}: the PipelineReport does not say the texture's size:\n{report}")
    print(f"{name}: texture {size.group(1)}; {factors.group(0)}")

    rep.ShowWalls = 0
    bare = pixels(shot(view, out, "no-walls-" + name))
    walls, flow = differs(first, bare), lit(bare)
    print(f"{name}: the walls change {100 * walls:.1f} % of the view, the texture lights "
          f"{100 * flow:.1f} %", flush=True)
    if walls < MinWalls:
        fail(f"{name}: the walls show on {100 * walls:.1f} % of the view (< {100 * MinWalls:.0f} %)")
    if flow < MinLit:
        fail(f"{name}: the texture lights {100 * flow:.1f} % of the view (< {100 * MinLit:.0f} %)")

    # No blocks: the default size against twice as fine (every axis at least twice).
    rep.AdvectionSteps = BlockSteps
    coarse = tiles(pixels(shot(view, out, "coarse-" + name)))
    rep.TextureSamplingFactor = 2.0 * max(float(f) for f in factors.groups())
    fine = tiles(pixels(shot(view, out, "fine-" + name)))
    background = bare[0, 0]
    signal = np.maximum(abs(coarse - background).max(axis=2), abs(fine - background).max(axis=2))
    lit_tiles = signal > MaxLevels
    ratio = float(abs(coarse - fine).max(axis=2)[lit_tiles].mean() / signal[lit_tiles].mean())
    print(f"{name}: default against twice as fine over {lit_tiles.sum()} lit {Cell} px tiles: "
          f"mean difference {ratio:.2f} of the mean signal", flush=True)
    if ratio > MaxBlockRatio:
        fail(f"{name}: the default texture's picture differs from one twice as fine by {ratio:.2f} "
             f"of its signal over {Cell} px tiles (> {MaxBlockRatio}): blocks")

    # ParaView's Stream Tracer at its defaults in the same view, to look at beside it.
    Hide(source, view)
    lines = StreamTracer(Input=source, SeedType="Point Cloud")
    Show(lines, view)
    shot(view, out, "streamtracer-" + name)
    Delete(lines)
    Delete(source)


def report_lines(text):
    """The report's lines that the defaults decide, by their labels (the texture, the flow's
    scales, the step and the trail without the backend's timings, the seeds)."""
    lines = {}
    for line in text.splitlines():
        label, _, value = line.partition(":")
        if label in ("texture (C-Space)", "flow scales", "seeds"):
            lines[label] = value.strip()
        elif label == "advection":
            lines[label] = re.sub(r", on the [GC]PU[^,]*(\([^)]*\))?", "", value.strip())
    return lines


def check_same_as_render(render, data, out):
    """The representation and curviflow-render on the blunt fin with nothing but the file (a
    fixed texture size, one texel per cell, and the CPU, for a result that does not depend on
    this machine's timings): the same texture, flow scales, step, trail and seeds."""
    import subprocess
    xyz, q = (os.path.join(data, f) for f in PLOT3D[0][1:])
    if not os.path.exists(xyz):
        return
    fin = open_case("bluntfin", data)
    view = GetActiveViewOrCreate("RenderView")
    rep = Show(fin, view)
    rep.Representation = "Curvilinear Texture Advection"
    rep.TextureSamplingFactor = 1
    rep.AdvectionBackend = "CPU"
    Render(view)
    ours = report_lines(report_of(rep))
    Delete(fin)
    r = subprocess.run([render, "--xyz", xyz, "--q", q, "--factor", "1", "--backend", "cpu",
                        "--size", str(Size[0]), str(Size[1]), "--out",
                        os.path.join(out, "render-same")], capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"curviflow-render: exit {r.returncode}: {r.stderr[-500:]}")
    theirs = report_lines(r.stdout)
    for label in ("texture (C-Space)", "flow scales", "advection", "seeds"):
        if label not in ours or ours.get(label) != theirs.get(label):
            fail(f"the representation's {label} is not curviflow-render's:\n  ParaView: "
                 f"{ours.get(label)}\n  curviflow-render: {theirs.get(label)}")
        print(f"{label}: the same in ParaView and curviflow-render ({ours[label][:60]}...)")


def main():
    global GUI
    if len(sys.argv) < 2 and os.environ.get("CURVIFLOW_PLUGIN_TEST_ARGS"):
        GUI = True
        sys.argv = [sys.argv[0] if sys.argv else "paraview"] + \
            os.environ["CURVIFLOW_PLUGIN_TEST_ARGS"].split("|")
    if len(sys.argv) < 5:
        sys.exit("usage: TestPluginFirstClick.py PLUGIN_FILE DATA_DIR OUT_DIR CURVIFLOW_RENDER "
                 "[CASE ...]")
    plugin, data, out, render = sys.argv[1:5]
    cases = sys.argv[5:] or [c[0] for c in PLOT3D] + ["deltawing"]
    os.makedirs(out, exist_ok=True)
    LoadPlugin(plugin, remote=False, ns=globals())
    for name in cases:
        source = open_case(name, data)
        if source is None:
            print(f"{name}: no data in {data}: skipped")
            continue
        first_click(name, source, out)
    check_same_as_render(render, data, out)
    print("PASS", flush=True)


if __name__ == "__main__":
    main()
