# SPDX-License-Identifier: MIT
"""capillary.repose() end to end on a tiny card (about 200 beads, short phases: seconds), against
`capillary repose` on the same card: the run is deterministic, so every field of the CLI's JSON
must come back equal (wall_s aside), also when it starts from a packing saved by an earlier run
(save_packing / from_packing, as the CLI's --save-packing / --from-packing). Ctrl-C (a real SIGINT) writes the checkpoint and raises
KeyboardInterrupt; resuming it ends where the uninterrupted run ends. The card keywords cover
every card flag of the CLI."""
import json
import math
import os
import re
import signal
import tempfile
import threading
import time

import pytest

import capillary
from conftest import cli_error, run_cli

# About 130 beads and 0.39 s of simulated time (39,000 steps, about 1.5 s of CPU): the run and
# its JSON, not a meaningful angle (the heap is two beads high; alpha_deg may even be negative).
TINY = dict(diameter=0.015, mass=0.002, settle_max=0.1, wet_settle=0.01, lift_speed=0.15, rest_max=0.15)
W = 0.01


def cli_flags(card):
    flags = []
    for k, v in card.items():
        flags += ["--" + k.replace("_", "-"), repr(v)]
    return flags


def strip(j):
    """Without wall_s, and without the commit (the CLI and the module may be built at different
    commits while one works on them; both report it: checked here)."""
    j = dict(j)
    j.pop("wall_s")
    assert isinstance(j.pop("commit"), str)
    return j


@pytest.fixture(scope="module")
def cli_tiny():
    _, out, _ = run_cli("repose", "--w", repr(W), "--threads", "1", "--no-render", "--progress", "1e9",
                        *cli_flags(TINY))
    j = json.loads(out)
    assert j.pop("version") == capillary.__version__  # the module's results carry none
    return j


def test_equals_cli_and_from_packing_too(cli_tiny):
    progress = []
    with tempfile.TemporaryDirectory() as d:
        packing = os.path.join(d, "packing.bin")
        got = capillary.repose(W, threads=1, progress=progress.append, progress_every=0.0, save_packing=packing,
                               **TINY)
        assert 100 <= got["particles"] <= 400
        assert strip(got) == strip(cli_tiny)
        assert got["liquid"]["bridges"] > 0 and math.isfinite(got["alpha_deg"])
        phases = {p["phase"] for p in progress}
        assert {"settle", "lift", "rest"} <= phases
        assert all(set(p) >= {"steps", "time_s", "particles", "kinetic_energy_J"} for p in progress)
        # list builds: counted from step 0, never more than the steps (a build at most per step),
        # nondecreasing, and the settle of falling beads needs some
        builds = [(p["steps"], p["list_builds"]) for p in progress]
        assert all(0 <= b <= max(s, 1) for s, b in builds) and builds[-1][1] > 0
        assert all(b0 <= b1 for (_, b0), (_, b1) in zip(builds, builds[1:]))
        # the same run from the saved packing: every field equal, the packing's wall time aside
        again = capillary.repose(W, threads=1, progress=False, from_packing=packing, **TINY)
        assert again["wall_s_packing"] > 0
        again.pop("wall_s_packing")
        expected = strip(cli_tiny)
        expected.pop("wall_s_packing")
        assert strip(again) == expected


def test_ctrl_c_writes_the_checkpoint_and_resume_finishes_the_run(cli_tiny):
    # A real SIGINT, sent by another thread while the run is in C++ (the GIL released) at about
    # step 5,000 of 39,000. The progress callback is list.append, a C function that runs no
    # Python code, so the signal can only be seen by the module's own check (PyErr_CheckSignals).
    seen, cancelled = [], threading.Event()

    def interrupt():
        while not cancelled.is_set():
            if seen and seen[-1]["steps"] >= 5000:
                os.kill(os.getpid(), signal.SIGINT)
                return
            time.sleep(0.001)

    with tempfile.TemporaryDirectory() as d:
        killer = threading.Thread(target=interrupt)
        killer.start()
        try:
            with pytest.raises(KeyboardInterrupt):
                capillary.repose(W, threads=1, out=d, progress=seen.append, progress_every=0.0, **TINY)
        finally:
            cancelled.set()
            killer.join()
        # stopped mid-run: the checkpoint, and no result yet
        assert os.path.getsize(os.path.join(d, "checkpoint.bin")) > 0
        assert not os.path.exists(os.path.join(d, "result.json"))
        done = capillary.repose(resume=d, threads=1, progress=False)
        assert done["resumed"] is True and done["out"] == d
        for key in ("alpha_deg", "particles", "deposit", "steps", "simulated_s", "window", "phases", "liquid"):
            assert done[key] == cli_tiny[key], key
        for f in ("result.json", "profile.csv", "fits.csv", "particles_final.csv"):
            assert os.path.exists(os.path.join(d, f)), f


def test_conserved_liquid_equals_cli():
    # liquid='conserved' is `--liquid conserved`: the same JSON; its liquid is accounted for
    _, out, _ = run_cli("repose", "--w", repr(W), "--threads", "1", "--no-render", "--progress", "1e9",
                        "--liquid", "conserved", *cli_flags(TINY))
    cli = json.loads(out)
    cli.pop("version")
    got = capillary.repose(W, threads=1, progress=False, liquid="conserved", **TINY)
    assert strip(got) == strip(cli)
    liq = got["liquid"]
    assert liq["model"] == "conserved" and got["card"]["liquid"]["model"] == "conserved"
    assert abs(liq["total_liquid_m3"] + liq["removed_m3"] - liq["initial_m3"]) <= 1e-12 * liq["initial_m3"]
    with pytest.raises(ValueError, match="invalid liquid = 'wet': valid values are eq5, conserved"):
        capillary.repose(W, liquid="wet", progress=False, **TINY)


def test_viscosity_and_receding_angle_equal_cli():
    # viscosity= and receding_angle= (SI: Pa s, rad) are `--viscosity`, `--receding-angle`: the
    # same JSON; a receding angle above the contact angle is refused by name
    _, out, _ = run_cli("repose", "--w", repr(W), "--threads", "1", "--no-render", "--progress", "1e9",
                        "--viscosity", "1mPa.s", "--theta", "0.5rad", "--receding-angle", "0.25rad",
                        *cli_flags(TINY))
    cli = json.loads(out)
    cli.pop("version")
    got = capillary.repose(W, threads=1, progress=False, viscosity=1e-3, theta=0.5, receding_angle=0.25, **TINY)
    assert strip(got) == strip(cli)
    card = got["card"]["liquid"]
    assert card["viscosity_Pa_s"] == 1e-3 and card["receding_theta_rad"] == 0.25
    with pytest.raises(ValueError, match="receding_contact_angle"):
        capillary.repose(W, progress=False, theta=0.2, receding_angle=0.3, **TINY)


def test_card_options_cover_the_cli_flags():
    _, out, _ = run_cli("repose", "--help")
    flags = set(re.findall(r"^\s+--([a-z][a-z0-9-]*)", out, re.M))
    not_card = {"help", "w", "preset", "seed", "threads", "out", "resume", "law", "lambda", "wall-reading",
                "liquid-convention", "liquid", "no-wall-bridges", "lift-to-fill-top", "frame-every", "checkpoint-every",
                "progress", "no-render", "stop-at-step", "save-packing", "from-packing", "packing-only"}
    card = {f.replace("-", "_") for f in flags - not_card}
    assert card == set(capillary._capillary._repose_card_options())


def test_bad_input():
    with pytest.raises(ValueError) as e:
        capillary.repose(W, diameter=-1.0, progress=False)
    assert str(e.value) == cli_error("repose", "--w", repr(W), "--diameter", "-1", "--no-render")
    with pytest.raises(ValueError, match="invalid card option 'diamter': valid options are diameter, "):
        capillary.repose(W, diamter=0.02, progress=False)
    with pytest.raises(ValueError, match="invalid law = 'nope': valid values are toroidal"):
        capillary.repose(W, law="nope", progress=False)
    with pytest.raises(ValueError, match=r"invalid water content w = 2"):
        capillary.repose(2.0, progress=False)


def test_docstring_lists_the_card():
    for name in capillary._capillary._repose_card_options():
        assert name in capillary.repose.__doc__
