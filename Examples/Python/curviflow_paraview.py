# SPDX-License-Identifier: BSD-3-Clause
"""The blunt fin through ParaView (pvpython or pvbatch): the grid shown with the "Curvilinear
Texture Advection" representation (which draws the body's walls itself) at its
defaults (noise spots along the walls and at the vortex cores, each leaving a fading streak
along the flow), coloured by the speed with ParaView's legend, and a PNG.

    xvfb-run -a pvpython Examples/Python/curviflow_paraview.py \\
        [--plugin build/lib/curviflow/plugins/CurviFlow/CurviFlow.so] [--data ../shared/data] \\
        [--out out/paraview-bluntfin.png] [--backend GPU|CPU]
"""
import bluntfin_scene  # (first: it holds the X display before ParaView opens a window)
from paraview.simple import Show  # noqa: E402


def main():
    def backend(ap):
        ap.add_argument("--backend", default="GPU", choices=["GPU", "CPU"],
                        help="the advection's (default GPU; the CPU is faster on a software GL)")

    args = bluntfin_scene.arguments(__doc__.splitlines()[0], "paraview-bluntfin.png", backend)
    fin, view = bluntfin_scene.open_scene(args, "curviflow_paraview", walls=False)
    rep = Show(fin, view)
    rep.Representation = "Curvilinear Texture Advection"  # (it draws the body's walls too)
    rep.AdvectionVectors = "Velocity"
    rep.WallColor = bluntfin_scene.WALL_COLOR
    rep.AdvectionBackend = args.backend
    bluntfin_scene.colour_by_speed(rep, view)
    bluntfin_scene.save(view, args.out)


if __name__ == "__main__":
    main()
