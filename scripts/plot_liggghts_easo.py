#!/usr/bin/python3
"""Two-sphere pull in LIGGGHTS: its own `cohesion easo/capillary/viscous` against fix capillary.

Usage:
  scripts/plot_liggghts_easo.py --engine build/examples/liggghts/capillary-liggghts
                                [--out docs/figures/liggghts-easo-force-gap.png] [--work DIR]

Runs examples/liggghts/in.compare_easo three times (one rank each, a second or so):
  easo       LIGGGHTS's model, theta = 20 deg, surfaceLiquidContentInitial = w rho_s / rho_w
  ours       fix capillary, law soulie (the formula easo evaluates), theta = 20 deg, w = 1 %
  ours@easo  fix capillary, law soulie, given the volume and contact angle easo actually uses
             (LIGGGHTS 3.8.0: V = (1 - sqrt(3)/2) V_i for equal spheres, theta_eff = theta^2 / 2)
and plots the force on sphere 1 against the gap; prints the largest relative difference between
easo and ours@easo. Needs Debian's numpy and matplotlib. docs/coupling.md explains the terms.
"""

import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from liggghts_pair_run import parse_arguments, run_pair  # noqa: E402
W, THETA_DEG, RHO_S, RHO_W = 0.01, 20.0, 2500.0, 1000.0


def run(engine, work, name, variables):
    """(gap, fx of atom 1) per step of one run."""
    gaps, forces = [], []
    for a, b in run_pair(engine, work, name, variables):
        d = math.dist((a["x"], a["y"], a["z"]), (b["x"], b["y"], b["z"]))
        gaps.append(d - a["radius"] - b["radius"])
        forces.append(a["fx"])
    return np.array(gaps), np.array(forces)


def main():
    a, work = parse_arguments(__doc__, "liggghts-easo-force-gap.png", "/tmp/capillary-liggghts-easo")

    content = W * RHO_S / RHO_W  # easo's liquid per particle: content x particle volume
    # what LIGGGHTS 3.8.0's easo uses for two equal spheres (cohesion_model_easo_capillary_viscous.h):
    cap = 1.0 - math.sqrt(1.0 - 0.25)  # each sphere gives 0.5 (1 - sqrt(1 - r_j^2/(r_i+r_j)^2)) of its film
    theta_rad = math.radians(THETA_DEG)
    theta_eff_deg = math.degrees(0.5 * theta_rad * theta_rad)  # 0.5 theta_i theta_j in 3.8.0
    # ours: V = V_i + V_j = 2 (rho_s/rho_w) w V_p; easo: V = cap content V_p -> the w giving that V
    w_easo = cap * content / (2.0 * RHO_S / RHO_W)

    g_e, f_e = run(a.engine, work, "easo", {"easo": 1, "content": content, "theta": THETA_DEG})
    g_o, f_o = run(a.engine, work, "ours", {"easo": 0, "w": W, "theta": THETA_DEG})
    g_m, f_m = run(a.engine, work, "ours_at_easo", {"easo": 0, "w": w_easo, "theta": theta_eff_deg})

    sep = g_e > 0  # step 0 is the start overlap (easo adds Hertz repulsion there)
    both = sep & (f_e != 0) & (f_m != 0)
    rel = np.max(np.abs(f_e[both] - f_m[both]) / np.abs(f_e[both]))
    last_e = g_e[sep & (f_e != 0)].max()
    last_m = g_m[(g_m > 0) & (f_m != 0)].max()
    last_o = g_o[(g_o > 0) & (f_o != 0)].max()
    print(f"easo vs ours@easo: largest relative force difference {rel:.3g} over {both.sum()} steps; "
          f"last bridged gap easo {last_e * 1e6:.1f} um, ours@easo {last_m * 1e6:.1f} um, ours {last_o * 1e6:.1f} um")
    print(f"force at the first separated step: easo {f_e[1]:.6g} N, ours {f_o[1]:.6g} N, ours@easo {f_m[1]:.6g} N")

    fig, ax = plt.subplots(figsize=(7, 4.3))
    um, mN = 1e6, 1e3
    ax.plot(g_o[g_o > 0] * um, f_o[g_o > 0] * mN, "-", lw=2, label=f"fix capillary, soulie, θ = {THETA_DEG:g}°, Eq. 5 volume (V = 2 V_i)")
    ax.plot(g_e[sep] * um, f_e[sep] * mN, "-", lw=4, alpha=0.45, color="C3",
            label="LIGGGHTS easo/capillary/viscous (viscosity 0), θ = 20°")
    ax.plot(g_m[g_m > 0] * um, f_m[g_m > 0] * mN, "--", lw=1.5, color="k",
            label=f"fix capillary, soulie, easo's V = {cap:.4f} V_i and θ_eff = θ²/2 = {theta_eff_deg:.2f}°")
    ax.set_xlabel("gap h [µm]")
    ax.set_ylabel("bridge force on sphere 1 [mN]")
    ax.set_title("Two spheres r = 1 mm, w = 1 %, γ = 0.072 N/m, pulled at 1 m/s (LIGGGHTS 3.8.0)", fontsize=9)
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print("wrote", a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
