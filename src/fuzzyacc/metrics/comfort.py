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

from . import batch as B
from .batch import DECEL_WINDOW, TOLERANCE
from .run import picked

__all__ = ["DECEL_WINDOW", "TOLERANCE", "comfort_metrics"]
KEYS = ("min_decel_2s", "max_jerk_over_limit", "iso_decel_ok", "iso_accel_ok", "iso_jerk_ok")


def comfort_metrics(frame, profile, figures=None) -> dict:
    """The checks of the module doc for one run (columns ``t, speed, a_des``);
    ``figures``: the run's :func:`.batch.of_frame` against ``profile``, where the
    caller has it already."""
    got = (figures or B.of_frame(frame, iso=profile))[0]
    out = picked(got, KEYS)
    out["iso_ok"] = out["iso_decel_ok"] and out["iso_accel_ok"] and out["iso_jerk_ok"]
    return out
