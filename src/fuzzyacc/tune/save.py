"""What a tune writes when it ends, beside its checkpoint and candidates: the best
settings (a file ``--settings`` takes), the figures per scenario and a summary."""

from __future__ import annotations

import json
import math
from pathlib import Path

import yaml

from ..atomic import write_text

BEST = "best-settings.yaml"


def _changed(tune, values: dict) -> dict:
    """The user's own settings file (if any) with the tuned values put in: only what
    differs from the shipped settings, as a settings file holds."""
    import copy

    from ..scenario.sweep import put

    data = copy.deepcopy(tune.user_mapping)
    full = tune.settings_mapping({})
    for path, value in values.items():
        _copy_branch(full, data, path)
        put(data, path, float(value), tune.where, f"parameters.{path}", "settings")
    return data


def _copy_branch(full: dict, data: dict, path: str) -> None:
    """Where ``path`` runs through a list, the whole list from the full settings (a
    settings file replaces lists whole)."""
    from ..scenario.sweep import steps_of

    steps = steps_of(path, "", path)
    node_full, node = full, data
    for k, step in enumerate(steps[:-1]):
        if isinstance(steps[k + 1], int):
            if not isinstance(node.get(step), list):
                node[step] = list(node_full[step])
            return
        node_full = node_full[step]
        node = node.setdefault(step, {})


def save(study, tune, out) -> dict:
    """Write the study's files into ``out``; returns their paths by role."""
    out = Path(out)
    values = {p: study.best[p] for p in tune.paths}
    header = (f"# tuned by fuzzyacc tune from {Path(tune.where).name}: objective "
              f"{study.best['objective']:.6g} (start {study.best['start_objective']:.6g})\n"
              f"# run with: fuzzyacc run SCENARIO --settings {BEST}\n")  # fmt: skip
    best = out / BEST
    write_text(best, header + yaml.safe_dump(_changed(tune, values), sort_keys=False))
    import pandas as pd

    frames = [f.assign(set=name) for name, f in study.per_scenario.items()]
    scenarios = out / "scenarios.csv"
    write_text(scenarios, pd.concat(frames, ignore_index=True).to_csv(index=False))
    summary = {"best": study.best, "stopped": study.stopped, "seconds": study.seconds,
               "evaluations": study.evaluations, "generations": int(
                   study.candidates["generation"].max() + 1) if len(study.candidates) else 0,
               "totals": totals(study.per_scenario)}  # fmt: skip
    write_text(out / "summary.json", json.dumps(_finite(summary), indent=2) + "\n")
    return {
        "settings": best,
        "scenarios": scenarios,
        "summary": out / "summary.json",
        "candidates": out / "candidates.parquet",
    }


def _finite(x):
    """``x`` with NaN and infinities as None (JSON has neither)."""
    if isinstance(x, dict):
        return {k: _finite(v) for k, v in x.items()}
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x


def totals(per_scenario: dict) -> dict:
    """Per set and settings (start, best): the figures' means over the scenarios, the
    collisions, the violations and the scenarios with any."""
    out = {}
    for name, frame in per_scenario.items():
        out[name] = {}
        for label, part in frame.groupby("settings", sort=False):
            numeric = part.drop(columns=["settings", "scenario"])
            row = {k: float(v) for k, v in numeric.mean().items()}
            row["collisions"] = int(part["collision"].sum())
            row["violations"] = float(part["violations"].sum())
            row["scenarios_with_violations"] = int((part["violations"] > 0).sum())
            out[name][label] = row
    return out
