"""Subnormal numbers flushed to zero: the helper, and a plant whose brakes and throttle
decay to exactly 0 instead of sticking at a subnormal value."""

import sys

import numpy as np

from fuzzyacc._numeric import flushed
from fuzzyacc.vehicle import DEFAULT_DT, Vehicle

TINY = sys.float_info.min


def test_flushed_zeroes_subnormals_only():
    assert flushed(5e-324) == 0.0 and flushed(-3e-310) == 0.0
    assert flushed(TINY) == TINY and flushed(-1e-300) == -1e-300 and flushed(0.5) == 0.5


def test_released_brakes_decay_to_exactly_zero():
    """2 MPa for a second, then released for 60 s: without the flush the pressure's lag
    stops at a few subnormal steps above 0 (0.0645 of one rounds to nothing)."""
    car = Vehicle()
    n = round(61.0 / DEFAULT_DT)
    brake = np.zeros((1, n))
    brake[0, : round(1.0 / DEFAULT_DT)] = 2.0
    state = car.cruising_state(1, 20.0)
    car.run(state, 61.0, throttle=0.0, brake_pressure=brake)
    assert state.brake_pressure[0] == 0.0
    s = np.abs(state.S)
    assert np.all((s == 0) | (s >= TINY))  # no subnormal left anywhere in the state
