# SPDX-License-Identifier: BSD-3-Clause
"""vtkCurvilinearSliceMapper from Python (/usr/bin/python3 with Debian's vtkmodules): the
synthetic cylinder resampled, advected on the GPU and rendered in each mode; the per-cell,
clustered and boundary pictures agree, the dye is where the C-Space dye box put it, the
standard vtkAlgorithm calls (SetInputDataObject(port, data), SetInputConnection(port, output),
SetInputData) work, a bad input reports an error instead of drawing, and a window with an
animated advection in its context is deleted when Python lets go of it."""
import sys

from curviflow import (vtkCToCSpaceResample, vtkCurviFlowGPUContext, vtkCurvilinearFlowSource,
                       vtkCurvilinearSliceMapper, vtkOpenGLTextureAdvection,
                       vtkTextureAdvection)
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer,
                                         vtkRenderWindow, vtkVolume, vtkVolumeProperty,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL render window)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401

# Hold this process's X display connection before the first window (see HoldDisplay).
vtkCurviFlowGPUContext.HoldDisplay()

failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


src = vtkCurvilinearFlowSource()
src.SetCaseToCylinder()
src.SetInnerRadius(0.4)
src.SetOuterRadius(1.0)
src.SetHeight(0.4)
src.SetDimensions(12, 41, 6)
cs = vtkCToCSpaceResample()
cs.SetInputConnection(src.GetOutputPort())
adv = vtkOpenGLTextureAdvection()
adv.SetInputConnection(cs.GetOutputPort())
adv.SetInitialTexture(vtkTextureAdvection.DYE_BOX)
adv.SetDyeBox(2.0, 9.0, 0.0, 4.0, 0.0, 5.0)
adv.SetNumberOfSteps(5)
adv.SetTimeStep(0.05)

mapper = vtkCurvilinearSliceMapper()
mapper.SetInputConnection(src.GetOutputPort())
mapper.SetTextureConnection(adv.GetOutputPort())
mapper.SetSampleDistance(0.02)
color = vtkColorTransferFunction()
color.AddRGBPoint(0.0, 0.0, 0.0, 1.0)
color.AddRGBPoint(1.0, 1.0, 1.0, 0.0)
opacity = vtkPiecewiseFunction()
opacity.AddPoint(0.0, 0.0)
opacity.AddPoint(1.0, 0.9)
prop = vtkVolumeProperty()
prop.SetColor(color)
prop.SetScalarOpacity(opacity)
prop.SetScalarOpacityUnitDistance(0.05)
prop.SetInterpolationTypeToLinear()
volume = vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)
ren = vtkRenderer()
ren.AddVolume(volume)
win = vtkRenderWindow()
win.SetSize(120, 120)
win.SetMultiSamples(0)
win.SetOffScreenRendering(1)
win.AddRenderer(ren)
cam = ren.GetActiveCamera()
cam.SetPosition(0.0, 0.0, 5.0)
cam.SetFocalPoint(0.0, 0.0, 0.2)
ren.ResetCamera()


def render():
    win.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    data = grab.GetOutput().GetPointData().GetScalars()
    return [data.GetValue(i) for i in range(data.GetNumberOfTuples() * 3)]


def mean_difference(a, b):
    return sum(abs(x - y) for x, y in zip(a, b)) / len(a)


images = {}
for name, mode in (("per cell", vtkCurvilinearSliceMapper.PER_CELL),
                   ("clustered", vtkCurvilinearSliceMapper.CLUSTERED),
                   ("boundary", vtkCurvilinearSliceMapper.BOUNDARY_SUBDIVISION)):
    mapper.SetMode(mode)
    images[name] = render()
    covered = sum(1 for i in range(0, len(images[name]), 3) if max(images[name][i:i + 3]) > 10)
    print(f"{name}: {mapper.GetLastTriangleCount()} triangles, {covered} pixels with dye")
    check(mapper.GetLastTriangleCount() > 0 and covered > 300, name + " draws the dye")
check(adv.GetLastBackend() in ("GPU", "CPU"), "advection ran (" + adv.GetLastBackend() + ")")
d1 = mean_difference(images["per cell"], images["clustered"])
d2 = mean_difference(images["per cell"], images["boundary"])
print(f"clustered vs per cell {d1:.3f} levels, boundary vs per cell {d2:.3f} levels")
check(d1 < 1.0 and d2 < 0.5, "the modes agree")

# The dye box covers the first j-cells only (theta from 0 to about 35 degrees), so the dye
# lies in the right half of the picture.
img = images["per cell"]
left = sum(img[3 * (y * 120 + x) + c] for y in range(120) for x in range(60) for c in range(3))
right = sum(img[3 * (y * 120 + x) + c] for y in range(120) for x in range(60, 120) for c in range(3))
print(f"left half {left}, right half {right}")
check(right > 0 and left < right / 100, "the dye is localised")

# The standard vtkAlgorithm calls work on the mapper as on any algorithm: the data objects
# by port, and connections by port, give the same picture.
mapper.SetMode(vtkCurvilinearSliceMapper.PER_CELL)
adv.Update()
grid = src.GetOutputDataObject(0)
texture = adv.GetOutputDataObject(0)
by_port = vtkCurvilinearSliceMapper()
by_port.SetInputDataObject(0, grid)
by_port.SetInputDataObject(1, texture)
by_port.SetSampleDistance(0.02)
volume.SetMapper(by_port)
check(mean_difference(render(), images["per cell"]) == 0.0, "SetInputDataObject(port, data)")
by_data = vtkCurvilinearSliceMapper()
by_data.SetInputDataObject(grid)
by_data.SetInputConnection(1, adv.GetOutputPort())
by_data.SetSampleDistance(0.02)
volume.SetMapper(by_data)
check(mean_difference(render(), images["per cell"]) == 0.0,
      "SetInputDataObject(data), SetInputConnection(1, output)")
by_data.SetInputData(grid)
check(mean_difference(render(), images["per cell"]) == 0.0, "SetInputData(grid)")
volume.SetMapper(mapper)

# Bad input: an error, nothing drawn.
errors = []
mapper.AddObserver(vtkCommand.ErrorEvent, lambda obj, ev: errors.append(ev))
mapper.SetColorArrayName("missing")
render()
check(len(errors) > 0 and mapper.GetLastTriangleCount() == 0, "a missing colour array is an error")


def cycle_deleted(drawn):
    """A window whose mapper draws, through its texture provider, an advection in that
    window's context: once Python lets go of them, all are deleted (no reference cycle through
    the window; the provider refers to the advection weakly). With @p drawn the advection is
    also the mapper's texture input, is updated and advanced by the caller, and a frame is
    drawn from its GPU texture."""
    gone = []
    win, ren, vol, m, a = (vtkRenderWindow(), vtkRenderer(), vtkVolume(),
                           vtkCurvilinearSliceMapper(), vtkOpenGLTextureAdvection())
    win.SetOffScreenRendering(1)
    win.AddRenderer(ren)
    ren.AddVolume(vol)
    vol.SetMapper(m)
    a.SetRenderWindow(win)
    m.SetTextureProvider(a.GetTextureProvider())
    if drawn:
        win.SetSize(48, 48)
        vol.SetProperty(prop)
        a.SetInputConnection(cs.GetOutputPort())
        a.SetNumberOfSteps(2)
        m.SetInputConnection(src.GetOutputPort())
        m.SetTextureConnection(a.GetOutputPort())
        ren.ResetCamera()
        a.Update()
        check(a.AdvanceOnGPU(1), "the caller advances the advection on the GPU")
        win.Render()
        check(m.GetLastTextureFromGPU() and m.GetLastTriangleCount() > 0,
              "a frame drawn from the texture provider's GPU texture")
    win.AddObserver(vtkCommand.DeleteEvent, lambda obj, ev: gone.append("window"))
    a.AddObserver(vtkCommand.DeleteEvent, lambda obj, ev: gone.append("advection"))
    m.AddObserver(vtkCommand.DeleteEvent, lambda obj, ev: gone.append("mapper"))
    del win, ren, vol, m, a
    return sorted(gone)


check(cycle_deleted(False) == ["advection", "mapper", "window"],
      "no reference cycle: the window and the provider's advection are deleted when let go")
check(cycle_deleted(True) == ["advection", "mapper", "window"],
      "no reference cycle after drawing the advection as the mapper's texture and provider")
sys.exit(1 if failures else 0)
