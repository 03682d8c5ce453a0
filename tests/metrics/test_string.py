"""String-stability figures on signals whose answer is known, and the frequency test
against the linear analysis of the spacing loop."""

from __future__ import annotations

import numpy as np
import pytest

from fuzzyacc.control.settings import load_settings
from fuzzyacc.metrics.string import (
    damps,
    fitted_policy,
    frequency_response,
    sinusoid_amplitude,
    string_metrics,
)


def test_fitted_policy_recovers_a_line():
    v = np.linspace(2, 30, 50)
    assert fitted_policy(v, 2.5 + 1.2 * v) == pytest.approx((2.5, 1.2))


def _string(ratio: float, cars: int = 4):
    """Cars on a speed ramp, each keeping 3 m + 1.5 s plus a spacing error that is a
    cosine shrinking (or growing) by ``ratio`` per car (five whole cycles: orthogonal to
    the ramp, so the fitted line is the policy and the residual the cosine)."""
    t = np.arange(0, 100, 0.1)
    speeds = np.tile(10.0 + 0.1 * t, (cars + 1, 1))
    e = np.cos(2 * np.pi * 0.05 * t)
    gaps = np.array([3.0 + 1.5 * speeds[k + 1] + ratio**k * e for k in range(cars)])
    return t, speeds, gaps


@pytest.mark.parametrize("ratio", [0.8, 1.25])
def test_ratios_of_a_known_string(ratio):
    m = string_metrics(*_string(ratio))
    np.testing.assert_allclose(m["l2_ratio"], ratio, rtol=0.02)
    np.testing.assert_allclose(m["peak_ratio"], ratio, rtol=0.02)
    assert damps(m) == (ratio < 1)
    assert len(m["cars"]) == 4 and m["moving_s"] == pytest.approx(100.0)
    one = m["cars"][0]
    assert one["spacing_error_l2"] == pytest.approx(np.sqrt(100 / 2), rel=0.02)  # sqrt(T/2)
    assert one["fitted_time_gap_s"] == pytest.approx(1.5, abs=1e-3)
    assert one["fitted_standstill_m"] == pytest.approx(3.0, abs=0.02)


def test_standstill_samples_are_left_out():
    t, speeds, gaps = _string(0.9)
    speeds[:, :200] = 0.0
    gaps[:, :200] = 50.0  # a gap no time-gap law holds: must not count
    assert string_metrics(t, speeds, gaps)["moving_s"] == pytest.approx(80.0)
    assert string_metrics(t, speeds, gaps)["cars"][0]["spacing_error_peak_m"] < 1.01


def test_sinusoid_amplitude_is_exact():
    t = np.arange(0, 50, 0.02)
    x = 7 + 0.3 * np.sin(2 * np.pi * 0.2 * t + 0.7)
    assert sinusoid_amplitude(t, x, 0.2) == pytest.approx(0.3, rel=1e-9)


def test_the_paper_structure_amplifies_at_low_frequency_as_its_linear_loop_says():
    """With a = kp*e + kd*de/dt on e = gap - (d0 + h*v) (the paper's structure: the
    derivative on the whole error), the car-to-car gain exceeds 1 at low frequency
    unless kp*h^2 >= 2; the paper's gains (kp = 0.078 /s², h = 1.5 s) give 0.18, so the
    gain must pass 1 at low frequency and fall well below it at 0.2 Hz, where the car's
    own lag filters the lead's motion. (The shipped defaults, the derivative on the
    range rate, are string stable: tests/control/test_stability.py.)"""
    s = load_settings("paper")
    kp = s.following.base_gains[0]
    h = s.safe_distance["constant-time-gap"].time_gap
    assert kp * h**2 < 2 and s.following.derivative_on == "error"
    r = frequency_response([0.02, 0.2], cars=2, controllers=("pid", "fuzzy-pid"), settings=s)
    for controller, rows in r.groupby("controller"):
        low = rows[rows.frequency_hz == 0.02]["gain"]
        high = rows[rows.frequency_hz == 0.2]["gain"]
        assert (low > 1.0).all() and (low < 1.3).all(), controller
        assert (high < 0.6).all(), controller


def test_a_known_policy_is_measured_against_not_fitted():
    """Errors that a line fits (a lag proportional to speed on a ramp) vanish against the
    fitted line but not against the policy the cars run: ratios then are the errors'."""
    t = np.arange(0, 100, 0.1)
    speeds = np.tile(10.0 + 0.1 * t, (4, 1))
    safe = np.array([3.0 + 1.5 * speeds[k + 1] for k in range(3)])
    gaps = np.array([safe[k] + 0.5**k * (1.0 + 0.2 * speeds[k + 1]) for k in range(3)])
    fitted = string_metrics(t, speeds, gaps)
    assert max(c["spacing_error_l2"] for c in fitted["cars"]) < 1e-9  # all fitted away
    known = string_metrics(t, speeds, gaps, safe)
    np.testing.assert_allclose(known["l2_ratio"], 0.5, rtol=1e-9)
    assert known["cars"][0]["fitted_time_gap_s"] == pytest.approx(1.7)  # still reported
