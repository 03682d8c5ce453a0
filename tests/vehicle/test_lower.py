"""The lower controller with the plant: a_des in, acceleration out."""

import numpy as np
import pytest

from fuzzyacc.vehicle.tracking import tracking_grid


@pytest.fixture(scope="module")
def grid():
    return tracking_grid()


def test_steps_and_ramps_are_followed_within_0_15_rms(grid):
    scored = ~np.isnan(grid.rms)
    # every case that leaves something to score is followed; most cases do
    assert scored.mean() > 0.85
    worst = np.nanargmax(grid.rms)
    assert grid.rms[worst] <= 0.15, grid.frame().iloc[worst].to_dict()


def test_what_is_left_out_is_accounted_for(grid):
    frame = grid.frame()
    unscored = frame[frame.rms.isna()]
    # left out only where the car stops within the window or cannot do what is asked
    assert set(unscored.target) <= {-3.0, -2.0, -1.0, 1.5, 2.0}
    assert np.all((unscored.speed_kmh <= 10) | (unscored.infeasible_s > 1.0))
    assert frame.shift_excluded_s.sum() > 0  # shifts happened and were reported


def test_throttle_and_brake_never_together(grid):
    run = grid.run
    assert not np.any((run["throttle_command"] > 0) & (run["brake_command"] > 0))


def test_zero_demand_holds_speed(car):
    # it follows an acceleration, not a speed: the mean acceleration error stays tiny
    run = car.follow(car.initial_state(3, [5.0, 20.0, 35.0]), 0.0, 20.0)
    assert np.all(np.abs(run["acceleration"].mean(axis=1)) < 0.01)
    np.testing.assert_allclose(run["speed"][:, -1], [5.0, 20.0, 35.0], atol=0.2)


def test_stops_and_holds_at_standstill(car):
    run = car.follow(car.initial_state(1, 10.0), -2.0, 8.0)
    assert np.all(run["speed"][0, run.t > 6.0] == 0.0)  # stopped, and no creep
    assert run["brake_pressure"][0, -1] > 0.5


def test_grade_is_absorbed_by_the_integral_term(car):
    run = car.follow(car.initial_state(2, 20.0), 0.0, 15.0, grade=[0.06, -0.06])
    np.testing.assert_allclose(run["acceleration"][:, -400:], 0.0, atol=0.02)


def test_coasting_table_is_uniform_and_indexed_as_searched(car):
    from fuzzyacc.vehicle._plant import interp_uniform

    wt, table = car.coast
    torque = table[0]
    np.testing.assert_allclose(np.diff(wt), wt[1] - wt[0], rtol=1e-12)
    x = np.concatenate([np.random.default_rng(0).uniform(-10, 1010, 5000), wt])
    got = np.array([interp_uniform(v, wt, table) for v in x])
    np.testing.assert_allclose(got, np.interp(x, wt, torque), rtol=0, atol=1e-9)


def test_on_a_slippery_road_the_brakes_reach_the_adhesion_limit(car):
    """Past the first axle's limit that axle slides and only the other's brake adds
    force: the pressure goes on rising until the car decelerates as asked, or at what
    the tyres give, ``g (mu cos θ + sin θ)``, with the drag, on ice downhill (before, the
    brake gains alone: 2.66 of the 3.09 m/s² such tyres give)."""
    mu, grade = car.params.road.adhesion * 0.475, -0.088
    theta = np.arctan(grade)
    road = car.params.road.gravity * (mu * np.cos(theta) + np.sin(theta))
    run = car.follow(car.initial_state(3, 25.0), [-3.0, -3.5, -3.0], 3.0,
                     grade=[0.0, grade, 0.0], adhesion=[0.4, 0.475, 1.0])  # fmt: skip
    settled = run["acceleration"][:, run.t > 1.5].mean(axis=1)
    assert settled[0] == pytest.approx(-3.0, abs=0.05)  # 3.3 given: as asked
    assert -3.45 < settled[1] < -0.97 * road  # the tyres' limit (and drag): not the ask
    assert settled[2] == pytest.approx(-3.0, abs=0.05)  # a road that grips
