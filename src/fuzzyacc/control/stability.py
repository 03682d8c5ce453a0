"""String stability of the following loop, linearised about steady following.

Car k follows car k-1 at the safe distance ``d0 + h v``; the FC's PID acts on the
spacing error ``E = d - d0 - h v``, with the gains the fuzzy engine schedules at
``E = 0, Vr = 0``, its derivative filtered with the time constant ``Tf``; the car
follows the command through the actuator's response ``L(s)``
(:mod:`fuzzyacc.vehicle.identify` measures it), the control step's hold adding half a
step of dead time. With ``P = Kp + Ki / s`` and ``D = Kd s / (Tf s + 1)`` the speed of
car k over that of car k-1 is, with the derivative on the range (on the range rate
``Vr`` alone: the shipped defaults)

    G(s) = (P + D) L / (s^2 + L (P (1 + h s) + D))

and with the derivative on the whole error (``dE/dt = Vr - h a``: the paper's), with
``C = P + D``,

    G(s) = C L / (s^2 + C L (1 + h s))

and the string is stable (small disturbances shrink from car to car, in every norm)
where ``|G(jw)| <= 1`` at every frequency. The analysis leaves out what is not linear:
the kinematic floor, the approach planner, the saturation and the gear shifts; a test
holds it against a simulated platoon.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .acc import ACC
from .settings import shipped_settings

#: angular frequencies of the analysis (rad/s): 0.001 to 3 Hz
OMEGA = 2 * np.pi * np.logspace(-3, np.log10(3.0), 1200)


@dataclass(frozen=True)
class LoopGains:
    """The FC's PID at steady following: ``kp`` (1/s²), ``ki`` (1/s³), ``kd`` (1/s),
    the derivative filter ``tf`` (s), the control step ``dt`` (s) and whether the
    derivative acts on the range (``on_range``) or on the error."""

    kp: float
    ki: float
    kd: float
    tf: float
    dt: float
    on_range: bool = False


def loop_gains(settings=None, scheduled: bool = True, dt: float = 0.02) -> LoopGains:
    """The following PID's gains at ``E = 0, Vr = 0`` (``scheduled=False``: the base
    gains, the fixed PID's)."""
    settings = settings or shipped_settings()
    acc = ACC([0.0], dt, settings=settings, scheduled=scheduled)
    kp, ki, kd = (float(g[0]) for g in acc.fc.gains(0.0, 0.0))
    f = settings.following
    return LoopGains(kp, ki, kd, f.derivative_filter, dt, f.derivative_on == "range")


def car_to_car(w, gains: LoopGains, time_gap: float, lag) -> np.ndarray:
    """``G(jw)`` of the module doc at angular frequencies ``w`` (rad/s); ``lag`` is the
    actuator's response at ``w`` (an array, or a callable of ``w``)."""
    w = np.asarray(w, dtype=float)
    s = 1j * w
    actuator = (lag(w) if callable(lag) else np.asarray(lag)) * np.exp(-s * gains.dt / 2)
    p = gains.kp + gains.ki / s
    d = gains.kd * s / (gains.tf * s + 1.0)
    if gains.on_range:
        return (p + d) * actuator / (s * s + actuator * (p * (1.0 + time_gap * s) + d))
    cl = (p + d) * actuator
    return cl / (s * s + cl * (1.0 + time_gap * s))


def peak(gains: LoopGains, time_gap: float, lag, w=OMEGA) -> tuple[float, float]:
    """The largest car-to-car gain (dB) and where (Hz)."""
    g = np.abs(car_to_car(w, gains, time_gap, lag))
    k = int(np.argmax(g))
    return float(20 * np.log10(g[k])), float(w[k] / (2 * np.pi))


def grid(gains: LoopGains, lags, time_gaps=(1.0, 1.5, 2.0)):
    """The peak gain over a grid of speeds (one actuator response each, ``lags``:
    objects with ``speed``, ``tau`` and ``model(w)``) and time gaps: a DataFrame with
    ``speed``, ``time_gap``, ``tau``, ``peak_db``, ``at_hz`` and ``stable`` (peak at
    most 0 dB)."""
    import pandas as pd

    rows = []
    for lag in lags:
        for h in time_gaps:
            db, hz = peak(gains, h, lag.model)
            rows.append({"speed": lag.speed, "time_gap": h, "tau": lag.tau, "peak_db": db,
                         "at_hz": hz, "stable": db <= 1e-6})  # fmt: skip
    return pd.DataFrame(rows)
