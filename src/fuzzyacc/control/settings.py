"""The upper controller's settings file (``data/control/acc.yaml``), read once."""

from __future__ import annotations

from functools import cache
from importlib import resources

import yaml


@cache
def acc_settings() -> dict:
    text = (resources.files("fuzzyacc") / "data" / "control" / "acc.yaml").read_text("utf-8")
    return yaml.safe_load(text)
