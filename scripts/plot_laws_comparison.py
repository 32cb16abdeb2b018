#!/usr/bin/python3
"""Figures and the Markdown page of the laws-vs-exact-meniscus comparison.

Usage:
  scripts/plot_laws_comparison.py --data DIR --bench BENCH.json --laws-json LAWS.json
                                  [--figures docs/figures] [--page docs/laws-comparison.md]
                                  [--command CMD] [--commit SHA]

DIR holds the CSV files written by examples/laws_comparison (laws.csv, grid.csv, rupture.csv,
run.csv); BENCH.json is a capillary_bench JSON run (bench/run.sh) with force/<law>/double and
force/<law>/batch; LAWS.json is the output of `capillary laws`, the list of registered laws:
their order and names come from it, and a registered law without a column in laws.csv is an
error (it would otherwise drop out of the comparison silently). Writes docs/figures/laws-*.png and the page. Needs Debian's numpy and
matplotlib (/usr/bin/python3). scripts/laws_comparison.sh runs the whole chain.
"""

import argparse
import csv
import datetime
import json
import math
import pathlib
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import SymLogNorm  # noqa: E402

GEOMETRIES = [("spheres_1", "spheres, r2/r1 = 1"), ("spheres_1.25", "spheres, r2/r1 = 1.25"),
              ("plate", "sphere-plate")]
# Short plot labels of the parameter variants examples/laws_comparison.cpp compares (CSV
# column -> label); every other column is labelled by its name. The laws themselves come from
# `capillary laws` (--laws-json). *_printed columns differ from their harmonic twins only at the
# plate: see the wall-reading section.
VARIANT_LABELS = {
    "toroidal": "toroidal (λ=0)",
    "toroidal_lambda0.1": "toroidal λ=0.1 (paper model)",
    "mikami": "mikami (ln, as printed)",
    "mikami_log10": "mikami (log10 reading)",
}
BENCH_NAME = {}  # CSV column -> law name (force/<law>/... in the benchmark), from laws.csv
COLORS = {}  # CSV column -> colour, assigned in law order (set_styles)
MARKERS = {}
_MARKER_CYCLE = ["o", "x", "s", "^", "v", "D", "P", "*", "h", "<", ">", "p", "X", "d"]


def registered_laws(path):
    """Names of the laws of `capillary laws` (JSON), in registration order."""
    with open(path) as f:
        return [law["name"] for law in json.load(f)["laws"]]


def set_styles(laws_csv, registered):
    """Colour and marker per column: one tab20 pair per registered law (dark for its first
    column, light for a parameter variant), one marker per law."""
    cmap = plt.get_cmap("tab20")
    for i, name in enumerate(registered):
        cols = [r["column"] for r in laws_csv if r["law"] == name]
        for k, col in enumerate(cols):
            COLORS[col] = cmap((2 * i + min(k, 1)) % 20)
            MARKERS[col] = _MARKER_CYCLE[i % len(_MARKER_CYCLE)]
    for r in laws_csv:
        BENCH_NAME[r["column"]] = r["law"]


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def fnum(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return math.nan


class Grid:
    """grid.csv as numpy columns."""

    def __init__(self, rows, columns):
        self.geometry = np.array([r["geometry"] for r in rows])
        self.status = np.array([r["status"] for r in rows])
        for key in ("theta_deg", "vstar", "frac", "gap", "rupture_exact", "force_exact",
                    "force_exact_contact_line", "ms"):
            setattr(self, key, np.array([fnum(r[key]) for r in rows]))
        self.F = {c: np.array([fnum(r.get(c)) for r in rows]) for c in columns}
        self.max_gap = {k[len("max_gap_"):]: np.array([fnum(r[k]) for r in rows])
                        for k in (rows[0].keys() if rows else []) if k.startswith("max_gap_")}
        self.ok = (self.status == "success") & np.isfinite(self.force_exact) & (self.force_exact > 0)

    def err(self, col):
        e = (self.F[col] - self.force_exact) / self.force_exact
        e[~self.ok] = np.nan
        return e


def stats(e, mask=None):
    e = e if mask is None else e[mask]
    e = e[np.isfinite(e)]
    if e.size == 0:
        return {"n": 0, "rms": math.nan, "max": math.nan, "bias": math.nan}
    return {"n": int(e.size), "rms": float(np.sqrt(np.mean(e * e))), "max": float(np.max(np.abs(e))),
            "bias": float(np.mean(e))}


def pct(x, digits=1):
    if not np.isfinite(x):
        return "–"
    if abs(x) >= 10:
        return f"{100 * x:.0f} %"
    return f"{100 * x:.{digits}f} %"


def load_bench(path):
    """Median ns per pair of force/<law>/<policy>, and the JSON context."""
    with open(path) as f:
        data = json.load(f)
    out, single = {}, {}
    for b in data.get("benchmarks", []):
        name = b.get("run_name", b["name"])
        m = re.fullmatch(r"force/([^/]+)/([^/]+)", name)
        if not m or "items_per_second" not in b:
            continue
        key = (m.group(1), m.group(2))
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") == "median":
            out[key] = 1e9 / b["items_per_second"]
        elif b.get("run_type") == "iteration":
            single.setdefault(key, 1e9 / b["items_per_second"])
    for k, v in single.items():
        out.setdefault(k, v)
    return out, data.get("context", {})


def bench_ns(bench, col, policy):
    return bench.get((BENCH_NAME.get(col, col), policy), math.nan)


# ---- figures -------------------------------------------------------------------------------

def fig_accuracy_cost(path, summary, bench, labels):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6))
    for ax, key, title in ((axes[0], "rms", "RMS relative force error"), (axes[1], "max", "max |relative force error|")):
        for col, label in labels:
            x = bench_ns(bench, col, "double")
            xb = bench_ns(bench, col, "batch")
            y = summary[col][key]
            if not (np.isfinite(x) and np.isfinite(y)):
                continue
            c, mk = COLORS.get(col, "k"), MARKERS.get(col, "o")
            filled = "none" if col in ("toroidal_lambda0.1", "mikami_log10") else c
            ax.plot([x], [y], mk, color=c, mfc=filled, ms=9, label=label)
            ax.annotate(label, (x, y), xytext=(6, 3), textcoords="offset points", fontsize=6, color=c)
            if np.isfinite(xb):
                ax.plot([xb], [y], mk, color=c, mfc="none", ms=6, alpha=0.6)
                ax.plot([xb, x], [y, y], "-", color=c, lw=0.8, alpha=0.5)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("ns per pair (capillary_bench; big marker: double, small: batch<8>)")
        ax.set_ylabel(title)
        ax.set_title(title + " over the whole grid")
        ax.grid(True, which="both", alpha=0.3)
    axes[1].legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def fig_force_gap(path, g, labels, panels):
    fig, axes = plt.subplots(len(panels), len(panels[0]), figsize=(3.3 * len(panels[0]), 2.7 * len(panels)),
                             squeeze=False)
    for i, row in enumerate(panels):
        for j, (geo, vstar, theta) in enumerate(row):
            ax = axes[i][j]
            m = (g.geometry == geo) & np.isclose(g.vstar, vstar, rtol=1e-6) & (g.theta_deg == theta)
            order = np.argsort(g.frac[m])
            f = g.frac[m][order]
            ok = g.ok[m][order]
            ax.plot(f[ok], g.force_exact[m][order][ok], "-", color="0.55", lw=5, zorder=0,
                    label="exact (Young–Laplace)")
            for col, label in labels:
                ax.plot(f, g.F[col][m][order], color=COLORS.get(col, "k"), lw=1.1,
                        ls="--" if col in ("toroidal_lambda0.1", "mikami_log10", "toroidal_printed") else "-",
                        label=label)
            top = np.nanmax(g.force_exact[m]) if np.any(ok) else 1
            ax.set_ylim(0, 1.35 * top)
            ax.set_xlim(0, 1)
            ax.set_title(f"{dict(GEOMETRIES)[geo]}, V*={vstar:g}, θ={theta:g}°", fontsize=8)
            ax.tick_params(labelsize=7)
            if i == len(panels) - 1:
                ax.set_xlabel("gap / exact rupture distance", fontsize=8)
            if j == 0:
                ax.set_ylabel("F / (γ r1)", fontsize=8)
    handles, lab = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, lab, loc="lower center", ncol=4, fontsize=7)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    fig.savefig(path, dpi=80)
    plt.close(fig)


def fig_error_maps(path, g, labels, columns):
    """Rows: laws; columns: (geometry, theta). Colour: signed relative error over (V*, gap/rupture)."""
    nr, nc = len(labels), len(columns)
    fig, axes = plt.subplots(nr, nc, figsize=(2.3 * nc + 1.2, 1.55 * nr + 0.6), squeeze=False, sharex=True,
                             sharey=True)
    norm = SymLogNorm(linthresh=0.01, vmin=-1, vmax=1, base=10)
    cmap = plt.get_cmap("RdBu_r").copy()
    cmap.set_bad("0.8")  # grey: no exact solution (or case not computed)
    vstars = np.unique(g.vstar[np.isfinite(g.vstar)])
    fracs = np.unique(g.frac[np.isfinite(g.frac)])
    lv = np.log10(vstars)
    dv = np.diff(lv).mean() if lv.size > 1 else 1
    vedges = 10 ** np.concatenate([[lv[0] - dv / 2], (lv[1:] + lv[:-1]) / 2, [lv[-1] + dv / 2]])
    fedges = np.concatenate([[fracs[0]], (fracs[1:] + fracs[:-1]) / 2, [1.0]])
    mesh = None
    for i, (col, label) in enumerate(labels):
        e_all = g.err(col)
        for j, (geo, theta) in enumerate(columns):
            ax = axes[i][j]
            Z = np.full((fracs.size, vstars.size), np.nan)
            m = (g.geometry == geo) & (g.theta_deg == theta)
            for k in np.nonzero(m)[0]:
                a = np.searchsorted(fracs, g.frac[k])
                b = np.argmin(np.abs(np.log10(vstars) - np.log10(g.vstar[k])))
                Z[a, b] = e_all[k]
            mesh = ax.pcolormesh(vedges, fedges, np.ma.masked_invalid(np.clip(Z, -1, 1)), cmap=cmap, norm=norm,
                                 shading="flat")
            if col in g.max_gap:  # the law's own gap limit, as a fraction of the exact rupture
                mg = np.full(vstars.size, np.nan)
                for k in np.nonzero(m)[0]:
                    b = np.argmin(np.abs(np.log10(vstars) - np.log10(g.vstar[k])))
                    mg[b] = g.max_gap[col][k] / g.rupture_exact[k]
                ax.plot(vstars, np.minimum(mg, 1), "k:", lw=1)
            ax.set_xscale("log")
            ax.tick_params(labelsize=6)
            if i == 0:
                ax.set_title(f"{dict(GEOMETRIES)[geo]}, θ={theta:g}°", fontsize=7)
            if j == 0:
                ax.set_ylabel(label + "\ngap/rupture", fontsize=6)
            if i == nr - 1:
                ax.set_xlabel("V*", fontsize=7)
    fig.subplots_adjust(left=0.1, right=0.86, top=0.96, bottom=0.05, wspace=0.08, hspace=0.12)
    cb = fig.colorbar(mesh, ax=axes, shrink=0.5, pad=0.02)
    cb.set_label("(F_law − F_exact) / F_exact  (clipped to ±100 %)", fontsize=7)
    cb.ax.tick_params(labelsize=6)
    fig.savefig(path, dpi=72)
    plt.close(fig)


def fig_rupture(path, rup, crits):
    fig, axes = plt.subplots(1, len(GEOMETRIES), figsize=(12, 3.8), sharey=True)
    thetas = sorted({fnum(r["theta_deg"]) for r in rup})
    cmap = plt.get_cmap("viridis")
    styles = {"lian": "-", "willett": "--", "mikami": ":"}
    for ax, (geo, title) in zip(axes, GEOMETRIES):
        for it, th in enumerate(thetas):
            rows = sorted([r for r in rup if r["geometry"] == geo and fnum(r["theta_deg"]) == th
                           and r["status"] == "success"], key=lambda r: fnum(r["vstar"]))
            if not rows:
                continue
            v = np.array([fnum(r["vstar"]) for r in rows])
            h = np.array([fnum(r["rupture_exact"]) for r in rows])
            for c in crits:
                d = np.array([fnum(r[c]) for r in rows])
                ax.plot(v, d / h - 1, styles.get(c, "-."), color=cmap(0.85 * it / max(1, len(thetas) - 1)), lw=1.2,
                        label=f"{c}, θ={th:g}°" if geo == GEOMETRIES[0][0] else None)
        ax.axhline(0, color="k", lw=0.8)
        ax.set_xscale("log")
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("V*")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("criterion / exact rupture distance − 1")
    fig.legend(loc="center right", fontsize=6, ncol=1)
    fig.tight_layout(rect=(0, 0, 0.9, 1))
    fig.savefig(path, dpi=85)
    plt.close(fig)


# ---- page ----------------------------------------------------------------------------------

def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", required=True, nargs="+",
                    help="output dir(s) of laws_comparison; several are merged (first occurrence of a case wins)")
    ap.add_argument("--bench", required=True)
    ap.add_argument("--laws-json", required=True, help="output of `capillary laws` (the registered laws)")
    ap.add_argument("--figures", default="docs/figures")
    ap.add_argument("--page", default="docs/laws-comparison.md")
    ap.add_argument("--command", default="scripts/laws_comparison.sh")
    ap.add_argument("--commit", default="unknown")
    ap.add_argument("--complete-only", action="store_true",
                    help="drop contact angles whose (geometry, V*) cases are not all computed (interrupted runs)")
    ap.add_argument("--note", default="", help="a paragraph printed under the command (e.g. how this run was split)")
    args = ap.parse_args()

    dirs = [pathlib.Path(d) for d in args.data]
    figs = pathlib.Path(args.figures)
    figs.mkdir(parents=True, exist_ok=True)
    page = pathlib.Path(args.page)
    laws = read_csv(dirs[0] / "laws.csv")
    registered = registered_laws(args.laws_json)
    missing = [n for n in registered if n not in {r["law"] for r in laws}]
    if missing:
        raise SystemExit(f"plot_laws_comparison: registered law(s) {missing} have no column in "
                         f"{dirs[0] / 'laws.csv'}: rerun examples/laws_comparison")
    rank = {n: i for i, n in enumerate(registered)}
    laws = sorted((r for r in laws if r["law"] in rank), key=lambda r: rank[r["law"]])  # stable within a law
    set_styles(laws, registered)
    columns = [r["column"] for r in laws]
    law_info = {r["column"]: r for r in laws}
    grid_rows, rup, seen_g, seen_r, runs = [], [], set(), set(), []
    for d in dirs:
        for r in read_csv(d / "grid.csv"):
            key = (r["geometry"], r["theta_deg"], r["vstar"], r["frac"])
            if key not in seen_g:
                seen_g.add(key)
                grid_rows.append(r)
        for r in read_csv(d / "rupture.csv"):
            key = (r["geometry"], r["theta_deg"], r["vstar"])
            if key not in seen_r:
                seen_r.add(key)
                rup.append(r)
        runs.append({r["key"]: r["value"] for r in read_csv(d / "run.csv")} if (d / "run.csv").exists() else {})
    dropped = []
    if args.complete_only and rup:
        n_case = len({r["geometry"] for r in rup}) * len({r["vstar"] for r in rup})
        count = {}
        for r in rup:
            count[r["theta_deg"]] = count.get(r["theta_deg"], 0) + 1
        keep = {t for t, n in count.items() if n >= n_case}
        dropped = sorted((fnum(t), n) for t, n in count.items() if t not in keep)
        rup = [r for r in rup if r["theta_deg"] in keep]
        grid_rows = [r for r in grid_rows if r["theta_deg"] in keep]
    g = Grid(grid_rows, columns)
    bench, bctx = load_bench(args.bench)
    crits = [k for k in rup[0].keys() if k not in ("geometry", "wall", "ratio", "theta_deg", "vstar", "volume",
                                                   "status", "message", "rupture_exact", "ms", "integrations")]

    main_labels = [(c, VARIANT_LABELS.get(c, c)) for c in columns if not c.endswith("_printed")]
    errors = {c: g.err(c) for c in columns}
    summary = {c: stats(errors[c]) for c in columns}
    by_geo = {(c, geo): stats(errors[c], g.geometry == geo) for c in columns for geo, _ in GEOMETRIES}

    rel = lambda p: pathlib.Path("figures") / p  # noqa: E731  (page-relative)
    f_cost, f_gap, f_maps, f_rup = "laws-accuracy-cost.png", "laws-force-gap.png", "laws-error-maps.png", "laws-rupture.png"
    fig_accuracy_cost(figs / f_cost, summary, bench, main_labels)
    vst = sorted(set(np.round(np.log10(g.vstar[np.isfinite(g.vstar)]), 6)))
    want = [v for v in (-3, -2, -1) if v in vst] or vst[-3:]
    panels = [[(geo, 10 ** v, th) for v in want] for geo in ("spheres_1", "plate") for th in (0, 40)]
    fig_force_gap(figs / f_gap, g, main_labels + [("toroidal_printed", "toroidal (λ=0, printed wall)")], panels)
    thetas_present = sorted(set(g.theta_deg[np.isfinite(g.theta_deg)]))
    th_hi = 40 if 40 in thetas_present else thetas_present[-1]
    map_cols = [("spheres_1", 0), ("spheres_1", th_hi), ("spheres_1.25", 20 if 20 in thetas_present else 0),
                ("plate", 0), ("plate", th_hi)]
    fig_error_maps(figs / f_maps, g, main_labels, map_cols)
    fig_rupture(figs / f_rup, rup, crits)

    n_pts = int(g.ok.sum())
    n_fail = int((~g.ok).sum())
    vmin, vmax = np.nanmin(g.vstar), np.nanmax(g.vstar)
    fr = sorted(set(g.frac[np.isfinite(g.frac)]))
    L = []
    w = L.append
    w("# Accuracy and cost of every capillary law against the exact meniscus")
    w("")
    w("<!-- Generated by scripts/plot_laws_comparison.py from the output of examples/laws_comparison."
      " Do not edit by hand: rerun the driver below. -->")
    w("")
    w(f"Generated {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC from commit `{args.commit}` by")
    w("")
    w(f"    {args.command}")
    w("")
    if args.note:
        w(args.note)
        w("")
    w("The reference is the exact axisymmetric Young–Laplace bridge of `capillary::meniscus` (gravity "
      "neglected, stable branch; see `include/capillary/meniscus/young_laplace.hpp`), solved directly at every "
      "grid point — not the table kernel.")
    w("")
    w("## Grid")
    w("")
    w("All quantities are dimensionless (r1 = 1, γ = 1, the same contact angle θ on both solids):")
    w("")
    w("- **geometry**: equal spheres (r2/r1 = 1), unequal spheres (r2/r1 = 1.25), sphere–plate;")
    w(f"- **V\\* = V/R³** log-spaced in [{vmin:g}, {vmax:g}], {len(vst)} values, with R = 2 r1 r2/(r1 + r2) (the laws' "
      "Derjaguin radius) for spheres and R = r1 (the particle radius) for the plate (the laws themselves use "
      "R = 2 r1 at a wall, so their own V/R³ there is 8 times smaller);")
    w(f"- **θ** ∈ {{{', '.join(f'{t:g}' for t in thetas_present)}}} deg;")
    w(f"- **gap** h = f · h_rup, h_rup the exact rupture distance of that (geometry, V\\*, θ), f ∈ "
      f"{{{', '.join(f'{x:g}' for x in fr)}}}.")
    w("")
    n_geo_v = len(GEOMETRIES) * len(vst)
    cover = [(t, sum(1 for r in rup if fnum(r["theta_deg"]) == t)) for t in thetas_present]
    if dropped:
        w("**Partial run.** Only contact angles with every (geometry, V\\*) case computed are used; dropped: " +
          ", ".join(f"θ={t:g}° ({n} of {n_geo_v} cases done)" for t, n in dropped) + ".")
        w("")
    if any(n < n_geo_v for _, n in cover):
        w("**Partial run.** The exact-solution run did not finish every (geometry, V\\*, θ) case; the statistics "
          "cover these cases only (completed of " + str(n_geo_v) + " per θ): " +
          ", ".join(f"θ={t:g}°: {n}" for t, n in cover) + ".")
        w("")
    w(f"{n_pts} grid points with an exact solution; {n_fail} point(s) where the exact solver did not return "
      "success are left out of every statistic (listed at the end). Relative error e = (F_law − F_exact)/F_exact "
      "of the force each law returns \"as if the bridge exists\"; RMS and max |e| are plain means/maxima over the "
      "grid points (the f-grid is denser near contact, so small gaps weigh a little more).")
    w("")
    w("Minimum gap: the exact bridge has none, so `toroidal` is compared with λ = 0 (Eq. 4 disabled; then it is "
      "the same formula as `lambert`), and separately with its default λ = 0.1 (the paper's model), which replaces "
      "the force below h = 0.1 R by its value at 0.1 R. No other law has a minimum gap.")
    w("")
    w("## Summary")
    w("")
    w(f"![accuracy vs cost]({rel(f_cost)})")
    w("")
    w("| law | RMS e (all) | max \\|e\\| (all) | RMS e spheres 1 | RMS e spheres 1.25 | RMS e plate | "
      "bias (mean e) | ns/pair double | ns/pair batch<8> |")
    w("|---|---|---|---|---|---|---|---|---|")
    for c, lab in main_labels:
        s = summary[c]
        w(f"| {lab} | {pct(s['rms'])} | {pct(s['max'])} | {pct(by_geo[(c, 'spheres_1')]['rms'])} | "
          f"{pct(by_geo[(c, 'spheres_1.25')]['rms'])} | {pct(by_geo[(c, 'plate')]['rms'])} | {pct(s['bias'])} | "
          f"{bench_ns(bench, c, 'double'):.1f} | {bench_ns(bench, c, 'batch'):.2f} |")
    w("")
    w("Costs: median over repetitions of `force/<law>/double` and `force/<law>/batch` of `capillary_bench` "
      f"(variant `{bctx.get('variant', '?')}`, flags `{bctx.get('flags', '?')}`, {bctx.get('num_cpus', '?')} CPUs, "
      f"load average at start {', '.join(f'{x:.1f}' for x in bctx.get('load_avg', []))}; the machine was shared, so "
      "compare ratios rather than absolute figures; the JSON's `library_build_type` is that of Debian's Google "
      "Benchmark library, not of the kernels). The benchmark workload uses λ = 0.1 and θ = 20°; the λ = 0 and "
      "log10 variants run the same instructions as their defaults, so they are plotted at the same cost. Error "
      "bars are not shown: the errors are deterministic.")
    w("")
    # findings, each with its numbers from this run
    w("### Findings")
    w("")
    best = min(main_labels, key=lambda t: summary[t[0]]["rms"])
    w(f"- Most accurate over the grid: **{best[1]}** (RMS {pct(summary[best[0]]['rms'])}, max "
      f"{pct(summary[best[0]]['max'])}).")
    if "toroidal" in columns and "lambert" in columns:
        d = np.nanmax(np.abs(g.F["toroidal"] - g.F["lambert"]) / np.abs(g.force_exact))
        w(f"- `lambert` is `toroidal` with λ = 0 and the harmonic wall reading: largest difference on the grid "
          f"{d:.1e} of F_exact.")
    if "toroidal_lambda0.1" in columns:
        Rm = np.where(g.geometry == "plate", 2.0, np.where(g.geometry == "spheres_1.25", 2 * 1.25 / 2.25, 1.0))
        active = g.ok & (g.gap < 0.1 * Rm)
        capped = g.ok & (g.rupture_exact <= 0.1 * Rm)
        s_act = stats(errors["toroidal_lambda0.1"], active)
        w(f"- The paper's minimum gap h_min = 0.1 R is active at {100 * active.sum() / max(1, g.ok.sum()):.0f} % of the "
          f"grid points (RMS error there {pct(s_act['rms'])}); at {100 * capped.sum() / max(1, g.ok.sum()):.0f} % of them "
          "the whole bridge up to the exact rupture lies below h_min, so the λ = 0.1 model returns one constant "
          "force (its value at h = 0.1 R) over the bridge's whole life (small V\*: the rupture distance ≈ V^(1/3) is below 0.1 R "
          "for V\* ≲ 1e-3). With λ = 0 the same formula has RMS "
          f"{pct(summary['toroidal']['rms'])}.")
    if "mikami" in columns and "mikami_log10" in columns:
        reg = (g.vstar <= 1.01e-3) & (g.theta_deg >= 30)
        s1, s2 = stats(errors["mikami"], reg), stats(errors["mikami_log10"], reg)
        s3 = stats(errors["mikami"], ~reg)
        w(f"- Mikami as printed (ln) at small V\* and large θ (V\* ≤ 1e-3, θ ≥ 30°): RMS {pct(s1['rms'])}, max "
          f"{pct(s1['max'])} (elsewhere RMS {pct(s3['rms'])}); the log10 reading there: RMS {pct(s2['rms'])}, max "
          f"{pct(s2['max'])}.")
    if "soulie" in columns and "mikami_log10" in columns:
        eq = g.geometry != "spheres_1.25"
        d = np.nanmax(np.abs(g.F["soulie"] - g.F["mikami_log10"])[eq] / np.abs(g.force_exact[eq]))
        w(f"- `soulie` and `mikami` with `log_base::decimal` (Soulié's conversion of Mikami's fit) differ by at "
          f"most {100 * d:.1f} % of F_exact for equal spheres and at the plate (their printed coefficients are "
          "rounded differently); RMS errors "
          f"{pct(summary['soulie']['rms'])} and {pct(summary['mikami_log10']['rms'])}.")
    if "weigert" in columns:
        near = g.frac <= 0.05
        far = stats(errors['weigert'], g.frac >= 0.5)
        w(f"- Weigert: RMS {pct(stats(errors['weigert'], near)['rms'])} for gap ≤ 0.05 h_rup but "
          f"{pct(far['rms'])} for gap ≥ 0.5 h_rup (mean error there {pct(far['bias'])}: its force decays "
          f"{'too slowly' if far['bias'] > 0 else 'too fast'} with the gap; see the error maps).")
    if "rabinovich" in columns:
        big = (g.vstar >= 0.03) & (g.theta_deg >= 30)
        w(f"- Rabinovich (with the sin α sin(θ+α) contact-line term) at V\* ≥ 0.03, θ ≥ 30°: RMS "
          f"{pct(stats(errors['rabinovich'], big)['rms'])} (elsewhere {pct(stats(errors['rabinovich'], ~big)['rms'])}); "
          "large half-filling angles are outside its small-α derivation.")
    if "willett_numeric" in columns:
        pl = g.geometry == "plate"
        w(f"- Willett's numeric fit: RMS {pct(stats(errors['willett_numeric'], ~pl)['rms'])} between spheres, "
          f"{pct(stats(errors['willett_numeric'], pl)['rms'])} at the plate (evaluated as the r2 → ∞ limit, "
          "R = 2 r1); RMS "
          f"{pct(stats(errors['willett_numeric'], g.frac >= 0.9)['rms'])} for gap ≥ 0.9 h_rup.")
    w("")
    w("## Force against gap")
    w("")
    w(f"![force vs gap]({rel(f_gap)})")
    w("")
    w("Thick grey: exact. The x axis is the gap as a fraction of the exact rupture distance (a law's force beyond its "
      "own rupture criterion is still plotted: rupture is decided separately).")
    w("")
    w("## Error maps")
    w("")
    w(f"![error maps]({rel(f_maps)})")
    w("")
    w("Signed relative error over (V\\*, gap/rupture), red = law too strong, blue = too weak, symmetric-log colour "
      "scale (white within ±1 %, saturated at ±100 %); grey cells have no exact solution. Dotted line (Weigert): its `max_gap` (the Lian rupture "
      "distance) as a fraction of the exact rupture distance; above it the published construction is outside its "
      "range.")
    w("")
    # per theta and per V* tables
    w("### RMS error by contact angle (all geometries)")
    w("")
    w("| law | " + " | ".join(f"θ={t:g}°" for t in thetas_present) + " |")
    w("|---|" + "---|" * len(thetas_present))
    for c, lab in main_labels:
        w(f"| {lab} | " + " | ".join(pct(stats(errors[c], g.theta_deg == t)["rms"]) for t in thetas_present) + " |")
    w("")
    w("### RMS error by V\\* (all geometries)")
    w("")
    w("| law | " + " | ".join(f"{10 ** v:.2g}" for v in vst) + " |")
    w("|---|" + "---|" * len(vst))
    for c, lab in main_labels:
        w(f"| {lab} | " + " | ".join(pct(stats(errors[c], np.isclose(np.log10(g.vstar), v, atol=1e-6))["rms"])
                                      for v in vst) + " |")
    w("")
    w("### RMS error by gap fraction (all geometries)")
    w("")
    fsel = [x for x in fr if x in (0, 0.05, 0.25, 0.5, 0.75, 0.9, 0.99)] or fr
    w("| law | " + " | ".join(f"f={x:g}" for x in fsel) + " |")
    w("|---|" + "---|" * len(fsel))
    for c, lab in main_labels:
        w(f"| {lab} | " + " | ".join(pct(stats(errors[c], g.frac == x)["rms"]) for x in fsel) + " |")
    w("")

    # worst points
    w("### Where each law is worst")
    w("")
    w("| law | max \\|e\\| | at geometry | V\\* | θ | gap/rupture | F_law / F_exact |")
    w("|---|---|---|---|---|---|---|")
    for c, lab in main_labels:
        e = errors[c]
        if not np.any(np.isfinite(e)):
            continue
        k = int(np.nanargmax(np.abs(e)))
        w(f"| {lab} | {pct(abs(e[k]))} | {g.geometry[k]} | {g.vstar[k]:.3g} | {g.theta_deg[k]:g}° | {g.frac[k]:g} | "
          f"{g.F[c][k] / g.force_exact[k]:.3f} |")
    w("")

    # weigert max_gap
    for c in g.max_gap:
        if c not in columns:
            continue
        inside = g.gap <= g.max_gap[c] * (1 + 1e-12)
        s_in, s_out = stats(errors[c], inside), stats(errors[c], ~inside)
        neg = int(np.sum((g.F[c] <= 0) & g.ok))
        w(f"**{c} beyond its `max_gap`.** {c} declares `max_gap` (= Lian's rupture distance). On the "
          f"{s_in['n']} grid points with gap ≤ max_gap: RMS {pct(s_in['rms'])}, max {pct(s_in['max'])}; on the "
          f"{s_out['n']} points beyond it (where the exact bridge still exists): RMS {pct(s_out['rms'])}, max "
          f"{pct(s_out['max'])}; the law returns F ≤ 0 at {neg} points. The summary above includes both.")
        w("")

    # validity
    w("### Each law's stated validity")
    w("")
    w("| law | parameters | validity as the law states it |")
    w("|---|---|---|")
    for c, lab in main_labels + [("toroidal_printed", "toroidal (printed wall)")]:
        if c in law_info:
            w(f"| {lab} | {law_info[c]['params']} | {law_info[c]['validity']} |")
    w("")
    w("Outside the laws' own stated validity on this grid: Mikami's and Weigert's fits are for equal spheres "
      "(the r2/r1 = 1.25 and plate points use their Derjaguin-radius extension, R = 2 r1 at the plate); at the "
      "plate every law evaluates V/(2 r1)³ = V\\*/8, so plate points with V\\* < 8e-4 are below the V/R³ ≥ 1e-4 "
      "end of Soulié's and Mikami's ranges; Rabinovich's closed form assumes a small half-filling angle (large "
      "V\\* and θ are outside it); Weigert beyond `max_gap` is outside its construction. Errors in those regions "
      "are included in the statistics above, not hidden; the tables by V\\* and θ separate them.")
    w("")

    # rupture
    w("## Rupture distance")
    w("")
    w(f"![rupture]({rel(f_rup)})")
    w("")
    w("Relative error (criterion − exact)/exact of the rupture distance, per geometry, over the same V\\* and θ "
      "values (one exact rupture search each):")
    w("")
    w("| criterion | " + " | ".join(f"{t} RMS / max / bias" for _, t in GEOMETRIES) + " |")
    w("|---|" + "---|" * len(GEOMETRIES))
    for c in crits:
        cells = []
        for geo, _ in GEOMETRIES:
            rows = [r for r in rup if r["geometry"] == geo and r["status"] == "success"]
            e = np.array([fnum(r[c]) / fnum(r["rupture_exact"]) - 1 for r in rows])
            s = stats(e)
            cells.append(f"{pct(s['rms'])} / {pct(s['max'])} / {pct(s['bias'])}")
        w(f"| {c} | " + " | ".join(cells) + " |")
    w("")
    rows_ok = [r for r in rup if r["status"] == "success"]
    if rows_ok:
        worst = {}
        for c in crits:
            e = [(abs(fnum(r[c]) / fnum(r["rupture_exact"]) - 1), r) for r in rows_ok]
            worst[c] = max(e, key=lambda t: t[0])
        w("Worst case per criterion: " + "; ".join(
            f"{c} {pct(v)} at {r['geometry']}, V\\*={fnum(r['vstar']):.3g}, θ={fnum(r['theta_deg']):g}°"
            for c, (v, r) in worst.items()) + ".")
        w("")

    # wall reading
    w("## Particle–wall reading of Eq. 3 (theory.md E5)")
    w("")
    plate = g.geometry == "plate"
    wr = [("toroidal", "harmonic (R = 2 r1 throughout)"), ("toroidal_printed", "printed (4π r1 γ cos θ prefactor, R = r1 in the root)"),
          ("toroidal_lambda0.1", "harmonic, λ = 0.1"), ("toroidal_lambda0.1_printed", "printed, λ = 0.1")]
    w("| toroidal reading | RMS e (plate) | max \\|e\\| (plate) | bias (plate) | RMS e, gap/rupture ≤ 0.5 |")
    w("|---|---|---|---|---|")
    wstats = {}
    for c, lab in wr:
        if c not in columns:
            continue
        s = stats(errors[c], plate)
        wstats[c] = s
        s_half = stats(errors[c], plate & (g.frac <= 0.5))
        w(f"| {lab} | {pct(s['rms'])} | {pct(s['max'])} | {pct(s['bias'])} | {pct(s_half['rms'])} |")
    w("")
    if "toroidal" in wstats and "toroidal_printed" in wstats:
        h, p = wstats["toroidal"], wstats["toroidal_printed"]
        better = "harmonic" if h["rms"] < p["rms"] else "printed"
        ratio = max(h["rms"], p["rms"]) / min(h["rms"], p["rms"])
        w(f"Over the {h['n']} sphere–plate grid points the exact solution supports the **{better}** reading: RMS "
          f"error {pct(min(h['rms'], p['rms']))} against {pct(max(h['rms'], p['rms']))} ({ratio:.1f}× smaller), max "
          f"{pct(h['max'] if better == 'harmonic' else p['max'])} against "
          f"{pct(p['max'] if better == 'harmonic' else h['max'])}. At contact both readings give the same "
          "4π r1 γ cos θ; they differ in how fast the force falls with the gap (the printed reading's R = r1 inside "
          "the root doubles 2V/(πR) relative to R = 2 r1, so its force falls more slowly with the gap).")
        w("")

    # exact solver
    w("## The exact reference: failures and cost")
    w("")
    rms_ = np.array([fnum(r["ms"]) for r in rup])
    rup_ok = np.array([r["status"] == "success" for r in rup])
    th0 = np.array([fnum(r["theta_deg"]) == 0 for r in rup], dtype=bool)
    med = lambda a: np.median(a) if a.size else np.nan  # noqa: E731
    w(f"{len(rup)} rupture searches ({int((~rup_ok).sum())} failed), {g.ok.size} direct solves "
      f"({int((~g.ok).sum())} not `success`). Rupture search: median {med(rms_):.1f} ms, max "
      f"{np.max(rms_):.1f} ms; θ = 0 median {med(rms_[th0]):.1f} ms, θ > 0 median {med(rms_[~th0]):.1f} ms "
      "(wall time per call, on a machine shared with other jobs).")
    for d, run in zip(dirs, runs):
        if run:
            w(f"Invocation `{d.name}`: {run.get('tasks')} cases on {run.get('jobs')} threads, "
              f"{float(run.get('wall_seconds', 'nan')):.0f} s wall.")
        else:
            w(f"Invocation `{d.name}`: stopped before the end (no run.csv); its finished cases are used.")
    w("")
    ok_ms = g.ms[g.ok]
    if ok_ms.size:
        w(f"Direct solves that succeeded: median {np.median(ok_ms):.2f} ms, 90th percentile "
          f"{np.percentile(ok_ms, 90):.2f} ms; solves near rupture (f ≥ 0.9) median "
          f"{np.median(g.ms[g.ok & (g.frac >= 0.9)]):.2f} ms.")
        w("")
    cl = np.abs(g.force_exact_contact_line / g.force_exact - 1)[g.ok]
    if cl.size:
        w(f"Consistency of the reference: the force at the neck and at the contact line agree to {np.max(cl):.1e} "
          "relative (max over the grid).")
        w("")
    bad = [(g.geometry[k], g.vstar[k], g.theta_deg[k], g.frac[k], g.status[k]) for k in np.nonzero(~g.ok)[0]]
    rbad = [r for r in rup if r["status"] != "success"]
    if bad or rbad:
        w("Points without an exact solution (left out):")
        w("")
        for geo, v, t, f, st in bad:
            w(f"- {geo}, V\\*={v:.3g}, θ={t:g}°, gap/rupture={f:g}: `{st}`")
        for r in rbad:
            w(f"- rupture search {r['geometry']}, V\\*={fnum(r['vstar']):.3g}, θ={fnum(r['theta_deg']):g}°: "
              f"`{r['status']}` {r['message']}")
        w("")
    page.write_text("\n".join(L) + "\n")
    print(f"plot_laws_comparison: wrote {page} and {figs}/laws-*.png")


if __name__ == "__main__":
    main()
