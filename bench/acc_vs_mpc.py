"""Benchmark: the shipped ACC against the MPC on the same car, where an ACC is judged.

The standard suite and the scenario families (``examples/families/``: gentle stops, far
stops, close cut-ins, leads that brake and go, stop-and-go queues), each scenario run
by the fuzzy PID and by the MPC (openpilot-style), same car,
lower controller, plant and radar. Per scenario: RMS jerk (the car's) and least time to
collision; over all: the share of scenarios where ours is no jerkier, the median of our
least TTC over the MPC's, collisions within authority and ISO 15622 passes; and the
step cost of each controller (``bench/controllers.py``'s timing: the controller's step
only, per car and control step, the suite's 8 shortest scenarios) as the MPC's over
ours.

- ``jerk_no_higher_share``: scenarios where our RMS jerk <= the MPC's (goal >= 2/3).
- ``median_ttc_ratio``: median over scenarios with a finite TTC for both of ours/MPC's
  (goal >= 0.9).
- ``collisions_within_authority``, ``iso_pass`` (ours), ``scenarios``.
- ``mpc_over_fuzzy_pid_step_cost`` (goal >= 100).

Run as ``.venv/bin/python bench/acc_vs_mpc.py``; the last line is one JSON object.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from controllers import cost_us
from fuzzyacc.control.settings import shipped_settings
from fuzzyacc.metrics.stops import stop_figures
from fuzzyacc.metrics.suite import run_suite
from fuzzyacc.scenario.library import resolve
from fuzzyacc.scenario.sweep import load_sweep

FAMILIES = Path(__file__).parents[1] / "examples" / "families"
FAMILY_NAMES = ("gentle-stops", "far-stops", "cut-ins", "brake-and-go", "stop-and-go")
PROFILE = "iso15622"
AUTHORITY = 3.5  # m/s²
GOALS = {"jerk_no_higher_share": 2 / 3, "median_ttc_ratio": 0.9,
         "mpc_over_fuzzy_pid_step_cost": 100.0}  # fmt: skip


def scenarios() -> list:
    out = [s for s, _ in resolve("standard")]
    for name in FAMILY_NAMES:
        sweep = load_sweep(FAMILIES / f"{name}.yaml")
        out += [sweep.scenario(i) for i in range(len(sweep))]
    return out


def _num(x) -> float:
    """A figure as a float (NaN where it does not apply: no vehicle ever closing in)."""
    return float("nan") if x is None else float(x)


def main() -> None:
    cases = scenarios()
    runs, ours = run_suite(cases, PROFILE, "fuzzy-pid")
    _, mpc = run_suite(cases, PROFILE, "mpc")
    jerk = np.array(
        [[_num(o["rms_jerk"]), _num(m["rms_jerk"])] for o, m in zip(ours, mpc, strict=True)]
    )
    ttc = np.array(
        [[_num(o["min_ttc_s"]), _num(m["min_ttc_s"])] for o, m in zip(ours, mpc, strict=True)]
    )
    both = np.isfinite(ttc).all(axis=1) & (ttc > 0).all(axis=1)
    # within authority: not built beyond it, and (the families' draws) needing no more
    # than ISO 15622's 3.5 m/s² from the moment the radar first sees the vehicle
    d0 = shipped_settings().safe_distance
    within = [
        not s.beyond_authority
        and stop_figures(runs[runs["scenario"] == s.name], d0[s.policy].standstill_gap)[
            "first_seen_need"
        ]
        <= AUTHORITY
        for s in cases
    ]
    shortest = sorted((s for s, _ in resolve("standard")), key=lambda s: s.duration)[:8]
    step = {c: cost_us(shortest, c) for c in ("fuzzy-pid", "mpc")}
    out = {
        "scenarios": len(cases),
        "jerk_no_higher_share": float(np.mean(jerk[:, 0] <= jerk[:, 1])),
        "ttc_scenarios": int(both.sum()),
        "median_ttc_ratio": float(np.median(ttc[both, 0] / ttc[both, 1])),
        "collisions_within_authority": int(sum(bool(o["collision"]) and w
                                               for o, w in zip(ours, within, strict=True))),
        "iso_pass": int(sum(bool(o["iso_pass"]) for o in ours)),
        "mpc_over_fuzzy_pid_step_cost": step["mpc"] / step["fuzzy-pid"],
    }  # fmt: skip
    print(f"{len(cases)} scenarios (standard suite and the families), {PROFILE}")
    print(f"{'':34s} {'fuzzy PID':>10s} {'MPC':>10s}")
    for label, x, fmt in (
        ("median RMS jerk (m/s³)", jerk, ".3f"),
        ("median least TTC (s)", ttc[both], ".2f"),
    ):
        print(f"{label:34s} {np.median(x[:, 0]):10{fmt}} {np.median(x[:, 1]):10{fmt}}")
    print(f"{'step cost (µs/car/step)':34s} {step['fuzzy-pid']:10.2f} {step['mpc']:10.1f}")
    for key, goal in GOALS.items():
        print(f"{key:34s} {out[key]:10.3f}  goal >= {goal:.3g}: "
              f"{'met' if out[key] >= goal else 'missed'}")  # fmt: skip
    print(json.dumps({k: round(v, 4) if isinstance(v, float) else v for k, v in out.items()}))


if __name__ == "__main__":
    main()
