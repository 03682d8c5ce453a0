"""Compiled lead kinematics and radar, per row: what the closed-loop kernel and the
Python classes (:class:`.lead.Lead`, :func:`.radar.radar`) both call."""

from __future__ import annotations

import math

import numpy as np

from .._numeric import inline, kernel

NO_TARGET = -1.0


@inline
def knot_at(xs, b, x, k):
    """Index of row ``b``'s last knot at or before ``x`` (0 before the first), searched
    from ``k`` (the answer of the step before: along a run ``x`` only grows)."""
    last = xs.shape[1] - 1
    if k < 0 or xs[b, min(k, last)] > x:
        k = 0
    while k < last and xs[b, k + 1] <= x:
        k += 1
    return k


@inline
def lead_state(times, speeds, travelled, b, t, k):
    """Distance travelled since t = 0 (m) and speed (m/s) of row ``b``'s lead at ``t``,
    exact for its piecewise-linear profile (held after the last knot), and the index of
    the last knot at or before ``t``. ``k`` is where to start looking (times only grow
    in a run)."""
    k = knot_at(times, b, t, k)
    last = times.shape[1] - 1
    nxt = min(k + 1, last)
    span = times[b, nxt] - times[b, k]
    slope = (speeds[b, nxt] - speeds[b, k]) / span if span > 0.0 else 0.0
    dt = t - times[b, k]
    v0 = speeds[b, k]
    return travelled[b, k] + v0 * dt + 0.5 * slope * dt * dt, v0 + slope * dt, k


@inline
def radar_row(gap, relative_speed, present, max_range):
    """Range (m) and range rate (m/s) of a target in lane within range; (-1, 0) for none.
    A target the host has run into is at range 0."""
    if present and gap <= max_range:
        return max(gap, 0.0), relative_speed
    return NO_TARGET, 0.0


@kernel
def lead_batch(times, speeds, travelled, t, dist, speed):
    for b in range(times.shape[0]):
        dist[b], speed[b], _ = lead_state(times, speeds, travelled, b, t, 0)


@kernel
def radar_batch(gap, relative_speed, present, max_range, rng, rate):
    for b in range(gap.shape[0]):
        rng[b], rate[b] = radar_row(gap[b], relative_speed[b], present[b], max_range)


# radar model parameters, per row: its range (m), noise (m, m/s), dropout
# probability, latency (control steps), the seed of its noise; its field of view (the
# tangent of its half angle), that of its near-range beam and how far that reaches (m),
# its azimuth noise (rad) and mounting (m ahead of and left of the front bumper's
# centre); its tracker's in-path half width (m), the margin a held target keeps beyond
# it (m), the weight of a new lateral report in the track's filter, and its predicted
# path (PATH_LANE: the host's lane, as a map or a lane camera gives it; PATH_YAW_RATE:
# the circle of the host's yaw rate over its speed)
(RD_RANGE, RD_RANGE_NOISE, RD_RATE_NOISE, RD_DROPOUT, RD_LATENCY, RD_SEED, RD_FOV,
 RD_NEAR_FOV, RD_NEAR_RANGE, RD_AZIMUTH_NOISE, RD_MOUNT_X, RD_MOUNT_Y, RD_HALF_WIDTH,
 RD_KEEP, RD_FILTER, RD_PATH, RD_N) = range(17)  # fmt: skip
PATH_LANE, PATH_YAW_RATE = 0.0, 1.0


@inline
def in_view(rng, dx, dy, Rd, b):
    """Whether row ``b``'s radar sees a point at range ``rng`` (m), ``dx`` ahead and
    ``dy`` left of it (m): within its range and its beam, or within its near-range
    beam's reach and width (a point touching it always)."""
    if rng > Rd[b, RD_RANGE]:
        return False
    if rng == 0.0:
        return True
    wide = Rd[b, RD_NEAR_FOV] if rng <= Rd[b, RD_NEAR_RANGE] else 0.0
    return dx > 0.0 and abs(dy) <= dx * max(Rd[b, RD_FOV], wide)


_U53 = 1.0 / 9007199254740992.0  # 2**-53


@inline
def _mix(z):
    """splitmix64's finaliser: a bijective scramble of a 64-bit word."""
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return z ^ (z >> np.uint64(31))


@inline
def uniform(seed, step, channel):
    """A uniform number in (0, 1) that depends only on ``(seed, step, channel)``: the
    noise of a run does not depend on its place in a batch or on the threads."""
    z = _mix(np.uint64(seed) + np.uint64(0x9E3779B97F4A7C15))
    z = _mix(z ^ np.uint64(step))
    z = _mix(z ^ np.uint64(channel))
    return (float(z >> np.uint64(11)) + 0.5) * _U53


@inline
def normal(seed, step, channel):
    """A standard normal number (Box-Muller on two of :func:`uniform`'s channels)."""
    u1 = uniform(seed, step, 2 * channel)
    u2 = uniform(seed, step, 2 * channel + 1)
    return math.sqrt(-2.0 * math.log(u1)) * math.cos(2.0 * math.pi * u2)


#: how far apart the channels of :func:`normal_pair`'s successive draws are
_REDRAW = 1 << 20


@inline
def normal_pair(seed, step, channel):
    """Two independent standard normal numbers, by Marsaglia's polar method on two of
    :func:`uniform`'s channels (``2 channel`` and the next, as :func:`normal`'s), drawn
    again on channels :data:`_REDRAW` further on until the point falls inside the unit
    circle (in 1.27 draws on average): a logarithm and a square root for the pair, no
    trigonometric call."""
    c = 2 * channel
    while True:
        v1 = 2.0 * uniform(seed, step, c) - 1.0
        v2 = 2.0 * uniform(seed, step, c + 1) - 1.0
        r2 = v1 * v1 + v2 * v2
        if 0.0 < r2 < 1.0:
            f = math.sqrt(-2.0 * math.log(r2) / r2)
            return v1 * f, v2 * f
        c += _REDRAW


@inline
def sensed(rng, rate, Rd, b, step):
    """What the radar reports of a true range and range rate (m, m/s): gone with
    probability ``RD_DROPOUT``, else with Gaussian noise of the given standard deviations
    (the range never below 0). No target stays no target."""
    if rng < 0.0:
        return NO_TARGET, 0.0
    seed = int(Rd[b, RD_SEED])
    if Rd[b, RD_DROPOUT] > 0.0 and uniform(seed, step, 7) < Rd[b, RD_DROPOUT]:
        return NO_TARGET, 0.0
    if Rd[b, RD_RANGE_NOISE] > 0.0:
        rng = max(rng + Rd[b, RD_RANGE_NOISE] * normal(seed, step, 0), 0.0)
    if Rd[b, RD_RATE_NOISE] > 0.0:
        rate = rate + Rd[b, RD_RATE_NOISE] * normal(seed, step, 1)
    return rng, rate


@inline
def linear_at(xs, gs, b, x, k):
    """Row ``b``'s piecewise-linear function (knots ``xs``, values ``gs``, held beyond
    them) at ``x``, and the knot index to start from next: the road's grade (rise over
    run) or curvature (1/m) at a station (m)."""
    k = knot_at(xs, b, x, k)
    last = xs.shape[1] - 1
    if x <= xs[b, 0]:
        return gs[b, 0], k
    if k >= last:
        return gs[b, last], k
    span = xs[b, k + 1] - xs[b, k]
    w = (x - xs[b, k]) / span if span > 0.0 else 1.0
    return gs[b, k] + w * (gs[b, k + 1] - gs[b, k]), k


grade_at = linear_at
