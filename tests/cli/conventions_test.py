#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Tests of the CLI's shared vocabulary (examples/cli/README.md, "Conventions"), one case per
rule, across every subcommand it concerns (standard library only).

    conventions_test.py --list                 # the case names (one ctest entry cli_conventions:<case>)
    conventions_test.py CAPILLARY_BINARY CASE  # runs one case; exit 0 = pass

The reference values are the SI numbers the README states for each unit (1 us = 1e-6 s,
1 g = 1e-3 kg, ...), compared exactly where the parser divides by an exact power of ten (the
quotient is then the correctly rounded decimal literal), and the validity limits are read here
from the laws' own `validity` texts with a regex of this file, independently of the C++ parser.
"""
import json
import math
import os
import re
import shutil
import stat
import subprocess
import sys
import tempfile

import cli_test
from cli_test import BASE, expect_bad_input, run, run_json, with_opt
from script_cases import TINY_CARD, Cases, check, main as run_cases

CASES = Cases()
case = CASES

# The tiny hollow-cylinder card (script_cases.py), seed 3, one thread.
TINY = [*TINY_CARD, "--seed", "3", "--threads", "1", "--progress", "1000"]


def raw(*args, env=None, timeout=300):
    """The binary's (rc, stdout, stderr), without the per-run checks of cli_test.run (which
    requires a failure to be one line: a deprecation warning adds one)."""
    p = subprocess.run([cli_test.BIN, *args], capture_output=True, text=True, timeout=timeout,
                       env=None if env is None else dict(os.environ, **env))
    return p.returncode, p.stdout, p.stderr


def version():
    rc, out, _ = run("--version")
    return out.split()[1]


# ---- one name per thing -------------------------------------------------------------------

@case
def deprecated_spellings_still_work():
    # predict --rmin is --r-min (the spelling of repose and of the JSON key r_min_m), predict
    # --convention is --bond-convention, repose --convention is --liquid-convention: the old
    # spellings give the same output and one warning naming the new one.
    new = run_json("predict", "--w", "1%", "--r-min", "1.2mm", "--bond-convention", "consistent")
    for old_args, warned in [(["--rmin", "1.2mm", "--bond-convention", "consistent"], ["--rmin"]),
                             (["--r-min", "1.2mm", "--convention", "consistent"], ["--convention"]),
                             (["--rmin=1.2mm", "--convention=consistent"], ["--rmin", "--convention"])]:
        rc, out, err = raw("predict", "--w", "1%", *old_args)
        check(rc == 0 and json.loads(out) == new, f"{old_args}: {rc} {out!r} {err!r}")
        lines = err.splitlines()
        check(len(lines) == len(warned), f"{old_args}: one warning per deprecated spelling: {err!r}")
        for flag, line in zip(warned, lines):
            check("warning" in line and f"{flag} is a deprecated spelling of" in line, line)
    check(new["bond_convention"] == "consistent" and new["inputs"]["r_min_m"] == 1.2e-3, new)
    # repose: the alias is accepted (an unknown option would be refused by the parser before
    # the card is checked); a bad diameter then stops the run before any step.
    for flag in ["--liquid-convention", "--convention"]:
        rc, out, err = raw("repose", "--w", "1%", flag, "printed", "--diameter", "-1mm", "--no-render")
        check(rc == 2 and out == "" and "diameter" in err.splitlines()[-1], f"{flag}: {rc} {err!r}")
        check(("deprecated spelling of --liquid-convention" in err) == (flag == "--convention"), err)
    # The help names the new spellings first and says which ones are deprecated.
    for cmd, flags in [("predict", ["--r-min", "--bond-convention"]), ("repose", ["--liquid-convention", "--r-min"])]:
        rc, out, _ = run(cmd, "--help")
        for f in flags:
            check(f in out, f"{cmd} --help lacks {f}")
        check("Deprecated spelling" in out, f"{cmd} --help does not name its deprecated spellings")


@case
def the_study_plans_still_parse():
    # Every option spelling used by the plans of docs/study/ is still an option of repose
    # (its --help), so the recorded commands of results.csv reproduce.
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "docs", "study")
    rc, out, _ = run("repose", "--help")
    known = set(re.findall(r"--([a-z][a-z0-9-]*)", out))
    used = set()
    for name in os.listdir(root):
        if name.startswith("plan_") and name.endswith(".json"):
            plan = json.load(open(os.path.join(root, name)))
            for part in [plan.get("base", {})] + plan.get("rows", []) + plan.get("matrix", []):
                used |= set(part)
    for name in os.listdir(root):
        if name.endswith(".csv"):
            for line in open(os.path.join(root, name)):
                used |= set(re.findall(r" --([a-z][a-z0-9-]*)", line))
    check(used and used <= known, f"plan/CSV options not known to repose: {sorted(used - known)}")


# ---- units ----------------------------------------------------------------------------------

def _packed_card(*extra):
    """The card of a tiny packing-only run (settles for at most 0.01 s: a few hundred steps)."""
    args = ["repose", "--w", "1%", *TINY, "--no-render", "--packing-only", "--settle-max", "0.01s", *extra]
    rc, out, err = raw(*args)
    check(rc == 0, f"{args}: {rc} {err[-400:]!r}")
    return json.loads(out)["card"]


@case
def repose_options_take_units():
    # --dt, --lift-speed, --mass, --emod, the phase caps and --frame-every take units; a plain
    # number stays SI (so the plans' "dt": "1e-5" keep their meaning). Each unit spelling gives
    # exactly the SI double (division by an exact power of ten is correctly rounded).
    si = _packed_card("--dt", "1e-5", "--lift-speed", "0.05", "--mass", "0.002", "--emod", "2e6",
                      "--wet-settle", "0.02", "--rest-max", "0.3")
    units = _packed_card("--dt", "10us", "--lift-speed", "5cm/s", "--mass", "2g", "--emod", "2MPa",
                         "--wet-settle", "20ms", "--rest-max", "300ms")
    check(units == si, f"unit spellings differ from SI: {units} vs {si}")
    check(si["run"]["dt_s"] == 1e-5 and si["procedure"]["lift_speed_m_per_s"] == 0.05, si)
    check(si["geometry"]["target_mass_kg"] == 0.002 and si["contact"]["emod_Pa"] == 2e6, si)
    check(si["procedure"]["wet_settle_s"] == 0.02 and si["procedure"]["rest_max_s"] == 0.3, si)
    rc, out, _ = run("repose", "--help")
    for flag in ["--dt", "--lift-speed", "--mass", "--frame-every", "--emod", "--settle-max", "--checkpoint-every"]:
        line = next(l for l in out.splitlines() if l.strip().startswith(flag + " "))
        check("VALUE[UNIT]" in line, f"{flag} does not take a unit: {line!r}")
    # a wrong unit names the option, the text and the accepted units
    for flag, text, unit in [("--dt", "10 parsec", "us"), ("--lift-speed", "5 mm", "mm/s"), ("--mass", "2 mm", "kg"),
                             ("--frame-every", "1 kg", "ms")]:
        expect_bad_input(["repose", "--w", "1%", flag, text], flag.lstrip("-"), text, unit)


@case
def bench_dem_water_content_takes_percent():
    with tempfile.TemporaryDirectory() as d:
        bed = os.path.join(d, "bed.data")
        cli_test._tiny_bed(bed, n=50)
        common = ["bench-dem", "--bed", bed, "--warmup", "0", "--steps", "2", "--threads", "1"]
        a = run_json(*common, "--w", "1%")["configs"][0]
        b = run_json(*common, "--w", "0.01")["configs"][0]
        check(a["w"] == b["w"] == 0.01 and a["kinetic_energy_J"] == b["kinetic_energy_J"], f"{a} vs {b}")
        p = run_json(*common, "--w", "0,1%", "--segments", "1", warnings=True)
        check([c["w"] for c in p["configs"]] == [0.0, 0.01], p["configs"])
        expect_bad_input(common + ["--w", "1 kg"], "w", "1 kg", "%")
        expect_bad_input(common + ["--w", "150%"], "w", "1.5", "[0, 1]")


# ---- angles -----------------------------------------------------------------------------------

@case
def angles_need_their_unit():
    # One rule: an angle option takes deg or rad, a plain number other than 0 is refused (it was
    # read as radians, so --theta 20 meant 1146 deg); a CSV column names its unit (theta_deg),
    # so a plain cell there is in degrees, and a cell may still carry a unit.
    deg = math.pi / 180
    for args, flag in [(BASE, "--theta"),
                       (["predict", "--w", "1%"], "--theta"),
                       (["meniscus", "--r1", "1mm", "--r2", "1mm", "--gap", "10um", "--volume", "5nL",
                         "--gamma", "72mN/m", "--theta", "20deg", "--no-rupture"], "--theta"),
                       (["meniscus", "--r1", "1mm", "--r2", "1mm", "--gap", "10um", "--volume", "5nL",
                         "--gamma", "72mN/m", "--theta", "20deg", "--no-rupture"], "--theta2"),
                       (["repose", "--w", "1%"], "--theta")]:
        expect_bad_input(with_opt(args, flag, "20"), flag.lstrip("-"), "20deg or 20rad")
        expect_bad_input(with_opt(args, flag, "0.35"), flag.lstrip("-"), "0.35deg or 0.35rad")
    check(run_json(*with_opt(BASE, "--theta", "0"))["inputs"]["theta_rad"] == 0.0, "a plain 0 is accepted")
    j = run_json(*with_opt(BASE, "--theta", "20deg"))
    check(j["inputs"]["theta_rad"] == 20 * deg and j["inputs"]["theta_deg"] == 20.0, j["inputs"])
    # CSV: theta_deg plain = degrees, or with a unit; the same force as the option with deg.
    head = "r1,r2,gap,volume,gamma,theta_deg\n"
    rc, out, err = run("force", "--law", "toroidal", "--csv", "-",
                       stdin=head + f"0.001,0.001,1e-5,5e-12,0.072,20\n0.001,0.001,1e-5,5e-12,0.072,{20 * deg!r}rad\n")
    check(rc == 0 and err == "", err)
    forces = [float(l.split(",")[6]) for l in out.splitlines()[1:]]
    check(forces == [j["force_N"]] * 2, f"CSV theta_deg 20 / {20 * deg!r}rad: {forces} vs {j['force_N']!r}")
    # every angle in an output names its unit in its key
    m = run_json("meniscus", "--r1", "1mm", "--r2", "1mm", "--gap", "10um", "--volume", "5nL", "--gamma", "72mN/m",
                 "--theta", "20deg", "--theta2", "0.5rad", "--no-rupture")
    check(m["inputs"]["theta_deg"] == 20.0 and m["inputs"]["theta2_rad"] == 0.5, m["inputs"])
    for out_json in (j, m, run_json("predict", "--w", "1%", "--theta", "10deg")):
        for key in _keys(out_json):
            if "theta" in key or "angle" in key:
                check(key.endswith("_deg") or key.endswith("_rad"), f"angle key without unit: {key}")


def _keys(j, prefix=""):
    out = []
    if isinstance(j, dict):
        for k, v in j.items():
            out.append(k)
            out += _keys(v, prefix + k + ".")
    return out


def _paths(j, prefix=""):
    """Every key path of a JSON object (lists: their own path only)."""
    out = set()
    if isinstance(j, dict):
        for k, v in j.items():
            out.add(prefix + k)
            out |= _paths(v, prefix + k + ".")
    return out


# ---- JSON: version, the same keys whatever the options ----------------------------------------

@case
def json_has_version_and_fixed_keys():
    v = version()
    menisc = ["meniscus", "--r1", "1mm", "--gap", "10um", "--volume", "5nL", "--gamma", "72mN/m", "--theta", "20deg",
              "--no-rupture"]
    with tempfile.TemporaryDirectory() as d:
        variants = {
            # (one law: the "parameters" object lists the law's own parameters)
            "force": [BASE, BASE[:5] + BASE[7:] + ["--wall"], with_opt(BASE, "--r2", "inf"),
                      with_opt(BASE, "--gap", "1mm")],
            "predict": [["predict", "--w", "1%"], ["predict", "--w", "5%", "--bond-convention", "consistent"]],
            "meniscus": [menisc + ["--r2", "1mm"], menisc + ["--wall"], menisc + ["--r2", "1mm", "--profile",
                         os.path.join(d, "p.csv")], menisc + ["--r2", "1mm", "--gap", "1mm"]],
            "laws": [["laws"]],
        }
        for cmd, runs in variants.items():
            outs = [run_json(*a, warnings=True) for a in runs]
            for a, o in zip(runs, outs):
                check(o.get("version") == v and list(o)[0] == "version", f"{a}: no leading version {v}: {list(o)[:3]}")
            for a, o in zip(runs[1:], outs[1:]):
                check(_paths(o) == _paths(outs[0]), f"{cmd}: keys change with {a}: "
                      f"{sorted(_paths(o) ^ _paths(outs[0]))}")
        # with --wall, r2_m is null, not absent
        j = run_json(*(BASE[:5] + BASE[7:] + ["--wall"]))
        check("r2_m" in j["inputs"] and j["inputs"]["r2_m"] is None, j["inputs"])
        # meniscus beyond rupture: status no_solution, numbers null, the same keys
        j = run_json(*(menisc + ["--r2", "1mm", "--gap", "1mm"]))
        check(j["status"] == "no_solution" and j["force_N"] is None, j)


@case
def repose_runs_every_law():
    # `repose --law NAME` for every law of `capillary laws`: a tiny wet run goes through every
    # phase with the law and its default rupture echoed in the card, and ends with a finite
    # angle or, where this few-bead deposit cannot be fitted, with metric A's refusal saying
    # so (a measured outcome, not a crash; the default law must give an angle). A build
    # configured with CAPILLARY_REPOSE_LAWS (the sanitizer build of scripts/test.sh) refuses the
    # laws it left out, by name: those are skipped here, and said. No wall bridges: in this
    # 14 mm bore most laws (not toroidal, whose lambda R clamp weakens the sphere-wall bridge)
    # then leave a standing plug.
    laws = run_json("laws")["laws"]
    ran, unfitted, left_out = [], [], []
    for law in laws:
        name = law["name"]
        rc, out, err = raw("repose", "--w", "1%", "--law", name, *TINY, "--no-wall-bridges", "--no-render")
        if rc == 2 and "not compiled into this build's repose" in err:
            left_out.append(name)
            continue
        check(f"law {name}," in err and "phase done" in err, f"{name}: did not run every phase: {err[-600:]}")
        if rc == 1 and err.splitlines()[-1].startswith("capillary repose: error: repose angle (metric A): no sector"):
            unfitted.append(name)
            continue
        check(rc == 0, f"{name}: exit {rc}: {err[-400:]}")
        j = json.loads(out)
        cli_test._walk_finite(j, "$", cli_test._nullable(j))  # no NaN, infinity or stray null
        card = j["card"]["law"]
        check(card["name"] == name and card["rupture"] == law["default_rupture"], card)
        check(j["status"] == "finished" and abs(j["alpha_deg"]) < 90, (name, j["status"], j["alpha_deg"]))
        ran.append(name)
    check("toroidal" in ran, f"the default law gave no angle: ran {ran}, unfitted {unfitted}, left out {left_out}")
    print(f"NOTE: angles for {', '.join(ran)}; metric A refused the deposit of {', '.join(unfitted) or 'none'}")
    if left_out:
        print(f"NOTE: left out of this build's repose (CAPILLARY_REPOSE_LAWS): {', '.join(left_out)}")


@case
def repose_json_keys_do_not_depend_on_the_options():
    # A finished tiny run with and without --out (and a resumed one) prints the same keys:
    # out / png null when they do not apply, resumed false, warnings an empty list.
    v = version()
    with tempfile.TemporaryDirectory() as d:
        rc, out, err = raw("repose", "--w", "1%", *TINY, "--no-render")
        check(rc == 0, err[-400:])
        plain = json.loads(out)
        rc, out, err = raw("repose", "--w", "1%", *TINY, "--no-render", "--out", os.path.join(d, "run"))
        check(rc == 0, err[-400:])
        with_dir = json.loads(out)
        rc, out, err = raw("repose", "--resume", os.path.join(d, "run"), "--no-render")
        check(rc == 0, err[-400:])
        resumed = json.loads(out)
        saved = json.load(open(os.path.join(d, "run", "result.json")))
    check(plain["version"] == v and plain["status"] == "finished", plain)
    check(plain["out"] is None and plain["png"] is None and plain["resumed"] is False, plain)
    check(isinstance(plain["warnings"], list), plain["warnings"])
    check(with_dir["out"] == os.path.join(d, "run") and resumed["resumed"] is True, (with_dir["out"], resumed))
    for o in (with_dir, resumed, saved):
        check(_paths(o) == _paths(plain), f"keys differ: {sorted(_paths(o) ^ _paths(plain))}")
    check(saved["version"] == v, "result.json has no version")
    for k in ("alpha_deg", "steps", "particles"):
        check(plain[k] == with_dir[k] == resumed[k], k)


@case
def repose_liquid_models():
    # --liquid eq5|conserved (default eq5). The result's "liquid" object has the same keys for
    # both (free_m3, removed_m3, formations, ruptures: null under eq5); the conserving model keeps
    # total = free + in bridges = initial - removed to round-off, initial being the liquid the water
    # content put in, w m_s / rho_w (for both models); a conserved run stopped at a checkpoint
    # resumes to the uninterrupted result; a bad value names the option and the valid values.
    with tempfile.TemporaryDirectory() as d:
        # every run from one settled packing (the liquid model acts after the settle)
        packing = os.path.join(d, "packing.bin")
        rc, out, err = raw("repose", "--w", "1%", *TINY, "--no-render", "--packing-only", "--save-packing", packing)
        check(rc == 0, err[-400:])
        packed_steps = json.loads(out)["steps"]
        runs = {}
        for model in ("eq5", "conserved"):
            rc, out, err = raw("repose", "--w", "1%", *TINY, "--no-render", "--liquid", model, "--from-packing", packing)
            check(rc == 0, err[-400:])
            runs[model] = json.loads(out)
        # the default is eq5: the same card (the engine runs from the card alone), read from a
        # packing-only run of a few steps instead of a third full run
        check(_packed_card() == _packed_card("--liquid", "eq5"), "the default card is not --liquid eq5")
        run_dir = os.path.join(d, "run")
        # stopped 3,000 steps after the packing: in the lift, the liquid in bridges (the wet settle is
        # 1,000 steps), so the checkpoint carries the conserved liquid
        rc, _, err = raw("repose", "--w", "1%", *TINY, "--no-render", "--liquid", "conserved", "--out", run_dir,
                         "--from-packing", packing, "--stop-at-step", str(packed_steps + 3000))
        check(rc == 130, f"{rc} {err[-400:]}")
        rc, out, err = raw("repose", "--resume", run_dir, "--no-render")
        check(rc == 0, err[-400:])
        resumed = json.loads(out)
    eq5, cons = runs["eq5"], runs["conserved"]
    check(_paths(eq5) == _paths(cons), f"keys differ: {sorted(_paths(eq5) ^ _paths(cons))}")
    check(eq5["card"]["liquid"]["model"] == "eq5" and cons["card"]["liquid"]["model"] == "conserved", cons["card"])
    le, lc = eq5["liquid"], cons["liquid"]
    check(le["model"] == "eq5" and lc["model"] == "conserved", (le, lc))
    check(all(le[k] is None for k in ("free_m3", "removed_m3", "formations", "ruptures")), le)
    put_in = 0.01 * cons["phases"]["packed_mass_kg"] / 1000.0  # w m_s / rho_w
    for l in (le, lc):
        check(abs(l["initial_m3"] - put_in) <= 1e-12 * put_in, (l["initial_m3"], put_in))
    check(lc["formations"] > 100 and lc["ruptures"] > 10, lc)
    # the rupture log, both models: ruptures at L_r, each dissipating a positive energy; under
    # conserved they are among the rupture events (which also count bridges dropped at the rim)
    for l in (le, lc):
        check(l["criterion_ruptures"] > 10 and l["rupture_energy_J"] > 0, l)
    check(lc["criterion_ruptures"] <= lc["ruptures"], lc)
    # every bridge ending of the conserved model is a rupture at L_r or a wall bridge dropped
    # before it (no bead removed, the liquid never switched off), each drop with its energy
    for l in (le, lc):
        check(l["dropped_bridges"] > 0 and l["dropped_energy_J"] > 0, l)
    if lc["removed_m3"] == 0:
        check(lc["criterion_ruptures"] + lc["dropped_bridges"] == lc["ruptures"], lc)
    check(lc["total_liquid_m3"] == lc["free_m3"] + lc["in_bridges_m3"], lc)
    check(abs(lc["total_liquid_m3"] + lc["removed_m3"] - lc["initial_m3"]) <= 1e-12 * lc["initial_m3"], lc)
    for k in ("alpha_deg", "steps", "particles", "liquid"):
        check(resumed[k] == cons[k], k)
    rc, out, err = raw("repose", "--w", "1%", "--liquid", "wet")
    check(rc == 2 and out == "" and "--liquid" in err and "eq5" in err and "conserved" in err, err)


@case
def repose_viscosity_and_receding_angle():
    # --viscosity (units Pa.s, mPa.s, cP; a plain number is Pa s; default 0: off) and
    # --receding-angle (needs a unit; default: --theta, no hysteresis) are in the card; a tiny
    # wet run with both finishes with the card's values in its result; bad values and a dt beyond
    # the viscous bound are refused in one line naming the parameter.
    deg = math.pi / 180
    default = _packed_card()["liquid"]
    check(default["viscosity_Pa_s"] == 0 and default["viscous_min_gap_ratio"] == 1e-3, default)
    check(default["receding_theta_rad"] == default["theta_rad"], default)
    cards = [_packed_card("--viscosity", v, "--theta", "40deg", "--receding-angle", a)["liquid"]
             for v, a in [("1mPa.s", "15deg"), ("0.001", "15 deg"), ("1 cP", "15deg"), ("1e-3Pa*s", "15deg")]]
    for c in cards:
        check(c == cards[0], f"unit spellings differ: {c} vs {cards[0]}")
    c = cards[0]
    check(c["viscosity_Pa_s"] == 1e-3, c)  # 1 mPa s: 1 / 1e3, correctly rounded
    check(abs(c["receding_theta_rad"] - 15 * deg) <= 1e-16 and abs(c["receding_theta_deg"] - 15) <= 1e-13, c)
    check(abs(c["theta_deg"] - 40) <= 1e-13, c)
    # the tiny heap is two beads high (alpha_deg is no angle), but each option changes the run;
    # each is run on its own (the tiny deposit with both is too flat for metric A to fit), all
    # from one settled packing (the three options act after the settle)
    results = {}
    with tempfile.TemporaryDirectory() as d:
        packing = os.path.join(d, "packing.bin")
        rc, _, err = raw("repose", "--w", "1%", *TINY, "--no-render", "--packing-only", "--save-packing", packing)
        check(rc == 0, err[-400:])
        for name, extra in [("plain", []), ("viscous", ["--viscosity", "1mPa.s"]), ("theta", ["--theta", "30deg"]),
                            ("hysteresis", ["--theta", "30deg", "--receding-angle", "10deg"])]:
            rc, out, err = raw("repose", "--w", "1%", *TINY, "--no-render", "--from-packing", packing, *extra)
            check(rc == 0, f"{extra}: {err[-400:]}")
            results[name] = json.loads(out)
    v, h = results["viscous"], results["hysteresis"]
    check(v["card"]["liquid"]["viscosity_Pa_s"] == 1e-3 and v["liquid"]["bridges"] > 0, v["liquid"])
    check(abs(h["card"]["liquid"]["receding_theta_deg"] - 10) <= 1e-13, h["card"]["liquid"])
    check(v["alpha_deg"] != results["plain"]["alpha_deg"], "--viscosity changed nothing")
    check(h["alpha_deg"] != results["theta"]["alpha_deg"], "--receding-angle changed nothing")
    # bad input: one line naming the parameter, its value and the range
    expect_bad_input(["repose", "--w", "1%", *TINY, "--viscosity", "-1mPa.s"], "viscosity", "-0.001", "[0, inf)")
    expect_bad_input(["repose", "--w", "1%", "--viscosity", "1 parsec"], "viscosity", "parsec", "mPa.s")
    expect_bad_input(["repose", "--w", "1%", "--receding-angle", "15"], "receding-angle")  # an angle needs its unit
    expect_bad_input(["repose", "--w", "1%", *TINY, "--theta", "20deg", "--receding-angle", "30deg"],
                     "receding_contact_angle", None, "[0, 0.349")
    # 100 mPa s at the default dt of 1e-5 s is beyond the explicit bound for 1 mm beads
    expect_bad_input(["repose", "--w", "1%", "--viscosity", "100mPa.s"], "invalid dt", None, "viscosity = 0.1 Pa s")


@case
def repose_dt_after_settle():
    # --dt-after-settle (a time; default: --dt) is in the card's run object; zero, negative or
    # beyond the beads' stability bound is refused in one line naming the parameter, before the
    # run starts. Its physics (the later phases step with it, branching, resume) is tested in
    # tests/dem_analysis/packing_branch.test.cpp.
    run = _packed_card()["run"]
    check(run["dt_after_settle_s"] == run["dt_s"] == 2e-5, run)
    check(_packed_card("--dt-after-settle", "10us")["run"]["dt_after_settle_s"] == 1e-5, "10us")
    expect_bad_input(["repose", "--w", "1%", *TINY, "--dt-after-settle", "0"], "dt-after-settle", "0", "(0, inf)")
    expect_bad_input(["repose", "--w", "1%", *TINY, "--no-render", "--dt-after-settle", "1ms"], "dt_after_settle", "0.001", "critical step")
    # --rest-hold (a time; default 0.1 s, the card's rest_hold): in the card's procedure object,
    # and a negative hold refused naming the parameter
    check(_packed_card()["procedure"]["rest_hold_s"] == 0.02, "the tiny card's --rest-hold 0.02")
    check(_packed_card("--rest-hold", "50ms")["procedure"]["rest_hold_s"] == 0.05, "--rest-hold 50ms")
    expect_bad_input(["repose", "--w", "1%", *TINY, "--rest-hold", "-1s"], "rest_hold", "-1", "[0, inf)")


# ---- force: validity warning; CSV carries the JSON's fields -----------------------------------

def _validity(text):
    """(v_min, v_max, uses R2, theta_max_deg) stated in a law's validity text (None: not stated)."""
    vmin = vmax = tmax = None
    r2 = False
    m = re.search(r"V/R(2?)\^3 <= ~?([0-9.e-]+)", text)
    if m:
        r2, vmax = m.group(1) == "2", float(m.group(2))
    m = re.search(r"V/R(2?)\^3 in ~?\[([0-9.e-]+), ([0-9.e-]+)\]", text)
    if m:
        r2, vmin, vmax = m.group(1) == "2", float(m.group(2)), float(m.group(3))
    m = re.search(r"theta <=? ([0-9.]+) deg", text)
    if m:
        tmax = float(m.group(1))
    return vmin, vmax, r2, tmax


@case
def force_warns_outside_the_stated_validity():
    # The example: willett_numeric (stated V/R^3 <= 0.1, theta <= 50 deg) at theta =
    # 70 deg, V/R^3 = 0.5 (R = 1 mm: V = 0.5 mm^3): a one-line warning naming both, exit 0,
    # within_validity false. Inside: no warning, true.
    args = ["force", "--law", "willett_numeric", "--r1", "1mm", "--r2", "1mm", "--gap", "10um", "--volume",
            "0.5mm3", "--gamma", "72mN/m", "--theta", "70deg"]
    rc, out, err = run(*args)
    check(rc == 0 and err.count("\n") == 1 and "warning" in err, f"{rc} {err!r}")
    check("V/R^3 = 0.5 > 0.1" in err and "theta = 70 deg > 50 deg" in err and "willett_numeric" in err, err)
    check(json.loads(out)["within_validity"] is False, out)
    j = run_json(*with_opt(with_opt(args, "--volume", "0.05mm3"), "--theta", "20deg"))
    check(j["within_validity"] is True, j)
    # Every law, on a grid around its limits, against the limits read here from `capillary laws`.
    laws = {l["name"]: _validity(l["validity"]) for l in run_json("laws")["laws"]}
    check(laws["willett_numeric"] == (None, 0.1, False, 50.0), laws["willett_numeric"])
    check(sum(1 for v in laws.values() if v != (None, None, False, None)) >= len(laws) - 1,
          f"laws without a stated numeric validity: {laws}")
    rows = []
    for r2 in ["1e-3", "2e-3", ""]:
        for ratio in [5e-5, 0.05, 0.2]:
            for th in [0, 45, 60, 89]:
                rows.append((1e-3, r2, 1e-5, ratio * 1e-9, 0.072, th))
    text = "r1,r2,gap,volume,gamma,theta_deg\n" + "".join(f"{a!r},{b},{c!r},{v!r},{g!r},{t}\n"
                                                          for a, b, c, v, g, t in rows)
    for name, (vmin, vmax, uses_r2, tmax) in laws.items():
        rc, out, err = run("force", "--law", name, "--csv", "-", stdin=text)
        if rc == 1:  # a law non-finite somewhere on the grid: the CLI refuses (cli:force_every_law...)
            continue
        check(rc == 0, f"{name}: {rc} {err!r}")
        n_out = 0
        for row, line in zip(rows, out.splitlines()[1:]):
            r1, r2, V, th = row[0], (float(row[1]) if row[1] else None), row[3], row[5]
            R = r2 if uses_r2 else (2 * r1 if r2 is None else 2 * r1 * r2 / (r1 + r2))  # Eq. 3's R
            outside = th > (tmax if tmax is not None else math.inf)
            if R is not None:
                outside |= vmax is not None and V / R ** 3 > vmax
                outside |= vmin is not None and V / R ** 3 < vmin
            n_out += outside
            check(line.split(",")[10] == json.dumps(not outside), f"{name} {row}: within_validity {line}")
        check((n_out > 0) == ("warning" in err), f"{name}: {n_out} rows outside, stderr {err!r}")
        if n_out:
            check(f"{n_out} of {len(rows)} rows outside" in err and err.count("\n") == 1, err)


@case
def meniscus_csv_carries_the_json_fields():
    # Each result field of the JSON (its top level but inputs, version, profile_csv) is a CSV
    # column, with the same value (null: an empty cell).
    rows = [("0.001", "0.001", "1e-5", "5e-12", "0.072", "20"), ("0.001", "", "2e-5", "5e-12", "0.072", "10"),
            ("0.001", "0.001", "1e-3", "5e-12", "0.072", "20")]  # beyond rupture: no_solution
    text = "r1,r2,gap,volume,gamma,theta_deg\n" + "".join(",".join(r) + "\n" for r in rows)
    rc, out, err = run("meniscus", "--csv", "-", stdin=text)
    check(rc == 0, err)
    lines = out.splitlines()
    header = lines[0].split(",")
    for row, line in zip(rows, lines[1:]):
        cells = dict(zip(header, line.split(",")))
        args = ["meniscus", "--r1", row[0], "--gap", row[2], "--volume", row[3], "--gamma", row[4],
                "--theta", row[5] + "deg"] + (["--r2", row[1]] if row[1] else ["--wall"])
        j = run_json(*args)
        fields = [k for k in j if k not in ("version", "inputs", "profile_csv")]
        for k in fields:
            check(k in cells, f"CSV lacks {k}")
            v = j[k]
            # (free text: the unquoted CSV turns commas into semicolons)
            expect = "" if v is None else (v.replace(",", ";") if isinstance(v, str) else json.dumps(v))
            got = cells[k]
            if isinstance(v, float) and got:
                check(float(got) == v, f"{k}: CSV {got} vs JSON {v!r}")
            else:
                check(got == str(expect), f"{k}: CSV {got!r} vs JSON {expect!r}")


# ---- the deposit PNG: no shell, found relative to the executable -------------------------------

FAKE_RENDERER = """#!/usr/bin/env python3
import json, os, sys
# records how it was called, writes a stand-in PNG
json.dump(sys.argv[1:], open(os.environ["FAKE_RENDER_LOG"], "w"))
open(os.path.join(sys.argv[1], "deposit.png"), "wb").write(b"\\x89PNG fake")
"""


@case
def deposit_png_without_a_shell():
    # The renderer gets its arguments as a vector: a run directory whose name has spaces,
    # quotes and $ reaches it unchanged (a shell string would break or run it). It is found
    # next to a copied executable's ../share/capillary/, as an installed one is.
    with tempfile.TemporaryDirectory() as d:
        prefix = os.path.join(d, "prefix")
        os.makedirs(os.path.join(prefix, "bin"))
        os.makedirs(os.path.join(prefix, "share", "capillary"))
        exe = os.path.join(prefix, "bin", "capillary")
        shutil.copy2(cli_test.BIN, exe)
        script = os.path.join(prefix, "share", "capillary", "render_deposit.py")
        with open(script, "w") as f:
            f.write(FAKE_RENDERER)
        log = os.path.join(d, "argv.json")
        out_dir = os.path.join(d, "it's a \"run\" $HOME `x`")
        p = subprocess.run([exe, "repose", "--w", "1%", *TINY, "--out", out_dir], capture_output=True, text=True,
                           timeout=300, env=dict(os.environ, FAKE_RENDER_LOG=log, CAPILLARY_RENDER_SCRIPT=""))
        check(p.returncode == 0, p.stderr[-500:])
        argv = json.load(open(log))
        check(argv[0] == out_dir and argv[1] == "--title" and argv[2].startswith("w = 1 %"), argv)
        j = json.loads(p.stdout)
        check(j["png"] == os.path.join(out_dir, "deposit.png") and os.path.exists(j["png"]), j["png"])
        # No renderer anywhere: a warning that says what to do, the run still succeeds, png null.
        os.unlink(script)
        p = subprocess.run([exe, "repose", "--resume", out_dir], capture_output=True, text=True, timeout=300,
                           env=dict(os.environ, CAPILLARY_RENDER_SCRIPT=""))
        check(p.returncode == 0 and json.loads(p.stdout)["png"] is None, p.stderr)
        check("render_deposit.py not found" in p.stderr and "CAPILLARY_RENDER_SCRIPT" in p.stderr, p.stderr)
        # The build tree's copy beside the binary is the real renderer (matplotlib): if this
        # Python has matplotlib, it draws a real PNG.
        beside = os.path.join(os.path.dirname(cli_test.BIN), "render_deposit.py")
        check(os.path.exists(beside), f"no renderer copied beside the built binary: {beside}")
        with open(beside) as f:  # the CLI runs the (executable) script by its #! line
            interpreter = f.readline()[2:].split()
        have_mpl = subprocess.run(interpreter + ["-c", "import matplotlib"], capture_output=True).returncode == 0
        if have_mpl:
            p = subprocess.run([cli_test.BIN, "repose", "--resume", out_dir], capture_output=True, text=True,
                               timeout=300, env=dict(os.environ, CAPILLARY_RENDER_SCRIPT=""))
            check(p.returncode == 0 and json.loads(p.stdout)["png"], p.stderr[-500:])
            with open(os.path.join(out_dir, "deposit.png"), "rb") as f:
                check(f.read(8) == b"\x89PNG\r\n\x1a\n", "not a PNG")
        else:
            print(f"NOTE: {interpreter} has no matplotlib; the real renderer was not run")


def set_binary(path):
    cli_test.set_binary(path)


def main(argv):
    return run_cases(argv, CASES, __doc__, set_binary)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
