"""The compiled closed loop: lead, radar, upper controller, lower controller and plant
for whole runs of a batch, in one call.

The batch is cut into chunks (``bounds``) that threads run from start to end (one fork
for the whole run, not one per step). A row's vehicle ahead is the nearest in lane of
its scenario's vehicles (``first[b]:first[b + 1]`` of the flattened vehicle arrays), or,
in a platoon, another row of the same chunk (``ahead``): every radar is read from the
state at the start of the control step, before any car moves. The radar's report goes
through its noise, dropouts and latency (``Rd``, :func:`..scenario._kernels.sensed`;
``nbuf`` control steps of history); the plant runs on the road's grade at the car's
position (read once per control step) and the road's adhesion (``road_x, road_g,
mu``). Within a chunk every control step evaluates the two fuzzy engines once for all
its rows, then steps the lower controller and the plant over the control step's
substeps, row by row. The controller and plant code is that of
:mod:`fuzzyacc.control._kernels` and :mod:`fuzzyacc.vehicle`.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from ..control import _kernels as C
from ..fuzzy._kernels import _renamed
from ..scenario._kernels import (
    NO_TARGET,
    RD_LATENCY,
    RD_RANGE,
    grade_at,
    lead_state,
    radar_row,
    sensed,
)
from ..vehicle import _lower as L
from ..vehicle import _plant as P

# recorded channels, in order
CHANNELS = (
    "speed",
    "acceleration",
    "a_des",
    "gap",
    "d_safe",
    "lead_speed",
    "radar_range",
    "gear",
    "throttle",
    "brake_pressure",
    "following",
    "holding",
    "position",
    "lead_id",
)
N_CH = len(CHANNELS)


def _closed_loop(S, I, Q, O, Cl, A, R, G, Kc, cc_plan, cc_cmax, fc_plan, fc_cmax, cc_table,
                 fc_table, veh_t, veh_v, veh_d, veh_gap0, veh_in, veh_out, first, ahead, Rd,
                 road_x, road_g, mu, n_steps, control_dt, sub, dt, pv, lv, maps, coast, every,
                 bounds, nbuf, rec):  # fmt: skip
    for ch in nb.prange(bounds.shape[0] - 1):
        lo = bounds[ch]
        hi = bounds[ch + 1]
        m = hi - lo
        vlo = first[lo]
        nv = first[hi] - vlo
        xcc = np.zeros((m, 2))
        xfc = np.zeros((m, 2))
        dkcc = np.zeros((m, 3))
        dkfc = np.zeros((m, 3))
        rng = np.empty(m)
        rate = np.empty(m)
        v = np.empty(m)
        a = np.empty(m)
        gap = np.empty(m)
        v_lead = np.empty(m)
        a_des = np.empty(m)
        lead_id = np.empty(m)
        knot = np.zeros(nv, dtype=np.int64)
        offset = np.zeros(nv)
        appeared = np.zeros(nv, dtype=np.bool_)
        row_offset = np.zeros(m)
        road_knot = np.zeros(m, dtype=np.int64)
        buf_r = np.full((m, nbuf), NO_TARGET)
        buf_v = np.zeros((m, nbuf))
        for i in range(n_steps):
            t = i * control_dt
            for b in range(lo, hi):
                j = b - lo
                x = S[b, P.S_X]
                lead_id[j] = -1.0
                if ahead[b] < 0:  # the nearest vehicle in lane
                    gap[j] = math.inf
                    for q in range(first[b], first[b + 1]):
                        k = q - vlo
                        dist, vl, knot[k] = lead_state(veh_t, veh_v, veh_d, q, t, knot[k])
                        if veh_in[q] <= t < veh_out[q]:
                            if not appeared[k]:  # placed gap0 ahead as it enters the lane
                                offset[k] = x + veh_gap0[q] - dist
                                appeared[k] = True
                            if dist + offset[k] - x < gap[j]:
                                gap[j] = dist + offset[k] - x
                                v_lead[j] = vl
                                lead_id[j] = q - first[b]
                else:  # a platoon: the car ahead is row ahead[b], as it was at step start
                    if i == 0:
                        row_offset[j] = x + veh_gap0[first[b]] - S[ahead[b], P.S_X]
                    gap[j] = S[ahead[b], P.S_X] + row_offset[j] - x
                    v_lead[j] = S[ahead[b], P.S_V]
                    lead_id[j] = 0.0
                present = gap[j] < math.inf
                if not present:
                    gap[j] = math.nan
                    v_lead[j] = math.nan
                v[j] = S[b, P.S_V]
                a[j] = S[b, P.S_A]
                r, rr = radar_row(gap[j], v_lead[j] - v[j], present, Rd[b, RD_RANGE])
                r, rr = sensed(r, rr, Rd, b, i)
                slot = i % nbuf
                buf_r[j, slot] = r
                buf_v[j, slot] = rr
                seen = max(i - int(Rd[b, RD_LATENCY]), 0) % nbuf  # what it reported then
                rng[j] = buf_r[j, seen]
                rate[j] = buf_v[j, seen]
            C.step_rows(A, R, G, Kc, cc_plan, cc_cmax, fc_plan, fc_cmax, cc_table, fc_table, lo,
                        hi, rng, rate, v, a, xcc, xfc, dkcc, dkfc, a_des)  # fmt: skip
            record = i % every == 0
            for b in range(lo, hi):
                j = b - lo
                if record:
                    row = rec[b, i // every]
                    row[0] = v[j]
                    row[1] = a[j]
                    row[2] = a_des[j]
                    row[3] = gap[j]
                    row[4] = A[b, C.A_DSAFE]
                    row[5] = v_lead[j]
                    row[6] = rng[j]
                    row[7] = I[b, P.I_GEAR]
                    row[8] = S[b, P.S_TH]
                    row[9] = S[b, P.S_P]
                    row[10] = A[b, C.A_FOLLOW]
                    row[11] = A[b, C.A_HOLD]
                    row[12] = S[b, P.S_X]
                    row[13] = lead_id[j]
                # the grade where the car is, held over the control step (it moves at
                # most a metre; grades change over tens of metres)
                grade, road_knot[j] = grade_at(road_x, road_g, b, S[b, P.S_X], road_knot[j])
                adhesion = mu[b]
                for _ in range(sub):
                    th, pc = L.lower_step(b, a_des[j], Cl, S, I, dt, lv, pv, maps, coast)
                    P.plant_step(b, S, I, Q, O, th, pc, grade, adhesion, dt, pv, maps)


closed_loop_serial = nb.njit(cache=True, nogil=True, error_model="numpy")(_closed_loop)
closed_loop_parallel = nb.njit(cache=True, nogil=True, error_model="numpy", parallel=True)(
    _renamed(_closed_loop, "_closed_loop_parallel")
)
