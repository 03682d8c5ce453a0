"""The standard suite's records are what they were when last saved: fingerprints of
every channel (count, sum, sum of squares, least and greatest value), within rounding
(``data/standard-suite.json``). Saved before roads had lanes, bends and a radar with a
field of view (78b5e50), which left them unchanged, and again after the approach
planner's bound behind braking leads, which moved one run (``cycle-us06``) in the
fifth digit. A change that moves them is deliberate: run this file as a script
(``.venv/bin/python tests/sim/test_straight_unchanged.py --save``) and say why in the
commit."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest

from fuzzyacc.metrics.suite import run_suite
from fuzzyacc.scenario.library import resolve

SAVED_AT = Path(__file__).parent / "data" / "standard-suite.json"
REL = 1e-9  # rounding: the compiled code may order a sum differently on another processor


def fingerprints(frame) -> dict:
    """Per numeric channel of ``frame``: its size, how many values are finite, and the
    sum, sum of squares, least and greatest of those."""
    out = {}
    for channel in frame.columns:
        if frame[channel].dtype.kind not in "biuf":  # numbers and flags
            continue
        x = frame[channel].to_numpy(dtype=float)
        f = x[np.isfinite(x)]
        out[channel] = {"n": x.size, "finite": f.size, "sum": f.sum(), "sum_sq": (f * f).sum(),
                        "min": f.min(), "max": f.max()}  # fmt: skip
    return out


def _standard_suite():
    return run_suite([s for s, _ in resolve("standard")])[0]


def test_the_standard_suite_records_are_unchanged():
    frame = _standard_suite()
    got = fingerprints(frame)
    for channel, before in json.loads(SAVED_AT.read_text())["channels"].items():
        now = got[channel]
        assert (now["n"], now["finite"]) == (before["n"], before["finite"]), channel
        for key in ("sum", "sum_sq", "min", "max"):
            assert now[key] == pytest.approx(before[key], rel=REL, abs=1e-9), (channel, key)
    # on straight roads: the driver's set speed, the lead as target
    assert np.allclose(frame.set_speed, frame.groupby("scenario").set_speed.transform("first"))
    near = (frame.gap < 100.0).to_numpy()  # within every file's radar range
    assert (frame.target_id[near] == frame.lead_id[near]).all()
    assert (frame.target_id[frame.lead_id < 0] == -1).all()


if __name__ == "__main__" and sys.argv[1:] == ["--save"]:
    saved = {"source": "tests/sim/test_straight_unchanged.py --save, suite/standard",
             "channels": {k: {n: float(v) if n in ("sum", "sum_sq", "min", "max") else int(v)
                              for n, v in d.items()}
                          for k, d in fingerprints(_standard_suite()).items()}}  # fmt: skip
    SAVED_AT.write_text(json.dumps(saved, indent=1) + "\n")
