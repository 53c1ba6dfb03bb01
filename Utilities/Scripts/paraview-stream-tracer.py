# SPDX-License-Identifier: BSD-3-Clause
"""ParaView's own answer for comparison: the blunt fin with ParaView's Stream Tracer (a point
cloud of seeds in front of the fin, RK4-5), the plugin's walls as the body, the camera and
colours of Examples/Python/curviflow_paraview.py.

    xvfb-run -a pvpython Utilities/Scripts/paraview-stream-tracer.py \\
        [--plugin build/lib/curviflow/plugins/CurviFlow/CurviFlow.so] [--data ../shared/data] \\
        [--out docs/paraview-streamtracer-bluntfin.png]
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "Examples", "Python"))
import hold_display  # noqa: E402

hold_display.hold()

from paraview.simple import (  # noqa: E402
    ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, GetScalarBar, LoadPlugin,
    PLOT3DReader, Render, SaveScreenshot, Show, StreamTracer)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plugin", default=os.path.join(
        ROOT, "build", "lib", "curviflow", "plugins", "CurviFlow", "CurviFlow.so"))
    ap.add_argument("--data", default=os.path.join(ROOT, "..", "shared", "data"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "paraview-streamtracer-bluntfin.png"))
    args = ap.parse_args()
    xyz = os.path.join(args.data, "bluntfin", "bluntfinxyz.bin")
    q = os.path.join(args.data, "bluntfin", "bluntfinq.bin")
    for path in (args.plugin, xyz, q):
        if not os.path.exists(path):
            sys.exit(f"paraview-stream-tracer: {path} does not exist")
    LoadPlugin(args.plugin, remote=False, ns=globals())
    fin = PLOT3DReader(FileName=xyz, QFileName=[q], AutoDetectFormat=1)
    fin.Functions = [200]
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

    lines = StreamTracer(Input=fin, SeedType="Point Cloud")
    lines.Vectors = ["POINTS", "Velocity"]
    lines.SeedType.Center = [-1.0, 2.0, 1.5]
    lines.SeedType.Radius = 1.5
    lines.SeedType.NumberOfPoints = 200
    lines.MaximumStreamlineLength = 30.0
    shown = Show(lines, view)
    ColorBy(shown, ("POINTS", "Velocity", "Magnitude"))
    lut = GetColorTransferFunction("Velocity")
    lut.ApplyPreset("Turbo", True)
    lut.RescaleTransferFunction(0.0, 3.2)
    bar = GetScalarBar(lut, view)
    bar.Title = "speed"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
    shown.SetScalarBarVisibility(view, True)
    view.CameraPosition = [-1.5, 14.0, 7.0]
    view.CameraFocalPoint = [2.5, 4.0, 2.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    Render(view)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    SaveScreenshot(args.out, view, ImageResolution=[800, 500])
    print("wrote", args.out)


if __name__ == "__main__":
    main()
