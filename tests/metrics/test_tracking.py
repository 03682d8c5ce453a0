"""Settling time and overshoot on hand-made errors."""

import numpy as np
import pandas as pd
import pytest

from fuzzyacc.metrics.batch import of_frame
from fuzzyacc.metrics.tracking import overshoot, settling_time, spacing_tracking, speed_tracking


def test_settling_time_is_the_last_exit_from_the_band():
    t = np.arange(0, 10, 0.1)
    err = np.where(t < 3.0, 5.0, np.where(t < 4.0, -2.0, 0.5))
    assert settling_time(t, err, 1.0) == pytest.approx(4.0)
    assert settling_time(t, np.full(t.size, 3.0), 1.0) is None
    assert settling_time(t, np.zeros(t.size), 1.0) == 0.0


def test_overshoot_is_measured_past_zero_from_the_start_side():
    assert overshoot(np.array([-10.0, -3.0, 0.0, 1.5, 0.2]), 1.0) == 1.5
    assert overshoot(np.array([10.0, 3.0, 0.5]), 1.0) == 0.0
    assert overshoot(np.array([0.2, -4.0, 3.0]), 1.0) == 4.0  # started settled: either way


def test_speed_tracking_in_kmh():
    t = np.arange(0, 30, 0.02)
    v = 20.0 + 2.0 * np.exp(-t / 2) * np.cos(t)  # starts 2 m/s above, swings below
    got = speed_tracking(t, v, 20.0)
    assert got["overshoot"] == pytest.approx(
        -3.6 * (2.0 * np.exp(-t / 2) * np.cos(t)).min(), rel=1e-6
    )
    assert got["settling_time_s"] > 0


def test_spacing_tracking_ignores_time_without_a_lead():
    t = np.arange(0, 10, 0.1)
    gap = np.where(t < 5, np.nan, 50.0)
    got = spacing_tracking(t, gap, np.full(t.size, 49.0))
    assert got == {"settling_time_s": 5.0, "overshoot": 1.0}


def test_the_speed_error_is_against_the_set_speed_the_run_aimed_at():
    """Slowing from 30 to 20 m/s for a bend (the record's ``set_speed``) and back,
    exactly as the set speed goes: no speed error and at the set speed from the start;
    against the driver's 30 m/s alone (a frame without the column, as a recorded car's)
    the RMS error is that of the slow stretch, in km/h."""
    t = np.arange(0.0, 60.0, 0.02)
    aimed = np.where((t > 20.0) & (t < 40.0), 20.0, 30.0)
    frame = pd.DataFrame({"t": t, "speed": aimed, "set_speed": aimed, "gap": np.nan})
    got = of_frame(frame, set_speed=30.0)[0]
    assert got["rms_speed_error_kmh"] == 0.0 and got["time_to_target_s"] == 0.0
    alone = of_frame(frame.drop(columns="set_speed"), set_speed=30.0)[0]
    slow = np.mean(aimed < 30.0)
    assert alone["rms_speed_error_kmh"] == pytest.approx(36.0 * np.sqrt(slow), rel=1e-12)
