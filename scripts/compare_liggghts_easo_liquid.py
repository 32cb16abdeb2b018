#!/usr/bin/python3
"""The liquid's transfer in the two-sphere pull: LIGGGHTS's `cohesion easo/capillary/viscous` against
fix capillary's `liquid conserved` (docs/coupling.md, "The liquid transfer").

Usage:
  scripts/compare_liggghts_easo_liquid.py --engine build/examples/liggghts/capillary-liggghts [--work DIR]

Runs examples/liggghts/in.compare_easo (one rank each, about a second) for two pairs, equal spheres
(r = 1 mm) and sphere 2 smaller (r = 0.8 mm), both spheres with the same liquid per solid volume
(easo's surfaceLiquidContentInitial = w rho_s / rho_w = 0.025; ours w = 1 %: the same V_i):
  easo        LIGGGHTS's model (theta = 20 deg)
  ours 0.25   fix capillary, law soulie, liquid conserved, bridge_max_fraction 0.25 (the default)
  ours 1      the same with bridge_max_fraction 1 (the bridge takes all the liquid of both)
and prints, per pair, a Markdown table: each sphere's liquid at the start, the bridge's volume, the
volume each sphere gives while bridged, each sphere's liquid after the rupture and its change, the
last bridged gap, and the force on sphere 1 at a few gaps. easo's liquid is its per-atom
surfaceLiquidContent times the particle's volume; its bridge volume is its formula,
0.5 V_i (1 - sqrt(1 - r_j^2 / (r_i + r_j)^2)) + (i <-> j) (LIGGGHTS 3.8.0's header).
"""

import math

from liggghts_pair_run import parse_arguments, run_pair

W, THETA_DEG, RHO_S, RHO_W = 0.01, 20.0, 2500.0, 1000.0
CONTENT = W * RHO_S / RHO_W
GAPS_UM = [0.5, 10.0, 50.0, 100.0, 200.0, 400.0]
PAIRS = {"equal spheres, r = 1 mm": {"d2": "0.002", "x2": "0.0009995"},
         "r_1 = 1 mm, r_2 = 0.8 mm": {"d2": "0.0016", "x2": "0.0007995"}}


def volume(r):
    return 4.0 / 3.0 * math.pi * r ** 3


def liquid(row, easo):
    """A sphere's liquid not in a bridge [m^3]: easo's content x volume (its bridge is not taken
    from it), ours the free liquid f_cap[2]."""
    return row["f_surfaceLiquidContent"] * volume(row["radius"]) if easo else row["f_cap[2]"]


def summary(steps, easo):
    """Start, while bridged (step 1) and end liquid of each sphere, the gaps and forces."""
    gaps = [math.dist((a["x"], a["y"], a["z"]), (b["x"], b["y"], b["z"])) - a["radius"] - b["radius"]
            for a, b in steps]
    forces = [a["fx"] for a, _ in steps]
    bridged = [g for g, f in zip(gaps, forces) if g > 0 and f != 0]
    a0, b0 = steps[0]
    r1, r2 = a0["radius"], b0["radius"]
    start = (CONTENT * volume(r1), CONTENT * volume(r2))  # both codes start from w rho_s / rho_w
    during = tuple(liquid(row, easo) for row in steps[1])
    end = tuple(liquid(row, easo) for row in steps[-1])
    if easo:
        s = r1 + r2
        bridge = 0.5 * start[0] * (1 - math.sqrt(1 - r2 * r2 / (s * s))) + \
            0.5 * start[1] * (1 - math.sqrt(1 - r1 * r1 / (s * s)))
    else:
        bridge = sum(start) - sum(during)
    force_at = []
    for h in GAPS_UM:
        k = min(range(len(gaps)), key=lambda n: abs(gaps[n] - h * 1e-6))
        force_at.append((gaps[k], forces[k]))
    return {"start": start, "during": during, "end": end, "bridge": bridge,
            "last": max(bridged) if bridged else 0.0, "force": force_at}


def main():
    a, work = parse_arguments(__doc__, "unused.png", "/tmp/capillary-liggghts-easo-liquid")
    for title, geometry in PAIRS.items():
        runs = {
            "easo": summary(run_pair(a.engine, work, "easo", {"easo": 1, "content": CONTENT, "theta": THETA_DEG,
                                                              **geometry}), True),
            "ours, f_max 0.25": summary(run_pair(a.engine, work, "ours25", {"easo": 0, "w": W, "theta": THETA_DEG,
                                                                            "conserved": 1, "fmax": 0.25,
                                                                            **geometry}), False),
            "ours, f_max 1": summary(run_pair(a.engine, work, "ours1", {"easo": 0, "w": W, "theta": THETA_DEG,
                                                                       "conserved": 1, "fmax": 1, **geometry}),
                                     False),
        }
        names = list(runs)
        print(f"\n{title}\n")
        print("| | " + " | ".join(names) + " |")
        print("| --- |" + " --- |" * len(names))

        def row(label, f):
            print(f"| {label} | " + " | ".join(f(runs[n]) for n in names) + " |")

        row("liquid at the start V_1 / V_2 [1e-11 m³]", lambda s: "%.4f / %.4f" % tuple(v * 1e11 for v in s["start"]))
        row("bridge volume [1e-11 m³]", lambda s: "%.4f" % (s["bridge"] * 1e11))
        row("given to the bridge by 1 / 2 [1e-11 m³]",
            lambda s: "%.4f / %.4f" % tuple((s["start"][k] - s["during"][k]) * 1e11 for k in range(2)))
        row("liquid after the rupture 1 / 2 [1e-11 m³]", lambda s: "%.4f / %.4f" % tuple(v * 1e11 for v in s["end"]))
        row("net change, after the rupture − start, 1 / 2 [1e-11 m³]",
            lambda s: "%+.4f / %+.4f" % tuple((s["end"][k] - s["start"][k]) * 1e11 for k in range(2)))
        row("total, after − start [m³]", lambda s: "%.1e" % (sum(s["end"]) - sum(s["start"])))
        row("last bridged gap [µm]", lambda s: "%.1f" % (s["last"] * 1e6))
        for k, h in enumerate(GAPS_UM):
            row(f"force on 1 at h ≈ {h:g} µm [mN]",
                lambda s, k=k: "%.4f" % (s["force"][k][1] * 1e3) if s["force"][k][1] != 0 else "0 (ruptured)")


if __name__ == "__main__":
    main()
