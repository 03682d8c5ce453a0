"""Compiled upper controller: one implementation, called by :class:`~.acc.ACC` step by
step and by the closed-loop kernel of :mod:`fuzzyacc.sim` for whole runs.

State, per-row parameters and settings are float arrays with named columns (below), so
a batch of cars steps in one call and no Python object sits in the inner loop. A step
is two halves around the fuzzy engines: :func:`prepare` writes the engines' inputs,
the FC's engine evaluates the batch, :func:`finish_fc` schedules its gains, runs its
PID, the kinematic floor and the standstill hold; the CC's engine evaluates the rows
whose step it can still change, and :func:`finish_cc` runs the CC's PID, the mode
switch and the saturation.
"""

from __future__ import annotations

import math

import numpy as np

from .._numeric import flushed, inline, kernel
from ..fuzzy._kernels import fast_eval_serial

# ACC state, per row: the two PIDs (integral, filtered measurement, its rate, primed),
# then the switch, hold, transfer and lead-tracking state; E1..GAINED carry values from
# prepare to finish within a step, AFC..SLOT from the FC's half of finish to the CC's;
# PLAN, PLANNING: the approach planner's command and whether it is in charge
(
    A_CC_INT,
    A_CC_FILT,
    A_CC_RATE,
    A_CC_PRIMED,
    A_FC_INT,
    A_FC_FILT,
    A_FC_RATE,
    A_FC_PRIMED,
    A_PREV,
    A_FOLLOW,
    A_HOLD,
    A_DSAFE,
    A_CC_OFF,
    A_FC_OFF,
    A_VR_PREV,
    A_LEAD_ACC,
    A_E1,
    A_E2,
    A_RNG,
    A_VR,
    A_GAINED,
    A_V_PREV,
    A_TRK_R,
    A_TRK_V,
    A_TRK_AGE,
    A_AFC,
    A_IFC,
    A_SLOT,
    A_PLAN,
    A_PLANNING,
    A_N,
) = range(31)
A_CC, A_FC = A_CC_INT, A_FC_INT  # first column of each PID's state
NO_TRACK = -1.0  # A_TRK_R without a target track
# m/s²: how far below the CC's lowest possible command the FC's must be for the CC's
# engine to be left out (rounding in the bound is some 1e-16; this is far beyond it)
BOUND_MARGIN = 1e-9

# per-row parameters: set speed (m/s) and the safe-distance policy
R_VSET, R_D0, R_H, R_CVR, R_CA, R_HMIN, R_HMAX, R_N = range(8)

# settings shared by the batch
(
    G_DT,
    G_FADE,
    G_LEAD_ALPHA,
    G_RELAX_V,
    G_RELAX_E,
    G_STOP_V,
    G_GO_V,
    G_HOLD_A,
    G_FLOOR,
    G_AMIN,
    G_AMAX,
    G_JLO,
    G_JHI,
    G_VLO,
    G_VHI,
    G_FUZZY,
    G_FLOOR_JERK,
    G_FLOOR_VREF,
    G_TABLE,
    G_TRACK_HOLD,
    G_FLOOR_BRAKING,
    G_TARGET_JUMP,
    G_PLAN,
    G_PLAN_MARGIN,
    G_PLAN_ON,
    G_PLAN_OFF,
    G_PLAN_ROOM,
    G_PLAN_LEAD,
    G_PLAN_VSOFT,
    G_PLAN_ASOFT,
    G_PLAN_JERK,
    G_REST_A,
    G_PLAN_HORIZON,
    G_FC_RANGE,
    G_FC_ELO,
    G_FC_EHI,
    G_FLOOR_LEAD,
    G_FLOOR_HORIZON,
    G_PLAN_BRAKE_MARGIN,
    G_N,
) = range(40)

# per controller (row 0: CC, row 1: FC): input scales, base gains, output scales, gain
# limits, command limits, integral band, derivative filter factor, the two inputs'
# universes (lower and upper end of input 1, then of input 2), and the range the
# scheduled gains can take (lowest, then highest; -inf/+inf where the engine's outputs
# are not known to be bounded)
(
    KC_S1,
    KC_S2,
    KC_K0,
    KC_SC,
    KC_KMIN,
    KC_KMAX,
    KC_UMIN,
    KC_UMAX,
    KC_BAND,
    KC_ALPHA,
    KC_RANGE,
    KC_GLO,
    KC_GHI,
    KC_N,
) = (0, 1, 2, 5, 8, 11, 14, 15, 16, 17, 18, 22, 25, 28)
CC, FC = 0, 1


@inline
def pid_rate(A, b, c, meas, dt, alpha):
    """The filtered measurement and its rate this step would give the PID whose state
    starts at column ``c`` of row ``b``, the state left as it is."""
    primed = A[b, c + 3] > 0.5
    prev = A[b, c + 1] if primed else meas
    filt = flushed(prev + alpha * (meas - prev))
    return filt, ((filt - prev) / dt if primed else 0.0)


@inline
def pid_measure(A, b, c, meas, dt, alpha):
    """The measurement half of a PID step: the filtered measurement and its rate, which
    the gains do not touch, stored. Returns the rate."""
    filt, rate = pid_rate(A, b, c, meas, dt, alpha)
    A[b, c + 1] = filt
    A[b, c + 2] = rate
    A[b, c + 3] = 1.0
    return rate


@inline
def pid_update(A, b, c, error, meas, kp, ki, kd, dt, alpha, umin, umax, band, gate):
    """One step of the PID whose state starts at column ``c`` of row ``b``: derivative
    on the filtered measurement, integral separation (the integral acts while ``gate``,
    the error before any limit, lies within ``band``), conditional-integration
    anti-windup. Returns the clipped output."""
    rate = pid_measure(A, b, c, meas, dt, alpha)
    p_and_d = kp * error - kd * rate
    cand = A[b, c] + (ki * error * dt if abs(gate) <= band else 0.0)
    u = p_and_d + cand
    if not ((u > umax and error > 0.0) or (u < umin and error < 0.0)):
        A[b, c] = cand
    return min(max(p_and_d + A[b, c], umin), umax)


@inline
def pid_lowest(A, b, c, error, rate, Kc, k, dt):
    """The lowest output :func:`pid_update` can give this step with controller ``k``'s
    gains anywhere in their range (``KC_GLO..KC_GHI``, finite), for the ``rate`` of
    :func:`pid_rate`; the state left as it is. Each product is bounded by the extreme
    gain on its side (rounding is monotonic, so the bound holds in floating point)."""
    lo, hi = KC_GLO, KC_GHI
    p = (Kc[k, lo] if error >= 0.0 else Kc[k, hi]) * error
    d = (Kc[k, hi + 2] if rate >= 0.0 else Kc[k, lo + 2]) * rate
    integral = A[b, c]
    if abs(error) <= Kc[k, KC_BAND]:  # the integral may take the step, or hold
        ki = Kc[k, lo + 1] if error >= 0.0 else Kc[k, hi + 1]
        integral = min(integral, integral + ki * error * dt)
    return min(max(p - d + integral, Kc[k, KC_UMIN]), Kc[k, KC_UMAX])


@inline
def safe_distance_row(R, b, v, vr, a):
    """``d0 + h v`` with ``h = h0 - c_vr Vr - c_a a`` clipped to [h_min, h_max] (m)."""
    h = R[b, R_H] - R[b, R_CVR] * vr - R[b, R_CA] * a
    h = min(max(h, R[b, R_HMIN]), R[b, R_HMAX])
    return R[b, R_D0] + h * v


@inline
def jerk_step(v, dt, jlo, jhi, vlo, vhi):
    """Largest change of the command in one step (m/s²) under the jerk limit."""
    if math.isinf(jlo) and math.isinf(jhi):
        return math.inf
    if v <= vlo:
        return jlo * dt
    if v >= vhi:
        return jhi * dt
    return (jlo + (jhi - jlo) * (v - vlo) / (vhi - vlo)) * dt


@inline
def saturate(a, prev, v, G):
    """The profile's bounds, then its jerk limit relative to ``prev``."""
    a = min(max(a, G[G_AMIN]), G[G_AMAX])
    step = jerk_step(v, G[G_DT], G[G_JLO], G[G_JHI], G[G_VLO], G[G_VHI])
    return min(max(a, prev - step), prev + step)


@inline
def closing_need(rng, vr, d0):
    """``-Vr² / (2 (d - d0))`` while closing in (m/s²): the constant acceleration that
    brings the closing speed to zero as the gap reaches the standstill gap ``d0``; 0 when
    not closing, -inf inside the standstill gap while closing."""
    if vr >= 0.0:
        return 0.0
    room = rng - d0
    if room <= 0.0:
        return -math.inf
    return -vr * vr / (2.0 * room)


@inline
def meeting_need(closing, lead_speed, room, brake):
    """Behind a lead at ``lead_speed`` braking at ``brake`` (m/s², >= 0), closed in on at
    ``closing`` (m/s) with ``room`` m to spare: where the speeds would meet before the
    lead stops (``2 room b <= u v_lead``), the least constant deceleration (m/s², >= 0)
    that brings them together as the room runs out, ``b + u² / (2 room)``; NaN where they
    would not (not closing, no room, or the lead at rest first)."""
    if closing > 0.0 and room > 0.0 and 2.0 * room * brake <= closing * max(lead_speed, 0.0):
        return brake + closing * closing / (2.0 * room)
    return math.nan


@inline
def stopping_need(rng, v, lead_speed, lead_acc, d0, braking_from, horizon):
    """Behind a lead braking at ``b = -lead_acc`` (m/s²), the least constant
    acceleration (m/s², < 0) that keeps the host off the standstill gap ``d0`` behind
    it: where the closing speed ``u`` would be gone before the lead stops (``2 (d - d0)
    b <= u v_lead``), ``-(b + u² / (2 (d - d0)))``, its braking counted however far off
    its stop is; else ``-v² / (2 (d - d0 + v_lead² / (2 b)))``, stopping behind where
    it will stop. +inf (no need) while the lead brakes at less than ``braking_from``, or
    for that stop when it would take longer than ``horizon`` s; -inf where even that
    room is gone."""
    brake = -lead_acc
    if brake <= braking_from or v <= 0.0:
        return math.inf
    meeting = meeting_need(v - lead_speed, lead_speed, rng - d0, brake)
    if not math.isnan(meeting):
        return -meeting
    if lead_speed > brake * horizon:
        return math.inf
    room = rng - d0 + lead_speed * lead_speed / (2.0 * brake)
    if room <= 0.0:
        return -math.inf
    return -v * v / (2.0 * room)


@inline
def _profile_distance(u, us, a_s, a1):
    """How far (m) the gap closes while the closing speed ``u`` falls to zero, braking at
    ``a1`` down to ``us``, then at a deceleration that falls linearly with the closing
    speed to ``a_s`` at zero (m/s, m/s²)."""
    w = min(u, us)
    k = (a1 - a_s) / us if us > 0.0 else 0.0
    if k * w < 1e-9 * a_s:
        soft = w * w / (2.0 * a_s)
    else:
        soft = w / k - a_s / (k * k) * math.log1p(k * w / a_s)
    return soft + (u * u - w * w) / (2.0 * a1)


@inline
def planned_decel(v, v_end, room, v_soft, a_soft):
    """The deceleration (m/s², >= 0) to brake at now to come from ``v`` down to
    ``v_end`` (the speed of the vehicle ahead, which holds it) as the gap closes by
    ``room`` m: constant if ``a_soft`` or less will do; otherwise the constant
    deceleration whose braking eases off linearly below ``v_soft`` to ``a_soft`` at the
    end (a soft stop, no step), at this speed. 0 when the host is not faster, +inf when
    there is no room."""
    u = v - v_end
    if u <= 0.0:
        return 0.0
    if room <= 0.0:
        return math.inf
    const = u * u / (2.0 * room)
    us = max(v_soft - v_end, 0.0)
    if const <= a_soft or us <= 0.0:
        return const
    lo, hi = a_soft, 2.0 * const
    for _ in range(60):  # the distance falls as a1 grows: find where it is the room
        if _profile_distance(u, us, a_soft, hi) <= room:
            break
        lo, hi = hi, 2.0 * hi
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        if _profile_distance(u, us, a_soft, mid) > room:
            lo = mid
        else:
            hi = mid
    if u >= us:
        return hi
    return a_soft + (hi - a_soft) * u / us


@inline
def approach_plan(R, G, b, rng, v, lead_speed, lead_acc, planning):
    """The approach planner's need: the constant deceleration (m/s², >= 0) that ends
    the approach ``G_PLAN_MARGIN`` beyond where it should. Two plans, the harder wins:
    reach the lead's speed at the time gap behind it (its speed held), and, behind a
    lead braking harder than ``G_PLAN_LEAD`` that would stop within ``G_PLAN_HORIZON``
    s, stop behind where it will stop (a lead further from its stop may well stop
    braking first: a stop that far ahead is no plan). Until the planner is ``planning``
    a plan counts only from ``G_PLAN_ROOM`` m before its end: an approach from afar;
    nearer, it is following, the PID's part (and a near plan does not hide a far one)."""
    end = R[b, R_D0] + G[G_PLAN_MARGIN]
    lead_v = max(lead_speed, 0.0)
    least = 0.0 if planning else G[G_PLAN_ROOM]
    room = rng - end - R[b, R_H] * lead_v
    # inside that gap already: following, the PID's part, not an approach
    need = 0.0
    brake = -lead_acc
    if room > 0.0 and room >= least:
        need = planned_decel(v, lead_v, room, G[G_PLAN_VSOFT], G[G_PLAN_ASOFT])
        if brake > G[G_PLAN_LEAD]:  # the lead's speed is not held: as its braking brings
            # the plan's end back past the host, u² / (2 room) grows without bound; the
            # lead's own braking and a margin keep the host from closing faster
            need = min(need, brake + G[G_PLAN_BRAKE_MARGIN])
    if brake > G[G_PLAN_LEAD] and lead_v <= brake * G[G_PLAN_HORIZON]:
        stop_room = rng - end + lead_v * lead_v / (2.0 * brake)
        if stop_room >= least:
            need = max(need, planned_decel(v, 0.0, stop_room, G[G_PLAN_VSOFT], G[G_PLAN_ASOFT]))
    return need


@inline
def plan_step(A, R, G, b, rng, v, lead_speed, lead_acc, a_prev, gained):
    """The planner's command (m/s²) this step, or NaN where it is not in charge. It
    takes over from the PID when an approach from afar needs at least ``G_PLAN_ON``,
    hands back below ``G_PLAN_OFF``, and moves its command at most at ``G_PLAN_JERK``
    (a jerk-limited onset from the applied command)."""
    planning = A[b, A_PLANNING] > 0.5 and not gained
    need = approach_plan(R, G, b, rng, v, lead_speed, lead_acc, planning)
    keep = need >= (G[G_PLAN_OFF] if planning else G[G_PLAN_ON]) and need < math.inf
    if not keep:
        A[b, A_PLANNING] = 0.0
        return math.nan
    base = A[b, A_PLAN] if planning else a_prev
    step = G[G_PLAN_JERK] * G[G_DT]
    a_plan = min(max(-need, base - step), base + step)
    A[b, A_PLAN] = a_plan
    A[b, A_PLANNING] = 1.0
    return a_plan


@inline
def scheduled_gain(Kc, c, k, dk, fuzzy):
    """Gain ``k`` (0: Kp, 1: Ki, 2: Kd) of controller ``c``: ``K0 + scale dK`` clipped
    to its limits; the base gain when not ``fuzzy``."""
    g = Kc[c, KC_K0 + k] + (Kc[c, KC_SC + k] * dk if fuzzy else 0.0)
    return min(max(g, Kc[c, KC_KMIN + k]), Kc[c, KC_KMAX + k])


@inline
def _to_universe(Kc, c, k, x):
    """Input ``k`` (0 or 1) of controller ``c`` scaled onto its universe, clipped."""
    lo = Kc[c, KC_RANGE + 2 * k]
    return min(max(x * Kc[c, KC_S1 + k], lo), Kc[c, KC_RANGE + 2 * k + 1])


@inline
def fc_measurement(G, e2, rng):
    """What the FC's derivative differentiates: ``-E2``, or ``-d`` with ``G_FC_RANGE``."""
    return -rng if G[G_FC_RANGE] > 0.5 else -e2


@inline
def prepare(A, R, G, Kc, b, rng, range_rate, v, a, xcc, xfc, j):
    """First half of a step for row ``b``: errors, safe distance, and the fuzzy inputs
    (row ``j`` of ``xcc``, ``xfc``) on the engines' universes."""
    target = rng >= 0.0
    vr = range_rate if target else 0.0
    e1 = R[b, R_VSET] - v
    d_safe = safe_distance_row(R, b, v, vr, a)
    e2 = rng - d_safe if target else 0.0
    # a new target: none before, or a range that jumps (another vehicle: a cut-in
    # ahead of the target, a cut-out revealing one further on)
    expected = A[b, A_RNG] + A[b, A_VR] * G[G_DT]
    jumped = A[b, A_FOLLOW] > 0.5 and abs(rng - expected) > G[G_TARGET_JUMP]
    gained = target and (A[b, A_FOLLOW] < 0.5 or jumped)
    if gained:  # a new target: the spacing error starts here, not from a jump
        A[b, A_FC_FILT] = fc_measurement(G, e2, rng)
    A[b, A_E1] = e1
    A[b, A_E2] = e2
    A[b, A_RNG] = rng
    A[b, A_VR] = vr
    A[b, A_GAINED] = 1.0 if gained else 0.0
    A[b, A_DSAFE] = d_safe
    xcc[j, 0] = _to_universe(Kc, CC, 0, e1)
    xcc[j, 1] = _to_universe(Kc, CC, 1, -a)
    xfc[j, 0] = _to_universe(Kc, FC, 0, e2)
    xfc[j, 1] = _to_universe(Kc, FC, 1, vr)


@inline
def _controller(A, Kc, G, b, c, col, error, meas, dk, j, gate):
    fuzzy = G[G_FUZZY] > 0.5
    kp = scheduled_gain(Kc, c, 0, dk[j, 0], fuzzy)
    ki = scheduled_gain(Kc, c, 1, dk[j, 1], fuzzy)
    kd = scheduled_gain(Kc, c, 2, dk[j, 2], fuzzy)
    return pid_update(
        A,
        b,
        col,
        error,
        meas,
        kp,
        ki,
        kd,
        G[G_DT],
        Kc[c, KC_ALPHA],
        Kc[c, KC_UMIN],
        Kc[c, KC_UMAX],
        Kc[c, KC_BAND],
        gate,
    )


@inline
def finish_fc(A, R, G, Kc, b, v, dkfc, j):
    """Second half of a step for row ``b``, the following side: the FC's command after
    the transfer and the kinematic floor (kept in ``A_AFC`` for :func:`finish_cc`), the
    standstill hold, the lead's estimated acceleration."""
    e2, rng, vr = A[b, A_E2], A[b, A_RNG], A[b, A_VR]
    target = rng >= 0.0
    gained = A[b, A_GAINED] > 0.5
    A[b, A_IFC] = A[b, A_FC_INT]
    # the derivative acts on the error, or on the range alone (the range rate: the
    # host's own acceleration then does not damp the spacing loop)
    # (its P and I on the spacing error clipped: a large deficit, after a cut-in, is
    # made up at a bounded rate, not braked away at once; the floor watches the threat)
    e_pi = min(max(e2, G[G_FC_ELO]), G[G_FC_EHI])
    a_fc = _controller(A, Kc, G, b, FC, A_FC, e_pi, fc_measurement(G, e2, rng), dkfc, j, e2)
    # standstill: hold behind a stopped lead; the lead moving off releases the hold
    lead_speed = v + vr
    stop = target and v < G[G_STOP_V] and lead_speed < G[G_GO_V]
    go = (not target) or lead_speed >= G[G_GO_V]
    holding = A[b, A_HOLD] > 0.5
    released = holding and go
    holding = (holding and not go) or stop
    A[b, A_HOLD] = 1.0 if holding else 0.0
    # the lead's acceleration as a radar tracker estimates it: its speed (range rate plus
    # own speed), differenced and filtered
    raw = 0.0 if gained else (vr + v - A[b, A_VR_PREV] - A[b, A_V_PREV]) / G[G_DT]
    lead_acc = 0.0 if gained else A[b, A_LEAD_ACC] + G[G_LEAD_ALPHA] * (raw - A[b, A_LEAD_ACC])
    lead_acc = flushed(lead_acc)  # a lead and host at rest decay it to 0
    A[b, A_LEAD_ACC] = lead_acc
    a_prev = A[b, A_PREV]
    a_plan = math.nan
    if G[G_PLAN] > 0.5 and target and not holding:
        a_plan = plan_step(A, R, G, b, rng, v, lead_speed, lead_acc, a_prev, gained)
    else:
        A[b, A_PLANNING] = 0.0
    floor = math.inf
    if G[G_FLOOR] > 0.5:
        # the floor relaxes as the gap opens or exceeds the safe distance, so it acts on a
        # real threat only
        if target:
            # two needs, each relaxed as the gap opens (opening speed, gap beyond the safe
            # distance): the lead's braking, and the closing speed's own kinematic need,
            # whose relaxation by a long gap fades as the closing speed grows (a long gap
            # closed fast is no excuse)
            opening = G[G_RELAX_V] * max(vr, 0.0)
            surplus = G[G_RELAX_E] * max(e2, 0.0)
            # (the planner, when in charge, plans for the lead's braking itself; the
            # lead's need can be left out: a string-stable PID answers a braking lead)
            lead_need = math.inf
            if math.isnan(a_plan) and G[G_FLOOR_LEAD] > 0.5:
                lead_need = min(lead_acc, 0.0) + opening + surplus
            fade = math.exp(-max(-vr, 0.0) / G[G_FLOOR_VREF])
            closing = closing_need(rng, vr, R[b, R_D0]) + opening + surplus * fade
            # and, behind a braking lead, stopping behind where it will stop: no
            # relaxation, a long gap is already in the room it counts
            stopping = stopping_need(rng, v, lead_speed, lead_acc, R[b, R_D0],
                                     G[G_FLOOR_BRAKING], G[G_FLOOR_HORIZON])  # fmt: skip
            floor = min(lead_need, closing, stopping)
    # bumpless transfer: the controller taking over starts from the applied command,
    # and the difference fades with the transfer time constant
    if gained:
        A[b, A_FC_OFF] = a_prev - a_fc
    elif released:  # the brakes let go: pull away from rest, not from the holding command
        A[b, A_FC_OFF] = max(a_prev, 0.0) - a_fc
    else:
        A[b, A_FC_OFF] = flushed(A[b, A_FC_OFF] * G[G_FADE])
    # an approach from afar follows the planner, the PID's integral held; the transfer
    # offset keeps the PID's command on the plan's, so the PID takes over from it and
    # the difference fades (bumpless both ways)
    if not math.isnan(a_plan):
        A[b, A_FC_INT] = A[b, A_IFC]
        A[b, A_FC_OFF] = a_plan - a_fc
    a_fc += A[b, A_FC_OFF]
    # the floor binds after the transfer (an emergency is not faded in) and comes on at
    # most at the floor's jerk, so it never makes the command jump either; a need beyond
    # what the profile may command, or a lead braking harder than it (the need will be),
    # gets all the jerk the profile allows (ISO's limit, twice the comfort jerk at low
    # speed): there the ramp's lost time is lost gap
    step = G[G_FLOOR_JERK] * G[G_DT]
    if floor <= G[G_AMIN] or lead_acc <= G[G_AMIN]:
        step = max(step, jerk_step(v, G[G_DT], G[G_JLO], G[G_JHI], G[G_VLO], G[G_VHI]))
    A[b, A_AFC] = min(a_fc, max(floor, a_prev - step))
    A[b, A_VR_PREV] = vr
    A[b, A_V_PREV] = v


@inline
def cc_needed(A, G, Kc, b, v):
    """Whether the CC's exact command can decide this step. With a target the FC is in
    charge wherever its command is at or below the CC's; where it is below even the
    lowest command the CC's gains allow (:func:`pid_lowest`, after the transfer), the
    CC's engine cannot change the step, and it is not evaluated. After
    :func:`finish_fc`."""
    if A[b, A_RNG] < 0.0 or not Kc[CC, KC_GLO] > -math.inf:
        return True
    _, rate = pid_rate(A, b, A_CC, v, G[G_DT], Kc[CC, KC_ALPHA])
    lowest = pid_lowest(A, b, A_CC, A[b, A_E1], rate, Kc, CC, G[G_DT])
    return not A[b, A_AFC] < lowest + flushed(A[b, A_CC_OFF] * G[G_FADE]) - BOUND_MARGIN


@inline
def finish_cc(A, G, Kc, b, v, dkcc, j, exact):
    """Second half of a step for row ``b``, the cruise side and the switch: the desired
    acceleration (m/s²). ``exact`` False where :func:`cc_needed` found the FC in charge
    whatever the CC's gains: the CC then runs its measurement alone, as the full step
    would leave it (its integral is held while the FC is in charge)."""
    e1, rng = A[b, A_E1], A[b, A_RNG]
    target = rng >= 0.0
    lost = (not target) and A[b, A_FOLLOW] > 0.5
    i_cc, i_fc = A[b, A_CC_INT], A[b, A_IFC]
    holding = A[b, A_HOLD] > 0.5
    a_fc = A[b, A_AFC]
    if exact:
        a_cc = _controller(A, Kc, G, b, CC, A_CC, e1, v, dkcc, j, e1)
    else:
        pid_measure(A, b, A_CC, v, G[G_DT], Kc[CC, KC_ALPHA])
        a_cc = math.inf
    a_prev = A[b, A_PREV]
    if lost:
        A[b, A_CC_OFF] = a_prev - a_cc
    else:
        A[b, A_CC_OFF] = flushed(A[b, A_CC_OFF] * G[G_FADE])
    a_cc += A[b, A_CC_OFF]
    # min(a_CC, a_FC) with a target; the controller not in charge holds its integral
    fc_in_charge = target and a_fc <= a_cc
    if fc_in_charge:
        A[b, A_CC_INT] = i_cc
    if (not fc_in_charge) or holding:
        A[b, A_FC_INT] = i_fc
    command = a_fc if fc_in_charge else a_cc
    if holding:  # rolling to rest at the braking it has (a step now would jolt), then held
        command = G[G_HOLD_A] if v <= 0.0 else max(min(a_prev, -G[G_REST_A]), G[G_HOLD_A])
    command = saturate(command, a_prev, v, G)
    A[b, A_FOLLOW] = 1.0 if target else 0.0
    A[b, A_PREV] = command
    return command


@inline
def table_lookup(table, Kc, c, x, out, j):
    """Bilinear interpolation of controller ``c``'s gain table (points per axis over its
    input universes, three outputs) at row ``j`` of ``x``, into row ``j`` of ``out``."""
    n1 = table.shape[0]
    n2 = table.shape[1]
    lo1, hi1 = Kc[c, KC_RANGE], Kc[c, KC_RANGE + 1]
    lo2, hi2 = Kc[c, KC_RANGE + 2], Kc[c, KC_RANGE + 3]
    u = min(max((x[j, 0] - lo1) / (hi1 - lo1) * (n1 - 1), 0.0), n1 - 1.0)
    w = min(max((x[j, 1] - lo2) / (hi2 - lo2) * (n2 - 1), 0.0), n2 - 1.0)
    i = min(int(u), n1 - 2)
    k = min(int(w), n2 - 2)
    fu = u - i
    fw = w - k
    for o in range(table.shape[2]):
        out[j, o] = (1.0 - fu) * ((1.0 - fw) * table[i, k, o] + fw * table[i, k + 1, o]) + fu * (
            (1.0 - fw) * table[i + 1, k, o] + fw * table[i + 1, k + 1, o]
        )


@inline
def track(A, G, b, rng, rate):
    """The target track: a target the radar loses (a dropout, a moment out of view) is
    held, its range extrapolated with its last range rate, for up to ``G_TRACK_HOLD`` s,
    then dropped. Returns the range and range rate the controller acts on."""
    if rng >= 0.0:
        A[b, A_TRK_R], A[b, A_TRK_V], A[b, A_TRK_AGE] = rng, rate, 0.0
        return rng, rate
    age = A[b, A_TRK_AGE] + G[G_DT]
    if A[b, A_TRK_R] >= 0.0 and age <= G[G_TRACK_HOLD] + 1e-9:
        A[b, A_TRK_AGE] = age
        A[b, A_TRK_R] = max(A[b, A_TRK_R] + A[b, A_TRK_V] * G[G_DT], 0.0)
        return A[b, A_TRK_R], A[b, A_TRK_V]
    A[b, A_TRK_R] = NO_TRACK
    return NO_TRACK, 0.0


@inline
def step_rows(A, R, G, Kc, fb, ib, bb, cc_meta, cc_cmax, fc_meta, fc_cmax, cc_table, fc_table,
              lo, hi, rng, rate, v, a, xcc, xfc, dkcc, dkfc, out):  # fmt: skip
    """One control step of rows ``lo..hi``; inputs and ``out`` indexed from 0 at ``lo``.
    The two engines' plans share the buffers ``fb, ib, bb`` (:func:`..fuzzy._plan.pack`),
    each with its own layout. The CC's engine runs only for the rows whose step it can
    change (:func:`cc_needed`): those are packed to the front of ``xcc``, evaluated, and
    their outputs put back in place."""
    for b in range(lo, hi):
        j = b - lo
        r, rr = track(A, G, b, rng[j], rate[j])
        prepare(A, R, G, Kc, b, r, rr, v[j], a[j], xcc, xfc, j)
    fuzzy = G[G_FUZZY] > 0.5
    engines = fuzzy and G[G_TABLE] < 0.5
    if fuzzy and not engines:
        for j in range(hi - lo):
            table_lookup(fc_table, Kc, FC, xfc, dkfc, j)
    elif engines:
        # one chunk as an int64, not a literal 1: a literal is a signature of its own,
        # which compiled the engine a second time (121 s) beside the one every other
        # caller uses
        fast_eval_serial(xfc, fb, ib, bb, fc_meta, fc_cmax, np.int64(1), dkfc)
    n = 0
    for b in range(lo, hi):
        j = b - lo
        finish_fc(A, R, G, Kc, b, v[j], dkfc, j)
        A[b, A_SLOT] = -1.0
        if not engines or cc_needed(A, G, Kc, b, v[j]):
            xcc[n, 0], xcc[n, 1] = xcc[j, 0], xcc[j, 1]
            A[b, A_SLOT] = n
            n += 1
    if fuzzy and not engines:
        for j in range(n):
            table_lookup(cc_table, Kc, CC, xcc, dkcc, j)
    elif engines and n > 0:
        fast_eval_serial(xcc[:n], fb, ib, bb, cc_meta, cc_cmax, np.int64(1), dkcc[:n])
    for b in range(hi - 1, lo - 1, -1):  # back in place: a row's slot is never after it
        k = int(A[b, A_SLOT])
        if k >= 0:
            for o in range(3):
                dkcc[b - lo, o] = dkcc[k, o]
    for b in range(lo, hi):
        j = b - lo
        out[j] = finish_cc(A, G, Kc, b, v[j], dkcc, j, A[b, A_SLOT] >= 0.0)


@kernel
def step_batch(A, R, G, Kc, fb, ib, bb, cc_meta, cc_cmax, fc_meta, fc_cmax, cc_table, fc_table,
               rng, rate, v, a, out):  # fmt: skip
    """One control step of the whole batch, from Python: :func:`step_rows` with its work
    arrays made here (each array handed over from Python costs about 0.1 µs)."""
    b = A.shape[0]
    xcc, xfc, dkcc, dkfc = scratch(b)
    step_rows(A, R, G, Kc, fb, ib, bb, cc_meta, cc_cmax, fc_meta, fc_cmax, cc_table, fc_table,
              0, b, rng, rate, v, a, xcc, xfc, dkcc, dkfc, out)  # fmt: skip


@inline
def scratch(rows: int):
    """Work arrays of :func:`step_rows` for ``rows`` rows."""
    return (np.zeros((rows, 2)), np.zeros((rows, 2)), np.zeros((rows, 3)), np.zeros((rows, 3)))


# -- batch entry points for the Python classes (the same per-row code) ------------------
@kernel
def pid_batch(st, error, meas, kp, ki, kd, dt, alpha, umin, umax, band, out):
    for b in range(st.shape[0]):
        out[b] = pid_update(
            st,
            b,
            0,
            error[b],
            meas[b],
            kp[b],
            ki[b],
            kd[b],
            dt,
            alpha,
            umin[b],
            umax[b],
            band,
            error[b],
        )


@kernel
def safe_distance_batch(R, v, vr, a, out):
    for b in range(R.shape[0]):
        out[b] = safe_distance_row(R, b, v[b], vr[b], a[b])


@kernel
def saturate_batch(a, prev, v, G, out):
    for b in range(a.shape[0]):
        out[b] = saturate(a[b], prev[b], v[b], G)


@kernel
def jerk_limit_batch(v, jlo, jhi, vlo, vhi, out):
    """The jerk limit (m/s³) at each speed of ``v`` (m/s): :func:`jerk_step` over 1 s."""
    for k in range(v.shape[0]):
        out[k] = jerk_step(v[k], 1.0, jlo, jhi, vlo, vhi)


@kernel
def universe_batch(Kc, c, x1, x2, out):
    for b in range(x1.shape[0]):
        out[b, 0] = _to_universe(Kc, c, 0, x1[b])
        out[b, 1] = _to_universe(Kc, c, 1, x2[b])


@kernel
def gains_batch(Kc, c, dk, fuzzy, out):
    for b in range(dk.shape[0]):
        for k in range(3):
            out[b, k] = scheduled_gain(Kc, c, k, dk[b, k], fuzzy)
