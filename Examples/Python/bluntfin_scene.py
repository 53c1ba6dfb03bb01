# SPDX-License-Identifier: BSD-3-Clause
"""The blunt fin's ParaView scene shared by Examples/Python/curviflow_paraview.py and
Utilities/Scripts/paraview-stream-tracer.py (so that their pictures compare): the arguments,
the plugin, the reader, a white view, a grey body (the plugin's Curvilinear Walls, or the
representation's own walls), colours by the speed with a legend, the camera, the PNG (written
whole or not at all: safe_png.py). Import it before paraview.simple is used: it holds the X
display first (hold_display.py)."""
import argparse
import os
import sys

import hold_display
import safe_png

hold_display.hold()  # before ParaView opens any window (an X server without -noreset)

from paraview.simple import (  # noqa: E402
    ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, GetScalarBar, LoadPlugin,
    PLOT3DReader, Render, SaveScreenshot, Show)

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
SIZE = [800, 500]
SPEED_RANGE = (0.0, 3.2)  # the blunt fin's speeds (|velocity| up to 3.12)
WALL_COLOR = [0.55, 0.55, 0.6]  # the body's grey in both pictures


def arguments(description, png, extra=None):
    """--plugin, --data and --out (default out/PNG), and what @p extra adds to the parser."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("--plugin", default=os.path.join(
        ROOT, "build", "lib", "curviflow", "plugins", "CurviFlow", "CurviFlow.so"))
    ap.add_argument("--data", default=os.path.join(ROOT, "..", "shared", "data"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", png))
    if extra:
        extra(ap)
    return ap.parse_args()


def open_scene(args, program, walls=True):
    """The plugin loaded, the blunt fin read (velocity = momentum / density), a white view and
    (with @p walls) the plugin's Curvilinear Walls in grey: (fin, view). Exits naming a missing
    file."""
    xyz = os.path.join(args.data, "bluntfin", "bluntfinxyz.bin")
    q = os.path.join(args.data, "bluntfin", "bluntfinq.bin")
    for path in (args.plugin, xyz, q):
        if not os.path.exists(path):
            sys.exit(f"{program}: {path} does not exist")
    LoadPlugin(args.plugin, remote=False, ns=globals())  # (its proxies' functions come here)
    fin = PLOT3DReader(FileName=xyz, QFileName=[q], AutoDetectFormat=1)
    fin.Functions = [200]
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = SIZE
    view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    view.OrientationAxesVisibility = 0
    if walls:
        surface = globals()["CurvilinearWalls"](Input=fin)
        surface.Vectors = ["POINTS", "Velocity"]
        body = Show(surface, view)
        ColorBy(body, None)
        body.DiffuseColor = WALL_COLOR
    return fin, view


def colour_by_speed(rep, view):
    """@p rep coloured by |velocity| (Turbo) with the legend "speed"."""
    ColorBy(rep, ("POINTS", "Velocity", "Magnitude"))
    lut = GetColorTransferFunction("Velocity")
    lut.ApplyPreset("Turbo", True)
    lut.RescaleTransferFunction(*SPEED_RANGE)
    bar = GetScalarBar(lut, view)
    bar.Title = "speed"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
    rep.SetScalarBarVisibility(view, True)


def save(view, out):
    """The camera on the fin from the side of the flow, rendered, written to @p out."""
    view.CameraPosition = [-1.5, 14.0, 7.0]
    view.CameraFocalPoint = [2.5, 4.0, 2.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    Render(view)
    if not safe_png.write_png(out, lambda path: SaveScreenshot(path, view, ImageResolution=SIZE)):
        print("cannot write", out, file=sys.stderr, flush=True)
        os._exit(1)  # (pvpython 5.11 fails in its teardown after sys.exit once a view rendered)
    print("wrote", out)
