"""The safe-distance module: the gap the following controller holds.

Policies (parameters in ``data/control/acc.yaml``):

- ``constant-time-gap``: ``d0 + h*v`` (ISO 15622 style, ``h >= 0.8`` s);
- ``variable-headway``: ``d0 + h(Vr, a)*v`` with ``h = h0 - c_vr*Vr - c_a*a`` clipped to
  ``[h_min, h_max]``: the headway grows when closing in (``Vr < 0``) or braking (``a < 0``);
- ``paper``: constant time gap calibrated to the paper's cut-in result (a gap of about
  79 m settled behind a lead at 80 km/h).

SI units: v, Vr in m/s, a in m/s², distances in m.
"""

from __future__ import annotations

import numpy as np

from .settings import acc_settings

SAFE_DISTANCE_POLICIES = ("constant-time-gap", "variable-headway", "paper")


def policy_params(policy: str) -> dict:
    """The shipped parameters of a policy."""
    if policy not in SAFE_DISTANCE_POLICIES:
        raise ValueError(
            f"unknown safe-distance policy '{policy}' (known: {SAFE_DISTANCE_POLICIES})"
        )
    return dict(acc_settings()["safe_distance"][policy])


def safe_distance(policy: str, speed, relative_speed=0.0, acceleration=0.0, params=None):
    """Safe distance (m) under ``policy``, with its shipped parameters unless ``params``."""
    params = policy_params(policy) if params is None else params
    v = np.asarray(speed, dtype=float)
    if policy in ("constant-time-gap", "paper"):
        return params["standstill_gap"] + params["time_gap"] * v
    if policy == "variable-headway":
        h = (params["time_gap"] - params["closing_gain"] * np.asarray(relative_speed)
             - params["braking_gain"] * np.asarray(acceleration))  # fmt: skip
        h = np.clip(h, params["min_time_gap"], params["max_time_gap"])
        return params["standstill_gap"] + h * v
    raise ValueError(f"unknown safe-distance policy '{policy}' (known: {SAFE_DISTANCE_POLICIES})")
