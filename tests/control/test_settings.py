"""Controller settings: the shipped file validated, a user's file merged over it."""

import pytest
import yaml

from fuzzyacc.control.acc import ACC
from fuzzyacc.control.settings import (
    load_settings,
    presets,
    settings_from_mapping,
    shipped_settings,
)
from fuzzyacc.errors import FormatError
from fuzzyacc.fmi.export import _plain
from fuzzyacc.fuzzy.io import builtin_engine, save_engine
from fuzzyacc.scenario.paper import PAPER
from fuzzyacc.sim.closed_loop import simulate
from fuzzyacc.validate import load_yaml


def test_shipped_settings_are_valid_and_complete():
    s = shipped_settings()
    assert set(s.saturation) == {"paper", "iso15622"}
    assert set(s.safe_distance) == {"constant-time-gap", "variable-headway", "paper"}
    assert s.cruise.engine == "cc-liu" and s.following.engine == "fc-paper"


def test_a_user_file_changes_only_what_it_names(tmp_path):
    f = tmp_path / "mine.yaml"
    f.write_text(
        "following:\n  base_gains: [0.2, 0.0, 0.8]\nsafe_distance:\n"
        "  constant-time-gap: {standstill_gap: 4.0, time_gap: 2.0}\n"
    )
    s = load_settings(f)
    assert s.following.base_gains == (0.2, 0.0, 0.8)
    assert s.following.input_scale == shipped_settings().following.input_scale
    assert s.cruise == shipped_settings().cruise
    acc = ACC([20.0], 0.02, settings=s)
    assert acc.d_safe.shape == (1,) and acc.policy(10.0)[0] == pytest.approx(24.0)


def test_user_settings_change_the_run(tmp_path):
    f = tmp_path / "stiff.yaml"
    f.write_text("following: {base_gains: [0.3, 0.0, 0.9], output_scale: [0, 0, 0], "
                 "error_limits: [-.inf, .inf]}\n")  # fmt: skip
    cut = PAPER["paper-fc-cutin"]
    ours, theirs = simulate([cut]), simulate([cut], settings=load_settings(f))
    assert theirs.speed.min() < ours.speed.min() - 0.5  # brakes harder on the cut-in


def test_a_user_engine_file_relative_to_the_settings(tmp_path):
    engine = builtin_engine("fc-paper")
    save_engine(engine, tmp_path / "my-fc.fll")
    (tmp_path / "s.yaml").write_text("following: {engine: my-fc.fll}\n")
    s = load_settings(tmp_path / "s.yaml")
    assert s.engine("following").name == engine.name
    (tmp_path / "bad.yaml").write_text("cruise: {engine: tipper.fll}\n")
    with pytest.raises(FormatError, match="no such file"):
        load_settings(tmp_path / "bad.yaml").engine("cruise")


@pytest.mark.parametrize(
    "text, message",
    [
        (
            "folowing: {base_gains: [1, 2, 3]}\n",
            r"s.yaml: folowing: unknown key \(did you mean "
            r"following\?\)",
        ),
        (
            "cruise: {base_gain: [1, 2, 3]}\n",
            r"s.yaml: cruise.base_gain: unknown key \(did you "
            r"mean base_gains\?\)",
        ),
        ("saturation: {paper: {a_min: 1.0}}\n", r"s.yaml: saturation.paper.a_min: .*less than 0"),
        (
            "safe_distance: {psychic: {standstill_gap: 1, time_gap: 1}}\n",
            r"s.yaml: safe_distance.psychic",
        ),
        ("following: {input_scale: [0.1]}\n", r"s.yaml: following.input_scale"),
        ("- 1\n", r"s.yaml: file: must be a mapping"),
    ],
)
def test_bad_settings_name_the_file_and_field(tmp_path, text, message):
    f = tmp_path / "s.yaml"
    f.write_text(text)
    with pytest.raises(FormatError, match=message):
        load_settings(f)


def test_gain_table_needs_two_points_or_none(tmp_path):
    f = tmp_path / "s.yaml"
    f.write_text("gain_table: 1\n")
    with pytest.raises(FormatError, match="gain_table must be 0"):
        load_settings(f)
    f.write_text("gain_table: 241\n")
    assert load_settings(f).gain_table == 241


@pytest.mark.parametrize("name", [None, *sorted(presets())])
def test_settings_written_out_read_back_the_same(name):
    """Open limits (gain_max, error_limits, jerk limits: .inf) survive a round trip
    through YAML, as an FMU's settings.yaml makes it; only NaN is refused."""
    settings = load_settings(name)
    data = _plain(settings.model_dump(exclude={"source"}))
    text = yaml.safe_dump(data, sort_keys=False)
    again = settings_from_mapping(load_yaml(text, "settings.yaml"), "settings.yaml")
    assert again.model_dump(exclude={"source"}) == settings.model_dump(exclude={"source"})
