"""The upper controller: mode switch, CC and FC fuzzy PIDs, safe distance, saturation.

Radar range -1 (no target) -> cruise control (CC) on the set speed; a target -> the
command is ``min(a_CC, a_FC)``, so the set speed is never exceeded behind a faster lead.
The controller that is not in charge tracks the applied command (bumpless transfer), so
a switch does not make the command jump. The controller sees only the radar's range and
range rate and the host's own speed and acceleration.
"""

from __future__ import annotations

import numpy as np

from .fuzzy_pid import FuzzyPID, FuzzyPIDSettings
from .pid import PIDState
from .safe_distance import policy_params, safe_distance
from .saturation import load_profiles
from .settings import acc_settings


class ACC:
    """Fuzzy-PID ACC for a batch of cars (``fuzzy=False``: the fixed-gain PID baseline).

    Parameters
    ----------
    set_speed : array (B,), m/s
    dt : control step, s
    profile : saturation profile name (``paper``, ``iso15622``)
    policy : safe-distance policy name
    """

    def __init__(self, set_speed, dt: float, profile: str = "paper", policy: str = "paper",
                 fuzzy: bool = True):  # fmt: skip
        self.set_speed = np.atleast_1d(np.asarray(set_speed, dtype=float))
        b = self.set_speed.size
        self.dt = dt
        self.profile = load_profiles()[profile]
        self.policy = policy
        self.policy_params = policy_params(policy)
        lo, hi = self.profile.a_min, self.profile.a_max
        self.cc = FuzzyPID(FuzzyPIDSettings.shipped("cruise"), dt, lo, hi, fixed=not fuzzy)
        self.fc = FuzzyPID(FuzzyPIDSettings.shipped("following"), dt, lo, hi, fixed=not fuzzy)
        self.cc_state = PIDState.zeros(b)
        self.fc_state = PIDState.zeros(b)
        self.a_prev = np.zeros(b)
        self.following = np.zeros(b, dtype=bool)
        self.d_safe = np.zeros(b)
        self.cc_offset = np.zeros(b)
        self.fc_offset = np.zeros(b)
        self.fade = float(np.exp(-dt / acc_settings()["transfer_time_constant"]))

    def step(self, radar_range, range_rate, speed, acceleration) -> np.ndarray:
        """Desired acceleration (m/s²) from the radar (m, m/s; range -1: no target) and
        the host's speed (m/s) and acceleration (m/s²)."""
        rng = np.asarray(radar_range, dtype=float)
        target = rng > 0
        vr = np.where(target, np.asarray(range_rate, dtype=float), 0.0)
        v = np.asarray(speed, dtype=float)
        a = np.asarray(acceleration, dtype=float)
        e1 = self.set_speed - v
        self.d_safe = safe_distance(self.policy, v, vr, a, self.policy_params)
        e2 = np.where(target, rng - self.d_safe, 0.0)
        gained = target & ~self.following
        lost = ~target & self.following
        # a new target: the spacing error starts here, not from a jump out of nothing
        self.fc_state.filtered = np.where(gained, -e2, self.fc_state.filtered)
        i_cc, i_fc = self.cc_state.integral.copy(), self.fc_state.integral.copy()
        a_cc = self.cc.step(self.cc_state, e1, v, e1, -a)
        a_fc = self.fc.step(self.fc_state, e2, -e2, e2, vr)
        # bumpless transfer where the radar gains or loses the target: the controller that
        # takes over starts from the command that was applied, and the difference fades
        # out with the transfer time constant
        self.fc_offset = np.where(gained, self.a_prev - a_fc, self.fc_offset * self.fade)
        self.cc_offset = np.where(lost, self.a_prev - a_cc, self.cc_offset * self.fade)
        a_fc = a_fc + self.fc_offset
        a_cc = a_cc + self.cc_offset
        # min(a_CC, a_FC) with a target: the two meet where the command changes hands, so
        # it stays continuous; the controller not in charge holds its integral (no windup)
        fc_in_charge = target & (a_fc <= a_cc)
        self.cc_state.integral = np.where(fc_in_charge, i_cc, self.cc_state.integral)
        self.fc_state.integral = np.where(~fc_in_charge, i_fc, self.fc_state.integral)
        command = np.where(fc_in_charge, a_fc, a_cc)
        command = self.profile.apply(command, self.a_prev, v, self.dt)
        self.following = target
        self.a_prev = command
        return command
