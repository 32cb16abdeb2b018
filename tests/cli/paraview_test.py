#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Tests of the ParaView output of `capillary repose --out DIR` (run.pvd and its .vtp frames,
include/capillary/dem/io/vtk_xml.hpp), standard library only: the files are read here with
xml.etree, independently of the writer.

    paraview_test.py --list                 # the case names (one ctest entry cli_paraview:<case>)
    paraview_test.py CAPILLARY_BINARY CASE  # runs one case; exit 0 = pass

One tiny wet run (about 60 beads, tests/dem_analysis/repose_cli.sh's card) with a frame every
0.05 s is made per case. References: each frame's time is the one in the header comment of
its particles_<name>.csv (written by another writer, io/particles.hpp); the final frame's
bridge count is result.json's liquid.bridges + liquid.wall_bridges (the DEM's own counters);
each pair bridge's force is the toroidal law (paper Eqs. 3-4) evaluated here from the frame's
positions, radii and the cell's volume.
"""
import glob
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

from script_cases import TINY_CARD, Cases, check, main as run_cases

BIN = None
CASES = Cases()
case = CASES

TINY = ["--w", "1%", *TINY_CARD, "--seed", "3", "--threads", "1",
        "--progress", "1000", "--no-render", "--frame-every", "50ms"]


def tiny_run(d):
    out = os.path.join(d, "run")
    p = subprocess.run([BIN, "repose", *TINY, "--out", out], capture_output=True, text=True, timeout=300)
    check(p.returncode == 0, p.stderr[-500:])
    return out, json.loads(p.stdout)


def read_vtp(path):
    """{points: [(x, y, z)], cells: {block: [[ids]]}, point: {name: [values]}, cell: {...}}."""
    root = ET.parse(path).getroot()
    check(root.tag == "VTKFile" and root.get("type") == "PolyData", f"{path}: not a PolyData VTKFile")
    piece = root.find("PolyData/Piece")

    def values(arr):
        t = arr.get("type")
        conv = float if t.startswith("Float") else int
        return [conv(x) for x in (arr.text or "").split()]

    def group(v, n):
        return [tuple(v[k:k + n]) for k in range(0, len(v), n)]

    pts = group(values(piece.find("Points/DataArray")), 3)
    check(len(pts) == int(piece.get("NumberOfPoints")), f"{path}: NumberOfPoints {piece.get('NumberOfPoints')} "
          f"but {len(pts)} points")
    cells = {}
    for block, count in [("Verts", "NumberOfVerts"), ("Lines", "NumberOfLines"), ("Polys", "NumberOfPolys")]:
        b = piece.find(block)
        n = int(piece.get(count))
        if b is None:
            check(n == 0, f"{path}: {count} = {n} without <{block}>")
            continue
        conn = values(b.find("DataArray[@Name='connectivity']"))
        off = values(b.find("DataArray[@Name='offsets']"))
        check(len(off) == n and (not off or off[-1] == len(conn)), f"{path}: {block} offsets")
        ids = [conn[a:b_] for a, b_ in zip([0] + off[:-1], off)]
        check(all(0 <= i < len(pts) for c in ids for i in c), f"{path}: {block} names a point that does not exist")
        cells[block] = ids
    n_cells = sum(len(c) for c in cells.values())
    data = {}
    for kind, expected in [("PointData", len(pts)), ("CellData", n_cells)]:
        data[kind] = {}
        for arr in piece.findall(f"{kind}/DataArray"):
            v = values(arr)
            comps = int(arr.get("NumberOfComponents", "1"))
            check(len(v) == expected * comps, f"{path}: {kind} {arr.get('Name')} has {len(v)} values for "
                  f"{expected} tuples of {comps}")
            data[kind][arr.get("Name")] = group(v, comps) if comps > 1 else v
    return {"points": pts, "cells": cells, "point": data["PointData"], "cell": data["CellData"]}


def read_pvd(path):
    root = ET.parse(path).getroot()
    check(root.tag == "VTKFile" and root.get("type") == "Collection", f"{path}: not a Collection")
    return [(float(e.get("timestep")), int(e.get("part")), e.get("file")) for e in root.find("Collection")]


def csv_time(path):
    with open(path) as f:
        m = re.search(r"time (\S+) s", f.readline())
    return float(m.group(1))


@case
def pvd_lists_every_frame_with_its_time():
    with tempfile.TemporaryDirectory() as d:
        out, _ = tiny_run(d)
        entries = read_pvd(os.path.join(out, "run.pvd"))
        frames = sorted(os.path.basename(p)[len("particles_"):-len(".csv")]
                        for p in glob.glob(os.path.join(out, "particles_*.csv")))
        check({"packed", "removed", "final"} <= set(frames) and len(frames) > 5, frames)
        by_time = {}
        for t, part, f in entries:
            check(os.path.exists(os.path.join(out, f)), f"{f} listed but missing")
            by_time.setdefault(t, {})[part] = f
        times = [t for t, _, _ in entries]
        check(times == sorted(times), "collection not in time order")
        names = []
        for t, parts in by_time.items():
            check(sorted(parts) == [0, 1, 2], f"t = {t}: parts {parts}")
            name = parts[0][len("particles_"):-len(".vtp")]
            check(parts[1] == f"bridges_{name}.vtp" and parts[2] == f"walls_{name}.vtp", parts)
            check(csv_time(os.path.join(out, f"particles_{name}.csv")) == t, f"{name}: pvd time {t!r}")
            names.append(name)
        # every frame written is listed once (a frame at the same time as another replaces it)
        same_time = {}
        for name in frames:
            same_time.setdefault(csv_time(os.path.join(out, f"particles_{name}.csv")), []).append(name)
        check(len(by_time) == len(same_time), f"{len(by_time)} times listed, {len(same_time)} frame times")
        for t, group in same_time.items():
            check(by_time[t][0][len("particles_"):-len(".vtp")] in group, f"t = {t}: {group}")


@case
def frames_parse_and_bridges_carry_their_force():
    deg_theta = 0.0
    gamma, lam = 0.072, 0.1
    with tempfile.TemporaryDirectory() as d:
        out, result = tiny_run(d)
        entries = read_pvd(os.path.join(out, "run.pvd"))
        checked_pairs = 0
        for t, part, f in entries:
            v = read_vtp(os.path.join(out, f))
            if part == 0:
                parts = v
                check(len(v["cells"]["Verts"]) == len(v["points"]), f"{f}: one vertex per particle")
                check(set(v["point"]) == {"radius", "tag", "velocity"}, f"{f}: {set(v['point'])}")
            elif part == 1:
                lines = v["cells"].get("Lines", [])
                check(set(v["cell"]) == {"force_N", "volume_m3", "gap_m", "wall"}, f"{f}: {set(v['cell'])}")
                n = len(parts["points"])
                for k, (a, b) in enumerate(lines):
                    F, V, wall = v["cell"]["force_N"][k], v["cell"]["volume_m3"][k], v["cell"]["wall"][k]
                    check(F > 0 and V > 0 and a < n, f"{f} cell {k}: F {F}, V {V}")
                    if wall:
                        check(b >= n, f"{f}: a wall bridge ends on a particle")
                        continue
                    # Eqs. 3-4: R = 2 r1 r2 / (r1 + r2), h = max(gap, lambda R)
                    xa, xb = v["points"][a], v["points"][b]
                    ra, rb = parts["point"]["radius"][a], parts["point"]["radius"][b]
                    gap = math.dist(xa, xb) - ra - rb
                    R = 2 * ra * rb / (ra + rb)
                    h = max(gap, lam * R)
                    Fref = 2 * math.pi * R * gamma * math.cos(deg_theta) * (1 - h / math.sqrt(h * h + 2 * V / (math.pi * R)))
                    check(abs(F - Fref) <= 1e-9 * Fref, f"{f} cell {k}: F {F!r} vs Eqs. 3-4 {Fref!r}")
                    check(abs(v["cell"]["gap_m"][k] - gap) <= 1e-12, f"{f} cell {k}: gap")
                    checked_pairs += 1
                if f == "bridges_final.vtp":
                    liq = result["liquid"]
                    check(len(lines) == liq["bridges"] + liq["wall_bridges"],
                          f"final: {len(lines)} line cells, the run has {liq['bridges']} + {liq['wall_bridges']} bridges")
                    check(sum(v["cell"]["wall"]) == liq["wall_bridges"], "final: wall bridges")
            else:
                polys = v["cells"].get("Polys", [])
                walls = set(v["cell"]["wall"])
                check(0 in walls, f"{f}: no base")
                if f == "walls_packed.vtp":
                    check(walls == {0, 1} and len(polys) == 65, f"{f}: base + 64 cylinder quads: {len(polys)}")
                    zs = [p[2] for p in v["points"]]
                    check(min(zs) == 0.0 and max(zs) > 0.012, f"{f}: cylinder z range {min(zs)}..{max(zs)}")
                if f == "walls_final.vtp":
                    check(walls == {0} and len(polys) == 1, f"{f}: the cylinder is removed at the end: {walls}")
        check(checked_pairs > 50, f"only {checked_pairs} pair bridges checked")


def set_binary(path):
    global BIN
    BIN = path


def main(argv):
    return run_cases(argv, CASES, __doc__, set_binary)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
