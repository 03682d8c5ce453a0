"""Compiled plant step: engine, torque converter, automatic gearbox, brakes, body.

One car per call (``b`` indexes the batch); the batch and time loops live in the callers
so that a whole run compiles into one loop. State, outputs and parameters are arrays with
named columns (the constants below). See ``docs/vehicle.md`` for the equations.

Integration: explicit in vehicle speed and position (the body is slow next to dt), with
the exact solution for the brake pressure lag and a linearly implicit step for the
engine speed against the torque converter, so that the step stays stable at the
converter's stiff operating points.
"""

from __future__ import annotations

import math

from .._numeric import flushed, inline

# float state columns
S_V, S_X, S_WE, S_SHIFT_T, S_SINCE_SHIFT, S_P, S_A, S_TH, S_KAPPA, S_LOCK, S_N = range(11)
# integer state columns
I_GEAR, I_SHIFT_FROM, I_SHIFT_TO, I_LOCKED, I_QIDX, I_N = range(6)
# output columns, written every step
(
    O_A,
    O_F_TYRE,
    O_F_DRIVE,
    O_F_BRAKE,
    O_F_ROLL,
    O_F_AERO,
    O_F_GRADE,
    O_T_ENGINE,
    O_THROTTLE,
    O_SLIP,
    O_W_TURBINE,
    O_F_WHEELS,
    O_M_EFF,
    O_N,
) = range(14)
# scalar parameters, SI: engine speeds in rad/s (the idle governor's gain per rad/s, the
# limiter's band as its inverse), the gearbox drag's slope per rad/s; the last ones
# derived when packed (the wheel radius's inverse, the axles' shares of the weight, the
# brakes' force per MPa, the body and wheels' mass) so that a step multiplies where it
# would divide
(
    P_MASS,
    P_LF,
    P_LR,
    P_H,
    P_RWD,
    P_CD_A,
    P_CRR,
    P_MU,
    P_RHO,
    P_G,
    P_R,
    P_JW,
    P_JE,
    P_IDLE,
    P_IDLE_GAIN,
    P_IDLE_MAX,
    P_LIMIT,
    P_LOCK_SR,
    P_LOCK_MIN,
    P_LOCK_REL,
    P_FD,
    P_FD_EFF,
    P_SHIFT_T,
    P_DIP,
    P_MIN_SHIFT,
    P_TAU_B,
    P_DEAD_B,
    P_PMAX,
    P_REAR_RATIO,
    P_KF,
    P_KR,
    P_NGEARS,
    P_TAU_E,
    P_DRAG0,
    P_DRAG1,
    P_SLIP,
    P_INV_LIMIT_BAND,
    P_LOCK_RATE,
    P_LOCK_CAP,
    P_GAIN_B,
    P_GAIN_E,
    P_GAIN_K,
    P_INV_R,
    P_WHEELS_MASS,
    P_FRONT_SHARE,
    P_REAR_SHARE,
    P_H_SHARE,
    P_BRAKE_F,
    P_BRAKE_R,
    P_DT,
    P_N,
) = range(51)
# per-gear flags (the gearbox's table ``gear_flags``): the lock-up clutch may close in
# this gear; a one-way clutch carries it (it overruns rather than drive the engine)
GEAR_LOCKUP, GEAR_FREEWHEEL = 1, 2
V_ROLL = 0.1  # m/s: rolling resistance fades in below this speed (smooth sign)
PER_V_ROLL = 1.0 / V_ROLL
V_STOP = 1e-3  # m/s: below this the car is at a standstill
LOCK_SLIP = 2.0  # rad/s: the lock-up clutch's friction is smoothed over this slip
SLIP_LAG = 0.05  # s: the tyre's slip builds up with a lag (relaxation length over speed)


@inline
def segment(x, xs):
    """Where ``x`` lies in a short sorted table ``xs``: the knot ``k`` starting its
    segment, the offset ``x - xs[k]``, and whether it lies inside; beyond the ends the
    end knot at offset 0."""
    n = xs.shape[0]
    if x <= xs[0]:
        return 0, 0.0, False
    if x >= xs[n - 1]:
        return n - 1, 0.0, False
    k = 1
    while xs[k] < x:
        k += 1
    return k - 1, x - xs[k - 1], True


@inline
def interp_both(x, xs, table):
    """Value and slope of the linear interpolation in a short sorted table, held flat
    (slope 0) beyond its ends: one search for both. ``table`` holds the values at
    ``xs`` (row 0) and the slope of the segment each starts (row 1): a step multiplies,
    the division was done once, when the table was made."""
    k, offset, inside = segment(x, xs)
    slope = table[1, k] if inside else 0.0
    return table[0, k] + slope * offset, slope


@inline
def interp(x, xs, table):
    """Linear interpolation in a short sorted table, held flat beyond its ends."""
    return interp_both(x, xs, table)[0]


@inline
def interp_uniform(x, xs, table):
    """Linear interpolation in a table on a uniform grid ``xs``, held flat beyond its
    ends: the knot is found by a division, not a search, so the table may be long."""
    n = xs.shape[0]
    if x <= xs[0]:
        return table[0, 0]
    if x >= xs[n - 1]:
        return table[0, n - 1]
    k = min(int((x - xs[0]) / (xs[1] - xs[0])), n - 2)
    return table[0, k] + table[1, k] * (x - xs[k])


@inline
def engine_curves(we, eng_x, eng_map):
    """Full-load and closed-throttle torque (N m) at engine speed ``we`` (rad/s), each
    with its slope d/d(we): one search for both, the curves tabulated on the union of
    their knots (``eng_map`` rows: full load, its slopes, closed throttle, its slopes)."""
    k, offset, inside = segment(we, eng_x)
    dfull = eng_map[1, k] if inside else 0.0
    dclosed = eng_map[3, k] if inside else 0.0
    return eng_map[0, k] + dfull * offset, dfull, eng_map[2, k] + dclosed * offset, dclosed


@inline
def engine_torque_and_slope(we, throttle, eng_x, eng_map):
    """Engine torque (N m) at speed ``we`` (rad/s), closed-throttle and full-load blend,
    and its slope d/d(we)."""
    full, dfull, closed, dclosed = engine_curves(we, eng_x, eng_map)
    return closed + throttle * (full - closed), dclosed + throttle * (dfull - dclosed)


@inline
def engine_torque(we, throttle, eng_x, eng_map):
    """Engine torque (N m) at speed ``we`` (rad/s): closed-throttle and full-load blend."""
    return engine_torque_and_slope(we, throttle, eng_x, eng_map)[0]


@inline
def lag_gain(dt, pv, slot, tau):
    """1 - exp(-dt/tau), the exact step of a first-order lag; kept in ``pv[slot]`` for the
    step ``pv[P_DT]`` it was computed for."""
    if dt == pv[P_DT] and pv[slot] > 0.0:
        return pv[slot]
    return 1.0 - math.exp(-dt / tau)


@inline
def converter(we, wt, tc_sr, tc_cap, tc_tr):
    """Pump and turbine torque and d(pump torque)/d(we) of the open converter (tables with
    slopes, :func:`interp_both`).

    Capacity C = 1/K^2 is interpolated (it falls to 0 at the coupling point SR = 1).
    Reverse flow (SR > 1, coasting): SR is reflected to 2 - SR, the turbine drives, the
    torque reverses and the torque ratio is 1.
    """
    w = max(we, 1e-6)
    sr = wt / w
    reverse = sr > 1.0
    x = max(2.0 - sr, 0.0) if reverse else sr
    k, offset, inside = segment(x, tc_sr)
    dcap = tc_cap[1, k] if inside else 0.0
    cap = tc_cap[0, k] + dcap * offset
    tr = tc_tr[0, k] + tc_tr[1, k] * offset  # the offset is 0 beyond the ends
    if not reverse:
        tp = cap * w * w
        return tp, tr * tp, 2.0 * cap * w - dcap * wt  # d/dwe of cap(wt/we)*we^2
    tp = -cap * wt * wt
    return tp, tp, -dcap * wt * wt * wt / (w * w)  # d/dwe of -cap(2 - wt/we)*wt^2


@inline
def torque_ratio(sr, tc_sr, tc_tr):
    """The open converter's torque ratio at speed ratio ``sr``: 1 from the coupling
    point on, where it passes the torque as it is (as :func:`converter`)."""
    if sr >= 1.0:
        return 1.0
    return interp(sr, tc_sr, tc_tr)


@inline
def schedule_speed(table, g, throttle, sch_thr):
    """Shift speed (m/s, the output shaft's as road speed) of row ``g`` of a shift table
    at this throttle."""
    n = sch_thr.shape[0]
    if throttle <= sch_thr[0]:
        return table[g, 0]
    if throttle >= sch_thr[n - 1]:
        return table[g, n - 1]
    k = 1
    while sch_thr[k] < throttle:
        k += 1
    t = (throttle - sch_thr[k - 1]) / (sch_thr[k] - sch_thr[k - 1])
    return table[g, k - 1] + t * (table[g, k] - table[g, k - 1])


@inline
def _shift_logic(b, S, I, pv, throttle, dt, sch_thr, sch_up, sch_down, g_ratio):
    """Start, advance and finish gear shifts.

    Returns the shift's torque factor and the gear ratio for this step. Events are timed
    within the step, so that the result converges as the step shrinks: a shift starts at
    the moment the speed crossed its line (interpolated back into the step), its torque
    dip is taken at the middle of the step, and the step in which the new ratio takes
    over (at mid-shift) uses the two ratios in proportion to the time spent in each.
    """
    n_gears = int(pv[P_NGEARS])
    S[b, S_SINCE_SHIFT] += dt
    g = I[b, I_GEAR]
    if S[b, S_SHIFT_T] > 0.0:
        t_shift = pv[P_SHIFT_T]
        before = S[b, S_SHIFT_T]
        after = max(before - dt, 0.0)
        S[b, S_SHIFT_T] = after
        mid = 1.0 - 0.5 * (before + after) / t_shift
        dip = 1.0 - pv[P_DIP] * math.sin(math.pi * mid)
        half = 0.5 * t_shift
        ratio = g_ratio[g - 1]
        if g != I[b, I_SHIFT_TO] and after <= half:  # mid-shift falls in this step
            new = g_ratio[I[b, I_SHIFT_TO] - 1]
            f_new = (half - after) / max(before - after, 1e-12)
            ratio = (1.0 - f_new) * ratio + f_new * new
            I[b, I_GEAR] = I[b, I_SHIFT_TO]
        return dip, ratio * pv[P_FD]
    if S[b, S_SINCE_SHIFT] < pv[P_MIN_SHIFT]:
        return 1.0, g_ratio[g - 1] * pv[P_FD]
    v = S[b, S_V] * (1.0 + S[b, S_KAPPA])  # the gearbox sees its output shaft, not the road
    turbine = v * pv[P_INV_R] * g_ratio[g - 1] * pv[P_FD]
    target = g
    line = 0.0
    if g < n_gears and turbine > pv[P_LIMIT]:
        target = g + 1
        line = v
    elif g < n_gears and v > schedule_speed(sch_up, g - 1, throttle, sch_thr):
        target = g + 1
        line = schedule_speed(sch_up, g - 1, throttle, sch_thr)
    elif g > 1 and v < schedule_speed(sch_down, g - 2, throttle, sch_thr):
        target = g - 1
        line = schedule_speed(sch_down, g - 2, throttle, sch_thr)
    if target != g:
        # the line was crossed during the last step: the shift is already that far along
        dv = abs(S[b, S_A]) * (1.0 + S[b, S_KAPPA]) * dt
        late = min(abs(v - line) / dv, 1.0) * dt if dv > 0.0 else 0.0
        I[b, I_SHIFT_FROM] = g
        I[b, I_SHIFT_TO] = target
        I[b, I_LOCKED] = 0
        S[b, S_SHIFT_T] = pv[P_SHIFT_T] - late
        S[b, S_SINCE_SHIFT] = late
    return 1.0, g_ratio[g - 1] * pv[P_FD]


@inline
def smooth_sign(x):
    """A cheap odd ramp from -1 to 1 (x / sqrt(1 + x^2)), standing in for sign(x)."""
    return x / math.sqrt(1.0 + x * x)


@inline
def drag_torque(wt, pv):
    """Drag (N m) of the gearbox's pump and spinning parts at input speed wt (rad/s)."""
    return (pv[P_DRAG0] + pv[P_DRAG1] * wt) * smooth_sign(wt)


@inline
def road_loads(v, grade, pv):
    """Rolling, aerodynamic and grade resistance (N) at speed v (m/s) on a grade, and the
    cosine of the grade angle."""
    cos_t = 1.0 / math.sqrt(1.0 + grade * grade)
    weight = pv[P_MASS] * pv[P_G]
    f_roll = pv[P_CRR] * weight * cos_t * smooth_sign(v * PER_V_ROLL)
    f_aero = 0.5 * pv[P_RHO] * pv[P_CD_A] * v * v
    return f_roll, f_aero, weight * grade * cos_t, cos_t


@inline
def driveline_mass(gear, locked, pv, g_ratio, g_inertia):
    """Effective mass (kg): body, four wheels and the rotating driveline reflected."""
    k = g_ratio[gear - 1] * pv[P_FD] * pv[P_INV_R]
    rotating = g_inertia[gear - 1] + (pv[P_JE] if locked else 0.0)
    return pv[P_WHEELS_MASS] + rotating * k * k


@inline
def plant_step(
    b,
    S,
    I,
    Q,
    O,
    throttle,
    p_cmd,
    grade,
    mu_scale,
    dt,
    pv,
    maps,
):
    """Advance car ``b`` by ``dt`` under pedal ``throttle`` (0..1) and brake pressure
    command ``p_cmd`` (MPa), on ``grade`` (rise over run) with adhesion ``mu_scale`` times
    the road's. ``maps`` is the tuple of table arrays packed by :func:`model._pack`."""
    (
        eng_x,
        eng_map,
        tc_sr,
        tc_cap,
        tc_tr,
        g_ratio,
        g_inertia,
        g_eff,
        gear_flags,
        sch_thr,
        sch_up,
        sch_down,
    ) = maps
    throttle = min(max(throttle, 0.0), 1.0)
    # brake hydraulics: dead time (ring buffer), then the exact first-order lag
    p_cmd = min(max(p_cmd, 0.0), pv[P_PMAX])
    lag = Q.shape[1]
    if lag > 0:
        q = I[b, I_QIDX]
        delayed = Q[b, q]
        Q[b, q] = p_cmd
        I[b, I_QIDX] = (q + 1) % lag
    else:
        delayed = p_cmd
    S[b, S_P] = flushed(S[b, S_P] + lag_gain(dt, pv, P_GAIN_B, pv[P_TAU_B]) * (delayed - S[b, S_P]))
    p = S[b, S_P]

    dip, ratio = _shift_logic(b, S, I, pv, throttle, dt, sch_thr, sch_up, sch_down, g_ratio)
    gear = I[b, I_GEAR]
    shifting = S[b, S_SHIFT_T] > 0.0 or I[b, I_SHIFT_TO] != gear
    v = S[b, S_V]
    # the driven wheels turn faster than the road by the tyre's slip (quasi-static: the
    # slip of the last step's force, growing linearly to peak_slip at the adhesion limit)
    wt = v * (1.0 + S[b, S_KAPPA]) * pv[P_INV_R] * ratio

    # lock-up clutch: commanded closed by the rules below, its capacity ramps up over the
    # engagement time while it slips, and it locks rigidly once the slip is gone; it
    # opens at once
    closing = (
        not shifting
        and (gear_flags[gear - 1] & GEAR_LOCKUP) != 0
        and wt >= pv[P_LOCK_REL]
        and (S[b, S_LOCK] > 0.0 or (wt >= pv[P_LOCK_MIN] and wt >= pv[P_LOCK_SR] * S[b, S_WE]))
    )
    if closing:
        S[b, S_LOCK] = min(S[b, S_LOCK] + dt * pv[P_LOCK_RATE], 1.0)
    else:
        S[b, S_LOCK] = 0.0
    locked = I[b, I_LOCKED] != 0 and closing
    if closing and not locked and S[b, S_LOCK] >= 1.0 and abs(S[b, S_WE] - wt) < LOCK_SLIP:
        locked = True
    I[b, I_LOCKED] = 1 if locked else 0
    clutch = S[b, S_LOCK] * pv[P_LOCK_CAP]  # torque capacity while slipping (N m)

    # engine: the throttle acts through a first-order torque response (throttle body,
    # turbocharger); the idle governor and the rev limiter act on what the engine sees
    S[b, S_TH] = flushed(
        S[b, S_TH] + lag_gain(dt, pv, P_GAIN_E, pv[P_TAU_E]) * (throttle - S[b, S_TH])
    )
    we = S[b, S_WE]
    th = max(S[b, S_TH], min(max(pv[P_IDLE_GAIN] * (pv[P_IDLE] - we), 0.0), pv[P_IDLE_MAX]))
    # soft rev limiter: fuel is cut progressively over the band below the limit
    th *= min(max((pv[P_LIMIT] - we) * pv[P_INV_LIMIT_BAND], 0.0), 1.0)
    t_engine, dte = engine_torque_and_slope(we, th, eng_x, eng_map)
    # a gear carried by a one-way clutch passes drive only: its turbine never outruns
    # the pump, for only the wheels could drive it so, and the clutch overruns instead
    free = not locked and (gear_flags[gear - 1] & GEAR_FREEWHEEL) != 0
    if free:
        wt = min(wt, we)
    if locked:
        t_turbine = t_engine
        slip = 0.0
        S[b, S_WE] = wt
    else:
        t_pump, t_turbine, dtp = converter(we, wt, tc_sr, tc_cap, tc_tr)
        # slipping clutch: friction torque, smoothed through zero slip
        t_clutch = clutch * min(max((we - wt) / LOCK_SLIP, -1.0), 1.0)
        dtc = clutch / LOCK_SLIP if abs(we - wt) < LOCK_SLIP else 0.0
        stiffness = max(dtp + dtc - dte, 0.0)  # linearly implicit: stable at any dt
        we_new = we + dt * (t_engine - t_pump - t_clutch) / (pv[P_JE] + dt * stiffness)
        we_new = max(we_new, 1.0)
        # the converter and the clutch pass their torque at the new engine speed
        # (consistent with the implicit step): near coupling both are steep in it
        tr = t_turbine / t_pump if t_pump != 0.0 else 1.0
        t_turbine = tr * (t_pump + dtp * (we_new - we)) + t_clutch + dtc * (we_new - we)
        S[b, S_WE] = we_new
        slip = 1.0 - wt / max(we_new, 1e-6)

    # gearbox and final drive: drag of pump and spinning parts at the input (it opposes
    # the turbine's rotation), then efficiency in the direction of power flow
    t_in = t_turbine * dip - drag_torque(wt, pv)
    if free:
        t_in = max(t_in, 0.0)
    eff = g_eff[gear - 1] * pv[P_FD_EFF]
    t_axle = t_in * ratio * (eff if t_in >= 0.0 else 1.0 / eff)
    f_drive = t_axle * pv[P_INV_R]

    # tyres: brake forces per axle, adhesion limit with load transfer (last step's accel)
    f_bf = pv[P_BRAKE_F] * p
    f_br = pv[P_BRAKE_R] * p
    m = pv[P_MASS]
    f_roll, f_aero, f_grade, cos_t = road_loads(v, grade, pv)
    weight = m * pv[P_G] * cos_t
    shift_load = m * S[b, S_A] * pv[P_H_SHARE]
    n_front = max(weight * pv[P_FRONT_SHARE] - shift_load, 0.0)
    n_rear = max(weight * pv[P_REAR_SHARE] + shift_load, 0.0)
    mu = pv[P_MU] * mu_scale
    m_eff = driveline_mass(gear, locked, pv, g_ratio, g_inertia)
    moving = v > V_STOP
    sign = 1.0 if moving else 0.0  # brakes oppose motion; at a standstill they hold
    if pv[P_RWD] == 0.0:
        f_front = min(max(f_drive - sign * f_bf, -mu * n_front), mu * n_front)
        f_rear = max(-sign * f_br, -mu * n_rear)
    else:
        f_front = max(-sign * f_bf, -mu * n_front)
        f_rear = min(max(f_drive - sign * f_br, -mu * n_rear), mu * n_rear)
    f_tyre = f_front + f_rear
    f_driven = f_rear if pv[P_RWD] != 0.0 else f_front
    n_driven = n_rear if pv[P_RWD] != 0.0 else n_front
    kappa = pv[P_SLIP] * f_driven / max(mu * n_driven, 1.0)
    S[b, S_KAPPA] = flushed(
        S[b, S_KAPPA] + lag_gain(dt, pv, P_GAIN_K, SLIP_LAG) * (kappa - S[b, S_KAPPA])
    )
    a = (f_tyre - f_roll - f_aero - f_grade) / m_eff
    if not moving:
        # static: the brakes (up to adhesion) hold against the drive and the grade; the car
        # starts when the push exceeds the hold, and it never rolls backwards
        push = min(max(f_drive, -mu * n_driven), mu * n_driven) - f_grade
        hold = min(f_bf, mu * n_front) + min(f_br, mu * n_rear)
        if push <= hold:
            a = -v / dt  # settles exactly at rest (v is below V_STOP)
            f_tyre = f_grade  # what the road returns
        else:
            a = (push - hold) / m_eff
            f_tyre = push - hold + f_grade
    v_new = v + a * dt
    if v_new < 0.0:  # never rolls backwards: it stops
        v_new = 0.0
        a = -v / dt
    S[b, S_X] += 0.5 * (v + v_new) * dt
    S[b, S_V] = v_new
    S[b, S_A] = a

    O[b, O_A] = a
    O[b, O_F_TYRE] = f_tyre
    O[b, O_F_DRIVE] = f_drive
    O[b, O_F_BRAKE] = sign * (f_bf + f_br)
    O[b, O_F_ROLL] = f_roll
    O[b, O_F_AERO] = f_aero
    O[b, O_F_GRADE] = f_grade
    O[b, O_T_ENGINE] = t_engine
    O[b, O_THROTTLE] = th
    O[b, O_SLIP] = slip
    O[b, O_W_TURBINE] = wt
    # force the driveline delivers at the wheels: the drive force net of what accelerates
    # the gearbox (and the engine when locked); it moves the body and spins the wheels
    O[b, O_F_WHEELS] = f_tyre - (m_eff - pv[P_WHEELS_MASS]) * a
    O[b, O_M_EFF] = m_eff
