"""Benchmark: the closed loop (fuzzy-PID ACC over the full powertrain) on the batch axis.

- ``paper_fc_follow_s``: wall time of ``simulate([paper-fc-follow])`` after warm-up, the
  whole user-level call (settling the car, the run, the DataFrame). Goal < 50 ms.
- ``batch10000_vehicle_s_per_s``: simulated vehicle-seconds per wall second for 10,000
  randomised 70 s follow scenarios (metrics-sized record: one sample a second), the
  best of three runs. Goal > 5*10^4 on this 2-core machine.
- Beside them, measured in the same run: the same batch with gain tables (241 x 241,
  ``gain_table`` in the settings) instead of exact evaluation, with the fixed-gain PID
  (no fuzzy engines), which show where the time goes; and the same batch on straight
  roads of three lanes with four vehicles each, the lead and three in the lanes beside,
  the radar seeing all four with azimuth noise and its tracker choosing the target
  (``batch10000_lanes_vehicle_s_per_s``; ``lanes_over_straight`` its ratio to the
  straight-road figure: what the radar and target selection cost); on the same roads
  with a bend every 400 m (radii 400-1500 m) and the lead alone, the radar as on the
  straight road (``batch10000_bend_road_vehicle_s_per_s``; ``bend_road_over_straight``:
  what the road's geometry and the curve speed cost); and on those roads with the four
  vehicles (``batch10000_bends_vehicle_s_per_s``, ``bends_over_straight``;
  ``bends_over_bend_road``: what the radar and target selection cost on bends). The
  goal: the radar and target selection cost at most a quarter, ``lanes_over_straight``
  and ``bends_over_bend_road`` at least 0.75. The radar draws no range or range-rate
  noise in any, as in the straight-road batch (that noise is measured in
  docs/performance.md). The six take turns, round by round.

Run as ``.venv/bin/python bench/closed_loop.py``; the last line is one JSON object.
"""

from __future__ import annotations

import dataclasses
import json
import math

import numba
import numpy as np

from _timing import timed, timed_rounds
from fuzzyacc.control.settings import shipped_settings
from fuzzyacc.scenario.paper import PAPER
from fuzzyacc.scenario.road import Curve, Lanes, curvature_knots
from fuzzyacc.scenario.scenario import OtherVehicle, Radar, Scenario
from fuzzyacc.sim.closed_loop import run_arrays, simulate

DURATION = 70.0
GOAL_SINGLE_S = 0.050
GOAL_BATCH = 5e4
GOAL_LANES = 0.75  # the radar and target selection cost at most a quarter
BATCH = 10_000
TABLE_POINTS = 241
ROUNDS = 3  # the batches' best of three, the three variants taking turns


def random_follow(n: int, seed: int = 0) -> list[Scenario]:
    """Follow tests: a lead changing speed at random every 10 s (ramps at up to
    +-1.5 m/s²) from 10-30 m/s; the host starts at the lead's speed at its safe distance."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        v = [rng.uniform(10, 30)]
        times = [0.0]
        for k in range(1, 7):
            ramp = rng.uniform(3, 8)
            target = float(np.clip(v[-1] + rng.uniform(-10, 10), 3, 35))
            times += [10.0 * k, 10.0 * k + max(ramp, abs(target - v[-1]) / 1.5)]
            v += [v[-1], target]
        out.append(Scenario(f"follow-{i}", DURATION, v[0], 36.0, times, v, -1.0, 0.0))
    return out


def on_lanes(scenarios, bends: bool = True, seed: int = 1, others: bool = True) -> list[Scenario]:
    """``scenarios`` on a road of three lanes (the host in the middle), with ``bends`` a
    bend every 400 m, left and right in turn, radii 400-1500 m, and with ``others`` three
    more vehicles in the lanes beside at 20-120 m, holding 10-30 m/s, and radar noise in
    azimuth (without, the lead alone and the radar as on the straight road)."""
    rng = np.random.default_rng(seed)
    radar = Radar(azimuth_noise=math.radians(0.3))
    out = []
    for s in scenarios:
        curves = [Curve(150.0 + 400.0 * k, 200.0, float(rng.uniform(400, 1500)), 50.0, k % 2 == 0)
                  for k in range(8)]  # fmt: skip
        xs, ks = curvature_knots(curves if bends else [])
        beside = [OtherVehicle([0.0], [float(rng.uniform(10, 30))], float(rng.uniform(20, 120)),
                               lateral_d=(side * 3.5,), name=f"beside-{k}")
                  for k, side in enumerate((1.0, -1.0, 1.0))]  # fmt: skip
        if not others:
            out.append(dataclasses.replace(s, lanes=Lanes(3, 3.5, 2), curvature_x=xs,
                                           curvature=ks))  # fmt: skip
            continue
        out.append(dataclasses.replace(s, lanes=Lanes(3, 3.5, 2), curvature_x=xs, curvature=ks,
                                       others=beside, radar=radar))  # fmt: skip
    return out


def _goal(ratio: float) -> str:
    return f"goal >= {GOAL_LANES}: {'met' if ratio >= GOAL_LANES else 'missed'}"


def _rate(result: dict, key: str) -> str:
    return f"{result[f'batch10000_{key}_vehicle_s_per_s']:10.4g} vehicle-s/s"


def main() -> None:
    follow = PAPER["paper-fc-follow"]
    simulate([follow])  # compile / load the kernels
    single = timed(lambda: simulate([follow]), 5)
    scenarios = random_follow(BATCH)
    lanes = on_lanes(scenarios, bends=False)
    bends = on_lanes(scenarios)
    bend_road = on_lanes(scenarios, others=False)
    every = 50  # one sample a second
    tables = shipped_settings().model_copy(update={"gain_table": TABLE_POINTS})
    variants = {
        "exact": lambda n: run_arrays(scenarios[:n], every=every),
        "table": lambda n: run_arrays(scenarios[:n], every=every, settings=tables),
        "pid": lambda n: run_arrays(scenarios[:n], every=every, controller="pid"),
        "lanes": lambda n: run_arrays(lanes[:n], every=every),
        "bends": lambda n: run_arrays(bends[:n], every=every),
        "bend_road": lambda n: run_arrays(bend_road[:n], every=every),
    }
    for run in variants.values():
        run(200)  # compile / load, build the tables
    best = timed_rounds({k: (lambda r=r: r(BATCH)) for k, r in variants.items()}, ROUNDS)
    batch, batch_table, batch_pid = best["exact"], best["table"], best["pid"]
    rate = BATCH * DURATION / batch
    result = {
        "paper_fc_follow_s": single,
        "batch10000_vehicle_s_per_s": rate,
        "batch10000_gain_table_vehicle_s_per_s": BATCH * DURATION / batch_table,
        "batch10000_pid_vehicle_s_per_s": BATCH * DURATION / batch_pid,
        "batch10000_lanes_vehicle_s_per_s": BATCH * DURATION / best["lanes"],
        "lanes_over_straight": batch / best["lanes"],
        "batch10000_bends_vehicle_s_per_s": BATCH * DURATION / best["bends"],
        "bends_over_straight": batch / best["bends"],
        "batch10000_bend_road_vehicle_s_per_s": BATCH * DURATION / best["bend_road"],
        "bend_road_over_straight": batch / best["bend_road"],
        "bends_over_bend_road": best["bend_road"] / best["bends"],
        "threads": numba.get_num_threads(),
    }
    print(f"{numba.get_num_threads()} threads; control 50 Hz, plant 250 Hz, exact centroids")
    print(
        f"paper-fc-follow alone:  {single * 1e3:8.1f} ms  (goal < 50 ms: "
        f"{'met' if single < GOAL_SINGLE_S else 'missed'}, ratio {single / GOAL_SINGLE_S:.2f})"
    )
    print(
        f"batch of {BATCH}, fuzzy PID:  {rate:10.4g} vehicle-s/s  (goal 5e4: ratio "
        f"{rate / GOAL_BATCH:.2f})"
    )
    print(
        f"same batch, gain tables {TABLE_POINTS}^2: "
        f"{result['batch10000_gain_table_vehicle_s_per_s']:10.4g} vehicle-s/s"
    )
    print(f"same batch, fixed PID:    {result['batch10000_pid_vehicle_s_per_s']:10.4g} vehicle-s/s")
    lanes_ratio, bends_ratio = result["lanes_over_straight"], result["bends_over_bend_road"]
    print(
        f"three lanes, 4 vehicles: {_rate(result, 'lanes')}  ({lanes_ratio:.2f} of the straight "
        f"road's: the radar and target selection; {_goal(lanes_ratio)})"
    )
    print(
        f"bends, the lead alone:   {_rate(result, 'bend_road')}  "
        f"({result['bend_road_over_straight']:.2f} of the straight road's: the road's geometry)"
    )
    print(
        f"bends, 4 vehicles:       {_rate(result, 'bends')}  "
        f"({result['bends_over_straight']:.2f} of the straight road's; {bends_ratio:.2f} of "
        f"the lead alone's on bends: the radar and "
        f"target selection; {_goal(bends_ratio)})"
    )
    print(json.dumps(result))


if __name__ == "__main__":
    main()
