"""The stop figures against a closed-form run: braking at a constant rate to rest."""

import numpy as np
import pandas as pd
import pytest

from fuzzyacc.metrics.stops import LOW_SPEED, stop_figures


def _run(decel=1.0, v0=10.0, gap0=60.0, lead=0.0, dt=0.02, seen_at=2.0):
    t = np.arange(0.0, 20.0, dt)
    v = np.clip(v0 - decel * np.clip(t - 1.0, 0.0, None), 0.0, None)
    x = np.cumsum(v) * dt
    gap = gap0 + lead * t - x
    radar = np.where(t >= seen_at, gap, -1.0)
    return pd.DataFrame({"t": t, "speed": v, "lead_speed": np.full_like(t, lead), "gap": gap,
                         "radar_range": radar})  # fmt: skip


def test_a_constant_deceleration_to_rest():
    got = stop_figures(_run(), 3.0)
    assert got["low_speed_decel"] == pytest.approx(1.0, abs=0.01)
    assert got["peak_decel_2s"] == pytest.approx(1.0, abs=0.01)
    # the 0.5 s mean falls from 1 to 0 over its window as the car comes to rest
    assert got["low_speed_jerk"] == pytest.approx(1.0 / 0.5, rel=0.05)
    assert got["lead_peak_decel_2s"] == 0.0
    run = _run()
    assert got["stopped_gap_m"] == pytest.approx(run.gap.iloc[-1])
    seen = run[run.radar_range >= 0].iloc[0]
    assert got["first_seen_need"] == pytest.approx(seen.speed**2 / (2 * (seen.gap - 3.0)))


def test_fast_cars_have_no_low_speed_figures():
    got = stop_figures(_run(decel=0.0, v0=2 * LOW_SPEED, lead=2 * LOW_SPEED), 3.0)
    assert got["low_speed_decel"] == 0.0 and got["low_speed_jerk"] == 0.0
    assert np.isnan(got["stopped_gap_m"]) and got["first_seen_need"] == 0.0
