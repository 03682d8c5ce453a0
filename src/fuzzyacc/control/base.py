"""The interface every upper controller meets, and what a controller is built from.

A controller drives a batch of B cars: each control step :meth:`Controller.step` takes
what the radar and the car's own sensors report and returns the desired accelerations;
after it, ``d_safe``, ``following`` and ``holding`` say what it aimed at, for the
record. A controller may name more per-step figures of its own in ``channels`` (its
attributes of those names, (B,) each, are recorded too: the MPC's slack and solver
failures). One with a ``set_speed`` array ((B,) m/s, the speed it cruises at) has it
lowered by the loop ahead of and in bends; the built-in ones all have it.
:class:`Context` is everything a controller is built from (:mod:`.registry`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from .saturation import SaturationProfile, load_profiles
from .settings import DEFAULT_PROFILE


@runtime_checkable
class Controller(Protocol):
    """An upper controller for a batch of cars (module doc)."""

    def step(self, radar_range, range_rate, speed, acceleration) -> np.ndarray:
        """Desired acceleration (B,) m/s² from radar range (m; -1 where there is no
        target) and range rate (m/s) and the cars' speed (m/s) and acceleration (m/s²),
        (B,) each."""
        ...

    @property
    def d_safe(self) -> np.ndarray:
        """The gap (m) the last step aimed at, (B,) (NaN where none)."""
        ...

    @property
    def following(self) -> np.ndarray:
        """Where the last step followed a target (FC), (B,) bool."""
        ...

    @property
    def holding(self) -> np.ndarray:
        """Where the last step held the car at a standstill, (B,) bool."""
        ...


@dataclass(frozen=True)
class Context:
    """What a controller for a batch is built from.

    ``set_speed`` (B,) m/s the drivers' set speeds; ``dt`` (s) the control step;
    ``profile`` the saturation profile whose limits bind every controller; ``policy``
    the safe-distance policy per row (the ACC's; a peer keeps its own law, docs/peers.md);
    ``time_gap`` (B,) s the drivers' time-gap settings (NaN: the controller's own);
    ``settings`` the ACC's settings (:class:`.settings.ACCSettings`; None: shipped)."""

    set_speed: np.ndarray
    dt: float
    profile: str = DEFAULT_PROFILE
    policy: tuple[str, ...] | str = "constant-time-gap"
    time_gap: np.ndarray | None = None
    settings: object = None

    @property
    def limits(self) -> SaturationProfile:
        """The saturation profile's limits (``a_min``, ``a_max``, ...)."""
        return load_profiles(self.settings)[self.profile]
