#!/usr/bin/python3
"""Figure of liquid migration under the conserved-liquid model (docs/liquid-migration.md).

Usage:
  scripts/plot_liquid_migration.py --test-binary build/tests/dem/dem_tests [--seconds 2]
                                   [--out docs/figures/liquid-migration.png]
  scripts/plot_liquid_migration.py --csv FILE [--out ...]

The run is the test "conserved liquid: liquid migrates from the wet to the dry half of a rocking
box" (tests/dem/liquid_conserved.test.cpp): 330 beads in a box 29 mm x 8 mm, the left half
wet (twice its Eq. 6 liquid), the right half dry, gravity tilted to and fro by 60 deg (period
0.2 s) so that the packing flows. With CAPILLARY_LIQUID_MIGRATION_CSV the test writes every
bead's liquid (free + half of each bridge + its wall bridges, over its own Eq. 6 liquid) every
10 ms; --seconds sets the simulated time (CAPILLARY_LIQUID_MIGRATION_SECONDS; 2 s: about 15 s of
CPU in Release). Plotted: (a) the mean liquid of the beads against their position x and time,
(b) the mean liquid of the beads that started wet and of those that started dry. Needs Debian's
matplotlib (/usr/bin/python3).
"""

import argparse
import csv
import os
import subprocess
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

TEST_NAME = "conserved liquid: liquid migrates from the wet to the dry half of a rocking box"


def read_rows(path):
    with open(path, newline="") as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def run_test(binary, seconds):
    fd, path = tempfile.mkstemp(suffix=".csv")
    os.close(fd)
    env = dict(os.environ, CAPILLARY_LIQUID_MIGRATION_CSV=path, CAPILLARY_LIQUID_MIGRATION_SECONDS=str(seconds),
               OMP_NUM_THREADS="1")
    subprocess.run([binary, TEST_NAME], check=True, env=env, stdout=subprocess.DEVNULL)
    rows = read_rows(path)
    os.unlink(path)
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--csv")
    src.add_argument("--test-binary")
    ap.add_argument("--seconds", type=float, default=2.0)
    ap.add_argument("--out", default="docs/figures/liquid-migration.png")
    a = ap.parse_args()
    rows = read_rows(a.csv) if a.csv else run_test(a.test_binary, a.seconds)

    t = np.array([r["t_s"] for r in rows])
    x = np.array([r["x_m"] for r in rows]) * 1e3
    dry = np.array([r["initially_dry"] for r in rows]) > 0
    liq = np.array([r["liquid_over_eq6"] for r in rows])
    times = np.unique(t)
    edges = np.linspace(-14.5, 14.5, 13)
    grid = np.full((len(times), len(edges) - 1), np.nan)
    wet_mean, dry_mean = [], []
    for k, tk in enumerate(times):
        m = t == tk
        for b in range(len(edges) - 1):
            sel = m & (x >= edges[b]) & (x < edges[b + 1])
            if sel.any():
                grid[k, b] = liq[sel].mean()
        wet_mean.append(liq[m & ~dry].mean())
        dry_mean.append(liq[m & dry].mean())

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10.5, 4.2), gridspec_kw={"width_ratios": [1.25, 1]})
    im = ax1.pcolormesh(edges, np.append(times, times[-1] + (times[1] - times[0])), grid, cmap="Blues",
                        vmin=0, vmax=2.2, shading="flat")
    ax1.set_xlabel("bead position x [mm]")
    ax1.set_ylabel("time t [s]")
    ax1.set_title("(a) mean liquid per bead / its Eq. 6 liquid")
    fig.colorbar(im, ax=ax1)
    ax2.plot(times, wet_mean, label="beads that started wet (2 x Eq. 6)")
    ax2.plot(times, dry_mean, label="beads that started dry")
    ax2.axhline(1.0, color="0.6", lw=0.8, ls="--", label="uniform (the mean)")
    ax2.set_xlabel("time t [s]")
    ax2.set_ylabel("mean liquid / Eq. 6 liquid")
    ax2.set_ylim(0, 2.2)
    ax2.set_title("(b) the two halves' beads")
    ax2.legend(fontsize=8, loc="center right")
    fig.suptitle("Conserved liquid: migration in a rocking box (330 beads, w = 1 %, gravity tilted 60 deg to and fro)",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print(f"wrote {a.out}: {len(times)} frames, t = {times[-1]:.2f} s; started dry: {dry_mean[0]:.3f} -> "
          f"{dry_mean[-1]:.3f}, started wet: {wet_mean[0]:.3f} -> {wet_mean[-1]:.3f} (x Eq. 6)")


if __name__ == "__main__":
    main()
