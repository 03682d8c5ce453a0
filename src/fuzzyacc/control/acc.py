"""The upper controller: mode switch, CC and FC fuzzy PIDs, safe distance, saturation.

Radar range -1 (no target) -> cruise control (CC) on the set speed; a target -> the
command is ``min(a_CC, a_FC)``, so the set speed is never exceeded behind a faster lead.
Where the radar gains or loses the target, the controller taking over starts from the
command that was applied and the difference fades (bumpless transfer). Closing in, the
command stays under the kinematic floor; stopped behind a stopped lead, the car holds
on the brakes until the lead moves off. The controller sees only the radar's range and
range rate and the host's own speed and acceleration.

The step itself is compiled (:mod:`._kernels`); this class holds its arrays, so the
closed-loop simulator runs the very same code for whole runs.
"""

from __future__ import annotations

import numpy as np

from . import _kernels as K
from .fuzzy_pid import FuzzyPID
from .safe_distance import SafeDistance
from .saturation import load_profiles
from .settings import DEFAULT_PROFILE, shipped_settings


class ACC:
    """Fuzzy-PID ACC for a batch of cars (``scheduled=False``: the fixed-gain PID baseline).

    Parameters
    ----------
    set_speed : array (B,), m/s
    dt : control step, s
    profile : saturation profile name (``paper``, ``iso15622``)
    policy : safe-distance policy name, one for all or one per row
    scheduled : schedule the gains with the fuzzy engines (False: the base gains)
    settings : :class:`.settings.ACCSettings` (``load_settings(file)``); the shipped ones
        by default
    time_gap : array (B,), s, optional: the drivers' time-gap settings, overriding the
        policy's (NaN: the policy's)
    """

    def __init__(
        self,
        set_speed,
        dt: float,
        profile: str = DEFAULT_PROFILE,
        policy="constant-time-gap",
        scheduled: bool = True,
        settings=None,
        time_gap=None,
    ):
        set_speed = np.atleast_1d(np.asarray(set_speed, dtype=float))
        b = set_speed.size
        self.dt = dt
        self.settings = settings = settings or shipped_settings()
        self.profile = load_profiles(settings)[profile]
        names = [policy] * b if isinstance(policy, str) else list(policy)
        own = SafeDistance.of(names, settings)
        self._policy_time_gap = own.time_gap
        self.policy = own.with_time_gap(time_gap)  # NaN: the policy's own
        lo, hi = self.profile.a_min, self.profile.a_max
        self.cc, self.fc = (
            FuzzyPID(getattr(settings, w), settings.engine(w), dt, lo, hi, fixed=not scheduled)
            for w in ("cruise", "following")
        )
        self.R = self.policy.rows()
        self.R[:, K.R_VSET] = set_speed
        self.G = _settings_vector(settings, dt, self.profile, scheduled)
        self.Kc = np.stack([self.cc.row, self.fc.row])
        self.A = np.zeros((b, K.A_N))
        self.A[:, K.A_TRK_R] = K.NO_TRACK
        n = settings.gain_table
        tables = (self.cc.table(n), self.fc.table(n)) if n and scheduled else (_NO_TABLE, _NO_TABLE)
        cc, fc = self.cc.engine.plan, self.fc.engine.plan
        fb, ib, bb, cc_meta, fc_meta = cc.packed_with(fc)
        self.plans = (fb, ib, bb, cc_meta, cc.cmax, fc_meta, fc.cmax, *tables)
        # one call from Python per step for the whole batch, in which every argument
        # counts (about 0.1 µs an array to unbox): the fixed ones gathered once
        self.arrays = (self.A, self.R, self.G, self.Kc, *self.plans)
        """What the compiled step reads and writes (state, rows, settings, gains, the
        engines' plans), in the order of :func:`._kernels.step_batch`'s arguments: the
        compiled closed loop steps the ACC through them."""

    @property
    def set_speed(self) -> np.ndarray:
        return self.R[:, K.R_VSET]

    @set_speed.setter
    def set_speed(self, value) -> None:
        """Change the set speed (m/s, one for all or (B,)) between steps."""
        self.R[:, K.R_VSET] = value

    def set_time_gap(self, time_gap) -> None:
        """Change the drivers' time-gap settings (s, one for all or (B,); NaN: the
        policy's own) between steps."""
        tg = np.broadcast_to(np.asarray(time_gap, dtype=float), self.R[:, K.R_H].shape)
        self.R[:, K.R_H] = np.where(np.isnan(tg), self._policy_time_gap, tg)

    @property
    def following(self) -> np.ndarray:
        """Where the radar has a target (FC active)."""
        return self.A[:, K.A_FOLLOW] > 0.5

    @property
    def holding(self) -> np.ndarray:
        """Where the car holds at a standstill behind a stopped lead."""
        return self.A[:, K.A_HOLD] > 0.5

    @property
    def d_safe(self) -> np.ndarray:
        """Safe distance of the last step (m)."""
        return self.A[:, K.A_DSAFE]

    @property
    def lead_acceleration(self) -> np.ndarray:
        """The target's acceleration as the ACC estimates it from the range rate and its
        own speed (m/s², filtered; from 0 again when a target is gained)."""
        return self.A[:, K.A_LEAD_ACC]

    def step(self, radar_range, range_rate, speed, acceleration) -> np.ndarray:
        """Desired acceleration (m/s²) from the radar (m, m/s; range -1: no target) and
        the host's speed (m/s) and acceleration (m/s²)."""
        b = self.A.shape[0]
        out = np.empty(b)
        K.step_batch(*self.arrays, _row(radar_range, b), _row(range_rate, b), _row(speed, b),
                     _row(acceleration, b), out)  # fmt: skip
        return out


_NO_TABLE = np.zeros((2, 2, 3))


def loop_arrays(accs) -> tuple:
    """The compiled closed loop's controller arrays for ACCs over consecutive rows, each
    a group of its own (its settings, gains, engines' values): the states and per-row
    parameters joined, the settings, gains, plan values and gain tables stacked on a
    leading group axis, then each row's group. The ACCs' engines must share their
    structure (the same rules and membership-function kinds: one layout), as the
    candidates of one tuning do; their values may differ."""
    accs = list(accs)
    first = accs[0]
    fb, ib, bb, cc_meta, cc_cmax, fc_meta, fc_cmax, cc_table, fc_table = first.plans
    for acc in accs[1:]:
        f, i, b, m1, c1, m2, c2, t1, t2 = acc.plans
        same = (f.shape == fb.shape and np.array_equal(i, ib) and np.array_equal(b, bb)
                and np.array_equal(m1, cc_meta) and np.array_equal(m2, fc_meta)
                and (c1, c2) == (cc_cmax, fc_cmax) and t1.shape == cc_table.shape
                and t2.shape == fc_table.shape)  # fmt: skip
        if not same:
            raise ValueError("controllers of one batch must share their engines' structure "
                             "and gain-table size")  # fmt: skip
    sizes = [acc.A.shape[0] for acc in accs]
    group = np.repeat(np.arange(len(accs), dtype=np.int64), sizes)
    if len(accs) == 1:  # the ACC's own state: it is where the run leaves it
        A, R = first.A, first.R
    else:
        A, R = (np.concatenate([getattr(a, k) for a in accs]) for k in ("A", "R"))
    stack = [np.stack([getattr(a, k) for a in accs]) for k in ("G", "Kc")]
    tables = [np.stack([a.plans[k] for a in accs]) for k in (7, 8)]
    planned = np.stack([a.plans[0] for a in accs])
    return (A, R, *stack, planned, ib, bb, cc_meta, cc_cmax, fc_meta, fc_cmax, *tables, group)


def _row(x, b: int) -> np.ndarray:
    """``x`` as a contiguous float array (b,), broadcast if need be; an array that
    already is one passes as it is (a loop stepping the ACC pays no copy)."""
    if type(x) is np.ndarray and x.dtype is _F64 and x.shape == (b,) and x.strides == (8,):
        return x
    return np.ascontiguousarray(np.broadcast_to(np.asarray(x, float), (b,)))


_F64 = np.dtype(np.float64)


def _settings_vector(s, dt: float, profile, scheduled: bool) -> np.ndarray:
    g = np.zeros(K.G_N)
    g[K.G_DT] = dt
    g[K.G_FADE] = np.exp(-dt / s.transfer_time_constant)
    g[K.G_LEAD_ALPHA] = dt / (s.lead_accel_time_constant + dt)
    g[K.G_RELAX_V], g[K.G_RELAX_E] = s.floor_relaxation
    stand = s.standstill.model_dump()
    g[K.G_STOP_V], g[K.G_GO_V], g[K.G_HOLD_A] = (
        stand["stop_speed"],
        stand["go_speed"],
        stand["hold_accel"],
    )
    g[K.G_REST_A] = stand["rest_decel"]
    g[K.G_FLOOR] = 1.0 if s.kinematic_floor else 0.0
    g[K.G_FLOOR_JERK] = s.floor_jerk
    g[K.G_FLOOR_VREF] = s.floor_closing_speed
    g[K.G_FUZZY] = 1.0 if scheduled else 0.0
    g[K.G_TABLE] = 1.0 if s.gain_table else 0.0
    g[K.G_TRACK_HOLD] = s.target_hold
    g[K.G_FLOOR_BRAKING] = s.floor_lead_braking
    g[K.G_FLOOR_LEAD] = 1.0 if s.floor_lead_need else 0.0
    g[K.G_FLOOR_HORIZON] = s.floor_stop_horizon
    g[K.G_TARGET_JUMP] = s.target_jump
    plan = s.approach
    g[K.G_PLAN] = 1.0 if plan.enabled else 0.0
    g[K.G_PLAN_MARGIN], g[K.G_PLAN_ON], g[K.G_PLAN_OFF] = plan.margin, plan.engage, plan.release
    g[K.G_PLAN_ROOM], g[K.G_PLAN_LEAD] = plan.min_room, plan.lead_braking
    g[K.G_PLAN_VSOFT], g[K.G_PLAN_ASOFT] = plan.soft_speed, plan.soft_decel
    g[K.G_PLAN_JERK], g[K.G_PLAN_HORIZON] = plan.jerk, plan.stop_horizon
    g[K.G_PLAN_BRAKE_MARGIN] = plan.braking_margin
    g[K.G_FC_RANGE] = 1.0 if s.following.derivative_on == "range" else 0.0
    g[K.G_FC_ELO], g[K.G_FC_EHI] = s.following.error_limits
    profile.settings(g)
    return g
