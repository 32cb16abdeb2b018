#!/usr/bin/env python3
"""Interleaved DEM throughput comparison on a shared, noisy machine.

Runs `capillary bench-dem` (and optionally LAMMPS's run.sh) for every configuration in each
round, in a fresh random order per round, and reports per configuration the median
particle-steps/s and, against the first configuration (the anchor), the median of the
per-round ratios (both measured within minutes of each other, so slow drifts of the host
cancel). Timings are never asserted anywhere: this only prints.

  bench/dem_compare.py --bed FILE --config dry=BIN:--w,0 --config wet=BIN:--w,0.01 [--rounds 8]
                       [--steps 1500] [--warmup 300] [--threads 1] [--lammps] [--liggghts] [--json OUT]
                       [--markdown]

--cpu N pins every run (LAMMPS too) to CPU N with taskset. The vCPUs of a virtual machine can
run the same binary at quite different rates at the same moment (docs/dem.md, "Determinism
and parallelism"), so unpinned runs also sample which vCPU the scheduler picked.

A configuration is NAME=BINARY[:EXTRA,ARGS] (extra bench-dem arguments, comma-separated; a
--threads there overrides the common one);
--lammps adds the anchor `lammps` (bench/lammps/run.sh 1 with BED, STEPS, WARM set alike)
as the first configuration; --liggghts adds `liggghts` (bench/liggghts/run.sh 1, the same
workload in LIGGGHTS as far as its models allow), after it.
"""
import argparse
import json
import os
import random
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
LAMMPS_DIR = os.path.join(HERE, "lammps")  # our LAMMPS inputs and run.sh
LIGGGHTS_DIR = os.path.join(HERE, "liggghts")  # the same workload in LIGGGHTS, dry


def parse_config(text):
    name, _, rest = text.partition("=")
    binary, _, extra = rest.partition(":")
    if not name or not binary:
        raise argparse.ArgumentTypeError(f"--config {text!r}: want NAME=BINARY[:ARGS]")
    return name, binary, [a for a in extra.split(",") if a]


def pin(args):
    return ["taskset", "-c", str(args.cpu)] if args.cpu is not None else []


def run_capillary(binary, extra, args):
    cmd = [binary, "bench-dem", "--bed", args.bed, "--steps", str(args.steps), "--warmup", str(args.warmup)]
    cmd += extra if "--threads" in extra else ["--threads", str(args.threads)] + extra
    out = subprocess.run(pin(args) + cmd, check=True, capture_output=True, text=True).stdout
    d = json.loads(out)
    # one shape since 0.1.0's CLI vocabulary: {..., configs: [one entry per configuration]}; a
    # binary older than that printed the one configuration's fields at the top level
    if "configs" in d:
        if len(d["configs"]) != 1:
            sys.exit(f"dem_compare: {binary} {extra} timed {len(d['configs'])} configurations; give one per --config")
        d = dict(d, **d["configs"][0])
    return d["particle_steps_per_s"], d


def run_reference(engine_dir, args):
    """LAMMPS's or LIGGGHTS's run.sh (bench/lammps/, bench/liggghts/) on one rank."""
    env = dict(os.environ, STEPS=str(args.steps), WARM=str(args.warmup), BED=args.bed)
    out = subprocess.run(pin(args) + [os.path.join(engine_dir, "run.sh"), "1"], check=True, capture_output=True,
                         text=True, env=env).stdout
    fields = dict(kv.split("=") for kv in out.split())
    return float(fields["particle_steps_per_s"]), fields


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", action="append", type=parse_config, default=[], required=True)
    ap.add_argument("--bed", required=True, help="the settled bed (bench/lammps/make_bed.sh FILE makes it)")
    ap.add_argument("--rounds", type=int, default=8)
    ap.add_argument("--steps", type=int, default=1500)
    ap.add_argument("--warmup", type=int, default=300)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--lammps", action="store_true", help="add LAMMPS run.sh 1 as the anchor")
    ap.add_argument("--liggghts", action="store_true", help="add LIGGGHTS (bench/liggghts/run.sh 1, dry)")
    ap.add_argument("--seed", type=int, default=1, help="seed of the per-round order")
    ap.add_argument("--cpu", type=int, help="pin every run to this CPU (taskset -c)")
    ap.add_argument("--json", help="write all runs and the summary here")
    ap.add_argument("--markdown", action="store_true", help="also print the summary as a Markdown table")
    args = ap.parse_args()

    references = {"lammps": LAMMPS_DIR, "liggghts": LIGGGHTS_DIR}
    configs = ([("lammps", None, [])] if args.lammps else []) + ([("liggghts", None, [])] if args.liggghts else [])
    configs += args.config
    if args.cpu is not None:
        for name, _, extra in args.config:
            threads = int(extra[extra.index("--threads") + 1]) if "--threads" in extra else args.threads
            if threads != 1:
                ap.error(f"--cpu pins to one CPU: configuration {name!r} asks for {threads} threads")
    names = [c[0] for c in configs]
    rates = {n: [] for n in names}
    runs = []
    rng = random.Random(args.seed)
    for r in range(args.rounds):
        order = list(configs)
        rng.shuffle(order)
        for name, binary, extra in order:
            with open("/proc/loadavg") as f:
                load = float(f.read().split()[0])
            t0 = time.time()
            rate, detail = (run_reference(references[name], args) if binary is None
                            else run_capillary(binary, extra, args))
            rates[name].append(rate)
            runs.append({"round": r, "config": name, "rate": rate, "loadavg_1min": load,
                         "wall_s": time.time() - t0, "detail": detail})
            print(f"round {r + 1}/{args.rounds} {name:>12}: {rate:.4e} particle-steps/s (load {load:.2f})",
                  file=sys.stderr, flush=True)

    anchor = names[0]
    summary = []
    print(f"{'config':>12} {'median rate':>12} {'min':>10} {'max':>10}  median ratio to {anchor} (per round)")
    for n in names:
        ratios = [a / b for a, b in zip(rates[n], rates[anchor])]
        med = statistics.median(rates[n])
        summary.append({"config": n, "median_rate": med, "min_rate": min(rates[n]), "max_rate": max(rates[n]),
                        "median_ratio_to_anchor": statistics.median(ratios), "ratios": ratios})
        print(f"{n:>12} {med:12.4e} {min(rates[n]):10.3e} {max(rates[n]):10.3e}  "
              f"{statistics.median(ratios):.3f} (range {min(ratios):.3f}-{max(ratios):.3f})")
    if args.markdown:
        print(f"\n| configuration | median particle-steps/s | min - max | median ratio to {anchor} (per round) |")
        print("| --- | ---: | --- | --- |")
        for row in summary:
            rs = row["ratios"]
            print(f"| {row['config']} | {row['median_rate']:.3e} | {row['min_rate']:.2e} - {row['max_rate']:.2e} | "
                  f"{row['median_ratio_to_anchor']:.3f} ({min(rs):.3f} - {max(rs):.3f}) |")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"args": vars(args) | {"config": [list(c) for c in args.config]},
                       "summary": summary, "runs": runs}, f, indent=1)


if __name__ == "__main__":
    main()
