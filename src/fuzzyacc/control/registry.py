"""The controllers by name, each behind the ACC's interface: ``step(radar_range,
range_rate, speed, acceleration) -> desired acceleration`` for a batch, and after each
step ``d_safe``, ``following`` and ``holding`` for the record.

``fuzzy-pid`` and ``pid`` are the paper's ACC and its fixed-gain baseline
(:class:`.acc.ACC`); ``sumo-acc`` and ``idm`` the peer laws of :mod:`.peers`, ``mpc`` the
openpilot-style MPC (:mod:`.mpc`). Every command goes to the same lower controller and
plant; the peers' commands are clipped to the saturation profile's acceleration limits
(the ACC applies its profile itself, jerk limit included; the MPC keeps them as
constraints).
"""

from __future__ import annotations

import numpy as np

from .acc import ACC
from .peers import IDM, SumoACC
from .saturation import load_profiles
from .settings import shipped_settings

CONTROLLERS = ("fuzzy-pid", "pid", "sumo-acc", "mpc", "idm")


class Clipped:
    """A peer law whose commands are held within ``[a_min, a_max]`` (m/s²)."""

    def __init__(self, law, a_min: float, a_max: float):
        self.law, self.a_min, self.a_max = law, a_min, a_max

    def step(self, radar_range, range_rate, speed, acceleration) -> np.ndarray:
        a = self.law.step(radar_range, range_rate, speed, acceleration)
        return np.clip(a, self.a_min, self.a_max)

    @property
    def d_safe(self) -> np.ndarray:
        return self.law.d_safe

    @property
    def following(self) -> np.ndarray:
        return self.law.following

    @property
    def holding(self) -> np.ndarray:
        return self.law.holding


def make_controller(
    name: str,
    set_speed,
    dt: float,
    profile: str = "paper",
    policy="constant-time-gap",
    time_gap=None,
    settings=None,
):
    """Controller ``name`` (one of :data:`CONTROLLERS`) for a batch of cars.

    ``set_speed`` (B,) m/s; ``dt`` the control step (s); ``profile`` the saturation
    profile whose limits bind every controller; ``policy`` the ACC's safe-distance
    policy; ``time_gap`` (B,) s the drivers' settings (NaN: each controller's own);
    ``settings`` the ACC's (:func:`.settings.load_settings`)."""
    if name in ("fuzzy-pid", "pid"):
        return ACC(set_speed, dt, profile, policy, name == "fuzzy-pid", settings, time_gap)
    limits = load_profiles(settings or shipped_settings())[profile]
    if name == "mpc":
        from .mpc import MPC

        return MPC(set_speed, dt, limits.a_min, limits.a_max, time_gap=time_gap)
    laws = {"sumo-acc": SumoACC, "idm": IDM}
    if name not in laws:
        raise ValueError(f"unknown controller {name!r}: one of {', '.join(CONTROLLERS)}")
    return Clipped(laws[name](set_speed, time_gap=time_gap), limits.a_min, limits.a_max)
