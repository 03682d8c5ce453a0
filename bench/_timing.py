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


def timed_rounds(fns: dict, rounds: int) -> dict:
    """Best wall time (s) of each of ``fns`` (name -> callable) over ``rounds`` rounds of
    one call each: side by side, so that the machine's drift falls on all of them."""
    best = dict.fromkeys(fns, float("inf"))
    for _ in range(rounds):
        for name, fn in fns.items():
            t = time.perf_counter()
            fn()
            best[name] = min(best[name], time.perf_counter() - t)
    return best
