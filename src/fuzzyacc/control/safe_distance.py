"""The safe-distance module: the gap the following controller holds.

Policies (parameters in ``data/control/acc.yaml``):

- ``constant-time-gap``: ``d0 + h*v`` (ISO 15622 style, ``h >= 0.8`` s);
- ``variable-headway``: ``d0 + h(Vr, a)*v`` with ``h = h0 - c_vr*Vr - c_a*a`` clipped to
  ``[h_min, h_max]``: the headway grows when closing in (``Vr < 0``) or braking (``a < 0``);
- ``paper``: constant time gap calibrated to the paper's cut-in result (a gap of about
  79 m settled behind a lead at 80 km/h).

Every policy is the variable-headway law with its own parameters (a constant time gap
has no closing or braking gain and no clipping), so a batch may mix policies row by row.
SI units: v, Vr in m/s, a in m/s², distances in m.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from . import _kernels as K
from .settings import POLICIES, shipped_settings

SAFE_DISTANCE_POLICIES = POLICIES
_FIELDS = (
    "standstill_gap",
    "time_gap",
    "closing_gain",
    "braking_gain",
    "min_time_gap",
    "max_time_gap",
)


def policy_params(policy: str, settings=None) -> dict:
    """The parameters of a policy (all six) in ``settings`` (the shipped ones by default)."""
    if policy not in SAFE_DISTANCE_POLICIES:
        raise ValueError(
            f"unknown safe-distance policy '{policy}' (known: {SAFE_DISTANCE_POLICIES})"
        )
    return (settings or shipped_settings()).safe_distance[policy].model_dump()


@dataclass(frozen=True)
class SafeDistance:
    """Policy parameters per row of a batch (arrays of shape (B,))."""

    standstill_gap: np.ndarray
    time_gap: np.ndarray
    closing_gain: np.ndarray
    braking_gain: np.ndarray
    min_time_gap: np.ndarray
    max_time_gap: np.ndarray

    @classmethod
    def of(cls, policies, settings=None, time_gap=None) -> SafeDistance:
        """From a policy name per row (or one name for a batch of one), with the
        drivers' time-gap settings ``time_gap`` (B,) s in place of the policies' where
        given (not NaN)."""
        names = [policies] if isinstance(policies, str) else list(policies)
        known = {p: policy_params(p, settings) for p in dict.fromkeys(names)}  # once a name
        own = cls(*(np.array([known[p][f] for p in names], dtype=float) for f in _FIELDS))
        return own.with_time_gap(time_gap)

    def with_time_gap(self, time_gap=None) -> SafeDistance:
        """These policies with the drivers' time-gap settings ``time_gap`` (B,) s in place
        of theirs where given (not NaN); None: unchanged."""
        if time_gap is None:
            return self
        tg = np.broadcast_to(np.asarray(time_gap, dtype=float), self.time_gap.shape)
        return replace(self, time_gap=np.where(np.isnan(tg), self.time_gap, tg))

    def rows(self) -> np.ndarray:
        """The per-row parameter array of :mod:`._kernels` (``R_D0 .. R_HMAX`` filled)."""
        r = np.zeros((self.time_gap.size, K.R_N))
        for col, values in zip(
            (K.R_D0, K.R_H, K.R_CVR, K.R_CA, K.R_HMIN, K.R_HMAX),
            (getattr(self, f) for f in _FIELDS),
        ):
            r[:, col] = values
        return r

    def __call__(self, speed, relative_speed=0.0, acceleration=0.0) -> np.ndarray:
        """Safe distance (m), by the ACC's own compiled code."""
        n = self.time_gap.size
        v, vr, a = (
            np.ascontiguousarray(np.broadcast_to(np.asarray(x, float), (n,)))
            for x in (speed, relative_speed, acceleration)
        )
        out = np.empty(n)
        K.safe_distance_batch(self.rows(), v, vr, a, out)
        return out


def safe_distance(policy: str, speed, relative_speed=0.0, acceleration=0.0) -> np.ndarray:
    """Safe distance (m) under one ``policy`` with its shipped parameters, for any
    number of cars (the arrays broadcast)."""
    v, vr, a = np.broadcast_arrays(
        *(np.atleast_1d(np.asarray(x, float)) for x in (speed, relative_speed, acceleration))
    )
    d = SafeDistance.of([policy] * v.size)(v.ravel(), vr.ravel(), a.ravel())
    return d.reshape(v.shape) if np.ndim(speed) else d[0]
