"""A lead vehicle driven by a speed profile, present in the host's lane over a window."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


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
    _travelled: np.ndarray = field(init=False, repr=False)  # (B, K) distance at each knot

    def __post_init__(self):
        seg = 0.5 * (self.speeds[:, 1:] + self.speeds[:, :-1]) * np.diff(self.times, axis=1)
        self._travelled = np.concatenate([np.zeros((len(self.times), 1)),
                                          np.cumsum(seg, axis=1)], axis=1)  # fmt: skip

    def state(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Distance travelled since t = 0 (m) and speed (m/s) at ``t``, for every row:
        exact for the piecewise-linear profile."""
        rows = np.arange(len(self.times))
        k = np.maximum((self.times <= t).sum(axis=1) - 1, 0)  # last knot at or before t
        nxt = np.minimum(k + 1, self.times.shape[1] - 1)
        t0, t1 = self.times[rows, k], self.times[rows, nxt]
        v0, v1 = self.speeds[rows, k], self.speeds[rows, nxt]
        span = t1 - t0
        slope = np.where(span > 0, (v1 - v0) / np.where(span > 0, span, 1.0), 0.0)
        dt = t - t0
        speed = v0 + slope * dt
        return self._travelled[rows, k] + v0 * dt + 0.5 * slope * dt * dt, speed

    def speed(self, t: float) -> np.ndarray:
        return self.state(t)[1]

    def distance(self, t: float) -> np.ndarray:
        return self.state(t)[0]

    def present(self, t: float) -> np.ndarray:
        return (t >= self.t_in) & (t < self.t_out)
