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
from .road import Curve, Lanes, curvature_knots
from .scenario import CurveSpeed, OtherVehicle, Radar, Scenario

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


class CurveSpeedSpec(_Strict):
    """How the host's ACC slows for bends: the lateral acceleration a bend may cost, the
    deceleration planned before it (within what cruise control commands: ours stops at
    0.85 m/s², ``cruise.command_limits``), and how early it aims to be at the bend's
    speed (the cruise controller's lag behind a falling set speed)."""

    lateral_accel_ms2: Annotated[Real, Field(gt=0, le=10)] = 2.0
    decel_ms2: Annotated[Real, Field(gt=0, le=5)] = 0.7
    lead_s: Annotated[Real, Field(ge=0, le=10)] = 2.0


Lane = Annotated[int, Field(ge=1, le=8)]


class Host(_Strict):
    speed_kmh: Speed
    set_speed_kmh: Annotated[Speed, Field(gt=0)]
    policy: Literal[POLICIES] = "constant-time-gap"
    time_gap_s: Annotated[Real, Field(ge=0.5, le=5)] | None = None  # the policy's otherwise
    profile: Literal[PROFILES] | None = None  # saturation; the run's otherwise
    # a vehicle file (relative to this file), a built-in name, or a plant FMU
    vehicle: str | PlantFmu | None = None
    lane: Lane = 1  # on a road with lanes; 1 the rightmost
    width_m: Annotated[Real, Field(ge=1, le=3)] = 1.8
    curve_speed: CurveSpeedSpec = CurveSpeedSpec()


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


#: how far along the road bends may reach (m): the centreline is sampled every
#: :data:`.road.SAMPLE_M` up to the last bend's end
MAX_BENDS_M = 100_000.0


class CurveSpec(_Strict):
    """A bend: an arc of ``radius_m`` over ``length_m``, entered and left over clothoid
    transitions of ``transition_m``, the entry's starting at ``start_m`` (m driven)."""

    start_m: NonNegative
    radius_m: Annotated[Real, Field(ge=10, le=1e5)]
    length_m: Annotated[Real, Field(ge=0, le=1e5)]
    transition_m: Annotated[Real, Field(ge=0, le=1e4)] = 0.0
    turn: Literal["left", "right"] = "left"

    def curve(self) -> Curve:
        return Curve(self.start_m, self.length_m, self.radius_m, self.transition_m,
                     self.turn == "left")  # fmt: skip


class Road(_Strict):
    grade_pct: Annotated[Real, Field(ge=-30, le=30)] | None = None
    grade: Grade | None = None
    adhesion: Annotated[Real, Field(gt=0, le=1.5)] = 1.0  # factor on the dry-road friction
    lanes: Lane | None = None  # None: one line, vehicles in the host's lane or not
    lane_width_m: Annotated[Real, Field(ge=2, le=6)] = 3.5
    curves: list[CurveSpec] = Field(default=[], max_length=100)

    @model_validator(mode="after")
    def _one_grade(self):
        if self.grade_pct is not None and self.grade is not None:
            raise ValueError("give grade_pct or grade, not both")
        ends = [(c.start_m, c.start_m + 2 * c.transition_m + c.length_m) for c in self.curves]
        for (_, end), (start, _) in itertools.pairwise(sorted(ends)):
            if start < end:
                raise ValueError(f"curves: a bend starts at {start:g} m, inside the one "
                                 f"before (to {end:g} m)")  # fmt: skip
        last = max((e for _, e in ends), default=0.0)
        if last > MAX_BENDS_M:
            raise ValueError(f"curves: the bends end at {last:g} m, beyond {MAX_BENDS_M:g} m "
                             "(the road's plan view is sampled up to there)")  # fmt: skip
        return self


class RadarSpec(_Strict):
    range_m: Annotated[Real, Field(gt=0, le=500)] = 150.0
    range_noise_m: NonNegative = 0.0
    rate_noise_ms: NonNegative = 0.0
    dropout: Annotated[Real, Field(ge=0, lt=1)] = 0.0
    latency_s: Annotated[Real, Field(ge=0, le=2)] = 0.0
    field_of_view_deg: Annotated[Real, Field(gt=0, le=180)] = 20.0  # full angle
    near_field_of_view_deg: Annotated[Real, Field(ge=0, le=180)] = 90.0  # near range's
    near_range_m: Annotated[Real, Field(ge=0, le=500)] = 60.0
    azimuth_noise_deg: Annotated[Real, Field(ge=0, le=10)] = 0.0
    mount_x_m: Annotated[Real, Field(ge=-5, le=1)] = 0.0  # ahead of the front bumper
    mount_y_m: Annotated[Real, Field(ge=-2, le=2)] = 0.0  # left of the car's centre
    in_path_half_width_m: Annotated[Real, Field(gt=0, le=10)] | None = None  # lane's half
    keep_margin_m: Annotated[Real, Field(ge=0, le=5)] = 0.5
    lateral_filter_s: Annotated[Real, Field(ge=0, le=5)] = 0.2
    path: Literal["lane", "yaw-rate"] = "lane"  # the host's predicted path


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
    gap_m: Positive | None = None  # the vehicle's gap_m otherwise (not with road lanes)
    duration_s: Annotated[Real, Field(gt=0, le=20)] = 3.0  # of the lane change (lanes)


class CutOut(_Strict):
    to_lane: Lane | None = None  # the lane beside the host's otherwise
    duration_s: Annotated[Real, Field(gt=0, le=20)] = 3.0


class LaneChange(_Strict):
    to_lane: Lane
    duration_s: Annotated[Real, Field(gt=0, le=20)] = 3.0


class Event(_Strict):
    at_s: NonNegative
    brake: SpeedChange | None = None
    accelerate: SpeedChange | None = None
    cut_in: CutIn | Literal[True] | None = None
    cut_out: CutOut | Literal[True] | None = None
    lane_change: LaneChange | None = None

    @model_validator(mode="after")
    def _one(self):
        kinds = ("brake", "accelerate", "cut_in", "cut_out", "lane_change")
        if len([k for k in kinds if getattr(self, k)]) != 1:
            raise ValueError("an event is one of brake, accelerate, cut_in, cut_out, "
                             "lane_change")  # fmt: skip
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
    lane: Lane | None = None  # on a road with lanes: the host's otherwise
    offset_m: Annotated[Real, Field(ge=-3, le=3)] = 0.0  # left of its lane's centre
    width_m: Annotated[Real, Field(ge=0.5, le=3)] = 1.8
    length_m: Annotated[Real, Field(ge=1, le=30)] = 4.5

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
        lanes = self.road.lanes
        if self.host.lane > (lanes or 1):
            raise ValueError(f"host.lane: {self.host.lane}, the road has {lanes or 1} lane(s)"
                             + ("" if lanes else " (give road.lanes)"))  # fmt: skip
        for at, v in self.named_vehicles():
            _lanes_check(v, at, lanes, self.host.lane)
        return self

    def named_vehicles(self) -> list[tuple[str, VehicleSpec]]:
        """The vehicles with the path a message names them by."""
        if self.lead is not None:
            return [("lead", self.lead)]
        return [(f"vehicles[{i}]", v) for i, v in enumerate(self.vehicles)]


def _lanes_check(v: VehicleSpec, at: str, lanes: int | None, host: int) -> None:
    """A vehicle's lanes and lane changes against the road's ``lanes``."""
    changes = [(k, e) for k, e in enumerate(v.events) if e.lane_change]
    if lanes is None:
        if v.lane is not None or changes:
            field = "lane" if v.lane is not None else f"events[{changes[0][0]}].lane_change"
            raise ValueError(f"{at}.{field}: needs a road with lanes (road.lanes)")
        return
    if v.in_lane_s is not None:
        raise ValueError(f"{at}.in_lane_s: on a road with lanes a vehicle changes lanes "
                         "(cut_in, cut_out, lane_change events)")  # fmt: skip
    if (v.lane or host) > lanes:
        raise ValueError(f"{at}.lane: {v.lane}, the road has {lanes} lane(s)")
    for k, e in enumerate(v.events):
        if isinstance(e.cut_in, CutIn) and e.cut_in.gap_m is not None:
            raise ValueError(f"{at}.events[{k}].cut_in.gap_m: on a road with lanes the "
                             "vehicle's gap_m is its gap at the start")  # fmt: skip
        to = e.lane_change.to_lane if e.lane_change else (
            e.cut_out.to_lane if isinstance(e.cut_out, CutOut) else None)  # fmt: skip
        if to is not None and to > lanes:
            raise ValueError(f"{at}.events[{k}]: to_lane {to}, the road has {lanes} lane(s)")
        if e.cut_out and lanes == 1:
            raise ValueError(f"{at}.events[{k}].cut_out: a road of one lane has none to go to")
    if any(e.cut_in for e in v.events) and (v.lane or host) == host:
        raise ValueError(f"{at}.lane: a vehicle that cuts in starts in another lane than "
                         f"the host's ({host})")  # fmt: skip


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


def _start_gap(v: VehicleSpec) -> float:
    """The gap (m) of a vehicle on a road with lanes at the start (< 0: the safe one)."""
    return -1.0 if v.gap_m == "safe" else float(v.gap_m)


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


def _lateral(v: VehicleSpec, lanes: Lanes, where, at: str):
    """Lateral knots (s, m from the host's lane centre) of a vehicle on a road with
    lanes: its lane and offset, and a lane change for each cut_in, cut_out and
    lane_change event (quintic between the knots)."""
    lane = v.lane or lanes.host
    times, offsets = [0.0], [lanes.offset(lane) + v.offset_m]
    beside = lanes.host + 1 if lanes.host < lanes.count else lanes.host - 1
    for k, e in sorted(enumerate(v.events), key=lambda ke: ke[1].at_s):
        if e.cut_in:
            to, spec = lanes.host, e.cut_in if isinstance(e.cut_in, CutIn) else CutIn()
        elif e.cut_out:
            spec = e.cut_out if isinstance(e.cut_out, CutOut) else CutOut()
            to = spec.to_lane or beside
        elif e.lane_change:
            to, spec = e.lane_change.to_lane, e.lane_change
        else:
            continue
        if e.at_s < times[-1]:
            raise FormatError(where, None, f"{at}.events[{k}]: starts at {e.at_s:g} s, before "
                              f"the lane change before it ends ({times[-1]:g} s)")  # fmt: skip
        times += [e.at_s, e.at_s + spec.duration_s]
        offsets += [offsets[-1], lanes.offset(to) + v.offset_m]
    return tuple(times), tuple(offsets)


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
    road = spec.road
    lanes = None if road.lanes is None else Lanes(road.lanes, road.lane_width_m, spec.host.lane)
    for at, v in spec.named_vehicles():
        t_in, t_out, gap0 = _lane(v) if lanes is None else (0.0, math.inf, _start_gap(v))
        if t_out <= t_in:
            raise FormatError(where, None, f"{at}: leaves the lane before it enters it")
        times, speeds = _behaviour(v, spec.duration_s, base, where, at)
        lateral = ((0.0,), (0.0,)) if lanes is None else _lateral(v, lanes, where, at)
        others.append(OtherVehicle(times, speeds, gap0, t_in, t_out, v.name or at, *lateral,
                                   v.width_m, v.length_m))  # fmt: skip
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
    curvature_x, curvature = curvature_knots([c.curve() for c in road.curves])
    r = spec.radar
    radar = Radar(r.range_m, r.range_noise_m, r.rate_noise_ms, r.dropout, r.latency_s,
                  math.radians(r.field_of_view_deg), math.radians(r.near_field_of_view_deg),
                  r.near_range_m, math.radians(r.azimuth_noise_deg), r.mount_x_m, r.mount_y_m,
                  r.in_path_half_width_m, r.keep_margin_m, r.lateral_filter_s, r.path)  # fmt: skip
    bend = spec.host.curve_speed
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
        radar=radar,
        seed=spec.run.seed if seed is None else seed,
        beyond_authority=spec.beyond_authority,
        vehicle=vehicle,
        profile=spec.host.profile,
        control_dt=1.0 / spec.run.control_rate_hz,
        time_gap=spec.host.time_gap_s,
        plant_fmu=plant_fmu,
        curvature_x=curvature_x,
        curvature=curvature,
        lanes=lanes,
        host_width=spec.host.width_m,
        curve_speed=CurveSpeed(bend.lateral_accel_ms2, bend.decel_ms2, bend.lead_s),
    )
    if others:
        lead = others[0]
        scenario.lead_times, scenario.lead_speeds = lead.times, lead.speeds
        scenario.lead_gap0, scenario.lead_in, scenario.lead_out = lead.gap0, lead.t_in, lead.t_out
        scenario.lead_lateral_t, scenario.lead_lateral_d = lead.lateral_t, lead.lateral_d
        scenario.lead_size, scenario.lead_name = (lead.width, lead.length), lead.name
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
