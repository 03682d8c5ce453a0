"""The models inside our FMUs: the ACC and the car behind pythonfmu's ``Fmi2Slave``.

:func:`.export.export_controller` and :func:`.export.export_vehicle` build FMUs whose
script subclasses :class:`ControllerSlave` or :class:`VehicleSlave`; what the export
chose (settings, vehicle, defaults) travels in the FMU's resources as ``fmu.yaml``,
``settings.yaml`` and engine or vehicle files, read here when the FMU is instantiated.
The importing machine needs a Python with fuzzyacc and pythonfmu installed: a pythonfmu
FMU runs its model in that Python, it does not carry one.
"""

from __future__ import annotations

import math
from pathlib import Path
from xml.etree.ElementTree import Element, SubElement

from pythonfmu import (
    Boolean,
    Fmi2Causality,
    Fmi2Initial,
    Fmi2Slave,
    Fmi2Variability,
    Integer,
    Real,
    String,
)
from pythonfmu.default_experiment import DefaultExperiment

from ..control.acc import ACC
from ..control.settings import settings_from_mapping
from ..files import read_text
from ..metrics.safety import available_deceleration, takeover_needed
from ..validate import load_yaml
from ..vehicle import Vehicle, load_vehicle

# units a reader understands: FMI 2.0 unit definitions by their SI base units
_UNITS = {
    "m": {"m": "1"},
    "s": {"s": "1"},
    "m/s": {"m": "1", "s": "-1"},
    "m/s2": {"m": "1", "s": "-2"},
    "m/s3": {"m": "1", "s": "-3"},
    "MPa": {"kg": "1", "m": "-1", "s": "-2", "factor": "1000000"},
    "rpm": {"s": "-1", "rad": "1", "factor": repr(2 * math.pi / 60)},
    "N.m": {"kg": "1", "m": "2", "s": "-2"},
}
_TYPES = {float: Real, int: Integer, bool: Boolean, str: String}
# modes reported by the controller FMU
MODE_CC, MODE_FC, MODE_HOLD = 0, 1, 2


class _Described(Fmi2Slave):
    """A slave whose variables carry units and descriptions in the model description,
    its export's choices read from ``fmu.yaml`` in its resources."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self._units: dict[str, str] = {}
        res = Path(self.resources or ".")
        self.config = load_yaml(read_text(res / "fmu.yaml"), res / "fmu.yaml")

    def _add(self, name, causality, description, unit=None, *, value=None, getter=None,
             setter=None):  # fmt: skip
        """Register ``name`` (an attribute of this object unless a getter is given),
        typed by its value, parameters fixed, outputs exact at their start value."""
        if getter is None:
            setattr(self, name, value)
        kind = _TYPES[type(value if getter is None else getter())]
        extra = {}
        if causality == Fmi2Causality.parameter:
            extra["variability"] = Fmi2Variability.fixed
        else:  # inputs and outputs: Booleans and Integers change only at steps
            extra["variability"] = (
                Fmi2Variability.continuous if kind is Real else Fmi2Variability.discrete
            )
        if causality == Fmi2Causality.output:
            extra["initial"] = Fmi2Initial.exact
        var = kind(name, causality=causality, description=description, getter=getter,
                   setter=setter, **extra)  # fmt: skip
        self.register_variable(var, nested=False)
        if unit:
            self._units[name] = unit

    def to_xml(self, model_options=None) -> Element:
        root = super().to_xml(model_options or {})
        used = sorted(set(self._units.values()))
        if used:
            defs = Element("UnitDefinitions")
            for unit in used:
                SubElement(SubElement(defs, "Unit", name=unit), "BaseUnit", _UNITS[unit])
            root.insert(1, defs)  # after CoSimulation, before LogCategories
        for sv in root.iter("ScalarVariable"):
            unit = self._units.get(sv.get("name"))
            if unit:
                sv.find("Real").set("unit", unit)
        return root

    def _resource(self, name: str) -> str:
        """A file the export put in the resources (by its name there), or ``name`` as
        it is (a built-in name)."""
        path = Path(self.resources or ".") / name
        return str(path) if path.is_file() else name


class ControllerSlave(_Described):
    """The ACC (upper controller, safe distance, mode switch, saturation) and optionally
    the lower controller, one car: the ACC at its control step, the lower controller at
    the communication step where that is shorter."""

    description = "fuzzyacc: fuzzy-PID adaptive cruise control (upper and lower controller)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        p, i, o = Fmi2Causality.parameter, Fmi2Causality.input, Fmi2Causality.output
        cfg = self.config
        self._add("controller", p, "fuzzy-pid, or pid (the gains unscheduled)",
                  value=cfg["controller"])  # fmt: skip
        self._add("profile", p, "saturation profile: paper or iso15622", value=cfg["profile"])
        self._add("policy", p, "safe-distance policy", value=cfg["policy"])
        self._add("control_step", p, "the controller's period", "s", value=cfg["control_step"])
        self._add("lower_controller", p, "turn a_des into throttle and brake pressure",
                  value=bool(cfg["lower_controller"]))  # fmt: skip
        self.settings_data = load_yaml(
            read_text(Path(self._resource("settings.yaml"))), "settings.yaml"
        )
        for key, value in self.settings_data.items():  # the scalar settings
            if type(value) in (float, int, bool):
                self._add(f"settings.{key}", p, f"settings: {key}",
                          getter=lambda k=key: self.settings_data[k],
                          setter=lambda v, k=key: self.settings_data.__setitem__(k, v))  # fmt: skip
        inputs = (
            ("radar_range", "radar range to the target, -1 for none", "m", -1.0),
            ("range_rate", "radar range rate (lead speed minus own)", "m/s", 0.0),
            ("speed", "own speed", "m/s", 0.0),
            ("acceleration", "own acceleration", "m/s2", 0.0),
            ("set_speed", "the driver's set speed", "m/s", float(cfg["set_speed"])),
            ("time_gap", "the driver's time-gap setting, 0 for the policy's", "s", 0.0),
        )
        for name, text, unit, start in inputs:
            self._add(name, i, text, unit, value=start)
        self._add("driver_override", i, "the driver overrides: outputs zero, ACC re-engages "
                  "on release", value=False)  # fmt: skip
        self._add("grade", i, "road grade under the car, rise over run", value=0.0)
        self._add("adhesion", i, "factor on the tyres' friction coefficient", value=1.0)
        self._add("gear", i, "the car's gear (lower controller)", value=1)
        self._add("engine_speed", i, "the engine's speed (lower controller)", "rpm", value=800.0)
        self._add("converter_locked", i, "lock-up clutch closed (lower controller)", value=False)
        self._add("a_des", o, "desired acceleration", "m/s2", value=0.0)
        self._add("throttle", o, "throttle 0..1 (lower controller)", value=0.0)
        self._add("brake_pressure", o, "brake pressure command (lower controller)", "MPa",
                  value=0.0)  # fmt: skip
        self._add("d_safe", o, "safe distance", "m", value=0.0)
        self._add("mode", o, "0 cruise (CC), 1 following (FC), 2 standstill hold", value=0)
        self._add("takeover_request", o, "the deceleration needed, once the command has "
                  "ramped, exceeds what the ACC and the road give", value=False)  # fmt: skip
        self.default_experiment = DefaultExperiment(start_time=0.0, step_size=cfg["control_step"])
        self._acc = None

    def exit_initialization_mode(self):
        self._settings = settings_from_mapping(self.settings_data, self._resource("settings.yaml"))
        self._engage()
        self._next_upper = 0.0  # s: when the ACC runs next (short communication steps)
        self._car = self._state = None
        params = load_vehicle(self._resource(self.config["vehicle"]))
        self._road = params.road  # the tyres' friction and gravity, for the request
        if self.lower_controller:
            self._car = Vehicle(params)
            self._state = self._car.initial_state(1)

    def _engage(self) -> None:
        self._acc = ACC([self.set_speed], self.control_step, self.profile, self.policy,
                        scheduled=self.controller == "fuzzy-pid",
                        settings=self._settings)  # fmt: skip
        self._a_min = self._acc.profile.a_min

    def do_step(self, current_time, step_size):
        """Communication steps of whole control steps run the ACC (and lower controller)
        once per control step; shorter ones run the ACC at its control step, holding
        ``a_des`` between, and the lower controller at every communication step (the
        rate our own loop runs it at the plant's step)."""
        if step_size >= self.control_step * (1 - 1e-9):
            for _ in range(max(round(step_size / self.control_step), 1)):
                self._upper()
                self._lower(self.control_step)
            return True
        due = current_time >= self._next_upper - 1e-9 * self.control_step
        if due:
            self._next_upper += self.control_step
        if due or self.driver_override:  # the driver's foot counts at once
            self._upper()
        self._lower(step_size)
        return True

    def _upper(self) -> None:
        if self.driver_override:
            self._acc = None
            self.a_des = 0.0
            self.mode, self.takeover_request = MODE_CC, False
            return
        if self._acc is None:
            self._engage()
        acc = self._acc
        acc.set_speed = self.set_speed
        acc.set_time_gap(self.time_gap if self.time_gap > 0 else math.nan)
        self.a_des = float(acc.step(self.radar_range, self.range_rate, self.speed,
                                    self.acceleration)[0])  # fmt: skip
        self.d_safe = float(acc.d_safe[0])
        self.mode = MODE_HOLD if acc.holding[0] else MODE_FC if acc.following[0] else MODE_CC
        self.takeover_request = self.radar_range >= 0 and self._takeover(acc)

    def _takeover(self, acc) -> bool:
        """The request by the rule the runs are scored by (:mod:`..metrics.safety`), on
        the target's estimated braking, the grade and the adhesion given."""
        available = available_deceleration(0.0, lambda x: self.grade, -self._a_min,
                                           self._road.adhesion * self.adhesion,
                                           self._road.gravity)  # fmt: skip
        braking = -float(acc.lead_acceleration[0])
        return takeover_needed(self.speed, self.speed + self.range_rate, self.radar_range,
                               braking, self.a_des, float(available))  # fmt: skip

    def _lower(self, dt: float) -> None:
        """The pedals for ``a_des`` over the next ``dt`` s (the driver's when overriding)."""
        if self.driver_override:
            self.throttle = self.brake_pressure = 0.0
        elif self._car is not None:
            self._state.observe(self.speed, self.acceleration, engine_rpm=self.engine_speed,
                                gear=self.gear, locked=self.converter_locked)  # fmt: skip
            th, pb = self._car.command(self._state, self.a_des, dt, self.grade, self.adhesion)
            self.throttle, self.brake_pressure = float(th[0]), float(pb[0])


class VehicleSlave(_Described):
    """Our car (engine, converter, gearbox, brakes, tyres, road loads), one car, at the
    plant's step inside each communication step; optionally with our lower controller
    tracking ``a_des``."""

    description = "fuzzyacc: longitudinal car with a 6-speed automatic (and lower controller)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        p, i, o = Fmi2Causality.parameter, Fmi2Causality.input, Fmi2Causality.output
        cfg = self.config
        self._add("initial_speed", p, "speed at the start, cruising steadily", "m/s",
                  value=float(cfg["initial_speed"]))  # fmt: skip
        self._add("settle_time", p, "time the powertrain settles at the start speed", "s",
                  value=float(cfg["settle_time"]))  # fmt: skip
        self._add("plant_step", p, "the plant's integration step", "s", value=cfg["plant_step"])
        self._add("track_a_des", p, "our lower controller turns a_des into the pedals "
                  "(throttle and brake_pressure ignored)",
                  value=bool(cfg["track_a_des"]))  # fmt: skip
        self._add("throttle", i, "throttle 0..1", value=0.0)
        self._add("brake_pressure", i, "brake pressure command", "MPa", value=0.0)
        self._add("grade", i, "road grade, rise over run", value=0.0)
        self._add("adhesion", i, "factor on the tyres' friction coefficient", value=1.0)
        self._add("a_des", i, "desired acceleration (with track_a_des)", "m/s2", value=0.0)
        self._add("speed", o, "speed", "m/s", value=float(cfg["initial_speed"]))
        self._add("acceleration", o, "acceleration", "m/s2", value=0.0)
        self._add("position", o, "distance travelled", "m", value=0.0)
        self._add("gear", o, "gear engaged", value=1)
        self._add("engine_speed", o, "engine speed", "rpm", value=0.0)
        self._add("converter_locked", o, "lock-up clutch closed", value=False)
        self._add("wheel_torque", o, "torque at the wheels, drive less brakes", "N.m", value=0.0)
        self._car = Vehicle(load_vehicle(self._resource(cfg["vehicle"])))

    def exit_initialization_mode(self):
        self._state = self._car.cruising_state(1, self.initial_speed, self.plant_step,
                                               self.settle_time)  # fmt: skip
        self._publish()

    def do_step(self, current_time, step_size):
        n = max(round(step_size / self.plant_step), 1)
        car, s, dt = self._car, self._state, self.plant_step
        road = {"grade": self.grade, "adhesion": self.adhesion, "dt": dt, "every": n}
        if self.track_a_des:
            run = car.follow(s, self.a_des, n * dt, **road)
        else:
            run = car.run(s, n * dt, self.throttle, self.brake_pressure, **road)
        self._publish(float(run["wheel_force"][0, -1]))
        return True

    def _publish(self, wheel_force: float = 0.0) -> None:
        s = self._state
        self.speed, self.acceleration = float(s.speed[0]), float(s.acceleration[0])
        self.position = float(s.position[0])
        self.gear = int(s.gear[0])
        self.engine_speed = float(s.engine_rpm[0])
        self.converter_locked = bool(s.locked[0])
        self.wheel_torque = wheel_force * self._car.params.wheels.rolling_radius
