# SPDX-License-Identifier: BSD-3-Clause
"""The blunt fin through ParaView (pvpython or pvbatch): the plugin's "Curvilinear Walls" as
the body, the grid shown with the "Curvilinear Texture Advection" representation, a legend,
and a PNG.

    xvfb-run -a pvpython Examples/Python/curviflow_paraview.py \\
        [--plugin build/lib/curviflow/plugins/CurviFlow/CurviFlow.so] [--data ../shared/data] \\
        [--out out/paraview-bluntfin.png]
"""
import argparse
import os
import sys

import hold_display

hold_display.hold()  # before ParaView opens any window (an X server without -noreset)

from paraview.simple import (  # noqa: E402
    ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, GetOpacityTransferFunction,
    GetScalarBar, LoadPlugin, PLOT3DReader, Render, SaveScreenshot, Show)

HERE = os.path.dirname(os.path.abspath(__file__))  # (holds hold_display.py too)
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plugin", default=os.path.join(
        ROOT, "build", "lib", "curviflow", "plugins", "CurviFlow", "CurviFlow.so"))
    ap.add_argument("--data", default=os.path.join(ROOT, "..", "shared", "data"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "paraview-bluntfin.png"))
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
    # White noise smeared along the flow by a few steps (a dense, LIC-like texture): longer
    # runs flush the noise out through the inflow, and moving spots fade below the opacity.
    rep.AdvectedTexture = "White noise"
    rep.AdvectionSteps = 12
    ColorBy(rep, ("POINTS", "Density"))
    lut = GetColorTransferFunction("Density")
    lut.ApplyPreset("Inferno (matplotlib)", True)
    lut.RescaleTransferFunction(0.0, 1.0)  # the advected texture's values
    pwf = GetOpacityTransferFunction("Density")
    pwf.Points = [0.0, 0.0, 0.5, 0.0, 0.6, 0.0, 0.5, 0.0, 1.0, 0.8, 0.5, 0.0]  # bright streaks
    pwf.RescaleTransferFunction(0.0, 1.0)
    bar = GetScalarBar(lut, view)
    bar.Title = "advected noise"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
    rep.SetScalarBarVisibility(view, True)

    view.CameraPosition = [-6.0, -16.0, 12.0]
    view.CameraFocalPoint = [2.5, 4.0, 2.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    Render(view)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    SaveScreenshot(args.out, view, ImageResolution=[800, 500])
    print("wrote", args.out)


if __name__ == "__main__":
    main()
