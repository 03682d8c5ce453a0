"""Safety figures of a run beyond :mod:`.run`'s: time spent at short time gaps, the
deceleration the situation requires, and takeover requests.

- ``time_gap_below_s``: time (s) with a vehicle in lane, the host faster than ``MOVING``
  (1 m/s) and gap / speed under ``SHORT_TIME_GAP`` (0.8 s, ISO 15622's least time gap).
- **required deceleration** (m/s², positive): the least constant deceleration that keeps
  the host off the vehicle ahead, the larger of two cases. Closing in on a vehicle that
  holds its speed: ``(v - v_lead)² / (2 gap)`` (the deceleration rate to avoid a crash,
  DRAC). Behind a braking vehicle (deceleration ``b`` > 0, its 0.5 s-mean): stopping
  behind where it will stop, ``v² / (2 (gap + v_lead² / (2 b)))``. Zero with no vehicle
  in lane; at a gap of zero or less, infinite. The lead's braking is read per stretch
  with one vehicle ahead (``lead_id``): a cut-out revealing a slower car is no braking.
- a **takeover request** is raised where the required deceleration exceeds what the ACC
  may command (the saturation profile's ``-a_min``): the ACC cannot keep the car safe on
  its own. ``takeover_request_s`` is the first such time (None if never),
  ``takeover_requests`` the start times of each spell (``takeover_request_count`` of
  them).
"""

from __future__ import annotations

import itertools

import numpy as np

from .run import smoothed_acceleration, time_gap

SHORT_TIME_GAP = 0.8  # s


def _lead_braking(t, vl, present, lead_id):
    """The lead's braking (m/s², >= 0, 0.5 s mean), per stretch with one vehicle ahead:
    a change of vehicle (a cut-in, a cut-out) is not a deceleration."""
    braking = np.zeros_like(vl)
    ids = np.where(present, lead_id, -1)
    edges = np.r_[0, np.nonzero(np.diff(ids))[0] + 1, ids.size]
    for lo, hi in itertools.pairwise(edges):
        if ids[lo] >= 0 and hi - lo > 1:
            braking[lo:hi] = np.maximum(-smoothed_acceleration(t[lo:hi], vl[lo:hi]), 0.0)
    return braking


def required_deceleration(t, speed, gap, lead_speed, lead_id=None) -> np.ndarray:
    """Required deceleration (m/s², >= 0) at each sample (module doc); ``lead_id`` tells
    which vehicle is ahead (:func:`fuzzyacc.sim.simulate`'s column; one if None)."""
    t = np.asarray(t, dtype=float)
    v = np.asarray(speed, dtype=float)
    gap = np.asarray(gap, dtype=float)
    vl = np.asarray(lead_speed, dtype=float)
    present = np.isfinite(gap) & np.isfinite(vl)
    ids = np.zeros(v.size, dtype=int) if lead_id is None else np.asarray(lead_id, dtype=int)
    braking = _lead_braking(t, np.where(present, vl, 0.0), present, ids)
    with np.errstate(divide="ignore", invalid="ignore"):
        closing = np.where(present & (v > vl), (v - vl) ** 2 / (2 * gap), 0.0)
        stop_dist = np.where(braking > 0, vl**2 / (2 * braking), np.inf)
        stopping = np.where(present & (braking > 0), v**2 / (2 * (gap + stop_dist)), 0.0)
    out = np.where(present, np.maximum(np.nan_to_num(closing), np.nan_to_num(stopping)), 0.0)
    return np.where(present & (gap <= 0), np.inf, out)


def spells(t, flag) -> list[float]:
    """Start times of each run of consecutive True samples of ``flag``."""
    flag = np.asarray(flag, dtype=bool)
    starts = np.nonzero(flag & ~np.r_[False, flag[:-1]])[0]
    return [float(np.asarray(t)[i]) for i in starts]


def safety_metrics(frame, decel_limit: float) -> dict:
    """``time_gap_below_s``, ``max_required_decel``, ``takeover_request_s`` and
    ``takeover_requests`` of one run (columns ``t, speed, gap, lead_speed``);
    ``decel_limit`` (m/s², positive) is what the ACC may command."""
    t = frame["t"].to_numpy(dtype=float)
    v = frame["speed"].to_numpy(dtype=float)
    gap = frame["gap"].to_numpy(dtype=float)
    ids = frame["lead_id"].to_numpy() if "lead_id" in frame else None
    need = required_deceleration(t, v, gap, frame["lead_speed"].to_numpy(dtype=float), ids)
    dt = float(t[1] - t[0]) if t.size > 1 else 0.0
    short = time_gap(v, gap) < SHORT_TIME_GAP  # NaN (none, or standing) is not short
    over = need > decel_limit
    starts = spells(t, over)
    return {
        "time_gap_below_s": float(short.sum() * dt),
        "max_required_decel": float(need.max()) if need.size else 0.0,
        "takeover_request_s": starts[0] if starts else None,
        "takeover_requests": starts,
        "takeover_request_count": len(starts),
    }
