#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Runs pytest on one test file for CTest. pytest exits 5 when it collected no test: that is
a failure here (a file whose tests vanished must not pass), reported as such."""
import subprocess
import sys

rc = subprocess.call([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", *sys.argv[1:]])
if rc == 5:
    print(f"FAIL no tests collected from {' '.join(sys.argv[1:])} (pytest exit code 5)")
    sys.exit(1)
sys.exit(rc)
