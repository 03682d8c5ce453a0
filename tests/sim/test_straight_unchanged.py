"""The standard suite's records are what they were before roads had lanes, bends and a
radar with a field of view: fingerprints of every channel (count, sum, sum of squares,
least and greatest value) saved from the records before the change
(``data/standard-suite-before-lanes.json``, from ``bench/records.py --save``), within
rounding."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from fuzzyacc.metrics.suite import run_suite
from fuzzyacc.scenario.library import resolve

SAVED = json.loads((Path(__file__).parent / "data" / "standard-suite-before-lanes.json")
                   .read_text())  # fmt: skip
REL = 1e-9  # rounding: the compiled code may order a sum differently on another processor


def test_the_standard_suite_records_are_unchanged():
    frame = run_suite([s for s, _ in resolve("standard")])[0]
    for channel, before in SAVED["channels"].items():
        x = frame[channel].to_numpy(dtype=float)
        f = x[np.isfinite(x)]
        assert (x.size, f.size) == (before["n"], before["finite"]), channel
        got = {"sum": f.sum(), "sum_sq": (f * f).sum(), "min": f.min(), "max": f.max()}
        for key, value in got.items():
            assert value == pytest.approx(before[key], rel=REL, abs=1e-9), (channel, key)
    # the new channels: the driver's set speed on straight roads, the lead as target
    assert np.allclose(frame.set_speed, frame.groupby("scenario").set_speed.transform("first"))
    near = (frame.gap < 100.0).to_numpy()  # within every file's radar range
    assert (frame.target_id[near] == frame.lead_id[near]).all()
    assert (frame.target_id[frame.lead_id < 0] == -1).all()
