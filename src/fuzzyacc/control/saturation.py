"""Saturation profiles of the desired acceleration: limits and jerk.

``paper``: [-3, +3] m/s², no jerk limit (the paper's Simulink saturation block).
``iso15622``: [-3.5, +2.0] m/s², jerk limited to 2.5 m/s³ above 20 m/s and 5 m/s³ below
5 m/s (linear between), as ISO 15622 / ISO 22179 are quoted (standards-and-peers.md).
Profiles are data (``data/control/acc.yaml``); a report says which one ran.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _kernels as K
from .settings import shipped_settings


@dataclass(frozen=True)
class SaturationProfile:
    """Acceleration limits (m/s²) and a speed-dependent jerk limit (m/s³; inf: none)."""

    name: str
    a_min: float
    a_max: float
    jerk_low_speed: float = np.inf  # at and below speed_low
    jerk_high_speed: float = np.inf  # at and above speed_high
    speed_low: float = 5.0
    speed_high: float = 20.0

    def jerk_limit(self, speed) -> np.ndarray:
        """Jerk limit (m/s³) at ``speed`` (m/s): linear between the two speeds."""
        v = np.asarray(speed, dtype=float)
        flat = np.ascontiguousarray(v.ravel())
        out = np.empty(flat.size)
        K.jerk_limit_batch(flat, self.jerk_low_speed, self.jerk_high_speed, self.speed_low,
                           self.speed_high, out)  # fmt: skip
        return out.reshape(v.shape) if v.ndim else out[0]

    def settings(self, g: np.ndarray) -> None:
        """Write the profile into a settings vector of :mod:`._kernels`."""
        g[K.G_AMIN], g[K.G_AMAX] = self.a_min, self.a_max
        g[K.G_JLO], g[K.G_JHI] = self.jerk_low_speed, self.jerk_high_speed
        g[K.G_VLO], g[K.G_VHI] = self.speed_low, self.speed_high

    def apply(self, a_des, previous, speed, dt: float) -> np.ndarray:
        """Limit ``a_des`` to the bounds and its change from ``previous`` to the jerk limit."""
        a = np.atleast_1d(np.asarray(a_des, dtype=float))
        n = a.size
        g = np.zeros(K.G_N)
        self.settings(g)
        g[K.G_DT] = dt
        out = np.empty(n)
        prev, v = (
            np.ascontiguousarray(np.broadcast_to(np.asarray(x, float), (n,)))
            for x in (previous, speed)
        )
        K.saturate_batch(np.ascontiguousarray(a), prev, v, g, out)
        return out if np.ndim(a_des) else out[0]


def load_profiles(settings=None) -> dict[str, SaturationProfile]:
    """The profiles of ``settings`` (:class:`.settings.ACCSettings`; the shipped ones by
    default)."""
    settings = settings or shipped_settings()
    return {
        name: SaturationProfile(name=name, **spec.model_dump())
        for name, spec in settings.saturation.items()
    }
