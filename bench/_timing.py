"""Timing shared by the benchmarks: the best of a few repeats (the machines are shared)."""

from __future__ import annotations

import time


def timed(fn, repeats: int) -> float:
    """Best wall time (s) of ``repeats`` calls of ``fn``."""
    best = float("inf")
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return best
