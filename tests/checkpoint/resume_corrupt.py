#!/usr/bin/env python3
"""`capillary repose --resume` refuses a damaged checkpoint with exit code 2.

A tiny wet run is stopped at step 3000 (--stop-at-step: as if by SIGINT) so that the CLI
writes a real checkpoint.bin. Then, for bytes flipped at offsets sampled over the whole file
(every 8th of the first and last 64 bytes, 16 evenly spaced ones, and the reported case: four
bytes overwritten at offset 200), for truncated copies and for an empty file, `--resume` must
exit with code 2 and say "checkpoint is corrupt" on stderr, and print nothing on stdout.
Control: the intact checkpoint resumes (stopped again 200 steps later: exit 130), and its
progress lines count the list builds since the previous line (at most one per step: a count
carried over from the checkpoint, 25 builds in the first 3000 steps, would
exceed the first line's 50 steps). This is the
command line's path (exit code, message, nothing written); that every byte of every region of
the file is covered by the checksum is corruption.test.cpp's, in one process.

Usage: resume_corrupt.py CAPILLARY_BINARY WORK_DIR
"""
import os
import re
import shutil
import subprocess
import sys

TINY = ["--w", "1%", "--diameter", "14mm", "--fill-height", "12mm", "--lift-speed", "0.1", "--dt", "2e-5",
        "--settle-max", "0.05", "--wet-settle", "0.01", "--rest-max", "0.05", "--seed", "3", "--threads", "1",
        "--no-render", "--progress", "1000"]


def fail(msg):
    print("FAIL " + msg)
    sys.exit(1)


def resume(binary, run_dir, extra=()):
    return subprocess.run([binary, "repose", "--resume", run_dir, "--no-render", *extra], capture_output=True,
                          text=True, timeout=120)


def main():
    binary, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    first = os.path.join(work, "run")
    p = subprocess.run([binary, "repose", *TINY, "--out", first, "--stop-at-step", "3000"], capture_output=True,
                       text=True, timeout=240)
    if p.returncode != 130:
        fail(f"stopped run exited {p.returncode}, expected 130: {p.stderr[-2000:]}")
    ckpt = os.path.join(first, "checkpoint.bin")
    with open(ckpt, "rb") as f:
        good = f.read()
    n = len(good)
    if n < 1000:
        fail(f"checkpoint of only {n} bytes")

    # control: the intact copy resumes
    ok_dir = os.path.join(work, "intact")
    os.makedirs(ok_dir)
    with open(os.path.join(ok_dir, "checkpoint.bin"), "wb") as f:
        f.write(good)
    p = resume(binary, ok_dir, ["--stop-at-step", "3200", "--progress", "0"])
    if p.returncode != 130:
        fail(f"intact checkpoint: exit {p.returncode}, expected 130 (stopped again): {p.stderr[-2000:]}")
    builds = [(int(a), int(b)) for a, b in re.findall(r"(\d+) list builds in (\d+) steps", p.stderr)]
    if not any(b > 0 for _, b in builds) or any(not 0 <= a <= b for a, b in builds) or sum(b for _, b in builds) > 200:
        fail(f"resumed run: list builds per progress line {builds} (want 0 <= builds <= steps, "
             f"at most 200 steps in all): {p.stderr[-1000:]}")

    cases = []
    offsets = sorted(set(list(range(0, 64, 8)) + list(range(n - 64, n, 8)) + [k * (n - 1) // 15 for k in range(16)]))
    for o in offsets:
        b = bytearray(good)
        b[o] ^= 0xFF
        cases.append((f"byte {o} flipped", bytes(b)))
    b = bytearray(good)
    b[200:204] = b"\x01\x02\x03\x04"
    cases.append(("4 bytes overwritten at offset 200", bytes(b)))
    for length in (0, 1, 12, n // 2, n - 16, n - 1):
        cases.append((f"truncated to {length} bytes", good[:length]))

    bad_dir = os.path.join(work, "damaged")
    os.makedirs(bad_dir)
    path = os.path.join(bad_dir, "checkpoint.bin")
    for name, data in cases:
        with open(path, "wb") as f:
            f.write(data)
        p = resume(binary, bad_dir)
        if p.returncode != 2:
            fail(f"{name}: exit {p.returncode}, expected 2; stderr: {p.stderr[-500:]}")
        if "checkpoint is corrupt" not in p.stderr:
            fail(f"{name}: stderr does not say 'checkpoint is corrupt': {p.stderr[-500:]}")
        if p.stdout.strip():
            fail(f"{name}: printed on stdout: {p.stdout[:200]}")
    print(f"ok: {len(cases)} damaged copies of a {n}-byte checkpoint refused with exit 2")


if __name__ == "__main__":
    main()
