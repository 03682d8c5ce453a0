"""The radar: range and range rate to the target ahead, -1 when there is none in range."""

from __future__ import annotations

import numpy as np

from ._kernels import NO_TARGET, radar_batch

MAX_RANGE = 150.0  # m

__all__ = ["MAX_RANGE", "NO_TARGET", "radar"]


def radar(gap, relative_speed, present, max_range: float = MAX_RANGE):
    """Range (m) and range rate (m/s): ``-1`` and 0 where no target is within range.
    A target the host has run into is at range 0."""
    gap, vr, seen = np.broadcast_arrays(
        np.atleast_1d(np.asarray(gap, float)),
        np.atleast_1d(np.asarray(relative_speed, float)),
        np.atleast_1d(np.asarray(present, bool)),
    )
    gap, vr, seen = (np.ascontiguousarray(x) for x in (gap, vr, seen))
    rng, rate = np.empty(gap.size), np.empty(gap.size)
    radar_batch(gap, vr, seen, float(max_range), rng, rate)
    return rng, rate
