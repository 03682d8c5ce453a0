"""Recorded traffic replayed: our car (or platoon) behind a recorded leader, and the same
figures computed by the same code for ours and for the recorded follower(s)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..scenario.recorded import replay_scenario
from ..sim.closed_loop import simulate
from ..sim.platoon import simulate_platoons, trace_starts
from .run import run_metrics
from .string import string_metrics


@dataclass
class Replay:
    """One trace replayed: the scenario our car ran, its rows of
    :func:`fuzzyacc.sim.simulate`, and the metrics of ours and of the recorded follower
    (None where the trace has none)."""

    trace: object
    scenario: object
    frame: object
    ours: dict
    recorded: dict | None


def recorded_metrics(trace, set_speed: float, k: int = 1) -> dict | None:
    """:func:`.run.run_metrics` of recorded follower ``k``, against ``set_speed``."""
    if trace.followers < k:
        return None
    import pandas as pd

    return run_metrics(pd.DataFrame(trace.recorded(k)), set_speed)


def replay(traces, set_speed=None, policy: str = "constant-time-gap", **options) -> list:
    """Replay ``traces`` together (one row each); ``options``: ``simulate``'s."""
    scenarios = [replay_scenario(tr, set_speed, policy) for tr in traces]
    frame = simulate(scenarios, **options)
    out = []
    for tr, s in zip(traces, scenarios, strict=True):
        rows = frame[frame["scenario"] == s.name]
        out.append(
            Replay(tr, s, rows, run_metrics(rows, s.set_speed), recorded_metrics(tr, s.set_speed))
        )
    return out


def our_string(frame, cars: int):
    """``(t, speeds, gaps, safe)`` of our platoon's rows (the head first; ``safe``: each
    car's safe distance, the policy it runs), for :func:`.string.string_metrics`."""
    rows = [frame[frame["car"] == k] for k in range(1, cars + 1)]
    t = rows[0]["t"].to_numpy()
    speeds = [rows[0]["lead_speed"].to_numpy()] + [r["speed"].to_numpy() for r in rows]
    gaps, safe = (np.array([r[c].to_numpy() for r in rows]) for c in ("gap", "d_safe"))
    return t, np.array(speeds), gaps, safe


def platoon(
    trace, cars: int = 4, set_speed=None, policy: str = "constant-time-gap", **options
) -> dict:
    """``cars`` of ours behind the head of ``trace``, beside the recorded platoon:
    ``frame`` (our rows), ``ours`` and ``recorded`` (:func:`.string.string_metrics`; the
    recorded one over its first ``cars`` followers, None with fewer than two), and
    per-car ``ours_runs`` / ``recorded_runs`` (:func:`.run.run_metrics`)."""
    scenario = replay_scenario(trace, set_speed, policy)
    frame = simulate_platoons([scenario], [trace_starts(trace, cars)], **options)
    ours = string_metrics(*our_string(frame, cars))
    n = min(cars, trace.followers)
    recorded = string_metrics(trace.t, trace.speeds[: n + 1], trace.gaps[:n]) if n >= 2 else None
    return {
        "frame": frame,
        "scenario": scenario,
        "ours": ours,
        "recorded": recorded,
        "ours_runs": [
            run_metrics(frame[frame["car"] == k], scenario.set_speed) for k in range(1, cars + 1)
        ],
        "recorded_runs": [recorded_metrics(trace, scenario.set_speed, k) for k in range(1, n + 1)],
    }
