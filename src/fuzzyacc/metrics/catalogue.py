"""The metric catalogue: each figure's human name and unit (``data/metrics/catalogue.yaml``),
for the tables and reports that show them."""

from __future__ import annotations

from functools import cache
from importlib import resources

from ..validate import load_yaml


@cache
def catalogue() -> dict[str, dict[str, str]]:
    """``{key: {"label": ..., "unit": ...}}`` of every catalogued figure."""
    path = resources.files("fuzzyacc") / "data" / "metrics" / "catalogue.yaml"
    return load_yaml(path.read_text("utf-8"), "catalogue.yaml")


def label(key: str, unit: bool = True) -> str:
    """``key``'s human name, with its unit in parentheses where it has one and ``unit``;
    a key the catalogue lacks is shown as it is."""
    entry = catalogue().get(key)
    if entry is None:
        return key
    return f"{entry['label']} ({entry['unit']})" if unit and entry["unit"] else entry["label"]
