#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Porosity of a settled fill against height and against radius, from the packing.csv that
`capillary repose --out DIR` (or --packing-only) writes at the end of the settle.

    /usr/bin/python3 scripts/plot_packing.py DIR/packing.csv [more.csv ...] --out OUT.png [--label TEXT ...]

Height profile: slabs one mean diameter thick over the core radius (R - 2 d); radial profile:
shells half a diameter wide over the core's heights. The dashed line is Table 2's 0.40.
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read(path):
    head = open(path).readline().lstrip("# ").strip()
    prof = {"height": ([], []), "radius": ([], [])}
    with open(path) as f:
        next(f)
        for row in csv.DictReader(f):
            at, por = prof[row["profile"]]
            at.append(float(row["at_m"]) * 1e3)
            por.append(float(row["porosity"]))
    return head, prof


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv", nargs="+", help="packing.csv files (the last argument before --out)")
    ap.add_argument("--out", required=True, help="PNG to write")
    ap.add_argument("--label", action="append", default=[], help="legend label per CSV, in order")
    a = ap.parse_args()
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4.2))
    first = None
    for k, path in enumerate(a.csv):
        head, prof = read(path)
        first = first or head
        label = a.label[k] if k < len(a.label) else path
        ax1.plot(prof["height"][1], prof["height"][0], marker=".", label=label)
        ax2.plot(prof["radius"][0], prof["radius"][1], marker=".", label=label)
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
    ax1.axvline(0.40, ls="--", color="k", lw=0.8, label="Table 2: 0.40")
    ax1.set_xlabel("porosity of the slab (core radius)")
    ax1.set_ylabel("height above the base [mm]")
    ax1.set_title("against height")
    ax2.axhline(0.40, ls="--", color="k", lw=0.8)
    ax2.set_xlabel("distance from the axis [mm]")
    ax2.set_ylabel("porosity of the shell (core heights)")
    ax2.set_title("against radius (wall at the right end)")
    ax2.set_ylim(0.25, 0.75)
    ax1.legend(fontsize=8, loc="upper right")
    fig.suptitle("Settled fill: porosity profiles; first: " + first.split(";")[1].strip(), fontsize=9)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)


if __name__ == "__main__":
    main()
