"""Benchmark: the cost of a control step through FMI beside our own loop.

On the paper's following test (``paper-fc-follow``, 50 s at 50 Hz), the wall time per
control step (µs) of:

- ``native_step_us``: our compiled closed loop (``simulate``), the whole call;
- ``plant_fmu_step_us``: our ACC stepped from Python against our car exported as a
  plant FMU and imported through fmpy (the scenario's ``host.vehicle: {fmu: ...}``);
- ``cosim_step_us``: the ACC FMU and the car FMU under the co-simulation master.

Each is the best of three runs after a warm-up, measured in a process of its own (a
pythonfmu FMU runs in one process at a time, docs/fmi.md); the three take turns.
Run as ``.venv/bin/python bench/fmi.py``; the last line is one JSON object.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
from pathlib import Path

SCENARIO = "paper-fc-follow"
ROUNDS = 3

_PART = """
import json, sys, time
from dataclasses import replace
from fuzzyacc.fmi import FmuPlantSpec, cosimulate
from fuzzyacc.scenario.library import resolve
from fuzzyacc.sim.closed_loop import simulate
(sc, _), = resolve({scenario!r})
outs = ("speed", "acceleration", "position", "gear", "engine_speed", "converter_locked")
plant = FmuPlantSpec("car.fmu", (("a_des", "a_des"), ("grade", "grade"),
                     ("adhesion", "adhesion")), tuple((o, o) for o in outs),
                     (("track_a_des", 1.0),), "initial_speed")
run = {{"native": lambda: simulate([sc]),
        "plant_fmu": lambda: simulate([replace(sc, plant_fmu=plant)]),
        "cosim": lambda: cosimulate(sc, "acc.fmu", "car.fmu")}}[{part!r}]
run()  # warm-up: compiled kernels, the FMU's first instance
best = float("inf")
for _ in range({rounds}):
    t = time.perf_counter()
    frame = run()
    best = min(best, time.perf_counter() - t)
print(json.dumps({{"step_us": 1e6 * best / len(frame)}}))
"""


def _part(part: str, folder: Path) -> float:
    code = _PART.format(scenario=SCENARIO, part=part, rounds=1)
    done = subprocess.run([sys.executable, "-c", code], cwd=folder, capture_output=True,
                          text=True, check=True)  # fmt: skip
    return json.loads(done.stdout.strip().splitlines()[-1])["step_us"]


def main() -> None:
    from fuzzyacc.fmi import export_controller, export_vehicle

    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        export_controller(folder / "acc.fmu", policy="paper")  # the scenario's
        export_vehicle(folder / "car.fmu")
        best = {p: float("inf") for p in ("native", "plant_fmu", "cosim")}
        for _ in range(ROUNDS):  # side by side: the machine's drift falls on all three
            for p in best:
                best[p] = min(best[p], _part(p, folder))
    for p, us in best.items():
        print(f"{p:>10}: {us:8.1f} µs a control step ({us / best['native']:.0f} x native)")
    print(json.dumps({"native_step_us": round(best["native"], 2),
                      "plant_fmu_step_us": round(best["plant_fmu"], 2),
                      "cosim_step_us": round(best["cosim"], 2),
                      "plant_fmu_ratio": round(best["plant_fmu"] / best["native"], 1),
                      "cosim_ratio": round(best["cosim"] / best["native"], 1)}))  # fmt: skip


if __name__ == "__main__":
    main()
