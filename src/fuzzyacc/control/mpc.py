"""A model-predictive ACC in the manner of openpilot's longitudinal planner.

States gap position ``x``, speed ``v`` and acceleration ``a`` of the host; input jerk;
a 10 s horizon on openpilot's growing node spacing ``t_i = T (i / N)^2``. The host
follows the nearest obstacle: the lead's stopping point ``x_lead + v_lead^2 / (2 b)``
(the lead's acceleration decaying as ``a exp(-k t^2 / 2)``) or, on a free road, a
virtual obstacle running at the set speed, reachable within the cruise acceleration
limits; the desired distance to it is ``v^2 / (2 b) + T v + stop`` (so ``stop + T v``
behind a lead at the host's speed). Costs: the distance error (divided by ``v + 10``,
as openpilot does), jerk, and the change of acceleration against the previous plan
over the first seconds, each node weighted by its interval (the costs integrated over
the horizon). Constraints: acceleration within the car's limits and openpilot's speed
dependent cap, speed not negative, and the danger zone (the gap to the lead's stopping
point not below ``danger_factor`` times the desired distance), softened by a slack
that is costed and reported (as is being inside the zone already, which no plan can
help).

The desired distance is quadratic in speed: each step linearises it about the previous
plan's speeds and solves one quadratic program per car (a real-time iteration, as
openpilot's SQP-RTI), condensed to the jerks and slacks, with OSQP, warm-started from
the previous step. A step whose solve fails keeps the previous plan, and is counted
(``failures``, and ``mpc_failed`` for the step; ``inaccurate`` counts solves to
OSQP's lower accuracy); the step's largest slack is kept (``mpc_slack``, m).
"""

from __future__ import annotations

import math

import numpy as np
import osqp
from scipy import sparse

from .peers import _Law

_GRID = 201  # points of the lead's predicted trajectory over the horizon


class MPC(_Law):
    """openpilot-style MPC ACC for a batch of cars.

    Parameters
    ----------
    set_speed : array (B,), m/s
    dt : control step, s
    a_min, a_max : the car's acceleration limits, m/s²
    params : the ``mpc`` entry of ``data/control/peers.yaml`` by default
    time_gap : array (B,), s, optional (NaN: the parameters')
    """

    name = "mpc"
    channels = ("mpc_slack", "mpc_failed")  # recorded per step by the stepped loop

    def __init__(self, set_speed, dt, a_min, a_max, params=None, time_gap=None):
        super().__init__(set_speed, params, time_gap)
        p = self.p
        self.dt, self.a_min, self.a_max = dt, a_min, a_max
        n = int(p["nodes"])
        self.t = p["horizon"] * (np.arange(n + 1) / n) ** 2
        self.h = np.diff(self.t)
        self.Ma, self.Mv, self.Mx = _response(self.t)
        fade = p["accel_change_fade"]
        self.w_gap = p["gap_cost"] * self.h
        self.w_jerk = p["jerk_cost"] * self.h
        self.w_change = p["accel_change_cost"] * self.h * np.interp(self.t[1:], fade, [1, 1, 0])
        # the lead's predicted speed gain per unit of its acceleration now, on a fine
        # grid, and linear interpolation from the grid to the nodes
        tau = np.linspace(0.0, self.t[-1], _GRID)
        self._grid_step = np.diff(tau)
        decay = np.exp(-p["lead_accel_decay"] * tau**2 / 2)
        self._decayed = np.concatenate([[0.0], np.cumsum(0.5 * (decay[1:] + decay[:-1])
                                        * self._grid_step)])  # fmt: skip
        self._to_nodes = _interpolation(tau, self.t)
        self._p_mask, self._a_mask = _patterns(n)
        # the cost's parts that do not change: jerk, and the change of acceleration
        self._P_fixed = self.Ma.T @ (self.w_change[:, None] * self.Ma) + np.diag(self.w_jerk)
        b = self.set_speed.size
        self.plan_a = None  # (B, N + 1) the last plan's accelerations and speeds
        self.plan_v = None
        self.lead_accel = np.zeros(b)
        self._lead_prev = np.full(b, np.nan)
        self._solvers: list = [None] * b
        self.failures = np.zeros(b, dtype=np.int64)  # solves that failed, per car
        self.inaccurate = np.zeros(b, dtype=np.int64)  # solved to OSQP's lower accuracy
        self.mpc_slack = np.zeros(b)  # the step's largest danger-zone slack, m
        self.mpc_failed = np.zeros(b)  # 1 where the step's solve failed

    # -- prediction ---------------------------------------------------------------------
    def lead_path(self, v_lead):
        """The lead's predicted distance travelled and speed at each node (B, N + 1),
        m and m/s, from its speed now and its estimated acceleration decaying as
        ``exp(-k t^2 / 2)``. The acceleration keeps its sign as it decays, so clipping
        the speed at zero is the lead stopping and staying stopped."""
        v = np.maximum(v_lead[:, None] + self.lead_accel[:, None] * self._decayed, 0.0)
        x = np.concatenate([np.zeros((v_lead.size, 1)), np.cumsum(0.5 * (v[:, 1:] + v[:, :-1])
                            * self._grid_step, axis=1)], axis=1)  # fmt: skip
        return x @ self._to_nodes, v @ self._to_nodes

    def _lead(self, rng, v_lead):
        """The lead's stopping point at each node (B, N + 1), m from the host now."""
        xs, vs = self.lead_path(v_lead)
        return rng[:, None] + xs + vs**2 / (2 * self.p["comfort_brake"])

    def _cruise(self, v0):
        """The set speed's virtual obstacle (B, N + 1): it runs at the set speed, as far
        as the cruise acceleration limits let the host reach it, the desired distance
        ahead."""
        p = self.p
        lo = v0[:, None] + self.t * p["cruise_min_accel"] * p["cruise_limit_margin"]
        hi = v0[:, None] + self.t * p["cruise_max_accel"] * p["cruise_limit_margin"]
        v = np.clip(self.set_speed[:, None], lo, hi)
        run = np.cumsum(np.diff(self.t, prepend=0.0) * v, axis=1)
        return run + self.distance(v)

    def distance(self, v):
        """Desired distance to the obstacle ``v^2 / (2 b) + T v + stop`` (m); ``v``
        (B, nodes)."""
        p = self.p
        return v**2 / (2 * p["comfort_brake"]) + self.time_gap[:, None] * v + p["stop_distance"]

    def _estimate(self, rng, rate, v):
        """Filter the lead's acceleration from its speed, step to step (m/s²)."""
        v_lead = v + rate
        seen = (rng >= 0) & ~np.isnan(self._lead_prev)
        raw = np.where(seen, (v_lead - self._lead_prev) / self.dt, 0.0)
        alpha = self.dt / (self.p["lead_accel_time_constant"] + self.dt)
        self.lead_accel = np.where(seen, self.lead_accel + alpha * (raw - self.lead_accel), 0.0)
        self._lead_prev = np.where(rng >= 0, v_lead, np.nan)
        return v_lead

    # -- the step -----------------------------------------------------------------------
    def step(self, radar_range, range_rate, speed, acceleration) -> np.ndarray:
        b = self.set_speed.size
        rng, rate, v, a = (np.broadcast_to(np.asarray(x, float), (b,))
                           for x in (radar_range, range_rate, speed, acceleration))  # fmt: skip
        v = np.maximum(v, 0.0)
        v_lead = self._estimate(rng, rate, v)
        target = rng >= 0
        lead = np.where(target[:, None], self._lead(np.where(target, rng, 0.0),
                        np.where(target, np.maximum(v_lead, 0.0), 0.0)), np.inf)  # fmt: skip
        obstacle = np.minimum(lead, self._cruise(v))
        if self.plan_a is None:  # the first step starts from the car's own acceleration
            a0 = np.clip(a, self.a_min, self.a_max)
            prev_a = np.repeat(a0[:, None], self.t.size, axis=1)
            v_lin = v[:, None] + 0 * self.t
        else:
            shifted = self.t + self.dt
            prev_a = np.stack([np.interp(shifted, self.t, row) for row in self.plan_a])
            v_lin = np.stack([np.interp(shifted, self.t, row) for row in self.plan_v])
            a0 = prev_a[:, 0]
        v_lin = np.maximum(v_lin, 0.0)
        cap = np.minimum(np.interp(v, *self.p["accel_cap"]), self.a_max)
        P, q, A, lo, hi = self._qp(v, a0, obstacle, lead, target, v_lin, prev_a, cap)
        u = np.empty((b, self.h.size))
        for i in range(b):
            u[i], self.mpc_slack[i] = self._solve(i, P[i], q[i], A[i], lo[i], hi[i], prev_a[i])
        self.mpc_failed = np.isnan(self.mpc_slack).astype(float)
        # inside the danger zone now, no plan can help: that is slack too
        distance_now = self.distance(v[:, None])[:, 0]
        now = lead[:, 0] - self.p["danger_factor"] * distance_now
        self.mpc_slack = np.where(target, np.maximum(self.mpc_slack, -now), self.mpc_slack)
        zero = np.zeros((b, 1))
        plans_a = a0[:, None] + np.concatenate([zero, u @ self.Ma.T], axis=1)
        plans_v = v[:, None] + a0[:, None] * self.t + np.concatenate([zero, u @ self.Mv.T], axis=1)
        out = a0 + u[:, 0] * self.dt  # the plan one control step on
        self.plan_a, self.plan_v = plans_a, plans_v
        lead_stop = np.maximum(v_lead, 0) ** 2 / (2 * self.p["comfort_brake"])
        self.d_safe = np.where(target, distance_now - lead_stop, np.nan)
        self.following = target & (lead[:, -1] <= obstacle[:, -1])
        return np.clip(out, self.a_min, cap)

    def _qp(self, v0, a0, obstacle, lead, target, v_lin, prev_a, cap):
        """Every car's condensed QP in the jerks and slacks, ``1/2 z'Pz + q'z`` subject
        to ``lo <= Az <= hi``: P (B, 2N, 2N), q (B, 2N), A (B, 4N, 2N), lo, hi (B, 4N)."""
        p, n, b = self.p, self.h.size, v0.size
        t = self.t[1:]
        x_free = v0[:, None] * t + a0[:, None] * t**2 / 2
        v_free = v0[:, None] + a0[:, None] * t
        vl = v_lin[:, 1:]
        slope = vl / p["comfort_brake"] + self.time_gap[:, None]  # d distance / dv about vl
        const = -(vl**2) / (2 * p["comfort_brake"]) + p["stop_distance"]
        scale = 1.0 / (vl + p["gap_scale_speed"])
        G = -(self.Mx + slope[:, :, None] * self.Mv) * scale[:, :, None]
        c = (obstacle[:, 1:] - x_free - slope * v_free - const) * scale
        P = np.zeros((b, 2 * n, 2 * n))
        P[:, :n, :n] = 2 * (np.einsum("bki,k,bkj->bij", G, self.w_gap, G) + self._P_fixed)
        P[:, n:, n:] = 2 * p["danger_cost"] * np.eye(n)
        q = np.empty((b, 2 * n))
        q[:, :n] = 2 * (np.einsum("bki,k,bk->bi", G, self.w_gap, c)
                        + (self.w_change * (a0[:, None] - prev_a[:, 1:])) @ self.Ma)  # fmt: skip
        q[:, n:] = p["danger_cost"]
        f = p["danger_factor"]
        A = np.zeros((b, 4 * n, 2 * n))
        A[:, :n, :n] = self.Ma
        A[:, n : 2 * n, :n] = self.Mv
        A[:, 2 * n : 3 * n, :n] = -(self.Mx + f * slope[:, :, None] * self.Mv)
        A[:, 2 * n : 3 * n, n:] = A[:, 3 * n :, n:] = np.eye(n)
        danger = -(lead[:, 1:] - x_free - f * (slope * v_free + const))
        lo = np.concatenate([self.a_min - a0[:, None] + 0 * t, -v_free,
                             np.where(target[:, None], danger, -np.inf), np.zeros((b, n))],
                            axis=1)  # fmt: skip
        hi = np.full((b, 4 * n), np.inf)
        hi[:, :n] = (cap - a0)[:, None]
        return P, q, A, lo, hi

    def _solve(self, i, P, q, A, lo, hi, prev_a):
        """Car ``i``'s QP; returns its jerks (N,) and the largest slack (m), NaN where
        the solve failed (the previous plan's jerks, kept)."""
        n = self.h.size
        solver = self._solver(i, P, A)
        solver.update(q=q, l=lo, u=hi, Px=P[self._p_mask], Ax=A[self._a_mask])
        res = solver.solve(raise_error=False)
        status = osqp.SolverStatus(res.info.status_val)
        self.inaccurate[i] += status == osqp.SolverStatus.OSQP_SOLVED_INACCURATE
        solved = status in (osqp.SolverStatus.OSQP_SOLVED, osqp.SolverStatus.OSQP_SOLVED_INACCURATE)
        if not solved or res.x is None or not np.all(np.isfinite(res.x)):
            self.failures[i] += 1
            return np.diff(prev_a) / self.h, math.nan  # the previous plan, kept
        return res.x[:n], float(max(res.x[n:].max(), 0.0))

    def _solver(self, i, P, A):
        """Row ``i``'s OSQP problem, set up on its first step with the fixed sparsity
        of every step's matrices."""
        if self._solvers[i] is not None:
            return self._solvers[i]
        n = self.h.size
        s = self.p["solver"]
        solver = osqp.OSQP()
        solver.setup(
            _csc(P, self._p_mask),
            np.zeros(2 * n),
            _csc(A, self._a_mask),
            np.full(4 * n, -np.inf),
            np.full(4 * n, np.inf),
            verbose=False,
            eps_abs=s["eps_abs"],
            eps_rel=s["eps_rel"],
            max_iter=s["max_iter"],
            polishing=True,
            warm_starting=True,
        )
        self._solvers[i] = solver
        return solver


def _patterns(n):
    """Where the QP's matrices can be non-zero, in CSC order (by column, then row): the
    upper triangle of P's jerk block and its slack diagonal; A's rows of acceleration,
    speed, danger zone (jerks act on later nodes only) and slack bounds."""
    pm = np.zeros((2 * n, 2 * n), dtype=bool)
    pm[:n, :n] = np.triu(np.ones((n, n), dtype=bool))
    pm[n:, n:] = np.eye(n, dtype=bool)
    am = np.zeros((4 * n, 2 * n), dtype=bool)
    tri = np.tril(np.ones((n, n), dtype=bool))
    am[:n, :n] = am[n : 2 * n, :n] = am[2 * n : 3 * n, :n] = tri
    am[2 * n : 3 * n, n:] = am[3 * n :, n:] = np.eye(n, dtype=bool)
    return _csc_order(pm), _csc_order(am)


def _response(t):
    """Acceleration, speed and position at nodes 1..N (rows) of a unit jerk over each
    interval (columns): the condensed model's matrices."""
    h = np.diff(t)
    n = h.size
    Ma, Mv, Mx = (np.zeros((n, n)) for _ in range(3))
    for k in range(1, n + 1):
        for i in range(k):
            after = t[k] - t[i + 1]  # time from the end of interval i to node k
            Ma[k - 1, i] = h[i]
            Mv[k - 1, i] = h[i] ** 2 / 2 + h[i] * after
            Mx[k - 1, i] = h[i] ** 3 / 6 + h[i] ** 2 / 2 * after + h[i] * after**2 / 2
    return Ma, Mv, Mx


def _csc_order(mask):
    """(rows, cols) of a mask's entries in CSC order (by column, then row)."""
    cols, rows = np.nonzero(mask.T)
    return rows, cols


def _interpolation(xs, at):
    """Matrix (len(xs), len(at)) taking values on ``xs`` to linear interpolation at
    ``at`` (within ``xs``)."""
    w = np.zeros((xs.size, at.size))
    k = np.clip(np.searchsorted(xs, at, side="right") - 1, 0, xs.size - 2)
    f = (at - xs[k]) / (xs[k + 1] - xs[k])
    w[k, np.arange(at.size)] = 1 - f
    w[k + 1, np.arange(at.size)] += f
    return w


def _csc(M, order):
    rows, cols = order
    return sparse.csc_matrix((M[rows, cols], (rows, cols)), shape=M.shape)
