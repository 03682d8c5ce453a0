"""Controllers side by side on the same car and scenarios: every figure of a suite run
(:func:`.suite.run_suite`) per scenario and controller, the cost of each controller's
step measured in the same run, and per metric the winner.

Metric families, each metric with the direction that is better:

- safety: no collision, the larger minimum gap, time gap and time to collision, the
  smaller required deceleration, the fewer takeover requests and the less time under
  the 0.8 s time gap;
- comfort: the smaller peak and RMS acceleration and jerk, the less deceleration over
  2 s (closest to zero), and the ISO 15622 checks passed;
- tracking: the smaller RMS speed error (cruising) and spacing error (against each
  controller's own desired gap), settling time and overshoot.
"""

from __future__ import annotations

import numpy as np

from ..control.registry import controller_spec, names
from ..control.settings import DEFAULT_PROFILE
from .suite import run_suite

# metric: (family, better) with better "min", "max", "false" (False wins), "true"
METRICS = {
    "collision": ("safety", "false"),
    "min_gap_m": ("safety", "max"),
    "min_time_gap_s": ("safety", "max"),
    "min_ttc_s": ("safety", "max"),
    "max_required_decel": ("safety", "min"),
    "takeover_request_count": ("safety", "min"),
    "time_gap_below_s": ("safety", "min"),
    "max_accel": ("comfort", "min"),
    "min_decel_2s": ("comfort", "max"),
    "rms_accel": ("comfort", "min"),
    "max_jerk": ("comfort", "min"),
    "rms_jerk": ("comfort", "min"),
    "iso_pass": ("comfort", "true"),
    "rms_speed_error_kmh": ("tracking", "min"),
    "rms_spacing_error_m": ("tracking", "min"),
    "settling_time_s": ("tracking", "min"),
    "overshoot": ("tracking", "min"),
}
FAMILIES = ("safety", "comfort", "tracking")


def compare_controllers(scenarios, controllers=None, profile: str = DEFAULT_PROFILE,
                        settings=None, progress=None):  # fmt: skip
    """``(runs, table)``: every run's DataFrame with a ``controller`` column, and one
    row per scenario and controller with the suite's figures and ``step_cost_us``.
    ``progress(done, total)`` is called as batches finish, counting over controllers."""
    import pandas as pd

    scenarios = list(scenarios)
    controllers = names() if controllers is None else controllers
    for c in controllers:
        controller_spec(c)  # ValueError for an unknown one
    frames, rows = [], []
    for k, c in enumerate(controllers):

        def done(n, total, k=k):
            if progress is not None:
                progress(k * total + n, len(controllers) * total)

        runs, scored = run_suite(scenarios, profile, c, settings, done, timed=True)
        frames.append(runs.assign(controller=c))
        rows.extend(scored)
    return pd.concat(frames, ignore_index=True), pd.DataFrame(rows)


def _key(value, better):
    """Sort key, smaller wins; a missing value (never settled, no such time) never wins,
    nor does the bad value of a check (a collision, an ISO check failed)."""
    if value is None or (isinstance(value, float) and np.isnan(value)):
        return np.inf
    if better in ("false", "true"):
        return 0.0 if bool(value) == (better == "true") else np.inf
    return float(value) if better == "min" else -float(value)


def winners(table, metric: str) -> dict:
    """Per scenario, the controllers with the best ``metric`` (ties share it; none
    where no controller has a value). A run that collided wins nothing: its gap,
    comfort or tracking are no merit."""
    better = METRICS[metric][1]
    out = {}
    for name, group in table.groupby("scenario", sort=False):
        keys = [np.inf if hit and metric != "collision" else _key(v, better)
                for v, hit in zip(group[metric], group["collision"], strict=True)]  # fmt: skip
        best = min(keys)
        out[name] = (
            []
            if best == np.inf
            else [c for c, k in zip(group["controller"], keys, strict=True) if k == best]
        )
    return out


def wide(table, metric: str):
    """One metric as a DataFrame: a row per scenario, a column per controller."""
    return table.pivot(index="scenario", columns="controller", values=metric).reindex(
        index=table["scenario"].drop_duplicates(), columns=table["controller"].drop_duplicates()
    )


def totals(table):
    """The suite's totals per controller (a row each): scenarios passing safety and
    ISO, collisions, takeover requests, metrics won (by family), mean step cost."""
    import pandas as pd

    controllers = list(table["controller"].drop_duplicates())
    won = {c: dict.fromkeys(FAMILIES, 0) for c in controllers}
    for metric, (family, _) in METRICS.items():
        for best in winners(table, metric).values():
            for c in best:
                won[c][family] += 1
    rows = []
    for c in controllers:
        g = table[table["controller"] == c]
        rows.append({
            "controller": c,
            "scenarios": len(g),
            "safety_pass": int(g["safety_pass"].sum()),
            "iso_pass": int(g["iso_pass"].sum()),
            "collisions": int(g["collision"].sum()),
            "takeover_requests": int(g["takeover_request_count"].sum()),
            **{f"won_{f}": won[c][f] for f in FAMILIES},
            "step_cost_us": float(g["step_cost_us"].mean()),
        })  # fmt: skip
    return pd.DataFrame(rows)
