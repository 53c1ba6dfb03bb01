# SPDX-License-Identifier: BSD-3-Clause
"""A picture of the flow on a curvilinear grid, from plain VTK Python (/usr/bin/python3 with
Debian's vtkmodules and this project's curviflow package on PYTHONPATH).

    curviflow_picture.py [DATA] [--xyz XYZ --q Q] [--array NAME] [--steps N] [--size W H]
                         [--factor F] [--out PICTURE.png]

DATA is a .vts, .pvts, .vtm (structured grids) or .cgns file (every structured zone; a cell
velocity is moved to the points); --xyz/--q read PLOT3D (single or multi-grid, velocity =
momentum / density). Without either: the blunt fin of ../shared/data. The pipeline is the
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

from curviflow import vtkCurviFlowGPUContext, vtkCurviFlowPipeline
from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet, vtkStructuredGrid
from vtkmodules.vtkFiltersCore import vtkCellDataToPointData
from vtkmodules.vtkIOCGNSReader import vtkCGNSReader
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOParallel import vtkMultiBlockPLOT3DReader
from vtkmodules.vtkIOXML import (vtkXMLMultiBlockDataReader, vtkXMLPStructuredGridReader,
                                 vtkXMLStructuredGridReader)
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
    """The data object of the arguments: a structured grid or a multi-block of them."""
    if args.xyz or not args.data:
        xyz = args.xyz or os.path.join(DATA, "bluntfin", "bluntfinxyz.bin")
        q = args.q or os.path.join(DATA, "bluntfin", "bluntfinq.bin")
        r = vtkMultiBlockPLOT3DReader()
        r.SetXYZFileName(xyz)
        r.SetQFileName(q)
        r.AutoDetectFormatOn()
        r.SetVectorFunctionNumber(200)  # velocity = momentum / density
        path = xyz
    else:
        path = args.data
        ext = os.path.splitext(path)[1].lower()
        kinds = {".vts": vtkXMLStructuredGridReader, ".pvts": vtkXMLPStructuredGridReader,
                 ".vtm": vtkXMLMultiBlockDataReader, ".cgns": vtkCGNSReader}
        if ext not in kinds:
            fail("unknown data file type '%s' (.vts, .pvts, .vtm, .cgns; PLOT3D with --xyz)" % ext)
        r = kinds[ext]()
        r.SetFileName(path)
        if ext == ".cgns":
            r.UpdateInformation()
            r.EnableAllBases()
            r.EnableAllPointArrays()
            r.EnableAllCellArrays()
    if not os.path.isfile(path):
        fail("no such file: " + path)
    r.Update()
    data = r.GetOutputDataObject(0)
    if data is None or r.GetErrorCode() != 0:
        fail("cannot read " + path)
    return data


def leaves(data):
    if isinstance(data, vtkMultiBlockDataSet):
        out = []
        for b in range(data.GetNumberOfBlocks()):
            child = data.GetBlock(b)
            if child is not None:
                out += leaves(child)
        return out
    return [data]


def structured(data, array):
    """The grids of @p data, each with the velocity @p array as point data, as one grid or a flat
    multi-block."""
    grids = []
    for leaf in leaves(data):
        if not isinstance(leaf, vtkStructuredGrid) or leaf.GetNumberOfCells() == 0:
            fail("a block is not a structured grid with cells (%s)" % leaf.GetClassName())
        grid = vtkStructuredGrid()
        grid.ShallowCopy(leaf)
        if grid.GetPointData().GetArray(array) is None and grid.GetCellData().GetArray(array):
            to_points = vtkCellDataToPointData()  # the average of the cells around each node
            to_points.SetInputData(grid)
            to_points.Update()
            grid.ShallowCopy(to_points.GetOutput())
        v = grid.GetPointData().GetArray(array)
        if v is None or v.GetNumberOfComponents() != 3:
            fail("no 3-component point or cell array '%s' (choose one with --array)" % array)
        grids.append(grid)
    if not grids:
        fail("no structured grid in the data")
    if len(grids) == 1:
        return grids[0], grids
    multi = vtkMultiBlockDataSet()
    for b, g in enumerate(grids):
        multi.SetBlock(b, g)
    return multi, grids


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
    p.add_argument("--out", default="curviflow.png")
    args = p.parse_args()
    if not -1 <= args.steps <= 100000 or not all(16 <= s <= 8192 for s in args.size):
        fail("--steps in [0, 100000] and --size in [16, 8192], please")
    if args.factor != 0.0 and not 1e-3 <= args.factor <= 64.0:
        fail("--factor in [0.001, 64], please")
    data, grids = structured(read(args), args.array)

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
    pipeline.SetInputData(data)
    pipeline.SetVectorsName(args.array)
    pipeline.SetColorArrayName(args.array)  # colour by |velocity|, opacity by the texture
    pipeline.SetRenderer(ren)
    if args.steps >= 0:
        pipeline.SetNumberOfSteps(args.steps)
    if args.factor > 0.0:
        pipeline.SetSamplingFactor(args.factor)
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
    writer.SetFileName(args.out)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    if writer.GetErrorCode() != 0 or not os.path.isfile(args.out):
        fail("cannot write " + args.out)
    print(pipeline.GetReportText(), end="")
    print("wrote: " + args.out)


if __name__ == "__main__":
    main()
