"""Every figure a suite or a comparison shows has a human name, and a unit where it
has one."""

from __future__ import annotations

import pandas as pd

from fuzzyacc.metrics.catalogue import catalogue, label
from fuzzyacc.metrics.controllers import totals
from fuzzyacc.metrics.suite import run_suite
from fuzzyacc.scenario.library import resolve


def test_every_figure_of_a_suite_and_its_totals_is_catalogued():
    cases = resolve("paper")
    _, rows = run_suite([s for s, _ in cases[:1]], timed=True)
    keys = set(rows[0]) | set(totals(pd.DataFrame(rows)).columns)
    assert keys - set(catalogue()) == set()
    for entry in catalogue().values():
        assert set(entry) == {"label", "unit"} and entry["label"]


def test_labels():
    assert label("min_ttc_s") == "Least time to collision (s)"
    assert label("min_ttc_s", unit=False) == "Least time to collision"
    assert label("collision") == "Collision"
    assert label("not_a_metric") == "not_a_metric"
