"""The openpilot-style MPC: its condensed model against integration, its steady state
against its desired distance, its constraints in every step of the standard suite."""

from __future__ import annotations

import numpy as np
import pytest

from fuzzyacc.control.mpc import MPC, _response
from fuzzyacc.control.peers import peer_parameters
from fuzzyacc.metrics.suite import run_suite
from fuzzyacc.scenario.library import resolve
from fuzzyacc.sim.closed_loop import simulate


def test_condensed_model_is_the_integrated_jerk():
    """Acceleration, speed and position at the nodes of piecewise-constant jerks, by
    fine integration (1e-4 s) against the matrices."""
    p = peer_parameters()["mpc"]
    n = p["nodes"]
    t = p["horizon"] * (np.arange(n + 1) / n) ** 2
    Ma, Mv, Mx = _response(t)
    u = np.random.default_rng(1).normal(size=n)
    dt = 1e-4
    a = v = x = 0.0
    at = {}
    for k in range(1, round(t[-1] / dt) + 1):
        tk = (k - 0.5) * dt
        j = u[min(np.searchsorted(t, tk, side="right") - 1, n - 1)]
        x += v * dt + a * dt**2 / 2 + j * dt**3 / 6
        v += a * dt + j * dt**2 / 2
        a += j * dt
        at[round(k * dt, 4)] = (a, v, x)
    got = np.array([at[round(tk, 4)] for tk in t[1:]])
    np.testing.assert_allclose(got[:, 0], Ma @ u, atol=1e-3)
    np.testing.assert_allclose(got[:, 1], Mv @ u, atol=2e-3)
    np.testing.assert_allclose(got[:, 2], Mx @ u, atol=1e-2)


def test_it_settles_at_its_desired_distance_behind_a_steady_lead():
    """Behind a lead at 20 m/s the gap settles at stop + T v (the v^2 terms cancel)."""
    (s,) = [c for c, _ in resolve("follow-80kmh-1.5s")]
    frame = simulate([s], profile="iso15622", controller="mpc")
    p = peer_parameters()["mpc"]
    last = frame[frame["t"] > s.duration - 5]
    expected = p["stop_distance"] + s.time_gap * last["speed"]
    np.testing.assert_allclose(last["gap"], expected, atol=0.5)


def test_the_lead_prediction_and_full_braking_when_too_close():
    """The lead's speed falls by a sqrt(pi / 2k) in all (its acceleration decaying as
    exp(-k t^2 / 2)); a slow lead braking stops and stays stopped."""
    m = MPC([30.0, 30.0], 0.02, -3.5, 2.0)
    k = peer_parameters()["mpc"]["lead_accel_decay"]
    m.lead_accel[:] = -2.0
    x, v = m.lead_path(np.array([10.0, 1.0]))
    assert v[0, -1] == pytest.approx(10.0 - 2.0 * np.sqrt(np.pi / (2 * k)), abs=1e-3)
    assert v[1, -1] == 0.0 and np.all(np.diff(x[1]) >= 0) and x[1, -1] < 1.0
    first = m.step([5.0, 5.0], -10.0, 20.0, 0.0)  # far too close, closing fast
    for _ in range(25):  # its jerk is costed: near full braking within half a second
        out = m.step([5.0, 5.0], -10.0, 20.0, 0.0)
    assert np.all(first < -0.5)
    assert np.all(out <= -3.3)
    assert np.all(m.mpc_slack > 0) and np.all(out >= -3.5)


@pytest.fixture(scope="module")
def standard():
    scenarios = [s for s, _ in resolve("standard")]
    runs, rows = run_suite(scenarios, "iso15622", controller="mpc")
    return runs, rows


def test_constraints_hold_in_every_step_of_the_standard_suite(standard):
    """The command within the acceleration limits and the planner's cap in every step;
    inside the danger zone (0.75 of the desired distance, to the lead's stopping
    point) only in steps where the MPC reports slack or a failed solve; failures
    reported per step, and few."""
    runs, rows = standard
    p = peer_parameters()["mpc"]
    v = runs["speed"].to_numpy()
    cap = np.interp(v, *p["accel_cap"])
    a = runs["a_des"].to_numpy()
    assert np.all(a >= -3.5) and np.all(a <= np.minimum(cap, 2.0) + 1e-12)
    rng = runs["radar_range"].to_numpy()
    vl = np.maximum(runs["lead_speed"].to_numpy(), 0.0)
    stop_gap = vl**2 / (2 * p["comfort_brake"])
    distance = runs["d_safe"].to_numpy() + stop_gap  # v^2/2b + T v + stop
    inside = (rng >= 0) & (rng + stop_gap < p["danger_factor"] * distance - 1e-9)
    reported = (runs["mpc_slack"].to_numpy() > 0) | (runs["mpc_failed"].to_numpy() > 0)
    assert inside.sum() > 100  # the suite does drive it there (cut-ins, hard braking)
    assert not np.any(inside & ~reported)
    failed = runs["mpc_failed"].to_numpy()
    assert set(np.unique(failed)) <= {0.0, 1.0} and failed.mean() < 0.01
    within = [r for r in rows if not r["beyond_authority"]]
    assert all(r["collision_s"] is None for r in within)
