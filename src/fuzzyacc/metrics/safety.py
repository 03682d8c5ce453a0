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

import numpy as np

from . import batch as B
from .batch import SHORT_TIME_GAP

__all__ = ["SHORT_TIME_GAP", "required_deceleration", "safety_metrics", "spells"]


def required_deceleration(t, speed, gap, lead_speed, lead_id=None) -> np.ndarray:
    """Required deceleration (m/s², >= 0) at each sample (module doc); ``lead_id`` tells
    which vehicle is ahead (:func:`fuzzyacc.sim.simulate`'s column; one if None)."""
    v = np.asarray(speed, dtype=float)
    ids = np.zeros(v.size) if lead_id is None else lead_id
    columns = {"speed": v, "gap": gap, "lead_speed": lead_speed, "lead_id": ids}
    _, need = B.figures(t, B.of_columns(columns, v.size), range(len(B.CHANNELS)), [v.size],
                        [np.nan], [np.inf], _iso())  # fmt: skip
    return need[0]


def _iso():
    from ..control.saturation import load_profiles

    return load_profiles(None)["iso15622"]


def spells(t, flag) -> list[float]:
    """Start times of each run of consecutive True samples of ``flag``."""
    flag = np.asarray(flag, dtype=bool)
    starts = flag & ~np.r_[False, flag[:-1]]
    return [float(x) for x in np.asarray(t)[starts]]


def safety_metrics(frame, decel_limit: float, figures=None) -> dict:
    """``time_gap_below_s``, ``max_required_decel``, ``takeover_request_s`` and
    ``takeover_requests`` of one run (columns ``t, speed, gap, lead_speed``);
    ``decel_limit`` (m/s², positive) is what the ACC may command; ``figures``: the
    run's :func:`.batch.of_frame` with that limit, where the caller has it already."""
    got, need = figures or B.of_frame(frame, decel_limit=decel_limit)
    starts = spells(frame["t"].to_numpy(dtype=float), need > decel_limit)
    return {
        "time_gap_below_s": float(got["time_gap_below_s"]),
        "max_required_decel": float(got["max_required_decel"]),
        "takeover_request_s": starts[0] if starts else None,
        "takeover_requests": starts,
        "takeover_request_count": len(starts),
    }
