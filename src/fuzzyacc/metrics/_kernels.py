"""Compiled figures of a batch of runs: one pass over each row's samples, the rows on
the threads. :mod:`.batch` holds the definitions in words and calls this; every figure
the suite, the reports and the tuner give of a run comes from here.

A row's samples ``0..n-1`` belong to its run (``n`` per row); the channels are columns
``cols`` (speed, commanded acceleration, gap, safe distance, lead speed, lead id) of a
record ``X`` (B, N, channels): the compiled loop's own, read where it lies. The figures
go to named columns of ``out`` (B, F_N); ``need`` (B, N) receives the required
deceleration of every sample, ``request`` (B, N) 1.0 where a takeover is requested
(against ``avail`` (B, N), the deceleration the ACC has there).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from .._numeric import inline, jit, kernel, prange_only
from ..control._kernels import jerk_step, meeting_need
from ..units import KMH

# the constants of the definitions (``C``), in order
(C_ACCEL_HALF, C_DECEL_HALF, C_LEAD_HALF, C_BAND_KMH, C_MOVING, C_SHORT_GAP, C_MIN_GAP,
 C_GRACE, C_A_MIN, C_A_MAX, C_JLO, C_JHI, C_VLO, C_VHI, C_TOLERANCE, C_N) = range(16)  # fmt: skip

#: the figures, in the order of ``out``'s columns
FIGURES = (
    "peak_speed_kmh",
    "min_speed_kmh",
    "final_speed_kmh",
    "time_to_target_s",
    "max_accel",
    "min_accel",
    "rms_accel",
    "max_jerk",
    "rms_jerk",
    "min_gap_m",
    "final_gap_m",
    "min_time_gap_s",
    "min_ttc_s",
    "collision",
    "time_of_min_speed_s",
    "time_back_to_target_s",
    "time_gap_below_s",
    "max_required_decel",
    "takeover_request_s",
    "takeover_request_count",
    "min_decel_2s",
    "max_jerk_over_limit",
    "iso_decel_ok",
    "iso_accel_ok",
    "iso_jerk_ok",
    "rms_spacing_error_m",
    "rms_speed_error_kmh",
    "itae_spacing",
    "itae_speed",
    "collision_s",
    "short_gap_after_grace_s",
)
(
    F_PEAK_SPEED_KMH,
    F_MIN_SPEED_KMH,
    F_FINAL_SPEED_KMH,
    F_TIME_TO_TARGET_S,
    F_MAX_ACCEL,
    F_MIN_ACCEL,
    F_RMS_ACCEL,
    F_MAX_JERK,
    F_RMS_JERK,
    F_MIN_GAP_M,
    F_FINAL_GAP_M,
    F_MIN_TIME_GAP_S,
    F_MIN_TTC_S,
    F_COLLISION,
    F_TIME_OF_MIN_SPEED_S,
    F_TIME_BACK_TO_TARGET_S,
    F_TIME_GAP_BELOW_S,
    F_MAX_REQUIRED_DECEL,
    F_TAKEOVER_REQUEST_S,
    F_TAKEOVER_REQUEST_COUNT,
    F_MIN_DECEL_2S,
    F_MAX_JERK_OVER_LIMIT,
    F_ISO_DECEL_OK,
    F_ISO_ACCEL_OK,
    F_ISO_JERK_OK,
    F_RMS_SPACING_ERROR_M,
    F_RMS_SPEED_ERROR_KMH,
    F_ITAE_SPACING,
    F_ITAE_SPEED,
    F_COLLISION_S,
    F_SHORT_GAP_AFTER_GRACE_S,
) = range(31)
F = {name: k for k, name in enumerate(FIGURES)}
F_N = len(FIGURES)


@inline
def window_rate(t, x, i, first, last, half):
    """``x``'s change over the window ``i - half .. i + half`` (cut to ``first..last``)
    over the window's time."""
    lo = max(i - half, first)
    hi = max(min(i + half, last), lo)
    return (x[hi] - x[lo]) / (t[hi] - t[lo])


@inline
def smooth(t, x, n, half, out):
    """:func:`window_rate` at every sample of a run of ``n`` (zeros under two)."""
    for i in range(n):
        out[i] = window_rate(t, x, i, 0, n - 1, half) if n >= 2 else 0.0


@kernel
def smooth_batch(t, x, n, half, out):
    for b in range(x.shape[0]):
        smooth(t, x[b], n[b], half, out[b])


@inline
def _nan_to_num(x):
    if math.isnan(x):
        return 0.0
    if math.isinf(x):
        return 1.7976931348623157e308 if x > 0 else -1.7976931348623157e308
    return x


@inline
def _ids(gap, vl, lead_id, i):
    present = math.isfinite(gap[i]) and math.isfinite(vl[i])
    return int(lead_id[i]) if present else -1


@inline
def _deceleration(v, vl, gap, braking):
    """The least constant deceleration keeping the host off the vehicle ahead: coming
    down to its speed before it stops, or else stopping behind where it stops
    (:mod:`.safety`)."""
    if gap <= 0.0:
        return math.inf
    meeting = meeting_need(v - vl, vl, gap, braking)
    if not math.isnan(meeting):
        return _nan_to_num(meeting)
    if braking > 0.0:
        return _nan_to_num(v * v / (2.0 * (gap + vl * vl / (2.0 * braking))))
    return 0.0


@inline
def _need(t, v, a_des, gap, vl, lead_id, n, avail, C, need, late):
    """The required deceleration of each sample (:mod:`.safety`): closing in, or
    stopping behind a braking lead, its braking read per stretch with one vehicle; and
    (``late``) the same once the command has ramped from its value ``a_des`` to the
    deceleration ``avail`` at ISO's jerk limit (half the ramp's time lost)."""
    half = int(C[C_LEAD_HALF])
    ends = np.empty(n, dtype=np.int64)  # the last sample of each sample's stretch
    end = n - 1
    for i in range(n - 1, -1, -1):
        if i < n - 1 and _ids(gap, vl, lead_id, i) != _ids(gap, vl, lead_id, i + 1):
            end = i
        ends[i] = end
    start = 0
    for i in range(n):
        ids = _ids(gap, vl, lead_id, i)
        if i > 0 and ids != _ids(gap, vl, lead_id, i - 1):
            start = i
        if ids < 0:
            need[i] = late[i] = 0.0
            continue
        braking = 0.0
        if ends[i] > start:
            braking = max(_nan_to_num(-window_rate(t, vl, i, start, ends[i], half)), 0.0)
        need[i] = _deceleration(v[i], vl[i], gap[i], braking)
        jerk = jerk_step(v[i], 1.0, C[C_JLO], C[C_JHI], C[C_VLO], C[C_VHI])
        late[i] = late_need(v[i], vl[i], gap[i], braking, a_des[i], avail[i], jerk)


@inline
def late_need(v, vl, gap, braking, a_des, avail, jerk):
    """The required deceleration (m/s²) of a host at ``v`` (m/s) ``gap`` m behind a
    vehicle at ``vl`` braking at ``braking`` (m/s², >= 0) once its command has ramped
    from ``a_des`` to the deceleration ``avail`` at ``jerk`` (m/s³): braking at
    ``avail`` from now would gain as much as the ramp loses, so it is the need of the
    gap after the closing speed has run for half the ramp's time."""
    lost = 0.0  # s
    if math.isfinite(avail) and math.isfinite(jerk) and jerk > 0.0:
        lost = max(_nan_to_num(a_des) + avail, 0.0) / (2.0 * jerk)
    return _deceleration(v, vl, gap - (v - vl) * lost, braking)


@inline
def _at(x, i):
    """Sample ``i`` of ``x``: one value for the whole run (length 1) or one a sample."""
    return x[i] if x.shape[0] > 1 else x[0]


@inline
def _until_contact(gap, n):
    """How many of a run's ``n`` samples it has: up to and including its contact with
    the vehicle ahead, where it ends (the simulation holds the record from then on)."""
    for i in range(n):
        if gap[i] <= 0.0:  # NaN (no vehicle ahead) is no contact
            return i + 1
    return n


@inline
def _row(t, v, a_des, gap, d_safe, vl, lead_id, n, vset, avail, C, out, need, request):
    n = _until_contact(gap, n)
    a = np.empty(n)
    late = np.empty(n)
    a2 = np.empty(n)
    jerk = np.empty(n)
    smooth(t, v, n, int(C[C_ACCEL_HALF]), a)
    smooth(t, v, n, int(C[C_DECEL_HALF]), a2)
    smooth(t, a, n, 1, jerk)
    _need(t, v, a_des, gap, vl, lead_id, n, avail, C, need, late)
    dt = t[1] - t[0] if t.shape[0] > 1 else 0.0
    nan = math.nan
    peak = -math.inf
    min_v = math.inf
    slowest = 0
    to_target = back = nan
    a_max = j_max = -math.inf
    a_min = a2_min = math.inf
    sa = sj = 0.0
    min_gap = min_tg = min_ttc = math.inf
    final_gap = nan
    seen = False
    below = 0
    need_max = 0.0
    tor = hit = nan
    tor_count = 0
    over_prev = False
    spacing_sq = speed_sq = 0.0
    spacing_n = speed_n = 0
    itae_s = itae_v = 0.0
    short_after = 0
    start = 0
    ids_prev = -2
    for i in range(n):
        vi = v[i]
        if vi > peak:
            peak = vi
        if vi < min_v:
            min_v, slowest = vi, i
        near = abs((vi - _at(vset, i)) / KMH) <= C[C_BAND_KMH]
        if near and math.isnan(to_target):
            to_target = t[i]
        a_max = max(a_max, a[i])
        a_min = min(a_min, a[i])
        a2_min = min(a2_min, a2[i])
        sa += a[i] * a[i]
        j_max = max(j_max, abs(jerk[i]))
        sj += jerk[i] * jerk[i]
        g = gap[i]
        present = math.isfinite(g)
        ids = int(lead_id[i]) if present and math.isfinite(vl[i]) else -1
        if ids != ids_prev:
            start = i
            ids_prev = ids
        if present:
            seen = True
            min_gap = min(min_gap, g)
            final_gap = g
            if g <= 0.0 and math.isnan(hit):
                hit = t[i]
            if vi - vl[i] > 1e-6 and g > 0.0:
                min_ttc = min(min_ttc, g / (vi - vl[i]))
            e = g - d_safe[i]
            spacing_sq += e * e
            spacing_n += 1
            itae_s += t[i] * abs(e)
            if vi > C[C_MOVING]:
                tg = g / vi
                min_tg = min(min_tg, tg)
                if tg < C[C_SHORT_GAP]:
                    below += 1
                moved_in = start > 0 and t[i] - t[start] < C[C_GRACE]
                if tg < C[C_MIN_GAP] and not moved_in:
                    short_after += 1
        else:
            e = (vi - _at(vset, i)) / KMH
            speed_sq += e * e
            speed_n += 1
            itae_v += t[i] * abs(vi - _at(vset, i))
        need_max = max(need_max, need[i])
        over = late[i] > avail[i]
        request[i] = 1.0 if over else 0.0
        if over and not over_prev:
            tor_count += 1
            if math.isnan(tor):
                tor = t[i]
        over_prev = over
    for i in range(slowest, n):
        if abs((v[i] - _at(vset, i)) / KMH) <= C[C_BAND_KMH]:
            back = t[i]
            break
    worst = 0.0  # the command's jerk over its limit
    for i in range(n - 1):
        jerk_cmd = abs(a_des[i + 1] - a_des[i]) / (t[i + 1] - t[i])
        ratio = jerk_cmd / jerk_step(v[i + 1], 1.0, C[C_JLO], C[C_JHI], C[C_VLO], C[C_VHI])
        if math.isfinite(ratio):
            worst = max(worst, ratio)
    tol = C[C_TOLERANCE]
    out[F_PEAK_SPEED_KMH] = peak / KMH
    out[F_MIN_SPEED_KMH] = min_v / KMH
    out[F_FINAL_SPEED_KMH] = v[n - 1] / KMH
    out[F_TIME_TO_TARGET_S] = to_target
    out[F_MAX_ACCEL] = a_max
    out[F_MIN_ACCEL] = a_min
    out[F_RMS_ACCEL] = math.sqrt(sa / n)
    out[F_MAX_JERK] = j_max
    out[F_RMS_JERK] = math.sqrt(sj / n)
    out[F_MIN_GAP_M] = min_gap if seen else nan
    out[F_FINAL_GAP_M] = final_gap
    out[F_MIN_TIME_GAP_S] = min_tg if min_tg < math.inf else nan
    out[F_MIN_TTC_S] = min_ttc if min_ttc < math.inf else nan
    out[F_COLLISION] = 1.0 if seen and min_gap <= 0.0 else 0.0
    out[F_TIME_OF_MIN_SPEED_S] = t[slowest]
    out[F_TIME_BACK_TO_TARGET_S] = back
    out[F_TIME_GAP_BELOW_S] = below * dt
    out[F_MAX_REQUIRED_DECEL] = need_max
    out[F_TAKEOVER_REQUEST_S] = tor
    out[F_TAKEOVER_REQUEST_COUNT] = float(tor_count)
    out[F_MIN_DECEL_2S] = a2_min
    out[F_MAX_JERK_OVER_LIMIT] = worst
    out[F_ISO_DECEL_OK] = 1.0 if a2_min >= C[C_A_MIN] * (1 + tol) else 0.0
    out[F_ISO_ACCEL_OK] = 1.0 if a_max <= C[C_A_MAX] * (1 + tol) else 0.0
    out[F_ISO_JERK_OK] = 1.0 if worst <= 1 + tol else 0.0
    out[F_RMS_SPACING_ERROR_M] = math.sqrt(spacing_sq / spacing_n) if spacing_n else nan
    out[F_RMS_SPEED_ERROR_KMH] = math.sqrt(speed_sq / speed_n) if speed_n else nan
    out[F_ITAE_SPACING] = itae_s * dt
    out[F_ITAE_SPEED] = itae_v * dt
    out[F_COLLISION_S] = hit
    out[F_SHORT_GAP_AFTER_GRACE_S] = short_after * dt


def _figures(t, X, cols, n, vset, avail, C, out, need, request):
    for b in nb.prange(X.shape[0]):
        x = X[b]
        _row(t, x[:, cols[0]], x[:, cols[1]], x[:, cols[2]], x[:, cols[3]], x[:, cols[4]],
             x[:, cols[5]], n[b], vset[b], avail[b], C, out[b], need[b], request[b])  # fmt: skip


figures_batch = jit(parallel=prange_only())(_figures)
