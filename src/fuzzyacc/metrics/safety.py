"""Safety figures of a run beyond :mod:`.run`'s: time spent at short time gaps, the
deceleration the situation requires, and takeover requests.

- ``time_gap_below_s``: time (s) with a vehicle in lane, the host faster than ``MOVING``
  (1 m/s) and gap / speed under ``SHORT_TIME_GAP`` (0.8 s, ISO 15622's least time gap).
- **required deceleration** (m/s², positive): the least constant deceleration that keeps
  the host off the vehicle ahead, braking at ``b`` >= 0 (its 0.5 s-mean) and closed in
  on at ``u = v - v_lead``. Where the speeds would meet before it stops (``2 gap b <= u
  v_lead``): ``b + u² / (2 gap)``, which for a vehicle holding its speed is the
  deceleration rate to avoid a crash (DRAC). Otherwise, behind a braking vehicle,
  stopping behind where it will stop: ``v² / (2 (gap + v_lead² / (2 b)))``; zero when
  neither closing nor behind a braking vehicle. Zero with no vehicle in lane; at
  contact (a gap of zero), infinite, and the run ends there. The lead's
  braking is read per stretch with one vehicle ahead (``lead_id``): a cut-out revealing
  a slower car is no braking.
- a **takeover request** is raised where the ACC cannot keep the car safe on its own:
  where the required deceleration, once the command has ramped to full braking, exceeds
  the deceleration it has. It has what it may command (the saturation profile's
  ``-a_min``), or less where the road cannot give it (:func:`available_deceleration`:
  the adhesion on the grade under the car). The ramp goes from the command's value to
  that deceleration at ISO 15622's jerk limit; braking at once would gain what half the
  ramp's time loses, so the need is that of the gap after the closing speed has run for
  half the ramp. ``takeover_request_s`` is the first such time (None if never),
  ``takeover_requests`` the start times of each spell (``takeover_request_count`` of
  them).
"""

from __future__ import annotations

import functools

import numpy as np

from . import _kernels as K
from . import batch as B
from .batch import SHORT_TIME_GAP

__all__ = ["SHORT_TIME_GAP", "available_deceleration", "deceleration_of", "overlap_after",
           "required_deceleration", "safety_metrics", "spells", "takeover_needed"]  # fmt: skip


def overlap_after(v_host: float, a_host: float, v_lead: float, a_lead: float) -> float:
    """How far (m) the host would have run into the vehicle ahead after contact had both
    held the accelerations they had then (speeds m/s, accelerations m/s²; each comes to
    rest and stays there): the greatest lead of the host's travel over the lead's. The
    run itself ends at contact; this is what it would have gone on to. Infinite where
    the host would never fall back (not braking, the lead not pulling away)."""
    if a_host >= 0.0 and a_lead <= a_host:
        return np.inf

    def travel(v: float, a: float, t: float) -> float:
        if a < 0.0:
            t = min(t, v / -a)  # at rest from then on
        return v * t + 0.5 * a * t * t

    # the relative travel is piecewise quadratic: its greatest value is where a car
    # stops or where the speeds meet
    moments = [0.0]
    moments += [v / -a for v, a in ((v_host, a_host), (v_lead, a_lead)) if a < 0.0]
    if a_lead != a_host and (v_host - v_lead) / (a_lead - a_host) > 0.0:
        moments.append((v_host - v_lead) / (a_lead - a_host))
    return max(travel(v_host, a_host, t) - travel(v_lead, a_lead, t) for t in moments)


def required_deceleration(t, speed, gap, lead_speed, lead_id=None) -> np.ndarray:
    """Required deceleration (m/s², >= 0) at each sample (module doc); ``lead_id`` tells
    which vehicle is ahead (:func:`fuzzyacc.sim.simulate`'s column; one if None)."""
    v = np.asarray(speed, dtype=float)
    ids = np.zeros(v.size) if lead_id is None else lead_id
    columns = {"speed": v, "gap": gap, "lead_speed": lead_speed, "lead_id": ids}
    need = B.figures(t, B.of_columns(columns, v.size), range(len(B.CHANNELS)), [v.size],
                     [np.nan], [np.inf], _iso())[1]  # fmt: skip
    return need[0]


def available_deceleration(position, grade, authority: float, adhesion: float,
                           gravity: float) -> np.ndarray:  # fmt: skip
    """The deceleration (m/s², > 0) the ACC has at each sample: ``authority`` (what it
    may command), or less where the tyres cannot give it, ``gravity (adhesion cos θ +
    sin θ)`` on the grade θ under the car (``grade``: a function of ``position`` (m)
    giving rise over run; ``adhesion``: the tyres' friction coefficient there)."""
    theta = np.arctan(np.asarray(grade(np.asarray(position, dtype=float)), dtype=float))
    road = gravity * (adhesion * np.cos(theta) + np.sin(theta))
    return np.minimum(authority, np.maximum(road, 0.0))


def deceleration_of(scenario, position, authority: float, car=None) -> np.ndarray:
    """:func:`available_deceleration` of a run of ``scenario`` (its road's grade and
    adhesion) on ``car`` (a :class:`fuzzyacc.vehicle.Vehicle`; None: the scenario's)."""
    from ..sim.closed_loop import car_of

    road = (car or car_of(scenario.vehicle)).params.road
    return available_deceleration(position, scenario.grade_at, authority,
                                  road.adhesion * scenario.adhesion, road.gravity)  # fmt: skip


def takeover_needed(speed: float, lead_speed: float, gap: float, lead_braking: float,
                    a_des: float, available: float) -> bool:  # fmt: skip
    """Whether one moment asks the driver to take over, by the rule above: a host at
    ``speed`` (m/s) ``gap`` m behind a vehicle at ``lead_speed`` braking at
    ``lead_braking`` (m/s², >= 0), commanding ``a_des`` (m/s²), needs more than the
    deceleration it has (``available``, m/s², :func:`available_deceleration`) once its
    command has ramped there at ISO 15622's jerk limit. For a controller that raises the
    request itself (the ACC FMU); runs are scored by :func:`safety_metrics`."""
    iso = _iso()
    jerk = K.jerk_step(speed, 1.0, iso.jerk_low_speed, iso.jerk_high_speed, iso.speed_low,
                       iso.speed_high)  # fmt: skip
    late = K.late_need(speed, lead_speed, gap, max(lead_braking, 0.0), a_des, available, jerk)
    return bool(late > available)


@functools.cache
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
    ``decel_limit`` (m/s², positive) is the deceleration the ACC has, one or per sample
    (:func:`available_deceleration`); ``figures``: the run's :func:`.batch.of_frame`
    with that limit, where the caller has it already."""
    got, _, request = figures or B.of_frame(frame, decel_limit=decel_limit)
    starts = spells(frame["t"].to_numpy(dtype=float), request > 0.0)
    return {
        "time_gap_below_s": float(got["time_gap_below_s"]),
        "max_required_decel": float(got["max_required_decel"]),
        "takeover_request_s": starts[0] if starts else None,
        "takeover_requests": starts,
        "takeover_request_count": len(starts),
    }
