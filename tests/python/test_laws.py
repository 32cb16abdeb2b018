# SPDX-License-Identifier: MIT
"""capillary.laws(), force(), rupture_distance() against the CLI: the law list equals
`capillary laws`; every law and criterion equals `capillary force --csv` (the scalar C++
kernel in double) on a grid of sphere-sphere and sphere-wall pairs to 1e-14 relative (the
module evaluates eight pairs per call with the Eigen batch policy; the two differ only by
rounding, measured below 1e-15); broadcasting, scalar in -> scalar out, and errors with the
CLI's own message text."""
import itertools
import math

import numpy as np
import pytest

import capillary
from conftest import cli_error, cli_json, rel_diff, run_cli

DEG = math.pi / 180
TOL = 1e-14

R1 = [0.8e-3, 1.0e-3, 1.25e-3]
R2 = [1.0e-3, 2.0e-3, None]  # None: a wall
GAP = [0.0, 5e-6, 50e-6, 200e-6]
VOLUME = [1e-12, 1e-11, 5e-11]
GAMMA = [0.072]
THETA_DEG = [0.0, 20.0, 50.0]
GRID = list(itertools.product(R1, R2, GAP, VOLUME, GAMMA, THETA_DEG))

LAWS = [l["name"] for l in cli_json("laws")["laws"]]
CRITERIA = [r["name"] for r in cli_json("laws")["rupture_criteria"]]


def csv_of(rows):
    lines = ["r1,r2,gap,volume,gamma,theta_deg"]
    for r1, r2, gap, v, gamma, th in rows:
        lines.append(",".join([repr(r1), "" if r2 is None else repr(r2), repr(gap), repr(v), repr(gamma), repr(th)]))
    return "\n".join(lines) + "\n"


def cli_csv(law, rupture, rows, *extra):
    """(force_N, rupture_distance_m) of every row from `capillary force --csv -`."""
    _, out, _ = run_cli("force", "--law", law, "--rupture", rupture, *extra, "--csv", "-", stdin=csv_of(rows))
    lines = out.strip().splitlines()
    header = lines[0].split(",")
    f, d = header.index("force_N"), header.index("rupture_distance_m")
    cells = [line.split(",") for line in lines[1:]]
    return np.array([float(c[f]) for c in cells]), np.array([float(c[d]) for c in cells])


def arrays(rows):
    r1, r2, gap, v, gamma, th = (np.array([r[k] if r[k] is not None else np.nan for r in rows]) for k in range(6))
    return r1, r2, gap, v, gamma, th * DEG


def split_wall(rows):
    return [r for r in rows if r[1] is not None], [r for r in rows if r[1] is None]


def max_rel(a, b):
    return max((rel_diff(x, y) for x, y in zip(a, b)), default=0.0)


def test_laws_list_is_the_cli_list():
    expected = cli_json("laws")
    assert capillary.laws() == expected["laws"]
    assert capillary.rupture_criteria() == expected["rupture_criteria"]
    assert len(LAWS) >= 9 and "toroidal" in LAWS


@pytest.mark.parametrize("law", LAWS)
def test_force_equals_cli_on_a_grid(law):
    default_rupture = next(l for l in capillary.laws() if l["name"] == law)["default_rupture"]
    for rows, wall in zip(split_wall(GRID), (False, True)):
        expected, _ = cli_csv(law, default_rupture, rows)
        r1, r2, gap, v, gamma, th = arrays(rows)
        got = capillary.force(law, r1, None if wall else r2, gap, v, gamma, th, wall=wall)
        assert got.shape == expected.shape
        assert np.all(np.isfinite(got))
        assert max_rel(got, expected) <= TOL, (law, wall, max_rel(got, expected))
        # One pair at a time (scalar path, float in -> float out) agrees too.
        for k in (0, len(rows) // 2, len(rows) - 1):
            one = capillary.force(law, float(r1[k]), None if wall else float(r2[k]), float(gap[k]), float(v[k]),
                                  float(gamma[k]), float(th[k]), wall=wall)
            assert isinstance(one, float)
            assert rel_diff(one, expected[k]) <= TOL


@pytest.mark.parametrize("criterion", CRITERIA)
def test_rupture_distance_equals_cli_on_a_grid(criterion):
    for rows, wall in zip(split_wall(GRID), (False, True)):
        _, expected = cli_csv("toroidal", criterion, rows)
        r1, r2, _, v, _, th = arrays(rows)
        got = capillary.rupture_distance(criterion, r1, None if wall else r2, v, th, wall=wall)
        assert max_rel(got, expected) <= TOL, (criterion, wall, max_rel(got, expected))


def test_law_parameters_match_the_cli():
    rows = [r for r in GRID if r[1] is not None][:40]
    r1, r2, gap, v, gamma, th = arrays(rows)
    for law in LAWS:
        params = next(l for l in capillary.laws() if l["name"] == law)["parameters"]
        rupture = next(l for l in capillary.laws() if l["name"] == law)["default_rupture"]
        if "lambda" in params:
            expected, _ = cli_csv(law, rupture, rows, "--lambda", "0.25")
            got = capillary.force(law, r1, r2, gap, v, gamma, th, lambda_=0.25)
            assert max_rel(got, expected) <= TOL
            # the parameter is used: lambda = 0.25 differs from the default at h = 0
            assert max_rel(got, capillary.force(law, r1, r2, gap, v, gamma, th)) > 1e-6
        if "wall" in params:
            wrows = [r for r in GRID if r[1] is None][:40]
            w1, _, wgap, wv, wgamma, wth = arrays(wrows)
            for reading in ("harmonic", "printed"):
                expected, _ = cli_csv(law, rupture, wrows, "--wall-reading", reading)
                got = capillary.force(law, w1, None, wgap, wv, wgamma, wth, wall=True, wall_reading=reading)
                assert max_rel(got, expected) <= TOL


def test_a_parameter_the_law_lacks_warns():
    law = next(l["name"] for l in capillary.laws() if "lambda" not in l["parameters"])
    with pytest.warns(UserWarning, match="has no parameter lambda"):
        capillary.force(law, 1e-3, 1e-3, 1e-5, 1e-11, 0.072, 0.2, lambda_=0.3)


def test_broadcasting_shapes():
    r1 = np.linspace(1e-3, 1.2e-3, 3).reshape(3, 1)
    gap = np.linspace(0, 1e-4, 4)
    f = capillary.force("toroidal", r1, 1e-3, gap, 1e-11, 0.072, 0.3)
    assert isinstance(f, np.ndarray) and f.shape == (3, 4) and f.dtype == np.float64
    for i in range(3):
        for j in range(4):
            assert f[i, j] == capillary.force("toroidal", float(r1[i, 0]), 1e-3, float(gap[j]), 1e-11, 0.072, 0.3)
    # lists, 0-d arrays, size-1 arrays, non-contiguous and integer arrays
    assert capillary.force("toroidal", [1e-3, 1e-3], 1e-3, 0.0, 1e-11, 0.072, 0.3).shape == (2,)
    assert capillary.force("toroidal", np.ones((2, 3, 5))[:, ::2, :] * 1e-3, 1e-3, 0.0, 1e-11, 0.072, 0.3).shape == (2, 2, 5)
    assert capillary.force("toroidal", np.array([1e-3]), 1e-3, 0.0, 1e-11, 0.072, 0.3).shape == (1,)
    assert capillary.force("toroidal", 1e-3, 1e-3, np.zeros((0,)), 1e-11, 0.072, 0.3).shape == (0,)
    # lengths that are not a multiple of the batch width: every element against its scalar
    n = 13
    gaps = np.linspace(0, 2e-4, n)
    f = capillary.force("willett_numeric", 1e-3, 1.1e-3, gaps, 1e-11, 0.072, 0.2)
    for k in range(n):
        assert rel_diff(f[k], capillary.force("willett_numeric", 1e-3, 1.1e-3, float(gaps[k]), 1e-11, 0.072, 0.2)) <= TOL
    d = capillary.rupture_distance("lian", np.full((2, 2), 1e-3), 1e-3, [1e-12, 1e-11], 0.0)
    assert d.shape == (2, 2)


def test_scalar_in_scalar_out():
    f = capillary.force("toroidal", 1e-3, 1e-3, 1e-5, 1e-11, 0.072, 0.3)
    assert type(f) is float
    assert type(capillary.force("toroidal", np.float64(1e-3), 1e-3, 1e-5, 1e-11, 0.072, 0.3)) is float
    assert type(capillary.rupture_distance("lian", 1e-3, 1e-3, 1e-11, 0.3)) is float
    assert type(capillary.force("toroidal", np.array(1e-3), 1e-3, 1e-5, 1e-11, 0.072, 0.3)) is float


@pytest.mark.parametrize("py_args,cli_args", [
    (dict(r1=-1e-3), ["--r1", "-1e-3"]),
    (dict(r2=0.0), ["--r2", "0"]),
    (dict(gap=-1e-6), ["--gap", "-1e-6"]),
    (dict(volume=-1e-9), ["--volume", "-1e-9"]),
    (dict(gamma=-0.1), ["--gamma", "-0.1"]),
    (dict(theta=95 * DEG), ["--theta", f"{95 * DEG!r}rad"]),  # the CLI needs the unit; Python is SI (rad)
])
def test_bad_input_raises_the_cli_message(py_args, cli_args):
    base = dict(r1=1e-3, r2=1e-3, gap=1e-5, volume=1e-11, gamma=0.072, theta=0.2)
    cli_base = {"--r1": "1e-3", "--r2": "1e-3", "--gap": "1e-5", "--volume": "1e-11", "--gamma": "0.072",
                "--theta": "0.2rad"}
    cli_base[cli_args[0]] = cli_args[1]
    expected = cli_error("force", "--law", "toroidal", *itertools.chain(*cli_base.items()))
    base.update(py_args)
    with pytest.raises(ValueError) as e:
        capillary.force("toroidal", **base)
    assert str(e.value) == expected
    # in an array, too
    arr = {k: (np.array([1.0, 1.0]) * v if k in py_args else v) for k, v in base.items()}
    with pytest.raises(ValueError) as e:
        capillary.force("toroidal", **arr)
    assert str(e.value) == expected


def test_unknown_names_list_the_valid_ones():
    expected = cli_error("force", "--law", "nope", "--r1", "1e-3", "--r2", "1e-3", "--gap", "0", "--volume", "1e-11",
                         "--gamma", "0.072", "--theta", "0")
    with pytest.raises(ValueError) as e:
        capillary.force("nope", 1e-3, 1e-3, 0.0, 1e-11, 0.072, 0.0)
    assert str(e.value) == expected
    for name in LAWS:
        assert name in str(e.value)
    with pytest.raises(ValueError) as e:
        capillary.rupture_distance("nope", 1e-3, 1e-3, 1e-11, 0.0)
    for name in CRITERIA:
        assert name in str(e.value)
    with pytest.raises(ValueError, match="valid values are harmonic, printed"):
        capillary.force("toroidal", 1e-3, 1e-3, 0.0, 1e-11, 0.072, 0.0, wall=True, wall_reading="both")


def test_other_errors():
    with pytest.raises(ValueError, match="r2 is required unless wall=True"):
        capillary.force("toroidal", 1e-3, None, 0.0, 1e-11, 0.072, 0.0)
    with pytest.raises(ValueError, match="do not broadcast"):
        capillary.force("toroidal", [1e-3, 1e-3], 1e-3, [0.0, 1e-6, 2e-6], 1e-11, 0.072, 0.0)
    with pytest.raises(TypeError, match="gap must be a float or an array of floats"):
        capillary.force("toroidal", 1e-3, 1e-3, "x", 1e-11, 0.072, 0.0)
    with pytest.raises(ValueError, match="invalid gap = nan"):
        capillary.force("toroidal", 1e-3, 1e-3, [0.0, np.nan], 1e-11, 0.072, 0.0)
    # one bad value anywhere in an array (inside the batches of eight and in the tail), of each
    # kind the quick check folded into the kernel pass must catch: below the range, NaN, inf
    for n, k in ((16, 3), (13, 12), (13, 5)):
        for column, value, text in (("r1", 0.0, "invalid r1 = 0"), ("volume", np.nan, "invalid volume = nan"),
                                    ("r2", np.inf, "invalid r2 = inf"), ("theta", np.pi / 2, "invalid theta = 90"),
                                    ("gamma", -1e-300, "invalid gamma = -1e-300")):
            args = dict(r1=np.full(n, 1e-3), r2=np.full(n, 1e-3), gap=np.linspace(0, 1e-4, n),
                        volume=np.full(n, 1e-11), gamma=np.full(n, 0.072), theta=np.full(n, 0.2))
            args[column][k] = value
            with pytest.raises(ValueError, match=text):
                capillary.force("toroidal", **args)
    # the same with gamma and theta as scalars: the path that binds the law to one fluid checks
    # only the per-pair columns in its pass (the scalars before it), sphere-sphere and wall
    for n, k in ((16, 3), (13, 12), (13, 5)):
        for column, value, text in (("r1", 0.0, "invalid r1 = 0"), ("volume", np.nan, "invalid volume = nan"),
                                    ("r2", np.inf, "invalid r2 = inf"), ("gap", -1e-9, "invalid gap = -1e-09"),
                                    ("volume", -np.inf, "invalid volume = -inf")):
            args = dict(r1=np.full(n, 1e-3), r2=np.full(n, 1e-3), gap=np.linspace(0, 1e-4, n),
                        volume=np.full(n, 1e-11), gamma=0.072, theta=0.2)
            args[column][k] = value
            with pytest.raises(ValueError, match=text):
                capillary.force("toroidal", **args)
            if column != "r2":  # r2 is ignored against a wall
                with pytest.raises(ValueError, match=text):
                    capillary.force("willett_analytic", **args, wall=True)
            if column != "gap":  # no criterion takes a gap
                with pytest.raises(ValueError, match=text):
                    capillary.rupture_distance("lian", args["r1"], args["r2"], args["volume"], 0.2)


def test_one_fluid_and_per_pair_fluid_give_the_same_bits():
    # gamma and theta given as scalars take the path that binds the law to the fluid once
    # (fluid factor evaluated once); as arrays, the per-pair path. Same forces and distances, bit
    # for bit, for every law and criterion, spheres and wall, with a tail (n not a multiple of 8).
    rng = np.random.default_rng(5)
    n = 101
    r1, r2 = rng.uniform(0.5e-3, 2e-3, n), rng.uniform(0.5e-3, 2e-3, n)
    gap, v = rng.uniform(0, 3e-4, n), rng.uniform(1e-12, 1e-10, n)
    gamma, theta = 0.05, 0.3
    for law in [l["name"] for l in capillary.laws()]:
        for wall in (False, True):
            one = capillary.force(law, r1, r2, gap, v, gamma, theta, wall=wall)
            each = capillary.force(law, r1, r2, gap, v, np.full(n, gamma), np.full(n, theta), wall=wall)
            assert np.array_equal(one, each), (law, wall)
    for crit in [c["name"] for c in capillary.rupture_criteria()]:
        for wall in (False, True):
            one = capillary.rupture_distance(crit, r1, r2, v, theta, wall=wall)
            each = capillary.rupture_distance(crit, r1, r2, v, np.full(n, theta), wall=wall)
            assert np.array_equal(one, each), (crit, wall)


def test_help_reads_like_the_cli():
    doc = capillary.force.__doc__
    for word in ("[m]", "[m^3]", "[N/m]", "[rad]", "[N]", "toroidal", "lambda_", "wall_reading"):
        assert word in doc
    assert "[m]" in capillary.rupture_distance.__doc__
