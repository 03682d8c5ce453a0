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

import numba as nb

from ._plant import (
    P_CD_A, P_CRR, P_FD, P_FD_EFF, P_G, P_IDLE, P_JE, P_KF, P_KR, P_MASS, P_PMAX, P_R,
    P_REAR_RATIO, P_RHO, RPM, S_A, S_V, S_WE, I_GEAR, I_LOCKED, V_ROLL, converter,
    driveline_mass, interp, smooth_sign,
)  # fmt: skip

_fn = nb.njit(cache=True, nogil=True, error_model="numpy")

# controller state columns
C_INTEG, C_BRAKING, C_N = range(3)
# controller settings
L_BAND, L_KI, L_ILIM, L_N = range(4)


@_fn
def lower_step(b, a_des, C, S, I, dt, lv, pv, eng_x, eng_full, ct_x, ct_y, tc_sr, tc_cap, tc_tr,
               g_ratio, g_inertia, g_eff):  # fmt: skip
    """Throttle (0..1) and brake pressure command (MPa) for car ``b`` to follow ``a_des``."""
    v = S[b, S_V]
    gear = I[b, I_GEAR]
    locked = I[b, I_LOCKED] != 0
    # integral action on the measured acceleration error, clamped (anti-windup)
    integ = C[b, C_INTEG] + lv[L_KI] * (a_des - S[b, S_A]) * dt
    integ = min(max(integ, -lv[L_ILIM]), lv[L_ILIM])
    C[b, C_INTEG] = integ
    a_cmd = a_des + integ

    m_eff = driveline_mass(gear, locked, pv, g_ratio, g_inertia)
    f_road = pv[P_CRR] * pv[P_MASS] * pv[P_G] * smooth_sign(v / V_ROLL) + (
        0.5 * pv[P_RHO] * pv[P_CD_A] * v * v
    )
    ratio = g_ratio[gear - 1] * pv[P_FD]
    eff = g_eff[gear - 1] * pv[P_FD_EFF]
    wt = v / pv[P_R] * ratio
    we = S[b, S_WE]
    # coasting (closed throttle) drive force at this state: engine drag when locked, the
    # converter with the engine at idle otherwise
    if locked:
        t_coast = interp(wt, ct_x, ct_y)
    else:
        _, t_coast, _ = converter(pv[P_IDLE] * RPM, wt, tc_sr, tc_cap, tc_tr)
    t_coast_axle = t_coast * ratio * (eff if t_coast >= 0.0 else 1.0 / eff)
    a_coast = (t_coast_axle / pv[P_R] - f_road) / m_eff

    braking = C[b, C_BRAKING] != 0.0
    if braking and a_cmd > a_coast + 0.5 * lv[L_BAND]:
        braking = False
    elif not braking and a_cmd < a_coast - 0.5 * lv[L_BAND]:
        braking = True
    C[b, C_BRAKING] = 1.0 if braking else 0.0
    if braking:
        f_brake = max(m_eff * (a_coast - a_cmd), 0.0)
        gain = 2.0 * (pv[P_KF] + pv[P_KR] * pv[P_REAR_RATIO]) / pv[P_R]
        return 0.0, min(f_brake / gain, pv[P_PMAX])

    t_axle = (m_eff * a_cmd + f_road) * pv[P_R]
    t_in = t_axle / ratio / (eff if t_axle >= 0.0 else 1.0 / eff)
    if locked:
        t_engine = t_in + pv[P_JE] * a_cmd / pv[P_R] * ratio
    else:
        w = max(we, 1e-6)
        sr = min(wt / w, 1.0)
        tp, tt, _ = converter(w, wt, tc_sr, tc_cap, tc_tr)
        tr = tt / tp if tp > 0.0 else 1.0
        t_engine = t_in / tr if t_in > 0.0 else t_in  # pump torque the turbine needs
        if sr >= 1.0:
            t_engine = max(t_engine, 0.0)
    closed = interp(we, ct_x, ct_y)
    full = interp(we, eng_x, eng_full)
    throttle = (t_engine - closed) / (full - closed)
    return min(max(throttle, 0.0), 1.0), 0.0
