#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Side-view PNG of a hollow-cylinder deposit (the paper's Figs. 3 and 5) from the files that
`capillary repose --out DIR` writes.

Left: the beads projected onto the vertical x-z plane through the heap axis (as the camera in the
paper's Fig. 1 sees them), drawn to scale as discs, coloured by depth (distance along the line of
sight), nearest last, with the metric-B fitted lines of that silhouette plane and the fitted
height window. Beads tagged as stuck to the cylinder wall are drawn in red. Right: the mean
profile z(rho) (mean, min-max band over the 12 sectors) with the pooled metric-A fit.

Usage (Debian's python3 with matplotlib):
    /usr/bin/python3 scripts/render_deposit.py DIR [--title TEXT] [--out FILE]
reads DIR/particles_final.csv, DIR/fits.csv, DIR/profile.csv and writes DIR/deposit.png.
"""
import argparse
import csv
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402


def read_csv(path):
    header = {}
    rows = []
    with open(path, newline="") as f:
        lines = []
        for line in f:
            if line.startswith("#"):
                for k, v in re.findall(r"(\w+)=([^\s]+)", line):
                    header[k] = v
                continue
            lines.append(line)
    for row in csv.DictReader(lines):
        rows.append(row)
    return header, rows


def load_run(run_dir, particles="particles_final.csv"):
    """A run directory's beads (relative to the heap axis and the base), fits and profile."""
    _, parts = read_csv(os.path.join(run_dir, particles))
    win, fits = read_csv(os.path.join(run_dir, "fits.csv"))
    _, prof = read_csv(os.path.join(run_dir, "profile.csv"))
    x0, y0 = (float(v) for v in win["axis_m"].split(","))
    zb = float(win.get("base_z_m", 0))
    beads = {
        "x": np.array([float(p["x_m"]) for p in parts]) - x0,
        "y": np.array([float(p["y_m"]) for p in parts]) - y0,
        "z": np.array([float(p["z_m"]) for p in parts]) - zb,
        "r": np.array([float(p["r_m"]) for p in parts]),
        "tag": np.array([int(p["tag"]) for p in parts]),
    }
    return beads, win, fits, prof


def draw_side_view(ax, beads, win, fits, xr, zr, fit_lines=True, linewidth=0.15):
    """The beads projected onto the vertical x-z plane through the heap axis, drawn to scale as
    discs coloured by depth (nearest last), beads stuck to the wall in red; with the metric-B
    lines of that plane and the fitted height window if fit_lines. xr, zr: half width and
    height of the view [mm]."""
    x, y, z, r, tag = beads["x"], beads["y"], beads["z"], beads["r"], beads["tag"]
    mm = 1e3
    z_lo, z_hi = float(win["z_lo_m"]), float(win["z_hi_m"])
    # Camera at y = -inf looking along +y: depth = y; draw far (large y) first.
    order = np.argsort(-y)
    dep = order[tag[order] == 0]
    stuck = order[tag[order] != 0]
    lim = max(np.abs(y[dep]).max() if dep.size else 1e-3, 1e-3)
    cmap = plt.get_cmap("viridis")
    cols = cmap(0.5 * (1 - y[dep] / lim))
    ec = EllipseCollection(2 * r[dep] * mm, 2 * r[dep] * mm, np.zeros(dep.size), units="xy",
                           offsets=np.column_stack([x[dep] * mm, z[dep] * mm]), offset_transform=ax.transData,
                           facecolors=cols, edgecolors="k", linewidths=linewidth)
    ax.add_collection(ec)
    if stuck.size:
        es = EllipseCollection(2 * r[stuck] * mm, 2 * r[stuck] * mm, np.zeros(stuck.size), units="xy",
                               offsets=np.column_stack([x[stuck] * mm, z[stuck] * mm]),
                               offset_transform=ax.transData, facecolors="tab:red", edgecolors="k",
                               linewidths=linewidth)
        ax.add_collection(es)
    if fit_lines:
        # Metric B lines of the plane at 0 deg (the x-z silhouette shown).
        for f in fits:
            if f["metric"] != "B" or f["valid"] != "1" or abs(float(f["plane_deg"])) > 1e-9:
                continue
            a0, b0 = float(f["intercept_m"]), float(f["slope"])
            s = np.linspace(float(f["rho_min_m"]), float(f["rho_max_m"]), 2)
            side = int(f["side"])
            ax.plot(side * s * mm, (a0 + b0 * s) * mm, color="tab:orange", lw=2.2,
                    label=None if side < 0 else "metric B fit (this view)")
        for zz in (z_lo, z_hi):
            ax.axhline(zz * mm, color="0.4", lw=0.6, ls=":")
    ax.set_xlim(-xr, xr)
    ax.set_ylim(0, zr)
    ax.set_aspect("equal")
    ax.axhline(0, color="k", lw=0.8)


def view_extent(beads):
    """Half width and height [mm] that hold every bead of a deposit."""
    x, z, r = beads["x"], beads["z"], beads["r"]
    return max(np.abs(x).max() + r.max(), 1e-3) * 1e3, max((z + r).max() * 1e3 * 1.15, 1)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("--title", default="")
    ap.add_argument("--out", default=None)
    ap.add_argument("--particles", default="particles_final.csv")
    a = ap.parse_args()

    beads, win, fits, prof = load_run(a.dir, a.particles)
    z_lo, z_hi = float(win["z_lo_m"]), float(win["z_hi_m"])
    mm = 1e3
    xr, zr = view_extent(beads)
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 6.6 * zr / (2 * xr) + 1.3),
                                  gridspec_kw={"width_ratios": [2, 1]})
    draw_side_view(ax, beads, win, fits, xr, zr)
    ax.set_xlabel("x [mm] (side view, depth coloured)")
    ax.set_ylabel("height above base [mm]")
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="upper right", fontsize=7, frameon=False)

    rho = np.array([float(p["rho_mid_m"]) for p in prof])
    zm = np.array([float(p["z_mean_m"]) for p in prof])
    zmin = np.array([float(p["z_min_m"]) for p in prof])
    zmax = np.array([float(p["z_max_m"]) for p in prof])
    ax2.fill_between(rho * mm, zmin * mm, zmax * mm, color="0.85", label="min-max over sectors")
    ax2.plot(rho * mm, zm * mm, "k.-", ms=3, lw=0.8, label="mean profile z(rho)")
    for f in fits:
        if f["metric"] == "A_pooled" and f["valid"] == "1":
            a0, b0 = float(f["intercept_m"]), float(f["slope"])
            s = np.linspace(float(f["rho_min_m"]), float(f["rho_max_m"]), 2)
            ax2.plot(s * mm, (a0 + b0 * s) * mm, color="tab:blue", lw=2,
                     label="metric A pooled fit (%.1f deg)" % float(f["alpha_deg"]))
    for zz in (z_lo, z_hi):
        ax2.axhline(zz * mm, color="0.4", lw=0.6, ls=":")
    ax2.set_xlim(0, xr)
    ax2.set_ylim(0, zr)
    ax2.set_aspect("equal")
    ax2.set_xlabel("rho [mm]")
    if ax2.get_legend_handles_labels()[0]:
        ax2.legend(loc="upper right", fontsize=7, frameon=False)
    if a.title:
        ax.set_title(a.title, fontsize=10, loc="left")
    fig.tight_layout()
    out = a.out or os.path.join(a.dir, "deposit.png")
    fig.savefig(out, dpi=110, bbox_inches="tight")
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
