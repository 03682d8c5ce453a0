"""Linguistic hedges, applied to a membership degree (fuzzylite's set)."""

from __future__ import annotations

import numpy as np

HEDGES = {
    "not": lambda y: 1.0 - y,
    "very": lambda y: y * y,
    "somewhat": np.sqrt,
    "extremely": lambda y: np.where(y <= 0.5, 2 * y * y, 1 - 2 * (1 - y) ** 2),
    "seldom": lambda y: np.where(y <= 0.5, np.sqrt(0.5 * y), 1 - np.sqrt(0.5 * (1 - y))),
    "any": np.ones_like,
}
