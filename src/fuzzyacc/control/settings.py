"""The upper controller's settings: ``data/control/acc.yaml``, validated, and a user's
file over it.

A user's file holds only what it changes (any subset of the shipped file's keys, nested
as there); it is merged over the shipped settings and the result validated, so a typo
is an error that names the file and the field, never a silently ignored key. A
controller's ``engine`` is a built-in engine's name or an engine file (``.yaml``,
``.fll``, ``.fis``), relative to the settings file.
"""

from __future__ import annotations

import copy
import math
from functools import cache, lru_cache
from importlib import resources
from pathlib import Path
from typing import Annotated, Literal

from pydantic import BaseModel, Field, model_validator

from ..errors import FormatError
from ..files import confined, read_text
from ..validate import (
    FROZEN,
    Limit,
    NonNegative,
    Positive,
    PositiveLimit,
    Real,
    load_yaml,
    validate,
)

Triple = tuple[Real, Real, Real]

PROFILES = ("paper", "iso15622")
#: the saturation profile wherever none is named: the paper's, the controller as designed
#: (a scenario's own comes first: every file of the standard suite names iso15622)
DEFAULT_PROFILE = "paper"
POLICIES = ("constant-time-gap", "variable-headway", "paper")
_SHIPPED = "fuzzyacc:data/control/acc.yaml"
MAX_GAIN_TABLE = 1001  # points per axis of a gain table


class _Strict(BaseModel):
    model_config = FROZEN


class Saturation(_Strict):
    """Acceleration limits (m/s²) and a jerk limit (m/s³) linear in speed (m/s)."""

    a_min: Annotated[Real, Field(lt=0)]
    a_max: Positive
    jerk_low_speed: PositiveLimit = math.inf  # at and below speed_low
    jerk_high_speed: PositiveLimit = math.inf  # at and above speed_high
    speed_low: NonNegative = 5.0
    speed_high: Positive = 20.0

    @model_validator(mode="after")
    def _speeds(self):
        if self.speed_high <= self.speed_low:
            raise ValueError("speed_high must be above speed_low")
        return self


class Policy(_Strict):
    """``d0 + h v``, ``h = time_gap - closing_gain Vr - braking_gain a`` in [min, max]."""

    standstill_gap: Positive
    time_gap: NonNegative
    closing_gain: NonNegative = 0.0
    braking_gain: NonNegative = 0.0
    min_time_gap: NonNegative = 0.0
    max_time_gap: PositiveLimit = math.inf


class Controller(_Strict):
    """A fuzzy PID: engine, input scales, ``K = K0 + scale dK`` within limits."""

    engine: str
    input_scale: tuple[Positive, Positive]
    base_gains: Triple
    output_scale: Triple
    integral_band: PositiveLimit = math.inf
    derivative_filter: NonNegative = 0.1  # s: time constant of the measurement filter
    # what the derivative differentiates: the error, or (following only) the range, so
    # that it acts on the range rate alone
    derivative_on: Literal["error", "range"] = "error"
    # m (following only): the P and I act on the spacing error clipped to these
    error_limits: tuple[Limit, Limit] = (-math.inf, math.inf)
    gain_min: Triple = (0.0, 0.0, 0.0)
    gain_max: tuple[Limit, Limit, Limit] = (math.inf, math.inf, math.inf)
    command_limits: tuple[Limit, Limit] = (-math.inf, math.inf)
    # variable of the engine -> widths between its consecutive peaks (a strong
    # triangular partition moved: fuzzy.partition); empty: the engine as it is
    partitions: dict[str, list[Positive]] = {}


class Standstill(_Strict):
    stop_speed: Positive
    go_speed: Positive
    hold_accel: Annotated[Real, Field(lt=0)]
    rest_decel: Positive  # m/s²: braking at least this while rolling to rest


class Approach(_Strict):
    """The following controller's approach planner (docs/control.md)."""

    enabled: bool
    margin: NonNegative  # m beyond the gap the approach should end at
    engage: Positive  # m/s²: it takes over from the PID when an approach needs this
    release: NonNegative  # m/s²: it hands back below this
    min_room: NonNegative  # m: it takes over only with this much room to its end
    lead_braking: NonNegative  # m/s²: a lead braking harder is planned for as stopping
    stop_horizon: Positive  # s: ... once it would stop within this
    braking_margin: NonNegative  # m/s²: behind one, its speed plan needs its braking + this
    soft_speed: NonNegative  # m/s: a stop's part below this speed ...
    soft_decel: Positive  # m/s²: ... is left for this deceleration at most
    jerk: Positive  # m/s³: its command moves at most this fast

    @model_validator(mode="after")
    def _band(self):
        if self.release > self.engage:
            raise ValueError(f"release ({self.release}) must not exceed engage ({self.engage})")
        return self


class ACCSettings(_Strict):
    saturation: dict[Literal[PROFILES], Saturation]
    safe_distance: dict[Literal[POLICIES], Policy]
    cruise: Controller
    following: Controller
    transfer_time_constant: Positive
    standstill: Standstill
    kinematic_floor: bool
    lead_accel_time_constant: Positive
    floor_relaxation: tuple[NonNegative, NonNegative]
    floor_jerk: Positive
    floor_closing_speed: Positive
    target_hold: NonNegative  # s: a lost radar target is held this long
    target_jump: Positive  # m: a range this far off the track is another vehicle
    floor_lead_braking: NonNegative  # m/s²: lead braking from which the stop counts
    floor_lead_need: bool = True  # the floor's first need: the lead's braking, relaxed
    # s: the stopping need for a lead this near its stop
    floor_stop_horizon: PositiveLimit = math.inf
    approach: Approach
    # points per axis (at most MAX_GAIN_TABLE: 3 outputs of 1001 x 1001, 24 MB); 0: exact
    gain_table: Annotated[int, Field(ge=0, le=MAX_GAIN_TABLE)] = 0
    source: str = _SHIPPED  # where it was read: engine files are relative to it

    @model_validator(mode="after")
    def _table(self):
        lo, hi = self.following.error_limits
        if not lo < 0.0 < hi:
            raise ValueError(f"following.error_limits ({lo}, {hi}): the lower must be below "
                             "0 and the upper above it")  # fmt: skip
        if self.cruise.derivative_on != "error":
            raise ValueError("cruise.derivative_on: the cruise controller has no range: 'error'")
        if self.gain_table == 1:
            raise ValueError("gain_table must be 0 (exact) or at least 2 points per axis")
        return self

    def engine_path(self, which: str) -> Path | None:
        """The engine file of ``cruise`` or ``following`` (relative to the settings
        file), or None for a built-in engine."""
        spec = getattr(self, which).engine
        if Path(spec).suffix.lower() not in (".yaml", ".yml", ".fll", ".fis"):
            return None
        folder = Path(self.source).parent if self.source != _SHIPPED else None
        where = self.source if self.source != _SHIPPED else spec
        found = confined(spec, folder, where, f"{which}.engine")
        return found or (folder or Path(".")) / spec  # (missing: the reader says so)

    def engine(self, which: str):
        """The fuzzy engine of ``cruise`` or ``following``."""
        from ..fuzzy.errors import FuzzyError
        from ..fuzzy.io import load_engine
        from ..fuzzy.partition import repartitioned

        spec = getattr(self, which).engine
        partitions = getattr(self, which).partitions
        path = self.engine_path(which)
        try:
            if path is not None:
                engine = load_engine(path)
                engine = repartitioned(engine, partitions) if partitions else engine
            else:
                key = tuple((k, tuple(v)) for k, v in sorted(partitions.items()))
                engine = _builtin(spec) if not partitions else _builtin_repartitioned(spec, key)
        except FuzzyError as err:
            raise FormatError(self.source, None, f"{which}.partitions: {err}") from None
        if engine.plan is None or len(engine.inputs) != 2 or len(engine.outputs) != 3:
            raise FormatError(
                self.source,
                None,
                f"{which}.engine: '{spec}' is not a fuzzy-PID "
                "engine (two inputs, three outputs dKp, dKi, dKd, flat rules)",
            )
        return engine


@cache
def _builtin(name: str):
    """Built-in engines, parsed once: controllers only read them (their compiled plans)."""
    from ..fuzzy.io import builtin_engine

    return builtin_engine(name)


@lru_cache(maxsize=512)
def _builtin_repartitioned(name: str, partitions: tuple):
    """A built-in engine with its partitions moved, built once per set of widths (a
    tuner builds the same candidate's engine for each of its batches)."""
    from ..fuzzy.partition import repartitioned

    return repartitioned(_builtin(name), {k: list(v) for k, v in partitions})


@cache
def _shipped_parsed() -> dict:
    text = (resources.files("fuzzyacc") / "data" / "control" / "acc.yaml").read_text("utf-8")
    return load_yaml(text, _SHIPPED)


def _shipped_data() -> dict:
    """The shipped file's mapping, read once (a fresh copy: callers change theirs)."""
    return copy.deepcopy(_shipped_parsed())


def merged(base: dict, over: dict) -> dict:
    """``over`` merged into ``base`` (nested mappings key by key; anything else
    replaced)."""
    out = dict(base)
    for key, value in over.items():
        if isinstance(value, dict) and isinstance(base.get(key), dict):
            out[key] = merged(base[key], value)
        else:
            out[key] = value
    return out


@cache
def shipped_settings() -> ACCSettings:
    return validate(ACCSettings, _shipped_data(), _SHIPPED, "settings")


def presets() -> dict[str, Path]:
    """The named settings files shipped beside the defaults (``data/control/presets``):
    name -> file. ``paper``: the paper's structure, as it reproduces the paper's tests."""
    folder = resources.files("fuzzyacc") / "data" / "control" / "presets"
    return {f.name[:-5]: Path(str(f)) for f in folder.iterdir() if f.name.endswith(".yaml")}


def load_settings(path=None) -> ACCSettings:
    """The shipped settings, with a user's settings file merged over them; ``path`` may
    also name a preset (:func:`presets`), where no file of that name exists."""
    if path is None:
        return shipped_settings()
    if not Path(path).exists() and str(path) in presets():
        path = presets()[str(path)]
    path = Path(path)
    user = load_yaml(read_text(path), path)
    if user is None:
        user = {}
    if not isinstance(user, dict):
        validate(ACCSettings, user, path, "settings")  # raises: names the file
    if "source" in user:
        raise FormatError(path, None, "source: unknown key (fuzzyacc sets it: the file's name)")
    return settings_from_mapping(user, path)


def settings_from_mapping(data: dict, where) -> ACCSettings:
    """Settings from a mapping (whole or in part) merged over the shipped ones;
    ``where`` names it in errors and becomes the settings' ``source``."""
    whole = merged(_shipped_data(), data) | {"source": str(where)}
    settings = validate(ACCSettings, whole, where, "settings")
    for which in ("cruise", "following"):  # an engine file's path, checked before a run
        settings.engine_path(which)
    return settings


def shipped_mapping() -> dict:
    """The shipped settings as the mapping their file holds (a fresh copy)."""
    return _shipped_data()
