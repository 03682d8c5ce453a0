"""Tune files: the controller, the parameters to tune, the scenarios, the objectives
and constraints, the optimiser and its budget.

A parameter is a path into the controller's settings (the keys of ``acc.yaml``:
``following.base_gains[0]``, ``cruise.input_scale[1]``, ``floor_jerk``,
``safe_distance.constant-time-gap.time_gap``), each with ``min`` and ``max`` and
optionally ``log: true`` (searched on a log scale). A scenario set names scenarios as
``fuzzyacc suite`` does (a group, a built-in, a file or a folder), leaves out those
longer than ``longest_s``, and draws ``samples`` random scenarios from sweep files
with its own ``seed``. Paths in the file are relative to it.
"""

from __future__ import annotations

import copy
import hashlib
import math
import re
from pathlib import Path
from typing import Annotated, Literal

from pydantic import BaseModel, Field, model_validator

from ..control.registry import controller_spec, names, unknown
from ..control.settings import (
    DEFAULT_PROFILE,
    PROFILES,
    load_settings,
    merged,
    settings_from_mapping,
    shipped_mapping,
)
from ..errors import FormatError, did_you_mean
from ..files import confined, read_text
from ..validate import STRICT, Real, load_yaml, validate

#: what a candidate is scored on, per scenario (lower is better)
OBJECTIVES = {
    "itae_spacing": "ITAE of the gap against the safe distance while following (m s²)",
    "itae_speed": "ITAE of the speed against the set speed while cruising (m/s s²)",
    "rms_jerk": "RMS of the rate of the 0.5 s-mean acceleration (m/s³)",
    "decel_over_need": "2 s peak deceleration beyond the largest required (m/s²)",
    "inverse_ttc": "1 / least time to collision (1/s; 0 if never closing)",
    "rms_spacing_error": "RMS of the gap against the safe distance (m)",
    "rms_speed_error": "RMS of the speed against the set speed (km/h)",
    "string_l2": "a platoon's largest car-to-car L2 amplification of the spacing error",
}
#: what a candidate must keep, per scenario
CONSTRAINTS = {
    "collision": "no collision within ACC's authority",
    "takeover": "beyond its authority, a takeover request before any collision",
    "iso": "ISO 15622's deceleration, acceleration and jerk limits",
    "time_gap": "the time gap never under min_time_gap_s (but just after a cut-in)",
    "set_speed": "the set speed never passed by more than set_speed_margin_kmh",
}


class _Strict(BaseModel):
    model_config = STRICT


#: a parameter that moves a peak of an engine's strong partition
_PARTITION = re.compile(r"(cruise|following)\.partitions\.([A-Za-z_]\w*)\[\d+\]")


class Parameter(_Strict):
    min: Real
    max: Real
    log: bool = False

    @model_validator(mode="after")
    def _range(self):
        if not (math.isfinite(self.min) and math.isfinite(self.max)) or self.max <= self.min:
            raise ValueError("max must be above min (both finite)")
        if self.log and self.min <= 0:
            raise ValueError("a log scale needs min > 0")
        return self


class RandomSet(_Strict):
    sweep: str
    samples: Annotated[int, Field(ge=1, le=100_000)]
    seed: Annotated[int, Field(ge=0)] = 0


class PlatoonSet(_Strict):
    trace: str  # a recorded platoon's bundled name or folder, or a trace file: its head
    cars: Annotated[int, Field(ge=2, le=50)] = 4


class ScenarioSet(_Strict):
    scenarios: list[str] = []
    longest_s: Annotated[Real, Field(gt=0)] | None = None
    random: list[RandomSet] = []
    platoons: list[PlatoonSet] = []

    @model_validator(mode="after")
    def _some(self):
        if not self.scenarios and not self.random:
            raise ValueError("name scenarios, random sets or both")
        return self


class Constraints(_Strict):
    keep: list[str] = list(CONSTRAINTS)
    min_time_gap_s: Annotated[Real, Field(ge=0)] = 0.8
    cut_in_grace_s: Annotated[Real, Field(ge=0)] = 3.0
    set_speed_margin_kmh: Annotated[Real, Field(ge=0)] = 1.0
    penalty: Annotated[Real, Field(gt=0)] = 10.0


class Optimizer(_Strict):
    method: Literal["cma"] = "cma"
    population: Annotated[int, Field(ge=2, le=4096)] = 16
    generations: Annotated[int, Field(ge=1, le=100_000)] = 20
    sigma: Annotated[Real, Field(gt=0, le=1)] = 0.25  # of each parameter's range


class TuneFile(_Strict):
    controller: str = "fuzzy-pid"
    profile: Literal[PROFILES] = DEFAULT_PROFILE
    settings: str | None = None
    parameters: Annotated[dict[str, Parameter], Field(min_length=1)]
    train: ScenarioSet
    validation: ScenarioSet | None = None
    objectives: Annotated[dict[str, Annotated[Real, Field(gt=0)]], Field(min_length=1)]
    constraints: Constraints = Constraints()
    optimizer: Optimizer = Optimizer()
    seed: Annotated[int, Field(ge=0)] = 0


class Tune:
    """A validated tune file: its spec, where it is, the base settings' mapping (the
    user's file over the shipped one) and a fingerprint of all of it."""

    def __init__(self, spec: TuneFile, where, folder: Path):
        self.spec, self.where, self.folder = spec, str(where), folder
        self.base_path = None
        if spec.settings:
            found = confined(spec.settings, folder, where, "settings")
            self.base_path = found or folder / spec.settings  # (missing: the reader says so)
        base = load_settings(self.base_path)  # checks the file; names it in errors
        user = {} if self.base_path is None else load_yaml(read_text(self.base_path),
                                                           self.base_path) or {}  # fmt: skip
        self.user_mapping = user  # the base settings file's own (what best-settings keeps)
        self.base_mapping = merged(shipped_mapping(), user)
        self.base_settings = base
        self._partitions_from_engines()
        self.fingerprint = ""  # of the file's text (load_tune)
        self.start: dict[str, float] = {}  # each parameter's value in the base settings

    def _partitions_from_engines(self) -> None:
        """A tuned partition the base settings do not give starts as its engine has it
        (``following.partitions.E2[0]``: the widths between the peaks of E2's terms)."""
        from ..fuzzy.errors import FuzzyError
        from ..fuzzy.partition import widths

        for path in self.spec.parameters:
            m = _PARTITION.fullmatch(path)
            if m is None or m.group(2) in self.base_mapping[m.group(1)].get("partitions", {}):
                continue
            which, name = m.group(1), m.group(2)
            engine = self.base_settings.engine(which)
            var = next((v for v in (*engine.inputs, *engine.outputs) if v.name == name), None)
            if var is None:
                known = ", ".join(v.name for v in (*engine.inputs, *engine.outputs))
                raise FormatError(self.where, None, f"parameters.{path}: {engine.name!r} has "
                                  f"no variable {name!r} (it has {known})")  # fmt: skip
            try:
                start = widths(var)
            except FuzzyError as err:
                raise FormatError(self.where, None, f"parameters.{path}: {err}") from None
            self.base_mapping[which].setdefault("partitions", {})[name] = start

    @property
    def paths(self) -> list[str]:
        return list(self.spec.parameters)

    def settings_mapping(self, values: dict) -> dict:
        """The base settings' mapping with ``values`` (path: value) put in."""
        from ..scenario.sweep import put

        out = copy.deepcopy(self.base_mapping)
        for path, value in values.items():
            put(out, path, float(value), self.where, f"parameters.{path}", "settings")
        return out

    def settings(self, values: dict, name: str):
        """Validated settings with ``values`` put in (``name`` names them in errors)."""
        data = self.settings_mapping(values)
        data.pop("source", None)
        return settings_from_mapping(data, name)


def load_tune(path) -> Tune:
    """Read and check a tune file: its fields, the controller, the base settings, every
    parameter's path and both ends of every range (through the settings' checks)."""
    path = Path(path)
    text = read_text(path)
    spec = validate(TuneFile, load_yaml(text, path), path, "tune fields")
    for field, given, known in (
        ("objectives", spec.objectives, OBJECTIVES),
        ("constraints.keep", spec.constraints.keep, CONSTRAINTS),
    ):
        for name in given:
            if name not in known:
                raise FormatError(
                    path,
                    None,
                    f"{field}: unknown {name!r}"
                    f"{did_you_mean(name, known)}; one of {', '.join(known)}",
                )
    if "string_l2" in spec.objectives and not spec.train.platoons:
        raise FormatError(path, None, "objectives.string_l2: needs train.platoons (the "
                          "platoons whose amplification it scores)")  # fmt: skip
    if spec.controller not in names():
        raise FormatError(path, None, "controller: " + unknown(spec.controller))
    if not controller_spec(spec.controller).compiled:
        raise FormatError(
            path,
            None,
            f"controller: {spec.controller} has no compiled step "
            "(a tune runs its candidates side by side in the compiled loop)",
        )
    tune = Tune(spec, path, path.parent)
    tune.fingerprint = hashlib.sha256(text.encode()).hexdigest()[:16]
    base = tune.settings_mapping({})
    # every path is a number of the settings (no field is made), and the start its value
    tune.start = {p: value_at(base, p, path) for p in tune.paths}
    for end, word in (("min", "lowest"), ("max", "highest")):
        values = {p: getattr(v, end) for p, v in spec.parameters.items()}
        tune.settings(values, f"{path}: parameters at their {word}")
    return tune


def value_at(mapping: dict, dotted: str, where) -> float:
    """The number at the field path ``dotted`` of ``mapping`` (an error naming the
    parameter if there is none)."""
    from ..scenario.sweep import steps_of

    node = mapping
    for step in steps_of(dotted, where, f"parameters.{dotted}"):
        ok = (isinstance(step, int) and isinstance(node, list) and step < len(node)) or (
            isinstance(step, str) and isinstance(node, dict) and step in node
        )
        if not ok:
            raise FormatError(where, None, f"parameters.{dotted}: no such field in the "
                              "controller's settings (acc.yaml's keys)")  # fmt: skip
        node = node[step]
    if isinstance(node, bool) or not isinstance(node, int | float):
        raise FormatError(where, None, f"parameters.{dotted}: not a number in the settings")
    return float(node)
