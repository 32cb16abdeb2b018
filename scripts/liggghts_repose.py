#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The small-preset hollow-cylinder test in LIGGGHTS (examples/liggghts/in.hollow_cylinder),
started from the settled packings of `capillary repose` runs, measured with our own angle
measurement (capillary-measure-deposit), one row per run in a CSV (docs/coupling.md,
"Against capillary::dem").

For each of our run directories given (written by
`capillary repose --preset small --dt 1e-5 --seed S --w W --out DIR`) the script
 1. reads DIR/result.json (the card) and DIR/particles_packed.csv (the settled packing, before the
    card's friction and liquid act) and writes into WORK/NAME/: packing.data (LIGGGHTS data file,
    the same beads at the same positions, at rest), coefficients.in (hooke/stiffness coefficients
    per pair of atom types, the types being radius classes, see below);
 2. runs `capillary-liggghts -in in.hollow_cylinder` (one rank) there, unless
    WORK/NAME/final.dump exists already (resumable: a finished run is not repeated);
 3. writes WORK/NAME/particles_final.csv (our particle CSV: deposit tag 0, beads stuck to the
    wall tag 1), runs capillary-measure-deposit on it (fits.csv, profile.csv) and writes one row
    of the CSV (--csv) per run, with our run's angles beside LIGGGHTS's.

Contact model (capillary::dem's rrlinear, deformability method, as close as hooke/stiffness +
tangential history + rolling_friction epsd2 allow): kn = pi E* min(r_i, r_j)^2 / (r_i + r_j)
(wall: pi E* r_i), kt = kn / kappa*, gamman = 2 beta_n sqrt(kn / m_eff), gammat = 2 beta_s
sqrt(kt / m_eff) (absolute_damping off multiplies by m_eff), mu, mu_r from the card. LIGGGHTS
takes these per pair of atom types, not per pair of beads: the beads are put in --classes radius
classes of equal width over [r_min, r_max] and each class pair gets the values of the class
mid-radii (kn off by at most ~2.5 % / classes * 10 for the default 10 classes).

Usage: /usr/bin/python3 scripts/liggghts_repose.py --engine build/examples/liggghts/capillary-liggghts
           --measure build/examples/liggghts/capillary-measure-deposit --work out/liggghts_repose
           --csv docs/study/liggghts_repose.csv OURS_DIR [OURS_DIR ...]
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
INPUT = os.path.join(HERE, "..", "examples", "liggghts", "in.hollow_cylinder")


def read_particles(path):
    rows = []
    with open(path) as f:
        lines = [ln for ln in f if not ln.startswith("#")]
    for r in csv.DictReader(lines):
        rows.append(r)
    return rows


def radius_class(r, r_min, r_max, k):
    c = int((r - r_min) / (r_max - r_min) * k)
    return min(max(c, 0), k - 1)


def prepare(ours, work, classes):
    card = json.load(open(os.path.join(ours, "result.json")))["card"]
    geo, con, run = card["geometry"], card["contact"], card["run"]
    r_min, r_max, rho = geo["r_min_m"], geo["r_max_m"], geo["rho_s_kg_per_m3"]
    beads = read_particles(os.path.join(ours, "particles_packed.csv"))
    os.makedirs(work, exist_ok=True)
    walltype = classes + 1
    Rc = 0.5 * geo["diameter_m"]
    # data file: atom style granular = id type diameter density x y z
    with open(os.path.join(work, "packing.data"), "w") as f:
        f.write("capillary repose packing %s (particles_packed.csv)\n\n" % os.path.basename(os.path.normpath(ours)))
        f.write("%d atoms\n%d atom types\n\n" % (len(beads), walltype))
        f.write("-0.06 0.06 xlo xhi\n-0.06 0.06 ylo yhi\n-0.001 0.2 zlo zhi\n\nAtoms\n\n")
        for k, b in enumerate(beads):
            r = float(b["r_m"])
            f.write("%d %d %.17g %.17g %s %s %s\n" % (k + 1, radius_class(r, r_min, r_max, classes) + 1, 2 * r, rho,
                                                     b["x_m"], b["y_m"], b["z_m"]))
    # coefficients per pair of types (radius classes; the last type is the walls)
    E, kappa, bn, bs = con["emod_Pa"], con["kratio"], con["beta_n"], con["beta_s"]
    rmid = [r_min + (r_max - r_min) * (c + 0.5) / classes for c in range(classes)]
    mass = [4.0 / 3.0 * math.pi * r ** 3 * rho for r in rmid]
    n = walltype
    kn = [[0.0] * n for _ in range(n)]
    gn = [[0.0] * n for _ in range(n)]
    for a in range(n):
        for b in range(n):
            if a < classes and b < classes:
                k = math.pi * E * min(rmid[a], rmid[b]) ** 2 / (rmid[a] + rmid[b])
                m = mass[a] * mass[b] / (mass[a] + mass[b])
            else:  # bead-wall: L = r_i, A = pi r_i^2; m_eff = m_i (wall-wall: unused)
                c = min(a, b) if min(a, b) < classes else 0
                k = math.pi * E * rmid[c]
                m = mass[c]
            kn[a][b] = k
            gn[a][b] = 2 * bn * math.sqrt(k / m)
    flat = lambda mtx: " ".join("%.17g" % v for row in mtx for v in row)
    with open(os.path.join(work, "coefficients.in"), "w") as f:
        f.write("# hooke/stiffness per pair of radius classes (scripts/liggghts_repose.py)\n")
        f.write("fix m1 all property/global kn peratomtypepair %d %s\n" % (n, flat(kn)))
        f.write("fix m2 all property/global kt peratomtypepair %d %s\n" % (n, flat([[v / kappa for v in r] for r in kn])))
        f.write("fix m3 all property/global gamman peratomtypepair %d %s\n" % (n, flat(gn)))
        f.write("fix m4 all property/global gammat peratomtypepair %d %s\n" %
                (n, flat([[v * bs / bn / math.sqrt(kappa) for v in r] for r in gn])))
        f.write("fix m5 all property/global coefficientFriction peratomtypepair %d %s\n" %
                (n, " ".join(["%.17g" % con["mu"]] * n * n)))
        f.write("fix m6 all property/global coefficientRollingFriction peratomtypepair %d %s\n" %
                (n, " ".join(["%.17g" % con["mu_r"]] * n * n)))
    proc = card["procedure"]
    g = abs(run["g_m_per_s2"][2])
    m_mean = sum(4.0 / 3.0 * math.pi * float(b["r_m"]) ** 3 * rho for b in beads) / len(beads)
    d_mean = 2 * sum(float(b["r_m"]) for b in beads) / len(beads)
    liq = card["liquid"]
    v = {
        "w": card["w"], "gamma": liq["gamma_N_per_m"], "theta": math.degrees(liq["theta_rad"]),
        "law": card["law"]["name"], "dt": run["dt_s"], "skin": run["skin_m"],
        "wet_settle": proc["wet_settle_s"], "lift_speed": proc["lift_speed_m_per_s"],
        "clearance": proc["clearance_2rmax"] * 2 * r_max, "hold": proc["rest_hold_s"],
        "rest_max": proc["rest_max_s"], "check": proc["check_interval_s"],
        "ke_limit": proc["rest_ke_factor"] * len(beads) * m_mean * g * d_mean,
        "vmax": proc["rest_vmax_m_per_s"], "ntypes": n, "walltype": walltype, "radius": Rc,
    }
    return card, v, len(beads)


def read_dump(path):
    """Rows of a LIGGGHTS custom dump written with 'id type x y z radius vx vy vz'."""
    out = []
    with open(path) as f:
        lines = f.read().splitlines()
    i = [ln.strip() for ln in lines].index("ITEM: ATOMS id type x y z radius vx vy vz") + 1
    for ln in lines[i:]:
        if ln.startswith("ITEM:"):
            break
        p = ln.split()
        out.append([float(v) for v in p[2:9]])
    return out


def write_particles(path, deposit, stuck, step, t):
    with open(path, "w") as f:
        f.write("# capillary particles, step %d, time %.17g s\n" % (step, t))
        f.write("id,x_m,y_m,z_m,r_m,vx_m_per_s,vy_m_per_s,vz_m_per_s,tag\n")
        k = 0
        for tag, rows in ((0, deposit), (1, stuck)):
            for x, y, z, r, vx, vy, vz in rows:
                f.write("%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d\n" % (k, x, y, z, r, vx, vy, vz, tag))
                k += 1


def log_value(log, key):
    for ln in open(log):
        if ln.startswith(key):
            return ln[len(key):].strip()
    return ""


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("ours", nargs="+", help="capillary repose --out directories (small preset)")
    ap.add_argument("--engine", required=True)
    ap.add_argument("--measure", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--csv", required=True)
    ap.add_argument("--classes", type=int, default=10)
    ap.add_argument("--wall-bridges", default="no", choices=["yes", "no"])
    ap.add_argument("--prepare-only", action="store_true")
    a = ap.parse_args()
    fields = ["name", "w", "seed", "wall_bridges", "particles", "deposit", "stuck_to_wall", "runaway",
              "alpha_deg", "alpha_std_deg", "alpha_silhouette_deg", "alpha_height_deg", "H_heap_m",
              "ours_alpha_deg", "ours_alpha_std_deg", "ours_alpha_silhouette_deg", "ours_alpha_height_deg",
              "ours_H_heap_m", "ours_stuck_to_wall", "z_bottom_removed_m", "steps", "rest_capped", "cpu_s",
              "engine"]
    done = {}
    if os.path.exists(a.csv):
        for r in csv.DictReader(open(a.csv)):
            done[r["name"]] = r
    for ours in a.ours:
        name = os.path.basename(os.path.normpath(ours)) + ("_wb" if a.wall_bridges == "yes" else "")
        work = os.path.join(a.work, name)
        card, v, n = prepare(ours, work, a.classes)
        # particle-wall bridges with the base plane and the cylinder (group incyl: the beads
        # whose centre is above the cylinder's bottom edge), as capillary::dem's wet runs
        v["capwalls"] = ("wall_bridges yes wall zplane 0.0 wall zcylinder %.17g 0.0 0.0 incyl" %
                         (0.5 * card["geometry"]["diameter_m"]) if a.wall_bridges == "yes" else "wall_bridges no")
        # the card's liquid model: capillary repose --liquid conserved runs fix capillary's
        # liquid conserved with the card's bounds (docs/coupling.md)
        liq = card.get("liquid", {})
        if liq.get("model") == "conserved":
            v["capwalls"] += " liquid conserved bridge_max_fraction %.17g bridge_min_fraction %.17g" % (
                liq["bridge_max_fraction"], liq["bridge_min_fraction"])
        if a.prepare_only:
            continue
        final = os.path.join(work, "final.dump")
        cpu = float(done[name]["cpu_s"]) if name in done else float("nan")
        if not os.path.exists(final):
            cmd = [os.path.abspath(a.engine), "-in", os.path.abspath(INPUT), "-log", "log.lammps",
                   "-var", "dir", "."]
            for k, val in v.items():
                cmd += ["-var", k, str(val)]
            print("liggghts_repose: running", name, flush=True)
            t0 = os.times()
            with open(os.path.join(work, "stdout.txt"), "w") as out:
                rc = subprocess.call(cmd, cwd=work, stdout=out, stderr=subprocess.STDOUT)
            t1 = os.times()
            cpu = (t1.children_user - t0.children_user) + (t1.children_system - t0.children_system)
            if rc != 0 or not os.path.exists(final):
                sys.exit("liggghts_repose: %s failed (rc %d), see %s/stdout.txt" % (name, rc, work))
            with open(os.path.join(work, "cpu_s.txt"), "w") as f:
                f.write("%.3f\n" % cpu)
        elif os.path.exists(os.path.join(work, "cpu_s.txt")):
            cpu = float(open(os.path.join(work, "cpu_s.txt")).read())
        deposit = read_dump(final)
        sp = os.path.join(work, "stuck.dump")
        stuck = read_dump(sp) if os.path.exists(sp) else []
        log = os.path.join(work, "log.lammps")
        step = int(log_value(log, "capillary: done at step ").split(",")[0])
        write_particles(os.path.join(work, "particles_final.csv"), deposit, stuck, step, step * v["dt"])
        m = json.loads(subprocess.check_output([a.measure, work]))
        res = json.load(open(os.path.join(ours, "result.json")))
        row = {
            "name": name, "w": card["w"], "seed": card["seed"], "wall_bridges": a.wall_bridges, "particles": n,
            "deposit": len(deposit), "stuck_to_wall": len(stuck), "runaway": n - len(deposit) - len(stuck),
            "alpha_deg": m["alpha_deg"], "alpha_std_deg": m["alpha_std_deg"],
            "alpha_silhouette_deg": m["alpha_silhouette_deg"], "alpha_height_deg": m["alpha_height_deg"],
            "H_heap_m": m["H_heap_m"], "ours_alpha_deg": res["alpha_deg"], "ours_alpha_std_deg": res["alpha_std_deg"],
            "ours_alpha_silhouette_deg": res["alpha_silhouette_deg"], "ours_alpha_height_deg": res["alpha_height_deg"],
            "ours_H_heap_m": res["window"]["H_heap_m"], "ours_stuck_to_wall": res["stuck_to_wall"],
            "z_bottom_removed_m": log_value(log, "capillary: cylinder removed at bottom z = ").split(" ")[0],
            "steps": step, "rest_capped": log_value(log, "capillary: done at step ").split("rest_capped ")[-1],
            "cpu_s": "%.1f" % cpu, "engine": "LIGGGHTS 3.8.0 + fix capillary, 1 rank",
        }
        # re-read the CSV before writing: another invocation (e.g. the wet runs beside the dry
        # ones) may have added rows since this one started
        if os.path.exists(a.csv):
            for r in csv.DictReader(open(a.csv)):
                done.setdefault(r["name"], r)
        done[name] = row
        with open(a.csv + ".tmp%d" % os.getpid(), "w", newline="") as f:
            wr = csv.DictWriter(f, fieldnames=fields)
            wr.writeheader()
            for k in sorted(done):
                wr.writerow({fk: done[k].get(fk, "") for fk in fields})
        os.replace(a.csv + ".tmp%d" % os.getpid(), a.csv)
        print("liggghts_repose: %s alpha %.2f (ours %.2f), cpu %.0f s" %
              (name, m["alpha_deg"], res["alpha_deg"], cpu), flush=True)


if __name__ == "__main__":
    main()
