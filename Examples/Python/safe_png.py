# SPDX-License-Identifier: BSD-3-Clause
"""The examples' pictures are written whole or not at all: under a temporary name beside the
final one (".STEM.partial-PID.png"), read back, then renamed (a full disk can leave a truncated
PNG that looks complete), as curviflow-render writes its files (Examples/CurviFlowSafeFile.h)."""
import os


def readable(png):
    """True when @p png reads back as a whole PNG image."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.vtkCommonCore import vtkObject
    reader = vtkPNGReader()
    if not reader.CanReadFile(png):
        return False
    warnings = vtkObject.GetGlobalWarningDisplay()
    vtkObject.GlobalWarningDisplayOff()  # (a truncated file's libpng error is our answer)
    try:
        reader.SetFileName(png)
        reader.Update()
    finally:
        vtkObject.SetGlobalWarningDisplay(warnings)
    image = reader.GetOutput()
    scalars = image.GetPointData().GetScalars()
    return image.GetNumberOfPoints() > 0 and scalars is not None and \
        scalars.GetNumberOfTuples() == image.GetNumberOfPoints()


def write_png(out, write):
    """Calls write(path) with a temporary path beside @p out (its folder made), and renames the
    file to @p out when write did not return False and the file reads back whole. Returns
    whether @p out was written; nothing is left under either name otherwise."""
    folder = os.path.dirname(os.path.abspath(out))
    stem, ext = os.path.splitext(os.path.basename(out))  # (writers choose by the extension)
    partial = os.path.join(folder, ".%s.partial-%d%s" % (stem, os.getpid(), ext))
    try:
        os.makedirs(folder, exist_ok=True)
        if write(partial) is False or not readable(partial):
            return False
        os.replace(partial, out)
        return True
    except OSError:
        return False
    finally:
        if os.path.exists(partial):
            os.remove(partial)
