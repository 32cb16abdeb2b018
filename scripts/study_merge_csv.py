#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Merges study CSVs (`capillary study --csv`) of one plan written in different places (runs
finished on another machine, whose run directories are gone, and the runs finished here) into
one CSV, one row per run.

    /usr/bin/python3 scripts/study_merge_csv.py --out docs/study/results.csv --sort seed,w \\
        docs/study/results.csv out/study/results_session.csv [--only-prefix PREFIX ...]

A run is identified by its directory (the `--out` of its `command`, whose name `capillary study`
derives from every option that changes the result). A run found in several CSVs must have the
same angle there to the last digit (the same card gives the same bits), else the merge stops
with an error naming it. The rows are written sorted by the --sort columns (numerically where
they are numbers), the header of the first CSV, which every CSV must share. --only-prefix keeps
only the rows whose run directory starts with one of the given prefixes (to take one plan's rows
out of a CSV that holds several).
"""
import argparse
import csv
import os
import sys


def run_dir(row):
    cmd = row["command"].split()
    if "--out" not in cmd:
        sys.exit(f"study_merge_csv.py: a row's command has no --out: {row['command']}")
    return os.path.basename(cmd[cmd.index("--out") + 1].rstrip("/"))


def key_of(value):
    try:
        return (0, float(value), "")
    except ValueError:
        return (1, 0.0, value)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv", nargs="+")
    ap.add_argument("--out", required=True)
    ap.add_argument("--sort", default="seed,w", help="comma-separated columns to sort the rows by")
    ap.add_argument("--only-prefix", nargs="*", default=None, help="keep rows whose run directory starts so")
    a = ap.parse_args()
    header, rows = None, {}
    for path in a.csv:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            if header is None:
                header = reader.fieldnames
            elif reader.fieldnames != header:
                sys.exit(f"study_merge_csv.py: {path}: its columns differ from {a.csv[0]}'s")
            for r in reader:
                d = run_dir(r)
                if a.only_prefix is not None and not any(d.startswith(p) for p in a.only_prefix):
                    continue
                if d in rows and rows[d]["alpha_deg"] != r["alpha_deg"]:
                    sys.exit(f"study_merge_csv.py: run {d}: alpha_deg {rows[d]['alpha_deg']} in one CSV, "
                             f"{r['alpha_deg']} in {path}: the same card must give the same angle")
                rows.setdefault(d, r)
    cols = [c for c in a.sort.split(",") if c]
    for c in cols:
        if c not in header:
            sys.exit(f"study_merge_csv.py: --sort column '{c}' is not a column (columns: {', '.join(header)})")
    ordered = sorted(rows.values(), key=lambda r: [key_of(r[c]) for c in cols])
    tmp = a.out + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=header, lineterminator="\n")
        w.writeheader()
        w.writerows(ordered)
    os.replace(tmp, a.out)
    print(f"study_merge_csv.py: {len(ordered)} rows from {len(a.csv)} CSVs into {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
