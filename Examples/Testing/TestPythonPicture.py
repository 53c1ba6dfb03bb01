# SPDX-License-Identifier: BSD-3-Clause
"""Examples/Python/curviflow_picture.py as a user runs it, on every input format it reads: the
blunt fin (PLOT3D, its default), the two-block blunt fin (PLOT3D multi-grid), a two-zone
CGNS file and the same blocks as a .vtm (written by Example-data-input), a .pvts of two pieces
and a .vts with cell data. Each run exits 0, says "wrote:", and its picture is not empty (more
than 2 % of the pixels differ from the background); the CGNS and .vtm pictures are the same;
a file of an unknown type is an error. The PLOT3D cases are skipped without ../shared/data
(the test reports skipped, 125, only when nothing could run).

usage: TestPythonPicture.py SCRIPT DATA_DIR DATA_INPUT_DIR OUT_DIR"""
import os
import subprocess
import sys

from picture_checks import covered, pixels

COVERED_FRACTION = 0.02  # of the pixels, not background
BACKGROUND_LEVEL = 24    # a pixel with a channel this far from the background's is not it
SAME_LEVELS = 0.5        # mean |CGNS - vtm| per channel
# (One texel per cell: the same texture in every run; from the screen, its size would follow a
# step's measured cost.)
SMALL = ["--size", "200", "150", "--steps", "20", "--factor", "1"]


def main():
    script, data, inputs, out = sys.argv[1:5]
    os.makedirs(out, exist_ok=True)
    cases = [("bluntfin", ["--xyz", os.path.join(data, "bluntfin/bluntfinxyz.bin"),
                           "--q", os.path.join(data, "bluntfin/bluntfinq.bin")]),
             ("twoblock", ["--xyz", os.path.join(data, "bluntfin_multiblock/multi-bin.xyz"),
                           "--q", os.path.join(data, "bluntfin_multiblock/multi-bin.q")]),
             ("cgns", [os.path.join(inputs, "annulus.cgns")]),
             ("vtm", [os.path.join(inputs, "annulus.vtm")]),
             ("pvts", [os.path.join(inputs, "half.pvts")]),
             ("cells", [os.path.join(inputs, "cells.vts"), "--array", "Momentum"])]
    failures, ran, pictures = [], 0, {}
    for name, args in cases:
        if not all(os.path.exists(a) for a in args if os.sep in a):
            print(f"{name}: input absent")
            continue
        ran += 1
        picture = os.path.join(out, name + ".png")
        p = subprocess.run([sys.executable, script] + args + SMALL + ["--out", picture],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=300)
        text = p.stdout.decode("utf-8", "replace")
        if p.returncode != 0 or "wrote:" not in text or not os.path.isfile(picture):
            failures.append(f"{name}: exit {p.returncode}\n{text[-2000:]}")
            continue
        values, nc = pixels(picture)
        pictures[name] = values
        c = covered(values, nc, BACKGROUND_LEVEL)
        print(f"{name}: exit 0, {100 * c:.1f} % of the pixels show the grid or the flow; "
              + text.strip().splitlines()[-2])
        if c <= COVERED_FRACTION:
            failures.append(f"{name}: an empty picture ({100 * c:.1f} % covered)")
    if "cgns" in pictures and "vtm" in pictures:
        a, b = pictures["cgns"], pictures["vtm"]
        diff = sum(abs(x - y) for x, y in zip(a, b)) / len(a)
        print(f"CGNS vs .vtm of the same blocks: mean difference {diff:.3f} levels")
        if len(a) != len(b) or diff > SAME_LEVELS:
            failures.append(f"the CGNS picture differs from the .vtm one ({diff:.3f} levels)")
    # A PLOT3D grid file given as DATA, without its solution: refused by its type.
    with open(os.path.join(out, "grid.xyz"), "wb") as f:
        f.write(b"\0" * 64)
    p = subprocess.run([sys.executable, script, os.path.join(out, "grid.xyz")],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=60)
    if p.returncode == 0 or b"unknown data file type '.xyz'" not in p.stdout:
        failures.append("an unknown file type was not refused: " + p.stdout.decode()[-500:])
    for f in failures:
        print("FAIL", f)
    if not ran:
        print("no input could be found: skipped")
        return 125
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
