"""Strong triangular partitions: a variable whose terms are unit triangles, each
reaching zero at its neighbours' peaks (half triangles at the two ends), so that the
memberships sum to one between the outer peaks. Read as the widths between consecutive
peaks, and rebuilt from other widths: the outer peaks stay, the inner ones move, the
partition stays strong (a tuner moves breakpoints this way and never breaks it)."""

from __future__ import annotations

import dataclasses
import itertools

import numpy as np

from .errors import FuzzyError
from .terms import Triangle


def strong_partition(var) -> tuple[np.ndarray, np.ndarray] | None:
    """``(peaks, position)`` when the variable's terms form a strong triangular
    partition (module doc); ``position[t]`` is term t's place in the ascending order of
    peaks. ``None`` otherwise."""
    terms = list(var.terms.values())
    if len(terms) < 2 or any(t.kind != "Triangle" or t.height != 1.0 for t in terms):
        return None
    order = sorted(range(len(terms)), key=lambda t: terms[t].params[1])
    peaks = [terms[t].params[1] for t in order]
    n = len(peaks)
    if any(b <= a for a, b in itertools.pairwise(peaks)):
        return None
    for k, t in enumerate(order):
        left, _, right = terms[t].params
        if left != peaks[max(k - 1, 0)] or right != peaks[min(k + 1, n - 1)]:
            return None
    position = np.empty(n, dtype=np.int64)
    position[order] = np.arange(n)
    return np.array(peaks), position


def widths(var) -> list[float]:
    """The widths between consecutive peaks of a strong partition (an error if the
    variable's terms are not one)."""
    peaks, _ = _partition_of(var)
    return [float(w) for w in np.diff(peaks)]


def _partition_of(var):
    part = strong_partition(var)
    if part is None:
        raise FuzzyError(f"{var.name}: its terms are not a strong triangular partition")
    return part


def _rebuilt(var, given):
    peaks, position = _partition_of(var)
    w = np.asarray(given, dtype=float)
    if w.shape != (peaks.size - 1,) or not np.all(np.isfinite(w) & (w > 0)):
        raise FuzzyError(f"{var.name}: {peaks.size - 1} positive widths between its "
                         f"{peaks.size} peaks, got {list(given)}")  # fmt: skip
    lo, hi = peaks[0], peaks[-1]
    new = np.concatenate([[lo], lo + (hi - lo) * np.cumsum(w[:-1]) / w.sum(), [hi]])
    n = new.size
    terms = {}
    for name, k in zip(var.terms, position, strict=True):
        terms[name] = Triangle(new[max(k - 1, 0)], new[k], new[min(k + 1, n - 1)])
    return dataclasses.replace(var, terms=terms)


def repartitioned(engine, given: dict):
    """A copy of ``engine`` whose variables named in ``given`` (name: widths between
    consecutive peaks, any positive scale) have their inner peaks moved accordingly."""
    from .engine import Engine

    names = {v.name for v in (*engine.inputs, *engine.outputs)}
    for name in given:
        if name not in names:
            raise FuzzyError(f"{name}: no such variable in engine {engine.name!r} "
                             f"(it has {', '.join(sorted(names))})")  # fmt: skip

    def swap(variables):
        return [_rebuilt(v, given[v.name]) if v.name in given else v for v in variables]

    return Engine(swap(engine.inputs), swap(engine.outputs), engine.blocks, engine.name,
                  engine.description)  # fmt: skip
