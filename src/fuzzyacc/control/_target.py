"""Compiled target selection and curve speed, per row: which of the radar's reports the
ACC follows, and how fast the road's bends let it drive (the closed loop calls these
for every controller).

Target selection, as a production ACC's tracker does it: each report's lateral offset
from the host's predicted path (the circle of the road's curvature at the host, which
an ideal yaw-rate sensor gives as yaw rate over speed) is low-pass filtered per track;
a track is in path while its filtered offset is within the half width, and the target
held keeps its place until its track is beyond the half width plus a margin (the
hysteresis: a noisy report neither loses nor swaps it). The nearest track in path is
the target: a vehicle that cuts in nearer takes over, one that leaves the path is
dropped once past the margin.
"""

from __future__ import annotations

import math

import numba as nb

_inline = nb.njit(cache=True, nogil=True, error_model="numpy", inline="always")


@_inline
def tracked(previous, report, weight, continued):
    """A track's filtered lateral offset (m) after ``report``: the report itself for a
    new track, else the exponential filter with ``weight`` (0..1] on the new report."""
    if not continued:
        return report
    return previous + weight * (report - previous)


@_inline
def in_path(offset, held, half_width, keep):
    """Whether a track at filtered lateral ``offset`` (m) from the predicted path is in
    path: within ``half_width``, or within ``half_width + keep`` for the target held."""
    return abs(offset) < (half_width + keep if held else half_width)


# curve speed parameters, per row: the driver's set speed (m/s), the lateral
# acceleration the ACC allows (m/s²), the deceleration it plans before a bend (m/s²),
# the time it aims to be at the bend's speed before reaching it (s), whether the road
# has bends at all, and the host's width (m)
CV_SET_SPEED, CV_LATERAL, CV_DECEL, CV_LEAD, CV_CURVED, CV_WIDTH, CV_N = range(7)


@_inline
def curve_speed(cv, b, xs, ks, x, v, kappa_here, k0):
    """The set speed (m/s) the bends of row ``b``'s road allow a host at station ``x``
    (m) driving at ``v``: the driver's, or less where a bend's radius at the allowed
    lateral acceleration limits it, now (``kappa_here``, 1/m) or ahead (the curvature
    knots ``xs, ks`` of the row after ``k0``, the last at or before ``x``), reached at
    the planned deceleration ``CV_LEAD`` seconds before the knot."""
    limit = cv[b, CV_SET_SPEED]
    lateral = cv[b, CV_LATERAL]
    if abs(kappa_here) > 0.0:
        limit = min(limit, math.sqrt(lateral / abs(kappa_here)))
    ahead_by = cv[b, CV_LEAD] * v
    braking = 2.0 * cv[b, CV_DECEL]
    least = math.inf  # the least square of a speed that a knot ahead allows
    for k in range(k0 if xs[b, k0] > x else k0 + 1, xs.shape[1]):
        room = max(xs[b, k] - x - ahead_by, 0.0)
        if braking * room >= min(least, limit * limit):
            break  # knots further on allow more: the knots are in order of station
        kappa = abs(ks[b, k])
        if kappa > 0.0 and xs[b, k] > x:
            least = min(least, lateral / kappa + braking * room)
    return min(limit, math.sqrt(least))
