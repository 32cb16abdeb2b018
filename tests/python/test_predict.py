# SPDX-License-Identifier: MIT
"""capillary.predict() against the worked numbers of docs/theory.md ("Worked numbers"; the paper
itself prints none): Eqs. 11-13 evaluated by hand, independently of the code, for water on 1 mm
glass beads with the paper's values (gamma = 0.072 N/m, theta = 0, rho_s = 2500, rho_w = 1000
kg/m^3, g = 9.81 m/s^2, lambda = 0.1, N_avg = 6), printed to 5 significant digits and asserted
to that precision: at w = 1 %, Bo = 1.0335 and alpha = 28.25 deg with Eq. 12 as printed,
Bo = 1.9504 and alpha = 31.58 deg consistent. Also against Eqs. 12-13 written out here (to
1e-12: the same formulas in another order of evaluation) and against `capillary predict` (the
same JSON keys and values, exactly)."""
import math

import numpy as np
import pytest

import capillary
from conftest import cli_error, cli_json, rel_diff


def bond_closed_form(w, gamma=0.072, theta=0.0, r=1e-3, rho_s=2500.0, rho_w=1000.0, g=9.81, lam=0.1, n=6.0,
                     printed=True):
    # Eq. 12: Bo = 3 gamma cos(theta) / (2 R^2 rho_s g) / (1 + 1/(sqrt(1 + X) - 1)),
    # X = 16 rho_s w / (3 [pi] lambda^2 rho_w N_avg) (the pi only as printed).
    x = 16 * rho_s * w / (3 * (math.pi if printed else 1.0) * lam ** 2 * rho_w * n)
    return 3 * gamma * math.cos(theta) / (2 * r ** 2 * rho_s * g) / (1 + 1 / (math.sqrt(1 + x) - 1))


def test_worked_example_printed():
    p = capillary.predict(0.01)
    assert round(p["Bo"], 4) == 1.0335
    assert round(p["alpha_deg"], 2) == 28.25
    assert p["bond_convention"] == "printed"
    assert rel_diff(p["Bo"], bond_closed_form(0.01)) <= 1e-12
    # Eq. 13
    assert rel_diff(p["alpha_deg"], 13.5 + 14.6 * bond_closed_form(0.01) ** 0.32) <= 1e-12


@pytest.mark.filterwarnings("ignore:.*above the toroidal law's validity")  # w = 5 %: expected
@pytest.mark.parametrize("bond_convention", ["printed", "consistent"])
def test_eqs_12_13_written_out_over_w_and_theta(bond_convention):
    for w in (0.0005, 0.001, 0.005, 0.02, 0.05):
        for theta in (0.0, 0.4, 1.2):
            p = capillary.predict(w, theta=theta, bond_convention=bond_convention)
            bo = bond_closed_form(w, theta=theta, printed=bond_convention == "printed")
            assert rel_diff(p["Bo"], bo) <= 1e-12
            assert rel_diff(p["alpha_deg"], 13.5 + 14.6 * bo ** 0.32) <= 1e-12


def test_worked_example_consistent():
    p = capillary.predict(0.01, bond_convention="consistent")
    assert round(p["Bo"], 4) == 1.9504
    assert round(p["alpha_deg"], 2) == 31.58
    assert rel_diff(p["Bo"], bond_closed_form(0.01, printed=False)) <= 1e-12


@pytest.mark.filterwarnings("ignore:.*above the toroidal law's validity")  # w = 5 %: expected
@pytest.mark.parametrize("kwargs,flags", [
    ({}, []),
    (dict(bond_convention="consistent"), ["--bond-convention", "consistent"]),
    (dict(gamma=0.05, theta=0.3, r_min=0.5e-3, rho_s=2650.0, rho_w=998.0, g=9.8, lambda_=0.05, n_avg=4.5),
     ["--gamma", "0.05", "--theta", "0.3rad", "--r-min", "0.0005", "--rho-s", "2650", "--rho-w", "998", "--g", "9.8",
      "--lambda", "0.05", "--n-avg", "4.5"]),
])
def test_same_as_cli(kwargs, flags):
    for w in (0.0, 0.001, 0.01, 0.05):
        assert capillary.predict(w, **kwargs) == cli_json("predict", "--w", repr(w), *flags)


@pytest.mark.filterwarnings("ignore:.*above the toroidal law's validity")  # w = 5 %: expected
def test_arrays_broadcast_and_match_the_scalars():
    w = np.array([0.002, 0.01, 0.03])
    theta = np.radians([0.0, 30.0]).reshape(2, 1)
    p = capillary.predict(w, theta=theta)
    assert p["alpha_deg"].shape == (2, 3) and p["Bo"].shape == (2, 3)
    assert p["toroidal_range"].dtype == bool and p["inputs"]["w"].shape == (2, 3)
    assert p["bond_convention"] == "printed"
    for i in range(2):
        for j in range(3):
            one = capillary.predict(float(w[j]), theta=float(theta[i, 0]))
            assert set(one) == set(p)
            for key in ("Bo", "alpha_deg", "bridge_volume_m3", "f_max_N", "weight_N", "X", "eq11_volume_m3",
                        "volume_ratio"):
                assert p[key][i, j] == one[key]
            assert p["toroidal_range"][i, j] == one["toroidal_range"]
            for key, v in one["inputs"].items():
                assert p["inputs"][key][i, j] == v
    assert capillary.predict(np.zeros((0,)))["Bo"].shape == (0,)


def test_out_of_range_warns_like_the_cli():
    with pytest.warns(UserWarning, match="above the toroidal law's validity"):
        p = capillary.predict(0.2)
    assert p["toroidal_range"] is False
    with pytest.warns(UserWarning, match=r"and 1 more of 3 values"):
        capillary.predict([0.01, 0.2, 0.3])


def test_bad_input_raises_the_cli_message():
    with pytest.raises(ValueError) as e:
        capillary.predict(1.5)
    assert str(e.value) == cli_error("predict", "--w", "1.5")
    with pytest.raises(ValueError) as e:
        capillary.predict(0.01, r_min=-1.0)
    assert str(e.value) == cli_error("predict", "--w", "0.01", "--r-min", "-1")
    with pytest.raises(ValueError) as e:
        capillary.predict([0.01, -0.5])
    assert str(e.value) == cli_error("predict", "--w", "-0.5")
    with pytest.raises(ValueError, match="valid values are printed, consistent"):
        capillary.predict(0.01, bond_convention="other")


def test_deprecated_convention_keyword_still_works():
    # the old keyword (the CLI's old --convention) gives the same dict, with a DeprecationWarning
    with pytest.warns(DeprecationWarning, match="use bond_convention"):
        old = capillary.predict(0.01, convention="consistent")
    assert old == capillary.predict(0.01, bond_convention="consistent")


def test_docstring_has_units():
    for word in ("[N/m]", "[rad]", "[m]", "[kg/m^3]", "[m/s^2]", "alpha_deg"):
        assert word in capillary.predict.__doc__
