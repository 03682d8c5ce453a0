"""Recorded traffic replayed: every bundled OpenACC pair, ours beside the recorded car by
the same code, and platoon 7's amplification, ours and recorded."""

from __future__ import annotations

import numpy as np
import pytest

from fuzzyacc.figures import METRIC_KEYS
from fuzzyacc.metrics.replay import platoon, recorded_metrics, replay
from fuzzyacc.metrics.run import run_metrics
from fuzzyacc.scenario.recorded import resolve_platoon, resolve_traces


@pytest.mark.parametrize("controller", ["fuzzy-pid", "pid"])
def test_every_bundled_pair_replays_without_collision(controller):
    results = replay(resolve_traces("openacc"), controller=controller)
    assert len(results) == 6
    for r in results:
        assert not r.ours["collision"], r.trace.name
        assert r.ours["min_gap_m"] > 2.0  # at standstill the car stops near its 3 m gap
        assert set(METRIC_KEYS) <= set(r.ours) and set(r.ours) == set(r.recorded)
        assert {"rms_jerk", "rms_accel"} <= set(r.ours)


def test_recorded_metrics_are_the_recorded_cars():
    tr = resolve_traces("platoon7_f4_Audi_A6")[0]
    m = recorded_metrics(tr, 30.0)
    assert m["min_gap_m"] == pytest.approx(tr.gaps[0].min())
    assert m["peak_speed_kmh"] == pytest.approx(tr.speeds[1].max() * 3.6)
    frame = {"t": tr.t, "speed": tr.speeds[1], "gap": tr.gaps[0], "lead_speed": tr.speeds[0]}
    assert m == run_metrics(__import__("pandas").DataFrame(frame), 30.0)


def test_platoon7_ours_beside_the_recorded_platoon():
    tr = resolve_platoon("platoon7")
    result = platoon(tr, 4)
    assert not any(r["collision"] for r in result["ours_runs"])
    for who in ("ours", "recorded"):
        assert len(result[who]["l2_ratio"]) == len(result[who]["peak_ratio"]) == 3
        assert all(np.isfinite(result[who]["l2_ratio"]))
    # the production platoon amplified its head's disturbances (OpenACC's finding too)
    assert max(result["recorded"]["l2_ratio"]) > 1.0
    assert [c["car"] for c in result["ours"]["cars"]] == [1, 2, 3, 4]
