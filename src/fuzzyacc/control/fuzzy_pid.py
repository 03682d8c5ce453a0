"""Fuzzy PIDs: a fuzzy engine schedules the gains of a PID, step by step.

``K = K0 + scale * dK`` for each of Kp, Ki, Kd, where ``dK`` is the engine's output for
the two fuzzy inputs mapped onto its universe by the input scales. The cruise controller
(CC) acts on the speed error with the classic fuzzy-PID tables; the following controller
(FC) acts on the spacing deviation with the paper's Figure 13 table. Settings in
``data/control/acc.yaml``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..fuzzy.io import builtin_engine
from .pid import PID, PIDState
from .settings import acc_settings


@dataclass(frozen=True)
class FuzzyPIDSettings:
    engine: str
    input_scale: tuple[float, float]
    base_gains: tuple[float, float, float]
    output_scale: tuple[float, float, float]
    integral_band: float = float("inf")

    @classmethod
    def shipped(cls, which: str) -> FuzzyPIDSettings:
        spec = acc_settings()[which]
        return cls(
            spec["engine"], tuple(spec["input_scale"]), tuple(spec["base_gains"]),
            tuple(spec["output_scale"]), float(spec.get("integral_band", "inf")),
        )  # fmt: skip  # fmt: skip


class FuzzyPID:
    """A gain-scheduled PID on a batch; ``fixed=True`` keeps the base gains (plain PID)."""

    def __init__(self, settings: FuzzyPIDSettings, dt: float, u_min: float, u_max: float,
                 tau_d: float = 0.1, fixed: bool = False):  # fmt: skip
        self.settings = settings
        self.engine = builtin_engine(settings.engine)
        self.pid = PID(dt, u_min, u_max, tau_d, settings.integral_band)
        self.fixed = fixed
        lo, hi = self.engine.inputs[0].range
        self._limit = (lo, hi)

    def gains(self, x1, x2):
        """(Kp, Ki, Kd) arrays for fuzzy inputs ``x1``, ``x2`` (physical units)."""
        k0 = np.asarray(self.settings.base_gains)
        if self.fixed:
            n = np.size(x1)
            return tuple(np.full(n, k) for k in k0)
        s1, s2 = self.settings.input_scale
        x = np.column_stack([np.clip(np.asarray(x1) * s1, *self._limit),
                             np.clip(np.asarray(x2) * s2, *self._limit)])  # fmt: skip
        dk = self.engine(x)
        k = k0 + np.asarray(self.settings.output_scale) * dk
        return k[:, 0], np.maximum(k[:, 1], 0.0), np.maximum(k[:, 2], 0.0)

    def step(self, state: PIDState, error, measurement, x1, x2) -> np.ndarray:
        kp, ki, kd = self.gains(x1, x2)
        return self.pid.step(state, error, measurement, np.maximum(kp, 0.0), ki, kd)
