#!/usr/bin/env python3
"""capillary-measure-deposit on a `capillary repose` output directory gives that run's angles.

A tiny card (about 130 beads; the heap is not a meaningful cone, the measurement is what is
compared) is run with the CLI; its particles_final.csv is copied alone into another directory and
measured by capillary-measure-deposit, which must print the angles of the run's JSON (metrics A,
B, C, the pooled fit and H_heap) exactly, and write the same fits.csv and profile.csv byte for
byte: the tool applies the measurement `capillary repose` applies, to a deposit read from disk.

Usage: measure_deposit.py CAPILLARY_CLI MEASURE_TOOL WORK_DIR"""
import json
import os
import shutil
import subprocess
import sys

TINY = ["--w", "0.01", "--threads", "1", "--no-render", "--progress", "1e9", "--diameter", "0.015", "--mass",
        "0.002", "--settle-max", "0.1", "--wet-settle", "0.01", "--lift-speed", "0.15", "--rest-max", "0.15"]


def main():
    cli, tool, work = sys.argv[1:4]
    ours, other = os.path.join(work, "run"), os.path.join(work, "measured")
    for d in (ours, other):
        shutil.rmtree(d, ignore_errors=True)
    os.makedirs(other)
    subprocess.run([cli, "repose", *TINY, "--out", ours], check=True, capture_output=True)
    res = json.load(open(os.path.join(ours, "result.json")))
    shutil.copy(os.path.join(ours, "particles_final.csv"), other)
    got = json.loads(subprocess.run([tool, other], check=True, capture_output=True, text=True).stdout)
    failures = 0
    for key, want in (("alpha_deg", res["alpha_deg"]), ("alpha_std_deg", res["alpha_std_deg"]),
                      ("alpha_pooled_deg", res["alpha_pooled_deg"]),
                      ("alpha_silhouette_deg", res["alpha_silhouette_deg"]),
                      ("alpha_height_deg", res["alpha_height_deg"]), ("H_heap_m", res["window"]["H_heap_m"]),
                      ("deposit", res["deposit"])):
        if got[key] != want:
            print("FAIL %s: tool %r, capillary repose %r" % (key, got[key], want))
            failures += 1
    for name in ("fits.csv", "profile.csv"):
        if open(os.path.join(ours, name)).read() != open(os.path.join(other, name)).read():
            print("FAIL %s differs from the run's" % name)
            failures += 1
    print("%d beads, alpha %.6g deg: %d failures" % (got["deposit"], got["alpha_deg"], failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
