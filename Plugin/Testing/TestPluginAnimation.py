# SPDX-License-Identifier: BSD-3-Clause
"""GUI test of the plugin's animation: in ParaView's GUI, "Curvilinear Texture Advection" with
StepsPerFrame > 0 keeps rendering after the script has returned, nothing else asking for a
render (the plugin's auto-start component asks after each one).

    CURVIFLOW_PLUGIN_TEST_ARGS="PLUGIN_FILE|DATA_DIR|OUT_DIR" \\
        paraview --script=TestPluginAnimation.py

It prints PASS and ends ParaView once FRAMES renders have happened after the script; FAIL (exit 1) when they have not within LIMIT seconds (where the GUI runs Python threads; else
ctest's TIMEOUT fails it).
SKIP (exit 125) without the data.
"""
import os
import sys
import threading

from paraview.simple import ColorBy, GetActiveViewOrCreate, LoadPlugin, PLOT3DReader, Render, Show

FRAMES = 3     # renders after the script's own that must happen by themselves
LIMIT = 120.0  # seconds the GUI is given for them


def end(code, why):
    print(why, flush=True)
    sys.stdout.flush()
    os._exit(code)  # (ends the GUI: its event loop has no other way out of a script)


def main():
    args = os.environ.get("CURVIFLOW_PLUGIN_TEST_ARGS", "").split("|")
    if len(args) != 3:
        end(1, "FAIL: CURVIFLOW_PLUGIN_TEST_ARGS must be PLUGIN_FILE|DATA_DIR|OUT_DIR")
    plugin, data, out = args
    xyz = os.path.join(data, "bluntfin", "bluntfinxyz.bin")
    q = os.path.join(data, "bluntfin", "bluntfinq.bin")
    if not (os.path.exists(xyz) and os.path.exists(q)):
        end(125, "SKIP: no blunt fin in " + data)
    os.makedirs(out, exist_ok=True)
    LoadPlugin(plugin, remote=False, ns=globals())
    fin = PLOT3DReader(FileName=xyz, QFileName=[q], AutoDetectFormat=1)
    fin.Functions = [200]
    view = GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    rep = Show(fin, view)
    rep.Representation = "Curvilinear Texture Advection"
    rep.AdvectionVectors = "Velocity"
    rep.AdvectionBackend = "GPU"  # (the animation advances the GPU texture)
    rep.AdvectionSteps = 4
    rep.StepsPerFrame = 2
    ColorBy(rep, ("POINTS", "Velocity", "Magnitude"))
    view.CameraPosition = [-2.0, 17.0, 8.0]
    view.CameraFocalPoint = [2.5, 4.0, 2.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    Render(view)

    # Renders nobody asked for: the auto-start component's. (That each moves the texture is
    # TestPluginRepresentation.py's check in pvpython; a screenshot taken inside a GUI render's
    # end event is not reliable.)
    window = view.GetRenderWindow()
    frames = [0]

    def counted(caller, event):
        frames[0] += 1
        if frames[0] < FRAMES:
            return
        window.RemoveObserver(tag)
        end(0, f"PASS: {frames[0]} renders by themselves after the script")

    tag = window.AddObserver("EndEvent", counted)
    timer = threading.Timer(LIMIT, lambda: end(
        1, f"FAIL: {frames[0]} renders by themselves in {LIMIT:.0f} s (want {FRAMES})"))
    timer.daemon = True
    timer.start()
    print("script done; waiting for the animation's renders", flush=True)


main()
