#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Tests of `capillary study` (standard library only), on a tiny card (D = 14 mm, ~190 beads,
a shortened procedure: a fraction of a second per run; script_cases.py).

    study_test.py --list                 # the case names (one ctest each)
    study_test.py CAPILLARY_BINARY CASE  # runs one case; exit 0 = pass

What is checked against what: a row's `command` run from scratch gives the row's angle to the
last bit (the study ran it from a shared packing: the two paths must agree); Bo_printed and
Bo_consistent equal `capillary predict` for the row's parameters (an independent command);
an interrupted study, run again, ends with the same CSV angles as an uninterrupted one.
"""
import csv
import glob
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

from script_cases import TINY_CARD, Cases, Failure, check, main as run_cases

BIN = None
CASES = Cases()
case = CASES

# the tiny card of script_cases.py as a plan's options
TINY = dict(zip((k[2:] for k in TINY_CARD[::2]), TINY_CARD[1::2]), threads=1, progress=1000)
REQUIRED = ("preset diameter_m seed w gamma_N_per_m theta_deg r_min_m rho_s_kg_per_m3 g_m_per_s2 wall_reading "
            "Bo_printed Bo_consistent alpha_deg alpha_std_deg alpha_silhouette_deg alpha_height_deg particles "
            "stuck_to_wall bridges_per_bead porosity fill_height_m wall_s commit command").split()





def study(tmp, plan, *extra, timeout=120):
    path = os.path.join(tmp, "plan.json")
    with open(path, "w") as f:
        json.dump(plan, f)
    p = subprocess.run([BIN, "study", path, "--out", os.path.join(tmp, "s"), *extra], capture_output=True,
                       text=True, timeout=timeout)
    return p


def rows(tmp):
    with open(os.path.join(tmp, "s", "results.csv")) as f:
        return list(csv.DictReader(f))


@case
def study_end_to_end():
    """Three runs, two sharing a packing, two jobs: the CSV, the packings, Bo, the command."""
    with tempfile.TemporaryDirectory() as tmp:
        plan = {"base": TINY, "matrix": [{"seed": [1], "w": [0, "1%"]}],
                "rows": [{"seed": 2, "w": "2%", "gamma": "40mN/m", "theta": "30deg"}]}
        p = study(tmp, plan, "--jobs", "2")
        check(p.returncode == 0, f"study failed: {p.stderr}")
        out = json.loads(p.stdout)
        check(out["status"] == "complete" and out["finished"] == 3, f"summary {out}")
        r = rows(tmp)
        check(len(r) == 3, f"{len(r)} rows")
        for k in REQUIRED:
            check(k in r[0], f"column {k} missing")
        check(len(os.listdir(os.path.join(tmp, "s", "packings"))) == 2, "two packings (seed 1 shared by two runs)")
        check(r[0]["porosity"] == r[1]["porosity"], "runs of one packing report the same porosity")
        check([x["w"] for x in r] == ["0", "0.01", "0.02"], f"plan order {[x['w'] for x in r]}")
        check(r[0]["Bo_printed"] == "0", "dry run: Bo = 0")
        # Bo against capillary predict with the row's parameters
        x = r[2]
        pj = json.loads(subprocess.run([BIN, "predict", "--w", x["w"], "--gamma", x["gamma_N_per_m"], "--theta",
                                        x["theta_deg"] + "deg", "--r-min", x["r_min_m"], "--rho-s",
                                        x["rho_s_kg_per_m3"]], capture_output=True, text=True).stdout)
        check(abs(float(x["Bo_printed"]) - pj["Bo"]) <= 1e-12 * pj["Bo"], f"Bo {x['Bo_printed']} vs {pj['Bo']}")
        check(float(x["theta_deg"]) == 30.0 or abs(float(x["theta_deg"]) - 30) < 1e-12, "theta_deg")
        # the command of a wet row from scratch: the same angle, to the last digit printed
        cmd = r[1]["command"].split()
        check(cmd[:2] == ["capillary", "repose"] and "--from-packing" not in cmd, f"command {cmd}")
        i = cmd.index("--out")
        cmd[i + 1] = os.path.join(tmp, "again")
        q = subprocess.run([BIN, *cmd[1:], "--no-render"], capture_output=True, text=True, timeout=60)
        check(q.returncode == 0, q.stderr)
        check(repr(json.loads(q.stdout)["alpha_deg"]) == r[1]["alpha_deg"]
              or float(r[1]["alpha_deg"]) == json.loads(q.stdout)["alpha_deg"],
              f"command gives {json.loads(q.stdout)['alpha_deg']!r}, row {r[1]['alpha_deg']}")


@case
def study_viscosity_and_receding_angle_share_a_packing():
    """--viscosity, --receding-angle and --liquid act after the settle: runs differing only in
    them share one packing, and each run is started with its own values. Read from the study's
    plan of jobs (--dry-run): the runs themselves would only repeat what cli_conventions'
    repose_viscosity_and_receding_angle and repose_liquid_models check (both also run from one
    packing)."""
    with tempfile.TemporaryDirectory() as tmp:
        base = dict(TINY, seed=1, w="1%", theta="30deg")
        plan = {"base": base, "matrix": [{"viscosity": [0, "1mPa.s"]}],
                "rows": [{"receding-angle": "10deg"}, {"liquid": "conserved"}]}
        p = study(tmp, plan, "--dry-run")
        check(p.returncode == 0, f"study failed: {p.stderr}")
        jobs = json.loads(p.stdout)["jobs"]
        packings = [j["command"].split() for j in jobs if j["kind"] == "packing"]
        runs = [j["command"].split() for j in jobs if j["kind"] == "run"]
        check(len(packings) == 1 and len(runs) == 4, f"jobs {jobs}")
        pk = packings[0][packings[0].index("--save-packing") + 1]
        check(all(r[r.index("--from-packing") + 1] == pk for r in runs), "the four runs share one packing")
        check(all(o not in packings[0] for o in ("--viscosity", "--receding-angle", "--liquid")),
              f"the packing's settle got a post-settle option: {packings[0]}")
        def value(r, o):
            return r[r.index(o) + 1] if o in r else None
        check(sorted(str(value(r, "--viscosity")) for r in runs) == ["0", "1mPa.s", "None", "None"], runs)
        check(sorted(str(value(r, "--receding-angle")) for r in runs) == ["10deg", "None", "None", "None"], runs)
        check(sorted(str(value(r, "--liquid")) for r in runs) == ["None", "None", "None", "conserved"], runs)


@case
def study_resumes_after_interrupt():
    """SIGINT during the study, then the same command: the finished run is skipped, the
    interrupted one resumes from its checkpoint, and the CSV holds both rows in plan order, the
    resumed one with the angle its run gives uninterrupted."""
    # a short dry run, then a wet one with a slower lift (6 cm/s against the card's 20): the
    # signal, sent as soon as the second run is stepping, lands inside it (the first finished, the
    # second with a checkpoint)
    plan = {"base": TINY, "rows": [{"seed": 3, "w": 0}, {"seed": 3, "w": "1%", "lift-speed": 0.06}]}
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "plan.json")
        with open(path, "w") as f:
            json.dump(plan, f)
        proc = subprocess.Popen([BIN, "study", path, "--out", os.path.join(tmp, "s")], stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)
        # interrupt as soon as the first run is in the CSV and the second has begun stepping (a
        # phase line in its log): a signal between the two runs would leave nothing to resume
        def second_run_started():
            runs = os.path.join(tmp, "s", "runs")
            for d in os.listdir(runs):
                log = os.path.join(runs, d, "log.txt")
                if not os.path.exists(os.path.join(runs, d, "result.json")) and os.path.exists(log):
                    with open(log) as f:
                        if "phase " in f.read():
                            return True
            return False
        deadline = time.time() + 240
        while time.time() < deadline:
            try:
                if len(rows(tmp)) >= 1 and second_run_started():
                    break
            except (FileNotFoundError, StopIteration):
                pass
            time.sleep(0.05)
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=60)
        check(proc.returncode == 130, f"interrupted study exit {proc.returncode}: {err}")
        check(json.loads(out)["status"] == "interrupted", out)
        runs = os.path.join(tmp, "s", "runs")
        halfway = [d for d in os.listdir(runs) if os.path.exists(os.path.join(runs, d, "checkpoint.bin"))
                   and not os.path.exists(os.path.join(runs, d, "result.json"))]
        check(len(halfway) == 1, f"no run left with a checkpoint to resume: {os.listdir(runs)}")
        first = rows(tmp)[0]
        p = study(tmp, plan)
        check(p.returncode == 0, p.stderr)
        check("1 done, 1 to run" in p.stderr, f"the finished run was not skipped: {p.stderr}")
        with open(os.path.join(runs, halfway[0], "log.txt")) as f:
            check("resumed in phase " in f.read(), "the interrupted run was not resumed from its checkpoint")
        got = rows(tmp)
        check([x["w"] for x in got] == ["0", "0.01"] and got[0] == first, f"rows {got}")
        # the resumed row against its run uninterrupted: the row's command, from the study's packing
        # (the same bits as from scratch: study_resumes_an_interrupted_packing, study_end_to_end)
        cmd = got[1]["command"].split()
        cmd[cmd.index("--out") + 1] = os.path.join(tmp, "again")
        packing = glob.glob(os.path.join(tmp, "s", "packings", "*", "packing.bin"))
        check(len(packing) == 1, f"packings {packing}")
        q = subprocess.run([BIN, *cmd[1:], "--no-render", "--from-packing", packing[0]], capture_output=True,
                           text=True, timeout=120)
        check(q.returncode == 0, q.stderr[-400:])
        check(float(got[1]["alpha_deg"]) == json.loads(q.stdout)["alpha_deg"],
              f"resumed {got[1]['alpha_deg']}, uninterrupted {json.loads(q.stdout)['alpha_deg']!r}")
        # a third invocation has nothing to do
        p = study(tmp, plan)
        check(p.returncode == 0 and "2 done, 0 to run" in p.stderr, p.stderr)


@case
def study_resumes_an_interrupted_packing():
    """A packing interrupted in its settle (checkpoint.bin in its directory) is resumed, not
    settled again from the start, and the run from it gives the angle of the run from scratch."""
    plan = {"base": TINY, "rows": [{"seed": 3, "w": "1%"}]}
    with tempfile.TemporaryDirectory() as tmp:
        p = study(tmp, plan, "--dry-run")
        check(p.returncode == 0, p.stderr)
        jobs = json.loads(p.stdout)["jobs"]
        packing = [j for j in jobs if j["kind"] == "packing"]
        check(len(packing) == 1 and "--resume" not in packing[0]["command"], f"jobs {jobs}")
        # the packing interrupted 3,000 steps into its settle of 5,000, as SIGINT would leave it
        args = packing[0]["command"].split()[1:]
        q = subprocess.run([BIN, *args, "--stop-at-step", "3000"], capture_output=True, text=True, timeout=120)
        check(q.returncode == 130, f"interrupted packing exit {q.returncode}: {q.stderr[-400:]}")
        pdir = args[args.index("--out") + 1]
        check(os.path.exists(os.path.join(pdir, "checkpoint.bin")), f"no checkpoint in {os.listdir(pdir)}")
        p = study(tmp, plan, "--dry-run")
        cmd = [j for j in json.loads(p.stdout)["jobs"] if j["kind"] == "packing"][0]["command"].split()
        check(cmd[1:3] == ["repose", "--resume"] and "--save-packing" in cmd and "--packing-only" in cmd,
              f"packing not resumed: {cmd}")
        p = study(tmp, plan)
        check(p.returncode == 0, p.stderr)
        with open(os.path.join(pdir, "stdout.json")) as f:
            packed = json.load(f)
        # the tiny card's settle ends at its cap, settle-max 0.1 s / dt 2e-5 s = 5,000 steps, and the
        # packing is saved after the step that starts the next phase: 5,001, as an uninterrupted packing
        check(packed["status"] == "packed" and packed["steps"] == 5001, f"resumed packing {packed}")
        with open(os.path.join(pdir, "log.txt")) as f:
            log = f.read()
        check("resumed in phase settle at t = 0.0600 s (step 3000)" in log and "phase settle at t = 0.0000" not in log,
              f"the packing was not resumed from its checkpoint: {log}")
        row = rows(tmp)[0]
        cmd = row["command"].split()
        cmd[cmd.index("--out") + 1] = os.path.join(tmp, "again")
        q = subprocess.run([BIN, *cmd[1:], "--no-render"], capture_output=True, text=True, timeout=120)
        check(q.returncode == 0, q.stderr)
        check(float(row["alpha_deg"]) == json.loads(q.stdout)["alpha_deg"],
              f"from the resumed packing {row['alpha_deg']}, from scratch {json.loads(q.stdout)['alpha_deg']!r}")


@case
def study_start_deadline():
    """--start-deadline: what has started finishes, nothing starts after the deadline, the JSON
    counts the runs left, and the same command without it goes on from there; 0 starts nothing;
    a negative value is refused naming the parameter."""
    with tempfile.TemporaryDirectory() as tmp:
        # the tiny card with its settle capped at 0.25 s instead of 0.1 s: a packing of 12,500 steps
        plan = {"base": dict(TINY, **{"settle-max": "0.25"}), "rows": [{"seed": 1, "w": "1%"}]}
        p = study(tmp, plan, "--start-deadline", "0s")
        check(p.returncode == 0, p.stderr)
        out = json.loads(p.stdout)
        check(out["status"] == "incomplete" and out["finished"] == 0 and out["not_started"] == 1, f"deadline 0: {out}")
        check("start deadline (0 s) passed" in p.stderr, p.stderr)
        check(os.listdir(os.path.join(tmp, "s", "packings")) == [], "deadline 0 started a packing")
        # 100 ms: the packing starts at once (the run needs it), takes far longer than 100 ms (12,500
        # steps) and finishes; the run, which could start only after it, does not
        p = study(tmp, plan, "--start-deadline", "100ms")
        check(p.returncode == 0, p.stderr)
        out = json.loads(p.stdout)
        check(out["status"] == "incomplete" and out["finished"] == 0 and out["not_started"] == 1, f"deadline 100 ms: {out}")
        packed = glob.glob(os.path.join(tmp, "s", "packings", "*", "packing.bin"))
        check(len(packed) == 1, f"the started packing did not finish: {packed}")
        p = study(tmp, plan)
        check(p.returncode == 0, p.stderr)
        out = json.loads(p.stdout)
        check(out["status"] == "complete" and out["finished"] == 1 and out["not_started"] == 0, f"again: {out}")
        check(", 0 packings to settle" in p.stderr, p.stderr)
        p = study(tmp, plan, "--start-deadline", "-1s")
        check(p.returncode == 2 and p.stdout == "" and "start-deadline" in p.stderr and "[0, inf)" in p.stderr,
              f"negative deadline: {p.returncode} {p.stderr!r}")


@case
def study_waits_for_another_studys_job():
    """Two studies on one --out: a job whose directory lock another process holds is not started
    (nothing is written to its directory) but waited for; once the lock is free the job runs; a run
    that the other process finished meanwhile is skipped, not run again."""
    import fcntl
    import shlex
    with tempfile.TemporaryDirectory() as tmp:
        plan = {"base": TINY, "rows": [{"seed": 1, "w": "1%"}]}
        p = study(tmp, plan, "--dry-run")
        check(p.returncode == 0, p.stderr)
        jobs = {j["kind"]: j for j in json.loads(p.stdout)["jobs"]}
        pk_dir = os.path.join(tmp, "s", "packings", jobs["packing"]["name"])
        os.makedirs(pk_dir)
        with open(os.path.join(pk_dir, "lock"), "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            p = study(tmp, plan, "--start-deadline", "1s")
            check(p.returncode == 0, p.stderr)
            out = json.loads(p.stdout)
            check(out["status"] == "incomplete" and out["finished"] == 0, f"locked packing: {out}")
            check("is running in another study" in p.stderr, p.stderr)
            check(sorted(os.listdir(pk_dir)) == ["lock"], f"a locked packing was started: {os.listdir(pk_dir)}")
            # a study started while the lock is held waits for it, then settles and runs
            path = os.path.join(tmp, "plan.json")
            waiting = subprocess.Popen([BIN, "study", path, "--out", os.path.join(tmp, "s")], stdout=subprocess.PIPE,
                                       stderr=subprocess.PIPE, text=True)
            time.sleep(1.0)
            check(waiting.poll() is None, "the study did not wait for the held lock")
        stdout, stderr = waiting.communicate(timeout=120)
        check(waiting.returncode == 0, stderr)
        out = json.loads(stdout)
        check(out["status"] == "complete" and out["finished_now"] == 1, f"after the lock: {out}")
        # a run finished by another process while this study waited for its lock is not run again
        with tempfile.TemporaryDirectory() as tmp2:
            plan2 = {"base": TINY, "rows": [{"seed": 1, "w": "2%"}]}
            p = study(tmp2, plan2, "--start-deadline", "100ms")  # settles the packing only
            check(p.returncode == 0 and os.path.exists(os.path.join(tmp2, "s", "results.csv")), p.stderr)
            p = study(tmp2, plan2, "--dry-run")
            run = json.loads(p.stdout)["jobs"][0]
            check(run["kind"] == "run", f"{run}")
            run_dir = os.path.join(tmp2, "s", "runs", run["name"])
            os.makedirs(run_dir)
            with open(os.path.join(run_dir, "lock"), "w") as lock:
                fcntl.flock(lock, fcntl.LOCK_EX)
                waiting = subprocess.Popen([BIN, "study", os.path.join(tmp2, "plan.json"), "--out",
                                            os.path.join(tmp2, "s")], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                           text=True)
                argv = shlex.split(run["command"])
                r = subprocess.run([BIN] + argv[1:], capture_output=True, text=True, timeout=120)
                check(r.returncode == 0, r.stderr)
            stdout, stderr = waiting.communicate(timeout=120)
            check(waiting.returncode == 0, stderr)
            out = json.loads(stdout)
            check(out["status"] == "complete" and out["finished"] == 1 and out["finished_now"] == 0, f"{out}")
            check("was finished by another study" in stderr, stderr)
            check(not os.path.exists(os.path.join(run_dir, "stdout.json")), "the finished run was started again")


@case
def study_bad_plans():
    with tempfile.TemporaryDirectory() as tmp:
        for plan, word in (({"matrix": [{"w": [0]}], "extra": 1}, "extra"),
                           ({"matrix": [{"w": [0], "out": ["x"]}]}, "out"),
                           ({"matrix": [{"seed": [1]}]}, "'w'"),
                           ({"matrix": [{"w": []}]}, "empty"),
                           ({"base": {"W": 1}, "rows": [{"w": 0}]}, "W")):
            p = study(tmp, plan)
            check(p.returncode == 2, f"{plan}: exit {p.returncode}")
            check(p.stdout == "" and word in p.stderr and p.stderr.count("\n") == 1, f"{plan}: {p.stderr!r}")


def set_binary(path):
    global BIN
    BIN = path


def main(argv):
    return run_cases(argv, CASES, __doc__, set_binary)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
