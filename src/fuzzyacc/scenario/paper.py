"""The paper's four simulation tests, with the set-up choices the paper leaves open.

- ``paper-cc-accel``: no lead; 50 km/h, set speed 100 km/h; 30 s.
- ``paper-cc-decel``: no lead; 100 km/h, set speed 80 km/h; 30 s.
- ``paper-fc-follow``: host at 30 km/h behind a lead at 30 km/h that goes to 90 km/h in
  three stages (ramps 5-15 s to 50, 20-30 s to 70, 35-45 s to 90 km/h), holds, slows to
  70 km/h from 55 to 60 s and holds; 70 s. [chosen] set speed 120 km/h, initial gap the
  safe distance at 30 km/h.
- ``paper-fc-cutin``: host cruising at 80 km/h (set speed 80 km/h); at 5 s a car at
  80 km/h cuts in 30 m ahead and keeps its speed; 35 s.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..units import kmh_to_ms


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


def _kmh(*v):
    return [float(x) for x in kmh_to_ms(v)]


PAPER = {
    "paper-cc-accel": Scenario("paper-cc-accel", 30.0, *_kmh(50, 100)),
    "paper-cc-decel": Scenario("paper-cc-decel", 30.0, *_kmh(100, 80)),
    "paper-fc-follow": Scenario(
        "paper-fc-follow", 70.0, *_kmh(30, 120),
        lead_times=[0, 5, 15, 20, 30, 35, 45, 55, 60, 70],
        lead_speeds=_kmh(30, 30, 50, 50, 70, 70, 90, 90, 70, 70),
        lead_gap0=-1.0, lead_in=0.0,  # gap0 -1: the safe distance at the start
    ),
    "paper-fc-cutin": Scenario(
        "paper-fc-cutin", 35.0, *_kmh(80, 80), lead_times=[0.0], lead_speeds=_kmh(80),
        lead_gap0=30.0, lead_in=5.0,  # the gap at the cut-in
    ),
}  # fmt: skip

#: The paper's reported figures, for the table beside ours (system.md).
REPORTED = {
    "paper-cc-accel": {"peak_speed_kmh": 100.6, "final_speed_kmh": 100.0, "max_accel": 1.69,
                       "time_to_target_s": 10.0},
    "paper-cc-decel": {"min_speed_kmh": 79.6, "final_speed_kmh": 80.0, "min_accel": -0.88},
    "paper-fc-follow": {"max_accel": 1.786, "min_accel": -0.581},
    "paper-fc-cutin": {"min_speed_kmh": 70.0, "final_gap_m": 79.19, "max_accel": 0.31,
                       "min_accel": -0.5},
}  # fmt: skip
