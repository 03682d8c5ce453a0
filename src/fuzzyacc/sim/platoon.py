"""Platoons: strings of our cars behind one lead, each with its own radar on the car
ahead. The batch axis carries the platoons, one block of rows each
(:func:`.closed_loop.run_arrays`'s ``ahead``)."""

from __future__ import annotations

import numpy as np

from ..scenario.recorded import replay_scenario
from ..scenario.scenario import Scenario
from .closed_loop import simulate


def platoon_rows(head: Scenario, starts) -> list[Scenario]:
    """One row per car behind ``head``'s lead; ``starts``: ``(speed0, gap0)`` per car
    (m/s, m; gap0 < 0 for the safe distance). Rows are named ``NAME/carK``."""
    return [
        Scenario(
            f"{head.name}/car{k}",
            head.duration,
            float(v0),
            head.set_speed,
            head.lead_times,
            head.lead_speeds,
            float(g0),
            head.lead_in,
            head.lead_out,
            head.description,
            head.policy,
        )
        for k, (v0, g0) in enumerate(starts, start=1)
    ]


def platoon_ahead(sizes) -> np.ndarray:
    """``ahead`` for consecutive platoons of ``sizes`` cars: each car follows the row
    before it, but for a platoon's first car, which follows its lead."""
    ahead = []
    for n in sizes:
        start = len(ahead)
        ahead += [-1, *range(start, start + n - 1)]
    return np.array(ahead, dtype=np.int64)


def simulate_platoons(heads, starts, **options):
    """Run platoons together: ``heads`` their scenarios (the lead, set speed, policy),
    ``starts`` per platoon its cars' ``(speed0, gap0)``. A DataFrame as
    :func:`.closed_loop.simulate`'s, with ``platoon`` (the head's name) and ``car``
    (1 = first behind the lead) columns added. ``options``: ``simulate``'s."""
    rows, sizes = [], []
    for head, cars in zip(heads, starts, strict=True):
        rows += platoon_rows(head, cars)
        sizes.append(len(cars))
    frame = simulate(rows, ahead=platoon_ahead(sizes), **options)
    parts = frame["scenario"].str.rsplit("/car", n=1, expand=True)
    frame["platoon"] = parts[0]
    frame["car"] = parts[1].astype(int)
    return frame


def trace_starts(trace, cars: int) -> list[tuple[float, float]]:
    """Where ``cars`` of ours start behind a recorded leader: as the recorded followers
    did, and any car beyond them at the speed of the car ahead and the safe distance."""
    starts = []
    for k in range(1, cars + 1):
        if k <= trace.followers:
            starts.append((float(trace.speeds[k][0]), float(trace.gaps[k - 1][0])))
        else:
            starts.append((starts[-1][0] if starts else float(trace.speeds[0][0]), -1.0))
    return starts


def simulate_platoon(trace, cars: int = 4, set_speed=None, policy="constant-time-gap", **options):
    """``cars`` of ours behind the recorded leader (the head) of ``trace``."""
    head = replay_scenario(trace, set_speed, policy)
    return simulate_platoons([head], [trace_starts(trace, cars)], **options)
