#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Plots of build/bin/BenchSliceStudy's study.csv: per data set, the image error against the
exact reference (RMSE, 8-bit levels) over the frame time, one marker per mode and texture, the
Pareto front (the modes no other beats in both) drawn as a line, and the physical floor (the
same slice fragments with one texture fetch each) as a vertical line: no slicing mode's frame
can be faster on that machine.

    python3 Utilities/Scripts/plot-slice-study.py out/study/study.csv docs/study
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def pareto(points):
    """The points (time, error, label) that no other point beats in both."""
    front = []
    for p in sorted(points):
        if not front or p[1] < front[-1][1]:
            front.append(p)
    return front


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: plot-slice-study.py STUDY_CSV OUT_DIR")
    with open(sys.argv[1], newline="") as f:
        rows = [r for r in csv.DictReader(f) if not r["mode"].startswith("Reference")]
    os.makedirs(sys.argv[2], exist_ok=True)
    for data in sorted({r["data"] for r in rows}):
        fig, ax = plt.subplots(figsize=(7.5, 5))
        for texture, marker in (("dense noise", "o"), ("sparse spots", "s")):
            mine = [r for r in rows if r["data"] == data and r["texture"] == texture]
            for r in mine:
                if r["mode"].startswith("Physical floor") and float(r["frame_s"]) > 0:
                    ax.axvline(float(r["frame_s"]), linestyle=":", linewidth=0.8,
                               color="grey" if marker == "o" else "black",
                               label="physical floor, " + texture)
            pts = [(float(r["frame_s"]), float(r["rmse"]), r["mode"])
                   for r in mine if float(r["rmse"]) > 0]
            if not pts:
                continue
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], marker=marker,
                       label=texture)
            for t, e, label in pts:
                short = label.replace("BoundarySubdivision", "Boundary").replace(
                    " + SmartVolumeMapper", "").replace("ResampleToImage", "Resample")
                ax.annotate(short, (t, e),
                            fontsize=6, xytext=(3, 2), textcoords="offset points")
            front = pareto(pts)
            ax.plot([p[0] for p in front], [p[1] for p in front], "--", linewidth=0.8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("frame time (s, log scale)")
        ax.set_ylabel("RMSE against the exact reference (8-bit levels, log scale)")
        ax.set_title(data + ": error against frame time (dashed: Pareto front)")
        ax.legend()
        fig.tight_layout()
        name = os.path.join(sys.argv[2], data.replace(" ", "-").lower() + ".png")
        fig.savefig(name, dpi=110)
        plt.close(fig)
        print("wrote", name)


if __name__ == "__main__":
    main()
