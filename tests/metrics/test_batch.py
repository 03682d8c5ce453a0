"""The batch figures: each row of a batch as its run alone, whatever its length; and
closed-form cases."""

from __future__ import annotations

import numpy as np
import pytest

from fuzzyacc.control.saturation import load_profiles
from fuzzyacc.metrics import batch as B
from fuzzyacc.metrics.run import run_metrics
from fuzzyacc.metrics.safety import required_deceleration, safety_metrics
from fuzzyacc.scenario.library import resolve
from fuzzyacc.sim._loop import CHANNELS
from fuzzyacc.sim.closed_loop import run_arrays, simulate

ISO = load_profiles(None)["iso15622"]
COLS = [CHANNELS.index(c) for c in B.CHANNELS]


def test_rows_of_unequal_length_score_as_their_runs_alone():
    cases = [s for name in ("cut-in-short-slower", "approach-slower-100-to-60",
                            "lead-brake-5ms2") for s, _ in resolve(name)]  # fmt: skip
    t, rec = run_arrays(cases, profile="iso15622")
    n = [np.count_nonzero(t < s.duration - 1e-9) for s in cases]
    assert len(set(n)) > 1  # the batch runs past the shorter scenarios' ends
    vset = [s.set_speed for s in cases]
    got, need, _ = B.figures(t, rec, COLS, n, vset, [3.5] * 3, ISO)
    runs = simulate(cases, profile="iso15622")
    for k, s in enumerate(cases):
        frame = runs[runs.scenario == s.name]
        alone = run_metrics(frame, s.set_speed)
        for key, value in alone.items():
            mine = got[key][k]
            if value is None:
                assert np.isnan(mine), key
            else:
                assert mine == float(value), key
        assert got["max_required_decel"][k] == safety_metrics(frame, 3.5)["max_required_decel"]
        assert np.array_equal(need[k, : n[k]], required_deceleration(
            frame.t, frame.speed, frame.gap, frame.lead_speed, frame.lead_id))  # fmt: skip


def test_closed_forms():
    t = np.arange(0, 20, 0.02)
    a0 = 1.3
    v = 10 + a0 * t  # constant acceleration
    assert np.allclose(B.smoothed(t, v, [t.size], 0.5)[0], a0, rtol=1e-12)
    gap = np.full(t.size, 50.0)
    lead = v - 4.0  # closing at 4 m/s on a gap held at 50 m
    need = required_deceleration(t, v, gap, lead)
    # the lead accelerates (no braking): only the closing case, (dv)^2 / (2 gap)
    assert np.allclose(need, 16.0 / 100.0, rtol=1e-12)
    record = B.of_columns({"speed": v, "gap": gap, "d_safe": gap - 2.0, "lead_speed": lead,
                           "lead_id": np.zeros(t.size), "a_des": np.full(t.size, a0)},
                          t.size)  # fmt: skip
    got = B.figures(t, record, range(6), [t.size], [40.0], [3.5], ISO)[0]
    dt = 0.02
    assert got["itae_spacing"][0] == pytest.approx(2.0 * t.sum() * dt, rel=1e-12)
    assert got["min_ttc_s"][0] == pytest.approx(50.0 / 4.0)
    assert got["rms_jerk"][0] == pytest.approx(0.0, abs=1e-9)
    assert got["max_jerk_over_limit"][0] == 0.0  # a constant command
