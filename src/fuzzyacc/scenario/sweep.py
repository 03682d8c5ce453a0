"""Sweep files: a base scenario, the parameters to vary, the samples to draw.

A parameter is a path into one of three mappings, by its first word:

- ``scenario.PATH``: the base scenario file's fields (``scenario.lead.gap_m``,
  ``scenario.lead.events[0].brake.rate_ms2``, ``scenario.host.time_gap_s``,
  ``scenario.road.grade_pct``, ``scenario.radar.range_noise_m``, ...);
- ``vehicle.PATH``: the host's vehicle file (``vehicle.body.mass``);
- ``controller.PATH``: the ACC's settings (``controller.following.base_gains[0]``).

Each is varied by ``{min, max}`` (uniform) or a list of values (``mode: random``: drawn
among them; ``mode: grid``: an axis of the grid, the samples its product). Draws come
from the sweep's ``seed``, one stream per parameter path, so a sample's values depend on
the seed and its index only. A parameter may name several paths separated by commas,
which all take its value. Every sample is checked as its scenario, vehicle and settings
would be, through the same validation as their files.
"""

from __future__ import annotations

import copy
import itertools
import math
import re
import zlib
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import BaseModel, Field

from ..control.registry import names, unknown
from ..control.settings import DEFAULT_PROFILE, settings_from_mapping, shipped_mapping
from ..errors import FormatError
from ..files import confined, read_text
from ..validate import STRICT, Real, load_yaml, validate
from .files import builtin_files, parse_scenario

KINDS = ("scenario", "vehicle", "controller")
_STEP = re.compile(r"([A-Za-z_][A-Za-z0-9_-]*)((?:\[\d+\])*)")


MAX_SAMPLES = 10_000_000  # samples of a sweep, random or grid


class _Strict(BaseModel):
    model_config = STRICT


class Range(_Strict):
    min: Real
    max: Real


class Worst(_Strict):
    metric: str = "min_gap_m"
    keep: Annotated[int, Field(ge=0, le=1000)] = 5
    largest: bool = False  # worst is the smallest value unless this is set


class SweepFile(_Strict):
    base: str
    mode: Literal["random", "grid"] = "random"
    samples: Annotated[int, Field(ge=1, le=MAX_SAMPLES)] | None = None
    seed: Annotated[int, Field(ge=0)] = 0
    parameters: Annotated[
        dict[str, Range | Annotated[list[Real], Field(min_length=1)]], Field(min_length=1)
    ]
    metrics: list[str] | None = None
    batch: Annotated[int, Field(ge=1, le=100_000)] = 512
    profile: Literal["paper", "iso15622"] = DEFAULT_PROFILE
    controller: str = "fuzzy-pid"
    worst: Worst = Worst()


class Sweep:
    """A validated sweep: its spec, the base mappings and the sample table."""

    def __init__(self, spec: SweepFile, where, base_dir: Path | None):
        self.spec, self.where = spec, str(where)
        self.base_name, self.base_data, self.base_folder = _base(spec.base, where, base_dir)
        self.vehicle_data = _vehicle_data(self.base_data.get("host", {}).get("vehicle"),
                                          self.base_folder, where)  # fmt: skip
        self.table = samples(spec, where)

    @property
    def parameters(self) -> list[str]:
        return list(self.spec.parameters)

    def __len__(self) -> int:
        return len(next(iter(self.table.values()))) if self.table else 0

    def values(self, i: int) -> dict:
        return {p: float(self.table[p][i]) for p in self.parameters}

    def mappings(self, i: int) -> tuple[dict, dict | None, dict]:
        """Sample ``i``'s scenario, vehicle (None: the scenario's own) and settings
        mappings, its values filled in."""
        scenario = copy.deepcopy(self.base_data)
        vehicle = copy.deepcopy(self.vehicle_data) if self._varies("vehicle") else None
        settings = shipped_mapping() if self._varies("controller") else {}
        for p, value in self.values(i).items():
            for field in fields_of(p):
                kind, path = field.split(".", 1)
                target = {"scenario": scenario, "vehicle": vehicle, "controller": settings}[kind]
                put(target, path, value, self.where, f"parameters.{field}", kind)
        scenario["run"] = {**scenario.get("run", {}), "seed": sample_seed(self.spec.seed, i)}
        scenario["name"] = f"{self.base_name}#{i}"
        return scenario, vehicle, settings

    def scenario(self, i: int):
        data, _, _ = self.mappings(i)
        scenario, _ = parse_scenario(data, f"{self.where}: sample {i}", data["name"],
                                     self.base_folder)  # fmt: skip
        return scenario

    def _varies(self, kind: str) -> bool:
        return any(f.split(".", 1)[0] == kind for p in self.parameters for f in fields_of(p))


def fields_of(parameter: str) -> list[str]:
    """The field paths a parameter sets: one, or several separated by commas that all
    take its value (``scenario.host.speed_kmh, scenario.lead.speed_kmh``: a lead at the
    host's speed)."""
    return [f.strip() for f in parameter.split(",")]


def sample_seed(seed: int, i: int) -> int:
    """Sample ``i``'s run seed (its radar noise and the base file's own ranges)."""
    return int(np.random.default_rng([seed, i]).integers(0, 2**31 - 1))


def samples(spec: SweepFile, where) -> dict[str, np.ndarray]:
    """The value of every parameter for every sample (column per parameter)."""
    names = list(spec.parameters)
    if spec.mode == "grid":
        axes = []
        for p in names:
            v = spec.parameters[p]
            if isinstance(v, Range):
                raise FormatError(where, None, f"parameters.{p}: a grid takes a list of values")
            axes.append(v)
        if spec.samples is not None:
            raise FormatError(where, None, "samples: a grid's samples are its product; drop it")
        size = math.prod(len(a) for a in axes)
        if size > MAX_SAMPLES:
            raise FormatError(where, None, f"parameters: a grid of {size:,} samples, more "
                              f"than {MAX_SAMPLES:,}")  # fmt: skip
        grid = list(itertools.product(*axes))
        return {p: np.array([g[k] for g in grid], dtype=float) for k, p in enumerate(names)}
    if spec.samples is None:
        raise FormatError(where, None, "samples: missing (how many random samples)")
    out = {}
    for p in names:
        rng = np.random.default_rng([spec.seed, zlib.crc32(p.encode())])
        v = spec.parameters[p]
        if isinstance(v, Range):
            out[p] = (
                rng.uniform(v.min, v.max, spec.samples)
                if v.max > v.min
                else np.full(spec.samples, v.min)
            )
        else:
            out[p] = np.asarray(v, dtype=float)[rng.integers(0, len(v), spec.samples)]
    return out


def load_sweep(path) -> Sweep:
    """Read and check a sweep file: its fields, its base, every parameter's path and
    both ends of every range (through the scenario, vehicle and settings checks)."""
    path = Path(path)
    data = load_yaml(read_text(path), path)
    spec = validate(SweepFile, data, path, "sweep fields")
    if spec.controller not in names():
        raise FormatError(path, None, unknown(spec.controller))
    for p, v in spec.parameters.items():
        for field in fields_of(p):
            if field.split(".", 1)[0] not in KINDS or "." not in field:
                raise FormatError(path, None, f"parameters.{field}: must start with one of "
                                  f"{', '.join(k + '.' for k in KINDS)}")  # fmt: skip
        if isinstance(v, Range) and v.max < v.min:
            raise FormatError(path, None, f"parameters.{p}: min above max")
    sweep = Sweep(spec, path, path.parent)
    _check_ends(sweep)
    return sweep


def _check_ends(sweep: Sweep) -> None:
    """Every parameter's path exists, and the sample set at the lowest and the highest
    values of every parameter validates (for a range, so does every value between)."""
    from ..vehicle.params import parse_vehicle

    def ends(v, end):
        return end(v.min, v.max) if isinstance(v, Range) else end(v)

    for end in (min, max):
        table = {p: np.array([ends(v, end)]) for p, v in sweep.spec.parameters.items()}
        probe = copy.copy(sweep)
        probe.table = table
        scenario, vehicle, settings = probe.mappings(0)
        where = f"{sweep.where}: parameters at their {'lowest' if end is min else 'highest'}"
        parse_scenario(scenario, where, scenario["name"], sweep.base_folder)
        if vehicle is not None:
            parse_vehicle(vehicle, where)
        if settings:
            settings_from_mapping(settings, where)


def _base(spec: str, where, base_dir: Path | None):
    """The base scenario's name, mapping and folder (files it names are relative to)."""
    found = confined(spec, base_dir, where, "base")
    candidate = found or Path(spec)
    if candidate.suffix.lower() in (".yaml", ".yml") or found is not None:
        if found is None or not found.is_file():
            raise FormatError(where, None, f"base: no such scenario file {spec!r}")
        return candidate.stem, load_yaml(read_text(candidate), candidate), candidate.parent
    files = builtin_files()
    if spec not in files:
        raise FormatError(where, None, f"base: no such built-in scenario or file {spec!r}")
    text = files[spec].read_text(encoding="utf-8")
    data = load_yaml(text, f"fuzzyacc:data/scenarios/{spec}.yaml")
    return spec, data, Path(str(files[spec])).parent


def _vehicle_data(spec, folder: Path | None, where) -> dict:
    from importlib import resources

    name = spec or "c-class-hatchback"
    path = (confined(name, folder, where, "base: host.vehicle") if spec else None) or Path(name)
    if path.suffix.lower() in (".yaml", ".yml") and path.is_file():
        return load_yaml(read_text(path), path)
    res = resources.files("fuzzyacc") / "data" / "vehicles" / f"{name}.yaml"
    if not res.is_file():
        raise FormatError(where, None, f"base: host.vehicle {name!r} not found")
    return load_yaml(res.read_text(encoding="utf-8"), f"fuzzyacc:data/vehicles/{name}.yaml")


def steps_of(path: str, where, name: str) -> list:
    """The steps of a field path ``a.b[0].c``: keys and list indices."""
    steps: list = []
    for part in path.split("."):
        m = _STEP.fullmatch(part)
        if m is None:
            raise FormatError(where, None, f"{name}: not a field path")
        steps.append(m.group(1))
        steps += [int(k) for k in re.findall(r"\[(\d+)\]", m.group(2))]
    return steps


def put(target: dict, path: str, value: float, where, name: str, what: str) -> None:
    """Set ``value`` at ``path`` (``a.b[0].c``) in ``target``; ``name`` is the path as
    the file gives it (``parameters.controller.x``), ``what`` the mapping's kind (in
    errors). A missing field of a mapping is
    made (the file's own checks then name a field that does not exist); a list item
    must exist."""
    steps = steps_of(path, where, name)
    node = target
    for k, step in enumerate(steps):
        if isinstance(step, int):
            ok = isinstance(node, list) and step < len(node)
        else:
            ok = isinstance(node, dict)
            if ok and step not in node and k < len(steps) - 1:
                node[step] = [] if isinstance(steps[k + 1], int) else {}
        if not ok:
            raise FormatError(where, None, f"{name}: no field {path!r} in the {what}")
        if k == len(steps) - 1:
            node[step] = value
        else:
            node = node[step]
