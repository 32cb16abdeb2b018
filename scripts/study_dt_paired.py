#!/usr/bin/python3
"""The paired time-step test: each run of docs/study/plan_dt_paper.json (the paper preset run on at
--dt-after-settle 2e-5 s from its packing) against the run of the same seed and water content in
docs/study/results.csv (plan_w.json, 1e-5 s throughout, the same packing). Prints one row per
pair and the verdict of the criterion stated before the runs (docs/study.md, "The sharper test"):

    scripts/study_dt_paired.py [--paired CSV ...] [--reference CSV ...]

Both take several CSVs: a row run with --dt-after-settle is a 2e-5 s run, one without it a 1e-5 s
run; rows of either kind may sit in any of the files (plan_w.json's later runs are 2e-5 s runs,
plan_dt_paper_seed2.json's run a 1e-5 s reference). A 2e-5 s run without a partner is counted,
not paired.

The larger step is adopted if there are at least four pairs, the mean d of the paired differences
d_k = alpha(2e-5 s) - alpha(1e-5 s) (metric A) is below 1 degree in magnitude and below twice its
standard error, no |d_k| exceeds 3 degrees, and every pair agrees in beads stuck to the wall and
runaway. Exit status 0 when adopted, 1 when not (or not yet decidable).
"""
import argparse
import csv
import math
import statistics
import sys


def option(command, name):
    """The value of --name in a run's command line, or None."""
    words = command.split()
    for k, word in enumerate(words[:-1]):
        if word == name:
            return words[k + 1]
    return None


def read_rows(path):
    """The rows of a capillary study CSV; none if the file does not exist (yet)."""
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except FileNotFoundError:
        print(f"study_dt_paired: {path} not found (no runs of it yet?): skipped", file=sys.stderr)
        return []


def key(row):
    return (row["preset"], int(row["seed"]), float(row["w"]))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--paired", nargs="+", default=["docs/study/dt_paper.csv", "docs/study/results.csv"],
                    help="CSVs holding the 2e-5 s runs (capillary study CSV)")
    ap.add_argument("--reference", nargs="+",
                    default=["docs/study/results.csv", "docs/study/dt_paper_seed2.csv"],
                    help="CSVs holding the 1e-5 s runs (missing files are skipped)")
    args = ap.parse_args()
    reference, paired = {}, {}
    for path in args.reference:
        for r in read_rows(path):
            if option(r["command"], "--dt-after-settle") is None:
                reference[key(r)] = r
    for path in args.paired:
        for r in read_rows(path):
            if option(r["command"], "--dt-after-settle") is not None:
                paired[key(r)] = r
    unpaired = [k for k in paired if k not in reference]
    paired = [r for k, r in paired.items() if k in reference]
    print("| seed | w | alpha at 1e-5 s | alpha at 2e-5 s | d | stuck / runaway (1e-5 / 2e-5) |")
    print("|---|---|---|---|---|---|")
    d, same_counts = [], True
    for r in sorted(paired, key=key):
        ref = reference[key(r)]
        a, b = float(ref["alpha_deg"]), float(r["alpha_deg"])
        d.append(b - a)
        counts = (ref["stuck_to_wall"], ref["runaway"]), (r["stuck_to_wall"], r["runaway"])
        same_counts = same_counts and counts[0] == counts[1]
        print(f"| {r['seed']} | {100 * float(r['w']):g} % | {a:.2f} ± {float(ref['alpha_std_deg']):.2f}° | "
              f"{b:.2f} ± {float(r['alpha_std_deg']):.2f}° | {b - a:+.2f}° | "
              f"{'/'.join(counts[0])} / {'/'.join(counts[1])} |")
    if unpaired:
        print(f"\n({len(unpaired)} runs at 2e-5 s without a 1e-5 s partner: not paired)")
    if len(d) < 4:
        print(f"\n{len(d)} pairs: at least 4 are needed for the verdict")
        return 1
    mean = statistics.fmean(d)
    se = statistics.stdev(d) / math.sqrt(len(d))
    adopted = abs(mean) < 1.0 and abs(mean) < 2 * se and max(abs(x) for x in d) <= 3.0 and same_counts
    print(f"\n{len(d)} pairs: mean difference {mean:+.2f}°, its s.e. {se:.2f}°, largest |d| "
          f"{max(abs(x) for x in d):.2f}°: dt = 2e-5 s after the settle is {'ADOPTED' if adopted else 'NOT adopted'}")
    return 0 if adopted else 1


if __name__ == "__main__":
    sys.exit(main())
