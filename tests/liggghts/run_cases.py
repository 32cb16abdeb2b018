#!/usr/bin/env python3
"""LIGGGHTS runs of the fix `capillary`, each checked by the checker program (check.cpp).

Usage: run_cases.py --list
       run_cases.py CASE ENGINE CHECKER MPIEXEC INPUT_DIR WORK_DIR
Exit 0 pass, 1 fail, 77 skip (with the reason printed)."""
import os
import shutil
import subprocess
import sys

# the two-sphere input's fluid and particles (examples/liggghts/in.two_spheres)
TWO = ["0.072", "20", "0.01", "2500", "1000"]  # gamma, theta_deg, w, rho_s, rho_w

# both spheres move right; on 2 ranks the pair straddles x = 0.002, then both particles migrate
MIGRATE = {"vleft": "3.0", "vright": "3.6", "steps": "1300", "xhi": "0.008"}

# the wet packing slower (components up to 0.3 m/s) and longer: bridges hold for hundreds of steps
SLOW = {"vmax": "0.3", "steps": "2000"}

# viscous bridges and hysteresis (two_spheres: examples/liggghts/in.two_spheres). Sphere 2
# wiggles along x: the gap A sin(2 pi t / T) from contact (A = 0.2 mm, T = 1.7 ms: 800 steps are
# 0.47 T, so the gap grows for 425 steps, then shrinks for 375 and stays > 0; peak speed 0.74
# m/s), sphere 1 spins about z in place (period 10 ms: 0.63 m/s at the mid-gap point) or slides
# along y at 0.3 m/s. eta = 0.05 Pa s is the largest viscosity the DEM's explicit bound lets
# these beads run at dt = 1e-6 s (dt c_max / m* = 0.09 of the 0.1 allowed); the viscous
# normal force is then of the capillary force's size (0.3-2 mN). theta 40 / receding 10 deg:
# the toroidal force differs by at least 22 % between the two angles at every bridged step (the
# checker prints the least difference).
WIGGLE = {"wiggle": "0.0002", "period": "0.0017"}
VISCOUS = {"viscosity": "0.05", **WIGGLE}
HYSTERESIS = {"theta": "40", "receding": "10"}

# the conserved liquid (fix capillary's `liquid conserved`): the two-sphere pull with the default
# bounds (f_max = 0.25 caps the bridge at a quarter of the two spheres' liquid), and sphere 2
# smaller (r = 0.8 mm) with f_max = 1 (all the liquid of both, MercuryDPM's rule): unequal draws and
# the radius-weighted return
CONSERVED = {"conserved": "1"}
CONSERVED_UNEQUAL = {"conserved": "1", "fmax": "1", "d2": "0.0016", "x2": "0.0008"}

CASES = {
    # name: list of (ranks, input, variables) runs, then the checks
    "two_spheres_toroidal": ([(1, "in.two_spheres", {})], [("two_spheres", 0, "toroidal")]),
    "two_spheres_soulie": ([(1, "in.two_spheres", {"law": "soulie"})], [("two_spheres", 0, "soulie")]),
    "two_spheres_2_ranks": ([(1, "in.two_spheres", {}), (2, "in.two_spheres", {})],
                            [("two_spheres", 1, "toroidal"), ("same", 0, 1)]),
    # both spheres move, the bridged pair crosses the rank boundary (particle migration)
    "two_spheres_migrate": ([(1, "in.two_spheres", MIGRATE),
                             (2, "in.two_spheres", MIGRATE)],
                            [("two_spheres", 1, "toroidal"), ("same", 0, 1)]),
    "wet_packing_2_ranks": ([(2, "in.wet_packing", {})], [("liquid", 0)]),
    # the bridges kept in list order between rebuilds (a few rebuilds in 2,000 steps) against
    # the lists rebuilt every step (every step from the bridges stored by partner tag), on 1
    # and 2 ranks
    "wet_packing_kept_lists": ([(1, "in.wet_packing", SLOW), (1, "in.wet_packing", dict(SLOW, neighcheck="yes")),
                                (2, "in.wet_packing", dict(SLOW, neighcheck="yes"))],
                               [("liquid", 1), ("liquid", 2), ("same_bridges", 0, 1), ("same_bridges", 0, 2)]),
    # liquid conserved: formation by rule F, rupture by rule R, on 1 and 2 ranks (the spheres
    # on different ranks: each rank takes the draw from its own sphere only)
    "conserved_two_spheres": ([(1, "in.two_spheres", CONSERVED), (2, "in.two_spheres", CONSERVED)],
                              [("conserved_pair", 0, "0.25", "0.01"), ("conserved_pair", 1, "0.25", "0.01"),
                               ("same", 0, 1)]),
    "conserved_two_spheres_unequal": ([(1, "in.two_spheres", CONSERVED_UNEQUAL),
                                       (2, "in.two_spheres", CONSERVED_UNEQUAL)],
                                      [("conserved_pair", 0, "1", "0.01"), ("conserved_pair", 1, "1", "0.01"),
                                       ("same", 0, 1)]),
    # f_max = 1 with equal spheres: the bridge takes all the liquid, 2 V_i, Eq. 5's volume for a lone
    # pair, so it ruptures at the neighbour reach itself (the largest rupture distance): the
    # return must not be lost at the reach
    "conserved_two_spheres_all": ([(1, "in.two_spheres", dict(CONSERVED, fmax="1"))],
                                  [("conserved_pair", 0, "1", "0.01")]),
    # the bridged pair crosses the rank boundary, then both spheres migrate with their free liquid
    "conserved_two_spheres_migrate": ([(2, "in.two_spheres", dict(MIGRATE, **CONSERVED))],
                                      [("conserved_pair", 0, "0.25", "0.01")]),
    # the wet packing: lists rebuilt every step on 1 and 2 ranks, and kept between rebuilds on 2
    # ranks; total conserved, liquid moved; the same bridges on 1 and 2 ranks
    "conserved_wet_packing": ([(1, "in.wet_packing", CONSERVED), (2, "in.wet_packing", CONSERVED),
                               (2, "in.wet_packing", dict(SLOW, neighcheck="yes", **CONSERVED))],
                              [("conserved_liquid", 0), ("conserved_liquid", 1), ("conserved_liquid", 2),
                               ("same_bridges", 0, 1)]),
    # particle-wall bridges (wall_bridges yes): one sphere pulled off the plane z = 0 / off the
    # inner surface of the cylinder R = 5 mm (examples/liggghts/in.sphere_wall)
    "sphere_plane": ([(1, "in.sphere_wall", {})], [("sphere_wall", 0, "toroidal", "plane", "0")]),
    "sphere_plane_soulie": ([(1, "in.sphere_wall", {"law": "soulie"})],
                            [("sphere_wall", 0, "soulie", "plane", "0")]),
    "sphere_cylinder": ([(1, "in.sphere_wall", {"cylinder": "1"})],
                        [("sphere_wall", 0, "toroidal", "cylinder", "0.005")]),
    # liquid conserved, rule W: the bridge draws from the sphere only and gives it all back
    "conserved_sphere_plane": ([(1, "in.sphere_wall", CONSERVED)],
                               [("sphere_wall_conserved", 0, "toroidal", "plane", "0", "0.25", "0.01")]),
    "conserved_sphere_cylinder": ([(1, "in.sphere_wall", dict(CONSERVED, cylinder="1"))],
                                  [("sphere_wall_conserved", 0, "toroidal", "cylinder", "0.005", "0.25", "0.01")]),
    # the same with the cylinder's group left while bridged (the edge z = 10 m/s t passes the
    # centre, z = 2 mm, at step 200: out of the group from step 201 on, gap 0.2 mm, L_r 0.35 mm):
    # the liquid must come back then
    "conserved_sphere_cylinder_release": ([(1, "in.sphere_wall", dict(CONSERVED, cylinder="1", release="10"))],
                                          [("sphere_wall_conserved", 0, "toroidal", "cylinder", "0.005", "0.25",
                                            "0.01", "10")]),
    # moving_* checks: law, theta, receding, viscosity, min gap, what the run must cover
    # the viscous force alone: sphere 2 away and back, sphere 1 spinning
    "two_spheres_viscous": ([(1, "in.two_spheres", dict(VISCOUS, spin="0.01"))],
                            [("moving_pair", 0, "toroidal", "20", "20", "0.05", "0.001", "approach,tangential")]),
    # both, sphere 1 sliding, on 1 and 2 ranks (the pair straddles the ranks' boundary: the
    # ghost's velocity enters the gap rate and the mid-gap velocity on each rank)
    "two_spheres_viscous_2_ranks": ([(1, "in.two_spheres", dict(VISCOUS, **HYSTERESIS, vyleft="0.3")),
                                     (2, "in.two_spheres", dict(VISCOUS, **HYSTERESIS, vyleft="0.3"))],
                                    [("moving_pair", 1, "toroidal", "40", "10", "0.05", "0.001",
                                      "approach,tangential"), ("same", 0, 1)]),
    # hysteresis alone: the receding angle while the gap grows, the advancing one while it shrinks
    "two_spheres_hysteresis": ([(1, "in.two_spheres", dict(HYSTERESIS, **WIGGLE))],
                               [("moving_pair", 0, "toroidal", "40", "10", "0", "0.001", "approach")]),
    # a bridge formed at contact and pulled apart (1 m/s): receding angle's force throughout, and
    # the rupture at the receding angle's distance (Lian: (1 + theta_r/2) V^(1/3), 0.65 mm
    # against 0.80 mm with theta_a: 645 stretched steps)
    "two_spheres_hysteresis_pull": ([(1, "in.two_spheres", dict(HYSTERESIS, steps="900"))],
                                    [("moving_pair", 0, "toroidal", "40", "10", "0", "0.001", "rupture")]),
    # a sphere pulled off the plane (1 m/s) sliding along it (0.3 m/s), viscous and hysteretic
    "sphere_plane_viscous": ([(1, "in.sphere_wall", dict(HYSTERESIS, viscosity="0.05", vy="0.3"))],
                             [("moving_wall", 0, "toroidal", "40", "10", "0.05", "0.001", "plane", "0", "0,0,0",
                               "rupture,tangential")]),
    "sphere_cylinder_viscous": ([(1, "in.sphere_wall", dict(HYSTERESIS, cylinder="1", viscosity="0.05", vy="0.3"))],
                                [("moving_wall", 0, "toroidal", "40", "10", "0.05", "0.001", "cylinder", "0.005",
                                  "0,0,0", "rupture,tangential")]),
    # the same with the wall moving in its surface at 0.2 m/s: the plane along x (its `shear`
    # keyword), the cylinder along z (set by fix_modify wall_shear after the fix's definition)
    "sphere_plane_viscous_shear": ([(1, "in.sphere_wall", dict(HYSTERESIS, viscosity="0.05", vy="0.3", shear="0.2"))],
                                   [("moving_wall", 0, "toroidal", "40", "10", "0.05", "0.001", "plane", "0",
                                     "0.2,0,0", "rupture,tangential")]),
    "sphere_cylinder_viscous_shear": ([(1, "in.sphere_wall", dict(HYSTERESIS, cylinder="1", viscosity="0.05",
                                                                   vy="0.3", shear="0.2", shear_by_modify="1"))],
                                      [("moving_wall", 0, "toroidal", "40", "10", "0.05", "0.001", "cylinder",
                                        "0.005", "0,0,0.2", "rupture,tangential")]),
}
# bad input: the run must stop with a LIGGGHTS error naming the keyword (in.two_spheres unless
# the entry names another input)
ERRORS = {
    "error_law": ({"law": "no_such_law"}, "fix capillary: law: invalid law = 'no_such_law': valid values are toroidal"),
    "error_theta": ({"theta": "95"}, "fix capillary: theta = 95.000000 deg: valid range is [0, 90)"),
    "error_wall_bridges": ({"wall_bridges": "yes"}, "fix capillary: wall_bridges yes needs the walls' geometry"),
    "error_viscosity": ({"viscosity": "-0.001"}, "fix capillary: viscosity = -0.001000 Pa s: must be >= 0"),
    "error_viscous_min_gap": ({"viscous_min_gap": "1.5"},
                              "fix capillary: viscous_min_gap = 1.500000: valid range is (0, 1)"),
    "error_receding_theta": ({"receding": "30"},
                             "fix capillary: receding_theta = 30.000000 deg: valid range is [0, theta = 20.000000]"),
    # eta = 0.1 Pa s at dt = 1e-6 s: dt c_max / m* = 0.18 > 0.1 (the largest dt is 5.56e-7 s)
    "error_viscous_dt": ({"viscosity": "0.1"}, "fix capillary: invalid dt (for the viscous bridge force with viscosity"),
    "error_wall_shear_normal": ({"shear": "0.1", "shear_normal": "1"},
                                "fix capillary: wall zplane shear DIM = z: along the plane's normal", "in.sphere_wall"),
    "error_wall_shear_index": ({"shear": "0.1", "shear_by_modify": "1", "shear_wall": "2"},
                               "fix capillary: fix_modify wall_shear K = '2': valid range is 1..1", "in.sphere_wall"),
    # without pair gran, which would refuse the missing ghost velocities itself
    "error_ghost_velocity": ({"viscosity": "0.05", "ghostvel": "no", "contacts": "0"},
                             "fix capillary: viscosity > 0 or receding_theta < theta needs the ghost particles' "
                             "velocities"),
    "error_liquid": ({"conserved": "1", "liquid": "migrating"},
                     "fix capillary: liquid = 'migrating': valid values are eq5, conserved"),
    "error_bridge_max_fraction": ({"conserved": "1", "fmax": "1.5"},
                                  "fix capillary: bridge_max_fraction = 1.500000: valid range is (0, 1]"),
    "error_bridge_min_fraction": ({"conserved": "1", "fmin": "0.5"},
                                  "fix capillary: bridge_min_fraction = 0.500000: valid range is [0, "
                                  "bridge_max_fraction = 0.250000]"),
    # the bounds given with liquid eq5 (in.two_spheres -var conserved 2)
    "error_bounds_eq5": ({"conserved": "2"}, "fix capillary: bridge_max_fraction given with liquid eq5: the bounds "
                                             "belong to liquid conserved"),
    # the same bad law with LIGGGHTS's random "Tip of the day" forced (liggghts.asan.supp): the
    # error must still reach the output, and the tip's line (the text of a freed string, then
    # "(fix_capillary.cpp:LINE)" as on the ERROR line) must follow to show the path was taken
    "error_law_tip_of_the_day": ({"law": "no_such_law"},
                                 "fix capillary: law: invalid law = 'no_such_law': valid values are toroidal"),
}
# the cases run with rand() returning 1 (the library built from tip_of_the_day_rand.cpp, its
# path in the environment variable CAPILLARY_TIP_RAND)
FORCED_TIP = {"error_law_tip_of_the_day"}


def run(engine, mpiexec, ranks, input_path, variables, dump, printfile, log):
    cmd = [engine, "-in", input_path, "-log", log, "-screen", "none",
           "-var", "dump", "1", "-var", "dumpfile", dump, "-var", "printfile", printfile]
    for k, v in variables.items():
        cmd += ["-var", k, v]
    if ranks > 1:
        cmd = [mpiexec, "--oversubscribe", "-np", str(ranks)] + cmd
    r = subprocess.run(cmd, capture_output=True, text=True, errors="replace")
    if r.returncode != 0:
        print("FAIL run:", " ".join(cmd))
        print(r.stdout[-3000:], r.stderr[-3000:])
        if os.path.exists(log):
            print(open(log, errors="replace").read()[-3000:])
        sys.exit(1)


def main():
    if sys.argv[1:] == ["--list"]:
        print(";".join(list(CASES) + list(ERRORS)))
        return 0
    case, engine, checker, mpiexec, input_dir, work = sys.argv[1:7]
    if case in ERRORS:
        variables, message, *other = ERRORS[case]
        cmd = [engine, "-in", os.path.join(input_dir, other[0] if other else "in.two_spheres"), "-log", "none"]
        for k, v in variables.items():
            cmd += ["-var", k, v]
        os.makedirs(work, exist_ok=True)
        env = dict(os.environ)
        if case in FORCED_TIP:
            env["LD_PRELOAD"] = os.environ["CAPILLARY_TIP_RAND"]
        r = subprocess.run(cmd, capture_output=True, text=True, errors="replace", cwd=work, env=env)
        out = r.stdout + r.stderr
        tip_ok = case not in FORCED_TIP or out.count("fix_capillary.cpp:") >= 2
        if r.returncode != 0 and "ERROR: " + message in out and tip_ok:
            print("stopped with:", message)
            return 0
        if not tip_ok:
            print("FAIL no line after the ERROR line: the forced 'Tip of the day' was not taken; LD_PRELOAD =",
                  env["LD_PRELOAD"])
        print("FAIL expected a LIGGGHTS error containing:", message)
        print("exit code", r.returncode, r.stdout[-2000:], r.stderr[-2000:])
        return 1
    runs, checks = CASES[case]
    if any(r > 1 for r, _, _ in runs) and (not mpiexec or shutil.which(mpiexec) is None):
        print("skipped: no mpiexec found for a multi-rank case")
        return 77
    os.makedirs(work, exist_ok=True)
    os.chdir(work)
    dumps, prints = [], []
    for n, (ranks, name, variables) in enumerate(runs):
        dump, printfile, log = f"run{n}.dump", f"run{n}.liquid", f"run{n}.log"
        for f in (dump, printfile):
            if os.path.exists(f):
                os.remove(f)
        run(engine, mpiexec, ranks, os.path.join(input_dir, name), variables, dump, printfile, log)
        dumps.append(dump)
        prints.append(printfile)
    ok = True
    for check in checks:
        if check[0] == "two_spheres":
            args = ["two_spheres", dumps[check[1]], check[2]] + TWO
        elif check[0] == "sphere_wall":
            args = ["sphere_wall", dumps[check[1]], check[2]] + TWO + [check[3], check[4]]
        elif check[0] == "sphere_wall_conserved":  # as sphere_wall, then FMAX FMIN, the release's VZ, dt
            args = ["sphere_wall_conserved", dumps[check[1]], check[2]] + TWO + list(check[3:7]) + \
                [check[7] if len(check) > 7 else "0", "1e-6"]
        elif check[0] == "moving_pair":  # law, theta, receding, eta, ratio, require
            law, theta, receding, eta, ratio, require = check[2:]
            args = ["moving_pair", dumps[check[1]], law, TWO[0], theta, *TWO[2:], receding, eta, ratio, require]
        elif check[0] == "moving_wall":  # as moving_pair, then the wall, R and its velocity, then require
            law, theta, receding, eta, ratio, wall, radius, velocity, require = check[2:]
            args = ["moving_wall", dumps[check[1]], law, TWO[0], theta, *TWO[2:], receding, eta, ratio, wall, radius,
                    velocity, require]
        elif check[0] == "conserved_pair":  # the two-sphere input's law, fluid, particles; FMAX FMIN
            args = ["conserved_pair", dumps[check[1]], "toroidal"] + TWO + [check[2], check[3]]
        elif check[0] == "conserved_liquid":  # the packing's w, rho_w (examples/liggghts/in.wet_packing)
            args = ["conserved_liquid", dumps[check[1]], prints[check[1]], "0.0001", "1000"]
        elif check[0] in ("same", "same_bridges"):
            args = [check[0], dumps[check[1]], dumps[check[2]]]
        else:  # liquid: the packing's w, rho_s, rho_w (examples/liggghts/in.wet_packing)
            args = ["liquid", dumps[check[1]], prints[check[1]], "0.0001", "2500", "1000"]
        r = subprocess.run([checker] + args, capture_output=True, text=True, errors="replace")
        print(" ".join(args[:1]), ":", r.stdout.strip())
        ok = ok and r.returncode == 0
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
