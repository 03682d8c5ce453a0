"""Benchmark: the tuner's rate beside the closed loop's, at the same batch size.

The tuner: ``examples/tune-fuzzy-pid.yaml`` cut to a few generations (population 32,
61 training scenarios of 20-60 s), timed from the first candidate asked to the last
told: the settings of every candidate built, the batches put back to their start, the
loop, the scoring (the figures of every run), the optimiser and the checkpoint. The
loop: the same scenarios times 32 in the same batches, one settings for all, the same
record (every control step), the loop alone. Both count simulated vehicle-seconds (each
scenario's duration, not the longer run of its batch) per wall second, measured in
turn, three rounds, each side the best of its rounds.

Last line: one JSON object with ``tune_vehicle_s_per_s``, ``loop_vehicle_s_per_s``,
``ratio`` (tune over loop; goal at least 0.85) and ``example_tune_s``, the whole
example tune (50 generations, start and validation included) when run with ``--full``
(goal under 180 s on this 2-core machine; null without ``--full``).

Run as ``.venv/bin/python bench/tune.py`` (``--full`` also times the whole example).
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

from fuzzyacc.sim.closed_loop import car_of, run_arrays
from fuzzyacc.tune import load_tune
from fuzzyacc.tune.study import Tuner

EXAMPLE = Path(__file__).parent.parent / "examples" / "tune-fuzzy-pid.yaml"
GENERATIONS = 4
ROUNDS = 3
GOAL_RATIO = 0.85
GOAL_EXAMPLE_S = 180.0


def _tuner(generations: int, out: Path) -> Tuner:
    tune = load_tune(EXAMPLE)
    opt = tune.spec.optimizer.model_copy(update={"generations": generations})
    tune.spec = tune.spec.model_copy(update={"optimizer": opt})
    return Tuner(tune, out)


def tune_rate(tuner: Tuner) -> float:
    study = tuner.run()
    return study.vehicle_seconds / study.generation_seconds


def loop_rate(tuner: Tuner, generations: int) -> float:
    ev, c = tuner.evaluator, tuner.spec.optimizer.population
    spent = 0.0
    for _ in range(generations):
        for (vehicle, profile, dt), rows in ev.batches:
            scenarios = [ev.scenarios[i] for i in rows] * c
            t0 = time.perf_counter()
            run_arrays(scenarios, dt, profile, tuner.spec.controller, car_of(vehicle))
            spent += time.perf_counter() - t0
    return generations * c * ev.vehicle_seconds / spent


def main(full: bool) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        tuner = _tuner(GENERATIONS, Path(tmp) / "rate")
        loop_rate(tuner, 1)  # the kernels loaded
        tuned, looped = [], []
        for _ in range(ROUNDS):
            tuned.append(tune_rate(_tuner(GENERATIONS, Path(tmp) / f"r{len(tuned)}")))
            looped.append(loop_rate(tuner, GENERATIONS))
        example = None
        if full:
            t0 = time.perf_counter()
            _tuner(load_tune(EXAMPLE).spec.optimizer.generations, Path(tmp) / "full").run()
            example = time.perf_counter() - t0
    tune_best, loop_best = max(tuned), max(looped)
    ratio = tune_best / loop_best
    ev = tuner.evaluator
    print(f"{len(ev.scenarios)} scenarios x population {tuner.spec.optimizer.population}, "
          f"{GENERATIONS} generations a round, best of {ROUNDS} rounds in turn")  # fmt: skip
    for name, best, runs in (("tuner", tune_best, tuned), ("loop ", loop_best, looped)):
        rounds = ", ".join(f"{x:.4g}" for x in runs)
        print(f"  {name}: {best:10.4g} vehicle-s/s (rounds: {rounds})")
    print(f"  ratio {ratio:.3f} (goal at least {GOAL_RATIO})")
    if example is not None:
        print(f"  the whole example tune: {example:.1f} s (goal under {GOAL_EXAMPLE_S:.0f} s)")
    print(json.dumps({"tune_vehicle_s_per_s": tune_best, "loop_vehicle_s_per_s": loop_best,
                      "ratio": ratio, "example_tune_s": example}))  # fmt: skip


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--full", action="store_true", help="also time the whole example tune")
    main(ap.parse_args().full)
