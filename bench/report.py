#!/usr/bin/python3
"""Turn capillary_bench JSON output into the Markdown tables of docs/performance.md.

Usage: bench/report.py [--write docs/performance.md] [--command CMD] RESULT.json [...]

One JSON per build variant (portable, avx2, native), as bench/run.sh writes them, all from one
machine. Figures are the medians over the repetitions of items_per_second (pairs evaluated per
second, CPU time), shown as time per pair; ratios are ratios of time per pair taken from the
same run. The output is one block per machine kind (the context's machine_kind, e.g. "x86-64
AVX2"): with --write, only the block of this machine kind between its markers is replaced (or
added after the last block), so the other machine kinds' tables and the other sections of the
file (e.g. "## Exact meniscus", "## DEM") are kept. Standard library only.
"""

import argparse
import json
import math
import pathlib
import re
import sys

BEGIN = "<!-- laws-bench:begin {kind} -->"
END = "<!-- laws-bench:end {kind} -->"
BLOCK_RE = re.compile(r"<!-- laws-bench:begin ?(.*?) -->.*?<!-- laws-bench:end ?\1 -->\n?", re.S)
POLICIES = ["double", "bound", "float", "units", "batch", "batch_bound"]
ANCHORS = ["handwritten", "c_vectorised"]
GOAL_UNITS = 1.10  # units/double time ratio, at most
GOAL_BATCH = 1.5  # batch/c_vectorised time ratio, at most
GOAL_EXACT = 10.0  # exact_table / toroidal time ratio (same policy), at most


def load(path):
    with open(path) as f:
        data = json.load(f)
    ctx = data.get("context", {})
    runs = {}  # (law, policy) -> {"median": ips, "cv": cv, "reps": n}
    for b in data.get("benchmarks", []):
        name = b.get("run_name", b["name"])
        m = re.fullmatch(r"force/([^/]+)/([^/]+)", name)
        if not m:
            continue
        key = (m.group(1), m.group(2))
        entry = runs.setdefault(key, {})
        agg = b.get("aggregate_name")
        if b.get("run_type") == "aggregate" and agg == "median":
            entry["median"] = b["items_per_second"]
            entry["reps"] = b.get("repetitions")
        elif b.get("run_type") == "aggregate" and agg == "cv":
            # cv of items_per_second when present, else of cpu_time (the same relative spread)
            entry["cv"] = b.get("items_per_second", b.get("cpu_time"))
        elif b.get("run_type") == "iteration" and "median" not in entry:
            entry.setdefault("single", b["items_per_second"])
    for entry in runs.values():
        if "median" not in entry and "single" in entry:
            entry["median"] = entry["single"]
            entry["reps"] = 1
    laws = [l for l in ctx.get("laws", "").split(",") if l]
    for law, _ in runs:
        if law not in laws:
            laws.append(law)
    return ctx, runs, laws


def ips(runs, law, policy):
    e = runs.get((law, policy))
    return e.get("median") if e else None


def fmt_time(runs, law, policy):
    """Median time per pair in ns (from the median throughput), with the CV of the throughput."""
    e = runs.get((law, policy))
    if not e or not e.get("median"):
        return "—"
    s = f"{1e9 / e['median']:.2f}"
    if e.get("cv") is not None and math.isfinite(e["cv"]):
        s += f" ({100 * e['cv']:.0f}%)"
    return s


def time_ratio(runs, law_a, pol_a, law_b, pol_b):
    """time per pair of (a) / time per pair of (b) = ips(b) / ips(a)."""
    a, b = ips(runs, law_a, pol_a), ips(runs, law_b, pol_b)
    if not a or not b:
        return None
    return b / a


def fmt_ratio(r, goal=None):
    if r is None:
        return "—"
    s = f"{r:.2f}"
    if goal is not None:
        s += " ✓" if r <= goal else " ✗ (goal ≤ %.2f)" % goal
    return s


def variant_section(path, ctx, runs, laws):
    v = ctx.get("variant", pathlib.Path(path).stem)
    out = []
    out.append(f"#### Build variant `{v}`\n")
    reps = sorted({e.get("reps") for e in runs.values() if e.get("reps")})
    out.append(
        f"- flags: `{ctx.get('flags', '?')}`; Eigen SIMD in use: {ctx.get('eigen_simd', '?')}; "
        f"batch = `raw<batch<{ctx.get('batch_lanes', '?')}>>`"
    )
    out.append(
        f"- run: {ctx.get('date', '?')}, repetitions: {', '.join(map(str, reps)) or '?'}, "
        f"load average at start: {', '.join('%.2f' % x for x in ctx.get('load_avg', [])) or '?'}, "
        f"Google Benchmark library built as {ctx.get('library_build_type', '?')}"
    )
    checks = {k[len("check/"):]: float(val) for k, val in ctx.items() if k.startswith("check/")}
    if checks:
        dbl = {k: x for k, x in checks.items() if not k.endswith("/float")}
        flt = [x for k, x in checks.items() if k.endswith("/float")]
        worst = max(dbl, key=dbl.get) if dbl else None
        out.append(
            "- same forces (checked before timing): max relative difference to `double` over the "
            f"4096 pairs: double-precision variants {dbl[worst]:.2g} ({worst}), "
            f"float {max(flt, default=0.0):.2g}"
        )
    out.append("")
    out.append("Median time per pair, ns (coefficient of variation of the throughput over the repetitions); "
               "`bound` is the per-pair path a DEM calls (`bind(law, fluid)`, `raw<double>`), "
               "`batch_bound` the same binding over batches:\n")
    out.append("| law | " + " | ".join(POLICIES) + " |")
    out.append("|---|" + "---:|" * len(POLICIES))
    for law in laws:
        out.append(f"| {law} | " + " | ".join(fmt_time(runs, law, p) for p in POLICIES) + " |")
    for a in ANCHORS:
        if ("toroidal", a) in runs:
            out.append(f"| toroidal **{a}** (anchor) | {fmt_time(runs, 'toroidal', a)} |" + " |" * (len(POLICIES) - 1))
    out.append("")
    out.append("Ratios of time per pair, same run (lower is faster; 1.00 = equal):\n")
    out.append("| law | units/double (goal ≤ 1.10) | float/double | bound/double | batch/double | batch_bound/double "
               "| double/handwritten | batch/c_vectorised (goal ≤ 1.5) | batch_bound/c_vectorised |")
    out.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for law in laws:
        row = [
            fmt_ratio(time_ratio(runs, law, "units", law, "double"), GOAL_UNITS),
            fmt_ratio(time_ratio(runs, law, "float", law, "double")),
            fmt_ratio(time_ratio(runs, law, "bound", law, "double")),
            fmt_ratio(time_ratio(runs, law, "batch", law, "double")),
            fmt_ratio(time_ratio(runs, law, "batch_bound", law, "double")),
        ]
        if law == "toroidal":
            row.append(fmt_ratio(time_ratio(runs, law, "double", "toroidal", "handwritten")))
            row.append(fmt_ratio(time_ratio(runs, law, "batch", "toroidal", "c_vectorised"), GOAL_BATCH))
            row.append(fmt_ratio(time_ratio(runs, law, "batch_bound", "toroidal", "c_vectorised")))
        else:
            row += ["", "", ""]
        out.append(f"| {law} | " + " | ".join(row) + " |")
    out.append("")
    return "\n".join(out), v


def summary(results):
    lines = []
    for path, ctx, runs, laws in results:
        v = ctx.get("variant", pathlib.Path(path).stem)
        u = [time_ratio(runs, l, "units", l, "double") for l in laws]
        u = [x for x in u if x is not None]
        b = time_ratio(runs, "toroidal", "batch", "toroidal", "c_vectorised")
        if u:
            ok = all(x <= GOAL_UNITS for x in u)
            lines.append(
                f"- `{v}`: units/double between {min(u):.2f} and {max(u):.2f} over {len(u)} laws — "
                + ("goal ≤ 1.10 holds for every law" if ok else
                   "goal ≤ 1.10 missed for " + ", ".join(l for l in laws if (time_ratio(runs, l, 'units', l, 'double') or 0) > GOAL_UNITS)))
        if b is not None:
            bb = time_ratio(runs, "toroidal", "batch_bound", "toroidal", "c_vectorised")
            lines.append(
                f"- `{v}`: toroidal batch/c_vectorised = {b:.2f} — goal ≤ 1.5 "
                + ("holds" if b <= GOAL_BATCH else "missed")
                + (f" (batch_bound/c_vectorised = {bb:.2f})" if bb is not None else ""))
        e = {p: time_ratio(runs, "exact_table", p, "toroidal", p) for p in POLICIES}
        if e["double"] is not None:
            lines.append(
                f"- `{v}`: exact_table/toroidal (time per pair, same policy) = {e['double']:.1f} (double) — goal ≤ 10 "
                + ("holds" if e["double"] <= GOAL_EXACT else "missed")
                + "; " + ", ".join(f"{e[p]:.1f} ({p})" for p in POLICIES if p != "double" and e[p] is not None))
    return "\n".join(lines)


def machine_kind(ctx):
    return ctx.get("machine_kind", "unknown machine kind")


def render(results, command):
    ctx0 = results[0][1]
    kind = machine_kind(ctx0)
    caches = ", ".join(
        f"L{c['level']} {c['type'][0].lower()} {c['size'] // 1024} KiB" for c in ctx0.get("caches", [])
    )
    out = [BEGIN.format(kind=kind),
           "<!-- generated by bench/report.py from bench/results/<machine kind>/*.json; edit the script, not this block -->", ""]
    out.append(f"### {kind}: {ctx0.get('cpu_model', '?')}\n")
    out.append(
        f"- CPU: {ctx0.get('cpu_model', '?')}, {ctx0.get('num_cpus', '?')} logical CPUs at "
        f"{ctx0.get('mhz_per_cpu', '?')} MHz{'; caches: ' + caches if caches else ''}"
    )
    out.append(f"- date: {ctx0.get('date', '?')}; commit: {ctx0.get('commit', '?')}")
    out.append(f"- compiler: GCC {ctx0.get('compiler', '?')}")
    out.append(f"- workload: {ctx0.get('workload', '?')}")
    out.append(f"- command: `{command}`")
    out.append("")
    out.append("#### Goals\n")
    out.append(summary(results))
    out.append("")
    for path, ctx, runs, laws in results:
        text, _ = variant_section(path, ctx, runs, laws)
        out.append(text)
    out.append(END.format(kind=kind))
    return "\n".join(out) + "\n", kind


def write(doc, block, kind):
    """Replace this machine kind's block, else add it after the last block (or at the end)."""
    p = pathlib.Path(doc)
    text = p.read_text() if p.exists() else "# Performance\n\n"
    blocks = list(BLOCK_RE.finditer(text))
    same = [m for m in blocks if m.group(1) == kind]
    if same:
        m = same[0]
        text = text[: m.start()] + block + text[m.end():]
    elif blocks:
        m = blocks[-1]
        text = text[: m.end()] + "\n" + block + text[m.end():]
    else:
        text = text.rstrip("\n") + "\n\n## Force laws\n\n" + block
    p.write_text(text)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("json", nargs="+")
    ap.add_argument("--write", metavar="DOC", help="replace the laws-bench region of DOC")
    ap.add_argument("--command", default="bench/run.sh", help="command line to print")
    args = ap.parse_args(argv)
    results = []
    for path in args.json:
        ctx, runs, laws = load(path)
        if not runs:
            print(f"report.py: no force/<law>/<policy> results in {path}", file=sys.stderr)
            return 1
        results.append((path, ctx, runs, laws))
    # The variants in build order whatever the order of the files (a shell glob sorts avx2 first).
    order = ["portable", "avx2", "native"]
    results.sort(key=lambda r: order.index(r[1].get("variant")) if r[1].get("variant") in order else len(order))
    kinds = {machine_kind(ctx) for _, ctx, _, _ in results}
    if len(kinds) > 1:
        print(f"report.py: results of different machine kinds ({', '.join(sorted(kinds))}); "
              "one machine per call", file=sys.stderr)
        return 1
    block, kind = render(results, args.command)
    if args.write:
        write(args.write, block, kind)
    else:
        sys.stdout.write(block)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
