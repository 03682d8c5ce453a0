"""``fuzzyacc warmup``: compile every kernel ahead (for images, CI and a first run that
starts at once), by running each compiled path on a short scenario."""

from __future__ import annotations

import dataclasses
import time


def cmd_warmup(args) -> None:
    from .._numba import cache_folder
    from ..fuzzy.io import builtin_engine
    from ..scenario.library import resolve
    from ..sim.closed_loop import PARALLEL_FROM, simulate

    start = time.perf_counter()
    (scenario, _), *_ = resolve("paper-fc-cutin")
    short = dataclasses.replace(scenario, duration=1.0)
    simulate([short])  # the compiled loop, one row
    rows = [dataclasses.replace(short, name=f"{short.name}-{k}") for k in range(PARALLEL_FROM)]
    simulate(rows)  # ... on several threads
    simulate([short], controller="idm")  # the loop stepped from Python: plant, lower
    engine = builtin_engine("fc-paper")
    for rows in (1, 10_000):  # the engine alone, serial and parallel
        engine.evaluate({v.name: [0.0] * rows for v in engine.inputs})
    print(f"kernels ready in {time.perf_counter() - start:.1f} s, cached in "
          f"{cache_folder()}")  # fmt: skip


def add(sub) -> None:
    w = sub.add_parser("warmup", help="compile every kernel ahead (images, CI)")
    w.set_defaults(func=cmd_warmup)
