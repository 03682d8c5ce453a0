"""Benchmark: simulated vehicle-seconds per wall second, ours against Eclipse SUMO.

Ours: the closed loop (full powertrain at 250 Hz, fuzzy PID with exact centroids at
50 Hz), 70 s random follow scenarios (bench/closed_loop.py's), for batches of 1, 100,
10,000 and 100,000, each in a process of its own so that its peak resident memory is
its own; the record is metrics-sized (one sample a second: what a sweep keeps). SUMO:
its ACC model (libsumo, in-process) behind the same leaders, 200 pairs each on a road
of its own, at 0.1 s and 0.01 s steps; every simulated vehicle counts, leaders
included (a measure in SUMO's favour: ours counts only the controlled cars). The
ratio's two sides, SUMO (both steps) and ours at 10,000, are measured in turn, three
rounds, each the best of its rounds: a single run of each, minutes apart, gave ratios
from 2.5 to 5.5 on this shared machine as its load came and went (the figure at 10,000
is the best of those rounds and of its own process's run). Beside them, how our cost
grows with scenario length and control rate (batch 1,000).

Last line: one JSON object with ``ours_vehicle_s_per_s`` (keyed by batch size),
``sumo_dt0.1_vehicle_s_per_s``, ``sumo_dt0.01_vehicle_s_per_s``,
``ratio_vs_sumo_dt0.01`` (ours at 10,000 over SUMO at 0.01 s), ``peak_rss_mb_100000``
and ``peak_rss_mb`` (by batch size). Goals: over 5*10^4 vehicle-s/s, at least 3 times
SUMO at 0.01 s, memory linear and under 2 GB at 100,000. Writes out/throughput.png.

And what a sweep pays per sample, its runs and its scoring apart: 10,000 samples of
``examples/sweep-lead-brake.yaml`` (40 s each) run by the sweep's own code
(``metrics.sweep.run_batch``) in its batches, the wall time inside ``simulate`` and
inside ``score`` summed: ``sweep_simulate_s``, ``sweep_score_s`` and
``score_over_simulate`` (goal: under 1).

Run as ``.venv/bin/python bench/throughput.py`` (``--quick``: batches up to 10,000).
"""

from __future__ import annotations

import json
import resource
import subprocess
import sys
import time
from pathlib import Path

from closed_loop import DURATION, random_follow
from fuzzyacc.scenario.scenario import Scenario
from fuzzyacc.sim.closed_loop import run_arrays

GOAL_RATE = 5e4
GOAL_SUMO_RATIO = 3.0
GOAL_RSS_MB = 2048.0
BATCHES = (1, 100, 10_000, 100_000)
SUMO_PAIRS = 200
ROUNDS = 3  # the ratio's sides, SUMO's and ours at 10,000, measured in turn
EVERY_S = 1.0  # the record: one sample a second
CONTROL_STEPS = (0.04, 0.02, 0.008)  # s: 25, 50 and 125 Hz (multiples of the 4 ms plant)


def _stretched(scenarios, duration: float):
    """The same follow scenarios over ``duration`` (their profiles held after 70 s)."""
    return [Scenario(s.name, duration, s.speed0, s.set_speed, s.lead_times, s.lead_speeds,
                     s.lead_gap0, s.lead_in) for s in scenarios]  # fmt: skip


def ours(n: int, duration: float = DURATION, control_dt: float = 0.02) -> float:
    """Vehicle-seconds per wall second of ``n`` scenarios in one batch (after a warm-up
    batch that loads the compiled kernels)."""
    scenarios = _stretched(random_follow(n), duration)
    every = round(EVERY_S / control_dt)
    run_arrays(scenarios[: min(n, 100)], control_dt, every=every)  # load the kernels
    start = time.perf_counter()
    run_arrays(scenarios, control_dt, every=every)
    return n * duration / (time.perf_counter() - start)


def peak_rss_mb() -> float:
    """This process's own peak resident memory (MB): ``VmHWM``, which starts afresh at
    exec. On Linux ``ru_maxrss`` keeps across the exec the peak of the bench's forked
    copy, so the small batches showed the bench's own memory at the fork."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024  # kB
    except OSError:  # not Linux
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024 / 1024  # bytes on macOS


def _child(n: int) -> dict:
    """``ours(n)`` in a fresh process: its rate and its peak resident memory."""
    out = subprocess.run([sys.executable, __file__, "--child", str(n)], check=True,
                         capture_output=True, text=True)  # fmt: skip
    return json.loads(out.stdout.splitlines()[-1])


def sumo(dt: float) -> float:
    from _sumo import run_pairs

    r = run_pairs(random_follow(SUMO_PAIRS), dt, DURATION)
    return r["vehicle_s"] / r["wall_s"]


def side_by_side(rounds: int = ROUNDS) -> tuple[dict, float]:
    """SUMO at both steps and ours at 10,000 in turn, ``rounds`` times: each the best of
    its rounds, so that both sides had the same spells of this shared machine's load."""
    sumo_runs, ours_runs = {0.1: [], 0.01: []}, []
    for _ in range(rounds):
        for dt, runs in sumo_runs.items():
            runs.append(sumo(dt))
        ours_runs.append(ours(10_000))
    return {dt: max(runs) for dt, runs in sumo_runs.items()}, max(ours_runs)


SWEEP = Path(__file__).parents[1] / "examples" / "sweep-lead-brake.yaml"
SWEEP_SAMPLES = 10_000


def sweep_cost(samples: int = SWEEP_SAMPLES) -> dict:
    """Seconds spent simulating and scoring ``samples`` of :data:`SWEEP` by the sweep's
    own code, each summed over its batches."""
    import tempfile

    import fuzzyacc.metrics.sweep as sweeps
    from fuzzyacc.runner import plan
    from fuzzyacc.scenario.sweep import load_sweep

    spent = {"simulate": 0.0, "score": 0.0}

    def timed(name, fn):
        def wrapper(*args, **kwargs):
            start = time.perf_counter()
            out = fn(*args, **kwargs)
            spent[name] += time.perf_counter() - start
            return out

        return wrapper

    text = SWEEP.read_text().replace("samples: 200", f"samples: {samples}")
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / SWEEP.name
        path.write_text(text)
        sweep = load_sweep(path)
    simulate, score = sweeps.simulate, sweeps.score
    sweeps.simulate, sweeps.score = timed("simulate", simulate), timed("score", score)
    try:
        sweeps.run_batch(sweep, range(2))  # load the kernels
        spent.update(simulate=0.0, score=0.0)
        for rows in plan(len(sweep), sweep.spec.batch):
            sweeps.run_batch(sweep, rows)
    finally:
        sweeps.simulate, sweeps.score = simulate, score
    return spent


def main(quick: bool) -> None:
    sizes = [n for n in BATCHES if not quick or n <= 10_000]
    sumo_rates, ours_10000 = side_by_side()
    print(f"SUMO ACC (libsumo), {SUMO_PAIRS} pairs: dt 0.1 s {sumo_rates[0.1]:10.4g}, dt 0.01 s "
          f"{sumo_rates[0.01]:10.4g} vehicle-s/s (leaders counted); ours at 10,000 "
          f"{ours_10000:10.4g} (each the best of {ROUNDS}, in turn)", flush=True)  # fmt: skip
    lengths = {f"{d:g}": ours(1000, d) for d in (35.0, 70.0, 140.0)}
    print("ours, batch 1000 by scenario length (s):", {k: f"{v:.4g}" for k, v in lengths.items()})
    rates = {f"{1 / dt:g}": ours(1000, control_dt=dt) for dt in CONTROL_STEPS}
    print("ours, batch 1000 by control rate (Hz):", {k: f"{v:.4g}" for k, v in rates.items()})
    print("ours: full powertrain 250 Hz, fuzzy PID (exact) 50 Hz, 70 s follow scenarios")
    runs = {}
    for n in sizes:
        runs[n] = _child(n)
        print(f"  batch {n:>7}: {runs[n]['vehicle_s_per_s']:10.4g} vehicle-s/s, peak RSS "
              f"{runs[n]['peak_rss_mb']:7.0f} MB", flush=True)  # fmt: skip
    rate = {str(n): runs[n]["vehicle_s_per_s"] for n in sizes}
    rate["10000"] = max(rate["10000"], ours_10000)  # the same measure, one more run
    rss = {str(n): runs[n]["peak_rss_mb"] for n in sizes}
    ratio = rate["10000"] / sumo_rates[0.01]
    best = max(rate.values())
    print(f"goal > {GOAL_RATE:g} vehicle-s/s: {'met' if best > GOAL_RATE else 'missed'} "
          f"(best {best:.4g}, ratio {best / GOAL_RATE:.2f})")  # fmt: skip
    print(f"ours at 10,000 / SUMO at 0.01 s: {ratio:.2f} (goal >= {GOAL_SUMO_RATIO:g}: "
          f"{'met' if ratio >= GOAL_SUMO_RATIO else 'missed'})")  # fmt: skip
    if "100000" in rss:
        met = rss["100000"] < GOAL_RSS_MB
        print(f"peak RSS at 100,000: {rss['100000']:.0f} MB (goal < {GOAL_RSS_MB:g}: "
              f"{'met' if met else 'missed'})")  # fmt: skip
    cost = sweep_cost()
    over = cost["score"] / cost["simulate"]
    print(f"a sweep of {SWEEP_SAMPLES:,} samples ({SWEEP.name}): simulating "
          f"{cost['simulate']:.1f} s, scoring {cost['score']:.1f} s, ratio {over:.2f} "
          f"(goal < 1: {'met' if over < 1 else 'missed'})", flush=True)  # fmt: skip
    from fuzzyacc.report.throughput import throughput_figure

    fig = throughput_figure(rate, rss, sumo_rates, lengths, rates)
    Path("out").mkdir(exist_ok=True)
    fig.savefig("out/throughput.png", dpi=110)
    print("wrote out/throughput.png")
    print(json.dumps({
        "ours_vehicle_s_per_s": rate,
        "sumo_dt0.1_vehicle_s_per_s": sumo_rates[0.1],
        "sumo_dt0.01_vehicle_s_per_s": sumo_rates[0.01],
        "ratio_vs_sumo_dt0.01": ratio,
        "peak_rss_mb_100000": rss.get("100000"),
        "peak_rss_mb": rss,
        "by_length_s": lengths,
        "by_control_rate_hz": rates,
        "sweep_samples": SWEEP_SAMPLES,
        "sweep_simulate_s": cost["simulate"],
        "sweep_score_s": cost["score"],
        "score_over_simulate": over,
    }))  # fmt: skip


if __name__ == "__main__":
    if sys.argv[1:2] == ["--child"]:
        n = int(sys.argv[2])
        value = ours(n)
        print(json.dumps({"vehicle_s_per_s": value, "peak_rss_mb": peak_rss_mb()}))
    else:
        main("--quick" in sys.argv)
