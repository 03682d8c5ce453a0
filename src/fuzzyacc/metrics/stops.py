"""How a run stops and approaches: the figures of the approach and stop families.

- ``low_speed_decel`` (m/s², >= 0): the largest 0.5 s-mean deceleration while the host
  is slower than ``LOW_SPEED`` (15 km/h) and still moving: the last seconds of a stop.
- ``low_speed_jerk`` (m/s³): the largest rate of change of that 0.5 s-mean
  acceleration there, the moment the car comes to rest included (the car's jerk, not
  the command's).
- ``stopped_gap_m``: the gap once host and lead are at rest (NaN if they never are).
- ``peak_decel_2s`` (m/s², >= 0): the largest 2 s-mean deceleration (ISO 15622's).
- ``lead_peak_decel_2s``: the same of the lead's speed.
- ``first_seen_need`` (m/s², >= 0): the constant deceleration that, from the moment the
  radar first reports a vehicle, brings the host to the vehicle's speed at the
  standstill gap ``d0`` behind it (the vehicle's speed held): what the scenario needs.
"""

from __future__ import annotations

import numpy as np

from ..units import kmh_to_ms
from . import batch as B

LOW_SPEED = float(kmh_to_ms(15.0))  # m/s: where a stop's last seconds begin
KEYS = ("low_speed_decel", "low_speed_jerk", "stopped_gap_m", "peak_decel_2s",
        "lead_peak_decel_2s", "first_seen_need")  # fmt: skip


def stop_figures(frame, standstill_gap: float) -> dict:
    """The figures of the module doc for one run (columns of
    :func:`fuzzyacc.sim.simulate`); ``standstill_gap`` (m) is the policy's ``d0``."""
    t = frame["t"].to_numpy(dtype=float)
    v = frame["speed"].to_numpy(dtype=float)
    lead = frame["lead_speed"].to_numpy(dtype=float)
    gap = frame["gap"].to_numpy(dtype=float)
    n = [t.size]
    a = B.smoothed(t, v, n, B.ACCEL_WINDOW)[0]
    jerk = B.smoothed(t, a, n, 2 * (t[1] - t[0]))[0]  # a sample either side
    # the last moment of motion counts: the window reaching rest
    low = (v < LOW_SPEED) & (np.convolve(v > 0.0, np.ones(3), "same") > 0)
    rest = (v <= 0.0) & (np.nan_to_num(lead) <= 0.0) & np.isfinite(gap)
    seen = np.flatnonzero(np.isfinite(frame["radar_range"].to_numpy(dtype=float))
                          & (frame["radar_range"].to_numpy(dtype=float) >= 0.0))  # fmt: skip
    need = 0.0
    if seen.size:
        k = seen[0]
        closing = v[k] - np.nan_to_num(lead[k])
        room = gap[k] - standstill_gap
        need = closing**2 / (2 * room) if closing > 0 and room > 0 else 0.0
    lead_a2 = B.smoothed(t, np.nan_to_num(lead), n, B.DECEL_WINDOW)[0]
    return {
        "low_speed_decel": float(max(-a[low].min(), 0.0)) if low.any() else 0.0,
        "low_speed_jerk": float(np.abs(jerk[low]).max()) if low.any() else 0.0,
        "stopped_gap_m": float(gap[rest][-1]) if rest.any() else float("nan"),
        "peak_decel_2s": float(max(-B.smoothed(t, v, n, B.DECEL_WINDOW)[0].min(), 0.0)),
        "lead_peak_decel_2s": float(max(-lead_a2.min(), 0.0)),
        "first_seen_need": float(need),
    }


def family_table(path, controller: str = "fuzzy-pid", settings=None):
    """Every sample of a family (a sweep file, ``examples/families/``) run with
    ``controller``: one row per sample, its parameters, the figures of the module doc
    and of :func:`fuzzyacc.metrics.batch.of_frame` (``min_ttc_s``, ``rms_jerk``, ...)
    (pandas DataFrame)."""
    import pandas as pd

    from ..control.settings import shipped_settings
    from ..scenario.sweep import load_sweep
    from ..sim.closed_loop import simulate

    sweep = load_sweep(path)
    scenarios = [sweep.scenario(i) for i in range(len(sweep))]
    runs = simulate(scenarios, profile=sweep.spec.profile, controller=controller,
                    settings=settings)  # fmt: skip
    policies = (settings or shipped_settings()).safe_distance
    rows = []
    for i, s in enumerate(scenarios):
        frame = runs[runs["scenario"] == s.name]
        got = B.of_frame(frame, set_speed=s.set_speed)[0]
        d0 = policies[s.policy].standstill_gap
        rows.append({"sample": i, **sweep.values(i), **got, **stop_figures(frame, d0)})
    return pd.DataFrame(rows)
