"""Compiled lower controller: desired acceleration -> throttle or brake pressure.

The inverse longitudinal model turns ``a_des`` into the wheel force the body needs
(effective mass times acceleration plus rolling and aerodynamic resistance), then into
either an engine torque through final drive, gearbox and torque converter, and the
throttle that gives it from the inverted engine map; or a brake pressure from the brake
gains. The drive/brake switch compares ``a_des`` with the coasting acceleration at the
current state, with a hysteresis band; throttle and brake are never applied together.
An integral term on the acceleration error absorbs what the model does not know
(grade, load, converter lag).
"""

from __future__ import annotations

import math

from .._numeric import inline, kernel
from ._plant import (
    GEAR_FREEWHEEL,
    I_GEAR,
    I_LOCKED,
    P_BRAKE_F,
    P_BRAKE_R,
    P_CD_A,
    P_CRR,
    P_FD,
    P_FD_EFF,
    P_FRONT_SHARE,
    P_G,
    P_H_SHARE,
    P_IDLE,
    P_IDLE_GAIN,
    P_IDLE_MAX,
    P_INV_R,
    P_JE,
    P_MASS,
    P_MU,
    P_PMAX,
    P_R,
    P_REAR_SHARE,
    P_RHO,
    PER_V_ROLL,
    S_A,
    S_V,
    S_WE,
    V_STOP,
    converter,
    drag_torque,
    driveline_mass,
    engine_curves,
    engine_torque,
    interp_uniform,
    smooth_sign,
    torque_ratio,
)

# controller state columns
C_INTEG, C_BRAKING, C_N = range(3)
# controller settings
L_BAND, L_KI, L_ILIM, L_KP, L_N = range(5)


@inline
def lower_step(
    b,
    a_des,
    C,
    S,
    I,
    dt,
    lv,
    pv,
    maps,
    coast,
    grade,
    mu_scale,
):
    """Throttle (0..1) and brake pressure command (MPa) for car ``b`` to follow ``a_des``
    on ``grade`` (rise over run) with the tyres' adhesion ``mu_scale`` times the car's.

    ``maps`` are the plant's tables (:func:`model._pack`), ``coast`` the open converter's
    settled coasting torque against turbine speed (a uniform grid)."""
    eng_x, eng_map, tc_sr, _, tc_tr, g_ratio, g_inertia, g_eff, gear_flags = maps[:9]
    coast_wt, coast_t = coast
    v = S[b, S_V]
    gear = I[b, I_GEAR]
    locked = I[b, I_LOCKED] != 0
    # integral action on the measured acceleration error, clamped (anti-windup)
    integ = C[b, C_INTEG] + lv[L_KI] * (a_des - S[b, S_A]) * dt
    integ = min(max(integ, -lv[L_ILIM]), lv[L_ILIM])
    C[b, C_INTEG] = integ
    a_cmd = a_des + integ + lv[L_KP] * (a_des - S[b, S_A])

    m_eff = driveline_mass(gear, locked, pv, g_ratio, g_inertia)
    f_road = pv[P_CRR] * pv[P_MASS] * pv[P_G] * smooth_sign(v * PER_V_ROLL) + (
        0.5 * pv[P_RHO] * pv[P_CD_A] * v * v
    )
    ratio = g_ratio[gear - 1] * pv[P_FD]
    eff = g_eff[gear - 1] * pv[P_FD_EFF]
    wt = v * pv[P_INV_R] * ratio
    we = S[b, S_WE]
    # coasting (closed throttle) drive torque at this state: engine drag when locked; with
    # the converter open, the settled coasting torque tabulated at load (coast_t) but never
    # counting on engine braking: through an open converter it is slow to build and hard
    # to dose, so decelerations beyond the creep are left to the brakes
    if locked:
        t_coast = engine_curves(wt, eng_x, eng_map)[2]
    else:
        t_coast = max(interp_uniform(wt, coast_wt, coast_t), 0.0)
    t_coast -= drag_torque(wt, pv)
    if not locked and (gear_flags[gear - 1] & GEAR_FREEWHEEL) != 0:
        t_coast = max(t_coast, 0.0)  # a one-way clutch overruns rather than drag
    t_coast_axle = t_coast * ratio * (eff if t_coast >= 0.0 else 1.0 / eff)
    a_coast = (t_coast_axle * pv[P_INV_R] - f_road) / m_eff

    braking = C[b, C_BRAKING] != 0.0
    if braking and a_cmd > a_coast + 0.5 * lv[L_BAND]:
        braking = False
    elif not braking and a_cmd < a_coast - 0.5 * lv[L_BAND]:
        braking = True
    C[b, C_BRAKING] = 1.0 if braking else 0.0
    if braking:
        f_brake = max(m_eff * (a_coast - a_cmd), 0.0)
        return 0.0, min(brake_pressure(b, f_brake, S, grade, mu_scale, pv), pv[P_PMAX])

    t_axle = (m_eff * a_cmd + f_road) * pv[P_R]
    t_in = t_axle / ratio / (eff if t_axle >= 0.0 else 1.0 / eff) + drag_torque(wt, pv)
    if locked:
        t_engine = t_in + pv[P_JE] * a_cmd * pv[P_INV_R] * ratio
    else:
        sr = min(wt / max(we, 1e-6), 1.0)
        tr = torque_ratio(sr, tc_sr, tc_tr)
        t_engine = t_in / tr if t_in > 0.0 else t_in  # pump torque the turbine needs
        if sr >= 1.0:
            t_engine = max(t_engine, 0.0)
    full, _, closed, _ = engine_curves(we, eng_x, eng_map)
    throttle = (t_engine - closed) / (full - closed)
    return min(max(throttle, 0.0), 1.0), 0.0


@inline
def brake_pressure(b, f_brake, S, grade, mu_scale, pv):
    """The pressure (MPa) whose brake force on the road is ``f_brake`` (N): the brakes'
    gains, up to the first axle's adhesion limit (its load with the last step's load
    transfer, as the plant's); past it that axle slides at its limit and only the
    other's brake adds force, up to its own limit (beyond both, the least pressure that
    reaches them). On a road that grips, the first case: the gains alone; so at rest,
    where the brakes hold rather than slide."""
    k_front, k_rear = pv[P_BRAKE_F], pv[P_BRAKE_R]
    if S[b, S_V] <= V_STOP:
        return f_brake / (k_front + k_rear)
    weight = pv[P_MASS] * pv[P_G] / math.sqrt(1.0 + grade * grade)
    shift = pv[P_MASS] * S[b, S_A] * pv[P_H_SHARE]
    mu = pv[P_MU] * mu_scale
    p_front = mu * max(weight * pv[P_FRONT_SHARE] - shift, 0.0) / k_front  # axle slides
    p_rear = mu * max(weight * pv[P_REAR_SHARE] + shift, 0.0) / k_rear
    p_first = min(p_front, p_rear)
    if f_brake <= (k_front + k_rear) * p_first:
        return f_brake / (k_front + k_rear)
    k_other = k_rear if p_front < p_rear else k_front
    extra = (f_brake - (k_front + k_rear) * p_first) / k_other
    return min(p_first + extra, max(p_front, p_rear))


@kernel
def coast_torque(wt, pv, eng_x, eng_map, tc_sr, tc_cap, tc_tr):
    """Turbine torque (N m) of the open converter once the engine has settled with the
    throttle closed (idle governor active): the engine speed where engine torque equals
    pump torque, found by bisection."""
    lo = 1.0
    hi = max(2.0 * wt, 4.0 * pv[P_IDLE])
    for _ in range(60):
        we = 0.5 * (lo + hi)
        th = min(max(pv[P_IDLE_GAIN] * (pv[P_IDLE] - we), 0.0), pv[P_IDLE_MAX])
        tp, _, _ = converter(we, wt, tc_sr, tc_cap, tc_tr)
        if engine_torque(we, th, eng_x, eng_map) > tp:
            lo = we
        else:
            hi = we
    _, tt, _ = converter(0.5 * (lo + hi), wt, tc_sr, tc_cap, tc_tr)
    return tt
