"""The road and the radar in the closed loop: grade where the car is, the adhesion
limit, and the radar's latency, noise, dropouts and the target track; several vehicles."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from fuzzyacc.scenario._kernels import normal, uniform
from fuzzyacc.scenario.library import resolve
from fuzzyacc.scenario.scenario import OtherVehicle, Radar, Scenario
from fuzzyacc.sim.closed_loop import simulate
from fuzzyacc.vehicle import Vehicle, load_vehicle
from fuzzyacc.vehicle import _plant as P


def _follow(duration=40.0, **kw):
    """Following at 80 km/h; the lead brakes at 2 m/s² to 40 km/h at 15 s."""
    base = Scenario("f", duration, 22.2, 30.0, [0, 15, 20.55], [22.2, 22.2, 11.1], -1.0, 0.0)
    return dataclasses.replace(base, **kw)


def test_grade_acts_where_the_car_is():
    flat = Scenario("flat", 40.0, 20.0, 20.0)
    hill = dataclasses.replace(flat, name="hill", road_x=[0, 300, 310], road_grade=[0, 0, 0.06])
    runs = simulate([flat, hill])
    a, b = (runs[runs.scenario == n] for n in ("flat", "hill"))
    before = (b.position < 299.0).to_numpy()
    np.testing.assert_array_equal(a.speed.to_numpy()[before], b.speed.to_numpy()[before])
    after = b[b.position > 320]
    assert after.throttle.mean() > 1.5 * a[a.position > 320].throttle.mean()
    assert abs(after.speed.iloc[-1] - 20.0) < 0.3  # the cruise holds the set speed uphill


def test_deceleration_never_beyond_adhesion():
    """|m a| <= mu m g + rolling + aerodynamic resistance: the tyres give no more."""
    car = Vehicle()
    pv = car.step_parameters(0.004)
    road = load_vehicle().road
    s = _follow(adhesion=0.3, lead_speeds=[22.2, 22.2, 0.0], lead_times=[0, 15, 18.7])
    run = simulate([s], profile="iso15622")
    v = run.speed.to_numpy()
    a = np.gradient(v, run.t.to_numpy())
    mass = pv[P.P_MASS]
    resist = np.array([sum(P.road_loads(x, 0.0, pv)[:2]) for x in v]) / mass
    limit = 0.3 * road.adhesion * road.gravity + resist
    assert (a >= -limit * 1.01).all()
    assert a.min() < -0.9 * limit.max()  # it did brake as hard as the road allows


@pytest.mark.parametrize("latency", [0.1, 0.3])
def test_latency_delays_the_report(latency):
    run = simulate([_follow(radar=Radar(latency=latency))])
    lag = round(latency / 0.02)
    reported, true = run.radar_range.to_numpy(), run.gap.to_numpy()
    np.testing.assert_allclose(reported[lag + 1 :], true[1:-lag], atol=1e-9)


def test_noise_has_its_spread_and_belongs_to_the_seed():
    noisy = _follow(duration=60.0, radar=Radar(range_noise=0.5, rate_noise=0.1), seed=1)
    runs = simulate(
        [noisy, dataclasses.replace(noisy, name="g"), dataclasses.replace(noisy, name="h", seed=2)]
    )
    f, g, h = (runs[runs.scenario == n] for n in ("f", "g", "h"))
    err = (f.radar_range - f.gap).to_numpy()
    assert abs(err.mean()) < 0.03 and err.std() == pytest.approx(0.5, rel=0.05)
    np.testing.assert_array_equal(f.speed.to_numpy(), g.speed.to_numpy())  # not the row
    assert not np.array_equal(f.speed.to_numpy(), h.speed.to_numpy())
    alone = simulate([noisy])
    np.testing.assert_array_equal(alone.speed.to_numpy(), f.speed.to_numpy())


def test_uniform_and_normal_draws():
    u = np.array([uniform(7, i, 3) for i in range(20000)])
    assert 0 < u.min() and u.max() < 1 and abs(u.mean() - 0.5) < 0.01
    z = np.array([normal(7, i, 0) for i in range(20000)])
    assert abs(z.mean()) < 0.03 and z.std() == pytest.approx(1.0, abs=0.03)


def test_dropouts_at_their_rate_and_the_track_holds_the_target():
    s = _follow(duration=60.0, radar=Radar(dropout=0.3), seed=4)
    run = simulate([s])
    lost = (run.radar_range < 0).to_numpy()
    assert lost.mean() == pytest.approx(0.3, abs=0.02)
    # runs of lost reports are short (0.3^25 for a 0.5 s run): the ACC stays in FC
    assert (run["mode"] == "FC").all()
    clean = simulate([dataclasses.replace(s, radar=Radar())])
    assert abs(run.gap.min() - clean.gap.min()) < 1.0


def test_the_nearest_vehicle_in_lane_is_the_target():
    slower = OtherVehicle([0.0], [12.0], 400.0)  # the lead would reach it at 36 s
    s = _follow(duration=50.0, lead_out=20.0, others=[slower], lead_times=[0.0], lead_speeds=[22.2])
    run = simulate([s])
    before, after = run[run.t < 20], run[run.t >= 20.02]
    assert (before.lead_id == 0).all() and (after.lead_id == 1).all()
    assert after.lead_speed.iloc[0] == pytest.approx(12.0)
    expected = 400.0 + 12.0 * 20.02 - after.position.iloc[0]
    assert after.gap.iloc[0] == pytest.approx(expected, abs=1e-6)
    assert run.gap.min() > 3.0  # it slows behind the slower car it found


def test_a_revealed_vehicle_is_a_new_target_not_a_braking_lead():
    """At the cut-out the range jumps from the lead (36 m) to a car at 50 km/h 120 m
    ahead: closing at 8.3 m/s from 117 m needs 0.3 m/s². Taken as the lead braking
    (its speed dropping 8 m/s in a step) it would brake hard; as a new target it eases."""
    ((scenario, _),) = resolve("cut-out-slower")
    run = simulate([scenario])
    after = run[(run.t > 19.9) & (run.t < 23)]
    assert after.lead_id.iloc[-1] == 1
    assert after.a_des.min() > -1.0


def test_scenarios_with_their_own_vehicle_profile_and_rate_run_in_their_own_batches():
    base = _follow(duration=20.0)
    own = [
        dataclasses.replace(base, name="vehicle", vehicle="c-class-hatchback"),
        dataclasses.replace(base, name="profile", profile="iso15622"),
        dataclasses.replace(base, name="rate", control_dt=0.04),
    ]
    runs = simulate([base, *own])
    assert list(runs.scenario.unique()) == ["f", "vehicle", "profile", "rate"]
    f, vehicle, profile, rate = (runs[runs.scenario == n] for n in runs.scenario.unique())
    np.testing.assert_array_equal(f.speed.to_numpy(), vehicle.speed.to_numpy())  # same car
    iso = simulate([base], profile="iso15622")
    np.testing.assert_array_equal(profile.speed.to_numpy(), iso.speed.to_numpy())
    assert np.diff(rate.t.to_numpy())[0] == pytest.approx(0.04) and len(rate) == len(f) // 2
