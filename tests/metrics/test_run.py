"""Run metrics on signals whose answers are known by hand."""

import numpy as np
import pandas as pd
import pytest

from fuzzyacc.figures import METRIC_KEYS
from fuzzyacc.metrics.run import run_metrics, smoothed_acceleration


def frame(t, speed, gap=None, lead_speed=None):
    n = len(t)
    nan = np.full(n, np.nan)
    return pd.DataFrame(
        {
            "t": t,
            "speed": speed,
            "gap": nan if gap is None else gap,
            "lead_speed": nan if lead_speed is None else lead_speed,
        }
    )


def test_smoothed_acceleration_of_a_parabola_is_exact():
    t = np.arange(0, 10, 0.02)
    v = 10 + 0.5 * t + 0.1 * t**2  # a = 0.5 + 0.2 t; central differences are exact
    a = smoothed_acceleration(t, v)
    np.testing.assert_allclose(a[20:-20], 0.5 + 0.2 * t[20:-20], atol=1e-9)


def test_smoothing_removes_a_shift_spike_but_keeps_the_mean():
    t = np.arange(0, 4, 0.02)
    a_true = np.full(t.size, 1.0)
    a_true[100:103] = 6.0  # 0.06 s spike, like a shift's torque transient
    v = np.concatenate([[0.0], np.cumsum(a_true[:-1] * 0.02)])
    a = smoothed_acceleration(t, v)
    assert a.max() < 2.2 and a.max() > 1.5


def test_speed_and_target_figures():
    t = np.arange(0, 20, 0.02)
    v = np.minimum(10 + t, 20.0)  # reaches 20 m/s at t = 10 s, 1 km/h before at 9.72 s
    m = run_metrics(frame(t, v), set_speed=20.0)
    assert set(METRIC_KEYS) <= set(m)
    assert m["peak_speed_kmh"] == pytest.approx(72.0)
    assert m["min_speed_kmh"] == pytest.approx(36.0)
    assert m["time_to_target_s"] == pytest.approx(10 - 1 / 3.6, abs=0.021)
    assert m["max_accel"] == pytest.approx(1.0)
    assert m["min_gap_m"] is None and m["min_ttc_s"] is None and m["collision"] is False


def test_gap_time_gap_and_ttc_of_a_closing_pair():
    t = np.arange(0, 10, 0.02)
    v = np.full(t.size, 20.0)
    lead = np.full(t.size, 15.0)
    gap = 60.0 - 5.0 * t  # closing at 5 m/s
    m = run_metrics(frame(t, v, gap, lead), set_speed=20.0)
    assert m["min_gap_m"] == pytest.approx(gap[-1])
    assert m["min_time_gap_s"] == pytest.approx(gap[-1] / 20.0)
    assert m["min_ttc_s"] == pytest.approx(gap[-1] / 5.0)
    assert not m["collision"]
    m = run_metrics(frame(t, v, 30.0 - 5.0 * t, lead), set_speed=20.0)
    assert m["collision"] and -0.1 < m["min_gap_m"] <= 0
    assert m["final_gap_m"] == m["min_gap_m"]  # the run ends at the contact, at 6 s
