"""Compiled plan-view geometry, per row: where a station of the road is, where a vehicle
is across it, and what a radar on the host sees of it (:mod:`.road` builds the arrays,
the closed loop calls these)."""

from __future__ import annotations

import math

import numba as nb

from .road import SAMPLE_M

_inline = nb.njit(cache=True, nogil=True, error_model="numpy", inline="always")


@_inline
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
    d = w * turn
    d2 = d * d
    c = 1.0 - d2 * (0.5 - d2 * (1.0 / 24.0 - d2 / 720.0))
    sn = d * (1.0 - d2 * (1.0 / 6.0 - d2 * (1.0 / 120.0 - d2 / 5040.0)))
    tx = cl[a, 3] * c - cl[a, 4] * sn
    ty = cl[a, 4] * c + cl[a, 3] * sn
    return x, y, tx, ty, turn / SAMPLE_M


@_inline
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


@_inline
def radar_frame(cl, lo, hi, s0, x, mount_x, mount_y):
    """Where a radar ``mount_x`` ahead of and ``mount_y`` left of the front bumper's
    centre of a host at station ``x`` is (m) and where it points (unit vector), on a
    curved stretch of road (:func:`seen_from` takes it once per host and step)."""
    hx, hy, tx, ty, _ = centre_at(cl, lo, hi, s0, x)
    return hx + mount_x * tx - mount_y * ty, hy + mount_x * ty + mount_y * tx, tx, ty


@_inline
def seen_from(cl, lo, hi, s0, x, v, mount_x, mount_y, rx, ry, tx, ty, s_q, d_q, v_q, dd_q):
    """Range (m), range rate (m/s) and position ahead and left of the radar (m) of a
    point at station ``s_q`` and offset ``d_q`` moving at ``v_q`` along (stations per
    second: on a curve a point off the reference line moves ``1 - kappa d_q`` times as
    fast) and ``dd_q`` across the road, seen by a radar ``mount_x`` ahead of and
    ``mount_y`` left of the front bumper's centre of a host at station ``x`` driving at
    ``v`` along the reference line; ``rx, ry, tx, ty`` the radar's frame on a curved
    road (:func:`radar_frame`).

    On a straight road (no samples) this is exact and cheap: a point straight ahead is
    at range ``s_q - x`` and closes at ``v_q - v``. On a curve the point comes from the
    centreline (:func:`centre_at`)."""
    if hi == lo:
        dx = s_q - x - mount_x
        dy = d_q - mount_y
        if dy == 0.0:  # straight ahead (a road of one line): the gap itself
            return abs(dx), v_q - v, dx, dy
        rng = math.hypot(dx, dy)
        return rng, (v_q - v) * (dx / rng) + dd_q * (dy / rng), dx, dy
    qx, qy, qtx, qty, qk = centre_at(cl, lo, hi, s0, s_q)
    nx, ny = -qty, qtx
    px = qx + d_q * nx - rx
    py = qy + d_q * ny - ry
    rng = math.hypot(px, py)
    dx = px * tx + py * ty  # in the radar's frame
    dy = -px * ty + py * tx
    if rng == 0.0:
        return 0.0, v_q - v, dx, dy
    along = v_q * (1.0 - qk * d_q)
    vx = along * qtx + dd_q * nx - v * tx
    vy = along * qty + dd_q * ny - v * ty
    return rng, (px * vx + py * vy) / rng, dx, dy


@_inline
def lane_offset(cl, lo, hi, s0, rx, ry, tx, ty, dx, dy, near):
    """Lateral offset (m, left positive) from the reference line (the host's lane
    centre) of the point ``dx`` ahead and ``dy`` left of the radar at ``rx, ry, tx, ty``
    (:func:`radar_frame`): its foot on the line found by Newton's steps from station
    ``near``, a station close to it (one step from the true point's station: a report's
    noise moves the foot by centimetres, and one step is exact to their square)."""
    px = rx + dx * tx - dy * ty
    py = ry + dx * ty + dy * tx
    qx, qy, qtx, qty, _ = centre_at(cl, lo, hi, s0, near)
    s = near + (px - qx) * qtx + (py - qy) * qty
    qx, qy, qtx, qty, _ = centre_at(cl, lo, hi, s0, s)
    return -(px - qx) * qty + (py - qy) * qtx


@_inline
def path_offset(x, y, kappa):
    """Lateral offset (m, left positive) of a point ``x`` ahead and ``y`` left of the
    host from its predicted path, the circle of curvature ``kappa`` (1/m) tangent to
    its heading: the signed distance to that circle, in a form that stays exact as
    ``kappa`` goes to 0 (then it is ``y``)."""
    return (2.0 * y - kappa * (x * x + y * y)) / (
        1.0 + math.sqrt((kappa * x) ** 2 + (1.0 - kappa * y) ** 2)
    )
