"""The radar: range and range rate to the target ahead, -1 when there is none in range."""

from __future__ import annotations

import numpy as np

NO_TARGET = -1.0


def radar(gap, relative_speed, present, max_range: float = 150.0):
    """Range (m) and range rate (m/s): ``-1`` and 0 where no target is within range."""
    gap = np.asarray(gap, dtype=float)
    seen = np.asarray(present) & (gap > 0) & (gap <= max_range)
    return np.where(seen, gap, NO_TARGET), np.where(seen, relative_speed, 0.0)
