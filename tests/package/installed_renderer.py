#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The installed `capillary` draws a real deposit PNG with the installed renderer.

Usage: installed_renderer.py PREFIX   (the prefix `package:install` installed into)

`cmake --install` puts the CLI in PREFIX/bin and the renderer in PREFIX/share/capillary; the
CLI finds it there (examples/cli/deposit_renderer.hpp: $CAPILLARY_RENDER_SCRIPT, beside the
executable, then ../share/capillary). A tiny `repose` run must end with `png` naming a file that
is a PNG of a plausible size drawn by that script (its IHDR width and height, and more than a
blank canvas's bytes). Exit 77 (ctest: skipped) when the renderer's Python has no matplotlib.
"""
import json
import os
import struct
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "cli"))
from conventions_test import TINY  # noqa: E402  the CLI tests' tiny card: a 14 mm cylinder, 186 beads


def fail(msg):
    print(f"FAIL installed_renderer: {msg}")
    sys.exit(1)


def main(prefix):
    exe = os.path.join(prefix, "bin", "capillary")
    script = os.path.join(prefix, "share", "capillary", "render_deposit.py")
    for path in (exe, script):
        if not os.path.isfile(path):
            fail(f"not installed: {path}")
    if os.path.exists(os.path.join(prefix, "bin", "render_deposit.py")):
        fail("a renderer beside the installed binary would hide the one in share/capillary")
    with open(script) as f:
        interpreter = f.readline()[2:].split()
    if subprocess.run(interpreter + ["-c", "import matplotlib"], capture_output=True).returncode != 0:
        print(f"SKIP: {interpreter} has no matplotlib")
        sys.exit(77)
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "run")
        env = {k: v for k, v in os.environ.items() if k != "CAPILLARY_RENDER_SCRIPT"}
        p = subprocess.run([exe, "repose", "--w", "1%", *TINY, "--out", out], capture_output=True, text=True,
                           timeout=280, env=env, cwd=d)
        if p.returncode != 0:
            fail(f"exit {p.returncode}: {p.stderr[-800:]}")
        png = json.loads(p.stdout)["png"]
        if png != os.path.join(out, "deposit.png"):
            fail(f"png = {png!r}, expected {os.path.join(out, 'deposit.png')!r}; stderr {p.stderr[-400:]}")
        with open(png, "rb") as f:
            data = f.read()
        # PNG signature, then the IHDR chunk: length 13, type, width, height (big-endian)
        if data[:8] != b"\x89PNG\r\n\x1a\n" or data[12:16] != b"IHDR":
            fail("not a PNG")
        width, height = struct.unpack(">II", data[16:24])
        # render_deposit.py draws a figure of several inches at its dpi; a blank or broken
        # canvas compresses to a few kB
        if not (width >= 300 and height >= 200 and len(data) > 10_000):
            fail(f"implausible PNG: {width} x {height} px, {len(data)} bytes")
        print(f"installed renderer drew {png}: {width} x {height} px, {len(data)} bytes")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
