"""The peer laws against their formulas, case by case."""

from __future__ import annotations

import numpy as np
import pytest

from fuzzyacc.control.peers import IDM, SumoACC, peer_parameters


def test_sumo_speed_control_and_the_mode_hysteresis():
    acc = SumoACC([30.0])
    assert acc.step(-1.0, 0.0, 20.0)[0] == pytest.approx(0.4 * 10)  # no target
    assert acc.step(110.0, -2.0, 20.0)[0] == pytest.approx(4.0)  # 100-120 m: still speed
    close = acc.step(90.0, -2.0, 20.0)[0]  # under 100 m: gap control
    assert close == pytest.approx(0.8 * -2.0 + 0.04 * (90.0 - 20.0))
    held = acc.step(110.0, -2.0, 20.0)[0]  # back in 100-120 m: gap control holds
    assert held == pytest.approx(0.8 * -2.0 + 0.04 * (110.0 - 20.0))
    assert acc.step(125.0, -2.0, 20.0)[0] == pytest.approx(4.0)  # over 120 m: speed again


def test_sumo_gap_control_regimes():
    acc = SumoACC([20.0, 20.0, 20.0])
    out = acc.step([15.0, 20.1, 25.0], [0.3, 0.5, -1.0], [20.0, 20.0, 20.0])
    tau = peer_parameters()["sumo-acc"]["time_gap"]
    np.testing.assert_allclose(out, [0.23 * 0.3 + 0.8 * (15.0 - 20 * tau),  # too close
                                     0.07 * 0.5 + 0.23 * (20.1 - 20 * tau),  # settled
                                     0.8 * -1.0 + 0.04 * (25.0 - 20 * tau)])  # fmt: skip


def test_idm_free_road_equilibrium_and_standstill():
    p = peer_parameters()["idm"]
    v0 = 30.0
    idm = IDM([v0])
    assert idm.step(-1.0, 0.0, 15.0)[0] == pytest.approx(p["max_accel"] * (1 - 0.5**4))
    for v in (5.0, 15.0, 25.0):  # the equilibrium gap: no acceleration
        gap = (p["standstill_gap"] + v * p["time_gap"]) / np.sqrt(1 - (v / v0) ** 4)
        assert idm.step(gap, 0.0, v)[0] == pytest.approx(0.0, abs=1e-12)
    # stopped at s0 behind a stopped car it stays (s0 is the v = 0 equilibrium); closer,
    # it would back off (the plant cannot: it holds)
    assert idm.step(p["standstill_gap"], 0.0, 0.0)[0] == pytest.approx(0.0)
    assert idm.step(0.8 * p["standstill_gap"], 0.0, 0.0)[0] < 0
    # closing at 10 m/s from 30 m at 20 m/s brakes harder than comfortable
    assert idm.step(30.0, -10.0, 20.0)[0] < -p["comfort_decel"]


def test_sumo_dynamic_margin():
    """SUMO's d0: 2 m up to 75/7 m/s, falling to none at 15 m/s."""
    acc = SumoACC([30.0, 30.0])
    np.testing.assert_allclose(acc.margin([0.0, 5.0, 10.0, 12.0, 15.0, 30.0]),
                               [2.0, 2.0, 2.0, 75 / 12 - 5, 0.0, 0.0])  # fmt: skip
    out = acc.step([11.0, 13.0], 0.0, 10.0)  # e = gap - 10 - 2: too close, closing
    np.testing.assert_allclose(out, [0.8 * -1.0, 0.04 * 1.0])
