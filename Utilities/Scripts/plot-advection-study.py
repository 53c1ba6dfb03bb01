#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Plots of build/bin/BenchAdvectionStudy's advection.csv: per data set, two panels over the CPU
time per step: the median path error against P-Space RK45 (cells, COORDINATES mode) and the dye
blob's spread beyond the diffusion-free blob (cells, PROPERTY mode). Colour: the texture's
oversampling factor; marker: the integrator; fill: the storage precision (filled float32, open
float16, cross uint8). The Pareto front of each panel (the configurations no other beats in
both time and error) is drawn as a line.

    python3 Utilities/Scripts/plot-advection-study.py out/advection/advection.csv docs/advection
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = {"1": "tab:blue", "2": "tab:orange", "4": "tab:green"}
MARKERS = {"Euler": "o", "RK2": "s", "RK4": "^"}


def pareto(points):
    """The points (time, error) that no other point beats in both."""
    front = []
    for p in sorted(points):
        if not front or p[1] < front[-1][1]:
            front.append(p)
    return front


def draw(ax, rows, time_key, error_key, ylabel):
    for r in rows:
        t, e = float(r[time_key]), float(r[error_key])
        colour, marker = COLOURS[r["factor"]], MARKERS[r["integrator"]]
        if r["precision"] == "float32":
            ax.scatter(t, e, color=colour, marker=marker, s=40)
        elif r["precision"] == "float16":
            ax.scatter(t, e, facecolors="none", edgecolors=colour, marker=marker, s=40)
        else:
            ax.scatter(t, e, color=colour, marker="x", s=40)
    front = pareto([(float(r[time_key]), float(r[error_key])) for r in rows])
    ax.plot([p[0] for p in front], [p[1] for p in front], "k--", lw=0.8, label="Pareto front")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("CPU time per step (s)")
    ax.set_ylabel(ylabel)
    ax.grid(True, which="both", alpha=0.3)


def legend(ax):
    handles = [plt.Line2D([], [], color=c, marker="o", ls="", label=f"factor {f}")
               for f, c in COLOURS.items()]
    handles += [plt.Line2D([], [], color="grey", marker=m, ls="", label=i)
                for i, m in MARKERS.items()]
    handles += [plt.Line2D([], [], color="grey", marker="o", ls="", label="float32"),
                plt.Line2D([], [], color="grey", marker="o", mfc="none", ls="", label="float16"),
                plt.Line2D([], [], color="grey", marker="x", ls="", label="uint8"),
                plt.Line2D([], [], color="k", ls="--", lw=0.8, label="Pareto front")]
    ax.legend(handles=handles, fontsize=7, loc="best")


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: plot-advection-study.py ADVECTION_CSV OUT_DIR")
    with open(sys.argv[1], newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{sys.argv[1]}: no rows")
    os.makedirs(sys.argv[2], exist_ok=True)
    for data in sorted({r["data"] for r in rows}):
        mine = [r for r in rows if r["data"] == data]
        fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.6))
        draw(a, mine, "coordinate_s_per_step", "path_median",
             "median path error vs P-Space RK45 (cells)")
        draw(b, mine, "property_s_per_step", "blob_spread",
             "dye blob spread beyond the exact blob (cells)")
        legend(a)
        fig.suptitle(f"{data}: the advection stage, error over cost (same physical time)")
        fig.tight_layout()
        name = os.path.join(sys.argv[2], data.replace(" ", "-").lower() + ".png")
        fig.savefig(name, dpi=90)
        plt.close(fig)
        print("wrote", name)


if __name__ == "__main__":
    main()
