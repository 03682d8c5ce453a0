"""Peer controllers, batch first, behind the ACC's small interface:
``step(radar_range, range_rate, speed, acceleration) -> desired acceleration`` (m, m/s,
m/s, m/s²; range -1: no target), one class per law. Parameters are data
(``data/control/peers.yaml``).

- :class:`SumoACC`: SUMO's "ACC" model (Milanés & Shladover 2014 as SUMO implements it):
  speed control ``k (v_set - v)`` above 120 m of gap (or with no target), gap control
  below 100 m, the previous mode between; gap control by regime on the spacing error
  ``e = gap - tau v - d0`` and ``dv = v_lead - v``: settled ``0.07 dv + 0.23 e``, too
  close (``e < 0``) ``0.23 dv + 0.8 e``, else ``0.8 dv + 0.04 e``. ``d0 = max(0, min(75 /
  v - 5, 2))`` m is the dynamic margin SUMO adds (Xiao et al. 2018, eq. 5).
- :class:`IDM`: the Intelligent Driver Model, ``a [1 - (v/v0)^delta - (s*/s)^2]`` with
  ``s* = s0 + max(0, v T + v (v - v_lead) / (2 sqrt(a b)))``; ``v0`` is the set speed;
  with no target, only the free-road term.

Each takes the driver's time-gap setting per row (``time_gap``, s; NaN: the law's own)
and, like the ACC, shows its desired gap (``d_safe``), whether it controls on a target
(``following``) and whether it holds at a standstill (``holding``, never: these laws
have no hold) after each step, for the record. The loop that runs them clips their
commands to the car's acceleration limits (:mod:`.registry`).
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


class _Law:
    """What the peer laws share: set speeds, parameters, the time gap per row, status."""

    name = ""

    def __init__(self, set_speed, params: dict | None = None, time_gap=None):
        self.set_speed = np.atleast_1d(np.asarray(set_speed, dtype=float))
        b = self.set_speed.size
        self.p = dict(params or peer_parameters()[self.name])
        tg = np.full(b, np.nan) if time_gap is None else np.asarray(time_gap, dtype=float)
        tg = np.broadcast_to(tg, (b,))
        self.time_gap = np.where(np.isnan(tg), self.p["time_gap"], tg)
        self.d_safe = np.full(b, np.nan)
        self.following = np.zeros(b, dtype=bool)
        self.holding = np.zeros(b, dtype=bool)


class SumoACC(_Law):
    """SUMO's ACC law for a batch of cars; ``set_speed`` (B,) m/s."""

    name = "sumo-acc"

    def __init__(self, set_speed, params: dict | None = None, time_gap=None):
        super().__init__(set_speed, params, time_gap)
        self.gap_mode = np.zeros(self.set_speed.size, dtype=bool)

    def margin(self, speed) -> np.ndarray:
        """SUMO's dynamic gap margin ``d0`` (m): 2 m at low speed, none above 15 m/s."""
        p = self.p
        v = np.asarray(speed, dtype=float)
        with np.errstate(divide="ignore"):
            d0 = p["margin_scale"] / v - p["margin_offset"]
        return np.clip(np.where(v > 0, d0, np.inf), 0.0, p["margin_max"])

    def step(self, radar_range, range_rate, speed, acceleration=0.0) -> np.ndarray:
        p = self.p
        rng, dv, v = _batch(self.set_speed.size, radar_range, range_rate, speed)
        target = rng >= 0.0
        far = ~target | (rng > p["speed_control_gap"])
        near = target & (rng < p["gap_control_gap"])
        self.gap_mode = np.where(far, False, np.where(near, True, self.gap_mode))
        speed_ctl = p["speed_gain"] * (self.set_speed - v)
        self.d_safe = self.time_gap * v + self.margin(v)
        self.following = self.gap_mode & target
        e = rng - self.d_safe
        settled = (np.abs(e) < p["settled_gap"]) & (np.abs(v - self.set_speed) < p["settled_speed"])
        gains = np.where(settled[:, None], p["settled"],
                         np.where((e < 0)[:, None], p["too_close"], p["closing"]))  # fmt: skip
        gap_ctl = gains[:, 0] * dv + gains[:, 1] * e
        return np.where(self.gap_mode, gap_ctl, speed_ctl)


class IDM(_Law):
    """The Intelligent Driver Model for a batch of cars; ``set_speed`` (B,) m/s is v0."""

    name = "idm"

    def desired_gap(self, speed, approach_rate) -> np.ndarray:
        """``s* = s0 + max(0, v T + v dv / (2 sqrt(a b)))`` (m), ``dv = v - v_lead`` the
        approach rate (Treiber and Kesting's form: the desired gap never below s0)."""
        p = self.p
        v = np.asarray(speed, dtype=float)
        brake = 2 * np.sqrt(p["max_accel"] * p["comfort_decel"])
        dynamic = v * self.time_gap + v * np.asarray(approach_rate, dtype=float) / brake
        return p["standstill_gap"] + np.maximum(dynamic, 0.0)

    def step(self, radar_range, range_rate, speed, acceleration=0.0) -> np.ndarray:
        p = self.p
        rng, dv, v = _batch(self.set_speed.size, radar_range, range_rate, speed)
        free = 1.0 - (np.maximum(v, 0.0) / self.set_speed) ** p["exponent"]
        target = rng >= 0.0
        s = np.where(target, np.maximum(rng, 1e-3), np.inf)
        self.d_safe = self.desired_gap(v, -dv)
        self.following = target
        interaction = np.where(target, (self.d_safe / s) ** 2, 0.0)
        return p["max_accel"] * (free - interaction)
