"""Shared by scripts/plot_liggghts_easo*.py: runs examples/liggghts/in.compare_easo (two spheres,
one rank) in a LIGGGHTS engine and reads its dump back as the two atoms' rows per step."""

import argparse
import os
import pathlib
import subprocess

ROOT = pathlib.Path(__file__).resolve().parent.parent
INPUT = ROOT / "examples" / "liggghts" / "in.compare_easo"


def read_pair_dump(path):
    """Per dumped step: (atom 1's row, atom 2's row), each a dict of the dump's columns."""
    steps = []
    lines = pathlib.Path(path).read_text().splitlines()
    k = 0
    while k < len(lines):
        if lines[k].startswith("ITEM: ATOMS"):
            cols = lines[k].split()[2:]
            rows = {}
            for line in lines[k + 1:k + 3]:
                v = dict(zip(cols, map(float, line.split())))
                rows[int(v["id"])] = v
            steps.append((rows[1], rows[2]))
            k += 3
        else:
            k += 1
    return steps


def run_pair(engine, work, name, variables):
    """Runs the input with `-var` for each of `variables`; returns read_pair_dump() of its dump."""
    dump = work / f"{name}.dump"
    cmd = [engine, "-in", str(INPUT), "-log", "none", "-screen", "none", "-var", "dumpfile", str(dump)]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    subprocess.run(cmd, check=True, env=env)
    print(" ".join(cmd))
    return read_pair_dump(dump)


def parse_arguments(doc, figure, work):
    """--engine (required), --out (default docs/figures/FIGURE), --work (default WORK, created):
    returns (the parsed arguments, the work directory as a Path)."""
    p = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--engine", required=True)
    p.add_argument("--out", default=str(ROOT / "docs" / "figures" / figure))
    p.add_argument("--work", default=work)
    a = p.parse_args()
    path = pathlib.Path(a.work)
    path.mkdir(parents=True, exist_ok=True)
    return a, path
