"""A lead vehicle driven by a speed profile, present in the host's lane over a window."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ._kernels import lead_batch


@dataclass
class Lead:
    """Per scenario (batch): speed profile knots ``times`` (s, increasing, from 0) and
    ``speeds`` (m/s), piecewise linear and held after the last knot; initial gap to the
    host (m, bumper to bumper); the window [``t_in``, ``t_out``) in which it is in the
    host's lane."""

    times: np.ndarray  # (B, K)
    speeds: np.ndarray  # (B, K)
    gap0: np.ndarray  # (B,)
    t_in: np.ndarray  # (B,)
    t_out: np.ndarray  # (B,)
    travelled: np.ndarray = field(init=False, repr=False)  # (B, K) distance at each knot

    def __post_init__(self):
        self.times = np.ascontiguousarray(self.times, dtype=float)
        self.speeds = np.ascontiguousarray(self.speeds, dtype=float)
        seg = 0.5 * (self.speeds[:, 1:] + self.speeds[:, :-1]) * np.diff(self.times, axis=1)
        self.travelled = np.concatenate(
            [np.zeros((len(self.times), 1)), np.cumsum(seg, axis=1)], axis=1
        )

    def state(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Distance travelled since t = 0 (m) and speed (m/s) at ``t``, for every row:
        exact for the piecewise-linear profile."""
        dist, speed = np.empty(len(self.times)), np.empty(len(self.times))
        lead_batch(self.times, self.speeds, self.travelled, float(t), dist, speed)
        return dist, speed

    def speed(self, t: float) -> np.ndarray:
        return self.state(t)[1]

    def distance(self, t: float) -> np.ndarray:
        return self.state(t)[0]

    def present(self, t: float) -> np.ndarray:
        return (t >= self.t_in) & (t < self.t_out)
