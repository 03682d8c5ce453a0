"""The figures of one run (one scenario's rows of :func:`fuzzyacc.sim.simulate`).

Definitions (SI inside; speeds reported in km/h where the key says so):

- ``peak_speed_kmh``, ``min_speed_kmh``, ``final_speed_kmh``: of the host.
- ``time_to_target_s``: first time the host is within 1 km/h of the set speed (null if
  never).
- ``time_of_min_speed_s``: when the host was slowest; ``time_back_to_target_s``: first
  time after that within 1 km/h of the set speed (null if never).
- ``max_accel``, ``min_accel`` (m/s²): of the host's acceleration averaged over
  ``ACCEL_WINDOW`` (0.5 s): the speed's change over the window divided by it. This is
  how an accelerometer log is read; it leaves out the few-hundredths-of-a-second torque
  spikes of a gear shift, which no occupant feels as acceleration.
- ``rms_accel`` (m/s²): the RMS of that averaged acceleration over the run.
- ``max_jerk``, ``rms_jerk`` (m/s³): the largest magnitude and the RMS of the rate of the
  averaged acceleration (central differences, one-sided at the ends).
- ``min_gap_m``, ``final_gap_m``: bumper-to-bumper gap to the vehicle in lane (null if
  there never is one; final: at the last step with one).
- ``min_time_gap_s``: least gap / host speed while a vehicle is in lane and the host
  moves faster than ``MOVING`` (1 m/s).
- ``min_ttc_s``: least time to collision, gap / closing speed, while closing in with a
  gap left (null if never).
- ``collision``: the gap reached zero.
"""

from __future__ import annotations

import numpy as np

from ..figures import METRIC_KEYS
from ..units import ms_to_kmh
from . import batch as B
from .batch import ACCEL_WINDOW, TARGET_BAND_KMH

__all__ = ["METRIC_KEYS", "first_within", "run_metrics", "smoothed_acceleration", "time_gap"]
#: the figures of :func:`run_metrics`, in order
RUN_KEYS = ("peak_speed_kmh", "min_speed_kmh", "final_speed_kmh", "time_to_target_s",
            "max_accel", "min_accel", "rms_accel", "max_jerk", "rms_jerk", "min_gap_m",
            "final_gap_m", "min_time_gap_s", "min_ttc_s", "collision", "time_of_min_speed_s",
            "time_back_to_target_s")  # fmt: skip
_FLAGS = ("collision", "iso_decel_ok", "iso_accel_ok", "iso_jerk_ok", "iso_ok")


def smoothed_acceleration(t, speed, window: float = ACCEL_WINDOW) -> np.ndarray:
    """Acceleration (m/s²) averaged over ``window`` s, centred, from a speed trace
    (m/s) sampled uniformly at ``t`` (s); shortened windows at the ends."""
    v = np.asarray(speed, dtype=float)
    return B.smoothed(t, v, [v.size], window)[0]


def first_within(t, speed, target, band_kmh: float = TARGET_BAND_KMH):
    """First time (s) ``speed`` (m/s) is within ``band_kmh`` of ``target`` (m/s)."""
    hit = np.nonzero(np.abs(ms_to_kmh(np.asarray(speed) - target)) <= band_kmh)[0]
    return float(np.asarray(t)[hit[0]]) if hit.size else None


def time_gap(speed, gap) -> np.ndarray:
    """Gap / speed (s) where a vehicle is in lane and the host moves faster than
    ``MOVING``; NaN elsewhere."""
    return B.time_gap(speed, gap)


def picked(figures: dict, keys) -> dict:
    """``keys`` of a run's figures, JSON-ready: flags as bools, None for NaN or
    infinite."""
    out = {}
    for k in keys:
        x = float(figures[k])
        out[k] = bool(x) if k in _FLAGS else (x if np.isfinite(x) else None)
    return out


def run_metrics(frame, set_speed: float, figures=None) -> dict:
    """The metrics of one scenario's rows (columns of :func:`fuzzyacc.sim.simulate`),
    ``set_speed`` in m/s; values JSON-ready (None for undefined). ``figures``: the
    run's :func:`.batch.of_frame` where the caller has it already."""
    got = (figures or B.of_frame(frame, set_speed))[0]
    return picked(got, RUN_KEYS)
