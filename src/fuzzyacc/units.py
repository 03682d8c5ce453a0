"""Unit conversions: SI inside, km/h and rpm only at the edges, converted here."""

from __future__ import annotations

import math

import numpy as np

KMH = 1.0 / 3.6  # m/s per km/h
RPM = 2.0 * math.pi / 60.0  # rad/s per rpm


def kmh_to_ms(v):
    """km/h -> m/s."""
    return np.asarray(v, dtype=float) * KMH


def ms_to_kmh(v):
    """m/s -> km/h."""
    return np.asarray(v, dtype=float) / KMH
