"""Scenario files (YAML): what a test is, in the units a user writes.

::

    name: stop-and-go              # optional; the file's stem otherwise
    description: ...
    duration_s: 60
    host: {speed_kmh: 50, set_speed_kmh: 60, policy: constant-time-gap}
    lead:                          # optional: no lead, a cruise-only test
      gap_m: 20                    # or "safe": the safe distance at the host's speed
      in_lane_s: [0, null]         # in the host's lane from, until (null: never leaves)
      profile: {t_s: [0, 10], speed_kmh: [50, 0]}   # piecewise linear, held after
    reference:                     # optional: published figures to set beside ours
      source: ...
      figure: 20                   # optional: the source's figure of this test
      figures: {min_speed_kmh: 70.0}

Units are in the key (``_s``, ``_m``, ``_kmh``) and converted here, once. Unknown keys
are errors; errors name the file and the field's path.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from ..control.safe_distance import SAFE_DISTANCE_POLICIES
from ..errors import FormatError
from ..figures import REFERENCE_KEYS
from ..files import read_text
from ..units import kmh_to_ms
from ..validate import load_yaml, validate
from .scenario import Scenario

NonNegative = Annotated[float, Field(ge=0)]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Host(_Strict):
    speed_kmh: NonNegative
    set_speed_kmh: Annotated[float, Field(gt=0)]
    policy: Literal[SAFE_DISTANCE_POLICIES] = "constant-time-gap"


class Profile(_Strict):
    t_s: list[NonNegative] = Field(min_length=1)
    speed_kmh: list[NonNegative] = Field(min_length=1)

    @model_validator(mode="after")
    def _knots(self):
        if len(self.t_s) != len(self.speed_kmh):
            raise ValueError("t_s and speed_kmh must have the same length")
        if self.t_s[0] != 0:
            raise ValueError("t_s must start at 0")
        if any(b <= a for a, b in zip(self.t_s, self.t_s[1:])):
            raise ValueError("t_s must increase")
        return self


class LeadSpec(_Strict):
    gap_m: Annotated[float, Field(gt=0)] | Literal["safe"]
    in_lane_s: tuple[NonNegative, NonNegative | None] = (0.0, None)
    profile: Profile


class Reference(_Strict):
    source: str
    figure: Annotated[int, Field(gt=0)] | None = None  # the source's figure number
    figures: dict[Literal[REFERENCE_KEYS], float]


class ScenarioFile(_Strict):
    name: str | None = None
    description: str = ""
    duration_s: Annotated[float, Field(gt=0, le=3600)]
    host: Host
    lead: LeadSpec | None = None
    reference: Reference | None = None


def parse_scenario(data, where, default_name: str) -> tuple[Scenario, Reference | None]:
    """A validated :class:`Scenario` (SI) and its reference figures, from a mapping."""
    spec = validate(ScenarioFile, data, where, "scenario fields")
    v0, v_set = (float(x) for x in kmh_to_ms([spec.host.speed_kmh, spec.host.set_speed_kmh]))
    scenario = Scenario(
        spec.name or default_name,
        spec.duration_s,
        v0,
        v_set,
        description=spec.description.strip(),
        policy=spec.host.policy,
    )
    if spec.lead is not None:
        lead = spec.lead
        scenario.lead_times = [float(t) for t in lead.profile.t_s]
        scenario.lead_speeds = [float(v) for v in kmh_to_ms(lead.profile.speed_kmh)]
        scenario.lead_gap0 = -1.0 if lead.gap_m == "safe" else float(lead.gap_m)
        t_in, t_out = lead.in_lane_s
        if t_out is not None and t_out <= t_in:
            raise FormatError(
                where, None, "lead.in_lane_s: must be [from, until] with until > from"
            )
        scenario.lead_in = float(t_in)
        scenario.lead_out = float("inf") if t_out is None else float(t_out)
    return scenario, spec.reference


def load_scenario_file(path) -> tuple[Scenario, Reference | None]:
    """Read a scenario file; errors name the file and the field."""
    path = Path(path)
    return parse_scenario(load_yaml(read_text(path), path), path, path.stem)


def builtin_files() -> dict[str, object]:
    """The package's scenario library: name -> resource of its YAML file."""
    root = resources.files("fuzzyacc") / "data" / "scenarios"
    return {
        f.name.removesuffix(".yaml"): f
        for f in sorted(root.iterdir(), key=lambda f: f.name)
        if f.name.endswith(".yaml")
    }


def load_builtin(name: str) -> tuple[Scenario, Reference | None]:
    files = builtin_files()
    if name not in files:
        raise FormatError(name, None, f"no such built-in scenario (known: {', '.join(files)})")
    where = f"fuzzyacc:data/scenarios/{name}.yaml"
    return parse_scenario(load_yaml(files[name].read_text(encoding="utf-8"), where), where, name)
