"""The compiled closed loop: lead, radar, upper controller, lower controller and plant
for whole runs of a batch, in one call.

The batch is cut into chunks (``bounds``) that threads run from start to end (one fork
for the whole run, not one per step). A row's vehicle ahead is its scenario's lead, or,
in a platoon, another row of the same chunk (``ahead``): every radar is read from the
state at the start of the control step, before any car moves. Within a chunk every control step
evaluates the two fuzzy engines once for all its rows, then steps the lower controller
and the plant over the control step's substeps, row by row. The controller and plant
code is that of :mod:`fuzzyacc.control._kernels` and :mod:`fuzzyacc.vehicle`.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from ..control import _kernels as C
from ..fuzzy._kernels import _renamed
from ..scenario._kernels import lead_state, radar_row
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
)
N_CH = len(CHANNELS)


def _closed_loop(S, I, Q, O, Cl, A, R, G, Kc, cc_plan, cc_cmax, fc_plan, fc_cmax, cc_table,
                 fc_table, lead_t, lead_v, lead_d, gap0, t_in, t_out, ahead, max_range,
                 n_steps, control_dt, sub, dt, pv, lv, maps, coast, every, bounds,
                 rec):  # fmt: skip
    for ch in nb.prange(bounds.shape[0] - 1):
        lo = bounds[ch]
        hi = bounds[ch + 1]
        m = hi - lo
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
        knot = np.zeros(m, dtype=np.int64)
        offset = np.zeros(m)
        appeared = np.zeros(m, dtype=np.bool_)
        for i in range(n_steps):
            t = i * control_dt
            for b in range(lo, hi):
                j = b - lo
                if ahead[b] < 0:
                    present = t_in[b] <= t < t_out[b]
                    dist, vl, knot[j] = lead_state(lead_t, lead_v, lead_d, b, t, knot[j])
                else:  # a platoon: the car ahead is row ahead[b], as it was at step start
                    present = True
                    dist, vl = S[ahead[b], P.S_X], S[ahead[b], P.S_V]
                if present and not appeared[j]:  # placed gap0 ahead as it enters the lane
                    offset[j] = S[b, P.S_X] + gap0[b] - dist
                    appeared[j] = True
                gap[j] = dist + offset[j] - S[b, P.S_X] if present else math.nan
                v_lead[j] = vl if present else math.nan
                v[j] = S[b, P.S_V]
                a[j] = S[b, P.S_A]
                rng[j], rate[j] = radar_row(gap[j], vl - v[j], present, max_range)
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
                for _ in range(sub):
                    th, pc = L.lower_step(b, a_des[j], Cl, S, I, dt, lv, pv, maps, coast)
                    P.plant_step(b, S, I, Q, O, th, pc, 0.0, 1.0, dt, pv, maps)


closed_loop_serial = nb.njit(cache=True, nogil=True, error_model="numpy")(_closed_loop)
closed_loop_parallel = nb.njit(cache=True, nogil=True, error_model="numpy", parallel=True)(
    _renamed(_closed_loop, "_closed_loop_parallel")
)
