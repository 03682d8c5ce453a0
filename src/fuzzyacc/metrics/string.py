"""String stability: does a disturbance grow from car to car down a platoon?

Per car k (1 = the first behind the head), on the samples where every car of the string
moves faster than ``MOVING`` (1 m/s; standstill gaps follow no time-gap law):

- the **spacing error** ``e_k = gap_k - d_k``, against the spacing policy car k runs:
  for our cars their safe distance as they computed it (``d_safe``); for recorded cars,
  whose policy is not published, the constant-time-gap line ``s0_k + h_k * v_k`` that
  fits their own gaps best (least squares: ``s0_k`` in m, ``h_k`` in s; reported for
  ours too). A fitted line is no stand-in for a known policy: over a run whose speed
  spans little it also fits the gap's lag behind the policy, and the first car's
  residual comes out the smallest of the string (behind a 2 m/s² brake pulse at
  20 m/s: 0.65 against the policy's 4.5), so ratios to it read as amplification where
  every car's error against its policy shrinks.
- ``l2`` = sqrt(sum e² dt) (m·s^0.5) and ``peak`` = max |e| (m); the same of the relative
  speed ``v_{k-1} - v_k`` (m/s), which needs no policy at all.
- the **amplification** from car k-1 to car k (k >= 2): ``l2_k / l2_{k-1}`` and
  ``peak_k / peak_{k-1}``. A string is L2 string stable on the run where every L2 ratio
  is at most 1 (``standards-and-peers``: ||e_i||2 <= ||e_{i-1}||2), and stable in peaks,
  the stricter sense, where every peak ratio is too.

The frequency test (:func:`frequency_response`) drives a platoon with a lead speed
``v0 + A sin(2 pi f t)`` and reads the amplitude of each car's speed at f by least
squares over the last half of the run; the gain from car k-1 to car k is their ratio
(the lead's amplitude A for k = 1).
"""

from __future__ import annotations

import numpy as np

from .batch import MOVING

SWEEP_SPEED = 20.0  # m/s: the lead's mean speed in the frequency test
SWEEP_AMPLITUDE = 1.0  # m/s
SWEEP_CYCLES = 8  # cycles of the slowest frequency ... (the gains read over the last half)
SWEEP_MIN_S = 60.0  # ... and at least this long
SWEEP_KNOTS_PER_CYCLE = 40


def fitted_policy(speed, gap) -> tuple[float, float]:
    """``(s0, h)`` of the line ``gap = s0 + h * speed`` fitting the samples best."""
    design = np.column_stack([np.ones_like(speed), speed])
    (s0, h), *_ = np.linalg.lstsq(design, gap, rcond=None)
    return float(s0), float(h)


def _norms(x, dt):
    return float(np.sqrt(np.sum(x**2) * dt)), float(np.abs(x).max()) if x.size else 0.0


def string_metrics(t, speeds, gaps, safe=None) -> dict:
    """Per-car figures and the car-to-car amplification of a string of cars.

    ``speeds`` (cars + 1, samples) with the head first, ``gaps`` (cars, samples): the
    gap of each follower to the car ahead; ``safe`` (cars, samples): each follower's
    spacing policy where it is known (our cars' ``d_safe``), else the fitted line;
    ``t`` evenly spaced (s). Ratios are lists with one entry per car after the first
    follower."""
    t = np.asarray(t, dtype=float)
    speeds = np.asarray(speeds, dtype=float)
    gaps = np.asarray(gaps, dtype=float)
    dt = float(t[1] - t[0])
    moving = np.all(speeds > MOVING, axis=0) & np.all(np.isfinite(gaps), axis=0)
    cars = []
    for k in range(1, speeds.shape[0]):
        v, g = speeds[k, moving], gaps[k - 1, moving]
        s0, h = fitted_policy(v, g) if v.size >= 2 else (np.nan, np.nan)
        policy = s0 + h * v if safe is None else np.asarray(safe, dtype=float)[k - 1, moving]
        e_l2, e_peak = _norms(g - policy, dt)
        r_l2, r_peak = _norms(speeds[k - 1, moving] - v, dt)
        cars.append(
            {
                "car": k,
                "fitted_standstill_m": s0,
                "fitted_time_gap_s": h,
                "spacing_error_l2": e_l2,
                "spacing_error_peak_m": e_peak,
                "relative_speed_l2": r_l2,
                "relative_speed_peak_ms": r_peak,
            }
        )

    def ratios(key):
        with np.errstate(divide="ignore", invalid="ignore"):
            return [float(np.float64(cars[k][key]) / cars[k - 1][key]) for k in range(1, len(cars))]

    return {
        "cars": cars,
        "moving_s": float(moving.sum() * dt),
        "l2_ratio": ratios("spacing_error_l2"),
        "peak_ratio": ratios("spacing_error_peak_m"),
        "relative_speed_l2_ratio": ratios("relative_speed_l2"),
        "relative_speed_peak_ratio": ratios("relative_speed_peak_ms"),
    }


def damps(metrics: dict) -> bool:
    """Whether no L2 ratio exceeds 1: the string damps the head's disturbances."""
    return bool(all(r <= 1.0 for r in metrics["l2_ratio"]))


def sinusoid_amplitude(t, x, frequency: float) -> float:
    """Amplitude at ``frequency`` (Hz) of ``x`` by least squares (with a mean term)."""
    from ..vehicle.identify import phasor

    return abs(phasor(t, x, frequency))


def sweep_duration(frequency: float) -> float:
    return max(SWEEP_MIN_S, SWEEP_CYCLES / frequency)


def sinusoid_lead(frequency: float, duration: float):
    """Knots ``(t, v)`` of the frequency test's lead speed."""
    step = 1.0 / (SWEEP_KNOTS_PER_CYCLE * frequency)
    t = np.arange(0.0, duration + step, step)
    return t, SWEEP_SPEED + SWEEP_AMPLITUDE * np.sin(2 * np.pi * frequency * t)


def frequency_response(
    frequencies,
    cars: int = 4,
    controllers=("fuzzy-pid", "pid"),
    policy: str = "constant-time-gap",
    **options,
):
    """Car-to-car speed gain against frequency: a DataFrame with ``controller``,
    ``frequency_hz``, ``car`` (k: the gain from car k-1 to car k, 0 the lead) and
    ``gain``. ``options``: :func:`fuzzyacc.sim.simulate`'s."""
    import pandas as pd

    from ..scenario.scenario import Scenario
    from ..sim.platoon import simulate_platoons

    heads = []
    for f in frequencies:
        duration = sweep_duration(f)
        t, v = sinusoid_lead(f, duration)
        heads.append(
            Scenario(
                f"sine-{f:.4g}Hz",
                duration,
                SWEEP_SPEED,
                SWEEP_SPEED + 10.0,
                list(t),
                list(v),
                -1.0,
                0.0,
                policy=policy,
            )
        )
    starts = [[(SWEEP_SPEED, -1.0)] * cars for _ in heads]
    rows = []
    for controller in controllers:
        frame = simulate_platoons(heads, starts, controller=controller, **options)
        for f, head in zip(frequencies, heads, strict=True):
            runs = frame[frame["platoon"] == head.name]
            amp = SWEEP_AMPLITUDE
            for k in range(1, cars + 1):
                car = runs[runs["car"] == k]
                late = car["t"].to_numpy() >= head.duration / 2
                t = car["t"].to_numpy()[late]
                now = sinusoid_amplitude(t, car["speed"].to_numpy()[late], f)
                rows.append(
                    {"controller": controller, "frequency_hz": f, "car": k, "gain": now / amp}
                )
                amp = now
    return pd.DataFrame(rows)
