"""The closed loop around a plant FMU: our sensing and controller, another tool's car.

Each control step reads the plant's outputs into the host's state, runs our sensing
(:class:`.sensing.Sensing`) and controller on them, records the step, and steps the
FMU over the control step (the communication step) with the command held: ``a_des``,
or throttle and brake pressure from our lower controller (the inverse model of the
batch's car, reading the plant's gear, engine speed and lock-up), as the scenario's
mapping asks (:mod:`fuzzyacc.vehicle.fmu`). The grade where the car is and the road's
adhesion go in too where mapped. Where the FMU reports no position (acceleration) the
speed is integrated (differenced) over the step.
"""

from __future__ import annotations

import numpy as np

from ..control.settings import DEFAULT_PROFILE
from ..vehicle.fmu import PlantFMU
from .closed_loop import Batch
from .sensing import Sensing, record_command


def run_fmu_plant(scenario, controller: str = "fuzzy-pid", control_dt: float = 0.02,
                  profile: str = DEFAULT_PROFILE, car=None, settings=None,
                  every: int = 1):  # fmt: skip
    """Run ``scenario`` against its ``plant_fmu``; returns ``(t, rec)`` as
    :func:`.closed_loop.run_arrays` for a batch of one (an FMU runs once at a time in a
    process: :class:`fuzzyacc.vehicle.fmu.PlantFMU`)."""
    bt = Batch([scenario], control_dt, profile, controller, car, every, settings, None)
    spec, ctrl = scenario.plant_fmu, bt.controller
    mu = np.array([scenario.adhesion])
    sensing = Sensing(bt)
    with PlantFMU(spec, scenario.speed0) as plant:
        out = plant.read()
        x = out.get("position", np.zeros(1))
        a = out.get("acceleration", np.zeros(1))
        for i in range(bt.n):
            _observe(bt.state, out, x, a)
            sensed = sensing.step(i)
            sensing.limit_speed(ctrl)
            a_des = np.asarray(ctrl.step(*sensed), dtype=float)
            pedals = {}
            if spec.needs_lower:
                th, pb = bt.car.command(bt.state, a_des, control_dt, scenario.grade_at(x), mu)
                pedals = {"throttle": th, "brake_pressure": pb}
            record_command(bt.rec, i, every, sensing, {
                "a_des": a_des, "d_safe": ctrl.d_safe, "following": ctrl.following,
                "holding": ctrl.holding}, x, out.get("gear", 0.0), pedals)  # fmt: skip
            v = out["speed"]
            out = plant.step(control_dt, a_des=a_des, grade=scenario.grade_at(x), adhesion=mu,
                             **pedals)  # fmt: skip
            x = out.get("position", x + 0.5 * (v + out["speed"]) * control_dt)
            a = out.get("acceleration", (out["speed"] - v) / control_dt)
    return bt.t(), bt.rec


def _observe(state, out: dict, position, acceleration) -> None:
    """The plant's outputs as the host's state, for the radar and the lower controller."""
    state.observe(out["speed"], acceleration, position, out.get("engine_speed"),
                  out.get("gear"), out.get("converter_locked"))  # fmt: skip
