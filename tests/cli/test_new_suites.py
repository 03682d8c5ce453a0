"""`fuzzyacc suite targets` and `fuzzyacc suite ncap-ccr`: the suites of roads with lanes
and bends and of Euro NCAP's car-to-car rear tests run from the command line into JSON
and the HTML report: no collision within authority, a takeover request before any
collision beyond it."""

from __future__ import annotations

import json

import pytest

from fuzzyacc.cli import main
from fuzzyacc.report.html import anchor
from fuzzyacc.scenario.library import GROUPS


@pytest.mark.parametrize("suite", ["targets", "ncap-ccr"])
def test_the_suite_runs_into_json_and_the_report(tmp_path, suite):
    json_path, report = tmp_path / "rows.jsonl", tmp_path / "report.html"
    assert main(["suite", suite, "--json", str(json_path), "--report", str(report)]) == 0
    rows = [json.loads(line) for line in json_path.read_text().splitlines()]
    assert [r["scenario"] for r in rows] == GROUPS[suite] and len(rows) >= 9
    for r in rows:
        if r["beyond_authority"]:
            assert r["takeover_request_s"] is not None, r["scenario"]
            assert r["collision_s"] is None or r["takeover_request_s"] < r["collision_s"]
        else:
            assert r["collision"] is False, r["scenario"]
            assert not r["takeover_requests"], r["scenario"]
    text = report.read_text()
    assert all(f'id="{anchor(r["scenario"])}"' in text for r in rows)
