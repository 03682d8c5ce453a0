"""Candidates times scenarios, run side by side in the compiled loop and scored.

The scenarios are read once and cut into batches that share the car, saturation profile
and control step, and whose longest run is at most twice the shortest (a batch runs as
long as its longest). A generation's candidates all run in each batch at once, each
over every scenario of it, one controller group per candidate (their settings, gains
and engines' values per group: :func:`fuzzyacc.sim.closed_loop.run_arrays`).
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np

from ..control.saturation import load_profiles
from ..control.settings import shipped_settings
from ..errors import FormatError
from ..files import confined
from ..metrics.suite import by_length
from ..scenario.library import resolve
from ..scenario.sweep import fields_of, load_sweep, samples
from ..sim._loop import CHANNELS
from ..sim.closed_loop import Batch, car_of, run_compiled
from .score import VIOLATION, score


def scenario_set(spec, folder: Path, where, label: str) -> list:
    """The scenarios a tune file's set names: its named ones (paths relative to the
    file), then each random set's draws, without those longer than ``longest_s``;
    names made unique."""
    out = []
    for k, name in enumerate(spec.scenarios):
        local = confined(name, folder, where, f"{label}.scenarios[{k}]")
        out += [s for s, _ in resolve(str(local) if local is not None else name)]
    for k, r in enumerate(spec.random):
        local = confined(r.sweep, folder, where, f"{label}.random[{k}].sweep")
        sweep = load_sweep(local or folder / r.sweep)
        fields = [f for p in sweep.parameters for f in fields_of(p)]
        varied = [f for f in fields if not f.startswith("scenario.")]
        if varied:
            raise FormatError(where, None, f"{label}.random[{k}].sweep: a tune's scenarios "
                              f"vary only scenario fields, not {varied[0]}")  # fmt: skip
        sweep.spec = sweep.spec.model_copy(update={"samples": r.samples, "seed": r.seed,
                                                   "mode": "random"})  # fmt: skip
        sweep.table = samples(sweep.spec, sweep.where)
        out += [dataclasses.replace(sweep.scenario(i), name=f"{sweep.base_name}#{r.seed}.{i}")
                for i in range(r.samples)]  # fmt: skip
    if spec.longest_s is not None:
        out = [s for s in out if s.duration <= spec.longest_s]
    if not out:
        raise FormatError(where, None, f"{label}: no scenario left (longest_s?)")
    seen: dict[str, int] = {}
    for i, s in enumerate(out):
        if s.plant_fmu is not None:
            raise FormatError(where, None, f"{label}: {s.name} runs a plant FMU; a tune runs "
                              "our car in the compiled loop")  # fmt: skip
        seen[s.name] = seen.get(s.name, 0) + 1
        if seen[s.name] > 1:
            out[i] = dataclasses.replace(s, name=f"{s.name}~{seen[s.name]}")
    return out


#: what :meth:`Evaluator.run` gives per platoon (arrays (candidates, platoons))
PLATOON_FIGURES = ("string_l2", VIOLATION + "platoon")


def platoon_set(spec, folder: Path, where) -> list[tuple[str, list]]:
    """``(name, rows)`` of each platoon a tune file's set names: its cars behind the
    recorded head (:func:`fuzzyacc.sim.platoon.platoon_rows`), starting as the recorded
    followers did."""
    from ..scenario.recorded import replay_scenario, resolve_platoon
    from ..sim.platoon import platoon_rows, trace_starts

    out = []
    for k, p in enumerate(spec.platoons):
        local = confined(p.trace, folder, where, f"platoons[{k}].trace")
        trace = resolve_platoon(str(local) if local is not None else p.trace)
        out.append((trace.name, platoon_rows(replay_scenario(trace), trace_starts(trace, p.cars))))
    return out


class Evaluator:
    """Scores candidates' settings on ``scenarios`` and ``platoons`` (:func:`platoon_set`)
    with ``controller``; ``profile`` and ``control_dt`` where a scenario names none."""

    def __init__(self, scenarios, controller: str, profile: str, constraints,
                 control_dt: float = 0.02, platoons=()):  # fmt: skip
        self.scenarios = list(scenarios)
        self.platoons = list(platoons)
        self.profile, self.control_dt = profile, control_dt
        self.controller, self.constraints = controller, constraints
        self.iso = load_profiles(shipped_settings())["iso15622"]  # the standard's limits
        groups: dict[tuple, list[int]] = {}
        for i, s in enumerate(self.scenarios):
            key = (s.vehicle, s.profile or profile, s.control_dt or control_dt)
            groups.setdefault(key, []).append(i)
        self.batches = []
        self._built: dict[tuple, Batch] = {}
        for key, rows in groups.items():
            rows = sorted(rows, key=lambda i: self.scenarios[i].duration)
            for part in by_length([self.scenarios[i].duration for i in rows], math.inf):
                self.batches.append((key, [rows[k] for k in part]))

    def _batch(self, k: int, c: int) -> Batch:
        """Batch ``k`` for ``c`` candidates: built once (the cars' start, the vehicles,
        radar and road arrays, the record), then put back to its start for each run."""
        bt = self._built.get((k, c))
        if bt is None:
            (vehicle, profile, dt), rows = self.batches[k]
            scen = [self.scenarios[i] for i in rows] * c
            bt = self._built[(k, c)] = Batch(scen, dt, profile, None, car_of(vehicle), 1, None,
                                             None)  # fmt: skip
        else:
            bt.restart()
        return bt

    @property
    def vehicle_seconds(self) -> float:
        """Seconds of driving one candidate costs (every scenario's and platoon car's
        duration)."""
        cars = [s for _, rows in self.platoons for s in rows]
        return float(sum(s.duration for s in self.scenarios + cars))

    def _platoon_batch(self, c: int) -> Batch:
        """Every platoon times ``c`` candidates (candidate-major), built once."""
        from ..sim.platoon import platoon_ahead

        bt = self._built.get(("platoons", c))
        if bt is None:
            rows = [s for _ in range(c) for _, cars in self.platoons for s in cars]
            sizes = [len(cars) for _ in range(c) for _, cars in self.platoons]
            bt = self._built[("platoons", c)] = Batch(rows, self.control_dt, self.profile,
                                                      None, None, 1, None,
                                                      platoon_ahead(sizes))  # fmt: skip
        else:
            bt.restart()
        return bt

    def _run_platoons(self, candidates, out: dict) -> None:
        """``string_l2`` (candidates, platoons): each platoon's largest car-to-car L2
        ratio (:func:`fuzzyacc.metrics.string.string_metrics`), and its cars' violations
        summed (``violation_platoon``)."""
        from ..metrics.string import string_metrics

        c, p = len(candidates), len(self.platoons)
        per = sum(len(cars) for _, cars in self.platoons)
        bt = self._platoon_batch(c)
        bt.control(self.controller, self.profile,
                   [own for own in candidates for _ in range(per)])  # fmt: skip
        t, rec = run_compiled(bt)
        limits = np.repeat([-load_profiles(own)[self.profile].a_min for own in candidates], per)
        n = np.array([np.count_nonzero(t < s.duration - 1e-9) for s in bt.scenarios])
        got = score(t, rec, n, bt.scenarios, limits, self.iso, self.constraints)
        bad = sum(x for k, x in got.items() if k.startswith(VIOLATION)).reshape(c, per)
        amplification = np.full((c, p), np.nan)
        violated = np.zeros((c, p))
        speed, gap, lead, safe = (CHANNELS.index(k)
                                  for k in ("speed", "gap", "lead_speed", "d_safe"))  # fmt: skip
        for i in range(c):
            row = i * per
            for j, (_, cars) in enumerate(self.platoons):
                k = len(cars)
                m = n[row]
                block = rec[row : row + k, :m]
                speeds = np.vstack([block[0, :, lead], block[:, :, speed]])
                ratios = string_metrics(t[:m], speeds, block[:, :, gap],
                                        block[:, :, safe])["l2_ratio"]  # fmt: skip
                amplification[i, j] = max(ratios) if ratios else np.nan
                violated[i, j] = bad[i, row - i * per : row - i * per + k].sum()
                row += k
        out[PLATOON_FIGURES[0]] = np.nan_to_num(amplification, nan=0.0)
        out[PLATOON_FIGURES[1]] = violated

    def run(self, candidates) -> dict:
        """Every figure of :func:`.score.score` as an array (candidates, scenarios) for
        ``candidates`` (a list of ACCSettings)."""
        c, m = len(candidates), len(self.scenarios)
        out: dict[str, np.ndarray] = {}
        for k, ((_, profile, _), rows) in enumerate(self.batches):
            scen = [self.scenarios[i] for i in rows]
            per_row = [own for own in candidates for _ in scen]  # candidate-major
            bt = self._batch(k, c)
            bt.control(self.controller, profile, per_row)
            t, rec = run_compiled(bt)
            n = np.array([np.count_nonzero(t < s.duration - 1e-9) for s in scen] * c)
            limits = np.array([-load_profiles(own)[profile].a_min for own in candidates])
            got = score(t, rec, n, scen * c, np.repeat(limits, len(scen)), self.iso,
                        self.constraints)  # fmt: skip
            for k, x in got.items():
                out.setdefault(k, np.full((c, m), np.nan))[:, rows] = x.reshape(c, len(scen))
        if self.platoons:
            self._run_platoons(candidates, out)
        return out


def score_controllers(scenarios, entries: dict, profile: str, constraints) -> object:
    """Per scenario and entry, the figures a tune scores (:func:`.score.score`), for any
    controller, compiled or not: ``entries`` maps a label to ``(controller, settings)``
    (a name of the registry; ACCSettings or None). A DataFrame: ``label, scenario``, the
    terms, the figures, the violations."""
    import pandas as pd

    from ..metrics import batch as B
    from ..sim.closed_loop import simulate

    iso = load_profiles(shipped_settings())["iso15622"]
    rows = []
    for label, (controller, settings) in entries.items():
        runs = simulate(scenarios, profile=profile, controller=controller, settings=settings)
        limits = load_profiles(settings)
        for s in scenarios:
            frame = runs[runs["scenario"] == s.name]
            t = frame["t"].to_numpy(dtype=float)
            record = B.of_columns({c: frame[c] for c in B.CHANNELS}, t.size)
            got = score(t, record, [t.size], [s], [-limits[s.profile or profile].a_min], iso,
                        constraints, range(len(B.CHANNELS)),
                        frame["position"].to_numpy(dtype=float)[None])  # fmt: skip
            row = {"label": label, "scenario": s.name}
            row.update({k: float(x[0]) for k, x in got.items()})
            row["violations"] = sum(v for k, v in row.items() if k.startswith(VIOLATION))
            rows.append(row)
    return pd.DataFrame(rows)
