"""Safety, comfort and tracking figures on signals whose answers are known by hand."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from fuzzyacc.control.saturation import load_profiles
from fuzzyacc.metrics.comfort import comfort_metrics
from fuzzyacc.metrics.safety import (
    available_deceleration,
    overlap_after,
    required_deceleration,
    safety_metrics,
    spells,
    takeover_needed,
)
from fuzzyacc.metrics.tracking import rms_errors

ISO = load_profiles()["iso15622"]
T = np.arange(0, 20, 0.02)


def test_closing_on_a_steady_vehicle_needs_the_drac():
    v, vl, gap = np.full(T.size, 30.0), np.full(T.size, 20.0), np.full(T.size, 25.0)
    np.testing.assert_allclose(required_deceleration(T, v, gap, vl), 100 / 50)


def test_behind_a_braking_vehicle_the_stopping_case():
    vl = np.maximum(20.0 - 4.0 * T, 0.0)  # brakes at 4 m/s² from 20 m/s
    v = np.full(T.size, 20.0)
    need = required_deceleration(T, v, np.full(T.size, 30.0), vl)
    i = 100  # t = 2 s: lead at 12 m/s, 18 m from its stop; host must stop in 48 m
    assert need[i] == pytest.approx(20.0**2 / (2 * (30.0 + 12.0**2 / 8)), rel=1e-6)
    assert need[i] > (20.0 - 12.0) ** 2 / 60.0  # the larger of the two cases


def test_closing_on_a_braking_vehicle_that_is_still_moving_when_the_speeds_meet():
    vl = np.maximum(20.0 - 0.8 * T, 0.0)  # brakes gently at 0.8 m/s² from 20 m/s
    v = np.full(T.size, 30.0)
    need = required_deceleration(T, v, np.full(T.size, 25.0), vl)
    i = 100  # t = 2 s: lead at 18.4 m/s, closed in on at 11.6 m/s; 2 gap b <= u v_lead
    u, b = 30.0 - 18.4, 0.8
    assert need[i] == pytest.approx(b + u**2 / 50.0, rel=1e-6)
    # the larger than either case alone: braking at the steady lead's need or to stop
    # behind where it stops still runs into it
    assert need[i] > max(u**2 / 50.0, 30.0**2 / (2 * (25.0 + 18.4**2 / (2 * b)))) + 0.5
    # and exactly enough: braking at it from here, the gap falls to zero and no lower
    dt = 1e-4
    s = np.arange(0.0, 20.0, dt)
    host = 30.0 * s - 0.5 * need[i] * s**2
    lead = 25.0 + 18.4 * s - 0.5 * b * s**2
    meet = s < u / (need[i] - b)  # until the speeds meet, both still moving
    assert np.min((lead - host)[meet]) == pytest.approx(0.0, abs=1e-6)


def test_no_vehicle_needs_nothing_and_contact_needs_everything():
    nan = np.full(T.size, np.nan)
    assert (required_deceleration(T, np.full(T.size, 20.0), nan, nan) == 0).all()
    gap = np.where(T < 10.0, 10.0, 0.0)  # closing at 1 m/s, then contact
    need = required_deceleration(T, np.full(T.size, 20.0), gap, np.full(T.size, 19.0))
    first = int(np.argmax(gap <= 0.0))
    assert np.allclose(need[:first], 1.0 / 20.0) and np.isinf(need[first])


def test_takeover_requests_and_short_time_gaps():
    v = np.full(T.size, 20.0)
    gap = np.where((T >= 5) & (T < 7), 10.0, 40.0)  # 0.5 s time gap for 2 s
    vl = np.where((T >= 12) & (T < 13), 5.0, 20.0)  # closing at 15 m/s for 1 s
    m = safety_metrics(pd.DataFrame({"t": T, "speed": v, "gap": gap, "lead_speed": vl}), 3.5)
    assert m["time_gap_below_s"] == pytest.approx(2.0, abs=0.021)
    # closing at 15 m/s from 40 m needs 225/80 = 2.8; the braking lead raises it past 3.5
    assert m["takeover_request_s"] is not None and 11.5 < m["takeover_request_s"] < 12.1
    assert m["takeover_requests"][0] == m["takeover_request_s"]
    assert spells([0, 1, 2, 3, 4], [1, 1, 0, 1, 0]) == [0.0, 3.0]


def test_the_ramp_to_full_braking_brings_the_request_forward():
    """Closing at 20 m/s at 30 m/s: braking at once needs 400 / (2 gap), under 3.5 m/s²
    beyond 57.1 m. A command at 0 ramps to -3.5 m/s² in 1.4 s at ISO's 2.5 m/s³, which
    loses half that time's closing, 14 m: a request from 71.1 m. A command already at
    -3.5 m/s² has no ramp left: no request at 65 m."""
    gap = np.full(T.size, 65.0)
    run = {"t": T, "speed": np.full(T.size, 30.0), "gap": gap, "lead_speed": np.full(T.size, 10.0)}
    coasting = safety_metrics(pd.DataFrame({**run, "a_des": np.zeros(T.size)}), 3.5)
    braking = safety_metrics(pd.DataFrame({**run, "a_des": np.full(T.size, -3.5)}), 3.5)
    assert coasting["takeover_request_s"] == 0.0 and braking["takeover_request_s"] is None
    for edge, asked in ((71.0, True), (71.3, False)):
        at = safety_metrics(pd.DataFrame({**run, "gap": np.full(T.size, edge),
                                          "a_des": np.zeros(T.size)}), 3.5)  # fmt: skip
        assert (at["takeover_request_s"] is not None) == asked, edge


def test_the_road_gives_less_than_the_authority_on_ice_and_downhill():
    """g (mu cos θ + sin θ): 0.3 g on a flat road, less downhill, more uphill; never more
    than the authority, never less than zero."""
    flat = available_deceleration([0.0], lambda x: 0.0 * x, 3.5, 0.3, 9.81)
    assert flat[0] == pytest.approx(0.3 * 9.81)
    down = available_deceleration([0.0], lambda x: np.full_like(x, -0.10), 3.5, 0.3, 9.81)
    theta = np.arctan(-0.10)
    assert down[0] == pytest.approx(9.81 * (0.3 * np.cos(theta) + np.sin(theta)))
    assert available_deceleration([0.0], lambda x: 0.2 + 0 * x, 3.5, 0.3, 9.81)[0] == 3.5
    assert available_deceleration([0.0], lambda x: -0.5 + 0 * x, 3.5, 0.3, 9.81)[0] == 0.0
    # closing at 15 m/s from 36 m, braking already: 3.1 m/s² needed, 2.94 on ice
    run = {"t": T, "speed": np.full(T.size, 20.0), "gap": np.full(T.size, 36.0),
           "lead_speed": np.full(T.size, 5.0), "a_des": np.full(T.size, -3.0)}  # fmt: skip
    assert safety_metrics(pd.DataFrame(run), 3.5)["takeover_request_s"] is None
    assert safety_metrics(pd.DataFrame(run), flat)["takeover_request_s"] == 0.0


def _frame(v, a_des=None):
    return pd.DataFrame({"t": T, "speed": v, "a_des": np.zeros(T.size) if a_des is None else a_des})


def test_iso_checks_pass_and_fail_where_they_should():
    gentle = comfort_metrics(_frame(np.maximum(25 - 1.0 * T, 0) + 0.0), ISO)
    assert gentle["iso_ok"] and gentle["min_decel_2s"] == pytest.approx(-1.0, abs=0.02)
    hard = comfort_metrics(_frame(np.maximum(30 - 4.0 * T, 0)), ISO)
    assert not hard["iso_decel_ok"] and hard["min_decel_2s"] == pytest.approx(-4.0, abs=0.01)
    fast = comfort_metrics(_frame(10 + 2.5 * np.minimum(T, 4)), ISO)
    assert not fast["iso_accel_ok"] and fast["iso_decel_ok"]
    # a command ramping 0 -> 1 m/s² in 0.5 s at 25 m/s: 2 m/s³ against the 2.5 allowed
    v = np.full(T.size, 25.0)
    ramp = np.clip((T - 10) / 0.5, 0, 1)
    step = comfort_metrics(_frame(v, ramp), ISO)
    assert step["iso_jerk_ok"] and step["max_jerk_over_limit"] == pytest.approx(0.8, rel=1e-6)
    # the same ramp at 3 m/s, where 5 m/s³ is allowed, and twice as fast at 25 m/s
    slow = comfort_metrics(_frame(np.full(T.size, 3.0), ramp), ISO)
    assert slow["max_jerk_over_limit"] == pytest.approx(0.4, rel=1e-6)
    sharp = comfort_metrics(_frame(v, np.clip((T - 10) / 0.25, 0, 1)), ISO)
    assert not sharp["iso_jerk_ok"] and not sharp["iso_ok"]


def test_rms_errors_of_following_and_cruise():
    gap = np.where(T < 10, 30.0 + 2.0, np.nan)  # following 2 m long, then nothing in lane
    frame = pd.DataFrame({"gap": gap, "d_safe": np.full(T.size, 30.0),
                          "speed": np.where(T < 10, 20.0, 25.0 + 3 / 3.6)})  # fmt: skip
    m = rms_errors(frame, 25.0)
    assert m["rms_spacing_error_m"] == pytest.approx(2.0)
    assert m["rms_speed_error_kmh"] == pytest.approx(3.0)
    none = rms_errors(frame.assign(gap=np.nan), 25.0)
    assert none["rms_spacing_error_m"] is None


def test_overlap_after_contact_in_closed_form():
    # into a stopped car at 20 m/s braking at 4 m/s²: v² / 2a
    assert overlap_after(20.0, -4.0, 0.0, 0.0) == pytest.approx(50.0)
    # both braking, the host harder: the overlap grows until the speeds meet at t = 2 s
    # (host 30 - 6 t, lead 20 - 1 t: 10 t - 2.5 t² at t = 2)
    assert overlap_after(30.0, -6.0, 20.0, -1.0) == pytest.approx(10.0)
    # the lead stops first (4 m/s² from 10 m/s: at 2.5 s, after 12.5 m), the host, at
    # 2 m/s² from 20 m/s, stops after 100 m: it runs 87.5 m on
    assert overlap_after(20.0, -2.0, 10.0, -4.0) == pytest.approx(87.5)
    # a lead pulling away at 2 m/s² from 15 m/s while the host holds 20 m/s: 2.5 s, 6.25 m
    assert overlap_after(20.0, 0.0, 15.0, 2.0) == pytest.approx(6.25)
    assert overlap_after(20.0, 0.0, 0.0, 0.0) == np.inf  # never braking


def test_one_moment_asks_for_takeover_where_the_ramped_need_exceeds_what_it_has():
    """Closing at 8 m/s on a vehicle 40 m ahead, the command at 0, at 25 m/s (ISO's jerk
    limit 2.5 m/s³ there): ramping to ``avail`` loses ``avail / 5`` s at the closing
    speed, so the need is ``64 / (2 (40 - 8 avail / 5))``; behind a lead braking at
    2 m/s² the stop behind where it stops needs more."""
    for avail in (0.5, 0.8, 0.85, 0.9, 3.5):
        need = 64.0 / (2.0 * (40.0 - 8.0 * avail / 5.0))
        assert takeover_needed(25.0, 17.0, 40.0, 0.0, 0.0, avail) == (need > avail)
    gap = 40.0 - 8.0 * 1.5 / 5.0
    stop = 25.0**2 / (2.0 * (gap + 17.0**2 / 4.0))  # 2.78 m/s²
    assert not takeover_needed(25.0, 17.0, 40.0, 0.0, 0.0, 1.5)
    assert takeover_needed(25.0, 17.0, 40.0, 2.0, 0.0, 1.5) == (stop > 1.5)
    assert takeover_needed(25.0, 17.0, 0.0, 0.0, 0.0, 3.5)  # at contact: always
