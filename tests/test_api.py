"""The flat API of the common path: load, simulate, score, plot."""

from __future__ import annotations

import pytest

import fuzzyacc
from fuzzyacc.errors import FormatError, FuzzyaccError


def test_the_common_path():
    scenario = fuzzyacc.load_scenario("paper-fc-cutin")
    runs = fuzzyacc.simulate([scenario])
    got = fuzzyacc.score(runs, scenario)
    assert got["scenario"] == "paper-fc-cutin" and got["collision_s"] is None
    assert got["safety_pass"] is True and 25.0 < got["min_gap_m"] < 31.0
    assert all(v is None or type(v) in (float, int, bool, str, list) for v in got.values())
    figure = fuzzyacc.plot(runs, scenario)
    assert len(figure.axes) == 4  # speed, acceleration, gap, mode and gear


def test_a_scenario_from_a_mapping_is_checked_as_a_file_is():
    data = {"duration_s": 20, "host": {"speed_kmh": 50, "set_speed_kmh": 70}}
    scenario = fuzzyacc.Scenario.from_dict(data, name="mine")
    assert scenario.name == "mine" and scenario.set_speed == pytest.approx(70 / 3.6)
    runs = fuzzyacc.simulate([scenario])
    assert fuzzyacc.score(runs, scenario)["final_speed_kmh"] == pytest.approx(70, abs=1.0)
    data["host"]["set_sped_kmh"] = data["host"].pop("set_speed_kmh")
    with pytest.raises(FormatError, match=r"<mine>: host.set_sped_kmh: unknown key \(did you "
                       r"mean set_speed_kmh\?\)"):  # fmt: skip
        fuzzyacc.Scenario.from_dict(data, name="mine")


def test_one_scenario_or_an_error():
    with pytest.raises(FuzzyaccError, match="paper: names 4 scenarios, not one"):
        fuzzyacc.load_scenario("paper")
    scenario = fuzzyacc.load_scenario("paper-fc-cutin")
    with pytest.raises(FuzzyaccError, match="no rows of scenario"):
        fuzzyacc.score(fuzzyacc.simulate([fuzzyacc.load_scenario("paper-cc-accel")]), scenario)
    with pytest.raises(AttributeError, match="no attribute 'nothing'"):
        fuzzyacc.nothing  # noqa: B018
