"""``--trace DIR`` on every command that runs scenarios: the full-resolution time series
as CSV and Parquet, scenario and controller as columns, that pandas reads back."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from fuzzyacc.cli import main
from fuzzyacc.scenario.library import GROUPS


def _read(folder) -> pd.DataFrame:
    csv = pd.read_csv(folder / "runs.csv")
    parquet = pd.read_parquet(folder / "runs.parquet")
    assert list(csv.columns) == list(parquet.columns) and len(csv) == len(parquet)
    assert np.allclose(csv["speed"], parquet["speed"], rtol=1e-12, atol=0)
    assert {"scenario", "controller", "t", "speed", "gap", "a_des", "mode"} <= set(csv)
    return parquet


def _every_record_step(frame) -> None:
    for _, run in frame.groupby(["scenario", "controller"]):
        steps = np.diff(run["t"].to_numpy())
        assert np.allclose(steps, 0.02)  # full resolution, nothing thinned


def test_run_suite_and_compare(tmp_path, capsys):
    assert main(["run", "paper-cc-accel", "--trace", str(tmp_path / "run")]) == 0
    got = _read(tmp_path / "run")
    assert set(got["scenario"]) == {"paper-cc-accel"} and set(got["controller"]) == {"fuzzy-pid"}
    _every_record_step(got)
    assert main(["suite", "paper", "--controller", "pid", "--trace", str(tmp_path / "s")]) == 0
    got = _read(tmp_path / "s")
    assert set(got["scenario"]) == set(GROUPS["paper"]) and set(got["controller"]) == {"pid"}
    argv = ["compare", "--suite", "paper", "--controllers", "fuzzy-pid,pid", "--trace",
            str(tmp_path / "c")]  # fmt: skip
    assert main(argv) == 0
    got = _read(tmp_path / "c")
    assert set(got["controller"]) == {"fuzzy-pid", "pid"}
    _every_record_step(got)
    assert "wrote the time series to" in capsys.readouterr().out


def test_replay_and_platoon(tmp_path, pair_excerpts):
    assert main(["replay", str(pair_excerpts[1]), "--trace", str(tmp_path / "r")]) == 0
    got = _read(tmp_path / "r")
    assert len(got) > 1000 and got["gap"].notna().all()
    argv = ["platoon", str(pair_excerpts[0].parent), "--cars", "2", "--no-frequency",
            "--trace", str(tmp_path / "p")]  # fmt: skip
    assert main(argv) == 0
    got = _read(tmp_path / "p")
    assert set(got["car"]) == {1, 2}


@pytest.mark.parametrize("command", [["run", "paper-cc-accel"], ["suite", "paper"]])
def test_a_file_for_the_folder_one_line_status_2(tmp_path, capsys, command):
    taken = tmp_path / "taken"
    taken.write_text("x")
    assert main([*command, "--trace", str(taken)]) == 2
    err = capsys.readouterr().err.strip()
    assert err == f"fuzzyacc: error: --trace: {taken} is a file, not a folder"
    assert taken.read_text() == "x"
