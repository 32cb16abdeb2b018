#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Reads the study's CSV (`capillary study --csv docs/study/results.csv`), fits
alpha = a + b Bo^c over the wet runs in both Bond-number conventions, finds the regimes of
alpha(w), and draws the figures.

    /usr/bin/python3 scripts/study_analysis.py [--csv CSV ...] [--out docs/study] [--without COLUMN=VALUE ...]

(default CSVs: docs/study/results.csv, plan_w.json's, and docs/study/results_bo.csv, plan_bo.json's)

Writes OUT/fit.json ({"printed": {a, b, c, ci95, rms_deg, n}, "consistent": {...}}),
OUT/alpha_vs_w.png, OUT/alpha_vs_bo.png, and prints a Markdown summary (seed means per
configuration, the fit, Eq. 13 point by point, the regimes) for docs/study.md.

Fit: nonlinear least squares (scipy.optimize.curve_fit, Levenberg-Marquardt) on every wet
run (w > 0), each run one point; 95 % intervals from the covariance and Student's t with
n - 3 degrees of freedom. Eq. 13 (the paper): alpha = 13.5 + 14.6 Bo^0.32 with the printed Bo.
Regimes: a continuous three-segment piecewise-linear fit of the seed means of alpha against w
(breakpoints on the measured w values, least squares); regime I ends at the first breakpoint,
III starts at the second.
"""
import argparse
import csv
import itertools
import json
import math
import os
import sys

import numpy as np

try:
    from scipy import optimize, stats
except ImportError:  # Debian: python3-scipy
    sys.exit("study_analysis.py needs scipy (Debian: apt-get install python3-scipy; run with /usr/bin/python3)")


def eq13(bo):
    return 13.5 + 14.6 * np.power(bo, 0.32)


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k in ("w", "Bo_printed", "Bo_consistent", "alpha_deg", "alpha_std_deg", "gamma_N_per_m", "theta_deg",
                  "r_min_m", "rho_s_kg_per_m3", "g_m_per_s2", "diameter_m", "porosity", "fill_height_m", "wall_s"):
            r[k] = float(r[k]) if r.get(k) not in (None, "") else float("nan")
        r["seed"] = int(r["seed"])
        r["stuck_to_wall"] = int(r["stuck_to_wall"])
    return rows


def matches(r, spec):
    """Whether run r has COLUMN = VALUE (spec "COLUMN=VALUE"; numbers compared to 1e-12 relative)."""
    column, sep, value = spec.partition("=")
    if not sep or column not in r:
        sys.exit(f"study_analysis.py: --without {spec!r}: expected COLUMN=VALUE with a CSV column")
    have = r[column]
    if isinstance(have, float):
        try:
            want = float(value)
        except ValueError:
            sys.exit(f"study_analysis.py: --without {spec!r}: {column} is numeric, {value!r} is not a number")
        return abs(have - want) <= 1e-12 * max(abs(have), abs(want))
    return str(have) == value


def config_key(r):
    """Everything but the seed: one configuration of the matrix."""
    return (r["preset"], r["diameter_m"], r["w"], r["gamma_N_per_m"], r["theta_deg"], r["r_min_m"],
            r["rho_s_kg_per_m3"], r["g_m_per_s2"], r["wall_reading"])


def groups(rows):
    out = {}
    for r in rows:
        out.setdefault(config_key(r), []).append(r)
    return out


def fit(bo, alpha):
    model = lambda x, a, b, c: a + b * np.power(x, c)
    p, cov = optimize.curve_fit(model, bo, alpha, p0=(15.0, 10.0, 0.3), maxfev=20000)
    n = len(bo)
    dof = max(n - 3, 1)
    t = stats.t.ppf(0.975, dof)
    err = np.sqrt(np.diag(cov)) * t
    rms = float(np.sqrt(np.mean((model(bo, *p) - alpha) ** 2)))
    names = ("a", "b", "c")
    return {**{k: float(v) for k, v in zip(names, p)},
            "ci95": {k: [float(v - e), float(v + e)] for k, v, e in zip(names, p, err)},
            "rms_deg": rms, "n": n}


def regimes(ws, means):
    """Continuous 3-segment piecewise-linear least squares with breakpoints at measured w."""
    best = None
    for i, j in itertools.combinations(range(1, len(ws) - 1), 2):
        b1, b2 = ws[i], ws[j]
        A = np.column_stack([np.ones_like(ws), ws, np.maximum(ws - b1, 0), np.maximum(ws - b2, 0)])
        coef, res, *_ = np.linalg.lstsq(A, means, rcond=None)
        sse = float(np.sum((A @ coef - means) ** 2))
        if best is None or sse < best[0]:
            best = (sse, b1, b2, coef)
    sse, b1, b2, c = best
    return {"break1_w": b1, "break2_w": b2, "slopes_deg_per_percent": [c[1] / 100, (c[1] + c[2]) / 100,
                                                                        (c[1] + c[2] + c[3]) / 100], "sse": sse}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--csv", nargs="+", default=["docs/study/results.csv", "docs/study/results_bo.csv"],
                    help="study CSVs (plan_w, plan_bo, ...); a missing one is reported and skipped")
    ap.add_argument("--out", default="docs/study")
    ap.add_argument("--without", action="append", default=[], metavar="COLUMN=VALUE",
                    help="leave out the runs whose COLUMN equals VALUE (a number compared as a number), e.g. "
                         "--without r_min_m=0.0005; repeatable")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = []
    for path in a.csv:
        if os.path.exists(path):
            rows += read(path)
        else:
            print(f"study_analysis.py: {path} not found (no runs of it yet?): skipped", file=sys.stderr)
    if not rows:
        sys.exit(f"{', '.join(a.csv)}: no runs yet")
    for spec in a.without:
        rows = [r for r in rows if not matches(r, spec)]
        print(f"--without {spec}: {len(rows)} runs left", file=sys.stderr)
    g = groups(rows)
    print(f"Runs: {len(rows)} in {len(g)} configurations.\n")
    print("| preset | D [mm] | w | gamma [mN/m] | theta [deg] | R_min [mm] | rho_s | g | seeds | alpha A per seed "
          "[deg] | alpha A [deg] (mean ± std) | Bo printed | Eq. 13 [deg] | stuck | porosity (core) | fill [mm] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for k, rs in sorted(g.items(), key=lambda kv: (kv[0][0], kv[0][1], kv[0][3], kv[0][4], kv[0][5], kv[0][2])):
        al = np.array([r["alpha_deg"] for r in rs])
        sd = f" ± {al.std(ddof=1):.1f}" if len(al) > 1 else ""
        bo = rs[0]["Bo_printed"]
        per_seed = ", ".join(f"{r['alpha_deg']:.2f} ({r['seed']})" for r in sorted(rs, key=lambda r: r["seed"]))
        print(f"| {k[0]} | {k[1] * 1e3:.0f} | {k[2] * 100:g} % | {k[3] * 1e3:.0f} | {k[4]:.0f} | {k[5] * 1e3:g} | "
              f"{k[6]:.0f} | {k[7]:.2f} | {len(rs)} | {per_seed} | {al.mean():.1f}{sd} | {bo:.3g} | "
              f"{eq13(bo) if bo > 0 else float('nan'):.1f} | {sum(r['stuck_to_wall'] for r in rs)} | "
              f"{np.mean([r['porosity'] for r in rs]):.3f} | {np.mean([r['fill_height_m'] for r in rs]) * 1e3:.1f} |")

    wet = [r for r in rows if r["w"] > 0]
    result = {}
    if len(wet) >= 4:
        alpha = np.array([r["alpha_deg"] for r in wet])
        for conv in ("printed", "consistent"):
            bo = np.array([r["Bo_" + conv] for r in wet])
            try:
                result[conv] = fit(bo, alpha)
            except RuntimeError as e:
                result[conv] = {"error": str(e)}
        result["runs"] = len(wet)
        result["source"] = [os.path.basename(p) for p in a.csv if os.path.exists(p)]
        with open(os.path.join(a.out, "fit.json"), "w") as f:
            json.dump(result, f, indent=2)
            f.write("\n")
        print("\nFit alpha = a + b Bo^c over", len(wet), "wet runs:")
        for conv in ("printed", "consistent"):
            r = result[conv]
            if "a" in r:
                ci = r["ci95"]
                print(f"- {conv}: a = {r['a']:.2f} [{ci['a'][0]:.2f}, {ci['a'][1]:.2f}], b = {r['b']:.2f} "
                      f"[{ci['b'][0]:.2f}, {ci['b'][1]:.2f}], c = {r['c']:.3f} [{ci['c'][0]:.3f}, {ci['c'][1]:.3f}], "
                      f"rms {r['rms_deg']:.2f} deg")
    else:
        print(f"\nFit: {len(wet)} wet runs, at least 4 needed; fit.json not written.")

    # alpha against w (the paper preset's w sweep: default surface parameters)
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    sweep = [r for r in rows if r["preset"] == "paper" and abs(r["gamma_N_per_m"] - 0.072) < 1e-12
             and r["theta_deg"] == 0 and abs(r["r_min_m"] - 1e-3) < 1e-12 and r["rho_s_kg_per_m3"] == 2500
             and abs(r["g_m_per_s2"] - 9.81) < 1e-9]
    if sweep:
        ws = sorted({r["w"] for r in sweep})
        for s in sorted({r["seed"] for r in sweep}):
            pts = sorted((r["w"] * 100, r["alpha_deg"]) for r in sweep if r["seed"] == s)
            ax.plot(*zip(*pts), "o", ms=4, alpha=0.5, label=f"seed {s}")
        means = np.array([np.mean([r["alpha_deg"] for r in sweep if r["w"] == w]) for w in ws])
        stds = np.array([np.std([r["alpha_deg"] for r in sweep if r["w"] == w], ddof=1)
                         if sum(r["w"] == w for r in sweep) > 1 else 0 for w in ws])
        ax.errorbar(np.array(ws) * 100, means, yerr=stds, fmt="k-", capsize=3, label="mean ± std over seeds")
        wet = sorted({r["w"]: r for r in sweep if r["w"] > 0}.values(), key=lambda r: r["w"])
        if wet:  # Eq. 13 at each run's own Bo (the CSV's, = capillary predict): no assumed Bo(w) law
            for conv, st in (("printed", "--"), ("consistent", ":")):
                ax.plot([r["w"] * 100 for r in wet], [eq13(r["Bo_" + conv]) for r in wet], st, marker=".",
                        color="C3", label=f"Eq. 13 at the runs' Bo {conv}")
        if len(ws) >= 6:
            reg = regimes(np.array(ws), means)
            for b in (reg["break1_w"], reg["break2_w"]):
                ax.axvline(b * 100, color="grey", lw=0.8, ls="-.")
            print(f"\nRegimes (3-segment fit of the seed means): breaks at w = {reg['break1_w'] * 100:g} % and "
                  f"{reg['break2_w'] * 100:g} %, slopes " +
                  ", ".join(f"{s:.2f}" for s in reg["slopes_deg_per_percent"]) + " deg per % water")
    ax.set_xlabel("water content w [%]")
    ax.set_ylabel("repose angle alpha (metric A) [deg]")
    ax.set_title("Paper preset (D = 62 mm, 400 g): alpha against w")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "alpha_vs_w.png"), dpi=110)

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4), sharey=True)
    for ax, conv in zip(axes, ("printed", "consistent")):
        for (k, rs) in g.items():
            if k[2] <= 0:
                continue
            ax.plot([r["Bo_" + conv] for r in rs], [r["alpha_deg"] for r in rs], "o", ms=4, alpha=0.7)
        if wet:
            bmax = max(r["Bo_" + conv] for r in wet)
            x = np.logspace(-2, math.log10(bmax * 1.3), 200)
            ax.plot(x, eq13(x), "--", color="C3", label="Eq. 13 (paper)")
            if conv in result and "a" in result[conv]:
                f = result[conv]
                ax.plot(x, f["a"] + f["b"] * x ** f["c"], "k-", label=f"fit: {f['a']:.1f} + {f['b']:.1f} Bo^{f['c']:.2f}")
        ax.set_xscale("log")
        ax.set_xlabel(f"Bo ({conv} convention)")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    axes[0].set_ylabel("repose angle alpha (metric A) [deg]")
    fig.suptitle("alpha against the Bond number, every wet run (one colour per configuration)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "alpha_vs_bo.png"), dpi=110)


if __name__ == "__main__":
    main()
