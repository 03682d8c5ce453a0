"""Saturation profiles."""

import numpy as np
import pytest

from fuzzyacc.control import load_profiles


def test_paper_profile_clips_at_3():
    paper = load_profiles()["paper"]
    np.testing.assert_array_equal(paper.apply([-5, 0.5, 4], [0, 0, 0], 20.0, 0.01), [-3, 0.5, 3])


def test_iso_profile_limits_and_jerk():
    iso = load_profiles()["iso15622"]
    assert (iso.a_min, iso.a_max) == (-3.5, 2.0)
    assert iso.jerk_limit(30.0) == 2.5 and iso.jerk_limit(2.0) == 5.0
    assert iso.jerk_limit(12.5) == pytest.approx(3.75)
    a = 0.0
    for _ in range(100):  # 1 s at 10 ms towards +2 at 25 m/s: 2.5 m/s^3
        a = float(iso.apply(3.0, a, 25.0, 0.01))
    assert a == pytest.approx(2.0)
    assert float(iso.apply(2.0, 0.0, 25.0, 0.01)) == pytest.approx(0.025)
