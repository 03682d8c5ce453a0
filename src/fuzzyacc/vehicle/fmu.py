"""A plant FMU (FMI 2.0 co-simulation) as the host car, stepped with fmpy.

A scenario's ``host.vehicle: {fmu: car.fmu, inputs: {...}, outputs: {...}}`` names the
FMU and maps its variables onto ours (:class:`FmuPlantSpec`): ``inputs`` maps our
signals to the FMU's input variables, ``outputs`` our quantities to its outputs. The
signals a plant may take (:data:`PLANT_INPUTS`): ``a_des`` (m/s², the upper
controller's command: a plant that tracks it itself), ``throttle`` (0..1) and
``brake_pressure`` (MPa) (from our lower controller, which then needs the plant's
``gear``, ``engine_speed`` and ``converter_locked``), ``grade`` (rise over run, at the
car's position) and ``adhesion`` (factor on the tyres' friction). The quantities it may
report (:data:`PLANT_OUTPUTS`): ``speed`` (m/s, required), ``acceleration`` (m/s²; the
speed's change over the step where not given), ``position`` (m; the speed integrated
where not given), ``gear``, ``engine_speed`` (rpm), ``converter_locked``. ``start_speed``
names the parameter that takes the host's start speed (m/s), ``parameters`` sets others.

fmpy comes with the ``fmi`` extra (``pip install fuzzyacc[fmi]``).
"""

from __future__ import annotations

import atexit
import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import FuzzyaccError, require

#: Our signals a plant FMU may take as inputs (name: unit).
PLANT_INPUTS = {
    "a_des": "m/s2",
    "throttle": "1",
    "brake_pressure": "MPa",
    "grade": "1",
    "adhesion": "1",
}
#: Our quantities a plant FMU may report (name: unit).
PLANT_OUTPUTS = {
    "speed": "m/s",
    "acceleration": "m/s2",
    "position": "m",
    "gear": "1",
    "engine_speed": "rpm",
    "converter_locked": "1",
}
#: What our lower controller reads of the plant besides speed and acceleration.
LOWER_NEEDS = ("gear", "engine_speed", "converter_locked")


def _fmpy():
    require("fmpy.fmi2", "fmi", "a plant FMU")
    import fmpy

    return fmpy


@dataclass(frozen=True)
class FmuPlantSpec:
    """A plant FMU and how its variables map onto ours (module doc). Mappings are
    tuples of ``(ours, the FMU's)`` pairs so the spec can key a batch."""

    path: str
    inputs: tuple[tuple[str, str], ...]
    outputs: tuple[tuple[str, str], ...]
    parameters: tuple[tuple[str, float], ...] = ()
    start_speed: str | None = None

    @property
    def needs_lower(self) -> bool:
        """Whether our lower controller turns ``a_des`` into its pedals."""
        return any(k in ("throttle", "brake_pressure") for k, _ in self.inputs)

    def check(self) -> None:
        """Raise :class:`FuzzyaccError` (naming the field) where the mapping does not fit
        the FMU: an unknown signal, a variable it lacks or of the wrong causality, a
        missing ``speed`` or what the lower controller needs."""
        variables = {v.name: v for v in _model_description(self.path).modelVariables}

        def need(field_: str, name: str, causality: tuple[str, ...]) -> None:
            v = variables.get(name)
            if v is None or v.causality not in causality:
                have = sorted(n for n, x in variables.items() if x.causality in causality)
                raise FuzzyaccError(
                    f"{field_}: {name!r} is not {'an' if causality[0][0] in 'io' else 'a'} "
                    f"{causality[0]} of {Path(self.path).name} ({', '.join(have) or 'none'})"
                )

        for side, known, causality in (
            ("inputs", PLANT_INPUTS, ("input",)),
            ("outputs", PLANT_OUTPUTS, ("output",)),
        ):
            for ours, theirs in getattr(self, side):
                if ours not in known:
                    raise FuzzyaccError(f"{side}.{ours}: not one of ours ({', '.join(known)})")
                need(f"{side}.{ours}", theirs, causality)
        for name, _ in self.parameters:
            need(f"parameters.{name}", name, ("parameter",))
        if self.start_speed is not None:
            need("start_speed", self.start_speed, ("parameter",))
        given = dict(self.outputs)
        if "speed" not in given:
            raise FuzzyaccError("outputs.speed: required (the FMU's speed output, m/s)")
        if not any(k in ("a_des", "throttle", "brake_pressure") for k, _ in self.inputs):
            raise FuzzyaccError("inputs: map a_des, or throttle and brake_pressure")
        missing = [k for k in LOWER_NEEDS if k not in given]
        if self.needs_lower and missing:
            raise FuzzyaccError(
                f"outputs.{missing[0]}: required with throttle or brake_pressure inputs "
                "(our lower controller reads gear, engine_speed and converter_locked)"
            )


def _model_description(path: str):
    fmpy = _fmpy()
    try:
        return fmpy.read_model_description(path)
    except Exception as err:  # fmpy raises plain exceptions for a file that is no FMU
        raise FuzzyaccError(
            f"fmu: {Path(path).name} is not an FMI 2.0 FMU ({type(err).__name__})"
        ) from None


# One instance per FMU and process, kept and reset between runs: a pythonfmu FMU (ours
# among them) cannot be instantiated twice in one process, neither side by side nor
# after the first instance is freed (seen: fmpy's instantiate fails, or the process
# crashes), while fmi2Reset makes it new as often as asked.
_POOL: dict[tuple, tuple] = {}
_BUSY: set[tuple] = set()


def _pooled(path: str):
    """The process's instance of the FMU at ``path`` (by file and content stamp), its
    model description and its folder, made on first use."""
    stat = Path(path).stat()
    key = (str(Path(path).resolve()), stat.st_mtime_ns, stat.st_size)
    if key not in _POOL:
        fmpy = _fmpy()
        md = _model_description(path)
        folder = fmpy.extract(path)
        atexit.register(shutil.rmtree, folder, True)
        fmu = fmpy.fmi2.FMU2Slave(guid=md.guid, unzipDirectory=folder, instanceName="fuzzyacc",
                                  modelIdentifier=md.coSimulation.modelIdentifier)  # fmt: skip
        fmu.instantiate()
        _POOL[key] = (fmu, md)
    return key, *_POOL[key]


class PlantFMU:
    """An FMU (a plant's, or any whose variables ``spec`` maps: the co-simulation
    master steps a controller FMU so too) for one run, set up with ``start_speed``
    (m/s, where the spec names a parameter for it).

    :meth:`step` sets the inputs (ours by name), advances ``h`` s and returns the
    outputs it maps, ours by name, as arrays of one (a batch of one car); :meth:`read`
    returns them without stepping. One run of an FMU at a time in a process (a context
    manager: the instance is reset on leaving)."""

    def __init__(self, spec: FmuPlantSpec, start_speed: float = 0.0):
        self.spec = spec
        self._key, self._fmu, md = _pooled(spec.path)
        if self._key in _BUSY:
            raise FuzzyaccError(f"fmu: {Path(spec.path).name} is already running in this process")
        _BUSY.add(self._key)
        self._vars = {v.name: v for v in md.modelVariables}
        self._inputs = dict(spec.inputs)
        self.t = 0.0
        try:
            fmu = self._fmu
            fmu.setupExperiment(startTime=0.0)
            values = dict(spec.parameters)
            if spec.start_speed is not None:
                values[spec.start_speed] = float(np.asarray(start_speed).reshape(-1)[0])
            for name, value in values.items():
                self._set(name, value)
            fmu.enterInitializationMode()
            fmu.exitInitializationMode()
        except BaseException:
            self.close()
            raise

    def _set(self, name: str, value) -> None:
        v, fmu = self._vars[name], self._fmu
        value = np.asarray(value).reshape(-1)[0]
        if v.type == "Real":
            fmu.setReal([v.valueReference], [float(value)])
        elif v.type == "Integer":
            fmu.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            fmu.setBoolean([v.valueReference], [bool(value)])
        else:
            raise FuzzyaccError(f"{name}: a {v.type} variable cannot be set")

    def _get(self, name: str) -> float:
        v, fmu = self._vars[name], self._fmu
        if v.type == "Real":
            return fmu.getReal([v.valueReference])[0]
        if v.type == "Integer":
            return float(fmu.getInteger([v.valueReference])[0])
        return float(fmu.getBoolean([v.valueReference])[0])

    def read(self) -> dict[str, np.ndarray]:
        """The mapped outputs, ours by name, arrays of one."""
        return {ours: np.array([self._get(theirs)]) for ours, theirs in self.spec.outputs}

    def step(self, h: float, **inputs) -> dict[str, np.ndarray]:
        """Set ``inputs`` (ours by name; unmapped ones are ignored), step ``h`` s."""
        for ours, value in inputs.items():
            if ours in self._inputs:
                self._set(self._inputs[ours], value)
        self._fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        self.t += h
        return self.read()

    def close(self) -> None:
        """End the run: the instance is reset for the next."""
        if self._key not in _BUSY:
            return
        try:
            self._fmu.terminate()
        except Exception:  # an instance that failed to initialise: reset it all the same
            pass
        self._fmu.reset()
        _BUSY.discard(self._key)

    def __enter__(self) -> PlantFMU:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
