# SPDX-License-Identifier: BSD-3-Clause
"""A long session with the representation, in pvpython and in the GUI (issue 29, item 6):

- CHANGES property changes, each followed by a render: the properties a user turns (texture
  size, backend, scheme, texture, seeds, slicing, shading, opacity, walls, trail), in cycles
  of every change in Changes;
- RENDERS animated renders (StepsPerFrame 1 on the GPU: each render advances the texture);
- CYCLES times: a source applied, shown as the representation, rendered and removed (after
  the same with ParaView's Surface representation, whose memory growth is the baseline).

After each part, the view's OpenGL objects (textures, buffers, framebuffers, programs, counted
by vtkCurviFlowGPUContext.CountGLObjects) and this process's resident memory are compared with
their values after the part's warm-up (the second round of changes, a tenth of the renders, the
first cycle: every variant drawn once). Fails when
a count of textures, buffers or framebuffers grows, when programs grow by more than
MaxNewPrograms (VTK's shader cache), or when the memory grows by more than the part's bound.
Prints every figure. Needs no data (the plugin's Curvilinear Flow Source).

    pvpython TestPluginLongSession.py PLUGIN_FILE [CHANGES RENDERS CYCLES]
    CURVIFLOW_PLUGIN_TEST_ARGS="PLUGIN_FILE[|CHANGES|RENDERS|CYCLES]" \\
        paraview --script=TestPluginLongSession.py --exit

(200, 500 and 20 unless given; a part given 0 is left out.)
"""
import os
import sys

try:
    import plugin_test_display  # noqa: F401 (holds the X display: plugin_test_display.py)
except ImportError:
    pass  # (the GUI, through --script: Qt holds its display)

from paraview.simple import Delete, GetActiveViewOrCreate, LoadPlugin, Render, Show

Size = [320, 240]
Representation = "Curvilinear Texture Advection"
MaxNewPrograms = 0   # shader programs a later round may add to the first round's
# Bounds on the resident memory's growth after the warm-up, MiB. A leak of one texture per
# change or render (the source's 21 x 17 x 17 nodes at one texel per cell: 6400 texels of 16 B,
# 0.1 MiB) goes past them within the test's counts, and so does a cycle that keeps its source
# and pipeline; the growth seen was under 1 MiB (2026-12-24, the 2-core VM).
MaxChangesGrowthMiB = 8.0
MaxRendersGrowthMiB = 8.0
MaxCyclesGrowthMiB = 8.0
# In the GUI, beyond the Surface baseline: the GUI's own growth per cycle swings with the
# representation's panel (0.1 to 0.4 MiB a cycle with either representation over 20 to 80
# cycles, 2026-12-24).
MaxGUICyclesGrowthMiB = 16.0
GUI = False

# (property, values) changed in turn; each value differs from the one before it.
Changes = [
    ("TextureSamplingFactor", [1.5, 1.0]),
    ("AdvectionBackend", ["CPU", "GPU"]),
    ("AdvectionScheme", ["Semi-Lagrangian", "MacCormack"]),
    ("AdvectedTexture", ["White noise", "Sparse noise"]),
    ("SeedRegion", ["Everywhere", "Walls and vortex cores"]),
    ("SliceMode", ["Per cell", "Clustered", "Boundary subdivision", "Adaptive"]),
    ("GradientShading", [1, 0]),
    ("PreIntegration", [1, 0]),
    ("TextureOpacity", [0.5, 1.0]),
    ("ShowWalls", [0, 1]),
    ("TrailLength", [0.5, 1.0]),
]


def say(*words):
    """print, also to the process's own output in the GUI (whose Python output reaches the
    terminal only from its event loop, which a failure's os._exit never returns to)."""
    for stream in {id(s): s for s in (sys.stdout, sys.__stdout__) if s}.values():
        print(*words, file=stream, flush=True)


def fail(why):
    say("FAIL:", why)
    os._exit(1)  # (pvpython 5.11 crashes in its teardown after sys.exit once a view rendered)


def resident_mib():
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return 0.0


def census(view):
    """The view's live OpenGL objects by kind."""
    from curviflow import vtkCurviFlowGPUContext as Context
    window = view.GetRenderWindow()
    kinds = {"textures": Context.GLTextures, "buffers": Context.GLBuffers,
             "framebuffers": Context.GLFramebuffers, "programs": Context.GLPrograms}
    counts = {name: Context.CountGLObjects(window, kind) for name, kind in kinds.items()}
    if min(counts.values()) < 0:
        fail(f"no OpenGL context to count in: {counts}")
    return counts


def median(values):
    ordered = sorted(values)
    return ordered[len(ordered) // 2]


class Part:
    """A part's record: the OpenGL objects after its warm-up and at its end, and the resident
    memory after each unit (a change, a render, a cycle) from the warm-up on. The memory's
    growth is the median of the last third of those samples less the median of the first
    third (the allocator's own swings, a few MiB either way, are not a trend)."""

    def __init__(self, view, name, bound_mib):
        self.view, self.name, self.bound = view, name, bound_mib
        self.first, self.memory = None, []

    def unit_done(self, warm):
        if warm and self.first is None:
            self.first = census(self.view)
        if self.first is not None:
            self.memory.append(resident_mib())
            if os.environ.get("CURVIFLOW_LONG_SESSION_VERBOSE"):
                say(f"{self.name}: {len(self.memory)}: {self.memory[-1]:.1f} MiB")

    def check(self, baseline_mib=0.0):
        """Fails on leaked OpenGL objects, or when the memory grows by more than the bound
        beyond @p baseline_mib (the same part's growth with ParaView's own representation);
        returns the growth."""
        if self.first is None:
            fail(f"{self.name}: too few to warm up")
        c0, c1 = self.first, census(self.view)
        third = max(1, len(self.memory) // 3)
        m0, m1 = median(self.memory[:third]), median(self.memory[-third:])
        say(f"{self.name}: OpenGL objects {c0} after the warm-up, {c1} at the end; resident "
            f"memory {m0:.1f} -> {m1:.1f} MiB (medians of the first and last thirds of "
            f"{len(self.memory)} samples: {m1 - m0:+.1f} MiB; bound {self.bound} MiB beyond "
            f"{baseline_mib:+.1f} MiB)")
        for kind in ("textures", "buffers", "framebuffers"):
            if c1[kind] > c0[kind]:
                fail(f"{self.name}: {c1[kind] - c0[kind]} {kind} leaked")
        if c1["programs"] > c0["programs"] + MaxNewPrograms:
            fail(f"{self.name}: {c1['programs'] - c0['programs']} programs more")
        if m1 - m0 - baseline_mib > self.bound:
            fail(f"{self.name}: the resident memory grew by {m1 - m0:.1f} MiB, "
                 f"{m1 - m0 - baseline_mib:.1f} MiB beyond {baseline_mib:+.1f} MiB (bound "
                 f"{self.bound})")
        return m1 - m0


def flow_source():
    return globals()["CurvilinearFlowSource"](Dimensions=[21, 17, 17])


def show(source, view, representation=Representation):
    rep = Show(source, view)
    rep.Representation = representation
    if representation == Representation:
        rep.TextureSamplingFactor = 1.0
        rep.AdvectionSteps = 10
        rep.AdvectionBackend = "GPU"
    return rep


def property_changes(view, rep, count):
    """@p count changes in rounds over Changes, warm after the second round (the first starts
    from the defaults, not from a round's end)."""
    part = Part(view, f"{count} property changes", MaxChangesGrowthMiB)
    per_round = sum(len(values) for _, values in Changes)
    done = 0
    while done < count:
        for name, values in Changes:
            for value in values:
                if done == count:
                    break
                setattr(rep, name, value)
                Render(view)
                rep.UpdatePropertyInformation()
                error = rep.SMProxy.GetProperty("PipelineError").GetElement(0)
                if error:
                    fail(f"{name} = {value}: {error}")
                done += 1
                part.unit_done(done >= 2 * per_round)
    part.check()


def animated_renders(view, rep, count):
    """@p count renders that advance the texture, warm after a tenth of them."""
    part = Part(view, f"{count} animated renders", MaxRendersGrowthMiB)
    rep.StepsPerFrame = 1
    for i in range(count):
        Render(view)
        part.unit_done(i + 1 >= max(1, count // 10))
    part.check()
    rep.StepsPerFrame = 0


def apply_remove(view, cycles):
    """A source applied, shown, rendered and removed, @p cycles times, warm after the first:
    with ParaView's Surface representation (the baseline: the GUI's own growth, its undo stack
    and pipeline browser, ~0.4 MiB a cycle), then with this one."""
    growth = 0.0
    for representation in ("Surface", Representation):
        part = Part(view, f"{cycles} apply/remove cycles ({representation})",
                    MaxGUICyclesGrowthMiB if GUI else MaxCyclesGrowthMiB)
        for i in range(cycles):
            source = flow_source()
            show(source, view, representation)
            Render(view)
            Delete(source)
            Render(view)
            part.unit_done(True)
        growth = part.check(growth)


def main():
    global GUI
    if len(sys.argv) < 2 and os.environ.get("CURVIFLOW_PLUGIN_TEST_ARGS"):
        GUI = True
        sys.argv = ["paraview"] + os.environ["CURVIFLOW_PLUGIN_TEST_ARGS"].split("|")
    if len(sys.argv) not in (2, 5):
        sys.exit("usage: TestPluginLongSession.py PLUGIN_FILE [CHANGES RENDERS CYCLES]")
    changes, renders, cycles = (int(a) for a in sys.argv[2:5]) if len(sys.argv) == 5 else \
        (200, 500, 20)
    LoadPlugin(sys.argv[1], remote=False, ns=globals())
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = Size
    view.OrientationAxesVisibility = 0
    source = flow_source()
    rep = show(source, view)
    Render(view)
    if changes:
        property_changes(view, rep, changes)
    if renders:
        animated_renders(view, rep, renders)
    Delete(source)
    if cycles:
        apply_remove(view, cycles)
    say("PASS")


if __name__ == "__main__":
    main()
