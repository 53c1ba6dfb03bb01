# SPDX-License-Identifier: BSD-3-Clause
"""A picture of the flow on a curvilinear grid, from plain VTK Python (/usr/bin/python3 with
Debian's vtkmodules and this project's curviflow package on PYTHONPATH).

    curviflow_picture.py [DATA] [--xyz XYZ --q Q] [--array NAME] [--steps N] [--size W H]
                         [--azimuth DEG] [--elevation DEG] [--out PICTURE.png]

DATA is a .vts, .pvts, .vtm (structured grids) or .cgns file (every structured zone; a cell
velocity is moved to the points); --xyz/--q read PLOT3D (single or multi-grid, velocity =
momentum / density). Without either: the blunt fin of ../shared/data. The pipeline is
vtkCToCSpaceResample -> vtkOpenGLTextureAdvection (noise spots streaking along the flow,
blocks advected as one field across their interfaces) -> vtkCurvilinearSliceMapper, with the
no-slip walls as the body and a colour legend of |velocity|. Exits non-zero with a message when
something cannot be read, computed or written.
"""
import argparse
import os
import sys

from curviflow import (vtkCToCSpaceResample, vtkCurviFlowGPUContext, vtkCurvilinearSliceMapper,
                       vtkCurvilinearWallFilter, vtkOpenGLTextureAdvection, vtkTextureAdvection)
from vtkmodules.vtkCommonDataModel import (vtkDataObject, vtkMultiBlockDataSet,
                                           vtkPiecewiseFunction, vtkStructuredGrid)
from vtkmodules.vtkFiltersCore import vtkCellDataToPointData
from vtkmodules.vtkIOCGNSReader import vtkCGNSReader
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOParallel import vtkMultiBlockPLOT3DReader
from vtkmodules.vtkIOXML import (vtkXMLMultiBlockDataReader, vtkXMLPStructuredGridReader,
                                 vtkXMLStructuredGridReader)
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
from vtkmodules.vtkRenderingCore import (vtkActor, vtkColorTransferFunction, vtkPolyDataMapper,
                                         vtkRenderer, vtkRenderWindow, vtkVolume,
                                         vtkVolumeProperty, vtkWindowToImageFilter)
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
    p.add_argument("--azimuth", type=float, default=150.0)
    p.add_argument("--elevation", type=float, default=35.0)
    p.add_argument("--out", default="curviflow.png")
    args = p.parse_args()
    if not -1 <= args.steps <= 100000 or not all(16 <= s <= 8192 for s in args.size):
        fail("--steps in [0, 100000] and --size in [16, 8192], please")
    data, grids = structured(read(args), args.array)

    # VTK's X window aborts the process when the display refuses it (an Xvfb resetting after
    # another program's exit): hold a connection first, or say why there is none.
    if not vtkCurviFlowGPUContext.HoldDisplay():
        fail("no display to render to: " + vtkCurviFlowGPUContext.GetDisplayStatus())
    win, ren = vtkRenderWindow(), vtkRenderer()
    win.SetOffScreenRendering(1)
    win.SetSize(*args.size)
    win.AddRenderer(ren)
    ren.SetBackground(0.32, 0.34, 0.43)

    cspace = vtkCToCSpaceResample()
    cspace.SetInputData(data)
    cspace.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, args.array)
    adv = vtkOpenGLTextureAdvection()
    adv.SetRenderWindow(win)  # the GPU in this window's context (the CPU where it cannot)
    adv.SetInputConnection(cspace.GetOutputPort())
    adv.SetInitialTexture(vtkTextureAdvection.SPARSE_NOISE)
    adv.SetSpotDensity(0.01)
    adv.SetSpotRadius(1.0)
    adv.ContinuousInjectionOn()  # spots re-injected every step: streaks along the flow
    adv.SetScheme(vtkTextureAdvection.MACCORMACK)
    # The run in the flow's own terms (steps and trails in body lengths, the library's
    # defaults); the grid gives the flow's scales.
    adv.UseFlowTermDefaults()
    adv.SetGridData(data)
    adv.SetInputArrayToProcess(1, 2, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, args.array)
    if args.steps >= 0:
        adv.SetNumberOfSteps(args.steps)
    if not adv.GetExecutive().Update():
        fail("the C-Space transformation or the advection failed (see the messages above)")

    walls = vtkCurvilinearWallFilter()  # the body: faces where the flow is at rest
    walls.SetInputData(data)
    walls.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, args.array)
    walls.Update()
    body = vtkActor()
    body_mapper = vtkPolyDataMapper()
    body_mapper.SetInputConnection(walls.GetOutputPort())
    body_mapper.ScalarVisibilityOff()
    body.SetMapper(body_mapper)
    body.GetProperty().SetColor(0.75, 0.75, 0.75)
    ren.AddActor(body)

    speed = [float("inf"), -float("inf")]
    for g in grids:
        lo, hi = g.GetPointData().GetArray(args.array).GetRange(-1)
        speed = [min(speed[0], lo), max(speed[1], hi)]
    color = vtkColorTransferFunction()
    for t, rgb in ((0.0, (0.0, 0.0, 0.56)), (0.125, (0.0, 0.0, 1.0)), (0.375, (0.0, 1.0, 1.0)),
                   (0.625, (1.0, 1.0, 0.0)), (0.875, (1.0, 0.0, 0.0)), (1.0, (0.5, 0.0, 0.0))):
        color.AddRGBPoint(speed[0] + t * (speed[1] - speed[0]), *rgb)
    opacity = vtkPiecewiseFunction()  # opacity from the advected texture
    opacity.AddPoint(0.0, 0.0)
    opacity.AddPoint(0.05, 0.0)
    opacity.AddPoint(1.0, 0.9)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOn()
    mapper = vtkCurvilinearSliceMapper()
    mapper.SetInputDataObject(data)
    mapper.SetTextureConnection(adv.GetOutputPort())
    mapper.SetColorArrayName(args.array)  # colour by |velocity|, opacity by the texture
    b = mapper.GetBounds()
    diagonal = sum((b[2 * a + 1] - b[2 * a]) ** 2 for a in range(3)) ** 0.5
    prop.SetScalarOpacityUnitDistance(diagonal / 60.0)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    ren.AddVolume(volume)
    bar = vtkScalarBarActor()
    bar.SetLookupTable(color)
    bar.SetTitle("|%s|" % args.array)
    bar.SetNumberOfLabels(5)
    bar.SetPosition(0.84, 0.1)
    bar.SetWidth(0.12)
    ren.AddActor2D(bar)

    cam = ren.GetActiveCamera()  # from -y with +z up (the blunt fin's plate is z = 0), turned
    center = [0.5 * (b[2 * a] + b[2 * a + 1]) for a in range(3)]
    cam.SetFocalPoint(center)
    cam.SetPosition(center[0], center[1] - diagonal, center[2])
    cam.SetViewUp(0.0, 0.0, 1.0)
    ren.ResetCamera(b)
    ren.GetActiveCamera().Azimuth(args.azimuth)
    ren.GetActiveCamera().Elevation(args.elevation)
    ren.GetActiveCamera().OrthogonalizeViewUp()
    ren.GetActiveCamera().Zoom(1.2)
    ren.ResetCameraClippingRange()
    win.Render()
    if mapper.GetLastTriangleCount() == 0:
        fail("nothing was drawn (see the messages above)")
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    writer = vtkPNGWriter()
    writer.SetFileName(args.out)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    if writer.GetErrorCode() != 0 or not os.path.isfile(args.out):
        fail("cannot write " + args.out)
    print("blocks: %d, texture advected on the %s, %d slice triangles, %d wall quads"
          % (len(grids), adv.GetLastBackend(), mapper.GetLastTriangleCount(),
             walls.GetOutput().GetNumberOfCells()))
    print("wrote: " + args.out)


if __name__ == "__main__":
    main()
