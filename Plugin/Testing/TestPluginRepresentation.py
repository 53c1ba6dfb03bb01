# SPDX-License-Identifier: BSD-3-Clause
"""pvpython test of the plugin's representation: the blunt fin shown as "Curvilinear Texture
Advection" in a render view, its screenshot compared with the baseline.

    pvpython TestPluginRepresentation.py PLUGIN_FILE DATA_DIR OUT_DIR [BASELINE_PNG]
    CURVIFLOW_PLUGIN_TEST_ARGS="PLUGIN_FILE|DATA_DIR|OUT_DIR|BASELINE_PNG" \
        paraview --script=TestPluginRepresentation.py --exit

Without a baseline it only writes OUT_DIR/representation.png. Exits 125 (skipped) when the
data are missing.
"""
import os
import sys

try:  # hold the X display before ParaView opens any window (Examples/Python/hold_display.py)
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                    "Examples", "Python"))
    import hold_display

    hold_display.hold()
except (NameError, ImportError):
    pass  # (the GUI runs this through --script, without __file__; Qt holds its display)

from paraview.simple import (GetColorTransferFunction, GetOpacityTransferFunction,
                             GetActiveViewOrCreate, LoadPlugin, PLOT3DReader, Render,
                             SaveScreenshot, Show, ColorBy)


MaxLevels = 8      # a pixel counts as different beyond this many levels in a channel
MaxMean = 1.0      # mean largest-channel difference, levels
MaxShare = 0.01    # share of pixels beyond MaxLevels
MinLit = 0.04      # share of pixels the flow must light


def fail(why):
    print("FAIL:", why)
    sys.exit(1)


def main():
    # The GUI (paraview --script=THIS --exit) passes no arguments: they come from the
    # environment, '|'-separated.
    if len(sys.argv) < 2 and os.environ.get("CURVIFLOW_PLUGIN_TEST_ARGS"):
        sys.argv = [sys.argv[0] if sys.argv else "paraview"] + \
            os.environ["CURVIFLOW_PLUGIN_TEST_ARGS"].split("|")
    if len(sys.argv) not in (4, 5):
        sys.exit("usage: TestPluginRepresentation.py PLUGIN_FILE DATA_DIR OUT_DIR [BASELINE]")
    plugin, data, out = sys.argv[1:4]
    xyz = os.path.join(data, "bluntfin", "bluntfinxyz.bin")
    q = os.path.join(data, "bluntfin", "bluntfinq.bin")
    if not (os.path.exists(xyz) and os.path.exists(q)):
        print("SKIP: no blunt fin in", data)
        sys.exit(125)
    os.makedirs(out, exist_ok=True)
    LoadPlugin(plugin, remote=False, ns=globals())
    fin = PLOT3DReader(FileName=xyz, QFileName=[q], AutoDetectFormat=1)
    fin.Functions = [200]
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [480, 360]
    view.OrientationAxesVisibility = 0
    rep = Show(fin, view)
    if "Curvilinear Texture Advection" not in rep.GetProperty("Representation").Available:
        fail("the representation is not offered for the structured grid")
    rep.Representation = "Curvilinear Texture Advection"
    rep.AdvectionVectors = "Velocity"
    rep.AdvectionBackend = "CPU"
    ColorBy(rep, ("POINTS", "Density"))
    lut = GetColorTransferFunction("Density")
    lut.RescaleTransferFunction(0.0, 1.0)  # the advected texture's values
    pwf = GetOpacityTransferFunction("Density")
    pwf.Points = [0.0, 0.0, 0.5, 0.0, 0.3, 0.5, 0.5, 0.0, 1.0, 1.0, 0.5, 0.0]
    pwf.RescaleTransferFunction(0.0, 1.0)
    rep.AdvectedTexture = "Sparse noise"
    rep.AdvectionSteps = 60
    view.CameraPosition = [-6.0, -16.0, 12.0]
    view.CameraFocalPoint = [2.5, 4.0, 2.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    Render(view)
    png = os.path.join(out, "representation.png")
    SaveScreenshot(png, view, ImageResolution=[480, 360])
    print("wrote", png)
    check_lit(png)
    if len(sys.argv) == 5:
        compare(png, sys.argv[4])
    print("PASS")


def pixels(png):
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    r = vtkPNGReader()
    r.SetFileName(png)
    r.Update()
    img = r.GetOutput()
    return img.GetDimensions(), vtk_to_numpy(img.GetPointData().GetScalars()).astype(int)


def compare(png, baseline):
    (dims, a), (bdims, b) = pixels(png), pixels(baseline)
    if dims != bdims or a.shape != b.shape:
        fail(f"screenshot {dims} against baseline {bdims}")
    d = abs(a[:, :3] - b[:, :3]).max(axis=1)
    mean, share = float(d.mean()), float((d > MaxLevels).mean())
    print(f"against {os.path.basename(baseline)}: mean {mean:.3f} levels, {100 * share:.2f} % "
          f"of pixels over {MaxLevels}")
    if mean > MaxMean or share > MaxShare:
        fail("the screenshot differs from the baseline")


def check_lit(png):
    """The flow lights at least MinLit of the pixels (brighter than the corner's background)."""
    _, a = pixels(png)
    lit = float((a[:, :3].max(axis=1) > a[0, :3].max() + MaxLevels).mean())
    print(f"{100 * lit:.1f} % of pixels lit")
    if lit < MinLit:
        fail("the picture is nearly empty")


if __name__ == "__main__":
    main()
