"""Scenario files (YAML): what a test is, in the units a user writes.

The format is documented in ``docs/scenarios.md`` and published as a JSON Schema
(``docs/scenario.schema.json``, :func:`json_schema`). In short::

    name: ...                      # optional; the file's stem otherwise
    description: ...
    duration_s: 60
    beyond_authority: false        # built to need more than an ACC may command
    run: {control_rate_hz: 50, seed: 0}
    host: {speed_kmh: 50, set_speed_kmh: 60, policy: constant-time-gap, time_gap_s: 1.5,
           profile: iso15622, vehicle: c-class-hatchback}
    road: {grade_pct: 6, adhesion: 1.0}          # or grade: {x_m: [...], pct: [...]}
    radar: {range_m: 150, range_noise_m: 0.2, rate_noise_ms: 0.1, dropout: 0.05,
            latency_s: 0.1}
    lead: {gap_m: 20, in_lane_s: [0, null], profile: {t_s: [0, 10], speed_kmh: [50, 0]}}
    vehicles:                      # or more vehicles (not with lead:)
      - {gap_m: 30, speed_kmh: 80, events: [{at_s: 10, brake: {rate_ms2: 4, to_kmh: 0}}]}
    reference: {source: ..., figure: 20, figures: {min_speed_kmh: 70.0}}

Units are in the key (``_s``, ``_m``, ``_kmh``, ``_ms``, ``_ms2``, ``_pct``) and
converted here, once. Any number may be a range ``{min: a, max: b}`` instead: it is drawn
uniformly from the run's seed (the same file and seed give the same scenario). Unknown
keys are errors; errors name the file and the field's path.
"""

from __future__ import annotations

import functools
import itertools
import math
import zlib
from importlib import resources
from pathlib import Path
from typing import Annotated, ClassVar, Literal

import numpy as np
from pydantic import AfterValidator, BaseModel, Field, model_validator

from ..control.settings import POLICIES, PROFILES
from ..errors import FormatError, FuzzyaccError, did_you_mean
from ..figures import REFERENCE_KEYS
from ..files import confined, read_text
from ..units import kmh_to_ms
from ..validate import FROZEN, NonNegative, Positive, Real, load_yaml, validate
from ..vehicle.fmu import FmuPlantSpec
from .behaviour import accelerations, ramps
from .cycles import CYCLES, drive_cycle
from .scenario import OtherVehicle, Radar, Scenario

SAFE_DISTANCE_POLICIES = POLICIES
PLANT_STEP_S = 0.004  # control periods must be whole multiples of the plant's step


def _run_name(name: str) -> str:
    if name.startswith(".") or any(c in name for c in "/\\") or not name.isprintable():
        raise ValueError("a name may not start with a dot or hold a folder separator or a "
                         "control character: it names the run's figure files")  # fmt: skip
    return name


#: a scenario's name, which names its figure files too
RunName = Annotated[str, Field(min_length=1, max_length=200), AfterValidator(_run_name)]
#: the fastest a vehicle of a scenario may go (km/h): road vehicles, with room to spare
MAX_SPEED_KMH = 400.0
Speed = Annotated[Real, Field(ge=0, le=MAX_SPEED_KMH)]


class _Strict(BaseModel):
    model_config = FROZEN


class PlantFmu(_Strict):
    """A plant FMU as the host (:mod:`fuzzyacc.vehicle.fmu`): ours -> its variables."""

    fmu: str  # relative to this file
    inputs: dict[str, str]
    outputs: dict[str, str]
    parameters: dict[str, Real] = {}
    start_speed: str | None = None  # its parameter that takes the host's start speed


class Host(_Strict):
    speed_kmh: Speed
    set_speed_kmh: Annotated[Speed, Field(gt=0)]
    policy: Literal[POLICIES] = "constant-time-gap"
    time_gap_s: Annotated[Real, Field(ge=0.5, le=5)] | None = None  # the policy's otherwise
    profile: Literal[PROFILES] | None = None  # saturation; the run's otherwise
    # a vehicle file (relative to this file), a built-in name, or a plant FMU
    vehicle: str | PlantFmu | None = None


class Run(_Strict):
    control_rate_hz: Annotated[Real, Field(gt=0, le=250)] = 50.0
    seed: Annotated[int, Field(ge=0, lt=2**53)] = 0

    @model_validator(mode="after")
    def _whole_steps(self):
        steps = 1.0 / self.control_rate_hz / PLANT_STEP_S
        if abs(steps - round(steps)) > 1e-9:
            raise ValueError(
                f"control_rate_hz: the period must be a whole number of the plant's "
                f"{PLANT_STEP_S * 1e3:g} ms steps (50, 25, 10 Hz ...)"
            )
        return self


class _Knots(_Strict):
    """Knots of a piecewise function: ``AXES`` names its abscissa and its values."""

    AXES: ClassVar[tuple[str, str]]

    @model_validator(mode="after")
    def _knots(self):
        x, y = self.AXES
        _knots_check(getattr(self, x), getattr(self, y), x, y)
        return self


class Grade(_Knots):
    AXES = ("x_m", "pct")
    x_m: list[NonNegative] = Field(min_length=1)
    pct: list[Annotated[Real, Field(ge=-30, le=30)]] = Field(min_length=1)


class Road(_Strict):
    grade_pct: Annotated[Real, Field(ge=-30, le=30)] | None = None
    grade: Grade | None = None
    adhesion: Annotated[Real, Field(gt=0, le=1.5)] = 1.0  # factor on the dry-road friction

    @model_validator(mode="after")
    def _one_grade(self):
        if self.grade_pct is not None and self.grade is not None:
            raise ValueError("give grade_pct or grade, not both")
        return self


class RadarSpec(_Strict):
    range_m: Annotated[Real, Field(gt=0, le=500)] = 150.0
    range_noise_m: NonNegative = 0.0
    rate_noise_ms: NonNegative = 0.0
    dropout: Annotated[Real, Field(ge=0, lt=1)] = 0.0
    latency_s: Annotated[Real, Field(ge=0, le=2)] = 0.0


def _knots_check(t, v, tn, vn):
    if len(t) != len(v):
        raise ValueError(f"{tn} and {vn} must have the same length")
    if t[0] != 0:
        raise ValueError(f"{tn} must start at 0")
    if any(b <= a for a, b in itertools.pairwise(t)):
        raise ValueError(f"{tn} must increase")


class Profile(_Knots):
    AXES = ("t_s", "speed_kmh")
    t_s: list[NonNegative] = Field(min_length=1)
    speed_kmh: list[Speed] = Field(min_length=1)


class AccelProfile(_Knots):
    AXES = ("t_s", "accel_ms2")
    t_s: list[NonNegative] = Field(min_length=1)
    accel_ms2: list[Annotated[Real, Field(ge=-12, le=6)]] = Field(min_length=1)


class Cycle(_Strict):
    name: Literal[CYCLES]
    start_s: NonNegative = 0.0  # where in the cycle the run starts


class TraceSpec(_Strict):
    file: str  # a trace file (relative to this file) or a bundled OpenACC pair's name
    time: str | None = None
    speed: str | None = None
    speed_unit: Literal["m/s", "km/h", "mph"] | None = None


class SpeedChange(_Strict):
    rate_ms2: Annotated[Real, Field(gt=0, le=12)]
    to_kmh: Speed


class CutIn(_Strict):
    gap_m: Positive | None = None  # the vehicle's gap_m otherwise


class Event(_Strict):
    at_s: NonNegative
    brake: SpeedChange | None = None
    accelerate: SpeedChange | None = None
    cut_in: CutIn | Literal[True] | None = None
    cut_out: Literal[True] | None = None

    @model_validator(mode="after")
    def _one(self):
        given = [k for k in ("brake", "accelerate", "cut_in", "cut_out") if getattr(self, k)]
        if len(given) != 1:
            raise ValueError("an event is one of brake, accelerate, cut_in, cut_out")
        return self


class VehicleSpec(_Strict):
    name: str = ""
    gap_m: Positive | Literal["safe"] | None = None  # when first in lane
    speed_kmh: Speed | None = None  # at the start (profiles give their own)
    in_lane_s: tuple[NonNegative, NonNegative | None] | None = None
    profile: Profile | None = None
    accel_profile: AccelProfile | None = None
    cycle: Literal[CYCLES] | Cycle | None = None
    trace: TraceSpec | str | None = None
    events: list[Event] = []

    @model_validator(mode="after")
    def _consistent(self):
        ways = [k for k in ("profile", "accel_profile", "cycle", "trace") if getattr(self, k)]
        if len(ways) > 1:
            raise ValueError(f"one behaviour per vehicle, got {' and '.join(ways)}")
        changes = [e for e in self.events if e.brake or e.accelerate]
        if changes and ways:
            raise ValueError(f"brake/accelerate events and {ways[0]} do not go together")
        if self.speed_kmh is None and not (self.profile or self.cycle or self.trace):
            raise ValueError("speed_kmh: needed without a profile, cycle or trace")
        lane = [e for e in self.events if e.cut_in or e.cut_out]
        if lane and self.in_lane_s is not None:
            raise ValueError("give in_lane_s or cut_in/cut_out events, not both")
        cut_in = [e for e in self.events if e.cut_in]
        has_gap = cut_in and isinstance(cut_in[0].cut_in, CutIn) and cut_in[0].cut_in.gap_m
        if self.gap_m is None and not has_gap:
            raise ValueError("gap_m: needed (or a cut_in event's gap_m)")
        if len(cut_in) > 1 or len([e for e in self.events if e.cut_out]) > 1:
            raise ValueError("events: at most one cut_in and one cut_out")
        return self


class Reference(_Strict):
    source: str
    figure: Annotated[int, Field(gt=0)] | None = None  # the source's figure number
    figures: dict[Literal[REFERENCE_KEYS], Real]


class ScenarioFile(_Strict):
    name: RunName | None = None
    description: str = ""
    duration_s: Annotated[Real, Field(gt=0, le=3600)]
    beyond_authority: bool = False
    run: Run = Run()
    host: Host
    road: Road = Road()
    radar: RadarSpec = RadarSpec()
    lead: VehicleSpec | None = None
    vehicles: list[VehicleSpec] = Field(default=[], max_length=16)
    reference: Reference | None = None

    @model_validator(mode="after")
    def _lead_or_vehicles(self):
        if self.lead is not None and self.vehicles:
            raise ValueError("give lead (one vehicle) or vehicles (a list), not both")
        return self


# -- random ranges -----------------------------------------------------------------------
def _is_range(x) -> bool:
    return (
        isinstance(x, dict)
        and set(x) == {"min", "max"}
        and all(isinstance(x[k], int | float) and not isinstance(x[k], bool) for k in x)
    )


def _resolve(data, pick, path=""):
    """``data`` with every ``{min, max}`` range replaced by ``pick(path, lo, hi)``."""
    if _is_range(data):
        return pick(path, float(data["min"]), float(data["max"]))
    if isinstance(data, dict):
        return {k: _resolve(v, pick, f"{path}.{k}") for k, v in data.items()}
    if isinstance(data, list):
        return [_resolve(v, pick, f"{path}[{i}]") for i, v in enumerate(data)]
    return data


def _ranges_checked(data, where) -> None:
    bad = []

    def check(path, lo, hi):
        if not lo <= hi:
            bad.append(f"{path.lstrip('.')}: a range needs min <= max, got {lo:g} > {hi:g}")
        return lo

    _resolve(data, check)
    if bad:
        raise FormatError(where, None, bad[0])


def _seed(data) -> int:
    run = data.get("run") if isinstance(data, dict) else None
    seed = run.get("seed", 0) if isinstance(run, dict) else 0
    return seed if isinstance(seed, int) and not isinstance(seed, bool) and seed >= 0 else 0


def draw(data, where, seed: int | None = None):
    """The file's mapping with its ranges drawn (each from its own stream of the run's
    seed, keyed by the field's path: adding a range elsewhere changes no other draw).
    Both ends of every range are validated first, so an error names the field."""
    found = []
    _resolve(data, lambda p, lo, hi: found.append(p) or lo)
    if not isinstance(data, dict) or not found:
        return data
    _ranges_checked(data, where)
    for end in ("min", "max"):  # intervals: if both ends are valid, so is every draw
        validate(ScenarioFile, _resolve(data, lambda p, lo, hi, e=end: lo if e == "min" else hi),
                 where, "scenario fields")  # fmt: skip
    seed = _seed(data) if seed is None else seed

    def pick(path, lo, hi):
        rng = np.random.default_rng([seed, zlib.crc32(path.encode())])
        return float(rng.uniform(lo, hi)) if hi > lo else lo

    return _resolve(data, pick)


# -- to SI -------------------------------------------------------------------------------
def _behaviour(v: VehicleSpec, duration: float, base: Path | None, where, at: str):
    """Speed-profile knots (s, m/s) of a vehicle."""
    if v.profile:
        return list(v.profile.t_s), [float(x) for x in kmh_to_ms(v.profile.speed_kmh)]
    v0 = float(kmh_to_ms(v.speed_kmh)) if v.speed_kmh is not None else 0.0
    if v.accel_profile:
        return accelerations(v0, v.accel_profile.t_s, v.accel_profile.accel_ms2, duration)
    if v.cycle:
        cycle = v.cycle if isinstance(v.cycle, Cycle) else Cycle(name=v.cycle)
        t, speed = drive_cycle(cycle.name)
        keep = t >= cycle.start_s
        return list(t[keep] - cycle.start_s), list(speed[keep])
    if v.trace:
        try:
            return _trace_knots(v.trace, base, where, f"{at}.trace")
        except FormatError as err:  # the trace's own error, placed in this file
            raise FormatError(where, None, f"{at}.trace: {err}") from None
    changes = [
        (
            e.at_s,
            (e.brake or e.accelerate).rate_ms2,
            float(kmh_to_ms((e.brake or e.accelerate).to_kmh)),
        )
        for e in v.events
        if e.brake or e.accelerate
    ]
    return ramps(v0, changes)


def _trace_knots(spec, base, where, field: str):
    from .recorded import resolve_traces

    spec = TraceSpec(file=spec) if isinstance(spec, str) else spec
    path = confined(spec.file, base, where, field) or spec.file  # else a bundled name
    options = {k: getattr(spec, k) for k in ("time", "speed", "speed_unit") if getattr(spec, k)}
    trace = resolve_traces(str(path), **options)[0]
    return [float(x) for x in trace.t], [float(x) for x in trace.speeds[0]]


def _lane(v: VehicleSpec):
    """(t_in, t_out, gap0) of a vehicle's time in the host's lane."""
    t_in, t_out, gap = 0.0, math.inf, v.gap_m
    if v.in_lane_s is not None:
        t_in = float(v.in_lane_s[0])
        t_out = math.inf if v.in_lane_s[1] is None else float(v.in_lane_s[1])
    for e in v.events:
        if e.cut_in:
            t_in = e.at_s
            if isinstance(e.cut_in, CutIn) and e.cut_in.gap_m is not None:
                gap = e.cut_in.gap_m
        if e.cut_out:
            t_out = e.at_s
    return t_in, t_out, -1.0 if gap == "safe" else float(gap)


def _grade(road: Road):
    if road.grade is not None:
        return list(road.grade.x_m), [p / 100.0 for p in road.grade.pct]
    return [0.0], [(road.grade_pct or 0.0) / 100.0]


@functools.cache
def _vehicle(spec: str):
    """The host's vehicle file, read and validated once per run of the program."""
    from ..vehicle.params import load_vehicle

    return load_vehicle(spec)


def _plant_fmu(spec: PlantFmu, base: Path | None, where) -> FmuPlantSpec:
    """The host's plant FMU, its file found and its mapping checked against it."""
    path = confined(spec.fmu, base, where, "host.vehicle.fmu")
    if path is None or not path.is_file():
        raise FormatError(where, None, f"host.vehicle.fmu: no such file {spec.fmu}")
    plant = FmuPlantSpec(str(path), tuple(spec.inputs.items()), tuple(spec.outputs.items()),
                         tuple(spec.parameters.items()), spec.start_speed)  # fmt: skip
    try:
        plant.check()
    except FuzzyaccError as err:
        raise FormatError(where, None, f"host.vehicle.{err}") from None
    return plant


def parse_scenario(data, where, default_name: str, base: Path | None = None,
                   seed: int | None = None):  # fmt: skip
    """A validated :class:`Scenario` (SI) and its reference figures, from a mapping;
    ``base``: the folder files named in it are relative to; ``seed`` overrides the
    file's run seed."""
    data = draw(data, where, seed)
    spec = validate(ScenarioFile, data, where, "scenario fields")
    v0, v_set = (float(x) for x in kmh_to_ms([spec.host.speed_kmh, spec.host.set_speed_kmh]))
    others = []
    specs = [spec.lead] if spec.lead is not None else list(spec.vehicles)
    for i, v in enumerate(specs):
        at = "lead" if spec.lead is not None else f"vehicles[{i}]"
        t_in, t_out, gap0 = _lane(v)
        if t_out <= t_in:
            raise FormatError(where, None, f"{at}: leaves the lane before it enters it")
        times, speeds = _behaviour(v, spec.duration_s, base, where, at)
        others.append(OtherVehicle(times, speeds, gap0, t_in, t_out, v.name or at))
    vehicle = spec.host.vehicle
    plant_fmu = None
    if isinstance(vehicle, PlantFmu):
        plant_fmu, vehicle = _plant_fmu(vehicle, base, where), None
    if vehicle is not None:
        found = confined(vehicle, base, where, "host.vehicle")
        vehicle = str(found) if found is not None else vehicle  # else a built-in name
        try:
            _vehicle(vehicle)
        except FormatError as err:
            raise FormatError(where, None, f"host.vehicle: {err}") from None
    grade_x, grade = _grade(spec.road)
    r = spec.radar
    scenario = Scenario(
        spec.name or default_name,
        spec.duration_s,
        v0,
        v_set,
        description=spec.description.strip(),
        policy=spec.host.policy,
        road_x=grade_x,
        road_grade=grade,
        adhesion=spec.road.adhesion,
        radar=Radar(r.range_m, r.range_noise_m, r.rate_noise_ms, r.dropout, r.latency_s),
        seed=spec.run.seed if seed is None else seed,
        beyond_authority=spec.beyond_authority,
        vehicle=vehicle,
        profile=spec.host.profile,
        control_dt=1.0 / spec.run.control_rate_hz,
        time_gap=spec.host.time_gap_s,
        plant_fmu=plant_fmu,
    )
    if others:
        lead = others[0]
        scenario.lead_times, scenario.lead_speeds = lead.times, lead.speeds
        scenario.lead_gap0, scenario.lead_in, scenario.lead_out = lead.gap0, lead.t_in, lead.t_out
        scenario.others = others[1:]
    return scenario, spec.reference


def load_scenario_file(path, seed: int | None = None) -> tuple[Scenario, Reference | None]:
    """Read a scenario file; errors name the file and the field."""
    path = Path(path)
    return parse_scenario(load_yaml(read_text(path), path), path, path.stem, path.parent, seed)


def _library():
    return resources.files("fuzzyacc") / "data" / "scenarios"


def builtin_files() -> dict[str, object]:
    """The package's scenario library: name -> resource of its YAML file (the files of
    sub-folders, such as the standard suite's, by their stem too)."""
    out = {}
    for folder in (_library(), *sorted((d for d in _library().iterdir() if d.is_dir()),
                                       key=lambda d: d.name)):  # fmt: skip
        for f in sorted(folder.iterdir(), key=lambda f: f.name):
            if f.name.endswith(".yaml"):
                out[f.name.removesuffix(".yaml")] = f
    return out


def suite_names(suite: str) -> list[str]:
    """The scenarios of a sub-folder of the library (a suite), by name."""
    folder = _library() / suite
    return sorted(
        f.name.removesuffix(".yaml") for f in folder.iterdir() if f.name.endswith(".yaml")
    )


def load_builtin(name: str, seed: int | None = None) -> tuple[Scenario, Reference | None]:
    files = builtin_files()
    if name not in files:
        raise FormatError(name, None, f"no such built-in scenario{did_you_mean(name, files)}; "
                          "`fuzzyacc list scenarios` lists them")  # fmt: skip
    where = f"fuzzyacc:data/scenarios/{name}.yaml"
    text = files[name].read_text(encoding="utf-8")
    return parse_scenario(load_yaml(text, where), where, name, Path(str(files[name])).parent, seed)


def json_schema() -> dict:
    """The JSON Schema of scenario files: every number may also be a ``{min, max}``
    range (drawn from the run's seed)."""
    schema = ScenarioFile.model_json_schema()
    schema["$defs"]["Range"] = {
        "type": "object",
        "properties": {"min": {"type": "number"}, "max": {"type": "number"}},
        "required": ["min", "max"],
        "additionalProperties": False,
        "description": "a number drawn uniformly from [min, max] with the run's seed",
    }

    def widen(node):
        if isinstance(node, dict):
            if node.get("type") == "number":
                keep = ("title", "description", "default")
                number = {k: node.pop(k) for k in list(node) if k not in keep}
                node["anyOf"] = [number, {"$ref": "#/$defs/Range"}]
                return
            for v in list(node.values()):
                widen(v)
        elif isinstance(node, list):
            for v in node:
                widen(v)

    for name, d in schema["$defs"].items():
        if name != "Range":
            widen(d)
    widen(schema["properties"])
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = "fuzzyacc scenario file"
    return schema
