"""Benchmark (robustness): 100,000 random scenarios over wide ranges, and how early the
takeover request warns of every collision.

The scenarios are ``examples/fuzz.yaml``'s draws (a lead braking to a stop, hosts and
leads from 10 to 150 km/h, 5-150 m apart, grades of -10 to +10 %, roads from ice to
dry), run in batches in the compiled loop with the shipped fuzzy PID on the ISO 15622
profile and scored by the suite's compiled figures. Per run: whether it raised, whether
the host's channels stayed finite, whether it collided, and for each collision the
warning: the time from the first takeover request to the contact. The request is
measured twice on the same runs: as the ACC raises it (the deceleration it has on that
road, less than its authority on ice and downhill, and the command's ramp to full
braking at ISO's jerk limit: :mod:`fuzzyacc.metrics.safety`) and as it was raised
before (the authority alone, no ramp), side by side. A collision the request did not
warn of 1.5 s ahead is counted, by the time from the situation's start (the lead's
first braking; the run's start for a contact before it) to the contact: under 1.5 s,
no request could have come 1.5 s ahead. A collision is **within the car's authority**
where, from the situation's start, the command ramping from its value at ISO's jerk
limit to the deceleration the road gives (and held) would have kept the host off the
lead as it was recorded: the same ramp the request allows, with no time to see the
braking, so it counts every collision the car could have avoided and some it could not.

Last line: one JSON object with ``samples``, ``seconds``, ``exceptions``,
``non_finite_runs``, ``collisions``, and for each trigger (``request``,
``authority_only``) ``warned_1_5s``, ``warned_late``, ``unwarned`` (collisions with no
request before them), ``median_warning_s`` and ``requests_without_collision`` (runs
that asked the driver to take over and did not collide: the price of asking early);
``late_collisions_sudden`` and ``late_collisions_with_time`` (the request's late or
missing warnings of contacts less than 1.5 s, or at least 1.5 s, after the situation
began: the lead's first braking, or the run's start for a contact before any);
``collisions_within_authority``, ``late_within_authority`` (of those, warned late or
not at all) and ``late_within_authority_with_time`` (of those, 1.5 s or more after the
situation began). Goals: no exception, no non-finite run, no collision within
authority warned late where there was time.

Run as ``.venv/bin/python bench/fuzz.py`` (``--samples N`` for fewer).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from fuzzyacc.control.saturation import load_profiles
from fuzzyacc.metrics import batch as B
from fuzzyacc.metrics.safety import deceleration_of
from fuzzyacc.scenario.sweep import load_sweep
from fuzzyacc.sim._loop import CHANNELS
from fuzzyacc.sim.closed_loop import HOST_CHANNELS, run_arrays

FILE = Path(__file__).parents[1] / "examples" / "fuzz.yaml"
CHUNK = 250  # scenarios a batch: a 40 s record of 250 is 56 MB
WARNING = 1.5  # s: the warning a driver needs
BRAKE_AT = "scenario.lead.events[0].at_s"
COLS = [CHANNELS.index(c) for c in B.CHANNELS]
HOST = [CHANNELS.index(c) for c in HOST_CHANNELS]


def _warnings(got) -> np.ndarray:
    """Per collided run, the time from the first request to the contact (NaN where
    no request came before it)."""
    hit, tor = got["collision_s"], got["takeover_request_s"]
    w = hit - tor
    return np.where(np.isfinite(w) & (w >= 0.0), w, np.nan)[np.isfinite(hit)]


def _within_authority(t, rec, start, end, available, iso) -> np.ndarray:
    """Per row of ``rec`` (B, T, channels), whether its host could have kept off the
    vehicle ahead from sample ``start`` on (per row), its command ramping from its value
    there at ISO's jerk limit to the deceleration ``available`` (m/s², per row) and held:
    against the lead's recorded speed up to the contact (sample ``end``), and after it
    the lead's deceleration over its last 0.5 s, to a stop. No braking the ACC may
    command is faster than that ramp, so a contact this avoids was one the car had the
    authority to avoid."""
    dt = t[1] - t[0]
    rows = np.arange(len(rec))
    at = {c: rec[:, :, CHANNELS.index(c)] for c in ("speed", "a_des", "gap", "lead_speed")}
    v, a, gap, vl = (at[c][rows, start] for c in ("speed", "a_des", "gap", "lead_speed"))
    back = np.maximum(end - round(0.5 / dt), start)
    rate = np.maximum(at["lead_speed"][rows, back] - at["lead_speed"][rows, end], 0.0)
    rate = np.where(end > back, rate / ((end - back) * dt), 0.0)
    clear = np.zeros(len(rec), dtype=bool)
    kept = np.ones(len(rec), dtype=bool)
    k = start.copy()
    while (going := kept & ~clear).any():
        a = np.maximum(a - iso.jerk_limit(v) * dt, -available)
        v_next = np.maximum(v + a * dt, 0.0)
        k = k + 1
        vl_next = np.where(k <= end, at["lead_speed"][rows, np.minimum(k, end)],
                           np.maximum(vl - rate * dt, 0.0))  # fmt: skip
        gap = gap + 0.5 * (vl + vl_next - v - v_next) * dt
        v, vl = v_next, vl_next
        kept &= ~(going & (gap <= 0.0))
        # at rest the gap cannot close any further; a minute on is as good as never
        clear |= (v <= 0.0) | (k - start > round(60.0 / dt))
    return kept


def _chunk(sweep, indices, authority, iso) -> dict:
    scenarios = [sweep.scenario(i) for i in indices]
    t, rec = run_arrays(scenarios, profile="iso15622")
    n = [np.count_nonzero(t < s.duration - 1e-9) for s in scenarios]
    vset = rec[:, :, CHANNELS.index("set_speed")]  # the set speed each run aimed at
    finite = np.array([np.isfinite(rec[k, : n[k]][:, HOST]).all() for k in range(len(n))])
    position = rec[:, :, CHANNELS.index("position")]
    has = np.stack([deceleration_of(s, x, authority) for s, x in zip(scenarios, position,
                                                                       strict=True)])  # fmt: skip
    got = B.figures(t, rec, COLS, n, vset, has, iso)[0]
    finite &= np.isfinite(got["rms_jerk"]) & np.isfinite(got["min_decel_2s"])
    hit = np.isfinite(got["collision_s"])
    brake_at = np.array([sweep.values(i)[BRAKE_AT] for i in indices])
    # the situation began with the lead's braking, or with the run where the contact came
    # before any braking
    onset = np.where(got["collision_s"] > brake_at, brake_at, 0.0)
    rows = np.flatnonzero(hit)
    start = np.searchsorted(t, onset[rows])
    contact = np.searchsorted(t, got["collision_s"][rows])
    within = _within_authority(t, rec[rows], start, contact, has[rows, start], iso)
    rec[:, :, CHANNELS.index("a_des")] = -1e9  # no ramp left: the trigger as it was
    before = B.figures(t, rec, COLS, n, vset, np.full(len(n), authority), iso)[0]
    since_braking = (got["collision_s"] - onset)[hit]
    asked = {k: int((np.isfinite(f["takeover_request_s"]) & ~hit).sum())
             for k, f in (("request", got), ("authority_only", before))}  # fmt: skip
    return {"n": len(indices), "non_finite": int((~finite).sum()), "collisions": int(hit.sum()),
            "request": _warnings(got), "authority_only": _warnings(before),
            "since_braking": since_braking, "within": within, "asked": asked}  # fmt: skip


def _summary(w: np.ndarray) -> dict:
    return {"warned_1_5s": int(np.sum(w >= WARNING)),
            "warned_late": int(np.sum(w < WARNING)),
            "unwarned": int(np.isnan(w).sum()),
            "median_warning_s": round(float(np.nanmedian(w)), 2) if np.isfinite(w).any()
            else None}  # fmt: skip


def main(argv=None) -> dict:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--samples", type=int, default=None, help="how many (default: the file's)")
    args = p.parse_args(argv)
    sweep = load_sweep(FILE)
    total = min(args.samples or len(sweep), len(sweep))
    iso = load_profiles(None)["iso15622"]
    authority = -iso.a_min
    began = time.perf_counter()
    parts, exceptions, first_error = [], 0, None
    for lo in range(0, total, CHUNK):
        indices = list(range(lo, min(lo + CHUNK, total)))
        try:
            parts.append(_chunk(sweep, indices, authority, iso))
        except Exception as err:  # counted, and the first one shown: the bench goes on
            exceptions += len(indices)
            first_error = first_error or f"samples {indices[0]}-{indices[-1]}: {err!r}"
        print(f"\r{min(lo + CHUNK, total):,} of {total:,}", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    seconds = time.perf_counter() - began
    join = {k: np.concatenate([c[k] for c in parts]) if parts else np.zeros(0)
            for k in ("request", "authority_only", "since_braking", "within")}  # fmt: skip
    ours, before = _summary(join["request"]), _summary(join["authority_only"])
    for key, got in (("request", ours), ("authority_only", before)):
        got["requests_without_collision"] = sum(c["asked"][key] for c in parts)
    late = ~(join["request"] >= WARNING)
    since = join["since_braking"]
    out = {"samples": total, "seconds": round(seconds, 1), "exceptions": exceptions,
           "non_finite_runs": sum(c["non_finite"] for c in parts),
           "collisions": sum(c["collisions"] for c in parts), "request": ours,
           "authority_only": before,
           "late_collisions_sudden": int(np.sum(since[late] < WARNING)),
           "late_collisions_with_time": int(np.sum(since[late] >= WARNING)),
           "collisions_within_authority": int(join["within"].sum()),
           "late_within_authority": int(np.sum(join["within"] & late)),
           "late_within_authority_with_time": int(np.sum(join["within"] & late
                                                         & (since >= WARNING)))}  # fmt: skip
    if first_error:
        print(f"first exception: {first_error}")
    print(
        f"{total:,} random scenarios in {seconds:.0f} s: {out['exceptions']} raised, "
        f"{out['non_finite_runs']} with a non-finite channel, {out['collisions']} collisions"
    )
    print(f"{'warning of a collision':<32}{'request':>10}{'authority only':>16}")
    for key, label in (
        ("warned_1_5s", "1.5 s or more ahead"),
        ("warned_late", "less"),
        ("unwarned", "none before it"),
        ("median_warning_s", "median (s)"),
        ("requests_without_collision", "requests in runs without one"),
    ):
        print(f"{label:<32}{ours[key]!s:>10}{before[key]!s:>16}")  # fmt: skip
    print(
        f"warned late or not at all: {out['late_collisions_sudden']} within 1.5 s of the "
        f"situation's start, {out['late_collisions_with_time']} later"
    )
    print(
        f"within the car's authority from the situation's start: "
        f"{out['collisions_within_authority']} collisions, "
        f"{out['late_within_authority']} of them warned late or not at all, "
        f"{out['late_within_authority_with_time']} 1.5 s or more after it"
    )
    print(json.dumps(out))
    return out


if __name__ == "__main__":
    main()
