"""Naming scenarios: a built-in name, a group of built-ins, or a scenario file."""

from __future__ import annotations

from pathlib import Path

from ..errors import FormatError
from .files import builtin_files, load_builtin, load_scenario_file
from .paper import PAPER_NAMES

GROUPS = {"paper": PAPER_NAMES}


def resolve(spec: str) -> list:
    """``(Scenario, Reference or None)`` pairs that ``spec`` names."""
    if spec in GROUPS:
        return [load_builtin(name) for name in GROUPS[spec]]
    path = Path(spec)
    if path.suffix.lower() in (".yaml", ".yml") or path.exists():
        return [load_scenario_file(path)]
    if spec in builtin_files():
        return [load_builtin(spec)]
    known = ", ".join([*GROUPS, *builtin_files()])
    raise FormatError(
        spec, None, f"no such scenario file, built-in scenario or group (known: {known})"
    )
