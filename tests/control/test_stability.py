"""The linearised string-stability analysis: against closed forms, and against the
simulated platoon it stands for."""

import numpy as np
import pytest

from fuzzyacc.control import stability as S
from fuzzyacc.control.settings import load_settings, settings_from_mapping, shipped_settings
from fuzzyacc.metrics.string import frequency_response
from fuzzyacc.vehicle.identify import identify

SPEED = 20.0  # m/s: the frequency test's (metrics.string.SWEEP_SPEED)


@pytest.fixture(scope="module")
def lags():
    return identify(speeds=(10.0, SPEED, 30.0))


def _no_lag(w):
    return np.ones_like(w, dtype=complex)


@pytest.mark.parametrize(
    "kp, kd, h",
    [(0.078, 0.33, 1.5), (0.9, 0.33, 1.5), (0.85, 0.33, 1.5), (2.0, 1.0, 1.0), (1.9, 3.0, 1.0)],
)
def test_without_lag_the_error_derivative_loop_needs_kp_h2_of_2(kp, kd, h):
    """The paper's structure with an ideal actuator: ``|G| <= 1`` everywhere exactly
    when ``kp h² >= 2`` (the derivative on the whole error: docs/traffic.md), whatever
    kd."""
    db, _ = S.peak(S.LoopGains(kp, 0.0, kd, 0.0, 0.0), h, _no_lag)
    assert (db <= 1e-6) == (kp * h * h >= 2.0), db


def test_the_measured_actuator_holds_its_static_gain_and_lags_at_high_frequency(lags):
    for lag in lags:
        low, high = lag.response[0], lag.response[-1]
        assert abs(abs(low) - 1.0) < 0.01 and abs(np.angle(low)) < 0.01
        assert np.degrees(np.angle(high)) < -30.0 and 0.0 < lag.tau < 0.2
        # the model is the measurement where measured
        np.testing.assert_allclose(lag.model(2 * np.pi * lag.frequencies), lag.response,
                                   rtol=1e-9)  # fmt: skip


def test_the_shipped_defaults_are_string_stable_on_the_grid_and_the_paper_is_not(lags):
    ours = S.grid(S.loop_gains(shipped_settings()), lags, (1.0, 1.5, 2.0))
    assert ours.stable.all(), ours
    paper = S.grid(S.loop_gains(load_settings("paper")), lags, (1.0, 1.5, 2.0))
    assert not paper.stable.any() and (paper.peak_db > 1.0).all(), paper


def test_the_linear_analysis_predicts_the_simulated_platoon(lags):
    """The first car's speed gain behind a lead at 20 ± 1 m/s, simulated (the plant, the
    lower controller, the fuzzy PID) against ``|G(jw)|`` of the linearised loop with the
    response measured at 20 m/s: within 0.01 without the kinematic floor, which the
    analysis leaves out; with it, as shipped, no higher (the floor only adds braking,
    where the lead brakes) and at most 1."""
    freqs = [0.02, 0.05, 0.1, 0.2]
    lag = next(x for x in lags if x.speed == SPEED)
    h = shipped_settings().safe_distance["constant-time-gap"].time_gap
    w = 2 * np.pi * np.array(freqs)
    linear = np.abs(S.car_to_car(w, S.loop_gains(), h, lag.model(w)))
    no_floor = settings_from_mapping({"kinematic_floor": False}, "no floor")
    sim = frequency_response(freqs, cars=1, controllers=("fuzzy-pid",), settings=no_floor)
    np.testing.assert_allclose(sim["gain"].to_numpy(), linear, atol=0.01)
    shipped = frequency_response(freqs, cars=1, controllers=("fuzzy-pid",))["gain"].to_numpy()
    assert (shipped <= linear + 0.005).all() and (shipped <= 1.0).all(), shipped
