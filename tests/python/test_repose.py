# SPDX-License-Identifier: MIT
"""capillary.repose() end to end on a tiny card (about 200 beads, short phases: seconds), against
`capillary repose` on the same card: the run is deterministic, so every field of the CLI's JSON
must come back equal (wall_s aside). Ctrl-C (a real SIGINT) writes the checkpoint and raises
KeyboardInterrupt; resuming it ends where the uninterrupted run ends. The card keywords cover
every card flag of the CLI."""
import json
import os
import re
import signal
import tempfile
import threading

import pytest

import capillary
from conftest import cli_error, run_cli

TINY = dict(diameter=0.015, mass=0.003, settle_max=0.15, wet_settle=0.02, lift_speed=0.1, rest_max=0.25)
W = 0.01


def cli_flags(card):
    flags = []
    for k, v in card.items():
        flags += ["--" + k.replace("_", "-"), repr(v)]
    return flags


def strip(j):
    j = dict(j)
    j.pop("wall_s")
    return j


@pytest.fixture(scope="module")
def cli_tiny():
    _, out, _ = run_cli("repose", "--w", repr(W), "--threads", "1", "--no-render", "--progress", "1e9",
                        *cli_flags(TINY))
    return json.loads(out)


def test_equals_cli(cli_tiny):
    progress = []
    got = capillary.repose(W, threads=1, progress=progress.append, progress_every=0.0, **TINY)
    assert 100 <= got["particles"] <= 400
    assert strip(got) == strip(cli_tiny)
    assert got["liquid"]["bridges"] > 0 and 0 < got["alpha_deg"] < 90
    phases = {p["phase"] for p in progress}
    assert {"settle", "lift", "rest"} <= phases
    assert all(set(p) >= {"steps", "time_s", "particles", "kinetic_energy_J"} for p in progress)


def test_ctrl_c_writes_the_checkpoint_and_resume_finishes_the_run(cli_tiny):
    with tempfile.TemporaryDirectory() as d:
        timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
        timer.start()
        try:
            with pytest.raises(KeyboardInterrupt):
                capillary.repose(W, threads=1, out=d, progress=False, **TINY)
        finally:
            timer.cancel()
        assert os.path.getsize(os.path.join(d, "checkpoint.bin")) > 0
        done = capillary.repose(resume=d, threads=1, progress=False)
        assert done["resumed"] is True and done["out"] == d
        for key in ("alpha_deg", "particles", "deposit", "steps", "simulated_s", "window", "phases", "liquid"):
            assert done[key] == cli_tiny[key], key
        for f in ("result.json", "profile.csv", "fits.csv", "particles_final.csv"):
            assert os.path.exists(os.path.join(d, f)), f


def test_card_options_cover_the_cli_flags():
    _, out, _ = run_cli("repose", "--help")
    flags = set(re.findall(r"^\s+--([a-z][a-z0-9-]*)", out, re.M))
    not_card = {"help", "w", "preset", "seed", "threads", "out", "resume", "law", "lambda", "wall-reading",
                "convention", "no-wall-bridges", "lift-to-fill-top", "frame-every", "checkpoint-every",
                "progress", "no-render", "stop-at-step"}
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
