"""The interactive run figure draws what the record says: the set speed that a bend
lowers, and among several vehicles the range of the one the radar follows."""

import base64

import numpy as np

from fuzzyacc.report.interactive import run_spec
from fuzzyacc.scenario.library import resolve
from fuzzyacc.sim.closed_loop import simulate


def _values(trace) -> np.ndarray:
    return np.frombuffer(base64.b64decode(trace["y"]["bdata"]), dtype="<f4")


def _traces(name):
    ((s, _),) = resolve(name)
    frame = simulate([s])
    return s, frame, {d["name"]: d for d in run_spec(frame, s, {})["data"]}


def test_a_bend_lowers_the_set_speed_drawn():
    s, frame, traces = _traces("curve-125m-slow-down")
    drawn = _values(traces["set speed"])
    assert drawn.max() == np.float32(s.set_speed * 3.6)
    assert drawn.min() < 0.8 * drawn.max()  # the bend's speed, not the driver's
    assert drawn.min() == np.float32(frame["set_speed"].min() * 3.6)


def test_the_radar_target_is_drawn_among_several_vehicles():
    s, frame, traces = _traces("discrimination-side-by-side")
    assert s.n_vehicles > 1
    seen = _values(traces["radar: its target"])
    reported = frame["radar_range"].to_numpy()
    assert (reported < 0).any() and np.isnan(seen).any()  # dropouts are gaps, not -1 m
    drawn = seen[np.isfinite(seen)]  # thinned for display: the extremes kept
    assert set(drawn) <= set(reported[reported >= 0].astype(np.float32))
    assert drawn.min() == np.float32(reported[reported >= 0].min())
    _, _, alone = _traces("paper-fc-follow")
    assert "radar: its target" not in alone
