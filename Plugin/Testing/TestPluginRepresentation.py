# SPDX-License-Identifier: BSD-3-Clause
"""pvpython test of the plugin's representation: the blunt fin shown as "Curvilinear Texture
Advection" in a render view (coloured by the speed, the body's walls drawn by the
representation, noise spots along the walls and at the vortex cores, streaks by injection and
fading), its screenshot compared with the baseline. In pvpython with a baseline, also the
walls (at least 5 % of the view, in WallColor) and the properties that change the picture: the colour map's
opacity mapping (a focus), the seed region, dye released at a ParaView Line source, the
animation (two renders differ); and the two-block fin.

    pvpython TestPluginRepresentation.py PLUGIN_FILE DATA_DIR OUT_DIR [BASELINE_PNG]
    CURVIFLOW_PLUGIN_TEST_ARGS="PLUGIN_FILE|DATA_DIR|OUT_DIR|BASELINE_PNG" \
        paraview --script=TestPluginRepresentation.py --exit

Without a baseline it only writes OUT_DIR/representation.png. Exits 125 (skipped) when the
data are missing.
"""
import os
import sys

try:
    import plugin_test_display  # noqa: F401 (holds the X display: plugin_test_display.py)
except ImportError:
    pass  # (the GUI, through --script: Qt holds its display)

from paraview.simple import (GetColorTransferFunction, GetOpacityTransferFunction,
                             GetActiveViewOrCreate, LoadPlugin, PLOT3DReader, Render,
                             SaveScreenshot, Show, ColorBy)

GUI = False  # (set when run by the GUI)


MaxLevels = 8      # a pixel counts as different beyond this many levels in a channel
MaxMean = 1.0      # mean largest-channel difference, levels
MaxShare = 0.01    # share of pixels beyond MaxLevels
MinLit = 0.04      # share of pixels the flow must light
MinMoved = 0.002   # share of pixels an animated render must change
MinWalls = 0.05    # share of the view the body's walls must take at the defaults


def fail(why):
    print("FAIL:", why)
    sys.exit(1)


def main():
    # The GUI (paraview --script=THIS --exit) passes no arguments: they come from the
    # environment, '|'-separated.
    global GUI
    if len(sys.argv) < 2 and os.environ.get("CURVIFLOW_PLUGIN_TEST_ARGS"):
        GUI = True
        sys.argv = [sys.argv[0] if sys.argv else "paraview"] + \
            os.environ["CURVIFLOW_PLUGIN_TEST_ARGS"].split("|")
    if len(sys.argv) not in (4, 5):
        sys.exit("usage: TestPluginRepresentation.py PLUGIN_FILE DATA_DIR OUT_DIR [BASELINE]")
    plugin, data, out = sys.argv[1:4]
    xyz, q = fin_files(data)
    os.makedirs(out, exist_ok=True)
    LoadPlugin(plugin, remote=False, ns=globals())
    view = GetActiveViewOrCreate("RenderView")
    rep = show_fin(xyz, q, view)
    # (Half the default steps: the test's time; without a baseline -- the MPI run -- a third.)
    rep.AdvectionSteps = 60 if len(sys.argv) == 5 else 20
    lut = GetColorTransferFunction("Velocity")
    lut.ApplyPreset("Turbo", True)
    lut.RescaleTransferFunction(0.0, 3.2)
    png = shot(view, out, "representation")
    check_lit(png, MinLit)
    if len(sys.argv) == 5:
        compare(png, sys.argv[4])
        if not GUI:
            lit = check_walls(rep, view, out, png)
            check_properties(rep, view, out, lit)
            check_multiblock(data, out)
    print("PASS")


def fin_files(data):
    """The blunt fin's grid and solution files in @p data; exits 125 (skipped) without them."""
    xyz = os.path.join(data, "bluntfin", "bluntfinxyz.bin")
    q = os.path.join(data, "bluntfin", "bluntfinq.bin")
    if not (os.path.exists(xyz) and os.path.exists(q)):
        print("SKIP: no blunt fin in", data)
        sys.exit(125)
    return xyz, q


def show_fin(xyz, q, view):
    """A blunt fin (PLOT3D, velocity = momentum / density) in @p view as "Curvilinear Texture
    Advection" (CPU advection), coloured by the speed, seen from the side of the flow."""
    fin = PLOT3DReader(FileName=xyz, QFileName=[q], AutoDetectFormat=1)
    fin.Functions = [200]
    view.ViewSize = [480, 360]
    view.OrientationAxesVisibility = 0
    rep = Show(fin, view)
    if "Curvilinear Texture Advection" not in rep.GetProperty("Representation").Available:
        fail("the representation is not offered for the structured grid")
    rep.Representation = "Curvilinear Texture Advection"
    rep.AdvectionVectors = "Velocity"
    rep.AdvectionBackend = "CPU"
    # (A fixed size: the default's, from the view, depends on this machine's measured speed.)
    rep.TextureSamplingFactor = 2
    ColorBy(rep, ("POINTS", "Velocity", "Magnitude"))
    view.CameraPosition = [-2.0, 17.0, 8.0]
    view.CameraFocalPoint = [2.5, 4.0, 2.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    return rep


def shot(view, out, name):
    Render(view)
    png = os.path.join(out, name + ".png")
    SaveScreenshot(png, view, ImageResolution=[480, 360])
    print("wrote", png)
    return png


def check_walls(rep, view, out, png):
    """The body at the defaults: the walls (ShowWalls, on by default) change at least
    MinWalls of the view against the same view without them, and they take WallColor. Leaves
    them off for the checks that follow (the texture's lit share alone); returns that share."""
    if rep.ShowWalls != 1:
        fail("the walls are not on by default")
    rep.ShowWalls = 0
    bare = shot(view, out, "no-walls")
    lit = check_lit(bare, MinLit)
    walls = float((abs(pixels(png)[1][:, :3] - pixels(bare)[1][:, :3]).max(axis=1)
                   > MaxLevels).mean())
    print(f"the walls: {100 * walls:.1f} % of the view")
    if walls < MinWalls:
        fail(f"the walls show on {100 * walls:.1f} % of the view (< {100 * MinWalls:.0f} %)")
    rep.ShowWalls = 1
    rep.WallColor = [0.9, 0.3, 0.2]
    (_, red), (_, grey) = pixels(shot(view, out, "red-walls")), pixels(png)
    redder = float(((red[:, 0] - red[:, 2]) - (grey[:, 0] - grey[:, 2]) > 40).mean())
    print(f"red walls: {100 * redder:.1f} % of the view redder")
    if redder < 0.5 * walls:
        fail("WallColor did not colour the walls")
    rep.WallColor = [0.85, 0.85, 0.85]
    rep.ShowWalls = 0
    return lit


def check_properties(rep, view, out, lit):
    """Properties that must change the picture, each against the default's lit share."""
    # The colour map's opacity mapping: ParaView's opacity function of the speed scales the
    # texture's opacity; zero below 2.5 leaves only the fast flow.
    lut = GetColorTransferFunction("Velocity")
    pwf = GetOpacityTransferFunction("Velocity")
    pwf.Points = [0.0, 0.0, 0.5, 0.0, 2.5, 0.0, 0.5, 0.0, 2.6, 1.0, 0.5, 0.0, 3.2, 1.0, 0.5, 0.0]
    lut.EnableOpacityMapping = 1
    focus = check_lit(shot(view, out, "focus"), 0.2 * lit)
    if not focus < 0.8 * lit:
        fail(f"the opacity mapping did not thin the picture ({focus:.3f} against {lit:.3f})")
    lut.EnableOpacityMapping = 0
    # Noise spots in the whole grid: more of the picture lit (fog) than along walls and cores.
    rep.SeedRegion = "Everywhere"
    everywhere = check_lit(shot(view, out, "everywhere"), lit)
    if not everywhere > 1.2 * lit:
        fail(f"seeding everywhere lit no more ({everywhere:.3f} against {lit:.3f})")
    rep.SeedRegion = "Walls and vortex cores"
    # Dye from seeds on a ParaView Line across the inflow: a few streaks.
    rep.AdvectedTexture = "Dye at seeds"
    rep.Seeds = "Line"
    rep.Seeds.Point1 = [-3.0, 2.0, 0.5]
    rep.Seeds.Point2 = [-3.0, 2.0, 6.0]
    rep.Seeds.Resolution = 8
    rep.DyeRadius = 1.5
    dye = check_lit(shot(view, out, "dye-seeds"), 0.002)
    if not dye < 0.8 * lit:
        fail(f"the dye at 9 seeds lit as much as the noise ({dye:.3f} against {lit:.3f})")
    # The animation: with StepsPerFrame > 0 every render advances the texture (the injection
    # pulses, so that bands travel), on the GPU and on the CPU (which continues its run).
    rep.AdvectedTexture = "Sparse noise"
    rep.AdvectionSteps = 10
    for backend in ("GPU", "CPU"):
        rep.AdvectionBackend = backend
        rep.StepsPerFrame = 4
        a = pixels(shot(view, out, f"animation-{backend}-1"))[1]
        b = pixels(shot(view, out, f"animation-{backend}-2"))[1]
        moved = float((abs(a[:, :3] - b[:, :3]).max(axis=1) > MaxLevels).mean())
        print(f"animation ({backend}): {100 * moved:.2f} % of pixels changed between two renders")
        if moved < MinMoved:
            fail(f"with StepsPerFrame > 0 on the {backend} the picture did not move between renders")
        rep.StepsPerFrame = 0


def check_multiblock(data, out):
    """The two-block blunt fin (a multi-block of structured grids): both blocks drawn."""
    xyz = os.path.join(data, "bluntfin_multiblock", "multi-bin.xyz")
    q = os.path.join(data, "bluntfin_multiblock", "multi-bin.q")
    if not (os.path.exists(xyz) and os.path.exists(q)):
        print("no two-block blunt fin: its check skipped")
        return
    from paraview.simple import CreateView, Hide
    view = CreateView("RenderView")
    rep = show_fin(xyz, q, view)
    rep.ShowWalls = 0  # (the texture of each block; the walls fill this closer view)
    png = shot(view, out, "two-block")
    check_lit(png, 0.01)
    # Each block lights its half of the picture (block 0 holds i <= 20 of the fin's 40 nodes).
    (w, h, _), a = pixels(png)
    lit = (abs(a[:, :3] - a[0, :3]).max(axis=1) > MaxLevels).reshape(h, w)
    columns = lit.any(axis=0).nonzero()[0]
    middle = (columns.min() + columns.max()) // 2
    left, right = float(lit[:, :middle].mean()), float(lit[:, middle:].mean())
    print(f"two-block: {100 * left:.1f} % and {100 * right:.1f} % of the halves lit")
    if min(left, right) < 0.2 * max(left, right):
        fail("one block of the two-block fin is (nearly) not drawn")
    Hide(rep.Input, view)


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


def check_lit(png, least):
    """The share of pixels the flow lights (unlike the corner's background), at least @p least."""
    _, a = pixels(png)
    lit = float((abs(a[:, :3] - a[0, :3]).max(axis=1) > MaxLevels).mean())
    print(f"{os.path.basename(png)}: {100 * lit:.1f} % of pixels lit")
    if lit < least:
        fail(f"{os.path.basename(png)} is nearly empty")
    return lit


if __name__ == "__main__":
    main()
