"""A fixed-step co-simulation master: a controller FMU and a plant FMU on a scenario.

The scenario's vehicles, road and radar are ours (:class:`fuzzyacc.sim.sensing.Sensing`,
read from the plant's outputs). Each communication step, in Gauss-Seidel order: the
plant's outputs give the radar's report and the host's own sensors, which the
controller FMU takes and steps on; its command then goes to the plant FMU for the same
step (so neither waits a step for the other, as in our own loop). A controller FMU
with its lower controller sends throttle and brake pressure, held over the step, and
the plant applies them as they are; without, it sends ``a_des`` and the plant (ours,
with ``track_a_des``) tracks it at its own step.
"""

from __future__ import annotations

from pathlib import Path

from ..control.settings import DEFAULT_PROFILE
from ..errors import FuzzyaccError
from ..sim.closed_loop import Batch, run_frame
from ..sim.sensing import Sensing, record_command
from ..vehicle.fmu import FmuPlantSpec, PlantFMU

# our car FMU's variables, as its mapping (:mod:`.slaves`)
_CAR_INPUTS = ("a_des", "throttle", "brake_pressure", "grade", "adhesion")
_CAR_OUTPUTS = ("speed", "acceleration", "position", "gear", "engine_speed", "converter_locked")
_ACC_INPUTS = ("radar_range", "range_rate", "speed", "acceleration", "set_speed", "time_gap",
               "grade", "adhesion", "gear", "engine_speed", "converter_locked")  # fmt: skip
_ACC_OUTPUTS = ("a_des", "throttle", "brake_pressure", "d_safe", "mode")


def _same(names) -> tuple[tuple[str, str], ...]:
    return tuple((n, n) for n in names)


def _starts(controller_fmu) -> dict[str, str]:
    """The start values (text) of an ACC FMU's parameters, by name."""
    from fmpy import read_model_description

    return {v.name: str(v.start) for v in read_model_description(str(controller_fmu)).modelVariables
            if v.causality == "parameter"}  # fmt: skip


def _check_policy(starts: dict, controller_fmu, scenario) -> None:
    """The FMU's safe-distance policy must be the scenario's where it has a vehicle to
    follow (the master sets no String parameter: pythonfmu 0.7's setString crashed)."""
    policy = starts.get("policy")
    if scenario.has_lead and policy not in (None, scenario.policy):
        raise FuzzyaccError(
            f"{Path(controller_fmu).name}: policy {policy}, the scenario's is "
            f"{scenario.policy}: export it with --policy {scenario.policy}"
        )


def cosimulate(scenario, controller_fmu, plant_fmu, step: float = 0.02, settings=None):
    """Run ``scenario`` with ``controller_fmu`` (our ACC's interface, :mod:`.slaves`)
    against ``plant_fmu`` (our car FMU's path, or a :class:`FmuPlantSpec` for another)
    at the communication ``step`` (s); returns :func:`fuzzyacc.simulate`'s DataFrame.
    The controller FMU must hold the scenario's safe-distance policy (it is an error
    otherwise); ``settings`` only place a ``safe`` start gap (the FMU holds its own).
    An FMU runs once at a time in a process (:class:`PlantFMU`)."""
    starts = _starts(controller_fmu)
    lower = starts.get("lower_controller", "").lower() == "true"
    if not isinstance(plant_fmu, FmuPlantSpec):
        plant_fmu = FmuPlantSpec(str(plant_fmu), _same(_CAR_INPUTS), _same(_CAR_OUTPUTS),
                                 (("track_a_des", float(not lower)),), "initial_speed")  # fmt: skip
    bt = Batch([scenario], step, scenario.profile or DEFAULT_PROFILE, None, None, 1, settings, None)
    gap = scenario.time_gap if scenario.time_gap is not None else 0.0
    _check_policy(starts, controller_fmu, scenario)
    acc_spec = FmuPlantSpec(str(controller_fmu), _same(_ACC_INPUTS), _same(_ACC_OUTPUTS))
    sensing = Sensing(bt)
    with PlantFMU(plant_fmu, scenario.speed0) as plant, PlantFMU(acc_spec) as acc:
        out = plant.read()
        for i in range(bt.n):
            bt.state.observe(out["speed"], out["acceleration"], out["position"],
                             out.get("engine_speed"), out.get("gear"),
                             out.get("converter_locked"))  # fmt: skip
            rng, rate, v, a = sensing.step(i)
            road = {"grade": scenario.grade_at(out["position"]), "adhesion": [scenario.adhesion]}
            cmd = acc.step(step, radar_range=rng, range_rate=rate, speed=v, acceleration=a,
                           set_speed=sensing.set_speed[:1], time_gap=[gap], **road,
                           gear=out.get("gear", [1]), engine_speed=out.get("engine_speed", [0]),
                           converter_locked=out.get("converter_locked", [0]))  # fmt: skip
            mode = cmd["mode"]
            pedals = (
                {"throttle": cmd["throttle"], "brake_pressure": cmd["brake_pressure"]}
                if lower
                else {}
            )  # held over the step; else the car tracks a_des
            record_command(bt.rec, i, 1, sensing, {
                "a_des": cmd["a_des"], "d_safe": cmd["d_safe"], "following": mode == 1,
                "holding": mode == 2}, out["position"], out.get("gear", 0.0), pedals)  # fmt: skip
            out = plant.step(step, a_des=cmd["a_des"], **road, **pedals)
    return run_frame(scenario, bt.t(), bt.rec[0])
