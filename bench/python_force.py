#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Benchmark (not a test): capillary.force on 10^6 sphere-sphere pairs against the C++ batch
kernel (raw<batch<8>>, as bench/laws.bench.cpp) on the same arrays. CPU time (process time),
best of --repeats passes each; prints the ratio per law with the CPU model and the load.

    bench/python_force.py [--build build] [--laws toroidal,...] [--n 1000000] [--repeats 7]

Pairs: r1, r2 uniform in [1.0, 1.25] mm, gap uniform in [0, 0.5] mm, V uniform in
[1e-12, 1e-10] m^3 (the bench/ workload's ranges, NumPy seed 20261213); gamma = 0.072 N/m,
theta = 20 deg, lambda the laws' default. Needs the build's Python module and the target
capillary_bench_python_kernel (built here)."""
import argparse
import os
import struct
import subprocess
import sys
import tempfile
import time

import numpy as np


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(os.path.dirname(here), "build"))
    ap.add_argument("--laws", default="")
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--repeats", type=int, default=7)
    a = ap.parse_args()
    sys.path.insert(0, os.path.join(a.build, "python"))
    import capillary

    subprocess.run(["cmake", "--build", a.build, "--target", "capillary_bench_python_kernel", "-j2"], check=True,
                   stdout=subprocess.DEVNULL)
    kernel = os.path.join(a.build, "bench", "capillary_bench_python_kernel")
    n = a.n - a.n % 8
    rng = np.random.default_rng(20261213)
    r1 = rng.uniform(1.0e-3, 1.25e-3, n)
    r2 = rng.uniform(1.0e-3, 1.25e-3, n)
    gap = rng.uniform(0.0, 0.5e-3, n)
    V = rng.uniform(1e-12, 1e-10, n)
    gamma, theta = 0.072, np.radians(20.0)
    laws = a.laws.split(",") if a.laws else [l["name"] for l in capillary.laws()]
    model = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
    print(f"# CPU: {model}; n = {n}; best of {a.repeats} (CPU time); load before: {os.getloadavg()}")
    print(f"# {'law':18s} {'python ms':>10s} {'C++ ms':>10s} {'ratio':>6s}  max rel diff")
    with tempfile.TemporaryDirectory() as d:
        inp, out = os.path.join(d, "in.bin"), os.path.join(d, "out.bin")
        with open(inp, "wb") as f:
            f.write(struct.pack("<Q", n))
            for c in (r1, r2, gap, V):
                f.write(np.ascontiguousarray(c, dtype="<f8").tobytes())
            f.write(struct.pack("<dd", gamma, theta))
        for law in laws:
            best = 1e300
            for _ in range(a.repeats):
                t0 = time.process_time()
                F = capillary.force(law, r1, r2, gap, V, gamma, theta)
                best = min(best, time.process_time() - t0)
            cpp = float(subprocess.run([kernel, law, inp, out, str(a.repeats)], check=True, capture_output=True,
                                       text=True).stdout)
            ref = np.fromfile(out, dtype="<f8")
            diff = float(np.max(np.abs(F - ref) / np.maximum(np.abs(ref), 1e-300)))
            print(f"  {law:18s} {best * 1e3:10.2f} {cpp * 1e3:10.2f} {best / cpp:6.2f}  {diff:.2g}")
    print(f"# load after: {os.getloadavg()}")


if __name__ == "__main__":
    main()
