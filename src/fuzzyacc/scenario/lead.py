"""A lead vehicle driven by a speed profile, present in the host's lane over a window."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class Lead:
    """Per scenario (batch): speed profile knots ``times`` (s) and ``speeds`` (m/s),
    piecewise linear and held after the last knot; initial gap to the host (m, bumper to
    bumper); the window [``t_in``, ``t_out``) in which it is in the host's lane."""

    times: np.ndarray  # (B, K)
    speeds: np.ndarray  # (B, K)
    gap0: np.ndarray  # (B,)
    t_in: np.ndarray  # (B,)
    t_out: np.ndarray  # (B,)

    def speed(self, t: float) -> np.ndarray:
        return np.array([np.interp(t, tk, vk) for tk, vk in zip(self.times, self.speeds)])

    def distance(self, t: float) -> np.ndarray:
        """Distance travelled since t = 0 (m): exact for the piecewise-linear profile."""
        out = np.empty(len(self.times))
        for b, (tk, vk) in enumerate(zip(self.times, self.speeds)):
            knots = np.concatenate([[0.0], tk[(tk > 0) & (tk < t)], [t]])
            v = np.interp(knots, tk, vk)
            out[b] = np.sum(0.5 * (v[1:] + v[:-1]) * np.diff(knots))
        return out

    def present(self, t: float) -> np.ndarray:
        return (t >= self.t_in) & (t < self.t_out)
