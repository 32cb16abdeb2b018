#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Force against gap for every force law of capillary.laws(), beside the exact Young-Laplace
meniscus, for one pair of equal 1 mm spheres (V = 10 nL, theta = 20 deg, water), with the Python module.

    PYTHONPATH=build/python python3 examples/python/force_vs_gap.py [out.png]

Each law is drawn up to its default rupture distance (capillary.rupture_distance); the exact
bridge (capillary.meniscus, arrays) up to its own rupture distance. The toroidal law is flat
below h = lambda R = 100 um: the paper's Eq. 4 evaluates it at max(h, lambda R). Writes
docs/figures/python-force-gap.png by default."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import capillary  # noqa: E402

R = 1e-3                 # sphere radii [m]
V = 1e-11                # bridge volume [m^3] (10 nL: V/R^3 = 0.01)
GAMMA = 0.072            # water [N/m]
THETA = np.radians(20)   # contact angle [rad]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "docs", "figures",
                                                                "python-force-gap.png")
    exact = capillary.meniscus(R, R, 0.0, V, GAMMA, THETA)
    h_max = 1.1 * exact.rupture_distance
    gaps = np.linspace(0.0, h_max, 300)
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    for law in capillary.laws():
        f = capillary.force(law["name"], R, R, gaps, V, GAMMA, THETA)
        h_r = capillary.rupture_distance(law["default_rupture"], R, R, V, THETA)
        keep = gaps <= h_r
        ax.plot(gaps[keep] * 1e6, f[keep] * 1e3, lw=1.2, label=f"{law['name']} (rupture: {law['default_rupture']})")
    g_exact = np.linspace(0.0, exact.rupture_distance, 40)
    m = capillary.meniscus(R, R, g_exact, V, GAMMA, THETA, rupture=False)
    ok = m.status == "success"
    ax.plot(g_exact[ok] * 1e6, m.force[ok].astype(float) * 1e3, "ko", ms=3.5, label="exact meniscus (Young-Laplace)")
    ax.set_xlabel("gap h [um]")
    ax.set_ylabel("capillary force F [mN]")
    ax.set_title(f"R1 = R2 = 1 mm, V = 10 nL, gamma = 72 mN/m, theta = 20 deg")
    ax.set_xlim(0, h_max * 1e6)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7.5)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
