#!/usr/bin/python3
"""The viscous term of LIGGGHTS's `cohesion easo/capillary/viscous` against fix capillary's.

Usage:
  scripts/plot_liggghts_easo_viscous.py --engine build/examples/liggghts/capillary-liggghts
                                        [--out docs/figures/liggghts-easo-viscous.png] [--work DIR]

Runs examples/liggghts/in.compare_easo four times (one rank each, about a second of CPU each):
easo and fix capillary (law soulie), each with viscosity 0 and ETA, sphere 2 pulled at
(1, VY, 0) m/s from a 0.5 um overlap. The motion is prescribed (fix move), so the two runs of a
model see the same positions and velocities and their force difference is the model's viscous
term alone. Each is split into its part along the line of centres n (from sphere 1 to 2) and the
part across it, and compared with the closed forms (docs/coupling.md):
  easo (LIGGGHTS 3.8.0, after Nase et al. as cited by Shi & McCarthy 2008):
      F_n = -6 pi eta R*^2 (dh/dt) / max(h, ratio R*),  F_t = -6 pi eta R* (0.5333333 ln(R*/max(h, ratio R*)) + 0.9588) v_t
  fix capillary (capillary/viscous.hpp: Pitois et al. 2000 with the finite-bridge factor X,
  Goldman, Cox & Brenner 1967):
      F_n = -6 pi eta R*^2 X^2 (dh/dt) / max(h, ratio R*),  X = 1 - h_e / sqrt(h_e^2 + V/(pi R*)),
      F_t = -6 pi eta R* ((8/15) ln(R*/max(h, ratio R*)) + 0.9588) v_t
with R* = r/2, V = V_1 + V_2 (Eq. 5, N = 1), h_e = max(h, ratio R*). Prints a markdown table of
both at a few gaps and the largest deviation of each code from its closed form; plots both
against the gap. Needs Debian's numpy and matplotlib.
"""

import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from liggghts_pair_run import parse_arguments, run_pair  # noqa: E402
W, THETA_DEG, RHO_S, RHO_W = 0.01, 20.0, 2500.0, 1000.0
ETA, RATIO, VX, VY = 0.05, 1e-3, 1.0, 0.5
R = 1e-3  # both spheres' radius [m]


def run(engine, work, name, variables):
    """Per step of one run: (centre vector x_2 - x_1, force on sphere 1) as arrays of shape (steps, 3)."""
    d, f = [], []
    for a, b in run_pair(engine, work, name, variables):
        d.append([b["x"] - a["x"], b["y"] - a["y"], b["z"] - a["z"]])
        f.append([a["fx"], a["fy"], a["fz"]])
    return np.array(d), np.array(f)


def viscous_term(engine, work, easo):
    """gap, dh/dt, |v_t|, and the viscous force on sphere 2 along n and along v_t, per step."""
    common = {"easo": int(easo), "vy": VY, "min_gap": RATIO}
    if easo:
        common.update(content=W * RHO_S / RHO_W, theta=THETA_DEG)
    else:
        common.update(w=W, theta=THETA_DEG)
    name = "easo" if easo else "ours"
    d, f0 = run(engine, work, f"{name}_dry", dict(common, viscosity=0.0))
    d1, f1 = run(engine, work, f"{name}_viscous", dict(common, viscosity=ETA))
    assert np.array_equal(d, d1), "the prescribed motion differs between the two runs"
    dist = np.linalg.norm(d, axis=1)
    n = d / dist[:, None]
    gap = dist - 2 * R
    vrel = np.array([VX, VY, 0.0])  # sphere 2 w.r.t. sphere 1 (fix move; sphere 1 at rest)
    rate = n @ vrel
    vt = vrel[None, :] - rate[:, None] * n
    vt_norm = np.linalg.norm(vt, axis=1)
    t = vt / vt_norm[:, None]
    fv2 = -(f1 - f0)  # the viscous force on sphere 2 = minus that on sphere 1
    return gap, rate, vt_norm, np.sum(fv2 * n, axis=1), np.sum(fv2 * t, axis=1), f0


def closed_forms(gap, rate, vt, volume):
    rs = R / 2
    he = np.maximum(gap, RATIO * rs)
    x = 1 - he / np.sqrt(he**2 + volume / (math.pi * rs))
    fn_easo = -6 * math.pi * ETA * rs**2 * rate / he
    fn_ours = fn_easo * x**2
    ft_ours = -6 * math.pi * ETA * rs * (8 / 15 * np.log(rs / he) + 0.9588) * vt
    ft_easo = -6 * math.pi * ETA * rs * (0.5333333 * np.log(rs / he) + 0.9588) * vt
    return fn_easo, fn_ours, ft_easo, ft_ours, x


def main():
    a, work = parse_arguments(__doc__, "liggghts-easo-viscous.png", "/tmp/capillary-liggghts-easo-viscous")

    ge, re_, vte, fne, fte, f0e = viscous_term(a.engine, work, True)
    go, ro, vto, fno, fto, f0o = viscous_term(a.engine, work, False)
    assert np.array_equal(ge, go)
    v_ours = 2 * (4 / 3) * math.pi * R**3 * (RHO_S / RHO_W) * W  # Eq. 6 + Eq. 5, N = 1
    fn_e, fn_o, ft_e, ft_o, x = closed_forms(ge, re_, vte, v_ours)
    bridged_e = np.linalg.norm(f0e, axis=1) > 0
    bridged_o = np.linalg.norm(f0o, axis=1) > 0
    sep = ge > 0
    se, so = sep & bridged_e, sep & bridged_o

    def worst(got, want, mask):
        return np.max(np.abs(got[mask] - want[mask]) / np.abs(want[mask]))

    print(f"separated bridged steps: easo {se.sum()} (last gap {ge[se].max() * 1e6:.1f} um), "
          f"ours {so.sum()} (last gap {go[so].max() * 1e6:.1f} um)")
    print(f"easo against its closed form: normal {worst(fne, fn_e, se):.2g}, tangential {worst(fte, ft_e, se):.2g}")
    print(f"ours against its closed form: normal {worst(fno, fn_o, so):.2g}, tangential {worst(fto, ft_o, so):.2g}")
    print(f"after easo's rupture, its viscous term is exactly 0: {bool(np.all(fne[sep & ~bridged_e] == 0))}")
    print()
    print("| h [µm] | dh/dt [m/s] | easo F_n [mN] | ours F_n [mN] | ours / easo | X² | easo F_t [mN] | ours F_t [mN] |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for target in (0.5e-6, 2e-6, 10e-6, 50e-6, 100e-6, 200e-6, 400e-6, 650e-6):
        k = int(np.argmin(np.abs(np.where(sep, ge, np.inf) - target)))
        easo_n = f"{fne[k] * 1e3:.4g}" if bridged_e[k] else "— (no bridge)"
        easo_t = f"{fte[k] * 1e3:.4g}" if bridged_e[k] else "—"
        ratio = f"{fno[k] / fne[k]:.4f}" if bridged_e[k] else "—"
        print(f"| {ge[k] * 1e6:.2f} | {re_[k]:.4f} | {easo_n} | {fno[k] * 1e3:.4g} | {ratio} | {x[k]**2:.4f} | "
              f"{easo_t} | {fto[k] * 1e3:.4g} |")

    fig, axs = plt.subplots(1, 2, figsize=(10, 4.2))
    um, mN = 1e6, 1e3
    for ax, fe, fo, title in ((axs[0], fne, fno, "along the line of centres (normal)"),
                              (axs[1], fte, fto, "across it (tangential)")):
        ax.loglog(go[so] * um, -fo[so] * mN, "-", lw=2, label="fix capillary (Pitois X², Goldman)")
        ax.loglog(ge[se] * um, -fe[se] * mN, "-", lw=4, alpha=0.45, color="C3",
                  label="LIGGGHTS easo/capillary/viscous")
        ax.set_xlabel("gap h [µm]")
        ax.set_ylabel("viscous force on sphere 2, opposing its motion [mN]")
        ax.set_title(title, fontsize=9)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    fig.suptitle(f"Two spheres r = 1 mm pulled apart at ({VX:g}, {VY:g}, 0) m/s, η = {ETA:g} Pa s, "
                 f"h_min = {RATIO:g} R*, w = 1 % (LIGGGHTS 3.8.0)", fontsize=9)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print("wrote", a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
