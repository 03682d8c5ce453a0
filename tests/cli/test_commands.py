"""The command line: the demo job, engine commands, and one-line errors with status 2."""

import subprocess
import sys

import pytest

from fuzzyacc.cli import main


def run(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "fuzzyacc", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        check=False,
    )


def test_demo_prints_surface_and_writes_plot(tmp_path):
    proc = run("demo", "--out", str(tmp_path / "out"), "--points", "11")
    assert proc.returncode == 0, proc.stderr
    assert "Kp  (rows Vr, columns E2)" in proc.stdout
    assert (tmp_path / "out" / "surface_fc-paper.png").stat().st_size > 10_000


def test_eval_prints_outputs(capsys):
    assert main(["fuzzy", "eval", "fc-paper", "--input", "E2=0", "--input", "Vr=0"]) == 0
    out = capsys.readouterr().out
    assert "Kp = -1\n" in out and "Ki = -2\n" in out and "Kd = 0\n" in out


def test_convert_fis_to_fll_and_back(tmp_path, capsys):
    src = __import__("pathlib").Path(__file__).parent.parent / "fuzzy" / "data" / "tipper.fis"
    assert main(["fuzzy", "convert", str(src), str(tmp_path / "t.fll")]) == 0
    assert (
        main(
            ["fuzzy", "eval", str(tmp_path / "t.fll"), "--input", "service=5", "--input", "food=5"]
        )
        == 0
    )
    assert "tip = 15\n" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["fuzzy", "eval", "no-such-engine"], "no built-in engine"),
        (["fuzzy", "eval", "missing.fll"], "missing.fll: no such file"),
        (["fuzzy", "eval", "fc-paper", "--input", "E2"], "expected NAME=VALUE"),
        (["fuzzy", "eval", "fc-paper", "--input", "E2=x", "--input", "Vr=0"], "not a number"),
        (["fuzzy", "eval", "fc-paper", "--input", "E2=nan", "--input", "Vr=0"], "has NaN"),
        (["fuzzy", "surface", "fc-paper", "--resolution", "-4"], "must be >= 1"),
    ],
)
def test_bad_input_gives_one_line_and_status_2(args, message, tmp_path):
    proc = run(*args, cwd=tmp_path)
    assert proc.returncode == 2
    assert message in proc.stderr
    assert proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr


def test_bad_engine_file_one_line(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("inputs: {a: {range: [0, 1], terms: {x: [trimf, 0, 1]}}}\noutputs: {}\n")
    proc = run("fuzzy", "surface", str(bad), "--out", str(tmp_path / "o"))
    assert proc.returncode == 2 and "bad.yaml: inputs.a.terms.x: trimf takes 3" in proc.stderr
    assert not (tmp_path / "o").exists()  # nothing half-written


def test_vehicle_prints_figures_and_writes_plots(tmp_path):
    proc = run("vehicle", "--no-tracking", "--out", str(tmp_path / "out"))
    assert proc.returncode == 0, proc.stderr
    assert "torque converter stall speed" in proc.stdout and "(about 1950 rpm)" in proc.stdout
    for name in ("tractive_force", "shift_map", "engine_map", "full_throttle"):
        assert (tmp_path / "out" / f"vehicle_{name}.png").stat().st_size > 10_000


def test_bad_vehicle_file_one_line(tmp_path):
    bad = tmp_path / "car.yaml"
    bad.write_text("name: x\nbody: {mass: -1}\n")
    proc = run("vehicle", str(bad), "--out", str(tmp_path / "o"))
    assert proc.returncode == 2 and "car.yaml: body.mass" in proc.stderr
    assert proc.stderr.count("\n") == 1 and not (tmp_path / "o").exists()


RUN_KEYS = {
    "scenario",
    "peak_speed_kmh",
    "min_speed_kmh",
    "final_speed_kmh",
    "time_to_target_s",
    "max_accel",
    "min_accel",
    "max_jerk",
    "rms_jerk",
    "min_gap_m",
    "final_gap_m",
    "min_time_gap_s",
    "min_ttc_s",
    "collision",
}


def test_run_paper_writes_json_figures_and_the_table(tmp_path):
    import json

    out = tmp_path / "out"
    proc = run("run", "paper", "--out", str(out), "--json", str(out / "paper.jsonl"))
    assert proc.returncode == 0, proc.stderr
    assert "published figures beside ours" in proc.stdout and "79.19" in proc.stdout
    rows = [json.loads(line) for line in (out / "paper.jsonl").read_text().splitlines()]
    assert [r["scenario"] for r in rows] == [
        "paper-cc-accel",
        "paper-cc-decel",
        "paper-fc-follow",
        "paper-fc-cutin",
    ]
    for r in rows:
        assert RUN_KEYS <= set(r) and r["collision"] is False
    assert rows[0]["min_gap_m"] is None and rows[3]["min_gap_m"] > 0
    for fig in (
        "fig16-paper-cc-accel",
        "fig17-paper-cc-decel",
        "fig19-paper-fc-follow",
        "fig20-paper-fc-cutin",
    ):
        assert (out / f"{fig}.png").stat().st_size > 20_000
    table = (out / "reference.md").read_text()
    assert table.startswith("| scenario | figure |") and "paper-fc-cutin" in table


def test_run_a_scenario_file(tmp_path):
    f = tmp_path / "approach.yaml"
    f.write_text(
        "duration_s: 20\nhost: {speed_kmh: 90, set_speed_kmh: 100}\n"
        "lead: {gap_m: 60, profile: {t_s: [0], speed_kmh: [60]}}\n"
    )
    assert main(["run", str(f), "--json", str(tmp_path / "m.jsonl")]) == 0
    assert '"scenario": "approach"' in (tmp_path / "m.jsonl").read_text()


@pytest.mark.parametrize(
    "text, message",
    [
        ("duration_s: 20\nhost: {speed_kmh: 90}\n", "bad.yaml: host.set_speed_kmh: Field required"),
        (
            "duration_s: 20\nhost: {speed_kmh: 90, set_speed_kmh: 100}\nlead: {gap_m: -5, "
            "profile: {t_s: [0], speed_kmh: [60]}}\n",
            "bad.yaml: lead.gap_m: Input should be greater than 0",
        ),
        ("duration_s: 20\nhots: {}\n", "bad.yaml: hots: unknown key (did you mean host?)"),
        ("duration_s: 20\n", "bad.yaml: host: Field required"),
    ],
)
def test_run_bad_scenario_one_line_status_2_nothing_written(tmp_path, text, message):
    f = tmp_path / "bad.yaml"
    f.write_text(text)
    out = tmp_path / "out"
    proc = run("run", str(f), "--out", str(out), "--json", str(out / "m.jsonl"))
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and message in proc.stderr, proc.stderr
    assert "Traceback" not in proc.stderr and not out.exists()


def test_run_with_a_settings_file_and_its_errors(tmp_path):
    good = tmp_path / "gentle.yaml"
    good.write_text("following: {base_gains: [0.03, 0.0, 0.3]}\n")
    assert main(["run", "paper-fc-cutin", "--settings", str(good),
                 "--json", str(tmp_path / "m.jsonl")]) == 0  # fmt: skip
    bad = tmp_path / "bad.yaml"
    bad.write_text("following: {base_gain: [0.03, 0.0, 0.3]}\n")
    proc = run("run", "paper-fc-cutin", "--settings", str(bad))
    message = "bad.yaml: following.base_gain: unknown key (did you mean base_gains?)"
    assert proc.returncode == 2 and message in proc.stderr
    assert proc.stderr.count("\n") == 1


def test_warmup_compiles_every_path(capsys):
    from fuzzyacc.fuzzy._kernels import fast_eval_parallel, fast_eval_serial
    from fuzzyacc.sim._loop import closed_loop
    from fuzzyacc.vehicle.model import _run_kernel

    assert main(["warmup"]) == 0
    assert "kernels ready in" in capsys.readouterr().out
    for kernel in (closed_loop, fast_eval_serial, fast_eval_parallel, _run_kernel):
        assert kernel.signatures, kernel


def test_version_and_python_m(capsys):
    from fuzzyacc import __version__

    proc = run("--version")
    assert proc.returncode == 0 and proc.stdout.strip() == f"fuzzyacc {__version__}"
