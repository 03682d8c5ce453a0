"""The paper's claim, tested: fuzzy PID against the fixed-gain PID with its base gains.

Per scenario and controller: settling time and overshoot (of the speed where there is no
lead, of the gap against the safe distance where there is; :mod:`.tracking`) and the
peak acceleration magnitude (0.5 s mean, :func:`.run.smoothed_acceleration`). The fuzzy
PID *wins* a scenario where it settles sooner or overshoots less, and its peak
acceleration is not higher; one that never settles where the fixed PID does loses,
whatever its overshoot (a gap that never closes to the safe distance overshoots nothing).
"""

from __future__ import annotations

import numpy as np

from ..sim.closed_loop import simulate
from .run import smoothed_acceleration
from .tracking import spacing_tracking, speed_tracking

PAIR = ("fuzzy-pid", "pid")  # the claim: the fuzzy PID, its gains fixed


def _scores(frame, scenario) -> dict:
    t = frame["t"].to_numpy(dtype=float)
    v = frame["speed"].to_numpy(dtype=float)
    if scenario.has_lead:
        got, unit = spacing_tracking(t, frame["gap"], frame["d_safe"]), "m"
    else:
        got, unit = speed_tracking(t, v, scenario.set_speed), "km/h"
    peak = float(np.abs(smoothed_acceleration(t, v)).max())
    return {**got, "overshoot_unit": unit, "peak_accel": peak}


def _never(x) -> bool:
    return x is None or bool(np.isnan(x))


def _better(a, b) -> bool:
    """``a`` strictly better (smaller) than ``b``; None or NaN (never settles) is worst."""
    if _never(a):
        return False
    return _never(b) or a < b


def wins(fuzzy: dict, pid: dict) -> bool:
    """Whether the fuzzy PID's scores (``settling_time_s``, ``overshoot``,
    ``peak_accel``) beat the fixed PID's (module doc)."""
    if _never(fuzzy["settling_time_s"]) and not _never(pid["settling_time_s"]):
        return False
    sooner = _better(fuzzy["settling_time_s"], pid["settling_time_s"])
    less = fuzzy["overshoot"] < pid["overshoot"]
    return bool((sooner or less) and fuzzy["peak_accel"] <= pid["peak_accel"])


def fuzzy_vs_pid(scenarios, profile: str = "paper", settings=None):
    """(table, verdict): one row per scenario and controller, and per scenario whether
    the fuzzy PID wins."""
    import pandas as pd

    scenarios = list(scenarios)
    rows = []
    for controller in PAIR:
        runs = simulate(scenarios, profile=profile, controller=controller, settings=settings)
        for s in scenarios:
            rows.append(
                {
                    "scenario": s.name,
                    "controller": controller,
                    **_scores(runs[runs["scenario"] == s.name], s),
                }
            )
    table = pd.DataFrame(rows)
    verdict = {}
    for name, group in table.groupby("scenario", sort=False):
        f, p = (group[group.controller == c].iloc[0] for c in PAIR)
        verdict[name] = wins(f, p)
    return table, verdict
