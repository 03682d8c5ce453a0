"""Tracking figures: settling time and overshoot of the speed (cruise) or of the gap
against the safe distance (following).

- Settling time (s): the first time after which the error stays within its band until
  the end of the run; None if it never settles.
- Overshoot: the largest excursion of the error to the far side of zero from where it
  started (km/h for speed, m for spacing); where the error starts inside its band (the
  follow test starts settled), the largest excursion either way.

Bands: speed 1 km/h; spacing ``max(2 m, 5 % of the safe distance)``.

RMS errors (:func:`rms_errors`): of the gap against the safe distance while a vehicle is
in lane (m), of the speed against the set speed while none is (km/h).
"""

from __future__ import annotations

import numpy as np

from ..units import ms_to_kmh

SPEED_BAND_KMH = 1.0
SPACING_BAND_M = 2.0
SPACING_BAND_FRACTION = 0.05


def settling_time(t, error, band) -> float | None:
    """First time (s) after which ``|error| <= band`` holds to the end."""
    t = np.asarray(t, dtype=float)
    outside = np.nonzero(np.abs(np.asarray(error, dtype=float)) > np.asarray(band))[0]
    if outside.size == 0:
        return float(t[0])
    last = outside[-1]
    return None if last + 1 >= t.size else float(t[last + 1])


def overshoot(error, band) -> float:
    """Largest excursion past zero away from the starting side (see module doc)."""
    e = np.asarray(error, dtype=float)
    start = e[0]
    if abs(start) <= np.asarray(band).flat[0]:
        return float(np.abs(e).max())
    return float(max(0.0, (-np.sign(start) * e).max()))


def speed_tracking(t, speed, set_speed) -> dict:
    """Settling time (s) and overshoot (km/h) of the host's speed to its set speed."""
    err = ms_to_kmh(np.asarray(speed) - set_speed)
    return {
        "settling_time_s": settling_time(t, err, SPEED_BAND_KMH),
        "overshoot": overshoot(err, SPEED_BAND_KMH),
    }


def spacing_tracking(t, gap, d_safe) -> dict:
    """Settling time (s) and overshoot (m) of the gap to the safe distance, over the
    time a vehicle is in lane (None for both if there is no such time)."""
    gap, d_safe, t = (np.asarray(x, dtype=float) for x in (gap, d_safe, t))
    seen = np.isfinite(gap)
    if not seen.any():  # no vehicle ever in lane (one beside the host all along)
        return {"settling_time_s": None, "overshoot": None}
    err = (gap - d_safe)[seen]
    band = np.maximum(SPACING_BAND_M, SPACING_BAND_FRACTION * d_safe[seen])
    return {"settling_time_s": settling_time(t[seen], err, band), "overshoot": overshoot(err, band)}


def rms_errors(frame, set_speed: float, figures=None) -> dict:
    """``rms_spacing_error_m``: RMS of gap - safe distance while a vehicle is in lane;
    ``rms_speed_error_kmh``: RMS of speed - set speed while none is (cruise). None where
    the run has no such time; ``figures``: the run's :func:`.batch.of_frame`, where
    the caller has it already."""
    from . import batch as B
    from .run import picked

    got = (figures or B.of_frame(frame, set_speed))[0]
    return picked(got, ("rms_spacing_error_m", "rms_speed_error_kmh"))
