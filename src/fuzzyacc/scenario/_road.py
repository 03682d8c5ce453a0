"""Compiled plan-view geometry, per row: where a station of the road is, where a vehicle
is across it, and what a radar on the host sees of it (:mod:`.road` builds the arrays,
the closed loop calls these)."""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from .._numeric import inline, jit, kernel, prange_only

#: the spacing of the centreline samples (m): the cubic interpolation between them is
#: exact to about ``SAMPLE_M**4 * kappa**3 / 384`` (1e-7 m at 125 m radius)
SAMPLE_M = 2.0
#: the largest angle (rad) whose cosine and sine :func:`cos_sin` takes from the series
#: (their error there below 1e-13)
SERIES_ANGLE = 0.2
#: how often (samples) :func:`plan_view` takes the heading's cosine and sine from the
#: library rather than by the angle sum from the sample before (their error then adds
#: up to about 1e-15 at radii from 20 m, 7e-13 at the least, 10 m)
RESYNC = 32
# 3-point Gauss-Legendre on [0, 1]: exact for polynomials of degree 5
_GL_X = (0.5 - 0.5 * math.sqrt(0.6), 0.5, 0.5 + 0.5 * math.sqrt(0.6))
_GL_W = (5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0)


@inline
def cos_sin(d):
    """Cosine and sine of ``d`` (rad): by their series up to :data:`SERIES_ANGLE` (the
    small turns of the geometry and of a radar's bearing noise: no call to a
    trigonometric function), else by the library's."""
    if abs(d) > SERIES_ANGLE:
        return math.cos(d), math.sin(d)
    d2 = d * d
    c = 1.0 - d2 * (0.5 - d2 * (1.0 / 24.0 - d2 * (1.0 / 720.0 - d2 / 40320.0)))
    sn = d * (1.0 - d2 * (1.0 / 6.0 - d2 * (1.0 / 120.0 - d2 * (1.0 / 5040.0 - d2 / 362880.0))))
    return c, sn


@inline
def _heading(xs, ks, theta, half_slope, k, s):
    """Heading (rad) at station ``s`` within the curvature segment from knot ``k``
    (heading ``theta[k]`` there, half the curvature's slope ``half_slope[k]``; the last
    knot's segment runs straight on)."""
    if k == xs.shape[0] - 1:
        return theta[k]
    ds = s - xs[k]
    return theta[k] + ds * (ks[k] + half_slope[k] * ds)


@kernel
def plan_view(xs, ks, s0, out):
    """Fill ``out`` (n, 5) with the reference line's samples every :data:`SAMPLE_M` from
    station ``s0`` (a knot): x, y (m), heading (rad), its cosine and sine. The heading
    is the exact integral of the piecewise-linear curvature ``ks`` at knots ``xs``; the
    position its cosine's and sine's integrals, by Gauss-Legendre on each piece between
    samples and knots (the heading a quadratic there: exact to rounding). The heading's
    cosine and sine come by the angle sum from the sample before, from the library's
    every :data:`RESYNC` samples."""
    m = xs.shape[0]
    theta = np.zeros(m)
    half_slope = np.zeros(m)  # each segment's, once: not a division per point
    for k in range(1, m):
        theta[k] = theta[k - 1] + 0.5 * (ks[k] + ks[k - 1]) * (xs[k] - xs[k - 1])
        span = xs[k] - xs[k - 1]
        half_slope[k - 1] = 0.5 * (ks[k] - ks[k - 1]) / span if span > 0.0 else 0.0
    k = 0
    while k < m - 1 and xs[k + 1] <= s0:
        k += 1
    x, y = s0, 0.0
    a = s0
    th0 = _heading(xs, ks, theta, half_slope, k, s0)  # the heading at the sample before
    c0, s_0 = math.cos(th0), math.sin(th0)
    for i in range(out.shape[0]):
        b = s0 + i * SAMPLE_M
        while a < b:  # the pieces up to the sample, split at the knots
            end = min(b, xs[k + 1]) if k < m - 1 else b
            w = end - a
            for g in range(3):  # the turn from the sample before is small: the series
                c, sn = cos_sin(_heading(xs, ks, theta, half_slope, k, a + _GL_X[g] * w) - th0)
                x += _GL_W[g] * w * (c0 * c - s_0 * sn)
                y += _GL_W[g] * w * (s_0 * c + c0 * sn)
            a = end
            if k < m - 1 and a >= xs[k + 1]:
                k += 1
        th = _heading(xs, ks, theta, half_slope, k, b)
        if i % RESYNC == 0:
            c0, s_0 = math.cos(th), math.sin(th)
        else:  # the turn since the sample before is small: the series
            c, sn = cos_sin(th - th0)
            c0, s_0 = c0 * c - s_0 * sn, s_0 * c + c0 * sn
        th0 = th
        out[i, 0] = x
        out[i, 1] = y
        out[i, 2] = th
        out[i, 3] = c0
        out[i, 4] = s_0


def _plan_views(xs, ks, knot_first, s0, first, out):
    """:func:`plan_view` for many roads at once, one per row, on all threads: row ``r``'s
    curvature knots are ``xs, ks[knot_first[r]:knot_first[r + 1]]``, its samples
    ``out[first[r]:first[r + 1]]`` from station ``s0[r]`` (none for a straight road)."""
    for r in nb.prange(s0.shape[0]):
        if first[r + 1] > first[r]:
            lo, hi = knot_first[r], knot_first[r + 1]
            plan_view(xs[lo:hi], ks[lo:hi], s0[r], out[first[r] : first[r + 1]])


plan_views = jit(parallel=prange_only())(_plan_views)


@inline
def centre_at(cl, lo, hi, s0, s):
    """Position (m), unit tangent and curvature (1/m) of the reference line at station
    ``s`` from the row's samples ``cl[lo:hi]`` (x, y, heading, its cosine and sine,
    every ``SAMPLE_M`` from ``s0``): cubic Hermite between samples (their tangents give
    the slopes), the heading linear between them (its cosine and sine by the angle sum,
    the small angle's by their series: no call to a trigonometric function), straight
    beyond them. Without samples the road is straight: ``(s, 0, 1, 0, 0)``."""
    n = hi - lo
    if n == 0:
        return s, 0.0, 1.0, 0.0, 0.0
    u = (s - s0) / SAMPLE_M
    if u <= 0.0 or u >= n - 1:  # straight before and after the curved stretch
        e = lo if u <= 0.0 else hi - 1
        ds = s - (s0 + (e - lo) * SAMPLE_M)
        return cl[e, 0] + ds * cl[e, 3], cl[e, 1] + ds * cl[e, 4], cl[e, 3], cl[e, 4], 0.0
    i = int(u)
    w = u - i
    a = lo + i
    w2 = w * w
    w3 = w2 * w
    h00 = 2.0 * w3 - 3.0 * w2 + 1.0
    h10 = (w3 - 2.0 * w2 + w) * SAMPLE_M
    h01 = -2.0 * w3 + 3.0 * w2
    h11 = (w3 - w2) * SAMPLE_M
    x = h00 * cl[a, 0] + h10 * cl[a, 3] + h01 * cl[a + 1, 0] + h11 * cl[a + 1, 3]
    y = h00 * cl[a, 1] + h10 * cl[a, 4] + h01 * cl[a + 1, 1] + h11 * cl[a + 1, 4]
    turn = cl[a + 1, 2] - cl[a, 2]  # at most SAMPLE_M / the least radius: 0.2 rad
    c, sn = cos_sin(w * turn)
    tx = cl[a, 3] * c - cl[a, 4] * sn
    ty = cl[a, 4] * c + cl[a, 3] * sn
    return x, y, tx, ty, turn / SAMPLE_M


@inline
def lateral_at(lat_t, lat_d, q, t):
    """Lateral offset (m, left of the reference line) and its rate (m/s) of vehicle
    ``q`` at ``t``: held at its knots, moving between two knots along a quintic (the
    minimum-jerk lane change: no step in speed or acceleration at either end)."""
    last = lat_t.shape[1] - 1
    k = 0
    while k < last and lat_t[q, k + 1] <= t:
        k += 1
    if k == last or t <= lat_t[q, k]:
        return lat_d[q, k], 0.0
    span = lat_t[q, k + 1] - lat_t[q, k]
    if span <= 0.0:
        return lat_d[q, k + 1], 0.0
    u = (t - lat_t[q, k]) / span
    step = lat_d[q, k + 1] - lat_d[q, k]
    shape = u * u * u * (10.0 + u * (-15.0 + 6.0 * u))
    slope = 30.0 * u * u * (1.0 - u) * (1.0 - u) / span
    return lat_d[q, k] + step * shape, step * slope


@inline
def radar_frame(cl, lo, hi, s0, x, mount_x, mount_y):
    """Where a radar ``mount_x`` ahead of and ``mount_y`` left of the front bumper's
    centre of a host at station ``x`` is (m) and where it points (unit vector), on a
    curved stretch of road (:func:`seen_from` takes it once per host and step)."""
    hx, hy, tx, ty, _ = centre_at(cl, lo, hi, s0, x)
    return hx + mount_x * tx - mount_y * ty, hy + mount_x * ty + mount_y * tx, tx, ty


@inline
def seen_from(cl, lo, hi, s0, x, v, mount_x, mount_y, rx, ry, tx, ty, s_q, d_q, v_q, dd_q):
    """Range (m), range rate (m/s) and position ahead and left of the radar (m) of a
    point at station ``s_q`` and offset ``d_q`` moving at ``v_q`` along (stations per
    second: on a curve a point off the reference line moves ``1 - kappa d_q`` times as
    fast) and ``dd_q`` across the road, seen by a radar ``mount_x`` ahead of and
    ``mount_y`` left of the front bumper's centre of a host at station ``x`` driving at
    ``v`` along the reference line; ``rx, ry, tx, ty`` the radar's frame on a curved
    road (:func:`radar_frame`). Then the road at the point: its unit tangent and
    curvature (1/m), for :func:`lane_offset`.

    On a straight road (no samples) this is exact and cheap: a point straight ahead is
    at range ``s_q - x`` and closes at ``v_q - v``. On a curve the point comes from the
    centreline (:func:`centre_at`)."""
    if hi == lo:
        dx = s_q - x - mount_x
        dy = d_q - mount_y
        if dy == 0.0:  # straight ahead (a road of one line): the gap itself
            return abs(dx), v_q - v, dx, dy, 1.0, 0.0, 0.0
        rng = math.sqrt(dx * dx + dy * dy)  # not hypot: no overflow here, half the time
        return rng, (v_q - v) * (dx / rng) + dd_q * (dy / rng), dx, dy, 1.0, 0.0, 0.0
    qx, qy, qtx, qty, qk = centre_at(cl, lo, hi, s0, s_q)
    nx, ny = -qty, qtx
    px = qx + d_q * nx - rx
    py = qy + d_q * ny - ry
    rng = math.sqrt(px * px + py * py)
    dx = px * tx + py * ty  # in the radar's frame
    dy = -px * ty + py * tx
    if rng == 0.0:
        return 0.0, v_q - v, dx, dy, qtx, qty, qk
    along = v_q * (1.0 - qk * d_q)
    vx = along * qtx + dd_q * nx - v * tx
    vy = along * qty + dd_q * ny - v * ty
    return rng, (px * vx + py * vy) / rng, dx, dy, qtx, qty, qk


@inline
def out_of_sight(kmax, x, s_q, reach, max_range):
    """Whether a point at station ``s_q``, at most ``reach`` (m) from the reference line
    there plus from the host's radar to the line at its station ``x``, is certainly
    beyond a radar's range ``max_range`` (m) or behind it, on a road whose curvature is
    at most ``kmax`` (1/m): without a centreline lookup, for the vehicles a radar cannot
    see (:func:`seen_from` then need not run; its result would be out of view).

    Between stations ``L`` apart whose heading turns by at most ``a = kmax L`` (at most
    a half turn), the line's chord is at least that of the arc of curvature ``kmax``
    (Schur's comparison theorem), ``2 sin(a / 2) / kmax >= L (1 - a**2 / 24)``, and a
    point behind lies at least ``sin(a) / kmax >= L (1 - a**2 / 6)`` behind the radar
    along its heading. The reach is widened by the centreline lookup's own error: its
    heading, linear between samples, is off by at most ``kmax SAMPLE_M / 2`` (rad), and
    its positions by micrometres (a metre allowed)."""
    span = abs(s_q - x)
    a = kmax * span
    if a > math.pi:  # the road may turn back towards the radar
        return False
    off = 0.5 * kmax * SAMPLE_M  # the lookup's heading error (rad)
    reach = reach * (1.0 + 2.0 * off) + off * span + 1.0
    if span * (1.0 - a * a / 24.0) > max_range + reach:
        return True
    return s_q < x and span * (1.0 - a * a / 6.0) > reach


@inline
def lane_offset(tx, ty, qtx, qty, qk, d_q, ex, ey):
    """Lateral offset (m, left positive) from the reference line (the host's lane
    centre) of a report ``ex`` ahead and ``ey`` left (in the frame of a radar pointing
    along ``tx, ty``) of a point at offset ``d_q`` where the road's tangent is
    ``qtx, qty`` and its curvature ``qk`` (:func:`seen_from`): the report's distance
    from the road's osculating circle there (exact on arcs and straights; on a
    clothoid wrong by the curvature's change over the report's error along the road,
    micrometres for a noisy bearing)."""
    wx = ex * tx - ey * ty  # the report's error in the plan
    wy = ex * ty + ey * tx
    return path_offset(wx * qtx + wy * qty, d_q - wx * qty + wy * qtx, qk)


@inline
def path_offset(x, y, kappa):
    """Lateral offset (m, left positive) of a point ``x`` ahead and ``y`` left of the
    host from its predicted path, the circle of curvature ``kappa`` (1/m) tangent to
    its heading: the signed distance to that circle, in a form that stays exact as
    ``kappa`` goes to 0 (then it is ``y``)."""
    return (2.0 * y - kappa * (x * x + y * y)) / (
        1.0 + math.sqrt((kappa * x) ** 2 + (1.0 - kappa * y) ** 2)
    )
