#!/usr/bin/env python3
"""Tests of `capillary meniscus`. Usage: cli_meniscus_test.py CLI CASE | --list.

Reference values are invariants of the exact solution (the two force evaluations agree, the
volume is the requested one, F/(gamma R) is scale-free), not copies of the program's output."""
import json, math, os, subprocess, sys, tempfile

def run(cli, *args, ok=True):
    p = subprocess.run([cli, "meniscus", *args], capture_output=True, text=True, timeout=550)
    if ok and p.returncode != 0:
        raise AssertionError(f"exit {p.returncode}: {p.stderr}")
    return p

def check(cond, what):
    if not cond:
        print("FAIL " + what)
        sys.exit(1)

BASE = ["--r1", "1mm", "--r2", "1mm", "--gap", "10um", "--volume", "5nL", "--theta", "20deg", "--gamma", "72mN/m"]

def case_single(cli):
    j = json.loads(run(cli, *BASE, "--no-rupture").stdout)
    check(j["status"] == "success", "status success")
    for k in ("force_N", "force_contact_line_N", "pressure_Pa", "half_filling_angle_1_rad", "neck_radius_m", "volume_m3"):
        check(isinstance(j[k], float) and math.isfinite(j[k]), k + " finite")
    check(abs(j["force_N"] / j["force_contact_line_N"] - 1) < 1e-8, "neck and contact-line forces agree (1e-8)")
    check(abs(j["volume_m3"] / 5e-12 - 1) < 1e-8, "volume is the requested one (1e-8)")
    check(j["pressure_Pa"] < 0, "suction in a small concave bridge")
    # symmetric bridge: both half-filling angles equal
    check(abs(j["half_filling_angle_1_rad"] / j["half_filling_angle_2_rad"] - 1) < 1e-8, "psi1 == psi2")

def case_scaling(cli):
    # F/(gamma R) depends only on V/R^3, h/R, theta: scale lengths by 10, gamma by 0.5.
    a = json.loads(run(cli, *BASE, "--no-rupture").stdout)
    b = json.loads(run(cli, "--r1", "10mm", "--r2", "10mm", "--gap", "100um", "--volume", "5000nL",
                       "--theta", "20deg", "--gamma", "36mN/m", "--no-rupture").stdout)
    check(abs((b["force_N"] / (0.036 * 1e-2)) / (a["force_N"] / (0.072 * 1e-3)) - 1) < 1e-8, "scaling")

def case_wall_and_rupture(cli):
    j = json.loads(run(cli, "--r1", "1mm", "--wall", "--gap", "0", "--volume", "1nL", "--theta", "0deg",
                       "--gamma", "72mN/m").stdout)
    check(j["status"] == "success", "plate status")
    check(j["rupture_status"] == "success" and j["rupture_distance_m"] > 0, "rupture computed")
    # zero gap, small volume (V/R^3 = 1e-3): close to 4 pi R gamma (within 6 %, the O(psi) correction)
    check(abs(j["force_N"] / (4 * math.pi * 1e-3 * 0.072) - 1) < 0.06, "plate zero-gap force ~ 4 pi R gamma")
    beyond = json.loads(run(cli, "--r1", "1mm", "--wall", "--gap", str(1.05 * j["rupture_distance_m"]),
                            "--volume", "1nL", "--theta", "0deg", "--gamma", "72mN/m", "--no-rupture").stdout)
    check(beyond["status"] == "no_solution", "beyond rupture: no_solution")
    check(beyond["force_N"] is None, "no NaN: null force beyond rupture")

def case_invalid(cli):
    p = run(cli, "--r1", "1mm", "--r2", "1mm", "--gap", "10um", "--volume", "-5nL", "--theta", "20deg",
            "--gamma", "72mN/m", ok=False)
    check(p.returncode == 2 and "volume" in p.stderr, "bad volume -> exit 2 naming the parameter")
    p = run(cli, "--r1", "1mm", "--r2", "1mm", "--gap", "10um", "--volume", "5nL", "--theta", "95deg",
            "--gamma", "72mN/m", ok=False)
    check(p.returncode == 2 and "theta" in p.stderr, "bad theta -> exit 2")

def case_csv_and_profile(cli):
    with tempfile.TemporaryDirectory() as d:
        f = os.path.join(d, "in.csv")
        with open(f, "w") as o:
            o.write("r1,r2,gap,volume,gamma,theta_deg\n1e-3,1e-3,1e-5,5e-12,0.072,20\n1e-3,,0,1e-12,0.072,0\n"
                    "1e-3,1e-3,1e-3,5e-12,0.072,20\n")
        p = run(cli, "--csv", f, "--no-rupture")
        lines = p.stdout.strip().splitlines()
        # the result columns first as before, then the rest of the JSON's fields (conventions_test.py)
        check("force_N,force_contact_line_N,pressure_Pa,rupture_distance_m,half_filling_angle_1_rad,"
              "neck_radius_m,volume_m3,status,rupture_status," in lines[0], "csv header")
        st = lines[0].split(",").index("status")
        status = [l.split(",")[st] for l in lines[1:4]]
        check(status[:2] == ["success", "success"], "csv rows solved")
        check(status[2] == "no_solution", "impossible bridge row: status, empty numbers")
        single = json.loads(run(cli, *BASE, "--no-rupture").stdout)
        check(abs(float(lines[1].split(",")[6]) / single["force_N"] - 1) < 1e-12, "csv == single force")
        prof = os.path.join(d, "p.csv")
        run(cli, *BASE, "--no-rupture", "--profile", prof)
        rows = open(prof).read().strip().splitlines()
        check(rows[0] == "s_m,r_m,z_m,alpha_rad" and len(rows) > 3, "profile written")

CASES = {n[5:]: f for n, f in globals().items() if n.startswith("case_")}

if __name__ == "__main__":
    if sys.argv[1:] == ["--list"]:
        print(";".join(CASES))
        sys.exit(0)
    cli, name = sys.argv[1], sys.argv[2]
    try:
        CASES[name](cli)
    except AssertionError as e:
        print("FAIL " + str(e))
        sys.exit(1)
    print("ok " + name)
