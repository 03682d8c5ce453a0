"""A suite of scenarios run and scored: per scenario the run metrics (:mod:`.run`), the
safety figures (:mod:`.safety`), the ISO 15622 checks (:mod:`.comfort`) and the RMS
tracking errors (:mod:`.tracking`), and whether it passes.

- ``collision_s``: the first time the gap reached zero (None if never); the run ends
  there, its record held at the contact from then on. ``impact_speed_kmh``: the
  closing speed then (km/h); ``overlap_m``: how far the host would have run on into
  the vehicle ahead at the decelerations both had then (m).
- ``safety_pass``: within ACC's authority, no collision; for a scenario built beyond it
  (``beyond_authority``), a takeover request raised, and before any collision.
- ``iso_pass``: the ISO 15622 checks against the ``iso15622`` profile's limits, whatever
  profile ran.
- ``settling_time_s``, ``overshoot``: of the gap against the safe distance (m) where
  there is a vehicle ahead, else of the speed against the set speed (km/h)
  (:mod:`.tracking`).
"""

from __future__ import annotations

import numpy as np

from ..control.saturation import load_profiles
from ..control.settings import DEFAULT_PROFILE
from ..sim.closed_loop import simulate
from ..units import ms_to_kmh
from . import batch as B
from .comfort import comfort_metrics
from .run import run_metrics
from .safety import deceleration_of, overlap_after, safety_metrics
from .tracking import rms_errors, spacing_tracking, speed_tracking

BATCH = 8  # scenarios per batch at most: the progress a caller sees
LONGER = 2.0  # a batch's longest scenario at most this many times its shortest


def _contact(frame) -> int | None:
    """The record index of the contact with the vehicle ahead (None: there was none)."""
    gap = frame["gap"].to_numpy(dtype=float)
    hit = np.nonzero(np.isfinite(gap) & (gap <= 0.0))[0]
    return int(hit[0]) if hit.size else None


def collision_time(frame) -> float | None:
    """When the gap reached zero (s; None if never). A run ends there: from then on its
    record holds the contact's values (:mod:`fuzzyacc.sim.closed_loop`)."""
    k = _contact(frame)
    return None if k is None else float(frame["t"].to_numpy()[k])


def impact_speed_kmh(frame) -> float | None:
    """The closing speed at contact (km/h; None without a collision)."""
    k = _contact(frame)
    if k is None:
        return None
    closing = frame["speed"].to_numpy(dtype=float)[k] - frame["lead_speed"].to_numpy(float)[k]
    return float(ms_to_kmh(closing))


def overlap_m(frame) -> float | None:
    """The overlap that would have followed the contact (m, :func:`.safety.overlap_after`
    at the host's acceleration then and the lead's over the half second before; None
    without a collision, inf where it would not have ended)."""
    k = _contact(frame)
    if k is None:
        return None
    t = frame["t"].to_numpy(dtype=float)
    v_lead = frame["lead_speed"].to_numpy(dtype=float)
    j = int(np.searchsorted(t, t[k] - B.LEAD_WINDOW))
    a_lead = (v_lead[k] - v_lead[j]) / (t[k] - t[j]) if k > j else 0.0
    host = frame.iloc[k]
    return float(overlap_after(host["speed"], host["acceleration"], v_lead[k], a_lead))


def until_contact(frame):
    """The run's rows up to its contact with the vehicle ahead (all of them without one):
    what a figure draws."""
    k = _contact(frame)
    return frame if k is None else frame.iloc[: k + 1]


def score(frame, scenario, profiles, default_profile: str, car=None) -> dict:
    """Every figure of one scenario's run, JSON-ready; ``car`` the
    :class:`fuzzyacc.vehicle.Vehicle` it ran on where not the scenario's own."""
    ran = profiles[scenario.profile or default_profile]
    out = {"scenario": scenario.name, "profile": ran.name,
           "beyond_authority": scenario.beyond_authority}  # fmt: skip
    has = deceleration_of(scenario, frame["position"].to_numpy(dtype=float), -ran.a_min, car)
    # one compiled pass gives every figure: set speed, the limit ran and ISO's at once
    figures = B.of_frame(frame, scenario.set_speed, has, profiles["iso15622"])
    out.update(run_metrics(frame, scenario.set_speed, figures))
    out.update(safety_metrics(frame, has, figures))
    out.update(comfort_metrics(frame, profiles["iso15622"], figures))
    out.update(rms_errors(frame, scenario.set_speed, figures))
    t = frame["t"].to_numpy(dtype=float)
    if frame["gap"].notna().any():  # after a cut-in or from the start: the gap to the
        settle = spacing_tracking(t, frame["gap"], frame["d_safe"])  # safe distance
    else:  # a set-speed change: to the set speed the controller had (lowered for bends)
        target = frame["set_speed"].to_numpy(float) if "set_speed" in frame else scenario.set_speed
        settle = speed_tracking(t, frame["speed"].to_numpy(dtype=float), target)
    out["settling_time_s"], out["overshoot"] = settle["settling_time_s"], settle["overshoot"]
    out["collision_s"] = collision_time(frame)
    out["impact_speed_kmh"] = impact_speed_kmh(frame)
    out["overlap_m"] = overlap_m(frame)
    tor, hit = out["takeover_request_s"], out["collision_s"]
    if scenario.beyond_authority:
        out["safety_pass"] = tor is not None and (hit is None or tor < hit)
    else:
        out["safety_pass"] = hit is None
    out["iso_pass"] = out["iso_ok"]
    return out


def by_length(durations, most: float = BATCH):
    """Index lists of batches over ``durations`` (sorted): at most ``most`` each, and a
    new one where a duration is over ``LONGER`` times its batch's first, so that no
    scenario runs long past its end beside a longer one."""
    out: list[list[int]] = []
    for k, d in enumerate(durations):
        if not out or len(out[-1]) == most or d > LONGER * durations[out[-1][0]]:
            out.append([])
        out[-1].append(k)
    return out


def run_suite(scenarios, profile: str = DEFAULT_PROFILE, controller: str = "fuzzy-pid",
              settings=None, progress=None, timed: bool = False):  # fmt: skip
    """``(runs, rows)``: the DataFrame of every run of ``controller`` (a name of
    :func:`fuzzyacc.control.registry.names`) and one dict of figures per scenario.
    ``progress(done, total)`` is called after each batch. Where its step is timed (a
    controller without a compiled step, or ``timed``: :func:`fuzzyacc.sim.simulate`)
    each row has ``controller`` and ``step_cost_us`` (its batch's mean per car and
    control step, µs)."""
    import pandas as pd

    scenarios = list(scenarios)
    profiles = load_profiles(settings)
    # batches of like length: a batch runs as long as its longest scenario
    order = sorted(range(len(scenarios)), key=lambda i: scenarios[i].duration)
    frames, rows = {}, {}
    for rows_of_batch in by_length([scenarios[i].duration for i in order]):
        picked = [order[k] for k in rows_of_batch]
        batch = [scenarios[i] for i in picked]
        runs = simulate(batch, profile=profile, controller=controller, settings=settings,
                        timed=timed)  # fmt: skip
        for i, s in zip(picked, batch, strict=True):
            frames[i] = runs[runs["scenario"] == s.name]
            rows[i] = score(frames[i], s, profiles, profile)
            if "step_cost_us" in runs.attrs:
                rows[i] = {"scenario": s.name, "controller": controller,
                           **rows[i], "step_cost_us": runs.attrs["step_cost_us"]}  # fmt: skip
        if progress is not None:
            progress(rows_of_batch[-1] + 1, len(order))
    keep = range(len(scenarios))
    return pd.concat([frames[i] for i in keep], ignore_index=True), [rows[i] for i in keep]
