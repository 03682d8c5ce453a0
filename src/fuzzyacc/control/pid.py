"""A PID with the parts a real one has, stepping a batch of loops at once.

- derivative on a first-order filtered measurement (no derivative kick on set-point
  steps), time constant ``tau_d``;
- output limits, with anti-windup by conditional integration: the integral does not grow
  while the output is saturated in the direction the error pushes;
- integral separation: the integral acts only while the error is within a band;
- bumpless transfer: :meth:`PID.track` sets the integral so that the controller's output
  equals the command actually applied, so it takes over from another controller without
  a jump.

Gains may be scalars or arrays over the batch, and may change every step (gain
scheduling, as the fuzzy PIDs do). The step is the compiled one the ACC runs
(:func:`._kernels.pid_update`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _kernels as K


@dataclass
class PIDState:
    """Per loop: integral term (output units), filtered measurement, its rate, and whether
    the filter has been initialised."""

    integral: np.ndarray
    filtered: np.ndarray
    rate: np.ndarray
    primed: np.ndarray

    @classmethod
    def zeros(cls, batch: int) -> PIDState:
        z = np.zeros(batch)
        return cls(z.copy(), z.copy(), z.copy(), np.zeros(batch, dtype=bool))


class PID:
    """``u = kp*e + I + kd*d(-measurement)/dt``, with ``I += ki*e*dt``.

    Parameters
    ----------
    dt : float
        Step (s).
    u_min, u_max : float or array
        Output limits.
    tau_d : float
        Time constant (s) of the measurement filter the derivative acts on.
    integral_band : float
        The integral acts only while ``|error|`` is within this band (integral
        separation); infinite by default.
    """

    def __init__(
        self,
        dt: float,
        u_min=-np.inf,
        u_max=np.inf,
        tau_d: float = 0.1,
        integral_band: float = np.inf,
    ):
        if not dt > 0 or not tau_d >= 0:
            raise ValueError("dt must be > 0 and tau_d >= 0")
        self.dt = dt
        self.u_min = u_min
        self.u_max = u_max
        self.alpha = dt / (tau_d + dt)  # exact enough: tau_d >> dt in practice
        self.integral_band = integral_band

    def step(self, state: PIDState, error, measurement, kp, ki, kd) -> np.ndarray:
        """Output for this step; updates ``state`` in place.

        ``error`` is set point minus measurement; the derivative uses ``-measurement`` so
        that a set-point step does not kick the output.
        """
        n = state.integral.shape[0]
        e, m, p, i, d, lo, hi = (
            np.ascontiguousarray(np.broadcast_to(np.asarray(x, float), (n,)))
            for x in (error, measurement, kp, ki, kd, self.u_min, self.u_max)
        )
        st = np.column_stack(
            [state.integral, state.filtered, state.rate, state.primed.astype(float)]
        )
        out = np.empty(n)
        K.pid_batch(st, e, m, p, i, d, self.dt, self.alpha, lo, hi, float(self.integral_band), out)
        state.integral, state.filtered, state.rate = (
            st[:, 0].copy(),
            st[:, 1].copy(),
            st[:, 2].copy(),
        )
        state.primed = st[:, 3] > 0.5
        return out

    def track(self, state: PIDState, applied, error, kp, kd=0.0) -> None:
        """Bumpless transfer: make the next output continue from ``applied``."""
        state.integral = np.asarray(applied, dtype=float) - kp * np.asarray(error) + kd * state.rate
