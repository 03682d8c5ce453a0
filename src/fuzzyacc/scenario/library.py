"""Naming scenarios: a built-in name, a group of built-ins, or a scenario file."""

from __future__ import annotations

from pathlib import Path

from ..errors import FormatError, did_you_mean
from .files import builtin_files, load_builtin, load_scenario_file, suite_names
from .paper import PAPER_NAMES

SUITES = ("standard", "targets", "ncap-ccr")  # sub-folders of the scenario library
GROUPS = {"paper": PAPER_NAMES, **{name: suite_names(name) for name in SUITES}}


def resolve(spec: str, seed: int | None = None) -> list:
    """``(Scenario, Reference or None)`` pairs that ``spec`` names: a group, a built-in,
    a scenario file or a folder of them; ``seed`` overrides the files' run seeds. Every
    file is read (and checked) before any is returned."""
    if spec in GROUPS:
        return [load_builtin(name, seed) for name in GROUPS[spec]]
    path = Path(spec)
    if path.is_dir():
        files = sorted(path.glob("*.yaml")) + sorted(path.glob("*.yml"))
        if not files:
            raise FormatError(spec, None, "a folder without scenario files (.yaml)")
        pairs = [load_scenario_file(f, seed) for f in files]
        first: dict[str, Path] = {}
        for f, (scenario, _) in zip(files, pairs, strict=True):
            if scenario.name in first:
                other = first[scenario.name].name
                message = f"name: {scenario.name!r} is also {other}'s; names are unique in a run"
                raise FormatError(f, None, message)
            first[scenario.name] = f
        return pairs
    if path.suffix.lower() in (".yaml", ".yml") or path.exists():
        return [load_scenario_file(path, seed)]
    if spec in builtin_files():
        return [load_builtin(spec, seed)]
    hint = did_you_mean(spec, [*GROUPS, *builtin_files()])
    raise FormatError(spec, None, f"no such scenario file, built-in scenario or group{hint}; "
                      "`fuzzyacc list scenarios` lists the built-in ones")  # fmt: skip
