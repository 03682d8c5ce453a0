"""Fuzzy PIDs: a fuzzy engine schedules the gains of a PID, step by step.

``K = K0 + scale * dK`` for each of Kp, Ki, Kd, clipped to ``[gain_min, gain_max]``,
where ``dK`` is the engine's output for the two fuzzy inputs mapped onto its universe
by the input scales. The cruise controller (CC) acts on the speed error with the
classic fuzzy-PID tables; the following controller (FC) acts on the spacing deviation
with the paper's Figure 13 table. Settings in ``data/control/acc.yaml``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np

from ..fuzzy.io import builtin_engine
from . import _kernels as K
from .settings import acc_settings


@cache
def _shipped_engine(name: str):
    """Built-in engines, parsed once: the controllers only read them (their compiled
    plans), and a run builds a controller per batch."""
    return builtin_engine(name)


@dataclass(frozen=True)
class FuzzyPIDSettings:
    engine: str
    input_scale: tuple[float, float]
    base_gains: tuple[float, float, float]
    output_scale: tuple[float, float, float]
    integral_band: float = float("inf")
    gain_min: tuple[float, float, float] = (0.0, 0.0, 0.0)
    gain_max: tuple[float, float, float] = (float("inf"),) * 3
    command_limits: tuple[float, float] = (float("-inf"), float("inf"))

    @classmethod
    def shipped(cls, which: str) -> FuzzyPIDSettings:
        spec = acc_settings()[which]
        return cls(
            spec["engine"],
            tuple(spec["input_scale"]),
            tuple(spec["base_gains"]),
            tuple(spec["output_scale"]),
            float(spec.get("integral_band", "inf")),
            tuple(spec.get("gain_min", (0.0,) * 3)),
            tuple(spec.get("gain_max", (float("inf"),) * 3)),
            tuple(spec.get("command_limits", (float("-inf"), float("inf")))),
        )


class FuzzyPID:
    """A gain-scheduled PID's settings and engine; ``fixed=True`` keeps the base gains
    (the plain PID baseline). The ACC steps it in compiled code (:mod:`._kernels`)."""

    def __init__(
        self,
        settings: FuzzyPIDSettings,
        dt: float,
        u_min: float,
        u_max: float,
        tau_d: float = 0.1,
        fixed: bool = False,
    ):
        self.settings = settings
        self.engine = _shipped_engine(settings.engine)
        if self.engine.plan is None:
            raise ValueError(f"engine '{settings.engine}' has no compiled plan")
        self.fixed = fixed
        s = settings
        lo, hi = self.engine.inputs[0].range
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
        row[K.KC_ALPHA] = dt / (tau_d + dt)
        row[K.KC_LO], row[K.KC_HI] = lo, hi
        self.row = row

    def gains(self, x1, x2):
        """(Kp, Ki, Kd) arrays for fuzzy inputs ``x1``, ``x2`` (physical units)."""
        x1, x2 = np.broadcast_arrays(
            np.atleast_1d(np.asarray(x1, float)), np.atleast_1d(np.asarray(x2, float))
        )
        lo, hi = self.row[K.KC_LO], self.row[K.KC_HI]
        s1, s2 = self.settings.input_scale
        x = np.column_stack([np.clip(x1 * s1, lo, hi), np.clip(x2 * s2, lo, hi)])
        dk = np.zeros((x.shape[0], 3)) if self.fixed else self.engine(x)
        out = np.empty_like(dk)
        K.gains_batch(self.row[None, :], 0, np.ascontiguousarray(dk), not self.fixed, out)
        return out[:, 0], out[:, 1], out[:, 2]
