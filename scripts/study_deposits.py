#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The study's deposits side by side (the paper's Figs. 3 and 5): one side view per run of
plan_w.json, a row per water content, a column per seed, every panel to the same scale.

    /usr/bin/python3 scripts/study_deposits.py [--csv docs/study/results.csv] [--out docs/study/deposits.png]
                                               [--profiles-out docs/study/profiles.png] [--seeds 2 3]
                                               [--skip-missing]

Reads the CSV that `capillary study` writes and, for each row of the paper preset that varies
only w (and the seed and the post-settle step), the run directory named by its `command`
(--out DIR: particles_final.csv, fits.csv, profile.csv; the directories are not in the
repository, run the study first). A panel shows the beads in front of the heap's axis (the
half nearer the camera, which carries the silhouette) as discs to scale, coloured by depth,
beads stuck to the cylinder wall in red, and is titled with w and the angle alpha_A; runs
stepped at 2e-5 s after the settle are marked with a dagger. The second figure draws the same
runs' mean profiles z(rho) (profile.csv: the mean over the sectors), a panel per seed, with the
cylinder's inner radius marked.
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from render_deposit import draw_side_view, load_run, view_extent  # noqa: E402

# Options of a plan_w.json run: anything else makes the row another study's.
W_STUDY_OPTIONS = {"--checkpoint-every", "--preset", "--progress", "--seed", "--threads", "--w", "--out",
                   "--dt-after-settle"}


def options(command):
    """The --name value pairs of a `capillary repose` command line."""
    words = command.split()[2:]
    out = {}
    for k, word in enumerate(words):
        if word.startswith("--"):
            out[word] = words[k + 1] if k + 1 < len(words) and not words[k + 1].startswith("--") else ""
    return out


def w_study_rows(paths):
    rows = []
    for path in paths:
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                o = options(r["command"])
                if o.get("--preset") == "paper" and set(o) <= W_STUDY_OPTIONS:
                    rows.append((int(r["seed"]), float(r["w"]), r, o))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--csv", nargs="+", default=["docs/study/results.csv"])
    ap.add_argument("--out", default="docs/study/deposits.png")
    ap.add_argument("--profiles-out", default="docs/study/profiles.png")
    ap.add_argument("--seeds", type=int, nargs="+", help="only these seeds' columns")
    ap.add_argument("--skip-missing", action="store_true",
                    help="leave out the rows whose run directory is not on this machine (listed on stderr) "
                         "instead of stopping")
    a = ap.parse_args()
    rows = [x for x in w_study_rows(a.csv) if a.seeds is None or x[0] in a.seeds]
    missing = [o["--out"] for _, _, _, o in rows if not os.path.exists(os.path.join(o["--out"], "fits.csv"))]
    if missing and not a.skip_missing:
        sys.exit("study_deposits.py: run directories not found (run the study first): " + ", ".join(missing))
    if missing:
        print("study_deposits.py: left out, no run directory here: " + ", ".join(missing), file=sys.stderr)
        rows = [x for x in rows if x[3]["--out"] not in missing]
    if not rows:
        sys.exit("study_deposits.py: no run to draw")
    seeds = sorted({s for s, _, _, _ in rows})
    ws = sorted({w for _, w, _, _ in rows})
    runs = {(s, w): (r, o, load_run(o["--out"])) for s, w, r, o in rows}
    xr = max(view_extent(b)[0] for _, _, (b, _, _, _) in runs.values())
    zr = max(view_extent(b)[1] for _, _, (b, _, _, _) in runs.values())
    width = 3.3  # inches per panel
    height = width * zr / (2 * xr)
    fig, axes = plt.subplots(len(ws), len(seeds), figsize=(width * len(seeds) + 0.6, height * len(ws) + 0.8),
                             squeeze=False, sharex=True, sharey=True)
    for i, w in enumerate(ws):
        for k, s in enumerate(seeds):
            ax = axes[i][k]
            if (s, w) not in runs:
                ax.text(0, 0.5 * zr, "not run yet" if not a.skip_missing else "not run yet, or its run\n"
                        "directory not on this machine", ha="center", va="center", fontsize=7, color="0.5")
                ax.set_xlim(-xr, xr)
                ax.set_ylim(0, zr)
                ax.set_aspect("equal")
                ax.tick_params(labelsize=6)
                continue
            r, o, (beads, win, fits, _) = runs[(s, w)]
            # the half in front of the axis (the camera looks along +y) holds the silhouette
            front = beads["y"] < 2 * beads["r"].max()
            draw_side_view(ax, {k2: v[front] for k2, v in beads.items()}, win, fits, xr, zr, fit_lines=False,
                           linewidth=0)
            dagger = "\u2020" if "--dt-after-settle" in o else ""
            stuck = int(r["stuck_to_wall"])
            ax.text(-0.98 * xr, 0.97 * zr, f"w = {100 * w:g} %{dagger}, seed {s}\n\u03b1_A = {float(r['alpha_deg']):.1f}\u00b0"
                    + (f", {stuck} stuck" if stuck else ""), fontsize=7, va="top")
            ax.tick_params(labelsize=6)
        axes[i][0].set_ylabel("z [mm]", fontsize=7)
    for k in range(len(seeds)):
        axes[-1][k].set_xlabel("x [mm]", fontsize=7)
    fig.suptitle("Deposits of the paper preset (D = 62 mm, 400 g), side view, beads in front of the axis;\n"
                 "\u2020: stepped at 2e-5 s after the settle", fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=130)
    print(a.out)
    draw_profiles(runs, seeds, ws, a.profiles_out)
    print(a.profiles_out)
    return 0


def draw_profiles(runs, seeds, ws, path):
    """The mean profiles z(rho) of every run, a panel per seed, a colour per w."""
    cmap = plt.get_cmap("viridis")
    fig, axes = plt.subplots(1, len(seeds), figsize=(4.2 * len(seeds), 3.4), squeeze=False, sharey=True)
    for k, s in enumerate(seeds):
        ax = axes[0][k]
        radius = None
        for i, w in enumerate(ws):
            if (s, w) not in runs:
                continue
            r, o, (_, _, _, prof) = runs[(s, w)]
            radius = 500 * float(r["diameter_m"])
            rho = [float(p["rho_mid_m"]) * 1e3 for p in prof]
            z = [float(p["z_mean_m"]) * 1e3 for p in prof]
            ax.plot(rho, z, lw=1.1, color=cmap(i / max(len(ws) - 1, 1)),
                    label=f"{100 * w:g} %" + ("\u2020" if "--dt-after-settle" in o else ""))
        if radius:
            ax.axvline(radius, color="0.5", lw=0.7, ls="--")
            ax.text(radius + 0.5, 1, "cylinder wall", fontsize=6, color="0.4", rotation=90, va="bottom")
        ax.set_title(f"seed {s}", fontsize=8)
        ax.set_xlabel("rho [mm]", fontsize=7)
        ax.tick_params(labelsize=6)
        ax.set_xlim(left=0)
        ax.set_ylim(bottom=0)
    axes[0][0].set_ylabel("mean height z(rho) [mm]", fontsize=7)
    fullest = max(range(len(seeds)), key=lambda k: len(axes[0][k].get_lines()))
    axes[0][fullest].legend(fontsize=6, title="w", title_fontsize=6, frameon=False)
    fig.suptitle("Mean deposit profiles of the paper preset (mean over 12 sectors); "
                 "\u2020: 2e-5 s after the settle", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
