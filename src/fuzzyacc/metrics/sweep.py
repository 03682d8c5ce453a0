"""A sweep's samples run and scored: one row per sample, its parameters and metrics.

Samples run on the batch axis, all of a batch together where they share the vehicle and
the controller settings (samples that vary those run in groups of equal values). Each
is scored as a suite's scenario is (:func:`.suite.score`).
"""

from __future__ import annotations

import json

import numpy as np

from ..control.saturation import load_profiles
from ..control.settings import settings_from_mapping
from ..errors import FormatError
from ..sim.closed_loop import simulate
from .suite import score

# what a sample can keep: the suite's figures (:func:`.suite.score`), one value each
METRICS = ("peak_speed_kmh", "min_speed_kmh", "final_speed_kmh", "time_to_target_s",
           "max_accel", "min_accel", "rms_accel", "max_jerk", "rms_jerk", "min_gap_m",
           "final_gap_m", "min_time_gap_s", "min_ttc_s", "collision", "time_of_min_speed_s",
           "time_back_to_target_s", "time_gap_below_s", "max_required_decel",
           "takeover_request_s", "takeover_request_count", "min_decel_2s",
           "max_jerk_over_limit", "iso_decel_ok", "iso_accel_ok", "iso_jerk_ok", "iso_ok",
           "rms_spacing_error_m", "rms_speed_error_kmh", "settling_time_s", "overshoot",
           "collision_s", "safety_pass", "iso_pass", "beyond_authority")  # fmt: skip
# always kept: what the failure summary needs
SUMMARY_METRICS = ("collision", "beyond_authority", "safety_pass", "iso_pass",
                   "takeover_request_count")  # fmt: skip


def check_metrics(sweep) -> None:
    """The sweep's ``metrics`` are all known, or a one-line error naming them."""
    unknown = [m for m in sweep.spec.metrics or () if m not in METRICS]
    if unknown:
        raise FormatError(sweep.where, None, f"metrics: unknown {', '.join(map(repr, unknown))} "
                          f"(known: {', '.join(METRICS)})")  # fmt: skip


def _kept(row: dict, metrics) -> dict:
    names = list(SUMMARY_METRICS) + [m for m in (metrics or METRICS) if m not in SUMMARY_METRICS]
    return {m: np.nan if row[m] is None else row[m] for m in names}


def run_batch(sweep, indices) -> list[dict]:
    """Rows (dicts) of samples ``indices`` of ``sweep``
    (:class:`fuzzyacc.scenario.sweep.Sweep`): ``sample``, every parameter, the kept
    metrics."""
    from ..vehicle import Vehicle
    from ..vehicle.params import parse_vehicle

    spec = sweep.spec
    groups: dict[str, list[int]] = {}
    made = {}
    for i in indices:
        _, vehicle, settings = sweep.mappings(i)
        key = json.dumps([vehicle, settings], sort_keys=True)
        groups.setdefault(key, []).append(i)
        made[key] = (vehicle, settings)
    profiles = None
    rows = {}
    for key, members in groups.items():
        vehicle, settings = made[key]
        where = f"{sweep.where}: sample {members[0]}"
        car = Vehicle(parse_vehicle(vehicle, where)) if vehicle is not None else None
        acc = settings_from_mapping(settings, where) if settings else None
        profiles = load_profiles(acc)
        scenarios = [sweep.scenario(i) for i in members]
        if car is not None:  # the varied vehicle, not the file's
            for s in scenarios:
                s.vehicle = None
        runs = simulate(scenarios, profile=spec.profile, controller=spec.controller, car=car,
                        settings=acc)  # fmt: skip
        for i, s, (_, frame) in zip(members, scenarios, runs.groupby("scenario", sort=False),
                                    strict=True):  # fmt: skip
            scored = score(frame, s, profiles, spec.profile, car)
            rows[i] = {"sample": i, **sweep.values(i), **_kept(scored, spec.metrics)}
    return [rows[i] for i in indices]


def failures(table) -> dict:
    """What failed: collisions within ACC's authority, takeover requests, ISO checks."""
    within = ~table["beyond_authority"].astype(bool)
    return {
        "samples": len(table),
        "collisions": int(table["collision"].astype(bool).sum()),
        "collisions_within_authority": int((table["collision"].astype(bool) & within).sum()),
        "takeover_requests": int(table["takeover_request_count"].sum()),
        "samples_with_takeover_request": int((table["takeover_request_count"] > 0).sum()),
        "iso_violations": int((~table["iso_pass"].astype(bool)).sum()),
        "safety_failures": int((~table["safety_pass"].astype(bool)).sum()),
    }
