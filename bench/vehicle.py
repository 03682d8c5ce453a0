"""Benchmark: the plant and its lower controller, full powertrain at the default step.

Simulated vehicle-seconds per wall second for full-throttle runs of 70 s: one car, and a
batch of 10,000 cars (all cores), plus one car following a desired acceleration through
the lower controller. No peer simulates this powertrain in Python; the figures stand beside
the project's goals (a 70 s run in under 50 ms, over 5*10^4 vehicle-s/s for 10,000 cars).
Run as ``.venv/bin/python bench/vehicle.py``; the last line is one JSON object.
"""

from __future__ import annotations

import json

import numba

from _timing import timed
from fuzzyacc.vehicle import DEFAULT_DT, Vehicle

DURATION = 70.0
GOAL_SINGLE_S = 0.050
GOAL_BATCH = 5e4


def main() -> None:
    car = Vehicle()
    n_steps = round(DURATION / DT)

    def run(batch: int, closed: bool = False):
        state = car.initial_state(batch, 0.0)
        if closed:
            return car.follow(state, 1.0, DURATION, every=n_steps)
        return car.run(state, DURATION, throttle=1.0, every=n_steps)

    run(1)
    run(1, closed=True)  # compile / load the kernels
    single = timed(lambda: run(1), 5)
    single_closed = timed(lambda: run(1, closed=True), 5)
    batch = timed(lambda: run(10_000), 2)
    result = {
        "single_70s_s": single,
        "single_70s_with_lower_controller_s": single_closed,
        "batch1_vehicle_s_per_s": DURATION / single,
        "batch10000_vehicle_s_per_s": 10_000 * DURATION / batch,
        "dt_s": DT,
        "threads": numba.get_num_threads(),
    }
    print(f"plant step {DT * 1e3:.2f} ms, {numba.get_num_threads()} threads")
    print(
        f"one car, 70 s full throttle:       {single * 1e3:8.2f} ms   (goal < 50 ms: "
        f"{GOAL_SINGLE_S / single:.0f}x inside it)"
    )
    print(f"one car, 70 s with lower control:  {single_closed * 1e3:8.2f} ms")
    print(f"batch of 1:      {result['batch1_vehicle_s_per_s']:12.4g} vehicle-s/s")
    print(
        f"batch of 10000:  {result['batch10000_vehicle_s_per_s']:12.4g} vehicle-s/s   "
        f"(goal 5e4: ratio {result['batch10000_vehicle_s_per_s'] / GOAL_BATCH:.2f})"
    )
    print(json.dumps(result))


DT = DEFAULT_DT

if __name__ == "__main__":
    main()
