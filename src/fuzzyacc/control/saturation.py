"""Saturation profiles of the desired acceleration: limits and jerk.

``paper``: [-3, +3] m/s², no jerk limit (the paper's Simulink saturation block).
``iso15622``: [-3.5, +2.0] m/s², jerk limited to 2.5 m/s³ above 20 m/s and 5 m/s³ below
5 m/s (linear between), as ISO 15622 / ISO 22179 are quoted (standards-and-peers.md).
Profiles are data (``data/control/acc.yaml``); a report says which one ran.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .settings import acc_settings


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
        v = np.asarray(speed, dtype=float)
        if np.isinf(self.jerk_low_speed) and np.isinf(self.jerk_high_speed):
            return np.full_like(v, np.inf)
        return np.interp(v, [self.speed_low, self.speed_high],
                         [self.jerk_low_speed, self.jerk_high_speed])  # fmt: skip

    def apply(self, a_des, previous, speed, dt: float) -> np.ndarray:
        """Limit ``a_des`` to the bounds and its change from ``previous`` to the jerk limit."""
        a = np.clip(np.asarray(a_des, dtype=float), self.a_min, self.a_max)
        step = self.jerk_limit(speed) * dt
        return np.clip(a, np.asarray(previous) - step, np.asarray(previous) + step)


def load_profiles() -> dict[str, SaturationProfile]:
    """The profiles shipped in ``data/control/acc.yaml``."""
    doc = acc_settings()["saturation"]
    return {name: SaturationProfile(name=name, **{k: float(v) for k, v in spec.items()})
            for name, spec in doc.items()}  # fmt: skip
