#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The deposits of plan_bo.json beside plan_w.json's default ones, as mean profiles in units of
the bead radius: z(rho) / R_min against rho / R_min, a panel per water content; and the height
of every paper-preset deposit's core against Bo.

    /usr/bin/python3 scripts/study_bo_profiles.py [--csv docs/study/results.csv docs/study/results_bo.csv]
                                                  [--seeds 1 3] [--out docs/study/profiles_bo.png]
                                                  [--core-out docs/study/core_height_vs_bo.png]

The R_min rows keep the bead count and D/d and scale the cylinder with the beads, so without
the Bond number their profiles in bead radii would coincide; the gamma and theta rows keep
the geometry and change Bo through the liquid. Reads each row's run directory (the --out of its
`command`: profile.csv; the directories are not in the repository, run the study first) and
leaves out, naming them on stderr, the rows whose directory is not on this machine. Rows of
the listed seeds are drawn; a seed other than the first is named in the legend (plan_bo varies
the parameters on seed 1; a second seed stands in where seed 1's default run is not here).

The core height is the mean of the mean profile z(rho) over 5 <= rho / R_min <= 25 (inside the
cylinder's footprint, which ends at 31 R_min, and away from the axis's few beads), in R_min:
the part of the fill that stood when the cylinder was lifted. It is drawn for every paper-preset
row of every CSV given, each seed, both wall readings, and printed as a table with the fill's
height in R_min: 90 for every row but the rho_s ones (400 g of denser beads are half as many, a
fill of 45 R_min), which are drawn hollow and grey, since a lower fill leaves a lower core.
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from render_deposit import read_csv  # noqa: E402
from study_deposits import options  # noqa: E402

# plan_bo's parameters, their CSV columns, their defaults (the paper preset's) and legend labels
PARAMETERS = (("R_min", "r_min_m", 1e-3, lambda v: f"R_min {v * 1e3:g} mm"),
              ("gamma", "gamma_N_per_m", 0.072, lambda v: f"\u03b3 {v * 1e3:g} mN/m"),
              ("theta", "theta_deg", 0.0, lambda v: f"\u03b8 {v:g}\u00b0"),
              ("rho_s", "rho_s_kg_per_m3", 2500.0, lambda v: f"\u03c1_s {v:g}"),
              ("g", "g_m_per_s2", 9.81, lambda v: f"g {v:g}"))


def moved(r):
    """The plan_bo parameters the row moves away from the defaults, in PARAMETERS' order."""
    return [(name, float(r[col]), text) for name, col, default, text in PARAMETERS
            if abs(float(r[col]) - default) > 1e-9 * max(abs(default), 1.0)]


def out_dir(command):
    return options(command)["--out"]


def profile(run_dir):
    """The mean profile of a run: (rho, z) pairs [m] from its profile.csv."""
    _, rows = read_csv(os.path.join(run_dir, "profile.csv"))
    return [(float(p["rho_mid_m"]), float(p["z_mean_m"])) for p in rows]


def label(r, first_seed):
    parts = [f"R_min {float(r['r_min_m']) * 1e3:g} mm"] + [text(v) for name, v, text in moved(r) if name != "R_min"]
    if int(r["seed"]) != first_seed:
        parts.append(f"seed {r['seed']}")
    return ", ".join(parts) + f": Bo {float(r['Bo_printed']):.2g}, \u03b1_A {float(r['alpha_deg']):.1f}\u00b0"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--csv", nargs="+", default=["docs/study/results.csv", "docs/study/results_bo.csv"])
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 3])
    ap.add_argument("--out", default="docs/study/profiles_bo.png")
    ap.add_argument("--core-out", default="docs/study/core_height_vs_bo.png")
    a = ap.parse_args()
    every = []
    for path in a.csv:
        with open(path, newline="") as f:
            every += [r for r in csv.DictReader(f) if r["preset"] == "paper"]
    present = [r for r in every if os.path.exists(os.path.join(out_dir(r["command"]), "profile.csv"))]
    for r in every:
        if r not in present:
            print(f"study_bo_profiles.py: left out, no run directory here: {out_dir(r['command'])}", file=sys.stderr)
    here = [r for r in present if int(r["seed"]) in a.seeds and float(r["w"]) in (0.01, 0.0025)
            and r["wall_reading"] == "harmonic"]
    if not here:
        sys.exit("study_bo_profiles.py: no run to draw (run the study first)")
    ws = sorted({float(r["w"]) for r in here}, reverse=True)
    fig, axes = plt.subplots(1, len(ws), figsize=(6.0 * len(ws), 4.2), squeeze=False, sharey=True)
    for ax, w in zip(axes[0], ws):
        for r in sorted((r for r in here if float(r["w"]) == w), key=lambda r: float(r["Bo_printed"])):
            rm = float(r["r_min_m"])
            p = profile(out_dir(r["command"]))
            kind = varied(r)
            ax.plot([x / rm for x, _ in p], [z / rm for _, z in p], lw=1.6 if kind == "R_min" else 1.0,
                    ls="--" if kind in ("gamma", "theta") else "-", label=label(r, a.seeds[0]))
        # the cylinder's inner radius in bead radii: D = 62 R_min / (1 mm) for every row here
        ax.axvline(31, color="0.5", lw=0.7, ls=":")
        ax.text(31.5, 1, "cylinder wall", fontsize=6, color="0.4", rotation=90, va="bottom")
        ax.set_title(f"w = {100 * w:g} %", fontsize=8)
        ax.set_xlabel("rho / R_min", fontsize=7)
        ax.set_xlim(left=0)
        ax.set_ylim(bottom=0)
        ax.tick_params(labelsize=6)
        ax.legend(fontsize=6, frameon=False)
    axes[0][0].set_ylabel("mean height z(rho) / R_min", fontsize=7)
    fig.suptitle("Mean deposit profiles in bead radii (mean over 12 sectors); solid: default liquid or scaled "
                 "beads, dashed: gamma or theta changed", fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=130)
    plt.close(fig)
    print(a.out)
    draw_core_heights(present, a.core_out)
    print(a.core_out)
    return 0


def varied(r):
    """Which of plan_bo's parameters the row moves away from the defaults (none: plan_w's w)."""
    m = moved(r)
    return m[0][0] if m else "w (plan_w)"


def fill(r):
    """The settled fill's height in R_min."""
    return float(r["fill_height_m"]) / float(r["r_min_m"])


def core_height(r):
    rm = float(r["r_min_m"])
    z = [z / rm for x, z in profile(out_dir(r["command"])) if 5 <= x / rm <= 25]
    return sum(z) / len(z)


def draw_core_heights(rows, path):
    marks = {"w (plan_w)": "o", "gamma": "s", "theta": "^", "R_min": "D", "rho_s": "v", "g": "P"}
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    print("| Bo printed | varied | w | seed | wall reading | fill / R_min | core height / R_min | alpha_A [deg] |")
    print("| ---: | --- | ---: | ---: | --- | ---: | ---: | ---: |")
    for r in sorted(rows, key=lambda r: float(r["Bo_printed"])):
        print(f"| {float(r['Bo_printed']):.3f} | {varied(r)} | {100 * float(r['w']):g} % | {r['seed']} | "
              f"{r['wall_reading']} | {fill(r):.0f} | {core_height(r):.1f} | {float(r['alpha_deg']):.1f} |")
    for kind, m in marks.items():
        for reading, filled in (("harmonic", True), ("printed", False)):
            for full in (True, False):
                sel = [r for r in rows if varied(r) == kind and r["wall_reading"] == reading
                       and (abs(fill(r) / 90 - 1) < 0.05) == full]
                if not sel:
                    continue
                pts = [(float(r["Bo_printed"]), core_height(r)) for r in sel]
                style = {} if full and filled else {"mfc": "none"}
                if not full:
                    style["color"] = "0.5"
                ax.plot(*zip(*pts), m, ms=5, **style,
                        label=kind + ("" if filled else ", printed wall reading")
                        + ("" if full else f", fill {fill(sel[0]):.0f} R_min"))
    ax.axhline(90, color="0.5", lw=0.7, ls=":")
    ax.text(0.02, 88, "the settled fill (90 R_min)", fontsize=6, color="0.4", va="top")
    ax.set_xscale("symlog", linthresh=0.05, linscale=0.5)  # linear near 0: the dry runs at Bo = 0
    ax.set_xlim(0, 6)
    ax.set_xlabel("Bo (printed convention; linear below 0.05)")
    ax.set_ylabel("core height [R_min] (mean z at 5-25 R_min from the axis)")
    ax.set_title("What stood when the cylinder was lifted, against Bo (paper preset, every seed)", fontsize=8)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=6, frameon=False)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
