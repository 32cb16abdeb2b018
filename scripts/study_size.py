#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Issue 12, 4c: the repose angle against the cylinder's diameter D at w = 0 and 1 %, from the
study's CSVs: plan_size.json's runs (D = 30 and 45 mm, the paper's fill height over D) beside
plan_w.json's 62 mm runs at the same water contents.

    /usr/bin/python3 scripts/study_size.py [--csv docs/study/results_size.csv docs/study/results.csv] [--out docs/study]

Prints a Markdown table (per D and w: the seeds' metric-A angles, their mean and spread, the
beads, the core porosity, B and C beside A) and draws OUT/alpha_vs_diameter.png. Rows with
other surface or liquid parameters than the defaults (plan_bo.json's) are left out, as are
water contents other than 0 and 1 %.
"""
import argparse
import csv
import os
import sys

import numpy as np

DEFAULTS = {"gamma_N_per_m": 0.072, "theta_deg": 0.0, "r_min_m": 0.001, "rho_s_kg_per_m3": 2500.0,
            "g_m_per_s2": 9.81}


def rows_of(paths):
    out = []
    for p in paths:
        if not os.path.exists(p):
            print(f"study_size.py: {p} not found: skipped", file=sys.stderr)
            continue
        with open(p) as f:
            out += list(csv.DictReader(f))
    keep = []
    for r in out:
        if r["wall_reading"] != "harmonic":
            continue
        if any(abs(float(r[k]) - v) > 1e-9 * max(1.0, v) for k, v in DEFAULTS.items()):
            continue
        w = float(r["w"])
        if not (w == 0 or abs(w - 0.01) < 1e-12):
            continue
        keep.append(r)
    return keep


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--csv", nargs="+", default=["docs/study/results_size.csv", "docs/study/results.csv"])
    ap.add_argument("--out", default="docs/study")
    a = ap.parse_args()
    rows = rows_of(a.csv)
    if not rows:
        sys.exit("study_size.py: no rows at w = 0 or 1 % with the default parameters")
    groups = {}
    for r in rows:
        groups.setdefault((round(float(r["diameter_m"]) * 1e3, 1), float(r["w"])), []).append(r)

    print("| D [mm] | w | seeds | α A per seed [deg] | α A mean ± std [deg] | α B mean | α C mean | beads | core porosity |")
    print("| ---: | ---: | ---: | --- | ---: | ---: | ---: | ---: | ---: |")
    for (d, w), rs in sorted(groups.items()):
        rs.sort(key=lambda r: int(r["seed"]))
        al = np.array([float(r["alpha_deg"]) for r in rs])
        sd = f" ± {al.std(ddof=1):.2f}" if len(al) > 1 else ""
        print(f"| {d:g} | {w * 100:g} % | {len(rs)} | {', '.join(f'{x:.2f}' for x in al)} | {al.mean():.2f}{sd} | "
              f"{np.mean([float(r['alpha_silhouette_deg']) for r in rs]):.2f} | "
              f"{np.mean([float(r['alpha_height_deg']) for r in rs]):.2f} | "
              f"{np.mean([int(r['particles']) for r in rs]):.0f} | {np.mean([float(r['porosity']) for r in rs]):.3f} |")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.0, 4.2))
    for w, colour, label in ((0.0, "tab:blue", "w = 0"), (0.01, "tab:red", "w = 1 %")):
        ds = sorted(d for (d, ww) in groups if ww == w)
        if not ds:
            continue
        for d in ds:
            al = [float(r["alpha_deg"]) for r in groups[(d, w)]]
            ax.plot([d] * len(al), al, "o", color=colour, alpha=0.45, ms=4)
        means = [np.mean([float(r["alpha_deg"]) for r in groups[(d, w)]]) for d in ds]
        ax.plot(ds, means, "-", color=colour, lw=1.5, label=label + " (line: seed mean)")
    ax.set_xlabel("cylinder diameter D [mm] (fill height 1.45 D, beads 2–2.5 mm)")
    ax.set_ylabel("repose angle α, metric A [deg]")
    ax.set_title("Size: α against D (dots: one run each)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = os.path.join(a.out, "alpha_vs_diameter.png")
    fig.savefig(path, dpi=120)
    print(f"\nwrote {path}", file=sys.stderr)


if __name__ == "__main__":
    main()
