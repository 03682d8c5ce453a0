"""`fuzzyacc compare`: every controller on the same scenarios, JSON Lines with the run
metrics and the step cost, the report with a table per metric family and the overlays;
bad input gets one line and status 2, nothing written."""

from __future__ import annotations

import html
import json
import re

import pytest

from fuzzyacc.cli import main
from fuzzyacc.control.registry import names
from fuzzyacc.figures import METRIC_KEYS
from fuzzyacc.metrics.catalogue import label
from fuzzyacc.metrics.controllers import METRICS, totals, winners
from fuzzyacc.scenario.library import GROUPS


@pytest.fixture(scope="module")
def compared(tmp_path_factory):
    out = tmp_path_factory.mktemp("compare")
    json_path, report = out / "paper.jsonl", out / "compare.html"
    argv = ["compare", "--suite", "paper", "--controllers", ",".join(names()), "--json",
            str(json_path), "--report", str(report)]  # fmt: skip
    assert main(argv) == 0
    return [json.loads(line) for line in json_path.read_text().splitlines()], report


def test_json_lines_one_per_scenario_and_controller(compared):
    rows, _ = compared
    pairs = [(r["scenario"], r["controller"]) for r in rows]
    assert sorted(pairs) == sorted((s, c) for s in GROUPS["paper"] for c in names())
    for r in rows:
        assert set(METRIC_KEYS) | {"step_cost_us", "safety_pass", "iso_pass"} <= set(r)
        assert r["step_cost_us"] > 0 and r["collision"] is False
    mpc = [r["step_cost_us"] for r in rows if r["controller"] == "mpc"]
    fuzzy = [r["step_cost_us"] for r in rows if r["controller"] == "fuzzy-pid"]
    assert min(mpc) > max(fuzzy)  # an MPC solve per car and step costs more than a lookup


def test_report_has_the_families_the_winners_and_every_overlay(compared):
    _, report = compared
    text = report.read_text()
    markup = re.sub(r"<script.*?</script>", "", text, flags=re.S)  # the page, scripts out
    assert re.search(r"<script[^>]*\bsrc=", text) is None and "<img" not in markup
    for family in ("Safety", "Comfort", "Tracking", "Totals", "Status"):
        assert f"<h2>{family}</h2>" in text
    for metric in METRICS:
        assert f'<h3 title="{metric}">{html.escape(label(metric))}</h3>' in text
    assert "<b>" in text and "Step cost (µs)" in text
    for name in GROUPS["paper"]:
        assert f'<section id="s-{name}">' in text
    specs = re.findall(r'<script type="application/json" id="spec-[^"]+">(.*?)</script>', text)
    assert len(specs) == len(GROUPS["paper"])
    for spec in map(json.loads, specs):
        groups = {t.get("legendgroup") for t in spec["data"]}
        assert set(names()) <= groups  # one legend entry per controller toggles it


def test_a_user_works_in_the_comparison_offline(compared, work_in_report):
    _, report = compared
    work_in_report(report, "pid")


def test_winners_and_totals_by_hand():
    import pandas as pd

    table = pd.DataFrame([
        {"scenario": "a", "controller": "x", "min_gap_m": 5.0, "collision": False},
        {"scenario": "a", "controller": "y", "min_gap_m": 7.0, "collision": False},
        {"scenario": "b", "controller": "x", "min_gap_m": None, "collision": True},
        {"scenario": "b", "controller": "y", "min_gap_m": -1.0, "collision": True},
    ])  # fmt: skip
    assert winners(table, "min_gap_m") == {"a": ["y"], "b": []}  # a collision wins nothing
    assert winners(table, "collision") == {"a": ["x", "y"], "b": []}
    for k in METRICS:
        if k not in table:
            table[k] = 0.0
    table["safety_pass"] = table["iso_pass"] = True
    table["takeover_request_count"] = [0, 0, 1, 2]
    table["step_cost_us"] = [1.0, 3.0, 1.0, 5.0]
    t = totals(table).set_index("controller")
    assert t.loc["x", "collisions"] == 1 and t.loc["y", "takeover_requests"] == 2
    assert t.loc["y", "step_cost_us"] == 4.0


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--controllers", "fuzzy-pid,acc2"], "--controllers: unknown controller 'acc2'"),
        (["--controllers", "pid,pid"], "--controllers: a comma-separated list"),
        (["--suite", "no-such-suite"], "no-such-suite"),
        (["--seed", "-1"], "--seed: must be >= 0"),
    ],
)
def test_bad_input_one_line_status_2_nothing_written(tmp_path, capsys, argv, message):
    out = tmp_path / "x.jsonl"
    assert main(["compare", *argv, "--json", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and message in err and "Traceback" not in err
    assert not out.exists()
