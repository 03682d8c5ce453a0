"""The sensing half of the closed loop stepped from Python, and its record.

:class:`Sensing` runs the compiled sensing of :mod:`._loop` for a :class:`.closed_loop.Batch`
one control step at a time (the vehicles ahead, the radar with its noise, dropouts and
latency, all read from the host cars' state ``bt.state``); :func:`record` writes a
control step of the loop's record from what a loop stepped from Python knows, channel
by name. The loops around a Python controller (:mod:`.stepped`) and around a plant
FMU (:mod:`.fmu_plant`, :mod:`fuzzyacc.fmi.cosim`) share them.
"""

from __future__ import annotations

import numpy as np

from ..control._target import CV_CURVED
from ._loop import (
    CHANNELS,
    NO_CONTACT,
    W_A,
    W_CONTACT,
    W_GAP,
    W_LEAD_ID,
    W_RATE,
    W_RNG,
    W_SET_SPEED,
    W_TARGET,
    W_V,
    W_VLEAD,
    sense_scratch,
    sense_step,
)

_COLUMN = {name: k for k, name in enumerate(CHANNELS)}


class Sensing:
    """What the host cars' radars and sensors report, step by step."""

    def __init__(self, bt):
        self.bt = bt
        rows = bt.rec.shape[0]
        self.W, *self._carry = sense_scratch(rows, int(bt.first[-1]), bt.nbuf)
        self.ended = np.zeros(rows, dtype=bool)  # recorded at contact: held from then on

    def step(self, i: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Control step ``i``: ``(radar_range, range_rate, speed, acceleration)``, (B,)
        each (m, m/s, m/s, m/s²; range -1 where the radar sees nothing)."""
        bt, lead, W = self.bt, self.bt.lead, self.W
        sense_step(i, i * bt.control_dt, bt.state.S, lead.times, lead.speeds, lead.travelled,
                   lead.gap0, lead.t_in, lead.t_out, bt.first, bt.ahead, bt.rd, bt.geometry, W,
                   *self._carry)  # fmt: skip
        return W[W_RNG], W[W_RATE], W[W_V], W[W_A]

    @property
    def set_speed(self) -> np.ndarray:
        """The set speed (B,) m/s the road's bends allow at this step (the driver's on a
        straight road), as the compiled loop gives its controller."""
        return self.W[W_SET_SPEED]

    def limit_speed(self, controller) -> None:
        """Lower ``controller``'s set speed (its ``set_speed``, (B,) m/s) to what the
        road's bends allow, on the rows whose road has them, as the compiled loop does
        (a controller without one cruises at its own)."""
        curved = self.bt.geometry.cv[:, CV_CURVED] > 0.0
        if curved.any() and hasattr(controller, "set_speed"):
            controller.set_speed[curved] = self.set_speed[curved]

    @property
    def truth(self) -> dict[str, np.ndarray]:
        """The record's channels the sensing knows: gap, lead speed, radar range, which
        vehicle is ahead, the host's speed and acceleration."""
        W = self.W
        return {"gap": W[W_GAP], "lead_speed": W[W_VLEAD], "radar_range": W[W_RNG],
                "lead_id": W[W_LEAD_ID], "speed": W[W_V], "acceleration": W[W_A],
                "target_id": W[W_TARGET], "set_speed": W[W_SET_SPEED]}  # fmt: skip


def record(rec: np.ndarray, i: int, every: int, channels: dict) -> None:
    """Write control step ``i`` (every ``every``-th) of ``rec`` (B, N, len(CHANNELS)):
    ``channels`` by name, (B,) each or one for all."""
    if i % every:
        return
    row = rec[:, i // every]
    for name, values in channels.items():
        row[:, _COLUMN[name]] = values


def record_command(rec, i: int, every: int, sensing: Sensing, command: dict, position, gear,
                   pedals: dict) -> None:  # fmt: skip
    """Control step ``i`` of a loop around an FMU: the sensing's channels, ``command``
    (``a_des``, ``d_safe``, ``following``, ``holding``), where the car is (m), its gear
    and ``pedals`` (``throttle``, ``brake_pressure``; NaN where the lower controller is
    not ours). A run ends at contact, as in the compiled loop: the contact's step is
    recorded, and held from then on (the FMU steps on; its record does not)."""
    if i % every:
        return
    record(rec, i, every, sensing.truth | command | {
        "position": position, "gear": gear,
        "throttle": pedals.get("throttle", np.nan),
        "brake_pressure": pedals.get("brake_pressure", np.nan),
    })  # fmt: skip
    k = i // every
    if k:
        rec[sensing.ended, k] = rec[sensing.ended, k - 1]
    sensing.ended |= sensing.W[W_CONTACT] != NO_CONTACT
