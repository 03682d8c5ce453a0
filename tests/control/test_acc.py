"""The upper controller: mode switch and bumpless transfer."""

import numpy as np
import pytest

from fuzzyacc.control.acc import ACC


def test_no_target_is_cruise_and_target_limits_the_command():
    acc = ACC([30.0, 30.0], 0.02)
    a = acc.step([-1.0, 40.0], [0.0, -5.0], [20.0, 20.0], [0.0, 0.0])
    assert a[0] > 0 and a[1] < a[0]  # closing in on a slow car beats the cruise demand
    assert not acc.following[0] and acc.following[1]


def test_gaining_a_target_does_not_make_the_command_jump():
    acc = ACC([25.0], 0.02)
    for _ in range(200):  # cruising at the set speed
        before = acc.step([-1.0], [0.0], [25.0], [0.0])
    after = acc.step([30.0], [0.0], [25.0], [0.0])  # a car cuts in 30 m ahead
    assert abs(after[0] - before[0]) < 0.06
    commands = [acc.step([30.0], [0.0], [25.0], [0.0])[0] for _ in range(300)]
    assert commands[-1] < -0.3  # and then the following controller takes over
    assert np.max(np.abs(np.diff(commands))) < 0.1


def test_fixed_gain_baseline_has_constant_gains():
    acc = ACC([25.0], 0.02, scheduled=False)
    assert acc.cc.fixed and acc.fc.fixed
    kp1 = acc.fc.gains(np.array([10.0]), np.array([2.0]))[0]
    kp2 = acc.fc.gains(np.array([-10.0]), np.array([-2.0]))[0]
    assert kp1 == kp2


def test_closing_need_is_the_constant_deceleration_that_stops_at_the_standstill_gap():
    from fuzzyacc.control._kernels import closing_need

    # closing at 10 m/s with 50 m of room: v² / (2 s) = 1 m/s²
    assert closing_need(53.0, -10.0, 3.0) == pytest.approx(-1.0)
    assert closing_need(53.0, 2.0, 3.0) == 0.0  # opening: no need
    assert closing_need(2.0, -1.0, 3.0) == -np.inf  # inside the standstill gap, closing


def test_behind_a_braking_lead_the_need_is_the_least_that_keeps_the_host_off_it():
    """Closing at 12 m/s with 45 m of room on a lead at 15 m/s braking at 1.35 m/s²:
    the speeds meet (at 2 * 45 / 12 = 7.5 s) before the lead stops (11.1 s), so the
    need is the lead's braking plus u² / (2 room), however far off the stop (the
    floor's 5 s horizon); braking at it the gap touches the standstill gap just as the
    speeds meet. Closing slowly, the lead stops first: the stop behind it, within the
    horizon only."""
    from fuzzyacc.control._kernels import stopping_need

    v, lead, b, rng, d0 = 27.0, 15.0, 1.35, 48.0, 3.0
    need = stopping_need(rng, v, lead, -b, d0, 1.0, 5.0)
    assert need == pytest.approx(-(b + 12.0**2 / (2 * 45.0)))
    t = np.linspace(0.0, 20.0, 200001)  # the gap under that braking, to the host's stop
    host = np.maximum(v + need * t, 0.0)
    lead_v = np.maximum(lead - b * t, 0.0)
    gap = rng + np.concatenate([[0.0], np.cumsum((lead_v - host)[:-1] * np.diff(t))])
    assert gap.min() == pytest.approx(d0, abs=1e-3)
    assert stopping_need(rng, 16.0, lead, -b, d0, 1.0, 5.0) == np.inf  # stop 11 s ahead
    slow = stopping_need(rng, 16.0, lead, -b, d0, 1.0, 20.0)  # within a longer horizon
    assert slow == pytest.approx(-(16.0**2) / (2 * (45.0 + lead**2 / (2 * b))))
    assert stopping_need(rng, v, lead, -0.8, d0, 1.0, 5.0) == np.inf  # gentle braking
