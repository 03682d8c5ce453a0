"""A PID with the parts a real one has, stepping a batch of loops at once.

- derivative on a first-order filtered measurement (no derivative kick on set-point
  steps), time constant ``tau_d``;
- output limits, with anti-windup by conditional integration: the integral does not grow
  while the output is saturated in the direction the error pushes;
- bumpless transfer: :meth:`PID.track` sets the integral so that the controller's output
  equals the command actually applied, so it takes over from another controller without
  a jump.

Gains may be scalars or arrays over the batch, and may change every step (gain
scheduling, as the fuzzy PIDs do).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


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

    def __init__(self, dt: float, u_min=-np.inf, u_max=np.inf, tau_d: float = 0.1,
                 integral_band: float = np.inf):  # fmt: skip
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
        error = np.asarray(error, dtype=float)
        meas = np.asarray(measurement, dtype=float)
        previous = np.where(state.primed, state.filtered, meas)
        filtered = previous + self.alpha * (meas - previous)
        state.rate = np.where(state.primed, (filtered - previous) / self.dt, 0.0)
        state.filtered = filtered
        state.primed = np.ones_like(state.primed)
        p_and_d = kp * error - kd * state.rate
        # integral separation: integrate only near the set point, where it removes the
        # offset, not during large transients, where it would wind up and overshoot
        near = np.abs(error) <= self.integral_band
        candidate = state.integral + np.where(near, ki * error * self.dt, 0.0)
        u = p_and_d + candidate
        # conditional integration: hold the integral where it would push further into a limit
        high = (u > self.u_max) & (error > 0)
        low = (u < self.u_min) & (error < 0)
        state.integral = np.where(high | low, state.integral, candidate)
        return np.clip(p_and_d + state.integral, self.u_min, self.u_max)

    def track(self, state: PIDState, applied, error, kp, kd=0.0) -> None:
        """Bumpless transfer: make the next output continue from ``applied``."""
        state.integral = np.asarray(applied, dtype=float) - kp * np.asarray(error) + kd * state.rate
