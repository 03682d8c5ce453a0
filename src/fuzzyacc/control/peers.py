"""Peer controllers, batch first, behind the ACC's small interface:
``step(radar_range, range_rate, speed, acceleration) -> desired acceleration`` (m, m/s,
m/s, m/s²; range -1: no target), one class per law. Parameters are data
(``data/control/peers.yaml``).

- :class:`SumoACC`: SUMO's "ACC" model (Milanés & Shladover 2014 as SUMO implements it):
  speed control ``k (v_set - v)`` above 120 m of gap (or with no target), gap control
  below 100 m, the previous mode between; gap control by regime on the spacing error
  ``e = gap - tau v`` and ``dv = v_lead - v``: settled ``0.07 dv + 0.23 e``, too close
  (``e < 0``) ``0.23 dv + 0.8 e``, else ``0.8 dv + 0.04 e``.
- :class:`IDM`: the Intelligent Driver Model, ``a [1 - (v/v0)^delta - (s*/s)^2]`` with
  ``s* = s0 + max(0, v T + v (v - v_lead) / (2 sqrt(a b)))``; ``v0`` is the set speed;
  with no target, only the free-road term.

Not yet in the closed loop (the compiled loop runs the fuzzy PID and the fixed PID);
they are the peers of the comparison to come.
"""

from __future__ import annotations

from functools import cache
from importlib import resources

import numpy as np

from ..validate import load_yaml

NO_TARGET = -1.0


@cache
def peer_parameters() -> dict:
    """The shipped parameters of every peer law."""
    where = "fuzzyacc:data/control/peers.yaml"
    text = (resources.files("fuzzyacc") / "data" / "control" / "peers.yaml").read_text()
    return load_yaml(text, where)


def _batch(b, *xs):
    return (np.broadcast_to(np.asarray(x, dtype=float), (b,)) for x in xs)


class SumoACC:
    """SUMO's ACC law for a batch of cars; ``set_speed`` (B,) m/s."""

    def __init__(self, set_speed, params: dict | None = None):
        self.set_speed = np.atleast_1d(np.asarray(set_speed, dtype=float))
        self.p = dict(params or peer_parameters()["sumo-acc"])
        self.gap_mode = np.zeros(self.set_speed.size, dtype=bool)

    def step(self, radar_range, range_rate, speed, acceleration=0.0) -> np.ndarray:
        p = self.p
        rng, dv, v = _batch(self.set_speed.size, radar_range, range_rate, speed)
        target = rng >= 0.0
        far = ~target | (rng > p["speed_control_gap"])
        near = target & (rng < p["gap_control_gap"])
        self.gap_mode = np.where(far, False, np.where(near, True, self.gap_mode))
        speed_ctl = p["speed_gain"] * (self.set_speed - v)
        e = rng - p["time_gap"] * v
        settled = (np.abs(e) < p["settled_gap"]) & (np.abs(v - self.set_speed) < p["settled_speed"])
        gains = np.where(settled[:, None], p["settled"],
                         np.where((e < 0)[:, None], p["too_close"], p["closing"]))  # fmt: skip
        gap_ctl = gains[:, 0] * dv + gains[:, 1] * e
        return np.where(self.gap_mode, gap_ctl, speed_ctl)


class IDM:
    """The Intelligent Driver Model for a batch of cars; ``set_speed`` (B,) m/s is v0."""

    def __init__(self, set_speed, params: dict | None = None):
        self.set_speed = np.atleast_1d(np.asarray(set_speed, dtype=float))
        self.p = dict(params or peer_parameters()["idm"])

    def desired_gap(self, speed, approach_rate) -> np.ndarray:
        """``s* = s0 + max(0, v T + v dv / (2 sqrt(a b)))`` (m), ``dv = v - v_lead`` the
        approach rate (Treiber and Kesting's form: the desired gap never below s0)."""
        p = self.p
        v = np.asarray(speed, dtype=float)
        brake = 2 * np.sqrt(p["max_accel"] * p["comfort_decel"])
        dynamic = v * p["time_gap"] + v * np.asarray(approach_rate, dtype=float) / brake
        return p["standstill_gap"] + np.maximum(dynamic, 0.0)

    def step(self, radar_range, range_rate, speed, acceleration=0.0) -> np.ndarray:
        p = self.p
        rng, dv, v = _batch(self.set_speed.size, radar_range, range_rate, speed)
        free = 1.0 - (np.maximum(v, 0.0) / self.set_speed) ** p["exponent"]
        target = rng >= 0.0
        s = np.where(target, np.maximum(rng, 1e-3), np.inf)
        interaction = np.where(target, (self.desired_gap(v, -dv) / s) ** 2, 0.0)
        return p["max_accel"] * (free - interaction)
