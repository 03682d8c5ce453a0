"""Tolerances against published figures, and the lead-lag figure."""

import numpy as np
import pandas as pd
import pytest

from fuzzyacc.metrics.reference import lead_lag, within


def test_within_tolerances():
    assert within("min_speed_kmh", 70.0, 71.4) and not within("min_speed_kmh", 70.0, 71.6)
    assert within("final_gap_m", 79.19, 79.19 * 1.149)
    assert not within("max_accel", 0.31, 0.31 * 1.16)
    assert within("min_accel", -0.5, -0.56) and not within("min_accel", -0.5, -0.58)
    assert not within("time_to_target_s", 10.0, None)


def test_lead_lag():
    t = np.arange(0, 20, 0.1)
    lead = np.minimum(10 + t, 20.0)  # top speed at 10 s
    host = np.minimum(10 + 0.8 * t, 20.0)  # within 1 km/h of 20 at (10 - 1/3.6) / 0.8
    f = pd.DataFrame({"t": t, "speed": host, "lead_speed": lead})
    assert lead_lag(f) == pytest.approx((10 - 1 / 3.6) / 0.8 - 10.0, abs=0.11)
    f["lead_speed"] = np.nan
    assert lead_lag(f) is None
