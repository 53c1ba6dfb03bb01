# SPDX-License-Identifier: BSD-3-Clause
"""What the picture tests measure in a PNG (used by TestRenderRealData.py, TestPythonPicture.py
and Testing/TestBadInputCatalogue.py)."""
import collections

from vtkmodules.vtkIOImage import vtkPNGReader


def pixels(path):
    """The PNG's values, flat, and its number of components per pixel."""
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    s = r.GetOutput().GetPointData().GetScalars()
    return [s.GetValue(i) for i in range(s.GetNumberOfValues())], s.GetNumberOfComponents()


def covered(values, nc, level):
    """The fraction of the pixels whose colour differs from the background's (the most common
    colour) by more than @p level in some channel."""
    n = len(values) // nc
    background = collections.Counter(tuple(values[i * nc:i * nc + 3]) for i in range(n))
    bg = background.most_common(1)[0][0]
    return sum(1 for i in range(n)
               if max(abs(values[i * nc + c] - bg[c]) for c in range(3)) > level) / n
