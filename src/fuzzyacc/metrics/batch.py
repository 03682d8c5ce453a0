"""The figures of a whole batch of runs at once, from the compiled loop's record.

The channels are arrays (B, N) sampled at ``t`` (N,) s, and ``n`` (B,) says how many
of each row's samples belong to its run (a batch runs as long as its longest scenario;
a row's samples past its own end are left out). A run also ends at its contact with the
vehicle ahead: the figures are those of its samples up to that one. One run is a batch of one:
:mod:`.run`, :mod:`.safety`, :mod:`.comfort` and :mod:`.tracking` take their figures
from :func:`figures`, so the suite, the reports and a tuner scoring thousands of runs a
generation get the same numbers, by the same compiled code (:mod:`._kernels`). The
definitions are in those modules' documentation; the constants are here.
"""

from __future__ import annotations

import numpy as np

from . import _kernels as K

ACCEL_WINDOW = 0.5  # s: the acceleration is the speed's change over this, centred
DECEL_WINDOW = 2.0  # s: ISO 15622 bounds automatic deceleration as a 2 s mean
LEAD_WINDOW = 0.5  # s: the lead's braking is its speed's change over this
TARGET_BAND_KMH = 1.0  # at the set speed within this
MOVING = 1.0  # m/s: a time gap counts only above this speed
SHORT_TIME_GAP = 0.8  # s: ISO 15622's least time gap
TOLERANCE = 0.01  # of the ISO limits: the rounding of the averages

FIGURES = K.FIGURES
#: the channels :func:`figures` reads, in the order of its ``cols``
CHANNELS = ("speed", "a_des", "gap", "d_safe", "lead_speed", "lead_id")


def _half(t, window: float) -> int:
    return max(1, round(window / 2 / (t[1] - t[0]))) if t.size > 1 else 1


def figures(t, record, cols, n, set_speed, decel_limit, iso, min_time_gap: float = SHORT_TIME_GAP,
            grace: float = 0.0) -> tuple[dict, np.ndarray, np.ndarray]:  # fmt: skip
    """Every figure of :data:`FIGURES` per row (a dict of (B,) arrays; NaN where a
    figure is undefined, 1.0/0.0 for yes/no), and the required deceleration of every
    sample (B, N). ``record`` (B, N, channels) holds the channels at ``cols``: speed
    (m/s), commanded acceleration (m/s²), gap (m, NaN: none), safe distance (m), lead
    speed (m/s), lead id. ``set_speed`` m/s, the speed the run aims at when cruising,
    one per row (B,) or per sample (B, N) (the record's ``set_speed``: on a road with
    bends, what they allow); ``decel_limit`` m/s², what the ACC may command (a takeover
    request beyond it), (B,) or (B, N); ``iso`` the ISO 15622 saturation
    profile; ``short_gap_after_grace_s`` counts the time under ``min_time_gap`` but
    within ``grace`` s of a vehicle moving in ahead (not the run's first)."""
    t = np.ascontiguousarray(np.asarray(t, dtype=np.float64))
    X = np.ascontiguousarray(record, dtype=np.float64)
    b = X.shape[0]
    C = np.zeros(K.C_N)
    C[K.C_ACCEL_HALF], C[K.C_DECEL_HALF] = _half(t, ACCEL_WINDOW), _half(t, DECEL_WINDOW)
    C[K.C_LEAD_HALF] = _half(t, LEAD_WINDOW)
    C[K.C_BAND_KMH], C[K.C_MOVING], C[K.C_SHORT_GAP] = TARGET_BAND_KMH, MOVING, SHORT_TIME_GAP
    C[K.C_MIN_GAP], C[K.C_GRACE], C[K.C_TOLERANCE] = min_time_gap, grace, TOLERANCE
    C[K.C_A_MIN], C[K.C_A_MAX] = iso.a_min, iso.a_max
    C[K.C_JLO], C[K.C_JHI] = iso.jerk_low_speed, iso.jerk_high_speed
    C[K.C_VLO], C[K.C_VHI] = iso.speed_low, iso.speed_high
    out = np.empty((b, K.F_N))
    need = np.zeros(X.shape[:2])
    request = np.zeros(X.shape[:2])
    row = np.broadcast_to
    avail = _rows(decel_limit, b, X.shape[1])
    vset = _rows(set_speed, b)  # one a run stays one: the kernel reads it at index 0
    K.figures_batch(t, X, np.asarray(cols, dtype=np.int64),
                    np.ascontiguousarray(row(n, b), np.int64),
                    vset, avail, C, out, need, request)  # fmt: skip
    return {name: out[:, k] for k, name in enumerate(FIGURES)}, need, request


def _rows(x, b: int, samples: int | None = None) -> np.ndarray:
    """``x``, one value per row (B,) or per sample (B, N), as ``b`` rows of one value
    or of its samples, or spread to ``samples`` a row where given."""
    x = np.atleast_1d(np.asarray(x, dtype=float))
    x = x[:, None] if x.ndim == 1 else x
    return np.ascontiguousarray(np.broadcast_to(x, (b, samples or x.shape[1])))


def smoothed(t, x, n, window: float) -> np.ndarray:
    """``x``'s rate (per s) over a centred window of ``window`` s: the change over the
    window divided by its length, windows shortened at each row's ends."""
    t = np.ascontiguousarray(np.asarray(t, dtype=np.float64))
    x = np.ascontiguousarray(np.atleast_2d(np.asarray(x, dtype=np.float64)))
    out = np.zeros(x.shape)
    n = np.ascontiguousarray(np.broadcast_to(n, x.shape[0]), np.int64)
    K.smooth_batch(t, x, n, _half(t, window), out)
    return out


def time_gap(speed, gap) -> np.ndarray:
    """Gap / speed (s) where a vehicle is in lane and the host moves faster than
    ``MOVING``; NaN elsewhere."""
    v = np.asarray(speed, dtype=float)
    gap = np.asarray(gap, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(np.isfinite(gap) & (v > MOVING), gap / v, np.nan)


def of_frame(frame, set_speed: float = np.nan, decel_limit=np.inf,
             iso=None) -> tuple[dict, np.ndarray, np.ndarray]:  # fmt: skip
    """:func:`figures` of one run's rows (columns of :func:`fuzzyacc.sim.simulate`) as
    scalars, its required deceleration and takeover request (N,); ``set_speed`` m/s for
    a frame without its own ``set_speed`` column (a recorded car's: a simulated run's
    column is the set speed it aimed at, the bends' where they allow less than the
    driver's); ``decel_limit`` m/s², one or per sample (N,); ``iso`` by default the
    shipped ISO 15622 profile (what a figure needs but is not given leaves only the
    figures that depend on it undefined)."""
    if iso is None:
        from ..control.saturation import load_profiles

        iso = load_profiles(None)["iso15622"]
    # a frame of the figures that need no time (the RMS errors) may come without it
    t = frame["t"].to_numpy(dtype=float) if "t" in frame else np.arange(len(frame), dtype=float)
    record = of_columns({c: frame[c] for c in CHANNELS if c in frame}, t.size)
    if "set_speed" in frame:
        set_speed = frame["set_speed"].to_numpy(dtype=float)
    got, need, request = figures(t, record, range(len(CHANNELS)), [t.size],
                                 np.atleast_1d(set_speed)[None, :],
                                 np.atleast_1d(decel_limit)[None, :], iso)  # fmt: skip
    return {k: x[0] for k, x in got.items()}, need[0], request[0]


def of_columns(columns: dict, size: int) -> np.ndarray:
    """A record (1, size, channels) of :data:`CHANNELS` from named columns (zeros for
    a missing one; NaN for a missing gap: no vehicle ahead, not a contact)."""
    out = np.zeros((1, size, len(CHANNELS)))
    out[0, :, CHANNELS.index("gap")] = np.nan
    for k, name in enumerate(CHANNELS):
        if name in columns:
            out[0, :, k] = np.asarray(columns[name], dtype=float)
    return out
