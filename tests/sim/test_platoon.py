"""Platoons on the batch axis: each car's radar sees the car ahead, the first car is the
same as a single replay, and chunking for threads never splits a platoon."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from fuzzyacc.scenario.recorded import replay_scenario, resolve_traces
from fuzzyacc.scenario.scenario import Scenario
from fuzzyacc.sim import closed_loop
from fuzzyacc.sim.closed_loop import chunk_bounds, run_arrays, simulate
from fuzzyacc.sim.platoon import platoon_ahead, simulate_platoon, simulate_platoons, trace_starts


def _brake_head(duration=40.0) -> Scenario:
    return Scenario(
        "brake", duration, 20.0, 30.0, [0, 10, 14, 24, 28], [20, 20, 12, 12, 20], -1.0, 0.0
    )


def test_each_car_sees_the_car_ahead_and_keeps_its_distance():
    frame = simulate_platoons([_brake_head()], [[(20.0, -1.0)] * 4])
    cars = [frame[frame["car"] == k] for k in range(1, 5)]
    for k in range(1, 4):  # the lead of car k+1 is car k, read at the same instant
        np.testing.assert_array_equal(
            cars[k]["lead_speed"].to_numpy(), cars[k - 1]["speed"].to_numpy()
        )
    for c in cars:
        assert c["gap"].min() > 0.6 * c["d_safe"].min()
        assert c["gap"].iloc[0] == pytest.approx(c["d_safe"].iloc[0], rel=1e-6)


def test_the_first_car_of_a_platoon_is_a_single_replay():
    tr = resolve_traces("platoon7_f2_Tesla_Model3")[0]
    alone = simulate([replay_scenario(tr)])
    first = simulate_platoon(tr, 3)
    first = first[first["car"] == 1]
    for col in ("speed", "gap", "a_des"):
        np.testing.assert_allclose(first[col].to_numpy(), alone[col].to_numpy(), atol=1e-9)


def test_trace_starts_use_the_recorded_cars_then_the_safe_distance():
    tr = resolve_traces("platoon7_f2_Tesla_Model3")[0]
    starts = trace_starts(tr, 3)
    assert starts[0] == (tr.speeds[1][0], tr.gaps[0][0])
    assert starts[1] == (tr.speeds[1][0], -1.0) and starts[2][1] == -1.0


def test_chunks_never_split_a_platoon(monkeypatch):
    ahead = platoon_ahead([3, 4, 1, 5, 2])
    assert list(ahead[:8]) == [-1, 0, 1, -1, 3, 4, 5, -1]
    for n in (1, 2, 3, 5, 8):
        bounds = chunk_bounds(ahead, n)
        assert bounds[0] == 0 and bounds[-1] == ahead.size
        assert all(ahead[b] == -1 for b in bounds[:-1])
    # 20 platoons in one batch (many chunks) run as each alone: nothing crosses a chunk
    monkeypatch.setattr(closed_loop, "PARALLEL_FROM", 10**9)  # the threaded kernel's code
    heads = [dataclasses.replace(_brake_head(12.0), name=f"p{i}", speed0=15.0 + i * 0.5)
             for i in range(20)]  # fmt: skip
    together = simulate_platoons(heads, [[(h.speed0, -1.0)] * 4 for h in heads])
    for h in (heads[0], heads[7], heads[19]):
        alone = simulate_platoons([h], [[(h.speed0, -1.0)] * 4])
        mine = together[together["platoon"] == h.name]
        np.testing.assert_array_equal(mine["speed"].to_numpy(), alone["speed"].to_numpy())


def test_ahead_must_chain_to_the_row_before():
    s = [_brake_head(1.0)] * 3
    with pytest.raises(ValueError, match="ahead"):
        run_arrays(s, ahead=[-1, 0, 0])
    with pytest.raises(ValueError, match="ahead"):
        run_arrays(s, ahead=[-1, 0])
