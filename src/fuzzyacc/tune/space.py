"""The search space: each tuned parameter mapped to [0, 1] (linearly, or on a log
scale), where the optimiser works, and back."""

from __future__ import annotations

import math

import numpy as np

from ..errors import FormatError


class Space:
    """The parameters ``{path: Parameter}`` of a tune file as the unit cube."""

    def __init__(self, parameters: dict):
        self.paths = list(parameters)
        self.params = [parameters[p] for p in self.paths]

    def __len__(self) -> int:
        return len(self.paths)

    def _ends(self, p) -> tuple[float, float]:
        return (math.log(p.min), math.log(p.max)) if p.log else (p.min, p.max)

    def values(self, u) -> dict:
        """The parameters' values at the point ``u`` of the cube (clipped into it)."""
        out = {}
        for path, p, x in zip(self.paths, self.params, np.clip(u, 0.0, 1.0), strict=True):
            lo, hi = self._ends(p)
            value = lo + float(x) * (hi - lo)
            out[path] = math.exp(value) if p.log else value
        return out

    def point(self, values: dict, where) -> np.ndarray:
        """The point of the cube where ``values`` (path: value) lie; each must lie
        within its range (a start outside it is an error naming the parameter)."""
        u = np.empty(len(self))
        for k, (path, p) in enumerate(zip(self.paths, self.params, strict=True)):
            v = values[path]
            if not p.min <= v <= p.max:
                raise FormatError(where, None, f"parameters.{path}: the start value {v:g} "
                                  f"lies outside [{p.min:g}, {p.max:g}]")  # fmt: skip
            lo, hi = self._ends(p)
            u[k] = ((math.log(v) if p.log else v) - lo) / (hi - lo)
        return u
