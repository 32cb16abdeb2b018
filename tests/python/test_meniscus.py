# SPDX-License-Identifier: MIT
"""capillary.meniscus() against `capillary meniscus` (the same solver with the same options:
every number equal to the CLI's JSON, exactly, and the profile equal to its --profile CSV),
broadcasting, statuses and errors with the CLI's own message text."""
import csv
import math
import os
import tempfile

import numpy as np
import pytest

import capillary
from conftest import cli_error, cli_json, run_cli

DEG = math.pi / 180
FIELDS = {"force": "force_N", "force_contact_line": "force_contact_line_N", "pressure": "pressure_Pa",
          "rupture_distance": "rupture_distance_m", "neck_radius": "neck_radius_m",
          "half_filling_angle_1": "half_filling_angle_1_rad", "half_filling_angle_2": "half_filling_angle_2_rad",
          "contact_radius_1": "contact_radius_1_m", "contact_radius_2": "contact_radius_2_m", "volume": "volume_m3"}


def cli_meniscus(r1, r2, gap, volume, gamma, theta, theta2=None, profile=None):
    args = ["meniscus", "--r1", repr(r1), "--gap", repr(gap), "--volume", repr(volume), "--gamma", repr(gamma),
            "--theta", repr(theta) + "rad"]  # the CLI needs an angle's unit; Python takes radians
    args += ["--wall"] if r2 is None else ["--r2", repr(r2)]
    if theta2 is not None:
        args += ["--theta2", repr(theta2) + "rad"]
    if profile:
        args += ["--profile", profile]
    return cli_json(*args)


@pytest.mark.parametrize("r2,theta2", [(1e-3, None), (1.5e-3, 30 * DEG), (None, None)])
def test_equals_cli(r2, theta2):
    r1, gap, volume, gamma, theta = 1e-3, 20e-6, 5e-12, 0.072, 20 * DEG
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "profile.csv")
        expected = cli_meniscus(r1, r2, gap, volume, gamma, theta, theta2, profile=path)
        with open(path) as f:
            rows = list(csv.DictReader(f))
    m = capillary.meniscus(r1, r2, gap, volume, gamma, theta, wall=r2 is None, theta2=theta2)
    assert expected["status"] == "success" and m.status == "success"
    for attr, key in FIELDS.items():
        assert getattr(m, attr) == expected[key], attr
    assert m.rupture_status == expected["rupture_status"]
    # the profile: x is the axial coordinate z, y the radius r, point for point (the CSV
    # prints shortest round-trip numbers)
    assert len(m.x) == len(rows) and len(m.y) == len(rows)
    assert np.array_equal(m.x, [float(r["z_m"]) for r in rows])
    assert np.array_equal(m.y, [float(r["r_m"]) for r in rows])


def test_arrays_and_statuses():
    gaps = np.array([0.0, 20e-6, 5e-3])  # the last is far beyond rupture: no_solution
    m = capillary.meniscus(1e-3, 1e-3, gaps, 5e-12, 0.072, 0.2, rupture=False)
    assert m.force.shape == (3,) and m.status.shape == (3,)
    assert list(m.status) == ["success", "success", "no_solution"]
    assert np.isnan(m.force[2]) and m.x[2] is None and m.y[1].shape == m.x[1].shape
    assert m.rupture_status[0] == "not computed"
    for k in range(2):
        one = capillary.meniscus(1e-3, 1e-3, float(gaps[k]), 5e-12, 0.072, 0.2, rupture=False)
        assert one.force == m.force[k]
        assert np.array_equal(one.x, m.x[k])
    beyond = capillary.meniscus(1e-3, 1e-3, 5e-3, 5e-12, 0.072, 0.2, rupture=False)
    assert beyond.status == "no_solution" and beyond.force is None and beyond.x is None


def test_bad_input_raises_the_cli_message():
    with pytest.raises(ValueError) as e:
        capillary.meniscus(1e-3, 1e-3, 1e-5, 0.0, 0.072, 0.2)
    assert str(e.value) == cli_error("meniscus", "--r1", "1e-3", "--r2", "1e-3", "--gap", "1e-5", "--volume", "0",
                                     "--gamma", "0.072", "--theta", "0.2rad")
    with pytest.raises(ValueError, match="r2 is required"):
        capillary.meniscus(1e-3, None, 1e-5, 1e-12, 0.072, 0.2)


def test_docstrings_have_units():
    assert "[m^3]" in capillary.meniscus.__doc__ and "[N/m]" in capillary.meniscus.__doc__
    assert "[N]" in capillary.Meniscus.force.__doc__
