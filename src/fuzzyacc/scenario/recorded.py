"""Recorded traces by name, and the scenarios that replay them.

Names: a trace file or a folder of a platoon's pair files (:mod:`.traces`); a bundled
OpenACC pair by its file's stem, with or without the date (``040719_platoon7_f2_Tesla_Model3``,
``platoon7_f2_Tesla_Model3``); ``platoon7`` (and the other platoon numbers) for the
bundled pairs of one platoon; ``openacc`` for every bundled pair.
"""

from __future__ import annotations

import math
from importlib import resources
from pathlib import Path

from ..errors import FormatError, did_you_mean
from ..units import kmh_to_ms, ms_to_kmh
from .scenario import Scenario
from .traces import Trace, read_pair, read_platoon, read_trace

BUNDLED = "data/traces/openacc"
SET_SPEED_MARGIN_KMH = 10.0  # the set speed of a replay: this above the leader's fastest
SET_SPEED_STEP_KMH = 10.0  # ... rounded up to a multiple of this (a driver's setting)


def bundled_pairs() -> dict[str, Path]:
    """Stem -> file of every bundled OpenACC pair."""
    folder = resources.files("fuzzyacc") / BUNDLED
    return {
        p.name.removesuffix(".csv.gz"): Path(str(p))
        for p in sorted(folder.iterdir(), key=lambda p: p.name)
        if p.name.endswith(".csv.gz")
    }


def _short(stem: str) -> str:
    return stem.split("_", 1)[1] if stem[:6].isdigit() else stem


def _platoons() -> dict[str, list[Path]]:
    out: dict[str, list[Path]] = {}
    for stem, path in bundled_pairs().items():
        out.setdefault(_short(stem).split("_")[0], []).append(path)
    return out


def bundled_names() -> list[str]:
    """Every bundled name a trace can be given by: ``openacc``, the platoons, the pairs."""
    return ["openacc", *_platoons(), *(_short(s) for s in bundled_pairs())]


def _unknown(spec: str) -> str:
    return (f"no such trace file, folder or bundled trace{did_you_mean(spec, bundled_names())}; "
            "`fuzzyacc list traces` lists the bundled ones")  # fmt: skip


def _bundled(spec: str) -> Path | None:
    return next((p for s, p in bundled_pairs().items() if spec in (s, _short(s))), None)


def resolve_traces(spec: str, **csv_options) -> list[Trace]:
    """The traces ``spec`` names, one per leader/follower pair (a platoon's folder
    gives one per pair file)."""
    path = Path(spec)
    if path.is_dir():
        return [
            read_pair(p) for p in sorted(path.iterdir()) if p.name.endswith((".csv", ".csv.gz"))
        ]
    if path.exists() or path.suffix.lower() in (".csv", ".gz"):
        return [read_trace(path, **csv_options)]
    if spec == "openacc":
        return [read_pair(p) for p in bundled_pairs().values()]
    if spec in _platoons():
        return [read_pair(p) for p in _platoons()[spec]]
    found = _bundled(spec)
    if found is None:
        raise FormatError(spec, None, _unknown(spec))
    return [read_pair(found)]


def resolve_platoon(spec: str, **csv_options) -> Trace:
    """One trace of a whole string of cars: a platoon's folder or bundled name, a raw
    OpenACC file, or a single pair or lead trace."""
    path = Path(spec)
    if path.is_dir():
        return read_platoon(path)
    if spec in _platoons():
        trace = read_platoon(_platoons()[spec])
        return Trace(spec, trace.t, trace.speeds, trace.gaps, trace.cars, trace.source, trace.meta)
    return resolve_traces(spec, **csv_options)[0]


def default_set_speed(trace: Trace) -> float:
    """The set speed of a replay (m/s): the recorded set speed is not known, so the
    leader's fastest plus :data:`SET_SPEED_MARGIN_KMH`, rounded up."""
    top = float(ms_to_kmh(trace.speeds[0].max())) + SET_SPEED_MARGIN_KMH
    return float(kmh_to_ms(math.ceil(top / SET_SPEED_STEP_KMH) * SET_SPEED_STEP_KMH))


def replay_scenario(
    trace: Trace,
    set_speed: float | None = None,
    policy: str = "constant-time-gap",
    follower: int = 1,
) -> Scenario:
    """Our car in place of recorded follower ``follower``: it starts at that car's gap
    and speed (at the safe distance and the leader's speed where none was recorded),
    and the car ahead of it drives as recorded."""
    lead = trace.speeds[follower - 1]
    if trace.followers >= follower:
        speed0, gap0 = float(trace.speeds[follower][0]), float(trace.gaps[follower - 1][0])
    else:
        speed0, gap0 = float(lead[0]), -1.0
    return Scenario(
        name=trace.name,
        duration=trace.duration,
        speed0=speed0,
        set_speed=set_speed if set_speed is not None else default_set_speed(trace),
        lead_times=[float(x) for x in trace.t],
        lead_speeds=[float(x) for x in lead],
        lead_gap0=gap0,
        lead_in=0.0,
        description=f"replay of {trace.name} ({trace.source})",
        policy=policy,
    )
