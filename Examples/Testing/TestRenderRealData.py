# SPDX-License-Identifier: BSD-3-Clause
"""curviflow-render with nothing but a data file, as a new user runs it, on every data set in
../shared/data (PLOT3D single and multi-block): it exits 0, finds the body's walls (the report
names wall quads), the picture is not empty (more than 2 % of the pixels differ from the
background, the picture's most common colour) and the flow moves (two frames differ by more
than 0.05 levels on average); the texture is sized from the screen, within a shorter time
budget than the default. Reports skipped (125) when the data is absent.

usage: TestRenderRealData.py CURVIFLOW_RENDER DATA_DIR OUT_DIR"""
import os
import subprocess
import sys

from picture_checks import covered, pixels

COVERED_FRACTION = 0.02   # of the pixels, not background
MOVING_LEVELS = 0.05      # mean |frame 1 - frame 0| per channel
BACKGROUND_LEVEL = 24     # a pixel with a channel this far from the background's is not it
TIME_BUDGET = 5           # seconds of advection (the default, 20, makes a long test)

CASES = [
    ("bluntfin", "bluntfin/bluntfinxyz.bin", "bluntfin/bluntfinq.bin"),
    ("combustor", "combustor/combxyz.bin", "combustor/combq.bin"),
    ("lox_post", "lox_post/postxyz.bin", "lox_post/postq.bin"),
    ("bluntfin_multiblock", "bluntfin_multiblock/multi-bin.xyz", "bluntfin_multiblock/multi-bin.q"),
]


def main():
    render, data, out = sys.argv[1:4]
    failures, ran = [], 0
    for name, xyz, q in CASES:
        xyz, q = os.path.join(data, xyz), os.path.join(data, q)
        if not (os.path.exists(xyz) and os.path.exists(q)):
            print(f"{name}: data absent")
            continue
        ran += 1
        folder = os.path.join(out, name)
        cmd = [render, "--xyz", xyz, "--q", q, "--frames", "2", "--size", "240", "180",
               "--time-budget", str(TIME_BUDGET), "--out", folder]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            failures.append(f"{name}: exit {p.returncode}: {p.stderr[-400:]}")
            continue
        a, nc = pixels(os.path.join(folder, "curviflow-0000.png"))
        b, _ = pixels(os.path.join(folder, "curviflow-0001.png"))
        fraction = covered(b, nc, BACKGROUND_LEVEL)
        if "wall quads" not in p.stdout:
            failures.append(f"{name}: no walls found")
        moving = sum(abs(x - y) for x, y in zip(a, b)) / len(a)
        print(f"{name}: {100 * fraction:.1f} % of the pixels show the flow, frames differ by "
              f"{moving:.3f} levels")
        if fraction <= COVERED_FRACTION:
            failures.append(f"{name}: empty picture ({100 * fraction:.2f} % covered)")
        if moving <= MOVING_LEVELS:
            failures.append(f"{name}: the picture does not move ({moving:.4f} levels)")
    for f in failures:
        print("FAIL " + f)
    if ran == 0:
        print("no data set found: skipped")
        return 125
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
