"""A tune run: its files, the best settings reproducing the best candidate's figures
through ``fuzzyacc run``, a resume after SIGKILL ending where an uninterrupted run
ends, and a search that finds a better controller than a bad start."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from fuzzyacc.cli import main
from fuzzyacc.control.settings import load_settings
from fuzzyacc.tune import load_tune, run_tune
from fuzzyacc.tune.study import Tuner

EXAMPLES = Path(__file__).parents[2] / "examples"

REPRODUCED = ("min_gap_m", "min_ttc_s", "min_time_gap_s", "rms_jerk", "peak_speed_kmh")


def test_tune_writes_its_results_and_the_best_settings_reproduce(small_tune, tmp_path):
    out = tmp_path / "out"
    assert main(["tune", str(small_tune()), "--out", str(out)]) == 0
    for name in ("checkpoint.json", "candidates.parquet", "best-settings.yaml",
                 "scenarios.csv", "summary.json", "report.html"):  # fmt: skip
        assert (out / name).is_file(), name
    candidates = pd.read_parquet(out / "candidates.parquet")
    assert len(candidates) == 3 * 4 and set(candidates.generation) == {0, 1, 2}
    summary = json.loads((out / "summary.json").read_text())
    assert summary["best"]["objective"] <= summary["best"]["start_objective"]
    best = load_settings(out / "best-settings.yaml")
    assert best.following.base_gains[0] == pytest.approx(
        summary["best"]["following.base_gains[0]"], rel=1e-12)  # fmt: skip
    figures = pd.read_csv(out / "scenarios.csv")
    row = figures[(figures.set == "train") & (figures.settings == "best")
                  & (figures.scenario == "cut-in-short-slower")].iloc[0]  # fmt: skip
    metrics = tmp_path / "run.jsonl"
    assert main(["run", "cut-in-short-slower", "--settings", str(out / "best-settings.yaml"),
                 "--json", str(metrics)]) == 0  # fmt: skip
    ran = json.loads(metrics.read_text().splitlines()[0])
    for key in REPRODUCED:
        assert ran[key] == row[key], key  # exactly: the same run, the same code
    assert "Convergence" in (out / "report.html").read_text()


def _checkpointed(path) -> int:
    try:
        return len(json.loads(path.read_text())["generations"])
    except (OSError, ValueError, KeyError):
        return 0


def test_a_tune_killed_mid_run_resumes_to_the_uninterrupted_result(small_tune, tmp_path):
    file = small_tune(generations=10)
    killed = tmp_path / "killed"
    proc = subprocess.Popen([sys.executable, "-m", "fuzzyacc", "tune", str(file), "--out",
                             str(killed)], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)  # fmt: skip
    deadline = time.monotonic() + 300
    while _checkpointed(killed / "checkpoint.json") < 2 and time.monotonic() < deadline:
        assert proc.poll() is None, "the tune ended before it could be killed"
        time.sleep(0.01)
    os.kill(proc.pid, signal.SIGKILL)
    assert proc.wait() == -signal.SIGKILL
    done_before = _checkpointed(killed / "checkpoint.json")
    assert 2 <= done_before < 10
    assert main(["tune", str(file), "--out", str(killed), "--resume"]) == 0
    whole = tmp_path / "whole"
    assert main(["tune", str(file), "--out", str(whole)]) == 0
    a = pd.read_parquet(killed / "candidates.parquet")
    b = pd.read_parquet(whole / "candidates.parquet")
    assert len(a) == 10 * 4
    pd.testing.assert_frame_equal(a, b, check_exact=True)
    assert (killed / "best-settings.yaml").read_text() == (whole / "best-settings.yaml").read_text()
    best_a = json.loads((killed / "summary.json").read_text())["best"]
    best_b = json.loads((whole / "summary.json").read_text())["best"]
    assert best_a == best_b


def test_ctrl_c_stops_a_tune_after_a_generation_and_a_second_is_refused(small_tune, tmp_path,
                                                                       interruptible):  # fmt: skip
    """Ctrl-C: the generation in hand is saved to the checkpoint, status 130 and one line
    saying how to go on; while one tune writes a folder, a second onto it is refused."""
    file = small_tune(generations=400)  # minutes: interrupted long before
    out = tmp_path / "t"
    command = [sys.executable, "-m", "fuzzyacc", "tune", str(file), "--out", str(out)]
    proc = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True, preexec_fn=interruptible)  # fmt: skip
    deadline = time.monotonic() + 300
    while _checkpointed(out / "checkpoint.json") < 1 and time.monotonic() < deadline:
        assert proc.poll() is None, "the tune ended before it could be interrupted"
        time.sleep(0.01)
    second = subprocess.run(command, capture_output=True, text=True, timeout=300)
    assert proc.poll() is None, "the tune ended before it could be interrupted"
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=300)
    busy = f"fuzzyacc: error: {out}: another fuzzyacc run is writing it; wait for it to end "
    assert (second.returncode, second.stderr) == (2, busy + "or write elsewhere\n"), second.stderr
    assert (proc.returncode, err.splitlines()[-1:]) == (
        130, ["fuzzyacc: interrupted; go on with --resume"]), err  # fmt: skip
    assert "Traceback" not in err
    assert 1 <= _checkpointed(out / "checkpoint.json") < 400
    assert not (out / "best-settings.yaml").exists()


def test_resume_refuses_a_checkpoint_of_another_tune(small_tune, tmp_path, capsys):
    out = tmp_path / "out"
    file = small_tune(generations=2)
    assert main(["tune", str(file), "--out", str(out)]) == 0
    other = small_tune(generations=3, name="other.yaml")
    assert main(["tune", str(other), "--out", str(out), "--resume"]) == 2
    assert "the tune file or what it runs changed" in capsys.readouterr().err


def test_resume_refuses_when_what_the_tune_runs_changed(small_tune, tmp_path, capsys):
    """The same tune file over a base settings file changed since: its start scores
    otherwise, and the checkpoint's objectives are not of this tune."""
    (tmp_path / "base.yaml").write_text("following: {integral_band: 4.0}\n")
    file = small_tune(generations=2)
    file.write_text(file.read_text() + "settings: base.yaml\n")
    out = tmp_path / "out"
    assert main(["tune", str(file), "--out", str(out)]) == 0
    (tmp_path / "base.yaml").write_text("following: {integral_band: 6.0}\n")
    assert main(["tune", str(file), "--out", str(out), "--resume"]) == 2
    assert "the tune file or what it runs changed" in capsys.readouterr().err


def test_the_search_finds_a_better_controller_than_a_sluggish_start(tmp_path, tune_examples):
    """A start with a tenth of the shipped spacing gain: the tuner must cut the spacing
    error's ITAE on its training set by at least a third, keeping every constraint the
    start keeps."""
    (tmp_path / "sluggish.yaml").write_text(
        "following: {base_gains: [0.008, 0.0002, 0.3312]}\n")  # fmt: skip
    (tmp_path / "tune.yaml").write_text("""\
controller: fuzzy-pid
settings: sluggish.yaml
parameters:
  following.base_gains[0]: {min: 0.004, max: 0.3, log: true}
train:
  scenarios: [approach-slower-100-to-60, follow-80kmh-1.5s]
  random: [{sweep: tune/approaches.yaml, samples: 2, seed: 4}]
objectives: {itae_spacing: 1.0}
optimizer: {population: 6, generations: 6, sigma: 0.3}
seed: 2
""")
    study = run_tune(tmp_path / "tune.yaml", tmp_path / "out")
    train = study.per_scenario["train"]
    start = train[train.settings == "start"]
    best = train[train.settings == "best"]
    assert best.itae_spacing.sum() < 2 / 3 * start.itae_spacing.sum()
    assert best.violations.sum() <= start.violations.sum()
    assert study.best["following.base_gains[0]"] > 0.008


def test_the_api_runs_a_tune_and_returns_its_study(small_tune, tmp_path):
    tune = load_tune(small_tune(generations=2))
    study = Tuner(tune, tmp_path / "api").run()
    assert len(study.candidates) == 2 * 4
    assert study.evaluations == 8 and study.vehicle_seconds > 0
    assert {"train", "validation"} <= set(study.per_scenario)


def test_a_platoon_scores_its_amplification_as_the_platoon_command_does(tmp_path):
    """``string_l2`` of the start: the largest car-to-car L2 ratio of our cars behind a
    recorded head, as ``fuzzyacc platoon`` computes it from its frame."""
    from fuzzyacc.metrics.replay import platoon
    from fuzzyacc.scenario.recorded import resolve_platoon

    (tmp_path / "tune.yaml").write_text("""\
parameters:
  following.base_gains[0]: {min: 0.02, max: 1.0, log: true}
train:
  scenarios: [follow-80kmh-1.5s]
  platoons: [{trace: platoon7, cars: 4}, {trace: platoon4, cars: 3}]
objectives: {string_l2: 1.0}
optimizer: {population: 3, generations: 1}
""")
    tuner = Tuner(load_tune(tmp_path / "tune.yaml"), tmp_path / "out")
    got = tuner.evaluator.run([tuner.tune.base_settings])
    for j, (name, cars) in enumerate([("platoon7", 4), ("platoon4", 3)]):
        ratios = platoon(resolve_platoon(name), cars)["ours"]["l2_ratio"]
        assert got["string_l2"][0, j] == pytest.approx(max(ratios), rel=1e-12)
    assert got["string_l2"][0, 0] <= 1.0  # the shipped settings damp it (docs/traffic.md)


def test_candidates_that_break_a_rule_between_fields_score_as_invalid(tmp_path):
    """Each value within its range, a pair of them not valid settings (speed_high
    under speed_low): that candidate runs with the start's settings, marked invalid."""
    (tmp_path / "tune.yaml").write_text("""\
parameters:
  saturation.iso15622.speed_low: {min: 1.0, max: 21.0}
  saturation.iso15622.speed_high: {min: 10.0, max: 22.0}
train: {scenarios: [cut-in-short-slower]}
objectives: {rms_jerk: 1.0}
""")
    tuner = Tuner(load_tune(tmp_path / "tune.yaml"), tmp_path / "out")
    settings, invalid = tuner._candidates(np.array([[0.9, 0.1], [0.1, 0.9]]), 0)
    assert invalid == [0]
    assert settings[0] is tuner.tune.base_settings
    assert settings[1].saturation["iso15622"].speed_low == pytest.approx(3.0)
