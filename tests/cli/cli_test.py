#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Tests of the `capillary` CLI binary (standard library only).

    cli_test.py --list                 # the case names (tests/cli/CMakeLists.txt registers one ctest each)
    cli_test.py CAPILLARY_BINARY CASE  # runs one case; exit 0 = pass

Reference values are computed here, independently of the C++ code, from the formulas of
docs/theory.md (each case says which); the worked numbers of docs/theory.md section 3 are
checked to the digits printed there. Every run of the binary also checks that nothing it printed
contains NaN/inf/null, that a successful run prints exactly one JSON object (or a CSV) and
nothing on stderr unless a warning is expected, and that a failed run prints nothing on
stdout and exactly one line on stderr.
"""
import json
import math
import os
import pathlib
import re
import subprocess
import sys
import tempfile

from script_cases import Cases, Failure, check, main as run_cases

BIN = None
CASES = Cases()
case = CASES





def close(actual, expected, rel, what):
    check(math.isfinite(actual), f"{what}: {actual} is not finite")
    check(abs(actual - expected) <= rel * abs(expected),
          f"{what}: {actual!r} vs expected {expected!r} (rel tol {rel})")


NAN_WORD = re.compile(r"\bnan\b", re.IGNORECASE)


def _reject_constant(c):
    raise Failure(f"{c} in JSON output")


# Keys whose value is null by design when they do not apply (the key sets of an output do not
# change with the options: examples/cli/README.md, "Conventions"); anywhere else a null would
# be a NaN or an infinity that nlohmann::json printed.
NULL_ALLOWED = {"r2_m", "message", "profile_csv", "png", "out", "checkpoint", "resume", "median_rate_by_cpu",
                "alpha_silhouette_deg", "alpha_silhouette_std_deg", "alpha_height_deg",  # metrics B, C that did not fit
                "free_m3", "removed_m3", "formations", "ruptures",  # repose's liquid object under Eq. 5
                "bridge_max_fraction", "bridge_min_fraction"}  # its card: the conserved model's bounds


def _nullable(j):
    """The keys of `j` that may be null: NULL_ALLOWED, and what `capillary meniscus` leaves
    null by design (every number unless status is success; the rupture distance unless its
    rupture_status is)."""
    keys = set(NULL_ALLOWED)
    if isinstance(j, dict) and "rupture_status" in j:
        if j.get("status") != "success":
            keys |= set(j)
        if j["rupture_status"] != "success":
            keys.add("rupture_distance_m")
    return keys


def _walk_finite(v, where, nullable=frozenset(NULL_ALLOWED)):
    if v is None:
        if where.rsplit(".", 1)[-1] in nullable:
            return
        raise Failure(f"null (a NaN or infinity printed by nlohmann::json) at {where}")
    if isinstance(v, float):
        check(math.isfinite(v), f"non-finite {v} at {where}")
    if isinstance(v, dict):
        for k, x in v.items():  # `nullable` names keys of the top level
            _walk_finite(x, f"{where}.{k}", nullable if where == "$" else frozenset(NULL_ALLOWED))
    if isinstance(v, list):
        for i, x in enumerate(v):
            _walk_finite(x, f"{where}[{i}]")


def run(*args, stdin=None):
    """Runs the binary; returns (rc, stdout, stderr) after the checks every run must pass:
    no NaN/infinity/null anywhere in the results, and a failure is exactly one line on stderr."""
    p = subprocess.run([BIN, *args], input=stdin, capture_output=True, text=True, timeout=60)
    if p.returncode == 0 and p.stdout.startswith("{"):
        j = json.loads(p.stdout, parse_constant=_reject_constant)
        _walk_finite(j, "$", _nullable(j))
    elif p.returncode == 0 and "--csv" in args:
        lines = p.stdout.splitlines()
        header = lines[0].split(",")
        numeric = [header.index(c) for c in ("force_N", "rupture_distance_m", "force_with_rupture_N") if c in header]
        status = header.index("status") if "status" in header else None  # meniscus: empty = null
        for line in lines[1:]:
            cells = line.split(",")
            for k in numeric:
                if cells[k] == "" and status is not None and (cells[status] != "success" or (
                        header[k] == "rupture_distance_m" and cells[header.index("rupture_status")] != "success")):
                    continue
                check(math.isfinite(float(cells[k])), f"non-finite CSV result in {line!r}")
    else:
        check(not NAN_WORD.search(p.stdout), f"nan in stdout of {args}: {p.stdout!r}")
    # An input may be "nan" (and the message then shows it); otherwise no "nan" on stderr.
    if not any(NAN_WORD.search(a) for a in args) and not (stdin and NAN_WORD.search(stdin)):
        check(not NAN_WORD.search(p.stderr), f"nan in stderr of {args}: {p.stderr!r}")
    if p.returncode != 0:
        check(p.stdout == "", f"failed run {args} printed on stdout: {p.stdout!r}")
        check(p.stderr.count("\n") == 1 and p.stderr.endswith("\n"),
              f"failed run {args}: stderr is not exactly one line: {p.stderr!r}")
    return p.returncode, p.stdout, p.stderr


def run_json(*args, warnings=False):
    rc, out, err = run(*args)
    check(rc == 0, f"{args}: exit {rc}, stderr {err!r}")
    if not warnings:
        check(err == "", f"{args}: unexpected stderr {err!r}")
    check(out.count("\n") == 1, f"{args}: output is not one line: {out!r}")
    return json.loads(out, parse_constant=_reject_constant)


def expect_bad_input(args, parameter, value=None, range_text=None):
    """Exit 2, nothing on stdout, one line on stderr naming parameter (and value / range)."""
    rc, out, err = run(*args)
    check(rc == 2, f"{args}: expected exit 2, got {rc} (stdout {out!r}, stderr {err!r})")
    check(parameter in err, f"{args}: message does not name {parameter!r}: {err!r}")
    if value is not None:
        check(value in err, f"{args}: message does not show the value {value!r}: {err!r}")
    if range_text is not None:
        check(range_text in err, f"{args}: message does not show the range {range_text!r}: {err!r}")


# ---- independent references (docs/theory.md) ------------------------------------------------------

def toroidal_force(r1, r2, gap, V, gamma, theta, lam=0.1, wall=None):
    """Eqs. 3-4 (theory.md section 1): F = F0 (1 - h / sqrt(h^2 + 2V/(pi R))), h = max(gap, lambda R), F0 = 2 pi R gamma cos(theta).
    wall='harmonic': R = 2 r1 throughout; wall='printed': prefactor 4 pi r1 gamma cos(theta), R = r1 inside."""
    if wall is None:
        R = R_in = 2 * r1 * r2 / (r1 + r2)
    elif wall == "harmonic":
        R = R_in = 2 * r1
    else:
        R, R_in = 2 * r1, r1
    h = max(gap, lam * R_in)
    return 2 * math.pi * R * gamma * math.cos(theta) * (1 - h / math.sqrt(h * h + 2 * V / (math.pi * R_in)))


def lian_rupture(V, theta):
    """Paper Eq. 7 (theory.md section 4): L_r = (1 + 0.5 theta) V^(1/3)."""
    return (1 + 0.5 * theta) * V ** (1.0 / 3.0)


def bond(w, gamma=0.072, theta=0.0, R=1e-3, rho_s=2500.0, rho_w=1000.0, g=9.81, lam=0.1, n=6.0, printed=True):
    """Eqs. 10-12 (theory.md section 1): Bo = 3 gamma cos(theta)/(2 R^2 rho_s g) / (1 + 1/(sqrt(1+X) - 1)),
    X = 16 rho_s w / (3 [pi] lambda^2 rho_w N_avg); Eq. 13: alpha = 13.5 + 14.6 Bo^0.32."""
    X = 16 * rho_s * w / (3 * lam ** 2 * rho_w * n) / (math.pi if printed else 1.0)
    bo = 3 * gamma * math.cos(theta) / (2 * R ** 2 * rho_s * g) / (1 + 1 / (math.sqrt(1 + X) - 1))
    return bo, 13.5 + 14.6 * bo ** 0.32, X


FORCE_CSV_COLUMNS = "force_N,rupture_distance_m,bridge,force_with_rupture_N,within_validity,law,rupture"

BASE = ["force", "--law", "toroidal", "--r1", "1mm", "--r2", "1mm", "--gap", "10um", "--volume", "5nL",
        "--gamma", "72mN/m", "--theta", "20deg"]


def with_opt(args, flag, value):
    """BASE with one option replaced (or added)."""
    out = list(args)
    if flag in out:
        out[out.index(flag) + 1] = value
    else:
        out += [flag, value]
    return out


# ---- cases -----------------------------------------------------------------------------

@case
def predict_done_when_printed():
    # theory.md worked numbers: Bo = 1.0335, alpha = 28.25 deg (as printed), printed to 5 and 4 digits.
    j = run_json("predict", "--w", "1%")
    check(j["bond_convention"] == "printed", j["bond_convention"])
    check(round(j["Bo"], 4) == 1.0335, f"Bo = {j['Bo']}")
    check(round(j["alpha_deg"], 2) == 28.25, f"alpha = {j['alpha_deg']}")
    # Independent evaluation of Eqs. 10-13 (bond() above); 1e-13: a few ulp of double, which
    # also shows the JSON keeps >= 12 significant digits.
    bo, alpha, X = bond(0.01)
    close(j["Bo"], bo, 1e-13, "Bo")
    close(j["alpha_deg"], alpha, 1e-13, "alpha_deg")
    close(j["X"], X, 1e-13, "X")
    # Bo = F_max / W, W = (4/3) pi R^3 rho_s g (Eq. 8).
    close(j["weight_N"], 4.0 / 3.0 * math.pi * 1e-9 * 2500 * 9.81, 1e-13, "weight_N")
    close(j["f_max_N"] / j["weight_N"], j["Bo"], 1e-13, "f_max/weight")
    # Eq. 11 volume: 8 pi R^3 rho_s w / (3 N rho_w); the printed X implies Eq. 11 / pi (bond.hpp).
    v11 = 8 * math.pi * 1e-9 * 2500 * 0.01 / (3 * 6 * 1000)
    close(j["eq11_volume_m3"], v11, 1e-13, "eq11_volume_m3")
    close(j["bridge_volume_m3"], v11 / math.pi, 1e-13, "bridge_volume_m3")


@case
def predict_done_when_consistent():
    # theory.md worked numbers: Bo = 1.9504, alpha = 31.58 deg (consistent).
    j = run_json("predict", "--w", "1%", "--bond-convention", "consistent")
    check(j["bond_convention"] == "consistent", j["bond_convention"])
    check(round(j["Bo"], 4) == 1.9504, f"Bo = {j['Bo']}")
    check(round(j["alpha_deg"], 2) == 31.58, f"alpha = {j['alpha_deg']}")
    bo, alpha, _ = bond(0.01, printed=False)
    close(j["Bo"], bo, 1e-13, "Bo")
    close(j["alpha_deg"], alpha, 1e-13, "alpha_deg")


@case
def predict_options_and_units():
    # Non-default inputs in units, against bond() (Eqs. 10-13) with the SI values.
    j = run_json("predict", "--w", "0.01", "--gamma", "60mN/m", "--theta", "30deg", "--r-min", "1.2mm",
                 "--rho-s", "2.6g/cm3", "--rho-w", "998kg/m3", "--g", "9.8m/s2", "--lambda", "0.05",
                 "--n-avg", "4", "--bond-convention", "consistent")
    bo, alpha, _ = bond(0.01, 0.060, math.radians(30), 1.2e-3, 2600, 998, 9.8, 0.05, 4, printed=False)
    close(j["Bo"], bo, 1e-13, "Bo")
    close(j["alpha_deg"], alpha, 1e-13, "alpha_deg")
    i = j["inputs"]
    close(i["r_min_m"], 1.2e-3, 1e-15, "r_min_m")
    close(i["rho_s_kg_per_m3"], 2600, 1e-15, "rho_s")
    close(i["theta_deg"], 30, 1e-14, "theta_deg")
    # 1% and 0.01 are the same water content.
    check(run_json("predict", "--w", "1%") == run_json("predict", "--w", "0.01"), "1% != 0.01")


@case
def predict_toroidal_range_warning():
    # w = 5%: Eq. 11 gives V/R^3 = 8 pi 2.5 0.05 / 18 = 0.1745 > 0.1, outside the toroidal
    # validity: a warning on stderr (one line), exit 0, the JSON still printed.
    j = run_json("predict", "--w", "5%", warnings=True)
    rc, out, err = run("predict", "--w", "5%")
    check("warning" in err and err.count("\n") == 1, f"no one-line warning: {err!r}")
    check("w" in err, err)
    check(j["toroidal_range"] is False, j)
    close(j["volume_ratio"], 8 * math.pi * 2.5 * 0.05 / 18, 1e-13, "volume_ratio")
    # w = 2%: V/R^3 = 0.0698, inside: no warning.
    run_json("predict", "--w", "2%")


@case
def units_length():
    # 1mm == 0.001 == 1e3um == "1 mm" == 1e6nm == 0.1cm: the same SI value, so the same output.
    ref = run_json(*with_opt(BASE, "--r1", "0.001"))
    check(ref["inputs"]["r1_m"] == 0.001, ref["inputs"])
    for text in ["1mm", "1e3um", "1 mm", " 1mm ", "1000000nm", "1e-3m", "+1mm"]:
        j = run_json(*with_opt(BASE, "--r1", text))
        check(j == ref, f"--r1 {text!r} gave {j['inputs']['r1_m']!r}, 0.001 gave {ref['inputs']['r1_m']!r}")
    close(run_json(*with_opt(BASE, "--r1", "0.1cm"))["inputs"]["r1_m"], 1e-3, 1e-15, "0.1cm")
    close(run_json(*with_opt(BASE, "--gap", "10000nm"))["inputs"]["gap_m"], 1e-5, 1e-15, "10000nm")


@case
def units_other_kinds():
    # Each spelling against its SI value (rel 1e-15: the parser divides by an exact power of ten,
    # so at most a rounding or two apart from the decimal literal).
    cases = [
        ("--volume", "5nL", "volume_m3", 5e-12), ("--volume", "5e-12", "volume_m3", 5e-12),
        ("--volume", "0.005uL", "volume_m3", 5e-12), ("--volume", "0.005mm3", "volume_m3", 5e-12),
        ("--volume", "5e-12m3", "volume_m3", 5e-12), ("--volume", "5 nL", "volume_m3", 5e-12),
        ("--gamma", "72mN/m", "gamma_N_per_m", 0.072), ("--gamma", "0.072N/m", "gamma_N_per_m", 0.072),
        ("--gamma", "0.072", "gamma_N_per_m", 0.072),
        ("--theta", "20deg", "theta_rad", math.pi / 9), ("--theta", "20 deg", "theta_rad", math.pi / 9),
        ("--theta", "0.5rad", "theta_rad", 0.5), ("--theta", "0", "theta_rad", 0.0),
    ]
    for flag, text, key, si in cases:
        j = run_json(*with_opt(BASE, flag, text))
        close(j["inputs"][key], si, 1e-15, f"{flag} {text}")
    # "72mN/m" is exactly the double nearest 0.072 (division by 1e3, not multiplication by 1e-3).
    check(run_json(*with_opt(BASE, "--gamma", "72mN/m"))["inputs"]["gamma_N_per_m"] == 0.072, "72mN/m")


@case
def force_toroidal_reference():
    # Sphere-sphere, both wall readings, the minimum gap active and not, against Eqs. 3-4 / Eq. 7
    # evaluated above (toroidal_force, lian_rupture); rel 1e-13 (a few ulp).
    th = math.radians(20)
    for r2 in ["1mm", "2mm", "0.5mm"]:
        for gap in ["0", "10um", "150um"]:
            args = with_opt(with_opt(BASE, "--r2", r2), "--gap", gap)
            j = run_json(*args)
            r2v = {"1mm": 1e-3, "2mm": 2e-3, "0.5mm": 0.5e-3}[r2]
            gv = {"0": 0.0, "10um": 1e-5, "150um": 1.5e-4}[gap]
            close(j["force_N"], toroidal_force(1e-3, r2v, gv, 5e-12, 0.072, th), 1e-13, f"F r2={r2} gap={gap}")
            close(j["rupture_distance_m"], lian_rupture(5e-12, th), 1e-13, "rupture distance")
            check(j["law"] == "toroidal" and j["rupture"] == "lian", j)
            check(j["parameters"] == {"lambda": 0.1, "wall": "harmonic"}, j["parameters"])
            check(j["inputs"]["r2_m"] == r2v and j["inputs"]["wall"] is False, j["inputs"])
    wall_args = BASE[:5] + BASE[7:] + ["--wall"]
    for reading in ["harmonic", "printed"]:
        j = run_json(*wall_args, "--wall-reading", reading)
        close(j["force_N"], toroidal_force(1e-3, None, 1e-5, 5e-12, 0.072, th, wall=reading), 1e-13, reading)
        check(j["parameters"]["wall"] == reading and j["inputs"]["wall"] is True and j["inputs"]["r2_m"] is None, j)
    # Default reading is harmonic; --r2 inf is a wall too.
    check(run_json(*wall_args)["force_N"] == run_json(*wall_args, "--wall-reading", "harmonic")["force_N"], "default")
    check(run_json(*with_opt(BASE, "--r2", "inf"))["force_N"] == run_json(*wall_args)["force_N"], "--r2 inf")
    # --lambda is applied and reported: lambda = 0.2 makes h_eff = 0.2 mm at a 10 um gap.
    j = run_json(*BASE, "--lambda", "0.2")
    check(j["parameters"]["lambda"] == 0.2, j["parameters"])
    close(j["force_N"], toroidal_force(1e-3, 1e-3, 1e-5, 5e-12, 0.072, th, lam=0.2), 1e-13, "lambda 0.2")


@case
def force_bridge_flag():
    # bridge = gap <= rupture distance (Eq. 7: L_r = (1 + theta/2) V^(1/3) = 200.842 um here).
    L = lian_rupture(5e-12, math.radians(20))
    j = run_json(*with_opt(BASE, "--gap", repr(L * (1 - 1e-9))))
    check(j["bridge"] is True and j["force_with_rupture_N"] == j["force_N"], j)
    j = run_json(*with_opt(BASE, "--gap", repr(L * (1 + 1e-9))))
    check(j["bridge"] is False and j["force_with_rupture_N"] == 0.0, j)
    # force_N is the force as if the bridge exists, also beyond rupture (as in CSV mode).
    close(j["force_N"], toroidal_force(1e-3, 1e-3, L * (1 + 1e-9), 5e-12, 0.072, math.radians(20)), 1e-12, "F")
    check(j["force_N"] > 0, j)


@case
def force_every_law_and_rupture():
    # Every law listed by `capillary laws` evaluates, with its default rupture criterion and with
    # every criterion; results finite and >= 0 (the no-NaN check is in run()). At the edges
    # V = 0, gap = 0, gamma = 0, theta = 0, a wall, the CLI must either print finite values or
    # refuse with exit 1 and one "internal error" line (a law that is non-finite there is a
    # library issue, reported as a NOTE; the CLI's job is to never print NaN).
    laws = run_json("laws")
    names = [c["name"] for c in laws["rupture_criteria"]]
    check("lian" in names, names)
    edge = [["--volume", "0"], ["--gap", "0"], ["--gamma", "0"], ["--theta", "0"],
            ["--volume", "0", "--gap", "0"], ["--r2", "3mm"], ["--r2", "inf"]]
    for law in laws["laws"]:
        check(law["default_rupture"] in names, f"{law['name']}: default rupture {law['default_rupture']} unknown")
        j = run_json(*with_opt(BASE, "--law", law["name"]), warnings=True)
        check(j["law"] == law["name"] and j["rupture"] == law["default_rupture"], j)
        check(j["force_N"] > 0 and j["rupture_distance_m"] > 0, f"{law['name']}: {j}")
        for extra in edge:
            args = with_opt(BASE, "--law", law["name"])
            for k in range(0, len(extra), 2):
                args = with_opt(args, extra[k], extra[k + 1])
            rc, out, err = run(*args)
            if rc == 1:
                check("internal error" in err, f"{args}: {err!r}")
                print(f"NOTE: {law['name']} {' '.join(extra)}: {err.strip()}")
                continue
            check(rc == 0, f"{args}: exit {rc}: {err!r}")
            j = json.loads(out)
            check(j["force_N"] >= 0 and j["rupture_distance_m"] >= 0, f"{law['name']} {extra}: {j}")
        for r in names:
            j = run_json(*with_opt(BASE, "--law", law["name"]), "--rupture", r, warnings=True)
            check(j["rupture"] == r, j)
    # lambda = 0 and h = 0: the toroidal law's h -> 0 limit (finite; checked by run()).
    run_json(*with_opt(with_opt(BASE, "--gap", "0"), "--volume", "0"), "--lambda", "0")


@case
def laws_listing():
    j = run_json("laws")
    toroidal = [l for l in j["laws"] if l["name"] == "toroidal"]
    check(len(toroidal) == 1, j)
    t = toroidal[0]
    check(t["default_rupture"] == "lian" and "Eq. 3" in t["citation"] and "theta" in t["validity"], t)
    check(t["parameters"] == {"lambda": 0.1, "wall": "harmonic"}, t["parameters"])
    for l in j["laws"]:
        for k in ["name", "citation_key", "citation", "validity", "default_rupture", "parameters"]:
            check(k in l, f"{l.get('name')}: no {k}")
    rc, out, err = run("laws", "--text")
    check(rc == 0 and "toroidal" in out and "lian" in out, out)


@case
def laws_documented():
    # Every law that `capillary laws` lists has its page docs/laws/NAME.md, a row "| `NAME` |" in
    # the README's law table, and every key of its citation_key ("; "-separated, each starting
    # with a bibliography key) an anchor <a id="KEY"> in docs/bibliography.md; so has every
    # rupture criterion's citation_key. docs/adding-a-law.md lists these touches.
    root = pathlib.Path(__file__).resolve().parents[2]
    readme = (root / "README.md").read_text(encoding="utf-8")
    bib = (root / "docs" / "bibliography.md").read_text(encoding="utf-8")
    anchors = set(re.findall(r'<a id="([^"]+)"></a>', bib))
    j = run_json("laws")
    check(len(j["laws"]) >= 1 and len(j["rupture_criteria"]) >= 1, j)
    missing = []
    for law in j["laws"]:
        name = law["name"]
        if not (root / "docs" / "laws" / f"{name}.md").is_file():
            missing.append(f"{name}: no docs/laws/{name}.md")
        if f"| `{name}` |" not in readme:
            missing.append(f"{name}: no row | `{name}` | in README.md")
    for entry in j["laws"] + j["rupture_criteria"]:
        for part in entry["citation_key"].split(";"):
            key = part.split()[0] if part.split() else ""
            if key not in anchors:
                missing.append(f"{entry['name']}: citation key {key!r} has no <a id=\"{key}\"> in docs/bibliography.md")
    check(not missing, "; ".join(missing))


@case
def csv_round_trip():
    rows = [
        ("0.001", "0.001", "1e-5", "5e-12", "0.072", "20"),
        ("0.001", "", "1e-5", "5e-12", "0.072", "20"),
        ("0.001", "inf", "0", "5e-12", "0.072", "0"),
        ("0.002", "0.001", "1e-3", "5e-12", "0.072", "0"),  # beyond rupture: force as if bridged
        ("1.5e-3", "1e-3", "2e-4", "1e-11", "0.06", "45.5"),
    ]
    text = "r1,r2,gap,volume,gamma,theta_deg\n" + "".join(",".join(r) + "\n" for r in rows)
    with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as f:
        f.write(text)
        path = f.name
    try:
        for source, stdin in [(path, None), ("-", text)]:
            rc, out, err = run("force", "--law", "toroidal", "--csv", source, stdin=stdin)
            check(rc == 0 and err == "", f"rc {rc}, stderr {err!r}")
            lines = out.splitlines()
            check(lines[0] == "r1,r2,gap,volume,gamma,theta_deg," + FORCE_CSV_COLUMNS, lines[0])
            check(len(lines) == len(rows) + 1, out)
            for row, line in zip(rows, lines[1:]):
                cells = line.split(",")
                check(tuple(cells[:6]) == row, f"input columns changed: {line}")
                r1, gap, V, gamma, th = float(row[0]), float(row[2]), float(row[3]), float(row[4]), math.radians(float(row[5]))
                wall = row[1] in ("", "inf")
                F = toroidal_force(r1, None if wall else float(row[1]), gap, V, gamma, th, wall="harmonic" if wall else None)
                close(float(cells[6]), F, 1e-13, f"force_N {row}")
                close(float(cells[7]), lian_rupture(V, th), 1e-13, f"rupture {row}")
                # Same numbers as single mode, to the last bit (round trip of the printed text).
                args = ["force", "--law", "toroidal", "--r1", row[0], "--gap", row[2], "--volume", row[3],
                        "--gamma", row[4], "--theta", row[5] + "deg"]
                args += ["--wall"] if wall else ["--r2", row[1]]
                j = run_json(*args)
                check(float(cells[6]) == j["force_N"] and float(cells[7]) == j["rupture_distance_m"],
                      f"CSV {cells[6:]} vs JSON {j['force_N']!r} {j['rupture_distance_m']!r}")
                # and every other field of the JSON that the CSV carries, the same
                check(cells[8] == json.dumps(j["bridge"]) and float(cells[9]) == j["force_with_rupture_N"] and
                      cells[10:] == [json.dumps(j["within_validity"]), j["law"], j["rupture"]],
                      f"CSV {cells[8:]} vs JSON {j}")
        # Options apply to every row: --wall-reading printed changes the wall rows only.
        rc, out, _ = run("force", "--law", "toroidal", "--csv", path, "--wall-reading", "printed")
        a = [l.split(",")[6] for l in out.splitlines()[1:]]
        b = [l.split(",")[6] for l in run("force", "--law", "toroidal", "--csv", path)[1].splitlines()[1:]]
        check(a[0] == b[0] and a[1] != b[1] and a[2] != b[2], f"{a} vs {b}")
    finally:
        os.unlink(path)


@case
def csv_bad_input():
    head = "r1,r2,gap,volume,gamma,theta_deg\n"
    bad = [
        (head + "0.001,0.001,1e-5,-5e-12,0.072,20\n", "volume"),
        (head + "0.001,0.001,1e-5,nan,0.072,20\n", "volume"),
        (head + "0.001,0.001,-1e-5,5e-12,0.072,20\n", "gap"),
        (head + "0,0.001,1e-5,5e-12,0.072,20\n", "r1"),
        (head + "0.001,-1,1e-5,5e-12,0.072,20\n", "r2"),
        (head + "0.001,0.001,1e-5,5e-12,-0.072,20\n", "gamma"),
        (head + "0.001,0.001,1e-5,5e-12,0.072,90\n", "theta"),
        (head + "0.001,0.001,1e-5,5e-12,0.072,abc\n", "theta_deg"),
        (head + "0.001,0.001\n", "csv row"),
        ("r1,r2,gap,volume,gamma\n", "theta_deg"),
        ("", "csv"),
    ]
    for text, param in bad:
        rc, out, err = run("force", "--law", "toroidal", "--csv", "-", stdin=text)
        check(rc == 2, f"{text!r}: exit {rc}")
        check(param in err, f"{text!r}: message does not name {param}: {err!r}")
    # The line number is named.
    rc, out, err = run("force", "--law", "toroidal", "--csv", "-",
                       stdin=head + "0.001,0.001,1e-5,5e-12,0.072,20\n0.001,0.001,1e-5,-1,0.072,20\n")
    check(rc == 2 and "line 3" in err, err)
    expect_bad_input(["force", "--law", "toroidal", "--csv", "/nonexistent/x.csv"], "csv")
    expect_bad_input(["force", "--law", "toroidal", "--csv", "-", "--r1", "1mm"], "--r1")


@case
def bad_input_force():
    # Each bad-input class: exit 2, one line naming the parameter, the value and the valid range.
    expect_bad_input(with_opt(BASE, "--volume", "-1nL"), "volume", "-1e-12", "[0, inf)")
    expect_bad_input(with_opt(BASE, "--volume", "nan"), "volume", "nan", "[0, inf)")
    expect_bad_input(with_opt(BASE, "--volume", "inf"), "volume", "inf", "[0, inf)")
    expect_bad_input(with_opt(BASE, "--gap", "-1um"), "gap", "-1e-06", "[0, inf)")
    expect_bad_input(with_opt(BASE, "--gap", "nan"), "gap", "nan")
    expect_bad_input(with_opt(BASE, "--r1", "-1mm"), "r1", "-0.001", "(0, inf)")
    expect_bad_input(with_opt(BASE, "--r1", "0"), "r1", "0", "(0, inf)")
    expect_bad_input(with_opt(BASE, "--r1", "nan"), "r1", "nan")
    expect_bad_input(with_opt(BASE, "--r2", "-1mm"), "r2", "-0.001", "(0, inf)")
    expect_bad_input(with_opt(BASE, "--gamma", "-72mN/m"), "gamma", "-0.072", "[0, inf)")
    expect_bad_input(with_opt(BASE, "--gamma", "nan"), "gamma", "nan")
    expect_bad_input(with_opt(BASE, "--theta", "90deg"), "theta", "90", "[0, 90)")
    expect_bad_input(with_opt(BASE, "--theta", "-1deg"), "theta", "-1", "[0, 90)")
    expect_bad_input(with_opt(BASE, "--theta", "nan"), "theta", "nan", "[0, 90)")
    expect_bad_input(with_opt(BASE, "--law", "nosuchlaw"), "law", "nosuchlaw", "toroidal")
    expect_bad_input(BASE + ["--rupture", "nosuch"], "rupture", "nosuch", "lian")
    expect_bad_input(BASE + ["--lambda", "-0.1"], "lambda", "-0.1", "[0, inf)")
    expect_bad_input(BASE + ["--wall-reading", "sideways"], "wall-reading", "sideways", "harmonic")
    # Spelling errors name the option, the text and the accepted units.
    expect_bad_input(with_opt(BASE, "--gap", "1 parsec"), "gap", "1 parsec", "mm")
    expect_bad_input(with_opt(BASE, "--volume", "5 mm"), "volume", "5 mm", "nL")
    expect_bad_input(with_opt(BASE, "--r1", "abc"), "r1", "abc")
    expect_bad_input(with_opt(BASE, "--theta", "20%"), "theta", "20%", "deg")
    # Missing and conflicting options.
    expect_bad_input([a for a in BASE if a not in ("--law", "toroidal")], "--law")
    expect_bad_input(BASE[:3] + BASE[5:], "--r1")
    expect_bad_input(BASE + ["--wall"], "--wall")
    expect_bad_input(BASE[:5] + BASE[7:], "--r2")  # neither --r2 nor --wall
    expect_bad_input([], "subcommand")


@case
def bad_input_predict():
    expect_bad_input(["predict", "--w", "2"], "w", "2", "[0, 1]")
    expect_bad_input(["predict", "--w", "101%"], "w", "1.01", "[0, 1]")
    expect_bad_input(["predict", "--w", "-1%"], "w", "-0.01", "[0, 1]")
    expect_bad_input(["predict", "--w", "nan"], "w", "nan", "[0, 1]")
    expect_bad_input(["predict", "--w", "1 kg"], "w", "1 kg", "%")
    expect_bad_input(["predict"], "--w")
    expect_bad_input(["predict", "--w", "1%", "--theta", "90deg"], "theta", "90", "[0, 90)")
    expect_bad_input(["predict", "--w", "1%", "--gamma", "-1"], "gamma", "-1", "[0, inf)")
    expect_bad_input(["predict", "--w", "1%", "--r-min", "0"], "r_min", "0", "(0, inf)")
    expect_bad_input(["predict", "--w", "1%", "--r-min", "-1mm"], "r_min", "-0.001", "(0, inf)")
    expect_bad_input(["predict", "--w", "1%", "--rho-s", "0"], "rho_s", "0", "(0, inf)")
    expect_bad_input(["predict", "--w", "1%", "--rho-w", "nan"], "rho_w", "nan")
    expect_bad_input(["predict", "--w", "1%", "--g", "0"], "g", "0", "(0, inf)")
    expect_bad_input(["predict", "--w", "1%", "--lambda", "0"], "lambda", "0", "(0, inf)")
    expect_bad_input(["predict", "--w", "1%", "--n-avg", "0.5"], "N_avg", "0.5", "[1, inf)")
    expect_bad_input(["predict", "--w", "1%", "--bond-convention", "other"], "bond-convention", "other", "consistent")


@case
def help_on_every_command():
    rc, out, err = run("--help")
    check(rc == 0 and err == "", f"--help: {rc} {err!r}")
    for cmd in ["force", "predict", "laws"]:
        check(cmd in out, f"{cmd} missing from --help")
    for cmd, opts in [("force", ["--law", "--r1", "--r2", "--wall", "--gap", "--volume", "--gamma", "--theta",
                                  "--lambda", "--wall-reading", "--rupture", "--csv"]),
                      ("predict", ["--w", "--gamma", "--theta", "--r-min", "--rho-s", "--rho-w", "--g", "--lambda",
                                   "--n-avg", "--bond-convention"]),
                      ("laws", ["--text"])]:
        for flag in ["--help", "-h"]:
            rc, out, err = run(cmd, flag)
            check(rc == 0 and err == "", f"{cmd} {flag}: {rc} {err!r}")
            for o in opts:
                check(o in out, f"{cmd} --help does not list {o}")
    # Every subcommand listed by --help (also those other files register) has a working --help.
    rc, out, _ = run("--help")
    listed = re.findall(r"^  ([a-z][a-z0-9-]*)\s", out.split("Subcommands:")[1], re.MULTILINE)
    check({"force", "predict", "laws"} <= set(listed), listed)
    for cmd in listed:
        rc, sub, err = run(cmd, "--help")
        check(rc == 0 and err == "" and f"capillary {cmd}" in sub, f"{cmd} --help: {rc} {err!r}")
    rc, out, _ = run("--version")
    check(rc == 0 and re.fullmatch(r"capillary \d+\.\d+\.\d+", out.strip()), out)  # GNU: name and version


@case
def unknown_option_suggests_the_nearest():
    # A misspelt option names itself and the nearest option of that subcommand (within two edits).
    gamma_at = BASE.index("--gamma")
    misspelt = BASE[:gamma_at] + ["--gama"] + BASE[gamma_at + 1:]
    expect_bad_input(misspelt, "unknown option --gama; did you mean --gamma?")
    expect_bad_input(misspelt[:1] + ["--gama=72mN/m"] + misspelt[1:gamma_at] + misspelt[gamma_at + 2:],
                     "unknown option --gama; did you mean --gamma?")
    # nothing near: no suggestion, still the option's name
    rc, out, err = run(*BASE, "--zzzzzzzz", "1")
    check(rc == 2 and out == "" and "unknown option --zzzzzzzz" in err and "did you mean" not in err, err)
    # the subcommand's own options count, not another's: --preset belongs to repose
    rc, out, err = run(*BASE, "--preset", "small")
    check(rc == 2 and "unknown option --preset" in err, err)


@case
def json_precision_and_pretty():
    # Every float in the output reads back as the double the program computed: compare the
    # text against Python's shortest repr of the parsed double (both are shortest round-trip
    # forms, so equal text <=> no digits lost), and at least 12 significant digits whenever
    # the value needs them (Bo = 1.0334921413... does).
    rc, out, _ = run("predict", "--w", "1%")
    for text in re.findall(r"-?\d+\.\d+(?:e[-+]?\d+)?|-?\d+e[-+]?\d+", out):
        check(float(text) == float(repr(float(text))), text)
    bo_text = re.search(r'"Bo":([^,]+)', out).group(1)
    digits = len(re.sub(r"[^0-9]", "", bo_text.split("e")[0]).lstrip("0"))
    check(digits >= 12, f"Bo printed with {digits} significant digits: {bo_text}")
    # --pretty: same object, several lines.
    rc, pretty, _ = run("predict", "--w", "1%", "--pretty")
    check(rc == 0 and pretty.count("\n") > 5 and json.loads(pretty) == json.loads(out), pretty)


def _spincounts(args, env_extra):
    """GOMP_SPINCOUNT values libgomp displays (OMP_DISPLAY_ENV=verbose) for one run: one
    display per loaded process image, so a re-executed process shows two."""
    import os
    env = dict(os.environ, OMP_DISPLAY_ENV="verbose", **env_extra)
    if "OMP_WAIT_POLICY" not in env_extra:
        env.pop("OMP_WAIT_POLICY", None)
    p = subprocess.run([BIN, *args], capture_output=True, text=True, timeout=60, env=env)
    check(p.returncode == 0, f"{args}: exit {p.returncode}: {p.stderr[-300:]}")
    return re.findall(r"GOMP_SPINCOUNT = '(\d+)'", p.stdout + p.stderr)


@case
def dem_commands_wait_passively():
    # repose and bench-dem run OpenMP with OMP_WAIT_POLICY=passive unless the caller set a
    # policy (examples/cli/main.cpp). libgomp shows passive as GOMP_SPINCOUNT = 0 (its
    # default is 300000, active 3e10). Other OpenMP runtimes print no such line: skipped.
    plain = _spincounts(["predict", "--help"], {})
    if not plain:
        print("skip: the OpenMP runtime does not display GOMP_SPINCOUNT")
        return
    check(len(plain) == 1 and plain[0] != "0", f"predict: not re-executed, default policy: {plain}")
    for cmd in (["bench-dem", "--help"], ["repose", "--help"]):
        s = _spincounts(cmd, {})
        check(len(s) == 2 and s[-1] == "0", f"{cmd[0]}: re-executed once with a passive policy: {s}")
        s = _spincounts(cmd, {"OMP_WAIT_POLICY": "active"})
        check(len(s) == 1 and s[0] != "0", f"{cmd[0]}: the caller's OMP_WAIT_POLICY=active is kept: {s}")


def _tiny_bed(path, n=400):
    """A LAMMPS data file (atom_style sphere) of n touching spheres, d = 2.25 mm, on a square
    lattice of spacing 2.24 mm inside the benchmark's 30 mm cylinder."""
    rows = []
    a, k = 2.24e-3, 0
    while len(rows) < n:
        for j in range(-12, 13):
            for i in range(-12, 13):
                x, y, z = i * a, j * a, 1.125e-3 + k * a
                if x * x + y * y < 0.027 ** 2 and len(rows) < n:
                    rows.append(f"{len(rows) + 1} 1 0.00225 2500 {x!r} {y!r} {z!r} 0 0 0")
        k += 1
    with open(path, "w") as f:
        f.write(f"tiny bed\n\n{n} atoms\n1 atom types\n\nAtoms # sphere\n\n" + "\n".join(rows) + "\n")


@case
def bench_dem_paired_mode():
    # bench-dem with lists times the configurations in turn in one process. Checked against
    # single-configuration runs of the same total length: thread counts share one system, so
    # after `warmup + steps` per thread count it must hold the bits of one run of
    # warmup + 2 steps (the step is bitwise the same for any thread count); each water
    # content has its own system, equal to a single run of warmup + steps.
    with tempfile.TemporaryDirectory() as d:
        bed = os.path.join(d, "bed.data")
        _tiny_bed(bed)
        common = ["bench-dem", "--bed", bed, "--warmup", "10"]
        single = run_json(*common, "--steps", "40", "--threads", "1", "--w", "0.01")
        check(single["particles"] == 400 and len(single["configs"]) == 1, f"tiny bed: {single}")
        # one configuration has the shape of several: the same top-level and per-entry keys
        single = single["configs"][0]
        check(single["bridges"] > 0 and single["segment_cpus"] == [-1], f"one configuration: {single}")
        paired = run_json(*common, "--steps", "20", "--threads", "1,2", "--w", "0.01", "--segments", "4",
                          warnings=True)
        cs = paired["configs"]
        check([c["threads"] for c in cs] == [1, 2], f"configurations: {[c['threads'] for c in cs]}")
        for c in cs:
            check(len(c["segment_rates"]) == 4 and all(r > 0 for r in c["segment_rates"]), f"segments: {c}")
            check(c["kinetic_energy_J"] == single["kinetic_energy_J"],
                  f"{c['threads']} threads: KE {c['kinetic_energy_J']!r} vs single run {single['kinetic_energy_J']!r}")
            check(c["rotational_energy_J"] == single["rotational_energy_J"], "rotational energy differs")
        check(cs[0]["ratio_to_first"] == 1.0 and cs[0]["median_segment_ratio_to_first"] == 1.0, "first ratio")
        # one-thread blocks are pinned, CPU k mod (CPUs) in block k; others are not pinned
        cpus = cs[0]["segment_cpus"]
        allowed = sorted(os.sched_getaffinity(0))
        check(cpus == [allowed[k % len(allowed)] for k in range(4)], f"pinned CPUs: {cpus}, allowed {allowed}")
        check(cs[1]["segment_cpus"] == [-1] * 4, f"two-thread blocks pinned: {cs[1]['segment_cpus']}")
        check(set(cs[0]["median_rate_by_cpu"]) == {str(c) for c in cpus}, "per-CPU medians")
        wd = run_json(*common, "--steps", "20", "--threads", "1", "--w", "0,0.01", "--segments", "2", warnings=True)
        for c in wd["configs"]:
            one = run_json(*common, "--steps", "20", "--threads", "1", "--w", str(c["w"]))
            check(set(one) == set(wd) and set(one["configs"][0]) == set(c),
                  f"key sets differ: {sorted(set(one) ^ set(wd))}, {sorted(set(one['configs'][0]) ^ set(c))}")
            check(one["configs"][0]["median_rate_by_cpu"] is None, "one unpinned block: no per-CPU medians")
            one = one["configs"][0]
            check(c["kinetic_energy_J"] == one["kinetic_energy_J"], f"w = {c['w']}: paired vs single KE")
            check(c["pairs_per_particle"] == one["pairs_per_particle"], f"w = {c['w']}: pairs")
        expect_bad_input(common + ["--steps", "3", "--w", "0,0.01", "--segments", "4"], "segments")


@case
def bench_dem_needs_a_bed():
    # No default bed (it would be a path outside the repository): --bed is required, and the
    # help says how to make one.
    rc, out, err = run("bench-dem", "--steps", "1")
    check(rc == 2, f"bench-dem without --bed: exit {rc}, stderr {err!r}")
    check("--bed" in err, f"bench-dem without --bed: message does not name --bed: {err!r}")
    rc, out, err = run("bench-dem", "--help")
    check(rc == 0 and "make_bed.sh" in out, "bench-dem --help does not say how to make the bed")


def set_binary(path):
    global BIN
    BIN = path


def main(argv):
    return run_cases(argv, CASES, __doc__, set_binary)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
