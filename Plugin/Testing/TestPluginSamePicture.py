# SPDX-License-Identifier: BSD-3-Clause
"""The representation at its automatic choices (the texture sized from the view within the
time budget, the backend Automatic) on the blunt fin: writes OUT_DIR/picture.png and
OUT_DIR/report.txt (the PipelineReport). TestConcurrentRuns.py runs it alone and four times at
once and compares the pictures byte for byte.

    pvbatch TestPluginSamePicture.py PLUGIN_FILE DATA_DIR OUT_DIR

Exits 125 (skipped) without the data.
"""
import os
import sys

try:
    import plugin_test_display  # noqa: F401 (holds the X display: plugin_test_display.py)
except ImportError:
    pass

from paraview.simple import GetActiveViewOrCreate, LoadPlugin, Render, SaveScreenshot  # noqa: E402
from TestPluginRepresentation import fail, fin_files, show_fin  # noqa: E402


def main():
    if len(sys.argv) != 4:
        sys.exit("usage: TestPluginSamePicture.py PLUGIN_FILE DATA_DIR OUT_DIR")
    plugin, data, out = sys.argv[1:4]
    xyz, q = fin_files(data)
    LoadPlugin(plugin, remote=False, ns=globals())
    view = GetActiveViewOrCreate("RenderView")
    view.EnableRenderOnInteraction = 0
    rep = show_fin(xyz, q, view)
    rep.AdvectionBackend = "Automatic"
    rep.TextureSamplingFactor = 0
    rep.AdvectionSteps = 20
    view.UseFXAA = 0
    view.ViewSize = [240, 180]
    Render(view)
    SaveScreenshot(os.path.join(out, "picture.png"), view, ImageResolution=[240, 180])
    rep.UpdatePipelineInformation()
    report = rep.GetPropertyValue("PipelineReport")
    with open(os.path.join(out, "report.txt"), "w") as f:
        f.write(report)
    if "texture size:" not in report:
        fail("no report of the texture's size")
    print([line for line in report.splitlines() if line.startswith("texture size:")][0])


main()
