"""Property: any scenario, settings or sweep document, valid or not, gives either one
clean line of error (a FuzzyaccError naming the file) or a run whose every host channel
is finite. Documents are valid ones with one to three changes at random: a number
scaled by -3 to 3 (mostly still valid: these run), or a value replaced (numbers finite
or not, booleans, text, lists, mappings, nothing), added or removed."""

from __future__ import annotations

import copy
import math
import tempfile
from pathlib import Path

import numpy as np
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fuzzyacc.control.settings import settings_from_mapping
from fuzzyacc.errors import FuzzyaccError
from fuzzyacc.scenario.files import parse_scenario
from fuzzyacc.scenario.sweep import load_sweep
from fuzzyacc.sim.closed_loop import HOST_CHANNELS, simulate

SCENARIO = {
    "duration_s": 4,
    "host": {"speed_kmh": 60, "set_speed_kmh": 80, "time_gap_s": 1.5},
    "lead": {"gap_m": 30, "speed_kmh": 50, "events": [{"at_s": 1, "brake": {"rate_ms2": 2,
                                                                              "to_kmh": 30}}]},
    "road": {"grade_pct": 2, "adhesion": 0.9},
    "radar": {"range_noise_m": 0.1, "dropout": 0.05},
}  # fmt: skip
SETTINGS = {
    "following": {"base_gains": [0.25, 0.0015, 0.9], "derivative_filter": 0.3,
                  "error_limits": [-4.0, math.inf], "integral_band": 5.0},
    "cruise": {"base_gains": [0.74, 0.37, 0.1], "command_limits": [-0.85, 1.6]},
    "floor_jerk": 2.5,
    "approach": {"margin": 1.0, "engage": 0.3, "jerk": 2.5},
    "standstill": {"hold_accel": -1.5},
}  # fmt: skip
SWEEP = {
    "base": "lead-brake-2ms2",
    "samples": 2,
    "seed": 1,
    "parameters": {"scenario.lead.events[0].brake.rate_ms2": {"min": 1.0, "max": 3.0},
                   "scenario.host.time_gap_s": [1.0, 1.5]},
}  # fmt: skip

numbers = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True, width=64),
    st.integers(min_value=-(10**12), max_value=10**12),
)
leaves = st.one_of(numbers, st.booleans(), st.text(max_size=8), st.none())
values = st.recursive(
    leaves, lambda inner: st.one_of(st.lists(inner, max_size=3),
                                    st.dictionaries(st.text(max_size=6), inner, max_size=3)),
    max_leaves=6,
)  # fmt: skip


def _paths(doc, prefix=()):
    """Every path to a value in ``doc`` (keys and list indices)."""
    items = doc.items() if isinstance(doc, dict) else enumerate(doc)
    for key, value in items:
        yield (*prefix, key)
        if isinstance(value, dict | list):
            yield from _paths(value, (*prefix, key))


def _mutated(base: dict, draw) -> dict:
    doc = copy.deepcopy(base)
    paths = list(_paths(doc))
    for _ in range(draw(st.integers(min_value=1, max_value=3))):
        path = draw(st.sampled_from(paths))
        try:
            node = doc
            for key in path[:-1]:
                node = node[key]
            action = draw(st.sampled_from(["scale", "scale", "scale", "replace", "drop", "add"]))
            old = node[path[-1]]
            if action == "scale" and isinstance(old, int | float) and not isinstance(old, bool):
                # a number within a few times its value, either sign: mostly valid files
                node[path[-1]] = old * draw(st.floats(min_value=-3.0, max_value=3.0))
            elif action == "drop" and isinstance(node, dict):
                node.pop(path[-1], None)
            elif action == "add" and isinstance(node, dict):
                node[draw(st.text(max_size=6))] = draw(values)
            else:
                node[path[-1]] = draw(values)
        except (KeyError, IndexError, TypeError):  # an earlier change moved the path
            pass
    return doc


def _one_line(err: Exception) -> None:
    assert isinstance(err, FuzzyaccError), repr(err)
    assert "\n" not in str(err) and str(err).startswith("doc.yaml"), str(err)


def _finite_run(scenario, settings_=None) -> None:
    try:
        frame = simulate([scenario], settings=settings_)
    except FuzzyaccError as err:  # a run that went non-finite says so, in one line
        assert "\n" not in str(err)
        return
    assert np.isfinite(frame[list(HOST_CHANNELS)].to_numpy(dtype=float)).all()


PROPERTY = settings(max_examples=60, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow])  # fmt: skip


@PROPERTY
@given(st.data())
def test_a_scenario_document_errs_in_one_line_or_runs_finite(data):
    doc = _mutated(SCENARIO, data.draw)
    try:
        scenario, _ = parse_scenario(doc, "doc.yaml", "doc")
    except FuzzyaccError as err:
        _one_line(err)
        return
    if scenario.duration <= 60:  # long draws are valid too; they need not run here
        _finite_run(scenario)


@PROPERTY
@given(st.data())
def test_a_settings_document_errs_in_one_line_or_runs_finite(data):
    doc = _mutated(SETTINGS, data.draw)
    try:
        acc = settings_from_mapping(doc, "doc.yaml")
    except FuzzyaccError as err:
        _one_line(err)
        return
    scenario, _ = parse_scenario(copy.deepcopy(SCENARIO), "base.yaml", "base")
    _finite_run(scenario, acc)


@PROPERTY
@given(st.data())
def test_a_sweep_document_errs_in_one_line_or_gives_valid_samples(data):
    doc = _mutated(SWEEP, data.draw)
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "doc.yaml"
        path.write_text(yaml.safe_dump(doc))
        try:
            sweep = load_sweep(path)
            scenarios = [sweep.scenario(i) for i in range(min(len(sweep), 2))]
        except FuzzyaccError as err:
            assert "\n" not in str(err) and str(err).startswith(str(path)), str(err)
            return
    for s in scenarios:
        assert math.isfinite(s.duration) and math.isfinite(s.speed0)
