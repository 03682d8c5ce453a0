"""T-norms (AND, implication) and S-norms (OR, aggregation), element-wise on arrays.

Names are fuzzylite's; MATLAB's method names are accepted as aliases
(``min``, ``prod``, ``max``, ``probor``, ``sum``).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from .errors import FuzzyError

Norm = Callable[[np.ndarray, np.ndarray], np.ndarray]


def _hamacher_product(a, b):
    s = a + b - a * b
    return np.where(a + b != 0, a * b / np.where(s == 0, 1, s), 0.0)


def _hamacher_sum(a, b):
    p = a * b
    return np.where(p != 1, (a + b - 2 * p) / np.where(p == 1, 2, 1 - p), 1.0)


TNORMS: dict[str, Norm] = {
    "Minimum": np.minimum,
    "AlgebraicProduct": np.multiply,
    "BoundedDifference": lambda a, b: np.maximum(0.0, a + b - 1.0),
    "DrasticProduct": lambda a, b: np.where(np.maximum(a, b) == 1.0, np.minimum(a, b), 0.0),
    "EinsteinProduct": lambda a, b: a * b / (2.0 - (a + b - a * b)),
    "HamacherProduct": _hamacher_product,
    "NilpotentMinimum": lambda a, b: np.where(a + b > 1.0, np.minimum(a, b), 0.0),
}

SNORMS: dict[str, Norm] = {
    "Maximum": np.maximum,
    "AlgebraicSum": lambda a, b: a + b - a * b,
    "BoundedSum": lambda a, b: np.minimum(1.0, a + b),
    "DrasticSum": lambda a, b: np.where(np.minimum(a, b) == 0.0, np.maximum(a, b), 1.0),
    "EinsteinSum": lambda a, b: (a + b) / (1.0 + a * b),
    "HamacherSum": _hamacher_sum,
    "NilpotentMaximum": lambda a, b: np.where(a + b < 1.0, np.maximum(a, b), 1.0),
    "NormalizedSum": lambda a, b: (a + b) / np.maximum(1.0, a + b),
    "UnboundedSum": np.add,
}

ALIASES = {
    "min": "Minimum",
    "prod": "AlgebraicProduct",
    "product": "AlgebraicProduct",
    "max": "Maximum",
    "probor": "AlgebraicSum",
    "sum": "UnboundedSum",
}


def _resolve(name: str | None, table: dict[str, Norm], what: str) -> str | None:
    if name is None or name == "none":
        return None
    canon = ALIASES.get(name, ALIASES.get(name.lower(), name))
    if canon not in table:
        raise FuzzyError(f"unknown {what} '{name}'; expected one of {', '.join(table)}")
    return canon


def tnorm_name(name: str | None) -> str | None:
    """Canonical T-norm name (``None`` for no operator)."""
    return _resolve(name, TNORMS, "T-norm")


def snorm_name(name: str | None) -> str | None:
    """Canonical S-norm name (``None`` for no operator)."""
    return _resolve(name, SNORMS, "S-norm")


def tnorm(name: str) -> Norm:
    return TNORMS[tnorm_name(name)]


def snorm(name: str) -> Norm:
    return SNORMS[snorm_name(name)]
