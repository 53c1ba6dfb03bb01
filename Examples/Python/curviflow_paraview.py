# SPDX-License-Identifier: BSD-3-Clause
"""The blunt fin through ParaView (pvpython or pvbatch): the plugin's "Curvilinear Walls" as
the body, the grid shown with the "Curvilinear Texture Advection" representation at its
defaults (noise spots along the walls and at the vortex cores, each leaving a fading streak
along the flow), coloured by the speed with ParaView's legend, and a PNG.

    xvfb-run -a pvpython Examples/Python/curviflow_paraview.py \\
        [--plugin build/lib/curviflow/plugins/CurviFlow/CurviFlow.so] [--data ../shared/data] \\
        [--out out/paraview-bluntfin.png] [--backend GPU|CPU]
"""
import argparse
import os
import sys

import hold_display

hold_display.hold()  # before ParaView opens any window (an X server without -noreset)

from paraview.simple import (  # noqa: E402
    ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, GetScalarBar, LoadPlugin,
    PLOT3DReader, Render, SaveScreenshot, Show)

HERE = os.path.dirname(os.path.abspath(__file__))  # (holds hold_display.py too)
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plugin", default=os.path.join(
        ROOT, "build", "lib", "curviflow", "plugins", "CurviFlow", "CurviFlow.so"))
    ap.add_argument("--data", default=os.path.join(ROOT, "..", "shared", "data"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "paraview-bluntfin.png"))
    ap.add_argument("--backend", default="GPU", choices=["GPU", "CPU"],
                    help="the advection's (default GPU; the CPU is faster on a software GL)")
    args = ap.parse_args()
    xyz = os.path.join(args.data, "bluntfin", "bluntfinxyz.bin")
    q = os.path.join(args.data, "bluntfin", "bluntfinq.bin")
    for path in (args.plugin, xyz, q):
        if not os.path.exists(path):
            sys.exit(f"curviflow_paraview: {path} does not exist")
    LoadPlugin(args.plugin, remote=False, ns=globals())
    fin = PLOT3DReader(FileName=xyz, QFileName=[q], AutoDetectFormat=1)
    fin.Functions = [200]  # velocity = momentum / density
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [800, 500]
    view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    view.OrientationAxesVisibility = 0

    walls = CurvilinearWalls(Input=fin)  # noqa: F821 (from the plugin)
    walls.Vectors = ["POINTS", "Velocity"]
    body = Show(walls, view)
    ColorBy(body, None)
    body.DiffuseColor = [0.55, 0.55, 0.6]

    rep = Show(fin, view)
    rep.Representation = "Curvilinear Texture Advection"
    rep.AdvectionVectors = "Velocity"
    rep.AdvectionBackend = args.backend
    ColorBy(rep, ("POINTS", "Velocity", "Magnitude"))
    lut = GetColorTransferFunction("Velocity")
    lut.ApplyPreset("Turbo", True)
    lut.RescaleTransferFunction(0.0, 3.2)
    bar = GetScalarBar(lut, view)
    bar.Title = "speed"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
    rep.SetScalarBarVisibility(view, True)

    view.CameraPosition = [-1.5, 14.0, 7.0]
    view.CameraFocalPoint = [2.5, 4.0, 2.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    Render(view)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    SaveScreenshot(args.out, view, ImageResolution=[800, 500])
    print("wrote", args.out)


if __name__ == "__main__":
    main()
