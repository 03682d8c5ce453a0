"""Defuzzification: exact for piecewise-linear sets, midpoint rule otherwise.

Exact (``resolution=None``). When every term of a Mamdani output is piecewise linear
(Triangle, Trapezoid, Rectangle, Ramp, Binary, Discrete), the implication is minimum or
product and the aggregation maximum or (unbounded) sum, the aggregated set is itself
piecewise linear. Its vertices are found in closed form (:mod:`._kernels`) and the
centroid, bisector and maxima computed from them: the result does not depend on any
sampling of the output universe.

Midpoint rule (``resolution=N``). The universe is cut into ``N`` equal cells and the set
sampled at their midpoints, as fuzzylite does (C++ default N = 100, pyfuzzylite 1000).
For an exact-mode request on a set that is not piecewise linear (Gaussian, bell, ...)
this rule is used with :data:`NUMERIC_RESOLUTION` cells, and
:func:`centroid_error_bound` bounds the error.
"""

from __future__ import annotations

import warnings

import numpy as np

from . import _kernels as K
from .norms import SNORMS, TNORMS

#: Cells of the midpoint rule when an exact result is asked of a smooth set.
NUMERIC_RESOLUTION = 10_000
METHOD_CODES = {
    "centroid": K.CENTROID,
    "bisector": K.BISECTOR,
    "mom": K.MOM,
    "som": K.SOM,
    "lom": K.LOM,
    "wtaver": K.WAVG,
    "wtsum": K.WSUM,
}
EXACT_IMPLICATIONS = {"Minimum": K.IMPL_MIN, "AlgebraicProduct": K.IMPL_PROD}
EXACT_AGGREGATIONS = {"Maximum": K.AGG_MAX, "UnboundedSum": K.AGG_SUM}
#: Aggregations that are 1-Lipschitz in each argument: the error bound holds for them.
BOUNDED_AGGREGATIONS = ("Maximum", "AlgebraicSum", "BoundedSum", "EinsteinSum", "UnboundedSum")
_GRID_CELLS = 4_000_000  # samples x cells per chunk of the midpoint rule


def _pl_value(vertices, x: np.ndarray) -> np.ndarray:
    xs, ys, left, right = vertices
    y = np.interp(x, xs, ys) if len(xs) > 1 else np.full_like(x, ys[0])
    return np.where(x < xs[0], left, np.where(x > xs[-1], right, y))


class PLGeometry:
    """Static cut of an output universe into intervals where every term is a line.

    Attributes: ``bp`` (P,) interval ends; ``la``, ``lb`` (P-1, T) slope and intercept of
    each term on each interval; ``act`` (P-1, T) whether the term is non-zero there.
    """

    def __init__(self, term_vertices: list, lo: float, hi: float):
        pts = {lo, hi}
        for xs, *_ in term_vertices:
            pts.update(float(v) for v in xs if lo < v < hi)
        self.bp = np.array(sorted(pts))
        left = self.bp[:-1]
        width = np.diff(self.bp)
        x1 = left + 0.25 * width
        x2 = left + 0.75 * width
        t = len(term_vertices)
        self.la = np.zeros((len(left), t))
        self.lb = np.zeros((len(left), t))
        for k, v in enumerate(term_vertices):
            y1, y2 = _pl_value(v, x1), _pl_value(v, x2)
            a = (y2 - y1) / (x2 - x1)
            self.la[:, k] = a
            self.lb[:, k] = y1 - a * x1
        self.act = (np.abs(self.la) + np.abs(self.lb)) > 0
        self.an = self.act.sum(axis=1).astype(np.int64)
        self.aidx = np.zeros(self.act.shape, dtype=np.int64)
        for j, row in enumerate(self.act):
            idx = np.nonzero(row)[0]
            self.aidx[j, : len(idx)] = idx

    def cmax(self, pieces: int, aggregation: int) -> int:
        """Candidate points per interval for ``pieces`` activated terms."""
        crossings = 3 * pieces * (pieces - 1) // 2 if aggregation == K.AGG_MAX else 0
        return 2 + pieces + crossings


def exact(
    levels, term_index, geometry: PLGeometry, implication: str, aggregation: str, method: str
) -> np.ndarray:
    """Exact defuzzification of activation degrees ``levels`` (B, M) of terms ``term_index``."""
    agg = EXACT_AGGREGATIONS[aggregation]
    impl = EXACT_IMPLICATIONS[implication]
    levels = np.ascontiguousarray(levels, dtype=float)
    term_index = np.ascontiguousarray(term_index, dtype=np.int64)
    if agg == K.AGG_MAX:  # max_r T(h_r, mu) = T(max_r h_r, mu) for min and product
        per_term = np.zeros((levels.shape[0], geometry.la.shape[1]))
        for m, t in enumerate(term_index):
            np.maximum(per_term[:, t], levels[:, m], out=per_term[:, t])
        levels, term_index = per_term, np.arange(per_term.shape[1], dtype=np.int64)
    cmax = geometry.cmax(levels.shape[1], agg)
    return K.pl_defuzzify_batch(
        levels,
        term_index[None, :],
        geometry.bp[None, :],
        geometry.la[None],
        geometry.lb[None],
        geometry.act[None],
        geometry.aidx[None],
        geometry.an[None],
        impl,
        agg,
        METHOD_CODES[method],
        cmax,
    )


def midpoints(lo: float, hi: float, resolution: int) -> np.ndarray:
    """Cell midpoints of the midpoint rule, as fuzzylite places them."""
    return lo + (np.arange(resolution) + 0.5) * ((hi - lo) / resolution)


def grid(
    activations,
    terms: dict,
    lo: float,
    hi: float,
    aggregation: str,
    method: str,
    resolution: int,
    batch: int,
) -> np.ndarray:
    """Midpoint-rule defuzzification of any set (any shapes and norms)."""
    x = midpoints(lo, hi, resolution)
    mu = {name: term.membership(x) for name, term in terms.items()}
    snorm = SNORMS[aggregation]
    out = np.empty(batch)
    step = max(1, _GRID_CELLS // resolution)
    for s in range(0, batch, step):
        e = min(batch, s + step)
        y = np.zeros((e - s, resolution))
        for act in activations:
            deg = np.broadcast_to(act.degree, (batch,))[s:e, None]
            y = snorm(y, TNORMS[act.implication](deg, mu[act.term][None, :]))
        out[s:e] = (
            y.sum(axis=1) * (hi - lo) / resolution
            if method == "area"
            else _grid_defuzzify(x, y, method)
        )
    return out


def _grid_defuzzify(x: np.ndarray, y: np.ndarray, method: str) -> np.ndarray:
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        if method == "centroid":
            return (y * x).sum(axis=1) / y.sum(axis=1)
        if method == "bisector":
            area = np.nancumsum(y, axis=1)
            dist = np.abs(area / area[:, [-1]] - 0.5)
            pick = dist == np.nanmin(dist, axis=1, keepdims=True)
            return np.nanmean(np.where(pick, x, np.nan), axis=1)
        at_max = (y > 0) & (y == y.max(axis=1, keepdims=True))
        xs = np.where(at_max, x, np.nan)
        if method == "som":
            return np.nanmin(xs, axis=1)
        if method == "lom":
            return np.nanmax(xs, axis=1)
        return np.nanmean(xs, axis=1)


def centroid_error_bound(
    lipschitz: float, peak: float, area: np.ndarray, lo: float, hi: float, resolution: int
) -> np.ndarray:
    """Bound on the midpoint-rule centroid error.

    For an aggregated set ``f`` with ``|f'| <= L`` and ``0 <= f <= peak`` on [lo, hi],
    cut into N cells of width ``d``: the area error is at most ``L·d·(hi-lo)/4`` and the
    moment error at most ``(L·c + peak)·d·(hi-lo)/4`` with ``c = max(|lo|, |hi|)``, so the
    centroid error is at most ``(e_M + c·e_A) / (A_N - e_A)`` where ``A_N`` is the
    midpoint-rule area. ``area`` is ``A_N`` (same units as the integral, not the sum).
    """
    width = hi - lo
    d = width / resolution
    c = max(abs(lo), abs(hi))
    e_area = lipschitz * d * width / 4.0
    e_moment = (lipschitz * c + peak) * d * width / 4.0
    with np.errstate(divide="ignore", invalid="ignore"):
        bound = (e_moment + c * e_area) / (np.asarray(area) - e_area)
    return np.where(np.asarray(area) > e_area, bound, np.inf)
