"""Benchmark: the cost of one control step of each controller, side by side.

Every controller steps the same batches of the standard suite in the loop stepped from
Python (``fuzzyacc.sim.stepped``), as ``fuzzyacc compare`` runs them; what is timed is
the controller's ``step`` call only, per car and control step (µs). Batches: the
suite's 8 shortest scenarios (the compare's first batch), and a single car
(``paper-fc-follow``), each best of 3.

Beside the shipped fuzzy PID (exact centroids) the same controller with gain tables
(241 x 241, ``gain_table`` in the settings) shows what a lookup implementation costs.

- ``fuzzy_pid_step_us``, ``pid_step_us``, ``sumo_acc_step_us``, ``idm_step_us``,
  ``mpc_step_us``: per car and step, batch of 8.
- ``fuzzy_pid_table_step_us``: the fuzzy PID with gain tables, batch of 8.
- ``mpc_over_fuzzy_pid``, ``mpc_over_fuzzy_pid_table``: the ratios (the issue's goal:
  at least 100 for the fuzzy PID).
- ``single_car``: the same figures for one car (``paper-fc-follow``).

Run as ``.venv/bin/python bench/controllers.py``; the last line is one JSON object.
"""

from __future__ import annotations

import json

from fuzzyacc.control.registry import names
from fuzzyacc.control.settings import shipped_settings
from fuzzyacc.scenario.library import resolve
from fuzzyacc.sim.stepped import run_stepped

GOAL_RATIO = 100.0
TABLE_POINTS = 241
PROFILE = "iso15622"


def cost_us(scenarios, name: str, settings=None, repeats: int = 3) -> float:
    """Best of ``repeats`` runs: the controller's mean step per car (µs)."""
    best = float("inf")
    for _ in range(repeats):
        *_, cost = run_stepped(scenarios, name, 0.02, PROFILE, settings=settings)
        best = min(best, cost * 1e6)
    return best


def figures(scenarios) -> dict:
    tables = shipped_settings().model_copy(update={"gain_table": TABLE_POINTS})
    out = {f"{c.replace('-', '_')}_step_us": cost_us(scenarios, c) for c in names()}
    out["fuzzy_pid_table_step_us"] = cost_us(scenarios, "fuzzy-pid", tables)
    out["mpc_over_fuzzy_pid"] = out["mpc_step_us"] / out["fuzzy_pid_step_us"]
    out["mpc_over_fuzzy_pid_table"] = out["mpc_step_us"] / out["fuzzy_pid_table_step_us"]
    return out


def main() -> None:
    suite = sorted((s for s, _ in resolve("standard")), key=lambda s: s.duration)[:8]
    single = [s for s, _ in resolve("paper-fc-follow")]
    batch = figures(suite)
    one = figures(single)
    print(f"{'controller':28s} {'batch of 8 (µs/car/step)':>26s} {'one car':>10s}")
    for key in [k for k in batch if k.endswith("_step_us")]:
        print(f"{key[:-8]:28s} {batch[key]:26.2f} {one[key]:10.2f}")
    for key in ("mpc_over_fuzzy_pid", "mpc_over_fuzzy_pid_table"):
        met = ["met" if r >= GOAL_RATIO else "missed" for r in (batch[key], one[key])]
        print(f"{key:28s} {batch[key]:26.1f} {one[key]:10.1f}  goal >= {GOAL_RATIO:.0f}: "
              f"{met[0]} (batch), {met[1]} (one car)")  # fmt: skip
    print(json.dumps({**{k: round(v, 3) for k, v in batch.items()},
                      "single_car": {k: round(v, 3) for k, v in one.items()}}))  # fmt: skip


if __name__ == "__main__":
    main()
