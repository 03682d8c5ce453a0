"""Our figures beside published ones (a scenario file's ``reference`` section).

Tolerances (those the paper reproduction is held to): speeds within 1.5 km/h, every
other figure (times, accelerations, gaps) within 15 % of the published value.
"""

from __future__ import annotations

import numpy as np

from ..units import ms_to_kmh
from .run import TARGET_BAND_KMH, first_within, run_metrics

SPEED_TOLERANCE_KMH = 1.5
RELATIVE_TOLERANCE = 0.15

_UNITS = {"_kmh": "km/h", "_s": "s", "_m": "m", "accel": "m/s²"}


def unit_of(key: str) -> str:
    return next((u for end, u in _UNITS.items() if key.endswith(end)), "")


def lead_lag(frame) -> float | None:
    """Seconds from the lead first reaching its top speed to the host coming within
    1 km/h of it (None without a lead, or if the host never does)."""
    t = frame["t"].to_numpy(dtype=float)
    lead = frame["lead_speed"].to_numpy(dtype=float)
    if not np.isfinite(lead).any():
        return None
    top = np.nanmax(lead)
    lead_at = t[np.nonzero(np.abs(ms_to_kmh(lead - top)) <= 0.01)[0][0]]
    host_at = first_within(t, frame["speed"].to_numpy(dtype=float), top, TARGET_BAND_KMH)
    return None if host_at is None else float(host_at - lead_at)


def figures(frame, set_speed: float) -> dict:
    """Every figure a reference may name: the run metrics and ``lead_lag_s``."""
    return {**run_metrics(frame, set_speed), "lead_lag_s": lead_lag(frame)}


def within(key: str, published: float, value) -> bool:
    if value is None:
        return False
    if key.endswith("_kmh"):
        return abs(value - published) <= SPEED_TOLERANCE_KMH
    return abs(value - published) <= RELATIVE_TOLERANCE * abs(published)


def reference_table(runs, cases, computed=None):
    """One row per published figure: scenario, figure, unit, published, ours, within.

    ``runs``: the DataFrame of :func:`fuzzyacc.sim.simulate`; ``cases``: the
    ``(Scenario, Reference or None)`` pairs that were run; ``computed``: their
    :func:`figures` by scenario name, where already at hand.
    """
    import pandas as pd

    rows = []
    for scenario, ref in cases:
        if ref is None:
            continue
        got = (computed or {}).get(scenario.name) or figures(
            runs[runs["scenario"] == scenario.name], scenario.set_speed
        )
        for key, published in ref.figures.items():
            rows.append(
                {
                    "scenario": scenario.name,
                    "figure": key,
                    "unit": unit_of(key),
                    "published": published,
                    "ours": got[key],
                    "within": within(key, published, got[key]),
                }
            )
    return pd.DataFrame(rows, columns=["scenario", "figure", "unit", "published", "ours", "within"])
