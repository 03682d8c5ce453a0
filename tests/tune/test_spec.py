"""Tune files: what they hold, and every mistake one line naming the file and field."""

from __future__ import annotations

from pathlib import Path

import pytest

from fuzzyacc.cli import main
from fuzzyacc.control.settings import shipped_settings
from fuzzyacc.errors import FormatError
from fuzzyacc.tune import load_tune

EXAMPLES = Path(__file__).parents[2] / "examples"


def test_the_example_reads_with_its_start_values():
    tune = load_tune(EXAMPLES / "tune-fuzzy-pid.yaml")
    assert tune.spec.controller == "fuzzy-pid"
    shipped = shipped_settings()
    assert tune.start["following.base_gains[0]"] == shipped.following.base_gains[0]
    assert tune.start["cruise.base_gains[0]"] == pytest.approx(0.74)
    values = {p: tune.spec.parameters[p].max for p in tune.paths}
    settings = tune.settings(values, "at the highest")
    assert settings.following.base_gains[0] == tune.spec.parameters["following.base_gains[0]"].max
    assert settings.following.base_gains[1:] != ()  # the rest of the list kept


BAD = [
    ("objectives: {itae_spacing: 1.0,", "objectives: {itae_spacng: 1.0,",
     "objectives: unknown 'itae_spacng' (did you mean itae_spacing?)"),
    ("following.base_gains[0]:", "following.base_gain[0]:", "following.base_gain[0]"),
    ("following.base_gains[0]: {min: 0.02, max: 0.3, log: true}",
     "following.base_gains[0]: {min: 0.3, max: 0.02}", "max must be above min"),
    ("following.base_gains[0]: {min: 0.02, max: 0.3, log: true}",
     "following.base_gains[0]: {min: 0.0, max: 0.3, log: true}", "a log scale needs min > 0"),
    ("following.base_gains[0]: {min: 0.02, max: 0.3, log: true}",
     "following.base_gains[0]: {min: 0.3, max: 0.6}", "outside [0.3, 0.6]"),
    ("floor_jerk: {min: 1.5, max: 3.5}", "floor_jerk: {min: -1.5, max: 3.5}", "floor_jerk"),
    ("controller: fuzzy-pid", "controller: fuzy-pid", "did you mean fuzzy-pid"),
    ("controller: fuzzy-pid", "controller: idm", "no compiled step"),
    ("population: 4", "populaton: 4", "populaton"),
    ("following.base_gains[2]:", "kinematic_floor:", "not a number"),
    ("following.base_gains[2]:", "following.partitions.E3[0]:",
     "parameters.following.partitions.E3[0]: 'fc-paper' has no variable 'E3'"),
    ("following.base_gains[2]:", "following.partitions.E2[6]:", "E2[6]: no such field"),
]  # fmt: skip


@pytest.mark.parametrize(("good", "bad", "says"), BAD)
def test_mistakes_name_the_file_and_field(small_tune, tmp_path, good, bad, says):
    path = small_tune()
    text = path.read_text()
    assert good in text
    path.write_text(text.replace(good, bad))
    with pytest.raises(FormatError) as err:
        from fuzzyacc.tune.study import Tuner

        Tuner(load_tune(path), tmp_path / "out")  # the start value is checked here
    message = str(err.value)
    assert str(path) in message and says in message
    assert "\n" not in message


def test_the_command_says_one_line_and_writes_nothing(small_tune, tmp_path, capsys):
    path = small_tune()
    path.write_text(path.read_text().replace("itae_spacing", "itae_spacng"))
    out = tmp_path / "out"
    assert main(["tune", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "itae_spacng" in err[0] and "did you mean itae_spacing" in err[0]
    assert not out.exists()


def test_a_sweep_that_varies_the_controller_is_refused(small_tune, tmp_path):
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text("base: cut-in-short-slower\nsamples: 2\nparameters:\n"
                     "  controller.floor_jerk: {min: 2, max: 3}\n")  # fmt: skip
    path = small_tune()
    path.write_text(path.read_text().replace("tune/cut-ins.yaml", sweep.name))
    from fuzzyacc.tune.study import Tuner

    with pytest.raises(FormatError, match="vary only scenario fields"):
        Tuner(load_tune(path), tmp_path / "out")


def _tuning(small_tune, line: str, instead: str):
    """The small tune with one parameter's line replaced, loaded."""
    path = small_tune()
    text = path.read_text()
    assert line in text
    path.write_text(text.replace(line, instead))
    return load_tune(path)


def test_a_partition_starts_as_its_engine_has_it(small_tune):
    tune = _tuning(small_tune, "following.base_gains[2]: {min: 0.1, max: 1.0, log: true}",
                   "following.partitions.Vr[3]: {min: 0.3, max: 3.0, log: true}")  # fmt: skip
    assert tune.start["following.partitions.Vr[3]"] == 1.0
    settings = tune.settings({**tune.start, "following.partitions.Vr[3]": 2.0}, "moved")
    assert settings.following.partitions["Vr"] == [1.0, 1.0, 1.0, 2.0, 1.0, 1.0]
    assert settings.following.partitions.keys() == {"Vr"}


def test_a_policy_of_a_hyphenated_name_is_a_parameter(small_tune):
    path = "safe_distance.constant-time-gap.time_gap"
    tune = _tuning(small_tune, "floor_jerk: {min: 1.5, max: 3.5}",
                   f"{path}: {{min: 1.2, max: 2.0}}")  # fmt: skip
    assert tune.start[path] == 1.5
    values = {**tune.start, path: 1.8}
    assert tune.settings(values, "x").safe_distance["constant-time-gap"].time_gap == 1.8
