#!/usr/bin/python3
"""Figure of the wet restitution coefficient against the Stokes number.

Usage:
  scripts/plot_wet_restitution.py --csv FILE [--out docs/figures/wet-restitution.png]
  scripts/plot_wet_restitution.py --test-binary build/tests/dem/dem_tests [--out ...]

FILE is the CSV written by the test "wet normal collision: restitution against the Stokes
number" (tests/dem/wet_restitution.test.cpp) when CAPILLARY_WET_RESTITUTION_CSV names it; with
--test-binary the script runs that test itself into a temporary file. Plotted: e_wet/e_dry of
the integrated collisions (two spheres, the library's viscous bridge force, the DEM's contact)
against St/St_c, with the lubrication rebound model e_wet/e_dry = 1 - St_c/St (Davis,
Serayssol & Hinch 1986; Barnocky & Davis 1988; Ennis, Tardos & Pfeffer 1991), and, dashed, the
same model with the rebound gap taken as h_min itself (St_c from ln(h0/h_min) alone), which
leaves out the film below h_min where the regularised force is frozen. Needs Debian's
matplotlib (/usr/bin/python3).
"""

import argparse
import csv
import os
import pathlib
import subprocess
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

TEST_NAME = "wet normal collision: restitution against the Stokes number (lubrication rebound model)"


def read_rows(path):
    with open(path, newline="") as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def run_test(binary):
    fd, path = tempfile.mkstemp(suffix=".csv")
    os.close(fd)
    env = dict(os.environ, CAPILLARY_WET_RESTITUTION_CSV=path)
    subprocess.run([binary, TEST_NAME], check=True, env=env, stdout=subprocess.DEVNULL)
    rows = read_rows(path)
    os.unlink(path)
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--csv", help="CSV written by the test")
    src.add_argument("--test-binary", help="dem_tests executable to run")
    ap.add_argument("--out", default="docs/figures/wet-restitution.png")
    args = ap.parse_args()
    rows = read_rows(args.csv) if args.csv else run_test(args.test_binary)
    if not rows:
        raise SystemExit("no rows in the CSV")

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    x = np.logspace(0, np.log10(60), 300)
    ax.plot(x, 1 - 1 / x, "k-", lw=1.2, label=r"model: $e_{wet}/e_{dry} = 1 - St_c/St$")
    markers = {1e-9: ("o", 9, "wide bridge, V = 1e-9 m$^3$"), 1e-11: ("s", 4.5, "narrow bridge, V = 1e-11 m$^3$")}
    for volume in sorted({r["volume_m3"] for r in rows}, reverse=True):
        sel = [r for r in rows if r["volume_m3"] == volume]
        st = np.array([r["stokes"] / r["stokes_critical"] for r in sel])
        e = np.array([r["e_wet"] / r["e_contact"] for r in sel])
        mk, size, label = markers.get(volume, ("^", 6, f"V = {volume:g} m$^3$"))
        ax.plot(st, e, mk, mfc="none", ms=size, label="integrated, " + label)
        if volume == max(r["volume_m3"] for r in rows):
            # The model with h_r = h_min (no film below h_min): St_c' = (1 + 1/e) ln(h0/h_min).
            ratio = np.array([r["ln_h0_over_hmin"] / r["L"] for r in sel])[0]
            ax.plot(x, np.clip(1 - ratio / x, 0, None), "k--", lw=0.8,
                    label=r"model with $h_r = h_{min}$ ($St_c$ from $\ln(h_0/h_{min})$)")
    ax.set_xscale("log")
    ax.set_xlim(1, 60)
    ax.set_ylim(0, 1.02)
    ax.set_xlabel(r"$St / St_c$,  $St = m^* v_0 / (6\pi\eta R^{*2})$,  $St_c = (1 + 1/e_{dry})\,L$")
    ax.set_ylabel(r"$e_{wet} / e_{dry}$")
    ax.set_title("Wet normal collision: two 1 mm glass beads, water, $h_0$ = 20 µm", fontsize=10)
    ax.grid(True, which="both", lw=0.3, alpha=0.5)
    ax.legend(fontsize=7.5, loc="lower right")
    fig.tight_layout()
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=130)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
