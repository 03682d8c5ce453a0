"""Flatten an engine into arrays for the compiled fast path.

An engine qualifies when every input term is piecewise linear, every rule is flat (one
kind of connective), the norms are min/product (AND) and max/probabilistic sum (OR), and
every output is either exact-defuzzified Mamdani or Takagi-Sugeno. Otherwise
:func:`build_plan` returns ``None`` and the engine runs on its numpy path.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numba
import numpy as np

from . import _kernels as K
from . import defuzz
from .partition import strong_partition
from .terms import Constant

if TYPE_CHECKING:
    from .engine import Engine

_AND = {"Minimum": K.AND_MIN, "AlgebraicProduct": K.AND_PROD}
_OR = {"Maximum": K.OR_MAX, "AlgebraicSum": K.OR_PROBOR}
_HEDGE = {
    "not": K.H_NOT,
    "very": K.H_VERY,
    "somewhat": K.H_SOMEWHAT,
    "extremely": K.H_EXTREMELY,
    "seldom": K.H_SELDOM,
    "any": K.H_ANY,
}
_PARALLEL_FROM = 4096  # batch size from which the multi-threaded kernel pays


# the plan's arrays in the kernel's order, and each one's kind: f(loat), i(nteger) or
# b(oolean) and its number of dimensions (:func:`._kernels.unpack` reads them so)
FIELDS = (
    ("clamp", "b1"), ("in_lo", "f1"), ("in_hi", "f1"), ("it_var", "i1"), ("it_x", "f2"),
    ("it_y", "f2"), ("it_n", "i1"), ("it_left", "f1"), ("it_right", "f1"), ("r_term", "i2"),
    ("r_hedge", "i3"), ("r_conn", "i1"), ("r_weight", "f1"), ("r_sparse", "b1"),
    ("cr_start", "i1"), ("c_out", "i1"), ("c_term", "i1"), ("c_hedge", "i3"),
    ("o_kind", "i1"), ("o_impl", "i1"), ("o_agg", "i1"), ("o_method", "i1"),
    ("o_nterms", "i1"), ("bp", "f2"), ("nbp", "i1"), ("la", "f3"), ("lb", "f3"),
    ("act", "b3"), ("aidx", "i3"), ("an", "i2"), ("ts_coef", "f3"), ("defaults", "f1"),
    ("g_on", "i1"), ("g_peaks", "f2"), ("g_n", "i1"), ("g_stride", "i1"), ("g_start", "i1"),
    ("g_rules", "i1"), ("q_peaks", "f2"), ("q_n", "i1"), ("q_pos", "i2"),
)  # fmt: skip
_DTYPES = {"f": np.float64, "i": np.int64, "b": np.bool_}


def pack(args: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``(floats, integers, flags, layout)``: the arrays of ``args`` end to end in one
    buffer per kind, and per field its offset and shape (layout rows, in FIELDS order)."""
    parts = {k: [] for k in _DTYPES}
    size = dict.fromkeys(_DTYPES, 0)
    layout = np.ones((len(FIELDS), 4), dtype=np.int64)
    for k, (name, kind) in enumerate(FIELDS):
        a = np.asarray(args[name], dtype=_DTYPES[kind[0]])
        if a.ndim != int(kind[1]):
            raise ValueError(f"plan field {name}: {a.ndim} dimensions, {kind} expected")
        layout[k, 0] = size[kind[0]]
        layout[k, 1 : 1 + a.ndim] = a.shape
        parts[kind[0]].append(a.ravel())
        size[kind[0]] += a.size
    bufs = [
        np.ascontiguousarray(np.concatenate(parts[k]) if parts[k] else np.zeros(0, _DTYPES[k]))
        for k in _DTYPES
    ]
    return (*bufs, layout)


class Plan:
    """The engine as arrays; ``run(x)`` evaluates a batch ``(B, n_inputs)``. ``packed``
    holds them for the kernels (:func:`pack`)."""

    def __init__(self, args: dict, n_out: int, cmax: int):
        self.args = args
        self.n_out = n_out
        self.cmax = cmax
        self.packed = pack(args)

    def packed_with(self, other: Plan):
        """``(floats, integers, flags, layout, other's layout)``: this plan and
        ``other`` in shared buffers, each with its own layout (fewer arrays to hand over
        from Python)."""
        f1, i1, b1, m1 = self.packed
        f2, i2, b2, m2 = other.packed
        m2 = m2.copy()
        shift = {"f": f1.size, "i": i1.size, "b": b1.size}
        for k, (_, kind) in enumerate(FIELDS):
            m2[k, 0] += shift[kind[0]]
        floats, ints, flags = (np.concatenate(p) for p in ((f1, f2), (i1, i2), (b1, b2)))
        return floats, ints, flags, m1, m2

    @property
    def on_grid(self) -> bool:
        """Whether the engine runs on its grid path (:func:`_grid`)."""
        return bool(self.args["g_on"][0] == 1)

    def grid_ends(self) -> np.ndarray | None:
        """On the grid path, the values each output can reach at its ends (3, n_out):
        its first and last terms' peaks and its default (NaN for none); else None."""
        if not self.on_grid:
            return None
        peaks, last = self.args["q_peaks"], self.args["q_n"] - 1
        n = self.n_out
        return np.vstack([peaks[:n, 0], peaks[np.arange(n), last[:n]], self.args["defaults"]])

    def run(self, x: np.ndarray) -> tuple[np.ndarray, int]:
        """Outputs (defaults applied) and the number of rows with a non-finite input."""
        x = np.ascontiguousarray(x, dtype=np.float64)
        out = np.empty((x.shape[0], self.n_out))
        if x.shape[0] >= _PARALLEL_FROM:
            nchunks = min(x.shape[0], 8 * numba.get_num_threads())
            bad = K.fast_eval_parallel(x, *self.packed, self.cmax, nchunks, out)
        else:
            bad = K.fast_eval_serial(x, *self.packed, self.cmax, 1, out)
        return out, bad


def _rule_connective(rule, block):
    ops = rule.connectives()
    if len(ops) > 1:
        return None
    if ops == {"or"}:
        return _OR.get(block.disjunction)
    return _AND.get(block.conjunction, K.AND_MIN if not ops else None)


def _grid(engine: Engine, rules, r_conn, o_kind, o_agg, o_impl, o_method) -> dict:
    """The grid path's arrays (``g_on`` 1 when the engine qualifies, see
    :func:`._kernels._grid_rows`): every input and output a strong triangular partition,
    every rule an AND of one unhedged term of each input with unhedged consequents, and
    Mamdani outputs with min implication, max aggregation and centroid."""
    ins = [strong_partition(v) for v in engine.inputs]
    outs = [strong_partition(o) for o in engine.outputs]
    ok = (
        all(p is not None for p in ins + outs)
        and all(c in (K.AND_MIN, K.AND_PROD) for c in r_conn)
        and all(k == 0 for k in o_kind)
        and all(a == K.AGG_MAX for a in o_agg)
        and all(i == K.IMPL_MIN for i in o_impl)
        and all(m == K.CENTROID for m in o_method)
    )
    n_in, n_out = len(ins), len(outs)
    sizes = [len(p[0]) if p else 1 for p in ins]
    stride = np.cumprod([1, *sizes[:-1]]).astype(np.int64)
    cells = []  # (cell, rule): a cell may hold several rules (one table per output)
    names = [v.name for v in engine.inputs]
    for r, (rule, _b) in enumerate(rules if ok else []):
        props = rule.propositions()
        if (
            sorted(p.variable for p in props) != sorted(names)
            or any(p.hedges or not p.term for p in props)
            or any(c.hedges for c in rule.consequents)
        ):
            ok = False
            break
        idx = 0
        for p in props:
            v = names.index(p.variable)
            idx += int(ins[v][1][list(engine.inputs[v].terms).index(p.term)]) * stride[v]
        cells.append((idx, r))
    cells.sort()
    g_start = np.searchsorted([c for c, _ in cells], np.arange(int(np.prod(sizes)) + 1))
    pmax = max([len(p[0]) for p in ins + outs if p] + [2])
    g_peaks, q_peaks = np.zeros((n_in, pmax)), np.zeros((n_out, pmax))
    q_pos = np.zeros((n_out, pmax), dtype=np.int64)
    for v, p in enumerate(ins if ok else []):
        g_peaks[v, : len(p[0])] = p[0]
    for o, p in enumerate(outs if ok else []):
        q_peaks[o, : len(p[0])] = p[0]
        q_pos[o, : len(p[1])] = p[1]
    return dict(
        g_on=np.array([1 if ok else 0], dtype=np.int64),
        g_peaks=g_peaks,
        g_n=np.array(sizes, dtype=np.int64),
        g_stride=stride,
        g_start=np.asarray(g_start, dtype=np.int64),
        g_rules=np.array([r for _, r in cells] + [0], dtype=np.int64),
        q_peaks=q_peaks,
        q_n=np.array([len(p[0]) if p else 1 for p in outs], dtype=np.int64),
        q_pos=q_pos,
    )


def build_plan(engine: Engine, grid: bool = True) -> Plan | None:
    """Arrays for the compiled kernel, or ``None`` when the engine does not qualify.
    ``grid=False`` keeps qualifying engines off the grid path (for checks)."""
    if not all(v.enabled for v in engine.inputs + engine.outputs):
        return None
    # input terms
    it_var, it_vert, index = [], [], {}
    for v, var in enumerate(engine.inputs):
        for name, term in var.terms.items():
            vert = term.vertices()
            if vert is None:
                return None
            index[(var.name, name)] = len(it_var)
            it_var.append(v)
            it_vert.append(vert)
    # rules
    rules = [(r, b) for b in engine.blocks if b.enabled for r in b.rules]
    if not rules or any(b.threshold > 0 for _, b in rules):
        return None
    n_props = max(len(r.propositions()) for r, _ in rules)
    n_hedges = max(
        [len(p.hedges) for r, _ in rules for p in r.propositions() + list(r.consequents)] + [1]
    )
    r_term = np.full((len(rules), n_props), -1, dtype=np.int64)
    r_hedge = np.full((len(rules), n_props, n_hedges), -1, dtype=np.int64)
    r_conn = np.zeros(len(rules), dtype=np.int64)
    r_weight = np.array([r.weight for r, _ in rules])
    cons = []
    outs = {o.name: k for k, o in enumerate(engine.outputs)}
    for i, (rule, block) in enumerate(rules):
        conn = _rule_connective(rule, block)
        if conn is None:
            return None
        r_conn[i] = conn
        for p, prop in enumerate(rule.propositions()):
            r_term[i, p] = -2 if not prop.term else index[(prop.variable, prop.term)]
            hedges = prop.hedges[:-1] if not prop.term else prop.hedges
            for q, h in enumerate(hedges):
                r_hedge[i, p, q] = _HEDGE[h]
        for c in rule.consequents:
            out = engine.outputs[outs[c.variable]]
            if not out.is_weighted and block.implication not in defuzz.EXACT_IMPLICATIONS:
                return None
            cons.append((i, outs[c.variable], list(out.terms).index(c.term), c.hedges, block))
    # consequents grouped by rule: cr_start[r]:cr_start[r+1]
    cr_start = np.searchsorted([c[0] for c in cons], np.arange(len(rules) + 1))
    c_hedge = np.full((len(cons), 1, n_hedges), -1, dtype=np.int64)
    for c, (*_, hedges, _b) in enumerate(cons):
        for q, h in enumerate(hedges):
            c_hedge[c, 0, q] = _HEDGE[h]
    r_sparse = np.array(
        [
            r_conn[i] in (K.AND_MIN, K.AND_PROD)
            and r_term[i, 0] >= 0
            and not rule.propositions()[0].hedges
            and not any(c.hedges for c in rule.consequents)
            for i, (rule, _b) in enumerate(rules)
        ],
        dtype=np.bool_,
    )
    # outputs
    n_in = len(engine.inputs)
    n_out = len(engine.outputs)
    tmax = max(len(o.terms) for o in engine.outputs)
    geos = []
    for o in engine.outputs:
        if o.is_weighted:
            if o.aggregation not in (None, "UnboundedSum", "Maximum"):
                return None
            geos.append(None)
        elif o.resolution is not None or not engine.exact_ok(o):
            return None
        else:
            geos.append(engine._geometry[o.name])
    pmax = max([len(g.bp) for g in geos if g is not None] + [2])
    bp = np.zeros((n_out, pmax))
    nbp = np.zeros(n_out, dtype=np.int64)
    la = np.zeros((n_out, pmax - 1, tmax))
    lb = np.zeros((n_out, pmax - 1, tmax))
    act = np.zeros((n_out, pmax - 1, tmax), dtype=np.bool_)
    aidx = np.zeros((n_out, pmax - 1, tmax), dtype=np.int64)
    an = np.zeros((n_out, pmax - 1), dtype=np.int64)
    ts_coef = np.zeros((n_out, tmax, n_in + 1))
    o_impl = np.zeros(n_out, dtype=np.int64)
    o_agg = np.zeros(n_out, dtype=np.int64)
    cmax = 2
    for k, (o, g) in enumerate(zip(engine.outputs, geos)):
        if g is None:
            o_agg[k] = K.AGG_MAX if o.aggregation == "Maximum" else K.AGG_SUM
            for t, term in enumerate(o.terms.values()):
                if isinstance(term, Constant):
                    ts_coef[k, t, n_in] = term.params[0]
                else:
                    p = term.params
                    if len(p) not in (n_in, n_in + 1):
                        return None
                    ts_coef[k, t, :n_in] = p[:n_in]
                    ts_coef[k, t, n_in] = p[n_in] if len(p) > n_in else 0.0
            continue
        n = len(g.bp)
        bp[k, :n] = g.bp
        nbp[k] = n
        t = g.la.shape[1]
        la[k, : n - 1, :t] = g.la
        lb[k, : n - 1, :t] = g.lb
        act[k, : n - 1, :t] = g.act
        aidx[k, : n - 1, :t] = g.aidx
        an[k, : n - 1] = g.an
        o_agg[k] = defuzz.EXACT_AGGREGATIONS[o.aggregation]
        impls = {b.implication for (_, oo, _, _, b) in cons if oo == k}
        o_impl[k] = defuzz.EXACT_IMPLICATIONS[impls.pop()] if impls else K.IMPL_MIN
        pieces = t if o_agg[k] == K.AGG_MAX else sum(1 for c in cons if c[1] == k)
        cmax = max(cmax, g.cmax(pieces, o_agg[k]))
    if not it_vert:
        return None
    vmax = max(len(v[0]) for v in it_vert)
    it_x = np.zeros((len(it_vert), vmax))
    it_y = np.zeros((len(it_vert), vmax))
    for g, (xs, ys, _, _) in enumerate(it_vert):
        it_x[g, : len(xs)] = xs
        it_y[g, : len(ys)] = ys
    args = dict(
        clamp=np.array([v.clamp for v in engine.inputs], dtype=np.bool_),
        in_lo=np.array([v.range[0] for v in engine.inputs]),
        in_hi=np.array([v.range[1] for v in engine.inputs]),
        it_var=np.array(it_var, dtype=np.int64),
        it_x=it_x,
        it_y=it_y,
        it_n=np.array([len(v[0]) for v in it_vert], dtype=np.int64),
        it_left=np.array([float(v[2]) for v in it_vert]),
        it_right=np.array([float(v[3]) for v in it_vert]),
        r_term=r_term,
        r_hedge=r_hedge,
        r_conn=r_conn,
        r_weight=r_weight,
        r_sparse=r_sparse,
        cr_start=np.asarray(cr_start, dtype=np.int64),
        c_out=np.array([c[1] for c in cons], dtype=np.int64),
        c_term=np.array([c[2] for c in cons], dtype=np.int64),
        c_hedge=c_hedge,
        o_kind=np.array([1 if o.is_weighted else 0 for o in engine.outputs], dtype=np.int64),
        o_impl=o_impl,
        o_agg=o_agg,
        o_method=np.array(
            [defuzz.METHOD_CODES[o.defuzzifier] for o in engine.outputs], dtype=np.int64
        ),
        o_nterms=np.array([len(o.terms) for o in engine.outputs], dtype=np.int64),
        bp=bp,
        nbp=nbp,
        la=la,
        lb=lb,
        act=act,
        aidx=aidx,
        an=an,
        ts_coef=ts_coef,
        # lock_previous comes before the default (fuzzylite's order): left to the engine
        defaults=np.array([np.nan if o.lock_previous else o.default for o in engine.outputs]),
    )
    args.update(_grid(engine, rules, r_conn, args["o_kind"], o_agg, o_impl, args["o_method"]))
    if not grid:
        args["g_on"][0] = 0
    return Plan(args, n_out, cmax)
