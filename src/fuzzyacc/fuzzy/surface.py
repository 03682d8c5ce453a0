"""Control surfaces: an engine evaluated on a grid of two of its inputs."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .engine import Engine
from .errors import FuzzyError


@dataclass
class Surface:
    """Outputs on a grid: ``x`` (nx,), ``y`` (ny,), ``z[name]`` (ny, nx)."""

    x_name: str
    y_name: str
    x: np.ndarray
    y: np.ndarray
    z: dict[str, np.ndarray]


def control_surface(
    engine: Engine,
    x_name: str | None = None,
    y_name: str | None = None,
    points: int = 61,
    fixed: dict[str, float] | None = None,
) -> Surface:
    """Evaluate ``engine`` on a ``points`` x ``points`` grid over two inputs' universes.

    Other inputs are held at ``fixed`` values (default: the middle of their universe).
    """
    names = engine.input_names
    x_name = x_name or names[0]
    y_name = y_name or (names[1] if len(names) > 1 else names[0])
    for n in (x_name, y_name):
        if n not in names:
            raise FuzzyError(f"engine '{engine.name}' has no input '{n}' (inputs: {names})")
    if points < 2:
        raise FuzzyError("a surface needs at least 2 points per axis")
    fixed = dict(fixed or {})
    ranges = {v.name: v.range for v in engine.inputs}
    x = np.linspace(*ranges[x_name], points)
    y = np.linspace(*ranges[y_name], points)
    gx, gy = np.meshgrid(x, y)
    inputs = {}
    for n in names:
        if n == x_name:
            inputs[n] = gx
        elif n == y_name:
            inputs[n] = gy
        else:
            inputs[n] = np.full_like(gx, fixed.get(n, 0.5 * sum(ranges[n])))
    return Surface(x_name, y_name, x, y, engine.evaluate(inputs))
