"""Sweep files: samples drawn from the seed, grids, the three kinds of parameter, and
one clear line for every mistake."""

from __future__ import annotations

import numpy as np
import pytest

from fuzzyacc.errors import FormatError
from fuzzyacc.scenario.sweep import load_sweep

BASE = """base: lead-brake-3.5ms2
samples: 50
seed: 3
parameters:
  scenario.lead.events[0].brake.rate_ms2: {min: 1.0, max: 3.0}
  scenario.host.time_gap_s: [1.0, 2.0]
  vehicle.body.mass: {min: 1300, max: 1700}
  controller.following.base_gains[0]: [0.06, 0.09]
"""


def _write(tmp_path, text, name="s.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_random_samples_from_the_seed_within_their_ranges(tmp_path):
    sweep = load_sweep(_write(tmp_path, BASE))
    assert len(sweep) == 50
    rate = sweep.table["scenario.lead.events[0].brake.rate_ms2"]
    assert rate.min() >= 1.0 and rate.max() <= 3.0 and np.ptp(rate) > 1.0
    assert set(sweep.table["scenario.host.time_gap_s"]) == {1.0, 2.0}
    again = load_sweep(_write(tmp_path, BASE, "t.yaml"))
    np.testing.assert_array_equal(rate, again.table["scenario.lead.events[0].brake.rate_ms2"])
    other = load_sweep(_write(tmp_path, BASE.replace("seed: 3", "seed: 4"), "u.yaml"))
    assert not np.array_equal(rate, other.table["scenario.lead.events[0].brake.rate_ms2"])


def test_each_kind_lands_where_it_belongs(tmp_path):
    sweep = load_sweep(_write(tmp_path, BASE))
    scenario, vehicle, settings = sweep.mappings(7)
    values = sweep.values(7)
    assert scenario["lead"]["events"][0]["brake"]["rate_ms2"] == values[
        "scenario.lead.events[0].brake.rate_ms2"]  # fmt: skip
    assert scenario["host"]["time_gap_s"] == values["scenario.host.time_gap_s"]
    assert vehicle["body"]["mass"] == values["vehicle.body.mass"]
    assert settings["following"]["base_gains"][0] == values["controller.following.base_gains[0]"]
    s = sweep.scenario(7)
    assert s.name == "lead-brake-3.5ms2#7" and s.time_gap == values["scenario.host.time_gap_s"]
    assert sweep.scenario(7).seed != sweep.scenario(8).seed  # each sample its own noise


def test_a_grid_is_the_product_of_its_axes(tmp_path):
    text = """base: follow-80kmh-1.5s
mode: grid
parameters:
  scenario.host.time_gap_s: [1.0, 1.5, 2.0]
  scenario.road.grade_pct: [-3, 0, 3, 6]
"""
    sweep = load_sweep(_write(tmp_path, text))
    assert len(sweep) == 12
    table = sweep.table
    pairs = set(zip(table["scenario.host.time_gap_s"], table["scenario.road.grade_pct"]))
    assert len(pairs) == 12


@pytest.mark.parametrize(
    "change, message",
    [
        (("base: lead-brake-3.5ms2", "base: no-such"), "base: no such built-in scenario"),
        (("scenario.host.time_gap_s", "host.time_gap_s"), "parameters.host.time_gap_s: must start"),
        (("events[0]", "events[3]"), "no field 'lead.events[3].brake.rate_ms2' in the scenario"),
        (("{min: 1.0, max: 3.0}", "{min: 3.0, max: 1.0}"), "min above max"),
        (("{min: 1300, max: 1700}", "{min: -5, max: 1700}"), "body.mass"),
        (("samples: 50", "samples: 0"), "samples: Input should be greater than or equal to 1"),
        (("seed: 3", "seed: 3\ncontroller: lqr"), "controller: unknown controller 'lqr'"),
        (("seed: 3", "seed: 3\nsurprise: 1"), "surprise: unknown key (valid keys: "),
        (("[0.06, 0.09]", "[]"), "base_gains[0]"),
        ((BASE[BASE.index("parameters:") :], "parameters: {}\n"), "parameters: Dictionary should"),
    ],
)
def test_mistakes_get_one_line_naming_the_field(tmp_path, change, message):
    path = _write(tmp_path, BASE.replace(*change))
    with pytest.raises(FormatError) as err:
        load_sweep(path)
    text = str(err.value)
    assert str(path) in text and message in text and "\n" not in text


def test_the_fuzz_file_draws_its_wide_ranges_onto_the_scenarios():
    """``examples/fuzz.yaml`` (bench/fuzz.py's): 100,000 draws, each landing on its
    scenario's road, lead and host."""
    from pathlib import Path

    sweep = load_sweep(Path(__file__).parents[2] / "examples" / "fuzz.yaml")
    assert len(sweep) == 100_000
    adhesion = sweep.table["scenario.road.adhesion"]
    assert adhesion.min() >= 0.3 and adhesion.max() <= 1.0 and np.ptp(adhesion) > 0.65
    s, values = sweep.scenario(12), sweep.values(12)
    assert s.adhesion == values["scenario.road.adhesion"]
    assert s.road_grade == [pytest.approx(values["scenario.road.grade_pct"] / 100)]
    assert s.speed0 == pytest.approx(values["scenario.host.speed_kmh, scenario.host.set_speed_kmh"]
                                     / 3.6)  # fmt: skip
