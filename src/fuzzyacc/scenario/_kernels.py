"""Compiled lead kinematics and radar, per row: what the closed-loop kernel and the
Python classes (:class:`.lead.Lead`, :func:`.radar.radar`) both call."""

from __future__ import annotations

import numba as nb

NO_TARGET = -1.0

_fn = nb.njit(cache=True, nogil=True, error_model="numpy")
_inline = nb.njit(cache=True, nogil=True, error_model="numpy", inline="always")


@_inline
def lead_state(times, speeds, travelled, b, t, k):
    """Distance travelled since t = 0 (m) and speed (m/s) of row ``b``'s lead at ``t``,
    exact for its piecewise-linear profile (held after the last knot), and the index of
    the last knot at or before ``t``. ``k`` is where to start looking (times only grow
    in a run)."""
    last = times.shape[1] - 1
    if k < 0 or times[b, min(k, last)] > t:
        k = 0
    while k < last and times[b, k + 1] <= t:
        k += 1
    nxt = min(k + 1, last)
    span = times[b, nxt] - times[b, k]
    slope = (speeds[b, nxt] - speeds[b, k]) / span if span > 0.0 else 0.0
    dt = t - times[b, k]
    v0 = speeds[b, k]
    return travelled[b, k] + v0 * dt + 0.5 * slope * dt * dt, v0 + slope * dt, k


@_inline
def radar_row(gap, relative_speed, present, max_range):
    """Range (m) and range rate (m/s) of a target in lane within range; (-1, 0) for none.
    A target the host has run into is at range 0."""
    if present and gap <= max_range:
        return max(gap, 0.0), relative_speed
    return NO_TARGET, 0.0


@_fn
def lead_batch(times, speeds, travelled, t, dist, speed):
    for b in range(times.shape[0]):
        dist[b], speed[b], _ = lead_state(times, speeds, travelled, b, t, 0)


@_fn
def radar_batch(gap, relative_speed, present, max_range, rng, rate):
    for b in range(gap.shape[0]):
        rng[b], rate[b] = radar_row(gap[b], relative_speed[b], present[b], max_range)
