"""Numerical helpers shared by the compiled kernels of every layer."""

from __future__ import annotations

import sys

import numba as nb

TINY = sys.float_info.min  # the smallest normal double, about 2.2e-308


@nb.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def flushed(x):
    """``x``, or 0 where it is subnormal. A first-order lag or a fade decaying to 0 ends in
    subnormal numbers that stop decaying (the step rounds to no change) and stay, and
    every operation on one costs the processor some hundred cycles: a long run's cost
    per step doubled once its brakes had been off for 40 s. Values that never become
    subnormal are unchanged, so results are too."""
    return 0.0 if abs(x) < TINY else x
