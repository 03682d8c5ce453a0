"""Adding a controller is one class and one registration: it then runs through every
command, beside the built-in ones."""

from __future__ import annotations

import json

import numpy as np
import pytest

from fuzzyacc.cli import main, parser
from fuzzyacc.control.base import Context, Controller
from fuzzyacc.control.registry import (
    controller_spec,
    make_controller,
    names,
    register,
    unregister,
)

NAME = "test-linear"


class LinearGap:
    """A linear spacing law of this test alone: the smaller of a speed law towards the
    set speed and a gap law towards 3 m + 1.6 s of speed, clipped to the profile."""

    def __init__(self, c: Context):
        self.set_speed, self.limits = c.set_speed, c.limits
        b = c.set_speed.size
        self.d_safe, self.following = np.full(b, np.nan), np.zeros(b, bool)
        self.holding = np.zeros(b, bool)

    def step(self, radar_range, range_rate, speed, acceleration) -> np.ndarray:
        seen = np.asarray(radar_range) >= 0
        desired = 3.0 + 1.6 * np.asarray(speed)
        cruise = 0.4 * (self.set_speed - speed)
        follow = 0.2 * (radar_range - desired) + 0.8 * np.asarray(range_rate)
        self.d_safe = np.where(seen, desired, np.nan)
        self.following = seen
        a = np.where(seen, np.minimum(cruise, follow), cruise)
        return np.clip(a, self.limits.a_min, self.limits.a_max)


@pytest.fixture
def registered():
    register(NAME, LinearGap, summary="a linear gap law (test)")
    yield NAME
    unregister(NAME)


def test_the_built_in_controllers_and_their_loops():
    assert names()[:2] == ("fuzzy-pid", "pid")
    assert {"sumo-acc", "idm", "mpc"} <= set(names())
    assert [n for n in names() if controller_spec(n).compiled] == ["fuzzy-pid", "pid"]
    for n in ("fuzzy-pid", "pid", "sumo-acc", "idm"):
        assert isinstance(make_controller(n, [25.0], 0.02), Controller)
    with pytest.raises(ValueError, match=r"unknown controller 'fuzy-pid' \(did you mean fuzzy-pid"):
        controller_spec("fuzy-pid")


def test_a_new_controller_runs_through_run_compare_and_replay(registered, tmp_path,
                                                              pair_excerpts):  # fmt: skip
    run = tmp_path / "run.jsonl"
    assert main(["run", "paper-fc-follow", "--controller", NAME, "--json", str(run)]) == 0
    (row,) = [json.loads(x) for x in run.read_text().splitlines()]
    assert row["controller"] == NAME and row["scenario"] == "paper-fc-follow"

    compared = tmp_path / "compare.jsonl"
    argv = ["compare", "--suite", "paper", "--controllers", f"pid,{NAME}", "--json", str(compared)]
    assert main(argv) == 0
    rows = [json.loads(x) for x in compared.read_text().splitlines()]
    ours = [r for r in rows if r["controller"] == NAME]
    assert len(ours) == 4 and len(rows) == 8
    assert all(r["collision"] is False and r["step_cost_us"] > 0 for r in ours)
    # it is its own law, not the ACC's: the figures differ from the fixed PID's
    pid = {r["scenario"]: r["min_gap_m"] for r in rows if r["controller"] == "pid"}
    assert any(abs(r["min_gap_m"] - pid[r["scenario"]]) > 0.5 for r in ours if r["min_gap_m"])

    replayed = tmp_path / "replay.jsonl"
    argv = ["replay", str(pair_excerpts[1]), "--controller", NAME, "--json", str(replayed)]
    assert main(argv) == 0
    (row,) = [json.loads(x) for x in replayed.read_text().splitlines()]
    assert row["controller"] == NAME and row["ours"]["collision"] is False


@pytest.mark.parametrize("command", ["run", "suite", "replay", "platoon"])
def test_every_command_offers_every_registered_controller(registered, command):
    sub = next(a for a in parser()._actions if a.dest == "command").choices[command]
    (option,) = [a for a in sub._actions if a.dest == "controller"]
    assert tuple(option.choices) == names() and NAME in option.choices
    assert any(a.dest == "settings" for a in sub._actions)


def test_compare_takes_settings_and_names_the_nearest_controller(capsys):
    assert main(["compare", "--suite", "paper", "--controllers", "fuzzy-pid,sumoacc"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("fuzzyacc: error: --controllers: unknown controller 'sumoacc'")
    assert "did you mean sumo-acc?" in err
    compare = next(a for a in parser()._actions if a.dest == "command").choices["compare"]
    assert any(a.dest == "settings" for a in compare._actions)


def test_a_sweep_file_runs_a_registered_controller(registered, tmp_path):
    from fuzzyacc.metrics.sweep import run_batch
    from fuzzyacc.scenario.sweep import load_sweep

    path = tmp_path / "s.yaml"
    path.write_text(f"""base: lead-brake-3.5ms2
samples: 2
controller: {NAME}
parameters:
  scenario.lead.events[0].brake.rate_ms2: {{min: 1.0, max: 2.0}}
""")  # fmt: skip
    rows = run_batch(load_sweep(path), [0, 1])
    assert [r["sample"] for r in rows] == [0, 1]
    assert all(np.isfinite(r["min_gap_m"]) for r in rows)
