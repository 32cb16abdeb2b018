# SPDX-License-Identifier: MIT
"""The little harness shared by the CLI test scripts (cli_test.py, study_test.py): a case
registry, a failing check, and the command line `SCRIPT --list` / `SCRIPT BINARY [CASE ...]`
that tests/CMakeLists.txt (capillary_add_cli_script_tests) drives."""
import json
import subprocess

# The tiny hollow-cylinder card of the CLI's repose and study tests (also tests/dem_analysis/
# repose_cli.sh): D = 14 mm, about 190 beads, a procedure cut to some 13,700 steps (a capped
# settle of 0.1 s, a lift at 20 cm/s, criteria that hold for 0.02 s, as in the C++ scenario
# tests' tiny_card). The heap is a few beads high and its angle no angle: these tests check the
# plumbing (files, resume, packings, options, bits), which does not depend on the card's length.
TINY_CARD = ["--diameter", "14mm", "--fill-height", "12mm", "--lift-speed", "0.2", "--dt", "2e-5",
             "--settle-max", "0.1", "--wet-settle", "0.02", "--rest-max", "0.25", "--rest-hold", "0.02"]


class Failure(Exception):
    pass


def check(cond, msg):
    if not cond:
        raise Failure(msg)


class Cases(dict):
    """name -> function; use the instance as a decorator to register a case."""

    def __call__(self, f):
        self[f.__name__] = f
        return f


def main(argv, cases, doc, set_binary, errors=(Failure, KeyError, ValueError, json.JSONDecodeError,
                                               subprocess.TimeoutExpired)):
    if len(argv) == 2 and argv[1] == "--list":
        print(";".join(cases))
        return 0
    if len(argv) < 2:
        print(doc)
        return 2
    set_binary(argv[1])
    failed = 0
    for name in argv[2:] or list(cases):
        try:
            cases[name]()
            print(f"PASS {name}")
        except errors as e:
            print(f"FAIL {name}: {type(e).__name__}: {e}")
            failed += 1
    return 1 if failed else 0
