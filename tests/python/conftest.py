# SPDX-License-Identifier: MIT
"""Shared fixtures: the `capillary` CLI (CAPILLARY_CLI, set by CTest) that provides the
expected values, and helpers to run it."""
import json
import os
import subprocess

import capillary
import pytest


def cli_path():
    path = os.environ.get("CAPILLARY_CLI")
    if not path or not os.path.exists(path):
        pytest.fail("CAPILLARY_CLI must name the built capillary binary (set by CTest)")
    return path


def run_cli(*args, stdin=None, check=True):
    """Runs the CLI; returns (rc, stdout, stderr)."""
    p = subprocess.run([cli_path(), *args], input=stdin, capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"capillary {' '.join(args)} failed ({p.returncode}): {p.stderr}")
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    """The CLI's JSON object without its "version" (the module's results carry none: capillary.__version__)."""
    j = json.loads(run_cli(*args)[1])
    assert j.pop("version") == capillary.__version__, j
    return j


def cli_error(*args):
    """The one-line message of a CLI bad-input error, without its 'capillary <cmd>: ' prefix."""
    rc, out, err = run_cli(*args, check=False)
    assert rc == 2, (rc, out, err)
    line = err.strip()
    prefix = f"capillary {args[0]}: "
    assert line.startswith(prefix), line
    return line[len(prefix):]


def rel_diff(a, b):
    """|a - b| / max(|a|, |b|), 0 when both are 0."""
    m = max(abs(a), abs(b))
    return 0.0 if m == 0 else abs(a - b) / m
