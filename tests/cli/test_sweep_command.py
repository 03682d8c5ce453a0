"""`fuzzyacc sweep`: Parquet results, the failure summary and the worst cases as files
that run again; a sweep killed or interrupted mid-run resumes to the same results; a
two-worker Dask cluster gives the same results as this process, and one that loses its
scheduler or its workers says so in one line; a disk that refuses a part leaves no
temporary behind and the sweep resumes."""

from __future__ import annotations

import os
import resource
import signal
import socket
import subprocess
import sys
import time
from contextlib import contextmanager

import pandas as pd
import pytest

from fuzzyacc.cli import main
from fuzzyacc.runner import run_sweep
from fuzzyacc.scenario.sweep import load_sweep

SWEEP = """base: lead-brake-2ms2
samples: {n}
seed: 11
batch: {batch}
parameters:
  scenario.lead.events[0].brake.rate_ms2: {{min: 1.0, max: 3.5}}
  scenario.host.time_gap_s: [1.0, 1.5, 2.0]
  scenario.road.grade_pct: {{min: -3, max: 3}}
metrics: [min_gap_m, min_ttc_s, max_required_decel]
worst: {{metric: min_gap_m, keep: 3}}
"""


def _sweep_file(tmp_path, n=12, batch=4, name="sweep.yaml"):
    path = tmp_path / name
    path.write_text(SWEEP.format(n=n, batch=batch))
    return path


def test_results_summary_and_worst_cases(tmp_path, capsys):
    path = _sweep_file(tmp_path)
    out = tmp_path / "res.parquet"
    assert main(["sweep", str(path), "--out", str(out)]) == 0
    table = pd.read_parquet(out)
    assert list(table["sample"]) == list(range(12))
    assert {"scenario.lead.events[0].brake.rate_ms2", "min_gap_m", "collision", "iso_pass",
            "takeover_request_count"} <= set(table.columns)  # fmt: skip
    assert table["min_gap_m"].notna().all() and not table["collision"].any()
    printed = capsys.readouterr().out
    assert "collisions_within_authority: 0" in printed and "iso_violations" in printed
    worst = sorted((tmp_path / "res.worst").glob("sample-*.yaml"))
    assert len(worst) == 3
    smallest = table.nsmallest(1, "min_gap_m")["sample"].iloc[0]
    assert f"sample-{smallest:07d}.yaml" in [w.name for w in worst]
    rerun = tmp_path / "rerun.jsonl"  # a worst case runs again to the same minimum gap
    case = tmp_path / "res.worst" / f"sample-{smallest:07d}.yaml"
    assert main(["run", str(case), "--profile", "iso15622", "--json", str(rerun)]) == 0
    again = pd.read_json(rerun, lines=True)["min_gap_m"].iloc[0]
    assert again == pytest.approx(table.loc[table["sample"] == smallest, "min_gap_m"].iloc[0])


def test_killed_mid_run_it_resumes_to_the_same_results(tmp_path):
    path = _sweep_file(tmp_path, n=40, batch=2)
    whole = run_sweep(load_sweep(path), tmp_path / "whole.parquet")
    out = tmp_path / "killed.parquet"
    parts = tmp_path / "killed.parquet.parts"
    env = {**os.environ, "CI": "1"}
    proc = subprocess.Popen([sys.executable, "-m", "fuzzyacc", "sweep", str(path), "--out",
                             str(out)], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)  # fmt: skip
    deadline = time.monotonic() + 120
    while len(list(parts.glob("part-*.parquet"))) < 3 and time.monotonic() < deadline:
        time.sleep(0.01)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    done = len(list(parts.glob("part-*.parquet")))
    assert 3 <= done < 20 and not out.exists()  # stopped mid-run, no half-written result
    assert main(["sweep", str(path), "--out", str(out), "--resume"]) == 0
    pd.testing.assert_frame_equal(pd.read_parquet(out), whole)


@contextmanager
def _files_at_most(size: int):
    """Writes past ``size`` bytes refused with EFBIG, as a full disk refuses them with
    ENOSPC (the kernel's per-process file-size limit; its signal ignored, so the write
    fails instead of killing the process)."""
    soft, hard = resource.getrlimit(resource.RLIMIT_FSIZE)
    handler = signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    resource.setrlimit(resource.RLIMIT_FSIZE, (size, hard))
    try:
        yield
    finally:
        resource.setrlimit(resource.RLIMIT_FSIZE, (soft, hard))
        signal.signal(signal.SIGXFSZ, handler)


def test_a_part_the_disk_refuses_is_one_line_no_temporary_and_it_resumes(tmp_path, capsys):
    path = _sweep_file(tmp_path, n=8, batch=4)
    whole = tmp_path / "whole.parquet"
    assert main(["sweep", str(path), "--out", str(whole)]) == 0  # kernels built beforehand
    part = whole.with_name("whole.parquet.parts") / "part-000000.parquet"
    assert part.stat().st_size > 4096  # so a 4 kB limit refuses it, not the manifest
    capsys.readouterr()
    out = tmp_path / "full.parquet"
    parts = tmp_path / "full.parquet.parts"
    with _files_at_most(4096):
        code = main(["sweep", str(path), "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2
    assert err.count("\n") == 1 and "Traceback" not in err, err
    assert f"{parts / 'part-000000.parquet'}: File too large" in err, err
    left = sorted(p.name for p in tmp_path.rglob("*") if ".tmp" in p.name)
    assert left == [] and not out.exists()
    assert main(["sweep", str(path), "--out", str(out), "--resume"]) == 0
    pd.testing.assert_frame_equal(pd.read_parquet(out), pd.read_parquet(whole))


def test_interrupted_it_says_so_in_one_line_and_a_second_sweep_is_refused(tmp_path, interruptible):
    """Ctrl-C: one line that says how to go on, status 130; while one sweep writes an
    output, a second onto it is refused (it would delete the first's parts)."""
    path = _sweep_file(tmp_path, n=4000, batch=4)  # a minute's run: interrupted long before
    out, parts = tmp_path / "r.parquet", tmp_path / "r.parquet.parts"
    command = [sys.executable, "-m", "fuzzyacc", "sweep", str(path), "--out", str(out)]
    proc = subprocess.Popen(command, env={**os.environ, "CI": "1"}, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True,
                            preexec_fn=interruptible)  # fmt: skip
    deadline = time.monotonic() + 120
    while not list(parts.glob("part-*.parquet")) and time.monotonic() < deadline:
        time.sleep(0.01)
    second = subprocess.run(command, capture_output=True, text=True, timeout=120)
    assert proc.poll() is None, "the first sweep ended before it could be interrupted"
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert second.returncode == 2
    assert (
        second.stderr == f"fuzzyacc: error: {out}: another fuzzyacc run is writing it; wait "
        "for it to end or write elsewhere\n"
    )
    assert (proc.returncode, err.splitlines()[-1:]) == (
        130, ["fuzzyacc: interrupted; go on with --resume"]), err  # fmt: skip
    assert "fuzzyacc: stopping once the work in hand is saved" in err
    assert "Traceback" not in err and not out.exists()


def test_a_symlink_for_the_worst_samples_folder_is_refused_before_the_run(tmp_path, capsys):
    path = _sweep_file(tmp_path, n=4, batch=2)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    (tmp_path / "r.worst").symlink_to(elsewhere)
    assert main(["sweep", str(path), "--out", str(tmp_path / "r.parquet")]) == 2
    assert "r.worst is a symlink" in capsys.readouterr().err
    assert not (tmp_path / "r.parquet").exists() and not list(elsewhere.iterdir())


def test_resume_refuses_a_changed_sweep(tmp_path, capsys):
    path = _sweep_file(tmp_path, n=4, batch=2)
    out = tmp_path / "r.parquet"
    assert main(["sweep", str(path), "--out", str(out)]) == 0
    path.write_text(path.read_text().replace("seed: 11", "seed: 12"))
    assert main(["sweep", str(path), "--out", str(out), "--resume"]) == 2
    assert "the sweep changed since" in capsys.readouterr().err


def test_a_two_worker_local_cluster_gives_the_same_results(tmp_path):
    distributed = pytest.importorskip("dask.distributed")
    path = _sweep_file(tmp_path, n=8, batch=2)
    here = run_sweep(load_sweep(path), tmp_path / "here.parquet")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:  # fmt: skip
        with distributed.Client(cluster) as client:
            assert len(client.scheduler_info()["workers"]) == 2
            there = run_sweep(load_sweep(path), tmp_path / "there.parquet", client=client)
    pd.testing.assert_frame_equal(here, there)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.parametrize("lost", ["scheduler", "worker"])
def test_a_cluster_lost_mid_run_is_one_line_and_the_batches_done_resume(tmp_path, lost):
    """The scheduler killed, or the only worker (the scheduler failing tasks that wait
    5 s for one): status 2, one line, no traceback; the parts finished are kept and a
    resume here ends as a run never stopped."""
    pytest.importorskip("dask.distributed")
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    scheduler = subprocess.Popen([sys.executable, "-m", "dask", "scheduler", "--host",
                                  "127.0.0.1", "--port", str(port), "--no-dashboard"],
                                 env={**os.environ,
                                      "DASK_DISTRIBUTED__SCHEDULER__NO_WORKERS_TIMEOUT": "5s"},
                                 **quiet)  # fmt: skip
    worker = subprocess.Popen([sys.executable, "-m", "dask", "worker", address, "--nthreads",
                               "1", "--no-nanny", "--no-dashboard"], **quiet)  # fmt: skip
    try:
        path = _sweep_file(tmp_path, n=200, batch=4)
        out, parts = tmp_path / "r.parquet", tmp_path / "r.parquet.parts"
        proc = subprocess.Popen([sys.executable, "-m", "fuzzyacc", "sweep", str(path), "--out",
                                 str(out), "--scheduler", address], env={**os.environ, "CI": "1"},
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                text=True)  # fmt: skip
        deadline = time.monotonic() + 180
        while len(list(parts.glob("part-*.parquet"))) < 2 and time.monotonic() < deadline:
            assert proc.poll() is None, proc.stderr.read()
            time.sleep(0.05)
        (scheduler if lost == "scheduler" else worker).kill()
        _, err = proc.communicate(timeout=120)
    finally:
        for p in (scheduler, worker):
            p.kill()
            p.wait()
    assert proc.returncode == 2, err
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    assert err.startswith("fuzzyacc: error: the Dask cluster failed (") and err.endswith(
        "finished are kept: go on with --resume\n"), err  # fmt: skip
    kept = len(list(parts.glob("part-*.parquet")))
    assert 2 <= kept < 50 and not out.exists()
    resumed = run_sweep(load_sweep(path), out, resume=True)
    pd.testing.assert_frame_equal(resumed, run_sweep(load_sweep(path), tmp_path / "w.parquet"))


def test_every_metric_a_sample_can_keep_is_a_figure_of_the_suite(tmp_path):
    from fuzzyacc.metrics.sweep import METRICS

    path = _sweep_file(tmp_path, n=2, batch=2)
    path.write_text(
        path.read_text().replace("metrics: [min_gap_m, min_ttc_s, max_required_decel]\n", "")
    )
    table = run_sweep(load_sweep(path), tmp_path / "all.parquet")
    assert set(table.columns) == {"sample", *load_sweep(path).parameters, *METRICS}


def test_an_unknown_metric_one_line_status_2_nothing_written(tmp_path, capsys):
    path = _sweep_file(tmp_path, n=2, batch=2)
    path.write_text(path.read_text().replace("min_ttc_s", "min_tcc_s"))
    assert main(["sweep", str(path), "--out", str(tmp_path / "m.parquet")]) == 2
    err = capsys.readouterr().err.strip()
    assert "metrics: unknown 'min_tcc_s'" in err and "\n" not in err
    assert not list(tmp_path.glob("m.*"))


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--out", "x.csv"], "--out: a .parquet file"),
        (["--out", "x.parquet", "--workers", "0"], "--workers: must be >= 1"),
        (
            ["--out", "x.parquet", "--scheduler", "tcp://127.0.0.1:9", "--workers", "2"],
            "give one or the other",
        ),
    ],
)
def test_bad_options_one_line_status_2(tmp_path, capsys, monkeypatch, argv, message):
    path = _sweep_file(tmp_path, n=2, batch=2)
    monkeypatch.chdir(tmp_path)
    assert main(["sweep", str(path), *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and "\n" not in err
    assert not list(tmp_path.glob("x.*"))


def test_the_progress_bar_shows_samples_rate_and_time_left(monkeypatch):
    from fuzzyacc.cli import common as cli

    monkeypatch.setattr(cli.sys.stderr, "isatty", lambda: True, raising=False)
    monkeypatch.delenv("CI", raising=False)
    bar, update = cli.progress("sweep", unit="samples")
    for done in (0, 20, 40):
        update(done, 100)
        time.sleep(0.05)
    task = bar.tasks[0]
    shown = [str(c.render(task)) for c in bar.columns if hasattr(c, "render")]
    bar.stop()
    assert any("40/100" in s for s in shown)
    assert any(s.endswith("samples/s") and s[0].isdigit() for s in shown)
    assert task.time_remaining is not None


def test_vehicle_and_controller_parameters_run_in_their_own_groups(tmp_path):
    """A grid over the car's mass and the FC's Kp: four groups, each its own batch; a
    sample's row is what running its scenario with that car and those settings gives."""
    from fuzzyacc.control.saturation import load_profiles
    from fuzzyacc.control.settings import settings_from_mapping
    from fuzzyacc.metrics.suite import score
    from fuzzyacc.sim.closed_loop import simulate
    from fuzzyacc.vehicle import Vehicle
    from fuzzyacc.vehicle.params import parse_vehicle

    path = tmp_path / "grid.yaml"
    path.write_text("""base: approach-slower-100-to-60
mode: grid
parameters:
  vehicle.body.mass: [1200, 2400]
  controller.following.base_gains[0]: [0.06, 0.12]
metrics: [rms_spacing_error_m, rms_jerk]
""")
    sweep = load_sweep(path)
    table = run_sweep(sweep, tmp_path / "grid.parquet")
    assert len(table) == 4 and table["rms_spacing_error_m"].nunique() == 4
    _, vehicle, settings = sweep.mappings(3)
    acc = settings_from_mapping(settings, "x")
    alone = sweep.scenario(3)
    car = Vehicle(parse_vehicle(vehicle))
    frame = simulate([alone], 0.02, "iso15622", car=car,
                     settings=acc)  # fmt: skip
    row = score(frame, alone, load_profiles(acc), "iso15622")
    assert row["rms_spacing_error_m"] == table.loc[3, "rms_spacing_error_m"]
    assert row["rms_jerk"] == table.loc[3, "rms_jerk"]
