"""The compiled closed loop: lead, radar, upper controller, lower controller and plant
for whole runs of a batch, in one call.

The batch is cut into chunks (``bounds``) that threads run from start to end (one fork
for the whole run, not one per step). A row's vehicle ahead is the nearest of its
scenario's vehicles (``first[b]:first[b + 1]`` of the flattened vehicle arrays) that
overlaps the host across the road, and its radar's target the nearest its tracker
places in the host's path (:mod:`..control._target`; the road's plan view and the
vehicles across it in ``geo``), or, in a platoon, another row of the same chunk
(``ahead``): every radar is read from the state at the start of the control step,
before any car moves. The target's report goes through the radar's noise, dropouts and
latency (``Rd``, :func:`..scenario._kernels.sensed`;
``nbuf`` control steps of history); the plant runs on the road's grade at the car's
position (read once per control step) and the road's adhesion (``road_x, road_g,
mu``). Within a chunk every control step evaluates the two fuzzy engines once for all
its rows, then steps the lower controller and the plant over the control step's
substeps, each substep over all the rows (consecutive steps are then of different cars,
which the processor overlaps). The controller and plant code is that of
:mod:`fuzzyacc.control._kernels` and :mod:`fuzzyacc.vehicle`.
"""

from __future__ import annotations

import math
from collections import namedtuple

import numba as nb
import numpy as np

from .._numeric import NoAlias, inline, jit, kernel, prange_only
from ..control import _kernels as C
from ..control import _target as T
from ..scenario._kernels import (
    NO_TARGET,
    PATH_LANE,
    RD_AZIMUTH_NOISE,
    RD_FILTER,
    RD_HALF_WIDTH,
    RD_KEEP,
    RD_LATENCY,
    RD_MOUNT_X,
    RD_MOUNT_Y,
    RD_PATH,
    RD_RANGE,
    RD_SEED,
    in_view,
    lead_state,
    linear_at,
    normal_pair,
    sensed,
)
from ..scenario._road import (
    cos_sin,
    lane_offset,
    lateral_at,
    out_of_sight,
    path_offset,
    radar_frame,
    seen_from,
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
    "target_id",
    "set_speed",
)
N_CH = len(CHANNELS)
# what the sensing half leaves per row of a chunk (``W``): the radar's report, the
# host's own sensors, the truth for the record, the road under the car; one row per
# quantity
(W_RNG, W_RATE, W_V, W_A, W_GAP, W_VLEAD, W_LEAD_ID, W_ROW_OFFSET, W_ROAD_KNOT, W_GRADE,
 W_CONTACT, W_TARGET, W_SET_SPEED, W_CURVE_KNOT, W_N) = range(15)  # fmt: skip
# ``W_TARGET``: which of the scenario's vehicles the radar's tracker follows (-1 none);
# ``W_SET_SPEED``: the set speed the road's bends allow (the driver's on a straight)
# ``W_CONTACT``: the run ends at contact with the vehicle ahead. Sensing finds it (the gap
# reached zero: recorded as 0, not the overlap a step's motion past it would give) and
# holds the row's sensing from then on; the acting half records that step, then holds
# the row's record and no longer steps its car: the pair's run is frozen at contact
NO_CONTACT, CONTACT, FROZEN = 0.0, 1.0, 2.0
#: the road's plan view and the vehicles across it, per row or vehicle
#: (:func:`.closed_loop.geometry_of` builds it): lateral knots of each vehicle
#: (``lat_t`` s, ``lat_d`` m, quintic between), its width and length (``size``, m);
#: the road's curvature knots (``curv_s`` m, ``curv_k`` 1/m); its centreline samples
#: (``cl``, rows ``cl_first[b]:cl_first[b + 1]`` from station ``cl_s0[b]``) and its
#: largest curvature (``cl_kmax``, 1/m: :func:`..scenario._road.out_of_sight`); the curve
#: speed parameters (``cv``, :data:`..control._target.CV_N` columns) and the tables
#: the curve speed reads per knot (``bend_allow``, ``bend_least``:
#: :func:`..control._target.bend_tables`)
Geometry = namedtuple(
    "Geometry", "lat_t lat_d size curv_s curv_k cl cl_first cl_s0 cl_kmax cv bend_allow bend_least"
)
# the upper controller's status for the record (``U``)
U_DSAFE, U_FOLLOW, U_HOLD, U_N = range(4)


def sense_scratch(rows: int, vehicles: int, nbuf: int):
    """State the sensing half carries from step to step, for ``rows`` rows and their
    ``vehicles``: ``W`` (W_N, rows), vehicle knots, offsets and entry flags, the
    radar's latency buffers and its tracks (filtered lateral offset, whether seen at
    the step before; (2, vehicles))."""
    return (
        sense_rows(rows),
        np.zeros(vehicles, dtype=np.int64),
        np.zeros(vehicles),
        np.zeros(vehicles, dtype=np.bool_),
        np.full((rows, nbuf), NO_TARGET),
        np.zeros((rows, nbuf)),
        np.zeros((2, vehicles)),
    )


def sense_rows(rows: int) -> np.ndarray:
    """A fresh ``W`` for ``rows`` rows: no target held yet."""
    W = np.zeros((W_N, rows))
    W[W_TARGET] = -1.0
    return W


@inline
def _sense(i, t, lo, hi, S, veh_t, veh_v, veh_d, veh_gap0, veh_in, veh_out, first, ahead, Rd,
           geo, W, knot, offset, appeared, buf_r, buf_v, track):  # fmt: skip
    """Step ``i`` at time ``t``: the vehicle ahead of rows ``lo:hi`` and what their
    radars report of the target they select (columns of ``W`` from 0, vehicles of
    ``knot``.. from ``first[lo]``), read from the state at the start of the step."""
    vlo = first[lo]
    nbuf = buf_r.shape[1]
    for b in range(lo, hi):
        j = b - lo
        if W[W_CONTACT, j] != NO_CONTACT:  # its run ended at contact: nothing moves
            continue
        x = S[b, P.S_X]
        v = S[b, P.S_V]
        curved = geo.cv[b, T.CV_CURVED] > 0.0
        kappa = 0.0
        ck = 0
        if curved:
            kappa, ck = linear_at(geo.curv_s, geo.curv_k, b, x, int(W[W_CURVE_KNOT, j]))
            W[W_CURVE_KNOT, j] = ck
        W[W_LEAD_ID, j] = -1.0
        gap = math.inf
        v_lead = math.nan
        held = int(W[W_TARGET, j])
        target = -1
        rng = math.inf
        rate = 0.0
        if ahead[b] < 0:  # the scenario's vehicles: the truth, and the radar's target
            clo, chi, s0 = geo.cl_first[b], geo.cl_first[b + 1], geo.cl_s0[b]
            mx, my = Rd[b, RD_MOUNT_X], Rd[b, RD_MOUNT_Y]
            rx, ry, tx, ty = x, my, 1.0, 0.0
            mount = 0.0
            if chi > clo:  # a curved road: where the radar is, once for all vehicles
                rx, ry, tx, ty = radar_frame(geo.cl, clo, chi, s0, x, mx, my)
                mount = math.sqrt(mx * mx + my * my)
            azimuth_noise, path = Rd[b, RD_AZIMUTH_NOISE], Rd[b, RD_PATH]
            paired = -1  # the pair of normal numbers drawn last, and its two numbers
            n0 = n1 = 0.0
            for q in range(first[b], first[b + 1]):
                k = q - vlo
                dist, vl, knot[k] = lead_state(veh_t, veh_v, veh_d, q, t, knot[k])
                if not veh_in[q] <= t < veh_out[q]:
                    track[1, k] = 0.0
                    continue
                if not appeared[k]:  # placed gap0 ahead as it enters the lane
                    offset[k] = x + veh_gap0[q] - dist
                    appeared[k] = True
                station = dist + offset[k]
                d_q, dd_q = lateral_at(geo.lat_t, geo.lat_d, q, t)
                g = station - x
                # in the host's lane ahead: overlapping it across the road, its front
                # ahead of the host's
                overlaps = abs(d_q) < 0.5 * (geo.cv[b, T.CV_WIDTH] + geo.size[q, 0])
                if overlaps and g > -geo.size[q, 1] and g < gap:
                    gap = g
                    v_lead = vl
                    W[W_LEAD_ID, j] = q - first[b]
                if overlaps and g <= 0.0:  # touching the bumper
                    r, rr, dx, dy, qtx, qty, qk = 0.0, vl - v, 0.0, 0.0, 1.0, 0.0, 0.0
                elif chi > clo and out_of_sight(
                    geo.cl_kmax[b], x, station, abs(d_q) + mount, Rd[b, RD_RANGE]
                ):  # far along the bends or behind: no lookup
                    track[1, k] = 0.0
                    continue
                else:
                    r, rr, dx, dy, qtx, qty, qk = seen_from(
                        geo.cl, clo, chi, s0, x, v, mx, my, rx, ry, tx, ty, station, d_q, vl, dd_q
                    )
                if not in_view(r, dx, dy, Rd, b):
                    track[1, k] = 0.0
                    continue
                mine = q - first[b]
                ex = ey = 0.0
                if azimuth_noise > 0.0:  # the report's bearing is off by a turn
                    if mine // 2 != paired:  # two vehicles' turns from one pair
                        paired = mine // 2
                        n0, n1 = normal_pair(int(Rd[b, RD_SEED]), i, 4 + paired)
                    c, sn = cos_sin(azimuth_noise * (n1 if mine % 2 else n0))
                    ex, ey = (c - 1.0) * dx - sn * dy, sn * dx + (c - 1.0) * dy
                if chi == clo:  # straight: the path is the lane ahead
                    lateral = dy + ey + my
                elif path == PATH_LANE:
                    lateral = d_q  # where it is, unless its bearing is off
                    if azimuth_noise > 0.0:
                        lateral = lane_offset(tx, ty, qtx, qty, qk, d_q, ex, ey)
                else:
                    lateral = path_offset(dx + ex + mx, dy + ey + my, kappa)
                track[0, k] = T.tracked(track[0, k], lateral, Rd[b, RD_FILTER], track[1, k] > 0.0)
                track[1, k] = 1.0
                if T.in_path(track[0, k], mine == held, Rd[b, RD_HALF_WIDTH], Rd[b, RD_KEEP]):
                    if r < rng:
                        rng = r
                        rate = rr
                        target = mine
        else:  # a platoon: the car ahead is row ahead[b], as it was at step start
            if i == 0:
                W[W_ROW_OFFSET, j] = x + veh_gap0[first[b]] - S[ahead[b], P.S_X]
            gap = S[ahead[b], P.S_X] + W[W_ROW_OFFSET, j] - x
            # a car whose run ended at contact is a wreck standing where it was
            wrecked = W[W_CONTACT, ahead[b] - lo] != NO_CONTACT
            v_lead = 0.0 if wrecked else S[ahead[b], P.S_V]
            W[W_LEAD_ID, j] = 0.0
            if gap <= Rd[b, RD_RANGE]:
                rng = max(gap, 0.0)
                rate = v_lead - v
                target = 0
        if gap == math.inf:
            gap = math.nan
            v_lead = math.nan
        elif gap <= 0.0:  # contact within the last step
            gap = 0.0
            W[W_CONTACT, j] = CONTACT
        W[W_GAP, j] = gap
        W[W_VLEAD, j] = v_lead
        W[W_V, j] = v
        W[W_A, j] = S[b, P.S_A]
        W[W_TARGET, j] = target
        if curved:
            W[W_SET_SPEED, j] = T.curve_speed(
                geo.cv, b, geo.curv_s, geo.bend_allow, geo.bend_least, x, v, kappa, ck
            )
        else:
            W[W_SET_SPEED, j] = geo.cv[b, T.CV_SET_SPEED]
        if target < 0:
            rng = NO_TARGET
        r, rr = sensed(rng, rate, Rd, b, i)
        slot = i % nbuf
        buf_r[j, slot] = r
        buf_v[j, slot] = rr
        seen = max(i - int(Rd[b, RD_LATENCY]), 0) % nbuf  # what it reported then
        W[W_RNG, j] = buf_r[j, seen]
        W[W_RATE, j] = buf_v[j, seen]


@inline
def _act(i, lo, hi, S, I, Q, O, Cl, W, U, a_des, road_x, road_g, mu, sub, dt, pv, lv, maps,
         coast, every, rec):  # fmt: skip
    """Record step ``i`` of rows ``lo:hi`` (every ``every`` steps), then run their lower
    controllers and plants over the step's ``sub`` plant steps on ``a_des``, each plant
    step over all the rows."""
    record = i % every == 0
    for b in range(lo, hi):
        j = b - lo
        if W[W_CONTACT, j] == FROZEN:
            if record:  # held at the contact's record
                row = rec[b, i // every]
                held = rec[b, i // every - 1]
                for c in range(row.shape[0]):
                    row[c] = held[c]
            continue
        if record:
            if W[W_CONTACT, j] == CONTACT:  # recorded once, then held
                W[W_CONTACT, j] = FROZEN
            row = rec[b, i // every]
            row[0] = W[W_V, j]
            row[1] = W[W_A, j]
            row[2] = a_des[j]
            row[3] = W[W_GAP, j]
            row[4] = U[U_DSAFE, j]
            row[5] = W[W_VLEAD, j]
            row[6] = W[W_RNG, j]
            row[7] = I[b, P.I_GEAR]
            row[8] = S[b, P.S_TH]
            row[9] = S[b, P.S_P]
            row[10] = U[U_FOLLOW, j]
            row[11] = U[U_HOLD, j]
            row[12] = S[b, P.S_X]
            row[13] = W[W_LEAD_ID, j]
            row[14] = W[W_TARGET, j]
            row[15] = W[W_SET_SPEED, j]
        # the grade where the car is, held over the control step (it moves at most a
        # metre; grades change over tens of metres)
        knot = int(W[W_ROAD_KNOT, j])
        W[W_GRADE, j], knot = linear_at(road_x, road_g, b, S[b, P.S_X], knot)
        W[W_ROAD_KNOT, j] = knot
    # substeps outside, cars inside: consecutive steps are then of different cars, free
    # of each other, which the processor overlaps (a car's own steps form one chain of
    # dependent operations; measured: 10 % faster, the same results to the bit)
    for _ in range(sub):
        for b in range(lo, hi):
            j = b - lo
            if W[W_CONTACT, j] != NO_CONTACT:  # the car stays where the contact was
                continue
            th, pc = L.lower_step(b, a_des[j], Cl, S, I, dt, lv, pv, maps, coast,
                                  W[W_GRADE, j], mu[b])  # fmt: skip
            P.plant_step(b, S, I, Q, O, th, pc, W[W_GRADE, j], mu[b], dt, pv, maps)


def loop_scratch(bounds, first, nbuf):
    """The work arrays of :func:`closed_loop` for the chunks ``bounds`` (made here, not in
    the kernel: it runs without numba's runtime): per row, the engines' inputs and
    outputs, ``a_des`` and the radar's latency buffers; per vehicle (``first``), its
    knot, offset and entry flag; per chunk, ``W`` and ``U``."""
    rows = int(bounds[-1])
    chunks = bounds.size - 1
    widest = int(np.diff(bounds).max())
    _, *carry = sense_scratch(rows, int(first[rows]), nbuf)
    per_chunk = (np.stack([sense_rows(widest)] * chunks), np.zeros((chunks, U_N, widest)))
    # xcc, xfc, dkcc, dkfc (those of step_rows), a_des, W, U, then the sensing half's:
    # knot, offset, appeared, buf_r, buf_v, track
    return (*C.scratch(rows), np.zeros(rows), *per_chunk, *carry)


def _chunk(ch, S, I, Q, O, Cl, A, R, Gs, Kcs, fbs, ib, bb, cc_meta, cc_cmax, fc_meta, fc_cmax,
           cc_tables, fc_tables, group, veh_t, veh_v, veh_d, veh_gap0, veh_in, veh_out, first,
           ahead, Rd, geo, road_x, road_g, mu, n_steps, control_dt, sub, dt, pv, lv, maps, coast,
           every, bounds, work, rec):  # fmt: skip
    """The whole run of chunk ``ch``: rows ``bounds[ch]:bounds[ch + 1]``, all of one
    controller group: ``group`` tells per row which controller's settings, gains, plan
    values and gain tables it runs (the first axis of ``Gs, Kcs, fbs`` and the tables;
    the layouts ``ib, bb`` and the metas are shared)."""
    lo = bounds[ch]
    hi = bounds[ch + 1]
    g = group[lo]
    G = Gs[g]
    Kc = Kcs[g]
    fb = fbs[g]
    cc_table = cc_tables[g]
    fc_table = fc_tables[g]
    vlo = first[lo]
    vhi = first[hi]
    xcc = work[0][lo:hi]  # in the order of loop_scratch
    xfc = work[1][lo:hi]
    dkcc = work[2][lo:hi]
    dkfc = work[3][lo:hi]
    a_des = work[4][lo:hi]
    W = work[5][ch]
    U = work[6][ch]
    knot = work[7][vlo:vhi]
    offset = work[8][vlo:vhi]
    appeared = work[9][vlo:vhi]
    buf_r = work[10][lo:hi]
    buf_v = work[11][lo:hi]
    track = work[12][:, vlo:vhi]
    for i in range(n_steps):
        _sense(i, i * control_dt, lo, hi, S, veh_t, veh_v, veh_d, veh_gap0, veh_in, veh_out,
               first, ahead, Rd, geo, W, knot, offset, appeared, buf_r, buf_v, track)  # fmt: skip
        for b in range(lo, hi):  # the bends' speed limit, as the driver's set speed would
            if geo.cv[b, T.CV_CURVED] > 0.0:
                R[b, C.R_VSET] = W[W_SET_SPEED, b - lo]
        C.step_rows(A, R, G, Kc, fb, ib, bb, cc_meta, cc_cmax, fc_meta, fc_cmax, cc_table,
                    fc_table, lo, hi, W[W_RNG], W[W_RATE], W[W_V], W[W_A], xcc, xfc, dkcc, dkfc,
                    a_des)  # fmt: skip
        for b in range(lo, hi):
            U[U_DSAFE, b - lo] = A[b, C.A_DSAFE]
            U[U_FOLLOW, b - lo] = A[b, C.A_FOLLOW]
            U[U_HOLD, b - lo] = A[b, C.A_HOLD]
        _act(i, lo, hi, S, I, Q, O, Cl, W, U, a_des, road_x, road_g, mu, sub, dt, pv, lv, maps,
             coast, every, rec)  # fmt: skip


# A chunk's run is compiled as a kernel of its own whose arrays are declared not to
# alias (:class:`.._numeric.NoAlias`): without that promise every store into the state
# forces the plant's parameters to be read again (measured: a plant step about 300 ns
# without, 60 ns with). The promise holds: every array written (state, record, work
# arrays) is an array of its own. It is the promise numba gives a prange's body; given
# here, the loop over the chunks is the only parallel code, and numba's parallel passes
# (which took most of the compile time over the whole body) see only that loop.
# And without numba's runtime (``_nrt=False``): with it, every array handed to an inlined
# helper (the plant's tables, at each lookup) is reference counted, an atomic add on a
# count both threads share, and a call that makes the registers holding the step's
# values spill; the loop's body held some 200 such calls (measured: 7.6 % of the run in
# the counting alone, 21-24 % faster without). Hence the work arrays come from the
# caller (:func:`loop_scratch`); the fuzzy engine keeps its runtime (it asks for it)
chunk = jit(_nrt=False, pipeline_class=NoAlias)(_chunk)  # fmt: skip


def _closed_loop(S, I, Q, O, Cl, A, R, G, Kc, fb, ib, bb, cc_meta, cc_cmax, fc_meta, fc_cmax,
                 cc_table, fc_table, group, veh_t, veh_v, veh_d, veh_gap0, veh_in, veh_out, first,
                 ahead, Rd, geo, road_x, road_g, mu, n_steps, control_dt, sub, dt, pv, lv, maps,
                 coast, every, bounds, work, rec):  # fmt: skip
    for ch in nb.prange(bounds.shape[0] - 1):
        # the index as the caller's type: numba makes a prange's index unsigned in the
        # threads' kernel, and a second type would compile the chunk twice
        chunk(np.int64(ch), S, I, Q, O, Cl, A, R, G, Kc, fb, ib, bb, cc_meta, cc_cmax, fc_meta,
              fc_cmax, cc_table, fc_table, group, veh_t, veh_v, veh_d, veh_gap0, veh_in, veh_out,
              first, ahead, Rd, geo, road_x, road_g, mu, n_steps, control_dt, sub, dt, pv, lv,
              maps, coast, every, bounds, work, rec)  # fmt: skip


# the chunks on the threads (one fork for the whole run, not one per step)
closed_loop = jit(parallel=prange_only(), _nrt=False)(_closed_loop)  # fmt: skip


@kernel
def sense_step(i, t, S, veh_t, veh_v, veh_d, veh_gap0, veh_in, veh_out, first, ahead, Rd, geo,
               W, knot, offset, appeared, buf_r, buf_v, track):  # fmt: skip
    """One control step's sensing for the whole batch (:func:`_sense`), for a loop
    stepped from Python around any controller."""
    _sense(i, t, 0, S.shape[0], S, veh_t, veh_v, veh_d, veh_gap0, veh_in, veh_out, first,
           ahead, Rd, geo, W, knot, offset, appeared, buf_r, buf_v, track)  # fmt: skip


@kernel
def act_step(i, S, I, Q, O, Cl, W, U, a_des, road_x, road_g, mu, sub, dt, pv, lv, maps, coast,
             every, rec):  # fmt: skip
    """One control step's record, lower controller and plant for the whole batch
    (:func:`_act`)."""
    _act(i, 0, S.shape[0], S, I, Q, O, Cl, W, U, a_des, road_x, road_g, mu, sub, dt, pv, lv,
         maps, coast, every, rec)  # fmt: skip
