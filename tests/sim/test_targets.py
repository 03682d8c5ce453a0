"""Target selection and curve speed in closed loop: the ACC follows the vehicle in its
lane, not the one beside it, on straights and bends, under radar noise, whatever the
controller; it takes a car that changes into its lane and lets go of one that leaves;
it slows for a tight bend before reaching it."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from fuzzyacc.control.registry import names
from fuzzyacc.metrics.run import run_metrics
from fuzzyacc.metrics.suite import run_suite
from fuzzyacc.scenario.library import resolve
from fuzzyacc.sim.closed_loop import simulate


def _one(name):
    ((s, _),) = resolve(name)
    return s


def _rebuilt(s, keep):
    """The scenario with only the vehicles ``keep`` (the radar's noise unchanged)."""
    first = keep[0]
    return dataclasses.replace(
        s, name=s.name + "-alone", lead_times=first.times, lead_speeds=first.speeds,
        lead_gap0=first.gap0, lead_in=first.t_in, lead_out=first.t_out,
        lead_lateral_t=first.lateral_t, lead_lateral_d=first.lateral_d,
        lead_size=(first.width, first.length), others=keep[1:])  # fmt: skip


SIDE_BY_SIDE = ("discrimination-side-by-side", "discrimination-slower-beside", "curve-250m",
                "curve-500m", "curve-125m")  # fmt: skip


@pytest.mark.parametrize("controller", names())
def test_every_controller_follows_the_vehicle_in_its_lane(controller):
    cases = [_one(n) for n in SIDE_BY_SIDE]
    runs = simulate(cases, controller=controller)
    for s in cases:
        run = runs[runs.scenario == s.name]
        assert s.radar.azimuth_noise > 0 and s.radar.range_noise > 0, s.name  # under noise
        # the in-lane vehicle is the first: the target from the first step to the last,
        # and the vehicle beside is never taken
        assert (run.target_id == 0).all(), (s.name, controller, run.target_id.value_counts())
        assert not run.gap.isna().any() and (run.lead_id == 0).all(), s.name
        assert not run_metrics(run, s.set_speed)["collision"], s.name


@pytest.mark.parametrize("name", ["curve-250m", "discrimination-slower-beside"])
def test_the_car_beside_changes_nothing(name):
    """Not one bit of the run moves for the car in the next lane: with it taken away
    the record is the same."""
    s = _one(name)
    beside = s.vehicles()[1].name
    alone = _rebuilt(s, [o for o in s.vehicles() if o.name != beside])
    runs = simulate([s, alone])
    a, b = (runs[runs.scenario == n].drop(columns="scenario").reset_index(drop=True)
            for n in (s.name, alone.name))  # fmt: skip
    assert a.equals(b)


def _lane_change(name):
    """A scenario whose first vehicle changes lanes, its run (checked free of
    collisions), the run's times and targets, and when the lane change starts and ends."""
    s = _one(name)
    run = simulate([s])
    assert not run_metrics(run, s.set_speed)["collision"]
    change = s.vehicles()[0]
    start, end = change.lateral_t[1], change.lateral_t[2]
    return s, run.t.to_numpy(), run.target_id.to_numpy(), start, end


def test_a_car_changing_into_the_lane_is_taken_once_in_the_path():
    s, t, target, start, end = _lane_change("cut-in-lane-change")
    taken = t[np.argmax(target == 0)]
    assert (target[t < start] == -1).all()  # beside the host first: no target
    assert start < taken < end  # inside the lane change
    # it is taken when its offset is within the half width (with the filter's lag)
    u = (taken - start) / (end - start)
    offset = s.vehicles()[0].lateral_d[1] * (1 - u**3 * (10 - 15 * u + 6 * u * u))
    assert 0.5 * s.in_path_half_width < offset < s.in_path_half_width + 0.6
    assert (target[t >= taken] == 0).all()


def test_a_car_leaving_the_lane_is_let_go_and_the_next_one_taken():
    _, t, target, start, end = _lane_change("cut-out-lane-change")
    assert (target[t < start] == 0).all()
    switch = t[np.argmax(target == 1)]
    assert start < switch < end
    assert (target[t > end] == 1).all()


def test_the_host_slows_for_a_tight_bend_before_it_within_iso_limits():
    s = _one("curve-125m-slow-down")
    run, (row,) = run_suite([s])
    x, v = run.position.to_numpy(), run.speed.to_numpy()
    curvature = np.interp(x, s.curvature_x, np.abs(s.curvature))
    allowed = math.sqrt(s.curve_speed.lateral_accel * 125.0)
    arc = s.curvature_x[2]  # where the bend reaches its full curvature
    assert v[0] > allowed + 10.0
    assert v[np.searchsorted(x, arc)] <= allowed * 1.02  # at the bend's speed on reaching it
    lateral = v**2 * curvature
    assert lateral.max() <= s.curve_speed.lateral_accel * 1.05
    assert row["iso_ok"] and row["max_jerk"] <= 2.5 and row["min_accel"] > -1.0
    # the set speed the bend allowed: the driver's far from it, the bend's in it
    assert run.set_speed.iloc[0] == pytest.approx(s.set_speed)
    assert run.set_speed[x > arc + 50].max() == pytest.approx(allowed, rel=1e-6)
