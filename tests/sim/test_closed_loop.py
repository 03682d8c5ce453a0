"""The closed loop: columns, modes, the compiled loop against step-by-step stepping."""

import numpy as np
import pytest

from fuzzyacc.control.acc import ACC
from fuzzyacc.scenario.paper import PAPER
from fuzzyacc.scenario.radar import radar
from fuzzyacc.sim.closed_loop import lead_of, simulate
from fuzzyacc.vehicle import DEFAULT_DT, Vehicle

COLUMNS = {
    "scenario",
    "t",
    "lead_id",
    "target_id",
    "set_speed",
    "speed",
    "acceleration",
    "a_des",
    "gap",
    "d_safe",
    "lead_speed",
    "radar_range",
    "mode",
    "holding",
    "gear",
    "throttle",
    "brake_pressure",
    "position",
}


@pytest.fixture(scope="module")
def paper_runs():
    return simulate(PAPER.values())


def test_all_four_run_with_the_documented_columns(paper_runs):
    assert list(paper_runs.scenario.unique()) == list(PAPER)
    assert set(paper_runs.columns) == COLUMNS
    for name, run in paper_runs.groupby("scenario"):
        assert run.t.iloc[0] == 0.0 and run.t.iloc[-1] == pytest.approx(PAPER[name].duration - 0.02)


def test_modes(paper_runs):
    cc = paper_runs[paper_runs.scenario == "paper-cc-accel"]
    assert set(cc["mode"]) == {"CC"}
    cut = paper_runs[paper_runs.scenario == "paper-fc-cutin"]
    assert set(cut[cut.t < 5.0]["mode"]) == {"CC"} and set(cut[cut.t >= 5.0]["mode"]) == {"FC"}
    assert cut[cut.t >= 5.0].gap.iloc[0] == pytest.approx(30.0, abs=1e-9)


def test_compiled_loop_equals_stepping_the_controller_and_the_car():
    """The whole-run kernel against the ACC and the car stepped from Python: the same
    controller and plant code, so the same numbers (the plumbing is what is checked)."""
    scenario = PAPER["paper-fc-cutin"]
    fast = simulate([scenario])
    car = Vehicle()
    state = car.cruising_state(1, scenario.speed0)
    acc = ACC(scenario.set_speed, 0.02, policy=scenario.policy)
    lead = lead_of([scenario], acc.policy(state.speed))
    offset = None
    speeds, commands = [], []
    for i in range(len(fast)):
        t = i * 0.02
        present = lead.present(t)
        dist, v_lead = lead.state(t)
        if present[0] and offset is None:
            offset = state.position[0] + lead.gap0[0] - dist[0]
        gap = dist + offset - state.position if present[0] else np.array([-1.0])
        rng, rate = radar(gap, v_lead - state.speed, present)
        a_des = acc.step(rng, rate, state.speed, state.acceleration)
        speeds.append(state.speed[0])
        commands.append(a_des[0])
        car.follow(state, a_des, 0.02, dt=DEFAULT_DT, every=5)
    np.testing.assert_allclose(fast.speed, speeds, rtol=0, atol=1e-9)
    np.testing.assert_allclose(fast.a_des, commands, rtol=0, atol=1e-9)


def test_the_records_do_not_depend_on_how_the_batch_is_cut(monkeypatch):
    """Rows are independent: chunks of 4 rows give the records of the default cut, to
    the bit (roads with lanes and bends among them)."""
    import dataclasses

    from fuzzyacc.scenario.library import resolve
    from fuzzyacc.sim import closed_loop as CL

    cases = [s for s, _ in resolve("targets")]
    batch = [dataclasses.replace(cases[k % len(cases)], name=f"r{k}", duration=8.0, seed=k)
             for k in range(100)]  # fmt: skip
    _, default = CL.run_arrays(batch, every=5)
    monkeypatch.setattr(CL, "CHUNK_ROWS", 4)
    _, cut = CL.run_arrays(batch, every=5)
    assert np.array_equal(default, cut, equal_nan=True)
    assert np.isfinite(default[:, :, 0]).all() and np.ptp(default[:, :, 0]) > 1.0
