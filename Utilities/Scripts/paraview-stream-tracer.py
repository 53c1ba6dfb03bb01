# SPDX-License-Identifier: BSD-3-Clause
"""ParaView's own answer for comparison: the blunt fin with ParaView's Stream Tracer (a point
cloud of seeds in front of the fin, RK4-5), in the scene of Examples/Python/curviflow_paraview.py
(the same body, colours and camera: Examples/Python/bluntfin_scene.py).

    xvfb-run -a pvpython Utilities/Scripts/paraview-stream-tracer.py \\
        [--plugin build/lib/curviflow/plugins/CurviFlow/CurviFlow.so] [--data ../shared/data] \\
        [--out out/paraview-streamtracer-bluntfin.png]
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "Examples", "Python"))
import bluntfin_scene  # noqa: E402 (first: it holds the X display)
from paraview.simple import Show, StreamTracer  # noqa: E402

SEEDS = 200  # seed points in a ball in front of the fin


def main():
    args = bluntfin_scene.arguments(__doc__.splitlines()[0], "paraview-streamtracer-bluntfin.png")
    fin, view = bluntfin_scene.open_scene(args, "paraview-stream-tracer")
    lines = StreamTracer(Input=fin, SeedType="Point Cloud")
    lines.Vectors = ["POINTS", "Velocity"]
    lines.SeedType.Center = [-1.0, 2.0, 1.5]
    lines.SeedType.Radius = 1.5
    lines.SeedType.NumberOfPoints = SEEDS
    lines.MaximumStreamlineLength = 30.0
    bluntfin_scene.colour_by_speed(Show(lines, view), view)
    bluntfin_scene.save(view, args.out)


if __name__ == "__main__":
    main()
