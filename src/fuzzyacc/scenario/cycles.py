"""The bundled standard drive cycles (``data/cycles/``): speed against time at 1 Hz."""

from __future__ import annotations

import csv
import io
from importlib import resources

import numpy as np

CYCLES = ("udds", "hwfet", "us06", "wltc_3b")


def drive_cycle(name: str) -> tuple[np.ndarray, np.ndarray]:
    """``(t, v)`` of a bundled cycle: s from 0, m/s."""
    if name not in CYCLES:
        raise ValueError(f"unknown drive cycle '{name}' (known: {', '.join(CYCLES)})")
    text = (resources.files("fuzzyacc") / "data" / "cycles" / f"{name}.csv").read_text()
    rows = list(csv.DictReader(io.StringIO(text)))
    t = np.array([float(r["cycSecs"]) for r in rows])
    return t - t[0], np.array([float(r["cycMps"]) for r in rows])
