"""Stop and go: the lead brakes at 2 m/s² from 50 km/h to a stop, stands, pulls away."""

import numpy as np
import pytest

from fuzzyacc.scenario.library import resolve
from fuzzyacc.sim.closed_loop import simulate

LEAD_STOPS, LEAD_GOES = 11.944, 26.944  # s, from the scenario file


#: the fuzzy PID under both profiles, and the fixed-gain PID baseline
@pytest.fixture(scope="module", params=[("paper", "fuzzy-pid"), ("iso15622", "fuzzy-pid"),
                                              ("paper", "pid")])  # fmt: skip
def run(request):
    profile, controller = request.param
    scenario = resolve("stop-and-go")[0][0]
    assert scenario.lead_speeds[2] == 0.0 and scenario.lead_times[2] == LEAD_STOPS
    return simulate([scenario], profile=profile, controller=controller)


def test_stops_two_to_five_metres_behind_without_collision(run):
    assert np.nanmin(run.gap) > 0
    stopped = run[(run.t > LEAD_STOPS) & (run.t < LEAD_GOES) & (run.speed == 0.0)]
    assert len(stopped) > 0.5 * (LEAD_GOES - LEAD_STOPS) / 0.02  # stopped most of the stand
    assert 2.0 <= stopped.gap.min() and stopped.gap.max() <= 5.0


def test_holds_without_creeping(run):
    still = run[(run.t > LEAD_STOPS) & (run.t < LEAD_GOES) & (run.speed == 0.0)]
    assert still.holding.all() and (still.brake_pressure > 0).all()
    assert still.position.max() - still.position.min() < 1e-6  # not a millimetre


def test_follows_the_lead_off(run):
    after = run[run.t > LEAD_GOES]
    assert not after.holding.iloc[-1]
    moving = after[after.speed > 1.0]
    assert moving.t.iloc[0] < LEAD_GOES + 3.0  # pulls away within 3 s of the lead
    end = run.iloc[-1]
    assert end.speed == pytest.approx(end.lead_speed, abs=1.0)  # and follows at its speed
    assert end.gap == pytest.approx(end.d_safe, rel=0.15)


@pytest.mark.parametrize("profile", ["paper", "iso15622"])
def test_stops_for_a_stopped_car_first_seen_at_the_radars_range(profile):
    """From 100 km/h a car standing 149 m ahead needs 2.64 m/s² on average: within both
    profiles, so the car stops behind it, 2-5 m short (the kinematic floor at work; the
    gap is far beyond the safe distance when it is first seen)."""
    from fuzzyacc.scenario.scenario import Scenario

    ahead = Scenario("stopped-ahead", 40.0, 100 / 3.6, 100 / 3.6, [0.0], [0.0], 149.0, 0.0)
    run = simulate([ahead], profile=profile)
    assert run.speed.iloc[-1] == 0.0 and run.holding.iloc[-1]
    assert 2.0 <= run.gap.min() <= 5.0
