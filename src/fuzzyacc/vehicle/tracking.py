"""How well the lower controller and the plant follow a desired acceleration.

A grid of cases: the car holds its initial speed, then ``a_des`` steps (or ramps) to a
target. Each case is scored by the RMS acceleration error once ``settle`` seconds have
passed after the step, leaving out (and counting) what the car cannot or should not do
in the window: shift transients (from a shift's start to ``settle`` after its end), the
last metres before a standstill, and demands beyond what full throttle gives at that
speed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .model import DEFAULT_DT, Vehicle

HOLD = 3.0  # s of steady speed before the step
MIN_SPEED = 2.0  # m/s: below this the car is stopping or stopped
FEASIBLE = 0.9  # a demand is scored where it is at most this share of full throttle's


@dataclass
class TrackingResult:
    """Per case: initial speed (m/s), target (m/s²), shape, RMS error (m/s², NaN where
    nothing is left to score), and the scored, shift-excluded and infeasible seconds."""

    speed: np.ndarray
    target: np.ndarray
    shape: np.ndarray
    rms: np.ndarray
    scored_s: np.ndarray
    shift_s: np.ndarray
    infeasible_s: np.ndarray
    run: object

    def frame(self):
        import pandas as pd

        return pd.DataFrame(
            {
                "speed_kmh": self.speed * 3.6,
                "target": self.target,
                "shape": self.shape,
                "rms": self.rms,
                "scored_s": self.scored_s,
                "shift_excluded_s": self.shift_s,
                "infeasible_s": self.infeasible_s,
            }
        )


def tracking_grid(
    car: Vehicle | None = None,
    speeds_kmh=(10, 30, 50, 70, 90, 110, 130),
    targets=(-3, -2, -1, -0.5, 0.5, 1, 1.5, 2),
    duration: float = 3.0,
    ramp_s: float = 1.0,
    settle: float = 0.5,
    dt: float = DEFAULT_DT,
) -> TrackingResult:
    """Steps and ramps (over ``ramp_s``) to every target from every speed."""
    car = car or Vehicle()
    sp, tg, shape = [], [], []
    for s in speeds_kmh:
        for a in targets:
            for kind in ("step", "ramp"):
                sp.append(s / 3.6)
                tg.append(a)
                shape.append(kind)
    sp, tg, shape = np.array(sp), np.array(tg, dtype=float), np.array(shape)
    n_hold, n_test = round(HOLD / dt), round(duration / dt)
    t = (np.arange(n_hold + n_test) + 1) * dt
    ramp = np.where(shape[:, None] == "ramp", np.clip((t - HOLD) / ramp_s, 0, 1), 1.0)
    a_des = np.where(t > HOLD, tg[:, None] * ramp, 0.0)
    every = 4
    run = car.follow(
        car.initial_state(len(sp), sp, dt=dt), a_des, (n_hold + n_test) * dt, dt=dt, every=every
    )
    tr = run.t
    rms, scored, shifted, infeasible = (np.full(len(sp), np.nan) for _ in range(4))
    window = tr > HOLD + settle
    for b in range(len(sp)):
        gear = run["gear"][b]
        changes = tr[1:][np.diff(gear) != 0]
        near_shift = np.zeros_like(tr, dtype=bool)
        half = car.params.transmission.shift_time / 2
        for tc in changes:  # a shift starts half its time before the recorded change
            near_shift |= (tr >= tc - half - every * dt) & (tr <= tc + half + settle)
        v = run["speed"][b]
        want = run["a_des"][b]
        cannot = want > FEASIBLE * car.full_load_acceleration(v, gear)
        moving = v > MIN_SPEED
        ok = window & moving & ~near_shift & ~cannot
        err = run["acceleration"][b] - want
        rms[b] = np.sqrt(np.mean(err[ok] ** 2)) if ok.sum() > 0.25 / (every * dt) else np.nan
        scored[b] = ok.sum() * every * dt
        shifted[b] = (window & moving & near_shift).sum() * every * dt
        infeasible[b] = (window & moving & ~near_shift & cannot).sum() * every * dt
    return TrackingResult(sp, tg, shape, rms, scored, shifted, infeasible, run)
