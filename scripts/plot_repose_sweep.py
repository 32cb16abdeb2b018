#!/usr/bin/python3
"""Repose angle versus water content from a repose_sweep.sh summary, against the paper's Eq. 13.

    scripts/plot_repose_sweep.py SUMMARY.csv OUT.png [--capillary BIN] [--title TEXT]

SUMMARY.csv is DIR/summary.csv of scripts/repose_sweep.sh (w_percent, seed, alpha_deg,
alpha_std_deg, alpha_silhouette_deg, alpha_height_deg, ...). Plotted: metric A (alpha_deg,
error bar = its std over the 12 sectors) per seed (one marker per seed), metrics B (silhouette)
and C (height/base) lighter, and the empirical Eq. 13 curve alpha(Bo(w)) in both Bo conventions
of Eq. 12 ("printed", the paper's own, and "consistent"), each point from `capillary predict
--w W --bond-convention C` (the CLI evaluates the formulas; nothing is re-implemented here). The
curves are solid where Eq. 11's bridge volume is inside the toroidal law's range (the CLI's
`toroidal_range`) and dotted beyond. w = 0 is outside Eq. 13 (a fit to wet runs).
The CLI binary: --capillary, else $CAPILLARY_BIN, else build/repose-sweep-cli/examples/cli/capillary,
else build/examples/cli/capillary.
"""
import argparse
import csv
import json
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def find_cli(explicit):
    for c in (explicit, os.environ.get("CAPILLARY_BIN"),
              "build/repose-sweep-cli/examples/cli/capillary", "build/examples/cli/capillary"):
        if c and os.access(c, os.X_OK):
            return c
    sys.exit("plot_repose_sweep.py: no capillary binary (pass --capillary BIN)")


def predict(cli, w_percent, convention):
    out = subprocess.run([cli, "predict", "--w", f"{w_percent!r}%", "--bond-convention", convention],
                         check=True, capture_output=True, text=True).stdout
    j = json.loads(out)
    return j["alpha_deg"], j["toroidal_range"]


def num(x):
    return None if x in ("", None) else float(x)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("summary")
    ap.add_argument("out")
    ap.add_argument("--capillary")
    ap.add_argument("--title", default="Hollow-cylinder test, small preset (D = 30 mm, H = 45 mm, ~3,150 beads)")
    a = ap.parse_args()
    cli = find_cli(a.capillary)

    rows = list(csv.DictReader(open(a.summary)))
    if not rows:
        sys.exit(f"plot_repose_sweep.py: no rows in {a.summary}")
    seeds = sorted({int(r["seed"]) for r in rows})
    markers = {s: m for s, m in zip(seeds, "osD^vP*X")}
    w_max = max(5.0, max(float(r["w_percent"]) for r in rows))

    fig, ax = plt.subplots(figsize=(9.0, 4.4), dpi=110)

    # Eq. 13 curves from the CLI
    ws = [0.005, 0.01, 0.02, 0.03] + [0.05 * k for k in range(1, int(w_max / 0.05) + 3)]
    for conv, colour in (("printed", "tab:green"), ("consistent", "tab:purple")):
        pts = [(w, *predict(cli, w, conv)) for w in ws]
        inside = [(w, al) for w, al, ok in pts if ok]
        beyond = [(w, al) for w, al, ok in pts if not ok]
        if inside:
            ax.plot(*zip(*inside), "-", color=colour, lw=1.6,
                    label=f"Eq. 13, Bo {conv}\n(capillary predict)")
        if beyond:
            if inside:
                beyond = [inside[-1]] + beyond
            ax.plot(*zip(*beyond), ":", color=colour, lw=1.6)

    # DEM points: per seed a small x offset so that the markers do not hide each other
    dx = 0.035 * w_max / 5.0
    for i, s in enumerate(seeds):
        rs = sorted((r for r in rows if int(r["seed"]) == s), key=lambda r: float(r["w_percent"]))
        off = (i - (len(seeds) - 1) / 2) * dx
        w = [float(r["w_percent"]) + off for r in rs]
        ax.errorbar(w, [num(r["alpha_deg"]) for r in rs], yerr=[num(r["alpha_std_deg"]) or 0 for r in rs],
                    fmt=markers[s], color="tab:blue", ms=6, capsize=3, lw=1.0,
                    label=f"DEM A (sectors, ± std), seed {s}")
        for key, colour, name in (("alpha_silhouette_deg", "tab:orange", "B (silhouette)"),
                                  ("alpha_height_deg", "tab:red", "C (height/base)")):
            pts = [(wi, num(r[key])) for wi, r in zip(w, rs) if num(r[key]) is not None]
            if pts:
                ax.plot(*zip(*pts), markers[s], mfc="none", mec=colour, alpha=0.55, ms=5,
                        label=f"DEM {name}" if i == 0 else None)

    ax.axvspan(-0.1, 0.05, color="0.9", zorder=0)
    ax.text(0.08, 0.03, "w = 0: outside Eq. 13\n(a fit to wet runs)", transform=ax.get_xaxis_transform(),
            fontsize=7.5, color="0.35", va="bottom")
    ax.set_xlim(-0.1, w_max + 0.2)
    ax.set_xlabel("water content w [%]")
    ax.set_ylabel("repose angle α [deg]")
    ax.set_title(a.title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.text(0.99, 0.01, "Eq. 13 dotted: Eq. 11 bridge volume beyond the toroidal range",
            transform=ax.transAxes, ha="right", va="bottom", fontsize=7, color="0.35")
    ax.legend(fontsize=7.5, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    fig.tight_layout()
    fig.savefig(a.out)
    print(f"{a.out}: {len(rows)} runs, seeds {seeds}")


if __name__ == "__main__":
    main()
