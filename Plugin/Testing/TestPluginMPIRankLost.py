# SPDX-License-Identifier: BSD-3-Clause
"""A rank lost during a run: pvbatch (symmetric, on every rank) shows the blunt fin as
"Curvilinear Texture Advection"; the last rank kills itself just before the render, while the
others gather the grid. The job must end with an error within DeadlineSeconds, not hang.

    python3 TestPluginMPIRankLost.py MPIEXEC RANKS PVBATCH PLUGIN_FILE DATA_DIR

(as the driver: starts the job and judges it; exits 125 without the data)."""
import os
import subprocess
import sys
import time

DeadlineSeconds = 60


def job(plugin, data):
    try:
        import plugin_test_display  # noqa: F401
    except ImportError:
        pass
    from paraview.simple import GetActiveViewOrCreate, LoadPlugin, PLOT3DReader, Render, Show
    from vtkmodules.vtkParallelCore import vtkMultiProcessController
    c = vtkMultiProcessController.GetGlobalController()
    LoadPlugin(plugin, remote=False, ns=globals())
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [120, 90]
    fin = PLOT3DReader(FileName=os.path.join(data, "bluntfin", "bluntfinxyz.bin"),
                       QFileName=[os.path.join(data, "bluntfin", "bluntfinq.bin")],
                       AutoDetectFormat=1)
    rep = Show(fin, view)
    rep.Representation = "Curvilinear Texture Advection"
    rep.AdvectionBackend = "CPU"
    rep.TextureSamplingFactor = 1
    rep.AdvectionSteps = 5
    if c.GetLocalProcessId() == c.GetNumberOfProcesses() - 1:
        os.kill(os.getpid(), 9)
    Render(view)
    print("rendered on rank", c.GetLocalProcessId(), flush=True)


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "--job":
        job(sys.argv[2], sys.argv[3])
        return 0
    mpiexec, ranks, pvbatch, plugin, data = sys.argv[1:6]
    if not os.path.exists(os.path.join(data, "bluntfin", "bluntfinxyz.bin")):
        print("SKIP: no blunt fin in", data)
        return 125
    start = time.time()
    try:
        run = subprocess.run([mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", ranks,
                              pvbatch, "--symmetric", os.path.abspath(__file__), "--job", plugin,
                              data], timeout=DeadlineSeconds, capture_output=True, text=True)
    except subprocess.TimeoutExpired:
        print(f"FAIL: the job still ran {DeadlineSeconds} s after a rank was lost (a hang)")
        return 1
    took = time.time() - start
    tail = (run.stdout + run.stderr).strip().splitlines()[-3:]
    print(f"the job ended with code {run.returncode} after {took:.1f} s:", *tail, sep="\n  ")
    if run.returncode == 0:
        print("FAIL: a lost rank went unnoticed (exit code 0)")
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    sys.exit(main())
