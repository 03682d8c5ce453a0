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

import numpy as np

from .._numeric import inline


@inline
def tracked(previous, report, weight, continued):
    """A track's filtered lateral offset (m) after ``report``: the report itself for a
    new track, else the exponential filter with ``weight`` (0..1] on the new report."""
    if not continued:
        return report
    return previous + weight * (report - previous)


@inline
def in_path(offset, held, half_width, keep):
    """Whether a track at filtered lateral ``offset`` (m) from the predicted path is in
    path: within ``half_width``, or within ``half_width + keep`` for the target held."""
    return abs(offset) < (half_width + keep if held else half_width)


# curve speed parameters, per row: the driver's set speed (m/s), the lateral
# acceleration the ACC allows (m/s²), the deceleration it plans before a bend (m/s²),
# the time it aims to be at the bend's speed before reaching it (s), whether the road
# has bends at all, and the host's width (m)
CV_SET_SPEED, CV_LATERAL, CV_DECEL, CV_LEAD, CV_CURVED, CV_WIDTH, CV_N = range(7)


@inline
def curve_speed(cv, b, xs, allow, first_least, x, v, kappa_here, k0):
    """The set speed (m/s) the bends of row ``b``'s road allow a host at station ``x``
    (m) driving at ``v``: the driver's, or less where a bend's radius at the allowed
    lateral acceleration limits it, now (``kappa_here``, 1/m) or ahead (the curvature
    knots ``xs`` of the row after ``k0``, the last at or before ``x``), reached at the
    planned deceleration ``CV_LEAD`` seconds before the knot.

    ``allow`` and ``first_least`` come from :func:`bend_tables`: the square of the speed
    each knot allows, and the knot from each on whose allowance plus the braking room
    to it is least. Knots within the lead distance have no room: their allowances
    count as they are; of those beyond, that one knot is the least whatever the host's
    station, since the room to every knot then differs by the same distance."""
    limit = cv[b, CV_SET_SPEED]
    lateral = cv[b, CV_LATERAL]
    if abs(kappa_here) > 0.0:
        limit = min(limit, math.sqrt(lateral / abs(kappa_here)))
    ahead_by = cv[b, CV_LEAD] * v
    least = math.inf  # the least square of a speed that a knot ahead allows
    k = k0 if xs[b, k0] > x else k0 + 1
    reach = x + ahead_by
    while k < xs.shape[1] and xs[b, k] <= reach:  # no room to brake before these
        least = min(least, allow[b, k])
        k += 1
    if k < xs.shape[1] and first_least[b, k] >= 0:
        j = first_least[b, k]
        least = min(least, allow[b, j] + 2.0 * cv[b, CV_DECEL] * (xs[b, j] - x - ahead_by))
    return min(limit, math.sqrt(least))


def bend_tables(cv, xs, ks):
    """The tables :func:`curve_speed` reads, for the rows' curvature knots ``xs, ks``
    (rows, knots) and curve speed parameters ``cv``: per knot, the square of the speed
    it allows (m²/s²; infinite on a straight), and the knot from it on whose allowance
    plus the braking room to it is least (-1 where none is a bend)."""
    with np.errstate(divide="ignore"):
        allow = cv[:, CV_LATERAL, None] / np.abs(ks)
    ranked = allow + 2.0 * cv[:, CV_DECEL, None] * xs  # the room less its common part
    first_least = np.full(xs.shape, -1, dtype=np.int64)
    best = np.full(xs.shape[0], math.inf)
    at = np.full(xs.shape[0], -1, dtype=np.int64)
    for k in range(xs.shape[1] - 1, -1, -1):
        better = ranked[:, k] < best
        best = np.where(better, ranked[:, k], best)
        at = np.where(better, k, at)
        first_least[:, k] = at
    return allow, first_least
