#!/usr/bin/env python3
"""CPU and wall time of every ctest entry of a build, one after the other (a measuring aid for
docs/performance.md, "Build and test time"; not a test). CPU time (user + sys of the test and
its children, from /usr/bin/time) is robust to other load on the machine, wall time is not.

    tests/support/time_tests.py BUILD_DIR OUT.tsv ['^(package|fail):']   # optional exclude regex

Writes one line per test: name, CPU s, wall s, ok/FAIL (exit code, WILL_FAIL and the pass/fail
regular expressions as ctest applies them; fixtures are not set up, run ctest for the verdict).
"""
import json
import os
import re
import subprocess
import sys
import tempfile


def main():
    build, out = sys.argv[1], sys.argv[2]
    exclude = re.compile(sys.argv[3]) if len(sys.argv) > 3 else None
    listing = subprocess.run(["ctest", "--test-dir", build, "--show-only=json-v1"],
                             capture_output=True, text=True, check=True).stdout
    with open(out, "w") as f:
        for t in json.loads(listing)["tests"]:
            name = t["name"]
            if exclude and exclude.search(name):
                continue
            p = {x["name"]: x["value"] for x in t.get("properties", [])}
            env = dict(os.environ)
            for kv in p.get("ENVIRONMENT", []):
                k, v = kv.split("=", 1)
                env[k] = v
            with tempfile.NamedTemporaryFile(delete=False) as tf:
                times = tf.name
            cmd = ["/usr/bin/time", "-o", times, "-f", "%U %S %e"] + t["command"]
            try:
                r = subprocess.run(cmd, cwd=p.get("WORKING_DIRECTORY"), env=env, capture_output=True,
                                   text=True, timeout=3 * float(p.get("TIMEOUT", 1500)))
                text = r.stdout + r.stderr
                ok = (r.returncode == 0) != bool(p.get("WILL_FAIL", False))
                if "PASS_REGULAR_EXPRESSION" in p:
                    ok = any(re.search(x, text) for x in p["PASS_REGULAR_EXPRESSION"])
                if any(re.search(x, text) for x in p.get("FAIL_REGULAR_EXPRESSION", [])):
                    ok = False
            except subprocess.TimeoutExpired:
                ok = False
            lines = [l for l in open(times).read().splitlines() if l.strip()]
            os.unlink(times)
            try:
                user, sys_, wall = map(float, lines[-1].split()[:3])
            except (IndexError, ValueError):
                user = sys_ = wall = float("nan")
            f.write(f"{name}\t{user + sys_:.2f}\t{wall:.2f}\t{'ok' if ok else 'FAIL'}\n")
            f.flush()


if __name__ == "__main__":
    main()
