"""A closed-loop test: the host's start and set speed, and the vehicle ahead.

SI units (s, m, m/s). The lead follows a piecewise-linear speed profile (knots
``lead_times``, ``lead_speeds``, held after the last) and is in the host's lane over
[``lead_in``, ``lead_out``): a cut-in enters at ``lead_in`` ``lead_gap0`` ahead of the
host, a cut-out leaves at ``lead_out``. ``lead_gap0 < 0`` starts the lead at the safe
distance of the controller's policy.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class Scenario:
    name: str
    duration: float  # s
    speed0: float  # m/s
    set_speed: float  # m/s
    lead_times: list[float] = field(default_factory=lambda: [0.0])  # s
    lead_speeds: list[float] = field(default_factory=lambda: [0.0])  # m/s
    lead_gap0: float = 0.0  # m
    lead_in: float = np.inf  # s: in lane from
    lead_out: float = np.inf  # s: in lane until
    description: str = ""
    policy: str = "constant-time-gap"  # safe-distance policy of the host's ACC

    @property
    def has_lead(self) -> bool:
        return bool(np.isfinite(self.lead_in))
