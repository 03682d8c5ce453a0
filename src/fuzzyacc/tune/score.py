"""A batch of runs scored for tuning: per run the objective terms of
:data:`.spec.OBJECTIVES` and how far it breaks each constraint of
:data:`.spec.CONSTRAINTS`, from the compiled loop's record, over the whole batch at
once (:mod:`fuzzyacc.metrics.batch`: the figures the suite reports, by the same code).

Violations, per run: ``collision`` 1 for a collision within ACC's authority;
``takeover`` 1 where, beyond it, no takeover request came before the collision (or at
all); ``iso`` 1 for each of ISO 15622's three limits broken; ``time_gap`` the seconds
under the least time gap, but within ``cut_in_grace_s`` of a vehicle moving in ahead
(none beyond ACC's authority: the driver has taken over); ``set_speed`` the km/h by
which the speed passed the set speed beyond the margin.
"""

from __future__ import annotations

import numpy as np

from ..metrics import batch as B
from ..metrics.safety import deceleration_of
from ..sim._loop import CHANNELS
from ..units import ms_to_kmh

_CH = {name: k for k, name in enumerate(CHANNELS)}
#: the figures kept per run beside the terms and violations (as the suite names them)
SHOWN = ("collision", "min_gap_m", "min_ttc_s", "min_time_gap_s", "rms_jerk",
         "min_decel_2s", "max_required_decel", "takeover_request_s", "iso_ok",
         "peak_speed_kmh")  # fmt: skip
VIOLATION = "violation_"  # the prefix of each constraint's violation


def score(t, rec, n, scenarios, decel_limit, iso, constraints, cols=None, position=None) -> dict:
    """Per row of ``rec`` (B, N, channels), recorded at ``t`` with ``n`` samples per
    row in its run: the terms, the violations (``violation_<name>``) and the figures of
    :data:`SHOWN`. ``scenarios`` per row, ``decel_limit`` (B,) m/s² what the ACC may
    command, ``iso`` the ISO 15622 profile, ``constraints`` the tune file's; ``cols``
    where :data:`fuzzyacc.metrics.batch.CHANNELS` lie in ``rec`` (None: the compiled
    loop's record, which holds the host's ``position`` too); ``position`` (B, N) m where
    ``cols`` is given: with it the deceleration the ACC has is the road's where less
    (:func:`fuzzyacc.metrics.safety.deceleration_of`), as the suite scores it."""
    vset = np.array([s.set_speed for s in scenarios], dtype=float)
    aimed = vset  # the speed each run aims at when cruising: the bends' where less
    c = constraints
    if cols is None:
        cols, position = [_CH[k] for k in B.CHANNELS], rec[:, :, _CH["position"]]
        aimed = rec[:, :, _CH["set_speed"]]
    has = np.broadcast_to(np.asarray(decel_limit, dtype=float)[:, None], rec.shape[:2])
    if position is not None:
        has = np.stack([deceleration_of(s, x, a) for s, x, a in
                        zip(scenarios, position, has[:, 0], strict=True)])  # fmt: skip
    f = B.figures(t, rec, cols, n, aimed, has, iso, c.min_time_gap_s, c.cut_in_grace_s)[0]
    f["iso_ok"] = f["iso_decel_ok"] * f["iso_accel_ok"] * f["iso_jerk_ok"]
    out = {
        "itae_spacing": f["itae_spacing"],
        "itae_speed": f["itae_speed"],
        "rms_jerk": np.nan_to_num(f["rms_jerk"]),
        "decel_over_need": np.maximum(-f["min_decel_2s"] - f["max_required_decel"], 0.0),
        "inverse_ttc": np.nan_to_num(1.0 / f["min_ttc_s"], nan=0.0),
        "rms_spacing_error": np.nan_to_num(f["rms_spacing_error_m"], nan=0.0),
        "rms_speed_error": np.nan_to_num(f["rms_speed_error_kmh"], nan=0.0),
    }
    out.update({k: f[k] for k in SHOWN})
    out.update(_violations(f, vset, scenarios, constraints))
    return out


def _violations(f, vset, scenarios, c) -> dict:
    beyond = np.array([s.beyond_authority for s in scenarios], dtype=bool)
    hit, tor = f["collision_s"], f["takeover_request_s"]
    warned = np.isfinite(tor) & (~np.isfinite(hit) | (tor < hit))
    broken = sum(1.0 - f[k] for k in ("iso_decel_ok", "iso_accel_ok", "iso_jerk_ok"))
    over = f["peak_speed_kmh"] - ms_to_kmh(vset) - c.set_speed_margin_kmh
    amounts = {
        "collision": (~beyond & np.isfinite(hit)).astype(float),
        "takeover": (beyond & ~warned).astype(float),
        "iso": broken,
        # beyond its authority the driver takes over: no time gap is owed
        "time_gap": np.where(beyond, 0.0, f["short_gap_after_grace_s"]),
        "set_speed": np.maximum(over, 0.0),
    }
    return {VIOLATION + k: amounts[k] if k in c.keep else np.zeros(vset.size) for k in amounts}
