"""Fuzzy PIDs: a fuzzy engine schedules the gains of a PID, step by step.

``K = K0 + scale * dK`` for each of Kp, Ki, Kd, clipped to ``[gain_min, gain_max]``,
where ``dK`` is the engine's output for the two fuzzy inputs mapped onto its universe
by the input scales. The cruise controller (CC) acts on the speed error with the
classic fuzzy-PID tables; the following controller (FC) acts on the spacing deviation
with the paper's Figure 13 table. Settings in ``data/control/acc.yaml``.
"""

from __future__ import annotations

import numpy as np

from . import _kernels as K
from .settings import Controller

_TABLES: dict = {}  # (engine, points) -> (engine, table); the engine is kept alive with it


class FuzzyPID:
    """A gain-scheduled PID's settings and engine; ``fixed=True`` keeps the base gains
    (the plain PID baseline). The ACC steps it in compiled code (:mod:`._kernels`)."""

    def __init__(
        self,
        settings: Controller,
        engine,
        dt: float,
        u_min: float,
        u_max: float,
        fixed: bool = False,
    ):
        self.settings = settings
        self.engine = engine
        self.fixed = fixed
        s = settings
        row = np.zeros(K.KC_N)
        row[K.KC_S1], row[K.KC_S2] = s.input_scale
        row[K.KC_K0 : K.KC_K0 + 3] = s.base_gains
        row[K.KC_SC : K.KC_SC + 3] = s.output_scale
        row[K.KC_KMIN : K.KC_KMIN + 3] = s.gain_min
        row[K.KC_KMAX : K.KC_KMAX + 3] = s.gain_max
        # the controller's own command limits within the profile's
        row[K.KC_UMIN] = max(u_min, s.command_limits[0])
        row[K.KC_UMAX] = min(u_max, s.command_limits[1])
        row[K.KC_BAND] = s.integral_band
        row[K.KC_ALPHA] = dt / (s.derivative_filter + dt)
        for k, variable in enumerate(engine.inputs):
            row[K.KC_RANGE + 2 * k : K.KC_RANGE + 2 * k + 2] = variable.range
        row[K.KC_GLO : K.KC_GLO + 3], row[K.KC_GHI : K.KC_GHI + 3] = _gain_range(row, engine, fixed)
        self.row = row

    def table(self, points: int) -> np.ndarray:
        """The engine's outputs on a ``points`` x ``points`` grid over its two input
        universes, shape (points, points, 3): the gain table the closed loop may
        interpolate instead of evaluating the engine (``gain_table`` in the settings)."""
        key = (id(self.engine), points)
        if key not in _TABLES:
            axes = [np.linspace(*v.range, points) for v in self.engine.inputs]
            g1, g2 = np.meshgrid(*axes, indexing="ij")
            z = self.engine(np.column_stack([g1.ravel(), g2.ravel()]))
            _TABLES[key] = (self.engine, np.ascontiguousarray(z.reshape(points, points, -1)))
        return _TABLES[key][1]

    def gains(self, x1, x2):
        """(Kp, Ki, Kd) arrays for fuzzy inputs ``x1``, ``x2`` (physical units)."""
        x1, x2 = (
            np.ascontiguousarray(v)
            for v in np.broadcast_arrays(
                np.atleast_1d(np.asarray(x1, float)), np.atleast_1d(np.asarray(x2, float))
            )
        )
        kc = self.row[None, :]
        x = np.empty((x1.size, 2))
        K.universe_batch(kc, 0, x1, x2, x)
        dk = np.zeros((x.shape[0], 3)) if self.fixed else self.engine(x)
        out = np.empty_like(dk)
        K.gains_batch(kc, 0, np.ascontiguousarray(dk), not self.fixed, out)
        return out[:, 0], out[:, 1], out[:, 2]


def _gain_range(row, engine, fixed: bool):
    """Lowest and highest gains (Kp, Ki, Kd) the schedule can give: ``K0 + scale dK``,
    clipped, over the range of the engine's outputs. Known where the engine is on its
    grid path (centroids of triangles within the outer peaks; the default where no rule
    fires); otherwise -inf and +inf (the step then never leaves an engine out)."""
    k0, sc = row[K.KC_K0 : K.KC_K0 + 3], row[K.KC_SC : K.KC_SC + 3]
    kmin, kmax = row[K.KC_KMIN : K.KC_KMIN + 3], row[K.KC_KMAX : K.KC_KMAX + 3]
    grid = engine.plan.grid_ends()
    if fixed:
        ends = np.zeros((1, 3))
    elif grid is not None and len(engine.outputs) == 3:
        ends = grid  # outer peaks and the default; NaN (no default) spoils the range
    else:
        ends = np.full((1, 3), np.nan)
    if not np.isfinite(ends).all():
        return np.full(3, -np.inf), np.full(3, np.inf)
    # the kernel's own operations on each end, so that the range holds to the last bit
    gains = np.minimum(np.maximum(k0 + sc * ends, kmin), kmax)
    return gains.min(axis=0), gains.max(axis=0)
