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
