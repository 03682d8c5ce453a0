"""The ISO 15622 comfort checks of a run, against a saturation profile's limits.

- ``min_decel_2s`` (m/s²): the least 2 s moving average of the acceleration (the speed's
  change over 2 s divided by 2 s, centred); ISO 15622 bounds automatic deceleration as a
  2 s average (-3.5 m/s²). ``iso_decel_ok``: at or above the profile's ``a_min``.
- ``iso_accel_ok``: the 0.5 s-mean acceleration (:func:`.run.smoothed_acceleration`)
  never above the profile's ``a_max`` (+2.0 m/s²).
- ``iso_jerk_ok``: the rate of change of the commanded acceleration (``a_des``, what the
  ACC controls; the car's own jerk, gear shifts and the moment it comes to rest
  included, is ``max_jerk`` of :mod:`.run`) never above the profile's speed-dependent
  jerk limit (ISO 22179: 5 m/s³ below 5 m/s, 2.5 above 20, linear between).
  ``max_jerk_over_limit`` is the largest ratio of that jerk to its limit.
- ``iso_ok``: all three.

A small tolerance (``TOLERANCE``, 1 %) allows for the rounding of the averages.
"""

from __future__ import annotations

import numpy as np

from .run import smoothed_acceleration

DECEL_WINDOW = 2.0  # s
TOLERANCE = 0.01


def comfort_metrics(frame, profile) -> dict:
    """The checks of the module doc for one run (columns ``t, speed, a_des``)."""
    t = frame["t"].to_numpy(dtype=float)
    v = frame["speed"].to_numpy(dtype=float)
    a = smoothed_acceleration(t, v)
    a2 = smoothed_acceleration(t, v, DECEL_WINDOW)
    command = frame["a_des"].to_numpy(dtype=float)
    jerk = np.abs(np.diff(command)) / np.diff(t) if t.size > 1 else np.zeros(0)
    with np.errstate(divide="ignore", invalid="ignore"):
        over = np.nan_to_num(jerk / profile.jerk_limit(v[1:]), nan=0.0, posinf=0.0)
    over = over if over.size else np.zeros(1)
    decel_ok = a2.min() >= profile.a_min * (1 + TOLERANCE)
    accel_ok = a.max() <= profile.a_max * (1 + TOLERANCE)
    jerk_ok = over.max() <= 1 + TOLERANCE
    return {
        "min_decel_2s": float(a2.min()),
        "max_jerk_over_limit": float(over.max()),
        "iso_decel_ok": bool(decel_ok),
        "iso_accel_ok": bool(accel_ok),
        "iso_jerk_ok": bool(jerk_ok),
        "iso_ok": bool(decel_ok and accel_ok and jerk_ok),
    }
