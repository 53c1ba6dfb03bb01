# SPDX-License-Identifier: BSD-3-Clause
"""ParaView's own answer for any structured grid file: ParaView's Stream Tracer (RK4-5) from a
line of seeds (what a ParaView user gives it), with the plugin's Curvilinear Walls as a grey
body, coloured by the speed, seen along a direction you give (by default from +z). For the
comparison beside curviflow-render's picture with --rake on the same file.

    xvfb-run -a pvpython Utilities/Scripts/paraview-stream-tracer-rake.py FILE.vts \\
        --line X0 Y0 Z0 X1 Y1 Z1 [--seeds 40] [--view DX DY DZ] [--up UX UY UZ] \\
        [--plugin build/lib/curviflow/plugins/CurviFlow/CurviFlow.so] [--out out/tracer.png]

The .vts must hold its data inline (ParaView 5.11 as Debian ships it reads no appended data).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "Examples", "Python"))
import hold_display  # noqa: E402

hold_display.hold()  # before ParaView opens any window

from paraview.simple import (  # noqa: E402
    ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, LoadPlugin, Render,
    ResetCamera, SaveScreenshot, Show, StreamTracer, XMLStructuredGridReader)

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("file")
    ap.add_argument("--line", type=float, nargs=6, required=True)
    ap.add_argument("--seeds", type=int, default=40)
    ap.add_argument("--view", type=float, nargs=3, default=(0.0, 0.0, 1.0))
    ap.add_argument("--up", type=float, nargs=3, default=(0.0, 1.0, 0.0))
    ap.add_argument("--array", default="Velocity")
    ap.add_argument("--size", type=int, nargs=2, default=(600, 450))
    ap.add_argument("--plugin", default=os.path.join(
        ROOT, "build", "lib", "curviflow", "plugins", "CurviFlow", "CurviFlow.so"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "paraview-stream-tracer-rake.png"))
    args = ap.parse_args()
    for path in (args.file, args.plugin):
        if not os.path.exists(path):
            sys.exit(f"paraview-stream-tracer-rake: {path} does not exist")
    LoadPlugin(args.plugin, remote=False, ns=globals())
    data = XMLStructuredGridReader(FileName=[args.file])
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = list(args.size)
    view.OrientationAxesVisibility = 0
    walls = globals()["CurvilinearWalls"](Input=data)
    walls.Vectors = ["POINTS", args.array]
    body = Show(walls, view)
    body.ColorArrayName = ["POINTS", ""]
    body.DiffuseColor = [0.75, 0.75, 0.75]
    lines = StreamTracer(Input=data, SeedType="Line")
    lines.Vectors = ["POINTS", args.array]
    lines.SeedType.Point1 = args.line[:3]
    lines.SeedType.Point2 = args.line[3:]
    lines.SeedType.Resolution = max(args.seeds - 1, 1)
    lines.MaximumStreamlineLength = 100.0
    rep = Show(lines, view)
    ColorBy(rep, ("POINTS", args.array, "Magnitude"))
    GetColorTransferFunction(args.array).ApplyPreset("Jet", True)
    rep.SetScalarBarVisibility(view, True)
    ResetCamera(view)
    focal = view.CameraFocalPoint
    distance = sum((a - b) ** 2 for a, b in zip(view.CameraPosition, focal)) ** 0.5
    norm = sum(v * v for v in args.view) ** 0.5
    view.CameraPosition = [f + distance * v / norm for f, v in zip(focal, args.view)]
    view.CameraViewUp = list(args.up)
    ResetCamera(view)
    Render(view)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    SaveScreenshot(args.out, view, ImageResolution=list(args.size))
    print("wrote", args.out)


if __name__ == "__main__":
    main()
