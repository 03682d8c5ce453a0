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
  averaged acceleration.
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

ACCEL_WINDOW = 0.5  # s
MOVING = 1.0  # m/s
TARGET_BAND_KMH = 1.0

__all__ = ["METRIC_KEYS", "first_within", "run_metrics", "smoothed_acceleration", "time_gap"]


def smoothed_acceleration(t, speed, window: float = ACCEL_WINDOW) -> np.ndarray:
    """Acceleration (m/s²) averaged over ``window`` s, centred, from a speed trace
    (m/s) sampled uniformly at ``t`` (s); shortened windows at the ends."""
    t = np.asarray(t, dtype=float)
    v = np.asarray(speed, dtype=float)
    if t.size < 2:
        return np.zeros_like(v)
    half = max(1, round(window / 2 / (t[1] - t[0])))
    idx = np.arange(t.size)
    lo, hi = np.maximum(idx - half, 0), np.minimum(idx + half, t.size - 1)
    return (v[hi] - v[lo]) / (t[hi] - t[lo])


def _none_if_nan(x):
    x = float(x)
    return None if not np.isfinite(x) else x


def first_within(t, speed, target, band_kmh: float = TARGET_BAND_KMH):
    """First time (s) ``speed`` (m/s) is within ``band_kmh`` of ``target`` (m/s)."""
    hit = np.nonzero(np.abs(ms_to_kmh(np.asarray(speed) - target)) <= band_kmh)[0]
    return float(np.asarray(t)[hit[0]]) if hit.size else None


def time_gap(speed, gap) -> np.ndarray:
    """Gap / speed (s) where a vehicle is in lane and the host moves faster than
    ``MOVING``; NaN elsewhere."""
    v = np.asarray(speed, dtype=float)
    gap = np.asarray(gap, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(np.isfinite(gap) & (v > MOVING), gap / v, np.nan)


def run_metrics(frame, set_speed: float) -> dict:
    """The metrics of one scenario's rows (columns of :func:`fuzzyacc.sim.simulate`),
    ``set_speed`` in m/s; values JSON-ready (None for undefined)."""
    t = frame["t"].to_numpy(dtype=float)
    v = frame["speed"].to_numpy(dtype=float)
    gap = frame["gap"].to_numpy(dtype=float)
    lead_v = frame["lead_speed"].to_numpy(dtype=float)
    a = smoothed_acceleration(t, v)
    jerk = np.gradient(a, t) if t.size > 1 else np.zeros_like(a)
    present = np.isfinite(gap)
    closing = present & (v - lead_v > 1e-6) & (gap > 0)
    gaps_s = time_gap(v, gap)
    with np.errstate(divide="ignore", invalid="ignore"):
        ttc = np.where(closing, gap / (v - lead_v), np.inf)
    slowest = int(np.argmin(v))
    back = first_within(t[slowest:], v[slowest:], set_speed)
    return {
        "peak_speed_kmh": float(ms_to_kmh(v.max())),
        "min_speed_kmh": float(ms_to_kmh(v.min())),
        "final_speed_kmh": float(ms_to_kmh(v[-1])),
        "time_to_target_s": first_within(t, v, set_speed),
        "max_accel": float(a.max()),
        "min_accel": float(a.min()),
        "rms_accel": float(np.sqrt(np.mean(a**2))),
        "max_jerk": float(np.abs(jerk).max()),
        "rms_jerk": float(np.sqrt(np.mean(jerk**2))),
        "min_gap_m": _none_if_nan(gap[present].min()) if present.any() else None,
        "final_gap_m": _none_if_nan(gap[present][-1]) if present.any() else None,
        "min_time_gap_s": float(np.nanmin(gaps_s)) if np.isfinite(gaps_s).any() else None,
        "min_ttc_s": _none_if_nan(ttc.min()),
        "collision": bool(present.any() and gap[present].min() <= 0.0),
        "time_of_min_speed_s": float(t[slowest]),
        "time_back_to_target_s": back,
    }
