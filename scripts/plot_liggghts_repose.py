#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Deposit pictures side by side: `capillary repose` (capillary::dem) and LIGGGHTS with fix
capillary (scripts/liggghts_repose.py) from the same packing (docs/coupling.md).

Each directory is drawn by scripts/render_deposit.py (side view with the fitted lines, and the
mean profile), then the two pictures are put one above the other in one PNG.

Usage (Debian's python3 with matplotlib):
    /usr/bin/python3 scripts/plot_liggghts_repose.py OURS_DIR LIGGGHTS_DIR --title TEXT --out FILE
"""
import argparse
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("ours")
    ap.add_argument("liggghts")
    ap.add_argument("--title", default="")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        pics = []
        for name, d in (("capillary::dem (capillary repose)", a.ours), ("LIGGGHTS 3.8.0 + fix capillary", a.liggghts)):
            png = os.path.join(tmp, "%d.png" % len(pics))
            subprocess.run([sys.executable, os.path.join(HERE, "render_deposit.py"), d, "--out", png,
                            "--title", "%s: %s" % (name, a.title)], check=True)
            pics.append(mpimg.imread(png))
        fig, axes = plt.subplots(2, 1, figsize=(12, 7.5))
        for ax, im in zip(axes, pics):
            ax.imshow(im)
            ax.axis("off")
        fig.tight_layout()
        fig.savefig(a.out, dpi=110)
    print("wrote", a.out)


if __name__ == "__main__":
    main()
