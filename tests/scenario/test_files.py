"""Scenario files: the built-in library, and errors that name file and field."""

import math

import pytest

from fuzzyacc.errors import FormatError
from fuzzyacc.scenario.files import builtin_files, load_scenario_file
from fuzzyacc.scenario.library import resolve
from fuzzyacc.scenario.paper import PAPER, REPORTED


def test_library_holds_the_paper_tests_and_stop_and_go():
    names = set(builtin_files())
    assert set(PAPER) | {"stop-and-go"} <= names
    cut = PAPER["paper-fc-cutin"]
    assert cut.lead_in == 5.0 and cut.lead_gap0 == 30.0 and cut.policy == "paper"
    assert cut.speed0 == pytest.approx(80 / 3.6)
    assert REPORTED["paper-fc-cutin"]["final_gap_m"] == 79.19


def test_resolve_names_groups_and_files(tmp_path):
    assert [s.name for s, _ in resolve("paper")] == list(PAPER)
    f = tmp_path / "mine.yaml"
    f.write_text("duration_s: 10\nhost: {speed_kmh: 50, set_speed_kmh: 60}\n")
    ((scenario, ref),) = resolve(str(f))
    assert scenario.name == "mine" and ref is None and not scenario.has_lead
    assert math.isinf(scenario.lead_in)
    with pytest.raises(FormatError, match="no such scenario"):
        resolve("no-such-thing")


@pytest.mark.parametrize(
    "text, message",
    [
        (
            "duration_s: 10\nhost: {speed_kmh: 50, set_speed_kmh: 60}\nwind: 3\n",
            r"mine.yaml: wind: unknown key \(valid keys: ",
        ),
        (
            "duration_s: 10\nhost: {speed_kmh: 50, set_speed_kmh: 60}\n"
            "lead: {gap_m: -5, profile: {t_s: [0], speed_kmh: [50]}}\n",
            r"mine.yaml: lead.gap_m: .*greater than 0.*-5",
        ),
        (
            "duration_s: 10\nhost: {speed_kmh: 50, set_speed_kmh: 60}\n"
            "lead: {gap_m: 30, profile: {t_s: [0, 5, 4], speed_kmh: [50, 40, 30]}}\n",
            r"mine.yaml: lead.profile: t_s must increase",
        ),
        (
            "duration_s: 10\nhost: {speed_kmh: 50, set_speed_kmh: 60, policy: psychic}\n",
            r"mine.yaml: host.policy: Input should be",
        ),
        (
            "duration_s: 10\nhost: {speed_kmh: 50, set_speed_kmh: 60}\n"
            "reference: {source: x, figures: {top_speed: 3}}\n",
            r"mine.yaml: reference.figures.top_speed",
        ),
        ("duration_s: [\n", r"mine.yaml:2: not valid YAML"),
        ("- 1\n", r"mine.yaml: file: must be a mapping"),
    ],
)
def test_bad_files_name_the_file_and_field(tmp_path, text, message):
    f = tmp_path / "mine.yaml"
    f.write_text(text)
    with pytest.raises(FormatError, match=message):
        load_scenario_file(f)
