# SPDX-License-Identifier: BSD-3-Clause
"""A picture of the flow on a curvilinear grid, from plain VTK Python (/usr/bin/python3 with
Debian's vtkmodules and this project's curviflow package on PYTHONPATH).

    curviflow_picture.py [DATA] [--xyz XYZ --q Q] [--array NAME] [--steps N] [--size W H]
                         [--factor F] [--time T0 T1] [--out PICTURE.png]

DATA is a .vts, .pvts, .vtm (structured grids) or .cgns file (every structured zone; a cell
velocity is moved to the points), or a time series: a .pvd of them, a .p3d PLOT3D meta file or a
time-accurate .cgns (advected through physical
time, by default the whole series; --time T0 T1 to choose); --xyz/--q read PLOT3D (single or
multi-grid, velocity = momentum / density): the library's vtkCurviFlowReader. Without either: the blunt fin of ../shared/data. The pipeline is the
library's vtkCurviFlowPipeline with its defaults (the same as curviflow-render's and the
ParaView representation's): the texture sized from the screen, noise spots along the walls and
at the vortex cores streaking along the flow, blocks advected as one field across their
interfaces, with the no-slip walls as the body, a camera that sees it across the flow and a
colour legend of |velocity|. Prints the pipeline's report. Exits non-zero with a message when
something cannot be read, computed or written.
"""
import argparse
import os
import sys

import safe_png
from curviflow import vtkCurviFlowGPUContext, vtkCurviFlowPipeline, vtkCurviFlowReader
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkWindowToImageFilter
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL render window)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
import vtkmodules.vtkRenderingFreeType  # noqa: F401 (the legend's text)

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "..", "..", "shared", "data")


def fail(message):
    print("curviflow_picture.py: " + message, file=sys.stderr)
    sys.exit(1)


def read(args):
    """The library's reader of the arguments' data set (the velocity as point vectors)."""
    reader = vtkCurviFlowReader()
    if args.xyz or not args.data:
        reader.SetFileName(args.xyz or os.path.join(DATA, "bluntfin", "bluntfinxyz.bin"))
        reader.SetQFileName(args.q or os.path.join(DATA, "bluntfin", "bluntfinq.bin"))
    else:
        reader.SetFileName(args.data)
    reader.SetVectorsName(args.array)
    reader.Update()
    if reader.GetLastError():
        fail(reader.GetLastError())
    return reader


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("data", nargs="?")
    p.add_argument("--xyz")
    p.add_argument("--q")
    p.add_argument("--array", default="Velocity")
    p.add_argument("--steps", type=int, default=-1,
                   help="advection steps (default: the library's, in the flow's terms)")
    p.add_argument("--size", type=int, nargs=2, default=(600, 450))
    p.add_argument("--factor", type=float, default=0.0,
                   help="texels per cell (default: from the screen, within the library's "
                        "memory and time budgets)")
    p.add_argument("--time", type=float, nargs=2,
                   help="a time series: advect from T0 to T1 (default: the whole series)")
    p.add_argument("--out", default="curviflow.png")
    args = p.parse_args()
    if not -1 <= args.steps <= 100000 or not all(16 <= s <= 8192 for s in args.size):
        fail("--steps in [0, 100000] and --size in [16, 8192], please")
    if args.factor != 0.0 and not 1e-3 <= args.factor <= 64.0:
        fail("--factor in [0.001, 64], please")
    reader = read(args)

    # VTK's X window aborts the process when the display refuses it (an Xvfb resetting after
    # another program's exit): hold a connection first, or say why there is none.
    if not vtkCurviFlowGPUContext.HoldDisplay():
        fail("no display to render to: " + vtkCurviFlowGPUContext.GetDisplayStatus())
    win, ren = vtkRenderWindow(), vtkRenderer()
    win.SetOffScreenRendering(1)
    win.SetSize(*args.size)
    win.AddRenderer(ren)

    # The whole pipeline with the library's defaults: the texture sized from the screen, noise
    # spots along the walls and at the vortex cores, streaks of the flow's own length.
    pipeline = vtkCurviFlowPipeline()
    pipeline.SetInputConnection(reader.GetOutputPort())
    pipeline.SetVectorsName(args.array)
    pipeline.SetColorArrayName(args.array)  # colour by |velocity|, opacity by the texture
    pipeline.SetRenderer(ren)
    if args.steps >= 0:
        pipeline.SetNumberOfSteps(args.steps)
    if args.factor > 0.0:
        pipeline.SetSamplingFactor(args.factor)
    if args.time:
        if not args.time[0] <= args.time[1]:
            fail("--time T0 T1 with T0 <= T1, please")
        pipeline.SetUseSeriesTimeRange(False)
        pipeline.SetTimeRange(*args.time)
    # The body (the no-slip walls), the outline and a camera that sees the body across the flow.
    if not pipeline.AddContext(ren):
        fail(pipeline.GetLastError())
    pipeline.FrameCamera(ren)
    if not pipeline.Update():
        fail(pipeline.GetLastError())
    ren.AddVolume(pipeline.GetVolume())
    pipeline.AddLegend(ren)
    ren.ResetCameraClippingRange()
    win.Render()
    if pipeline.GetMapper().GetLastTriangleCount() == 0:
        fail("nothing was drawn (see the messages above)")
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    writer = vtkPNGWriter()
    writer.SetInputConnection(grab.GetOutputPort())

    def write(path):
        writer.SetFileName(path)
        writer.Write()
        return writer.GetErrorCode() == 0

    if not safe_png.write_png(args.out, write):  # (whole or not at all)
        fail("cannot write " + args.out)
    print(pipeline.GetReportText(), end="")
    print("wrote: " + args.out)


if __name__ == "__main__":
    main()
