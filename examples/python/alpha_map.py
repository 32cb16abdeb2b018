#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The predicted angle of repose (paper Eqs. 12-13, capillary.predict with NumPy arrays) over
water content w and contact angle theta, for 1 mm glass beads in water.

    PYTHONPATH=build/python python3 examples/python/alpha_map.py [out.png]

One call: w (columns) and theta (rows) broadcast to the map. The hatched band is beyond the
toroidal law's range (predict's toroidal_range is False there). Writes
docs/figures/python-alpha-map.png by default."""
import os
import sys
import warnings

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import capillary  # noqa: E402


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "docs", "figures",
                                                                "python-alpha-map.png")
    w = np.linspace(0.0, 0.05, 201)
    theta_deg = np.linspace(0.0, 85.0, 171)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the extrapolated corner warns once; it is hatched below
        p = capillary.predict(w[None, :], theta=np.radians(theta_deg)[:, None])
    fig, ax = plt.subplots(figsize=(7, 4.8))
    cs = ax.contourf(w * 100, theta_deg, p["alpha_deg"], levels=20, cmap="viridis")
    lines = ax.contour(w * 100, theta_deg, p["alpha_deg"], levels=[15, 20, 25, 28, 31, 34], colors="w",
                       linewidths=0.7)
    ax.clabel(lines, fmt="%g deg", fontsize=7)
    ax.contourf(w * 100, theta_deg, (~p["toroidal_range"]).astype(float), levels=[0.5, 1.5], colors="none",
                hatches=["//"])
    fig.colorbar(cs, ax=ax, label="predicted repose angle alpha [deg]")
    ax.set_xlabel("water content w [%]")
    ax.set_ylabel("contact angle theta [deg]")
    ax.set_title("Eq. 13 with Bo of Eq. 12 (as printed); R_min = 1 mm, glass and water")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
