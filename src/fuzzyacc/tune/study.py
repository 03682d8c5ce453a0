"""A tune run: the start scored, generation after generation asked, run, scored and
told, each written down as it ends, the best kept.

The objective of a candidate (lower is better) is the weighted mean of its objective
terms, each summed over the training scenarios and divided by the start's sum (1 at
the start; a term the start has at zero counts as it is), plus ``penalty`` per unit of
constraint violation summed over the scenarios (:mod:`.score`).

After every generation ``checkpoint.json`` is written whole (the candidates asked and
their objectives, as exact decimal floats) and so is ``candidates.parquet``. A tune
resumed from its checkpoint starts the optimiser afresh from the same seed and replays
the recorded generations (it asks, checks that it asked the same, and tells the
recorded objectives): it then goes on exactly as the uninterrupted run would have.
Nothing is unpickled.
"""

from __future__ import annotations

import hashlib
import json
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..atomic import write_text
from ..errors import FormatError, FuzzyaccError, require
from ..interrupt import between_units
from .evaluate import PLATOON_FIGURES, Evaluator, platoon_set, scenario_set
from .optimizer import CMA
from .score import SHOWN, VIOLATION
from .space import Space
from .spec import OBJECTIVES

FORMAT = 1  # of checkpoint.json
INVALID = 1e12  # the objective of a candidate whose values are not valid settings


class TuneError(FuzzyaccError):
    """A tune that cannot go on as asked (a checkpoint of another tune, say)."""


@dataclass
class Study:
    """What a tune found: every candidate (a DataFrame), the best one's values and
    settings mapping, the start's and the best's per-scenario figures on the training
    and validation sets, and why it stopped."""

    candidates: object
    best: dict
    best_mapping: dict
    per_scenario: dict = field(default_factory=dict)
    stopped: str = ""
    seconds: float = 0.0  # the whole run: the start, the generations, the validation
    evaluations: int = 0  # candidates scored in this run's generations
    generation_seconds: float = 0.0  # those generations' wall time (asked to told)
    vehicle_seconds: float = 0.0  # driving simulated in them (every scenario's duration)


def objective(figures: dict, start: dict, weights: dict, penalty: float) -> np.ndarray:
    """Per candidate (rows of ``figures``' arrays (candidates, scenarios)): the
    module's objective against the ``start``'s sums."""
    total = sum(weights.values())
    out = np.zeros(next(iter(figures.values())).shape[0])
    for term, w in weights.items():
        ref = start[term]
        out += w * figures[term].sum(axis=1) / (ref if ref > 0 else 1.0) / total
    return out + penalty * violations(figures)


def violations(figures: dict) -> np.ndarray:
    """Per candidate, the constraint violations summed over the scenarios."""
    return sum(x.sum(axis=1) for k, x in figures.items() if k.startswith(VIOLATION))


class Tuner:
    """A tune file's run into ``out``."""

    def __init__(self, tune, out, progress=None):
        require("cma", "tune", "fuzzyacc tune (CMA-ES)")
        require("pyarrow", "tune", "fuzzyacc tune (its candidates are Parquet)")
        self.tune, self.spec, self.out = tune, tune.spec, Path(out)
        self.space = Space(self.spec.parameters)
        self.x0 = self.space.point(tune.start, tune.where)
        self.progress = progress
        self.train = scenario_set(self.spec.train, tune.folder, tune.where, "train")
        self.validation = (scenario_set(self.spec.validation, tune.folder, tune.where,
                                        "validation") if self.spec.validation else [])  # fmt: skip
        self.platoons = {name: platoon_set(part, tune.folder, tune.where) if part else []
                         for name, part in (("train", self.spec.train),
                                            ("validation", self.spec.validation))}  # fmt: skip
        self.evaluator = self._evaluator(self.train, self.platoons["train"])

    def _evaluator(self, scenarios, platoons) -> Evaluator:
        return Evaluator(scenarios, self.spec.controller, self.spec.profile,
                         self.spec.constraints, platoons=platoons)  # fmt: skip

    def candidate(self, u, name: str):
        return self.tune.settings(self.space.values(u), name)

    def _candidates(self, u, g: int) -> tuple[list, list[int]]:
        """The settings of generation ``g``'s candidates ``u``, and which are not valid
        settings (values that each lie in range may still break a rule between fields,
        a speed_high under a speed_low): those run with the start's settings and score
        :data:`INVALID`."""
        settings, invalid = [], []
        for k, x in enumerate(u):
            try:
                settings.append(self.candidate(x, f"{self.tune.where}: generation {g}, "
                                                  f"candidate {k}"))  # fmt: skip
            except FormatError:
                settings.append(self.tune.base_settings)
                invalid.append(k)
        return settings, invalid

    def run(self, resume: bool = False) -> Study:
        opt = self.spec.optimizer
        began = time.perf_counter()
        start_figures = self.evaluator.run([self.tune.base_settings])
        weights = self.spec.objectives
        start = {k: float(start_figures[k].sum()) for k in weights}
        # the tune file and what its start scores: other scenarios, sweep files, base
        # settings or code give another start, and a checkpoint is not resumed over them
        scored = b"".join(start_figures[k].tobytes() for k in sorted(start_figures))
        self.fingerprint = f"{self.tune.fingerprint}-{hashlib.sha256(scored).hexdigest()[:16]}"
        cma = CMA(self.x0, opt.sigma, opt.population, self.spec.seed)
        history = self._resumed(cma) if resume else []
        replayed = len(history)
        loop_began = time.perf_counter()
        with between_units() as check:
            stopped = self._generations(cma, history, start, check)
        stopped = stopped or f"{opt.generations} generations"
        loop_seconds = time.perf_counter() - loop_began
        study = self._finish(history, start_figures, start, stopped, began)
        study.generation_seconds = loop_seconds
        study.evaluations = sum(len(h["objective"]) for h in history[replayed:])
        study.vehicle_seconds = study.evaluations * self.evaluator.vehicle_seconds
        return study

    def _generations(self, cma: CMA, history: list, start: dict, check) -> str | None:
        """Generations until the budget or the optimiser stops (its reason, None for the
        budget); each one saved to the checkpoint before Ctrl-C is honoured."""
        opt = self.spec.optimizer
        weights = self.spec.objectives
        while len(history) < opt.generations:
            stopped = cma.stopped()
            if stopped:
                return stopped
            u = cma.ask()
            g = len(history)
            settings, invalid = self._candidates(u, g)
            figures = self.evaluator.run(settings)
            f = objective(figures, start, weights, self.spec.constraints.penalty)
            f[invalid] = INVALID
            cma.tell(f)
            history.append(_generation(u, f, figures))
            self._save(history)
            if self.progress is not None:
                best = min(min(h["objective"]) for h in history)
                self.progress(len(history), opt.generations, best, opt.population)
            check()
        return None

    # -- the checkpoint ------------------------------------------------------------------
    @property
    def checkpoint(self) -> Path:
        return self.out / "checkpoint.json"

    def _save(self, history) -> None:
        data = {"format": FORMAT, "fingerprint": self.fingerprint,
                "generations": [{"candidates": h["candidates"].tolist(),
                                 "objective": h["objective"].tolist(), "sums": h["sums"]}
                                for h in history]}  # fmt: skip
        write_text(self.checkpoint, json.dumps(data))
        write_candidates(self.out / "candidates.parquet", self.space, history)

    def _resumed(self, cma: CMA) -> list:
        if not self.checkpoint.is_file():
            return []
        try:
            data = json.loads(self.checkpoint.read_text(encoding="utf-8"))
            gens = data["generations"]
            ok = data.get("format") == FORMAT and data.get("fingerprint") == self.fingerprint
        except (ValueError, KeyError, TypeError):
            raise TuneError(f"{self.checkpoint}: not a checkpoint of fuzzyacc tune") from None
        if not ok:
            raise TuneError(f"{self.checkpoint}: --resume: the tune file or what it runs "
                            "changed since this run began (start it again without "
                            "--resume)")  # fmt: skip
        history = []
        for g, rec in enumerate(gens):
            u = np.array(rec["candidates"], dtype=float)
            f = np.array(rec["objective"], dtype=float)
            if not cma.replay(u, f):
                raise TuneError(f"{self.checkpoint}: generation {g} is not what this tune "
                                "asks (start it again without --resume)")  # fmt: skip
            history.append({"candidates": u, "objective": f, "sums": rec["sums"]})
        return history

    # -- the end ------------------------------------------------------------------------
    def _finish(self, history, start_figures, start, stopped, began) -> Study:
        frame = write_candidates(self.out / "candidates.parquet", self.space, history)
        start_objective = float(objective(start_figures, start, self.spec.objectives,
                                          self.spec.constraints.penalty)[0])  # fmt: skip
        best_u, best_f = self.x0, start_objective  # the start, unless a candidate beat it
        for h in history:
            k = int(np.argmin(h["objective"]))
            if h["objective"][k] < best_f:
                best_u, best_f = h["candidates"][k], float(h["objective"][k])
        values = self.space.values(best_u)
        best = {"objective": best_f, "start_objective": start_objective, **values}
        mapping = self.tune.settings_mapping(values)
        best_settings = self.candidate(best_u, f"{self.tune.where}: the best candidate")
        per = {"train": self._pair(self.evaluator, best_settings, start_figures)}
        if self.validation:
            ev = self._evaluator(self.validation, self.platoons["validation"])
            per["validation"] = self._pair(ev, best_settings, ev.run([self.tune.base_settings]))
        return Study(frame, best, mapping, per, stopped, time.perf_counter() - began)

    def _pair(self, ev: Evaluator, best_settings, start_figures) -> object:
        """Per scenario, the start's and the best's figures (a DataFrame)."""
        import pandas as pd

        best = ev.run([best_settings])
        rows = []
        for label, figs in (("start", start_figures), ("best", best)):
            # per scenario the figures of the scenarios; then a row per platoon
            per = {k: x for k, x in figs.items() if k not in PLATOON_FIGURES}
            kept = [k for k in (*self.spec.objectives, *SHOWN) if k in per]
            kept += [k for k in per if k.startswith(VIOLATION)]
            for j, s in enumerate(ev.scenarios):
                row = {"settings": label, "scenario": s.name}
                row.update({k: float(per[k][0, j]) for k in kept})
                row["violations"] = float(violations({k: v[:, j:j + 1] for k, v in
                                                      per.items()})[0])  # fmt: skip
                rows.append(row)
            for j, (name, _) in enumerate(ev.platoons):
                rows.append({"settings": label, "scenario": f"platoon {name}",
                             "string_l2": float(figs[PLATOON_FIGURES[0]][0, j]),
                             "violations": float(figs[PLATOON_FIGURES[1]][0, j])})  # fmt: skip
        return pd.DataFrame(rows)


def _generation(u, f, figures) -> dict:
    """A generation as the checkpoint keeps it: the candidates, their objectives and,
    per candidate, each figure summed over the scenarios and the violations."""
    sums = {f"sum:{t}": figures[t].sum(axis=1).tolist() for t in OBJECTIVES if t in figures}
    sums["violations"] = violations(figures).tolist()
    return {"candidates": u, "objective": f, "sums": sums}


def write_candidates(path: Path, space: Space, history) -> object:
    """Every candidate so far as Parquet: generation, index, objective, the cube's
    coordinates under each path, each parameter's value (``value:`` + path), each
    objective term summed over the scenarios (``sum:`` + term) and the violations."""
    import pandas as pd

    from ..atomic import write_parquet

    rows = []
    for g, h in enumerate(history):
        for k, (u, f) in enumerate(zip(h["candidates"], h["objective"], strict=True)):
            row = {"generation": g, "candidate": k, "objective": float(f)}
            row.update(dict(zip(space.paths, map(float, u), strict=True)))
            row.update({f"value:{p}": v for p, v in space.values(u).items()})
            row.update({key: float(x[k]) for key, x in h["sums"].items()})
            rows.append(row)
    frame = pd.DataFrame(rows)
    write_parquet(frame, path)
    return frame
