"""A run ends at contact: from the step the gap reaches zero the colliding pair's record
holds (gap 0, never the overlap that driving on would give), the car no longer moves,
and the collision's time and closing speed are reported. In a platoon a car that hit
the one ahead stands as a wreck for the car behind."""

from __future__ import annotations

import numpy as np
import pytest

from fuzzyacc.metrics.suite import run_suite
from fuzzyacc.scenario.library import resolve
from fuzzyacc.sim.closed_loop import simulate
from fuzzyacc.sim.platoon import simulate_platoons
from fuzzyacc.units import ms_to_kmh

HELD = ("speed", "acceleration", "a_des", "gap", "d_safe", "lead_speed", "gear", "throttle",
        "brake_pressure", "position", "mode")  # fmt: skip


@pytest.fixture(scope="module")
def beyond():
    cases = [s for s, _ in resolve("standard") if s.beyond_authority]
    runs, rows = run_suite(cases)
    return cases, runs, rows


def test_the_suites_collisions_end_their_runs(beyond):
    cases, runs, rows = beyond
    assert len(cases) >= 5
    for s, row in zip(cases, rows, strict=True):
        run = runs[runs.scenario == s.name]
        assert np.nanmin(run.gap) == 0.0 and row["min_gap_m"] == 0.0, s.name  # no overlap
        k = int(np.argmax(run.gap.to_numpy() <= 0.0))
        assert row["collision_s"] == pytest.approx(run.t.iloc[k])
        closing = run.speed.iloc[k] - run.lead_speed.iloc[k]
        assert row["impact_speed_kmh"] == pytest.approx(ms_to_kmh(closing)) and closing > 0
        after = run.iloc[k:]
        assert len(after) > 10
        for channel in HELD:
            assert after[channel].nunique(dropna=False) == 1, (s.name, channel)
        assert row["takeover_request_s"] < row["collision_s"] and row["safety_pass"]
        # the figures are the run's up to the contact, not of the held record after it
        assert row["time_gap_below_s"] < row["collision_s"]
        assert row["final_speed_kmh"] == pytest.approx(ms_to_kmh(run.speed.iloc[k]))


def test_impact_speed_within_what_braking_from_first_sight_allows(beyond):
    """A stopped car first seen at the radar's range ``d`` from ``v0``: the impact speed
    lies between ``v0`` (no braking) and ``sqrt(v0² - 2 a d)``, ``a`` the car's hardest
    deceleration in the run."""
    cases, runs, rows = beyond
    k = [s.name for s in cases].index("approach-stopped-130kmh")
    s, row = cases[k], rows[k]
    run = runs[runs.scenario == s.name]
    seen = run[run.radar_range >= 0].iloc[0]
    v0, d = seen.speed, seen.radar_range
    hardest = -run.acceleration.min()
    v_impact = row["impact_speed_kmh"] / 3.6
    assert np.sqrt(v0**2 - 2 * hardest * d) <= v_impact < v0
    # had it driven on braking as at contact, into a car at rest: v² / 2a further
    at = run[run.gap <= 0.0].iloc[0]
    assert row["overlap_m"] == pytest.approx(v_impact**2 / (2 * -at.acceleration))
    assert all(0.0 < r["overlap_m"] < 100.0 for r in rows)
    assert 100.0 < d < 200.0 and 3.0 < hardest < 4.0  # the radar's range; ACC's authority


def test_the_stepped_loop_ends_the_run_alike():
    s = next(s for s, _ in resolve("standard") if s.name == "lead-brake-8ms2")
    compiled = simulate([s])
    stepped = simulate([s], timed=True)  # the same ACC stepped from Python
    for channel in HELD:
        assert compiled[channel].equals(stepped[channel]), channel
    assert compiled.gap.min() == 0.0


def test_a_wreck_stands_for_the_car_behind():
    head = next(s for s, _ in resolve("standard") if s.name == "lead-brake-8ms2")
    v0 = head.speed0
    frame = simulate_platoons([head], [[(v0, -1.0), (v0, -1.0), (v0, -1.0)]])
    first = frame[frame.car == 1]
    hit = int(np.argmax(first.gap.to_numpy() <= 0.0))
    assert first.gap.iloc[hit] == 0.0  # the first car hit the braking lead
    second = frame[frame.car == 2]
    assert (second.lead_speed.iloc[hit + 1 :] == 0.0).all()  # the car ahead stands
    assert np.nanmin(frame.gap) >= 0.0
