"""Leaving the CC's engine out where the FC is in charge whatever the CC's gains: the
bound it rests on, and the same runs to the bit with and without it."""

import copy
from types import SimpleNamespace

import numpy as np
import pytest

from fuzzyacc.control import _kernels as K
from fuzzyacc.control import fuzzy_pid
from fuzzyacc.control.acc import ACC
from fuzzyacc.control.registry import register, unregister
from fuzzyacc.scenario.library import resolve
from fuzzyacc.sim import closed_loop


def test_the_lowest_output_bounds_every_gain_in_range():
    rng = np.random.default_rng(3)
    acc = ACC([30.0], 0.02)
    kc = acc.Kc
    lo, hi = kc[K.CC, K.KC_GLO : K.KC_GLO + 3], kc[K.CC, K.KC_GHI : K.KC_GHI + 3]
    assert np.all(lo < hi) and np.isfinite(lo).all() and np.isfinite(hi).all()
    dt, alpha = 0.02, kc[K.CC, K.KC_ALPHA]
    umin, umax, band = kc[K.CC, K.KC_UMIN], kc[K.CC, K.KC_UMAX], kc[K.CC, K.KC_BAND]
    tight = 0
    for _ in range(3000):
        state = np.zeros((1, K.A_N))
        state[0, K.A_CC : K.A_CC + 4] = rng.uniform(-2, 2), rng.uniform(0, 40), 0.0, 1.0
        error, meas = rng.uniform(-1.5, 1.5) * rng.choice([0.1, 1, 10]), rng.uniform(0, 40)
        gains = lo + rng.uniform(0, 1, 3) * (hi - lo)
        end = np.where(rng.uniform(size=3) < 0.5, lo, hi)
        gains = np.where(rng.uniform(size=3) < 0.3, end, gains)  # the range's ends too
        _, rate = K.pid_rate(state, 0, K.A_CC, meas, dt, alpha)
        lowest = K.pid_lowest(state, 0, K.A_CC, error, rate, kc, K.CC, dt)
        out = K.pid_update(state.copy(), 0, K.A_CC, error, meas, *gains, dt, alpha, umin, umax,
                           band, error)  # fmt: skip
        assert out >= lowest
        tight += out - lowest < 1e-3
    assert tight > 0  # the bound is reached, not just true


def test_gain_range_unknown_off_the_grid_path():
    acc = ACC([30.0], 0.02)
    assert np.isfinite(acc.Kc[:, K.KC_GLO : K.KC_GHI + 3]).all()  # both built-in engines
    lo, hi = fuzzy_pid._gain_range(acc.cc.row, _off_grid(acc.cc.engine), False)
    assert np.all(lo == -np.inf) and np.all(hi == np.inf)


def _off_grid(engine):
    plan = copy.copy(engine.plan)  # the same plan, its grid path off
    plan.args = {**engine.plan.args, "g_on": np.array([0])}
    assert not plan.on_grid and engine.plan.on_grid
    return SimpleNamespace(plan=plan, outputs=engine.outputs)


@pytest.fixture(scope="module")
def scenarios():
    return [s for s, _ in resolve("paper")] + [s for s, _ in resolve("standard")][:12]


def test_runs_identical_with_the_cc_engine_always_evaluated(scenarios, monkeypatch):
    skipping, left_out = _run(scenarios, monkeypatch)
    unknown = (np.full(3, -np.inf), np.full(3, np.inf))  # no range known: never left out
    monkeypatch.setattr(fuzzy_pid, "_gain_range", lambda *args: unknown)
    always, none_left_out = _run(scenarios, monkeypatch)
    np.testing.assert_array_equal(skipping, always)
    assert left_out > 0 and none_left_out == 0  # the skip happened, then did not


def _run(scenarios, monkeypatch):
    """The closed loop's record, and how many rows its last step left the CC's engine
    out of (the ACC the run builds, kept)."""
    made = []

    def kept(c):  # the fuzzy PID, kept to look into after the run
        made.append(ACC(c.set_speed, c.dt, c.profile, c.policy, True, c.settings, c.time_gap))
        return made[-1]

    register("test-kept-acc", kept, compiled=True)
    try:
        _, rec = closed_loop.run_arrays(scenarios, controller="test-kept-acc")
    finally:
        unregister("test-kept-acc")
    (acc,) = made
    return rec, int((acc.A[:, K.A_SLOT] < 0).sum())
