# SPDX-License-Identifier: MIT
"""scripts/study_analysis.py and scripts/study_size.py on synthetic data whose answer is known in
closed form (no DEM run): the fit of alpha = a + b Bo^c, the regimes' breakpoints and slopes, and
the size table's selection and means."""
import csv
import json
import os
import subprocess
import sys

import numpy as np
import pytest

SRC = os.environ.get("CAPILLARY_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(SRC, "scripts"))
import study_analysis  # noqa: E402

# the CSV columns the scripts read (a subset of `capillary study`'s)
COLUMNS = ("preset diameter_m seed w gamma_N_per_m theta_deg r_min_m rho_s_kg_per_m3 g_m_per_s2 wall_reading "
           "Bo_printed Bo_consistent alpha_deg alpha_std_deg alpha_silhouette_deg alpha_height_deg particles "
           "stuck_to_wall porosity fill_height_m wall_s").split()


def row(**kw):
    r = {"preset": "paper", "diameter_m": 0.062, "seed": 1, "w": 0.01, "gamma_N_per_m": 0.072, "theta_deg": 0,
         "r_min_m": 0.001, "rho_s_kg_per_m3": 2500, "g_m_per_s2": 9.81, "wall_reading": "harmonic",
         "Bo_printed": 1.0, "Bo_consistent": 0.5, "alpha_deg": 30.0, "alpha_std_deg": 1.0,
         "alpha_silhouette_deg": 30.0, "alpha_height_deg": 30.0, "particles": 26500, "stuck_to_wall": 0,
         "porosity": 0.4, "fill_height_m": 0.09, "wall_s": 1.0}
    r.update(kw)
    return r


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: r[k] for k in COLUMNS})


def test_fit_recovers_eq13_from_its_own_curve():
    # Eq. 13 (alpha = 13.5 + 14.6 Bo^0.32) sampled without noise over the paper's Bo range: the
    # least-squares fit must return its three numbers (the curve is the data's exact model; the
    # tolerance is the optimiser's, far below any angle that matters).
    bo = np.geomspace(0.05, 20, 10)
    p = study_analysis.fit(bo, 13.5 + 14.6 * bo ** 0.32)
    assert p["a"] == pytest.approx(13.5, rel=1e-6)
    assert p["b"] == pytest.approx(14.6, rel=1e-6)
    assert p["c"] == pytest.approx(0.32, rel=1e-6)
    assert p["rms_deg"] < 1e-8 and p["n"] == 10


def test_fit_intervals_widen_with_noise():
    # the same curve with seeded Gaussian noise of 1 deg and of 0.1 deg: each 95 % interval is
    # symmetric about its estimate (covariance x Student's t), ten times the noise gives intervals
    # about ten times wider (the linearised covariance scales with the residual variance), and
    # the rms residual is of the noise's size
    bo = np.geomspace(0.05, 20, 16)
    noise = np.random.default_rng(20261218).normal(0.0, 1.0, bo.size)
    fits = [study_analysis.fit(bo, 13.5 + 14.6 * bo ** 0.32 + sigma * noise) for sigma in (1.0, 0.1)]
    for p in fits:
        for k in ("a", "b", "c"):
            lo, hi = p["ci95"][k]
            assert hi > lo and (lo + hi) / 2 == pytest.approx(p[k], rel=1e-12, abs=1e-12)
    for k in ("a", "b", "c"):
        wide = fits[0]["ci95"][k][1] - fits[0]["ci95"][k][0]
        narrow = fits[1]["ci95"][k][1] - fits[1]["ci95"][k][0]
        assert 5 < wide / narrow < 20
    assert 0.4 < fits[0]["rms_deg"] < 1.6 and 0.04 < fits[1]["rms_deg"] < 0.16


def test_regimes_find_the_breaks_of_a_piecewise_linear_curve():
    # alpha(w): 20 deg/% to w = 0.5 %, 2 deg/% to 3 %, then 0: breakpoints on measured w values,
    # so the 3-segment fit is exact there
    ws = np.array([0, 0.001, 0.0025, 0.005, 0.01, 0.02, 0.03, 0.04, 0.05])

    def curve(w):
        return 26 + 2000 * min(w, 0.005) + 200 * max(min(w, 0.03) - 0.005, 0)

    r = study_analysis.regimes(ws, np.array([curve(w) for w in ws]))
    assert r["break1_w"] == 0.005 and r["break2_w"] == 0.03
    assert r["slopes_deg_per_percent"] == pytest.approx([20, 2, 0], abs=1e-9)
    assert r["sse"] < 1e-20


def test_analysis_writes_fit_json_from_a_csv(tmp_path):
    # the script end to end on a CSV of eight wet runs on Eq. 13's curve and one dry run: fit.json
    # holds both conventions, fitted over the wet runs only
    bo = np.geomspace(0.1, 10, 8)
    rows = [row(w=0.0, Bo_printed=0.0, Bo_consistent=0.0, alpha_deg=26.0)]
    rows += [row(w=0.001 * (k + 1), seed=1, Bo_printed=b, Bo_consistent=b / 2, alpha_deg=13.5 + 14.6 * b ** 0.32)
             for k, b in enumerate(bo)]
    path = tmp_path / "results.csv"
    write_csv(path, rows)
    out = tmp_path / "out"
    p = subprocess.run([sys.executable, os.path.join(SRC, "scripts", "study_analysis.py"), "--csv", str(path),
                        "--out", str(out)], capture_output=True, text=True, timeout=100)
    assert p.returncode == 0, p.stderr
    f = json.loads((out / "fit.json").read_text())
    assert f["runs"] == 8
    assert f["printed"]["c"] == pytest.approx(0.32, rel=1e-6)
    # Bo_consistent = Bo_printed / 2: the same curve with b scaled by 2^0.32, same a and c
    assert f["consistent"]["a"] == pytest.approx(13.5, rel=1e-6)
    assert f["consistent"]["b"] == pytest.approx(14.6 * 2 ** 0.32, rel=1e-6)
    assert (out / "alpha_vs_w.png").stat().st_size > 1000


def test_size_table_keeps_default_runs_at_0_and_1_percent(tmp_path):
    rows = [row(diameter_m=0.03, seed=s, w=w, alpha_deg=a, particles=3000)
            for s, w, a in ((1, 0.0, 23.0), (2, 0.0, 24.0), (1, 0.01, 28.0), (2, 0.01, 29.0))]
    rows += [row(diameter_m=0.062, seed=1, w=0.01, alpha_deg=31.0),
             row(diameter_m=0.062, seed=1, w=0.01, alpha_deg=99.0, gamma_N_per_m=0.02),   # plan_bo: left out
             row(diameter_m=0.062, seed=1, w=0.0025, alpha_deg=98.0),                    # other w: left out
             row(diameter_m=0.062, seed=1, w=0.01, alpha_deg=97.0, wall_reading="printed")]  # plan_wall: left out
    a, b = tmp_path / "size.csv", tmp_path / "w.csv"
    write_csv(a, rows[:4])
    write_csv(b, rows[4:])
    p = subprocess.run([sys.executable, os.path.join(SRC, "scripts", "study_size.py"), "--csv", str(a), str(b),
                        "--out", str(tmp_path)], capture_output=True, text=True, timeout=100)
    assert p.returncode == 0, p.stderr
    lines = [ln for ln in p.stdout.splitlines() if ln.startswith("| ") and ln[2].isdigit()]
    assert len(lines) == 3, p.stdout
    cells = [[c.strip() for c in ln.strip("|").split("|")] for ln in lines]
    assert cells[0][:5] == ["30", "0 %", "2", "23.00, 24.00", "23.50 ± 0.71"]
    assert cells[1][:5] == ["30", "1 %", "2", "28.00, 29.00", "28.50 ± 0.71"]
    assert cells[2][:5] == ["62", "1 %", "1", "31.00", "31.00"]
    assert (tmp_path / "alpha_vs_diameter.png").stat().st_size > 1000


def test_merge_keeps_one_row_per_run_and_refuses_a_conflict(tmp_path):
    # two CSVs of one plan, one run in both: one row each, sorted by seed then w; the same run with
    # another angle in a third CSV is an error naming the run
    def cmd(seed, w):
        return f"capillary repose --seed {seed} --w {w} --out out/study/runs/seed-{seed}_w-{w}"

    head = COLUMNS + ["command"]

    def write(path, rs):
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=head, lineterminator="\n")
            w.writeheader()
            for r in rs:
                w.writerow({k: r[k] for k in head})

    r11 = row(seed=1, w=0.01, alpha_deg=31.0, command=cmd(1, "1%"))
    r20 = row(seed=2, w=0.0, alpha_deg=26.5, command=cmd(2, 0))
    r10 = row(seed=1, w=0.0, alpha_deg=26.4, command=cmd(1, 0))
    write(tmp_path / "a.csv", [r20, r11])
    write(tmp_path / "b.csv", [r11, r10])
    merge = os.path.join(SRC, "scripts", "study_merge_csv.py")
    out = tmp_path / "m.csv"
    p = subprocess.run([sys.executable, merge, str(tmp_path / "a.csv"), str(tmp_path / "b.csv"), "--out", str(out)],
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    with open(out) as f:
        got = [(r["seed"], r["w"], r["alpha_deg"]) for r in csv.DictReader(f)]
    assert got == [("1", "0.0", "26.4"), ("1", "0.01", "31.0"), ("2", "0.0", "26.5")]
    write(tmp_path / "c.csv", [row(seed=1, w=0.01, alpha_deg=31.5, command=cmd(1, "1%"))])
    p = subprocess.run([sys.executable, merge, str(tmp_path / "a.csv"), str(tmp_path / "c.csv"), "--out",
                        str(tmp_path / "bad.csv")], capture_output=True, text=True, timeout=60)
    assert p.returncode != 0 and "seed-1_w-1%" in p.stderr
    assert not (tmp_path / "bad.csv").exists()


def test_without_leaves_out_the_matching_runs(tmp_path):
    # eight runs on Eq. 13's curve and two far off it at r_min 0.5 mm: with --without r_min_m=0.0005
    # the fit is Eq. 13 again (the two are gone); a column that does not exist is refused
    bo = np.geomspace(0.1, 10, 8)
    rows = [row(w=0.001 * (k + 1), Bo_printed=b, Bo_consistent=b / 2, alpha_deg=13.5 + 14.6 * b ** 0.32)
            for k, b in enumerate(bo)]
    rows += [row(w=0.01, seed=s, r_min_m=0.0005, Bo_printed=4.0, Bo_consistent=2.0, alpha_deg=80.0) for s in (1, 2)]
    path = tmp_path / "results.csv"
    write_csv(path, rows)
    script = os.path.join(SRC, "scripts", "study_analysis.py")
    p = subprocess.run([sys.executable, script, "--csv", str(path), "--out", str(tmp_path / "all")],
                       capture_output=True, text=True, timeout=100)
    assert p.returncode == 0, p.stderr
    assert json.loads((tmp_path / "all" / "fit.json").read_text())["runs"] == 10
    p = subprocess.run([sys.executable, script, "--csv", str(path), "--out", str(tmp_path / "cut"),
                        "--without", "r_min_m=0.0005"], capture_output=True, text=True, timeout=100)
    assert p.returncode == 0, p.stderr
    f = json.loads((tmp_path / "cut" / "fit.json").read_text())
    assert f["runs"] == 8
    assert f["printed"]["a"] == pytest.approx(13.5, rel=1e-6)
    assert f["printed"]["c"] == pytest.approx(0.32, rel=1e-6)
    p = subprocess.run([sys.executable, script, "--csv", str(path), "--out", str(tmp_path / "bad"),
                        "--without", "no_such_column=1"], capture_output=True, text=True, timeout=100)
    assert p.returncode != 0 and "no_such_column" in p.stderr
