#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Plot of build/bin/BenchSliceScaling's scaling.csv: frame time (solid: the median frame;
dotted: the first frame, which builds what the view does not change) over the number of grid
cells, one line per mode, log-log, with the slope of a frame time proportional to the cells
for comparison.

    python3 Utilities/Scripts/plot-slice-scaling.py out/scaling/scaling.csv docs/study
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: plot-slice-scaling.py SCALING_CSV OUT_DIR")
    with open(sys.argv[1], newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{sys.argv[1]}: no rows")
    os.makedirs(sys.argv[2], exist_ok=True)
    fig, ax = plt.subplots(figsize=(7.5, 5))
    modes = []
    for r in rows:
        if r["mode"] not in modes:
            modes.append(r["mode"])
    for i, mode in enumerate(modes):
        mine = sorted((int(r["cells_per_axis"]) ** 3, float(r["median_s"]), float(r["first_s"]))
                      for r in rows if r["mode"] == mode)
        colour = f"C{i}"
        ax.plot([m[0] for m in mine], [m[1] for m in mine], "o-", color=colour, label=mode)
        ax.plot([m[0] for m in mine], [m[2] for m in mine], ":", color=colour)
    cells = sorted({int(r["cells_per_axis"]) ** 3 for r in rows})
    base = min(float(r["median_s"]) for r in rows)
    ax.plot(cells, [base * c / cells[0] for c in cells], "k--", lw=0.8,
            label="proportional to the cells")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("grid cells")
    ax.set_ylabel("seconds per frame (dotted: first frame)")
    ax.set_title("Frame time over grid size (synthetic O-grid, n³ cells)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    name = os.path.join(sys.argv[2], "scaling.png")
    fig.savefig(name, dpi=90)
    print("wrote", name)


if __name__ == "__main__":
    main()
