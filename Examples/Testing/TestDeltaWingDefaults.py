# SPDX-License-Identifier: BSD-3-Clause
"""curviflow-render at its defaults on a grid of the kind that broke them: the synthetic delta
wing (vtkCurvilinearFlowSource DELTA_WING_VORTEX: a conical grid graded 1e4 : 1 towards the wing,
its apex face collapsed to a singular line, a pair of conical leading-edge vortices).

Asserts, with nothing but the data file given:
- the view shows the wing at >= 1/3 of its largest projected area (the report's share);
- the run carries the dye 2 body lengths at the reference speed, with sub-steps counted;
- consecutive frames of the default animation differ by >= MIN_FRAME_LEVELS grey levels on
  average;
- a rake across the starboard core near its start (from the core line outwards, 2 core radii):
  its dye reaches >= 80 % of the arc length over the wing of vtkStreamTracer's streamlines from the
  same seeds, and downstream it winds round the core (>= 6 of 8 sectors of a ring about the core
  line hold at least half the ring's largest dye value; the rake lies in one sector).
Usage: TestDeltaWingDefaults.py CURVIFLOW_RENDER OUT_DIR. Exit 125 without a display."""
import math
import os
import shutil
import subprocess
import sys

from curviflow import vtkCurvilinearFlowSource
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkProbeFilter
from vtkmodules.vtkFiltersFlowPaths import vtkStreamTracer
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataReader, vtkXMLStructuredGridWriter

# The motion between frames at the defaults: 1.43 and 1.27 grey levels (2026-12-24, the 2-core
# VM; the texture's size follows the time budget's nominal rule); a still animation gives 0.
MIN_FRAME_LEVELS = 0.75
render, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
# The core line of the case (Kernels/SyntheticGrids.h: DeltaWingCorePoint): (x, h t x, w t x),
# t = tan(90 - sweep), h = DeltaWingCoreHeight, w = DeltaWingCoreSpan; core radius 0.06 x.
T = math.tan(math.radians(90.0 - 65.0))
CORE_HEIGHT, CORE_SPAN, CORE_RADIUS = 0.3, 0.65, 0.06


def core(x):
    return (x, CORE_HEIGHT * T * x, CORE_SPAN * T * x)


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


# Each render runs in an X server of its own (xvfb-run -a, where present): the test does not
# depend on the state that other tests' GL contexts left in a shared server.
XVFB = shutil.which("xvfb-run")
OWN_SERVER = [XVFB, "-a", "-s", "-screen 0 1024x768x24"] if XVFB else []


def run(args):
    r = subprocess.run(OWN_SERVER + [render] + args, capture_output=True, text=True)
    if r.returncode == 125 or "no display to render to" in r.stderr:
        print(r.stderr[-300:])
        sys.exit(125)
    if r.returncode != 0:
        fail(f"curviflow-render {' '.join(args)}: exit {r.returncode}\n{r.stderr[-800:]}")
    return r.stdout


source = vtkCurvilinearFlowSource()
source.SetCaseToDeltaWingVortex()
source.SetDimensions(21, 33, 33)
source.SetWallGradingRatio(1e4)
vts = os.path.join(out, "delta-wing.vts")
writer = vtkXMLStructuredGridWriter()
writer.SetInputConnection(source.GetOutputPort())
writer.SetFileName(vts)
if not writer.Write():
    fail("cannot write " + vts)
grid = source.GetOutput()

# The defaults, animated: three frames.
report = run(["--vts", vts, "--size", "240", "180", "--frames", "3", "--out",
              os.path.join(out, "default")])
print(report[report.find("flow scales:"):report.find("slicing:")])
if "the view shows the walls at " not in report:
    fail("the report does not say how large the walls are in the view")
share = float(report.split("the view shows the walls at ")[1].split(" %")[0]) / 100.0
print(f"view: the walls at {share:.2f} of their largest projected area")
if share < 1.0 / 3.0:
    fail(f"the view shows the wing at {share:.2f} of its largest projected area (< 1/3)")
if "the run carries the dye 2 body lengths" not in report or "sub-steps per texel mean" not in report:
    fail("the report does not give the run in body lengths and the sub-steps")


def grey(png):
    r = vtkPNGReader()
    r.SetFileName(png)
    r.Update()
    a = r.GetOutput().GetPointData().GetScalars()
    n, c = a.GetNumberOfTuples(), a.GetNumberOfComponents()
    return [sum(a.GetComponent(t, k) for k in range(min(c, 3))) / 3.0 for t in range(n)]


frames = [grey(os.path.join(out, "default", f"curviflow-{f:04d}.png")) for f in range(3)]
for f in range(2):
    diff = sum(abs(p - q) for p, q in zip(frames[f], frames[f + 1])) / len(frames[f])
    print(f"frames {f} -> {f + 1}: mean difference {diff:.2f} grey levels")
    if diff < MIN_FRAME_LEVELS:
        fail(f"consecutive frames differ by {diff:.2f} grey levels on average "
             f"(< {MIN_FRAME_LEVELS})")

# A rake across the starboard core near its start, on the texture a 5 s time budget gives
# (86-112 texels along i): the winding criterion below compares sectors with the ring's peak,
# which sharpens as a finer texture diffuses less (the default 20 s budget's 170 x 137 x 63
# texels: the same sectors outside the peak, 0.08-0.18, and a peak of 0.24 instead of 0.19).
x0 = 0.15
c0 = core(x0)
rake = [c0[0], c0[1], c0[2], c0[0], c0[1] + 2.0 * CORE_RADIUS * x0, c0[2]]
run(["--vts", vts, "--size", "240", "180", "--rake"] + [str(v) for v in rake] +
    ["--seeds", "7", "--time-budget", "5", "--save-textures", os.path.join(out, "textures"),
     "--out", os.path.join(out, "rake")])
reader = vtkXMLMultiBlockDataReader()
reader.SetFileName(os.path.join(out, "textures", "grid-textures.vtm"))
reader.Update()
dyed = reader.GetOutput().GetBlock(0)
dyed.GetPointData().SetActiveScalars("AdvectedTexture")


def probe(points):
    pts = vtkPoints()
    for p in points:
        pts.InsertNextPoint(p)
    poly = vtkPolyData()
    poly.SetPoints(pts)
    pf = vtkProbeFilter()
    pf.SetInputData(poly)
    pf.SetSourceData(dyed)
    pf.Update()
    a = pf.GetOutput().GetPointData().GetArray("AdvectedTexture")
    return [a.GetValue(t) for t in range(a.GetNumberOfTuples())]


DYED = 0.05  # the texture's value taken as dye (the injected dye is 1)
tracer = vtkStreamTracer()
tracer.SetInputData(grid)
tracer.SetInputArrayToProcess(0, 0, 0, 0, "Velocity")
seeds = vtkPoints()
for s in range(7):
    w = s / 6.0
    seeds.InsertNextPoint([rake[a] + w * (rake[3 + a] - rake[a]) for a in range(3)])
seed_poly = vtkPolyData()
seed_poly.SetPoints(seeds)
tracer.SetSourceData(seed_poly)
tracer.SetIntegrationDirectionToForward()
tracer.SetMaximumPropagation(10.0)
tracer.SetIntegratorTypeToRungeKutta45()
tracer.Update()
lines = tracer.GetOutput()
reach = []
for c in range(lines.GetNumberOfCells()):
    ids = lines.GetCell(c).GetPointIds()
    pts = [lines.GetPoint(ids.GetId(k)) for k in range(ids.GetNumberOfIds())]
    pts = [p for p in pts if p[0] <= 1.0]  # over the wing
    if len(pts) < 2:
        continue
    arc = [0.0]
    for a, b in zip(pts, pts[1:]):
        arc.append(arc[-1] + math.dist(a, b))
    values = probe(pts)
    last = max((k for k, v in enumerate(values) if v >= DYED), default=0)
    reach.append(arc[last] / arc[-1])
if not reach:
    fail("vtkStreamTracer drew no streamline from the rake")
reach.sort()
print(f"rake: dye reaches {100 * reach[len(reach) // 2]:.0f} % (median), "
      f"{100 * reach[0]:.0f} % (least) of {len(reach)} streamlines' arc length over the wing")
if reach[len(reach) // 2] < 0.8:
    fail("the dye reaches less than 80 % of the streamlines over the wing")

# Winding: downstream, the dye all round the core. The rake lies on one side of the core (+y);
# without the swirl its dye would stay there. A sector of a ring of 0.25 - 3 core radii about the
# core line counts as dyed where its largest value is at least half the ring's.
x1 = 0.7
c1 = core(x1)
largest = []
for s in range(8):
    phi = 2.0 * math.pi * (s + 0.5) / 8.0
    ring = [(c1[0], c1[1] + r * CORE_RADIUS * x1 * math.cos(phi),
             c1[2] + r * CORE_RADIUS * x1 * math.sin(phi)) for r in (0.25, 0.5, 1.0, 1.5, 2.0, 3.0)]
    largest.append(max(probe(ring)))
sectors = sum(1 for v in largest if v >= 0.5 * max(largest))
print(f"winding: at x = {x1} the sectors round the core hold " +
      " ".join(f"{v:.2f}" for v in largest) + f": {sectors} of 8 dyed")
if max(largest) < 0.02:
    fail("no dye reaches x = 0.7 round the core")
if sectors < 6:
    fail(f"the dye does not wind round the core (dye in {sectors} of 8 sectors)")
print("PASS")
