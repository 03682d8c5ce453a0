"""The actuator's response, identified: how the car's acceleration follows a desired one.

The lower controller and the plant together (what the ACC commands through) are driven
with a small sinusoidal desired acceleration about a steady cruise, at frequencies from
0.02 to 3 Hz and at several speeds; the acceleration's phasor against the command's,
read by least squares over the second half of each run, is the measured response
``H(jw)``. It is not a simple lag: the lower controller's feedback lifts the gain a
little above 1 near 1 Hz with almost no phase lag below 0.4 Hz, which no first- or
second-order lag fits. So the analysis (:mod:`fuzzyacc.control.stability`) closes the
loop with the measured response itself, interpolated in log-frequency (magnitude in
dB and phase), 1 below the band (the lower controller's integral holds the static
gain) and its last value above it. ``tau`` reports the first-order lag with the same
phase at 1 Hz.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .model import DEFAULT_DT, Vehicle

FREQUENCIES = (0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0)  # Hz
AMPLITUDE = 0.3  # m/s²: small, about zero (the lower controller's switching band is inside it)
CYCLES = 6  # of each frequency, the first half left out ...
MIN_S = 20.0  # ... and at least this long
EVERY = 2  # plant steps a recorded sample (8 ms: 40 samples a cycle at 3 Hz)


@dataclass
class Lag:
    """The measured response at one speed (m/s): ``response`` at ``frequencies`` (Hz)."""

    speed: float
    frequencies: np.ndarray
    response: np.ndarray

    @property
    def tau(self) -> float:
        """The first-order time constant with the response's phase at 1 Hz (s)."""
        w = 2 * np.pi
        return float(np.tan(-np.angle(self.model(np.array([w]))[0])) / w)

    def model(self, w) -> np.ndarray:
        """The response at angular frequencies ``w`` (rad/s), interpolated."""
        f = np.log(np.asarray(w, dtype=float) / (2 * np.pi))
        knots = np.log(np.concatenate([[self.frequencies[0] / 10], self.frequencies]))
        h = np.concatenate([[1.0 + 0j], self.response])
        db = np.interp(f, knots, 20 * np.log10(np.abs(h)))
        phase = np.interp(f, knots, np.unwrap(np.angle(h)))
        return 10 ** (db / 20) * np.exp(1j * phase)


def phasor(t, x, frequency: float) -> complex:
    """``x``'s component at ``frequency`` (Hz), by least squares with a mean term, as the
    complex amplitude ``c`` of ``Re(c exp(jwt))``."""
    w = 2 * np.pi * frequency
    design = np.column_stack([np.ones_like(t), np.cos(w * t), np.sin(w * t)])
    (_, a, b), *_ = np.linalg.lstsq(design, x, rcond=None)
    return complex(a, -b)


def identify(car: Vehicle | None = None, speeds=(10.0, 20.0, 30.0), frequencies=FREQUENCIES,
             dt: float = DEFAULT_DT) -> list[Lag]:  # fmt: skip
    """The measured response at each of ``speeds`` (m/s), every run in one batch."""
    car = car or Vehicle()
    speeds = [float(v) for v in speeds]
    frequencies = np.asarray(frequencies, dtype=float)
    cases = [(v, f) for v in speeds for f in frequencies]
    duration = max(MIN_S, CYCLES / frequencies.min())
    n = round(duration / dt)
    t = (np.arange(n) + 1) * dt
    w = 2 * np.pi * np.array([f for _, f in cases])
    a_des = AMPLITUDE * np.sin(w[:, None] * t[None, :])
    state = car.cruising_state(len(cases), np.array([v for v, _ in cases]), dt=dt)
    run = car.follow(state, a_des, duration, dt=dt, every=EVERY)
    late = run.t >= duration / 2
    out = []
    for i, v in enumerate(speeds):
        rows = range(i * len(frequencies), (i + 1) * len(frequencies))
        h = np.array([phasor(run.t[late], run["acceleration"][k][late], cases[k][1])
                      / phasor(run.t[late], run["a_des"][k][late], cases[k][1])
                      for k in rows])  # fmt: skip
        out.append(Lag(v, frequencies, h))
    return out
