#!/usr/bin/python3
"""Does the repose angle move with the time step? Reads a `capillary study` CSV whose runs differ
in --dt (docs/study/plan_dt.json) and prints, per water content, the angle at each dt (mean and
sample standard deviation over the seeds), the difference of the means and its standard error.

    scripts/study_dt_check.py [--csv docs/study/dt_check.csv docs/study/dt_check_more.csv]

The criterion, stated before the runs were made (docs/study.md, "Time step"): the larger step is
accepted if at every water content the difference of the means is below 1 degree and below
twice its standard error, and the porosity and fill height of the packings agree to 0.005 and
1 mm. Exit status 0 when accepted, 1 when not.
"""
import argparse
import csv
import math
import statistics
import sys
from collections import defaultdict


def dt_of(command):
    words = command.split()
    for k, word in enumerate(words[:-1]):
        if word == "--dt":
            return float(words[k + 1])
    raise ValueError(f"no --dt in command: {command}")


def summary(values):
    mean = statistics.fmean(values)
    sd = statistics.stdev(values) if len(values) > 1 else float("nan")
    return mean, sd


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--csv", nargs="+", default=["docs/study/dt_check.csv", "docs/study/dt_check_more.csv"],
                    help="one or more CSVs of `capillary study` (rows of all of them are pooled)")
    args = ap.parse_args()
    rows = []
    for path in args.csv:
        with open(path, newline="") as f:
            rows += list(csv.DictReader(f))
    by = defaultdict(list)
    for r in rows:
        by[(float(r["w"]), dt_of(r["command"]))].append(r)
    ws = sorted({w for w, _ in by})
    dts = sorted({dt for _, dt in by})
    if len(dts) != 2:
        sys.exit(f"expected runs at two time steps, found {dts}")
    small, large = dts
    accepted = True
    print(f"| w | alpha at dt = {small:g} s | alpha at dt = {large:g} s | difference | its s.e. | "
          "porosity | fill height |")
    print("|---|---|---|---|---|---|---|")
    for w in ws:
        a, b = by[(w, small)], by[(w, large)]
        if not a or not b:
            sys.exit(f"w = {w}: runs at only one time step")
        ma, sa = summary([float(r["alpha_deg"]) for r in a])
        mb, sb = summary([float(r["alpha_deg"]) for r in b])
        diff = mb - ma
        se = math.sqrt(sa * sa / len(a) + sb * sb / len(b))
        pa, pb = summary([float(r["porosity"]) for r in a])[0], summary([float(r["porosity"]) for r in b])[0]
        ha, hb = summary([float(r["fill_height_m"]) for r in a])[0], summary([float(r["fill_height_m"]) for r in b])[0]
        ok = abs(diff) < 1.0 and abs(diff) < 2 * se and abs(pa - pb) < 0.005 and abs(ha - hb) < 1e-3
        accepted = accepted and ok
        print(f"| {100 * w:g} % | {ma:.2f} ± {sa:.2f} ({len(a)}) | {mb:.2f} ± {sb:.2f} ({len(b)}) | "
              f"{diff:+.2f}° | {se:.2f}° | {pa:.3f} / {pb:.3f} | {1e3 * ha:.1f} / {1e3 * hb:.1f} mm |")
    print()
    print(f"dt = {large:g} s {'accepted' if accepted else 'not accepted'} by the criterion "
          "(|difference| < 1 deg and < 2 s.e. at every w; packings within 0.005 and 1 mm)")
    return 0 if accepted else 1


if __name__ == "__main__":
    sys.exit(main())
