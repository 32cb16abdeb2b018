# SPDX-License-Identifier: MIT
"""scripts/study_bo_profiles.py on synthetic run directories whose answer is known in closed form
(no DEM run): the core height (the mean profile's mean over 5-25 R_min from the axis, in R_min),
its independence of the bead size for a profile scaled with the beads, which parameter a row
varies, and the figures and table for rows with and without a run directory."""
import csv
import os
import subprocess
import sys

import pytest

SRC = os.environ.get("CAPILLARY_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SCRIPT = os.path.join(SRC, "scripts", "study_bo_profiles.py")
sys.path.insert(0, os.path.join(SRC, "scripts"))
import study_bo_profiles  # noqa: E402

COLUMNS = ("preset seed w gamma_N_per_m theta_deg r_min_m rho_s_kg_per_m3 g_m_per_s2 wall_reading "
           "Bo_printed alpha_deg fill_height_m command").split()


def write_run(d, r_min, z_of_rho_in_radii):
    """profile.csv as the engine writes it (a comment line, then the bins), bins of one bead
    radius from the axis out to 80 R_min, heights given in bead radii."""
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "profile.csv"), "w", newline="") as f:
        f.write("# H_heap_m=0 window=synthetic\n")
        w = csv.writer(f)
        w.writerow(["rho_lo_m", "rho_hi_m", "rho_mid_m", "z_mean_m", "z_std_m", "z_min_m", "z_max_m", "sectors",
                    "beads"])
        for k in range(80):
            mid = k + 0.5
            w.writerow([k * r_min, (k + 1) * r_min, mid * r_min, z_of_rho_in_radii(mid) * r_min, 0, 0, 0, 12, 10])


def row(out, **kw):
    r = {"preset": "paper", "seed": 1, "w": 0.01, "gamma_N_per_m": 0.072, "theta_deg": 0, "r_min_m": 0.001,
         "rho_s_kg_per_m3": 2500, "g_m_per_s2": 9.81, "wall_reading": "harmonic", "Bo_printed": 1.0,
         "alpha_deg": 30.0, "fill_height_m": 0.09, "command": f"capillary repose --preset paper --w 1% --out {out}"}
    r.update(kw)
    return r


def step_profile(mid):
    # 40 R out to the footprint's edge, 10 R beyond: the core (bins 5.5 .. 24.5) is all 40
    return 40.0 if mid < 31 else 10.0


def ramp_profile(mid):
    # z = 50 - mid: over the bins with mid in [5, 25] (5.5, 6.5, ..., 24.5) the mean of mid is 15,
    # so the core height is 35 exactly
    return 50.0 - mid


def test_core_height_is_the_mean_over_5_to_25_radii(tmp_path):
    for name, prof, want in (("step", step_profile, 40.0), ("ramp", ramp_profile, 35.0)):
        d = str(tmp_path / name)
        write_run(d, 0.001, prof)
        assert study_bo_profiles.core_height(row(d)) == pytest.approx(want, rel=1e-12)


def test_core_height_does_not_depend_on_the_bead_size_for_a_scaled_profile(tmp_path):
    # the same profile in bead radii for 0.5, 1 and 2 mm beads (the R_min rows' design): one height
    got = []
    for r_min in (0.0005, 0.001, 0.002):
        d = str(tmp_path / f"r{r_min}")
        write_run(d, r_min, ramp_profile)
        got.append(study_bo_profiles.core_height(row(d, r_min_m=r_min)))
    assert got == pytest.approx([35.0] * 3, rel=1e-12)


def test_varied_names_the_parameter_that_moved():
    assert study_bo_profiles.varied(row("x")) == "w (plan_w)"
    assert study_bo_profiles.varied(row("x", r_min_m=0.0005)) == "R_min"
    assert study_bo_profiles.varied(row("x", gamma_N_per_m=0.02)) == "gamma"
    assert study_bo_profiles.varied(row("x", theta_deg=70)) == "theta"
    assert study_bo_profiles.varied(row("x", rho_s_kg_per_m3=5000)) == "rho_s"
    assert study_bo_profiles.varied(row("x", g_m_per_s2=4.905)) == "g"


def test_script_draws_both_figures_and_names_the_missing_runs(tmp_path):
    runs = []
    for k, (kw, prof) in enumerate([({}, step_profile),
                                    ({"r_min_m": 0.002, "fill_height_m": 0.18, "Bo_printed": 0.25}, ramp_profile),
                                    ({"w": 0.0025, "theta_deg": 70, "Bo_printed": 0.12}, ramp_profile),
                                    ({"rho_s_kg_per_m3": 5000, "fill_height_m": 0.045, "Bo_printed": 0.78},
                                     step_profile)]):
        d = str(tmp_path / f"run{k}")
        write_run(d, kw.get("r_min_m", 0.001), prof)
        runs.append(row(d, **kw))
    gone = str(tmp_path / "not_here")
    runs.append(row(gone, gamma_N_per_m=0.04, Bo_printed=0.57))
    path = tmp_path / "results.csv"
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        w.writerows(runs)
    out, core = tmp_path / "p.png", tmp_path / "c.png"
    p = subprocess.run([sys.executable, SCRIPT, "--csv", str(path), "--seeds", "1", "--out", str(out),
                        "--core-out", str(core)], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert out.stat().st_size > 0 and core.stat().st_size > 0
    assert f"left out, no run directory here: {gone}" in p.stderr
    table = [line for line in p.stdout.splitlines() if line.startswith("| 0.") or line.startswith("| 1.")]
    # four rows with directories, in order of Bo, with their fills and core heights in R_min
    assert [t.split("|")[2].strip() for t in table] == ["theta", "R_min", "rho_s", "w (plan_w)"]
    assert [t.split("|")[6].strip() for t in table] == ["90", "90", "45", "90"]
    assert [t.split("|")[7].strip() for t in table] == ["35.0", "35.0", "40.0", "40.0"]
