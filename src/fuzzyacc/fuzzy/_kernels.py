"""Compiled kernels: exact defuzzification of piecewise-linear sets and the fast path.

Exact method. The output universe is cut at every vertex of every output term, so that on
each interval every term is one straight line ``a·x + b``. An activated term is then
``min(h, a·x + b)`` (minimum implication) or ``h·(a·x + b)`` (product implication), and the
aggregated set (maximum or sum) is piecewise linear with kinks only where a clipped line
meets its level or where two pieces cross. All those points are found in closed form, so
the aggregated set is known exactly as a polyline, and its centroid, bisector and maxima
follow from formulas on straight segments: no sampling of the universe.

Grid path. When every input and output is a strong partition of unit triangles (the
paper's engines), only the rules of the input's cell fire and each output interval holds
one falling and one rising term, whose clipped maximum has its vertices in closed form
(:func:`_cell`): the same centroid for a fraction of the work (:func:`_grid_rows`).
"""

from __future__ import annotations

import math
import types

import numba as nb
import numpy as np

from .._numeric import inline, jit, kernel, prange_only

# codes shared with engine.py
CENTROID, BISECTOR, MOM, SOM, LOM, WAVG, WSUM = range(7)
IMPL_MIN, IMPL_PROD = 0, 1
AGG_MAX, AGG_SUM = 0, 1
AND_MIN, AND_PROD, OR_MAX, OR_PROBOR = range(4)
H_NOT, H_VERY, H_SOMEWHAT, H_EXTREMELY, H_SELDOM, H_ANY = range(6)


@inline
def _insertion_sort(v, n):
    for i in range(1, n):
        key = v[i]
        j = i - 1
        while j >= 0 and v[j] > key:
            v[j + 1] = v[j]
            j -= 1
        v[j + 1] = key


@inline
def _add_root(cand, nc, a1, b1, a2, b2, lo, hi):
    """Append the crossing of lines (a1, b1) and (a2, b2) if it lies inside (lo, hi)."""
    da = a1 - a2
    if da != 0.0:
        x = (b2 - b1) / da
        if lo < x < hi:
            cand[nc] = x
            nc += 1
    return nc


@inline
def _piece(x, h, a, b, impl):
    y = a * x + b
    if impl == IMPL_MIN:
        return min(h, y)
    return h * y


@inline
def envelope(lev, trm, o, m, bp, nbp, la, lb, act, aidx, an, impl, agg, cand, ph, pa, pb, ex, ef):
    """Write the aggregated set of ``m`` activated pieces as a polyline into ``ex, ef``.

    ``lev[o, i]`` is the activation degree of piece i and ``trm[o, i]`` its term; with
    maximum aggregation the pieces are the terms themselves (``lev[o, t]`` for term t) and
    only the terms active on an interval (``aidx[o, j, :an[o, j]]``) are visited. The
    geometry arrays carry the output index ``o`` first; indexing them in place (no
    per-sample views) keeps reference counting out of the inner loop. Returns the number of
    points; consecutive points are joined by straight segments (zero width at a
    vertical edge).
    """
    n = 0
    for j in range(nbp - 1):
        lo = bp[o, j]
        hi = bp[o, j + 1]
        k = 0
        if agg == AGG_MAX:
            for q in range(an[o, j]):
                t = aidx[o, j, q]
                if lev[o, t] > 0.0:
                    ph[k] = lev[o, t]
                    pa[k] = la[o, j, t]
                    pb[k] = lb[o, j, t]
                    k += 1
        else:
            for i in range(m):
                t = trm[o, i]
                if lev[o, i] > 0.0 and act[o, j, t]:
                    ph[k] = lev[o, i]
                    pa[k] = la[o, j, t]
                    pb[k] = lb[o, j, t]
                    k += 1
        if k == 0:
            ex[n] = lo
            ef[n] = 0.0
            ex[n + 1] = hi
            ef[n + 1] = 0.0
            n += 2
            continue
        cand[0] = lo
        cand[1] = hi
        nc = 2
        for i in range(k):
            if impl == IMPL_MIN:
                nc = _add_root(cand, nc, pa[i], pb[i], 0.0, ph[i], lo, hi)
        if agg == AGG_MAX:
            for i in range(k):
                if impl == IMPL_MIN:
                    ai1, bi1, ai2, bi2 = pa[i], pb[i], 0.0, ph[i]
                else:
                    ai1, bi1, ai2, bi2 = ph[i] * pa[i], ph[i] * pb[i], ph[i] * pa[i], ph[i] * pb[i]
                for q in range(i + 1, k):
                    if impl == IMPL_MIN:
                        aq1, bq1, aq2, bq2 = pa[q], pb[q], 0.0, ph[q]
                    else:
                        aq1, bq1 = ph[q] * pa[q], ph[q] * pb[q]
                        aq2, bq2 = aq1, bq1
                    nc = _add_root(cand, nc, ai1, bi1, aq1, bq1, lo, hi)
                    if impl == IMPL_MIN:
                        nc = _add_root(cand, nc, ai1, bi1, aq2, bq2, lo, hi)
                        nc = _add_root(cand, nc, ai2, bi2, aq1, bq1, lo, hi)
        _insertion_sort(cand, nc)
        for c in range(nc):
            x = cand[c]
            if c > 0 and x == cand[c - 1]:
                continue
            f = 0.0
            for i in range(k):
                g = _piece(x, ph[i], pa[i], pb[i], impl)
                if agg == AGG_MAX:
                    if g > f:
                        f = g
                else:
                    f += g
            ex[n] = x
            ef[n] = f
            n += 1
    return n


@inline
def polyline_defuzzify(ex, ef, n, method):
    """Centroid, bisector or mean/smallest/largest of maximum of a polyline, exactly."""
    if method == CENTROID or method == BISECTOR:
        area = 0.0
        moment = 0.0
        for i in range(n - 1):
            dx = ex[i + 1] - ex[i]
            area += 0.5 * dx * (ef[i] + ef[i + 1])
            moment += dx * (ef[i] * (2 * ex[i] + ex[i + 1]) + ef[i + 1] * (ex[i] + 2 * ex[i + 1]))
        if not area > 0.0:
            return np.nan
        if method == CENTROID:
            return moment / 6.0 / area
        need = 0.5 * area
        for i in range(n - 1):
            dx = ex[i + 1] - ex[i]
            seg = 0.5 * dx * (ef[i] + ef[i + 1])
            if seg >= need and seg > 0.0:
                f0 = ef[i]
                s = (ef[i + 1] - f0) / dx
                if abs(s) * need < 1e-14 * max(f0 * f0, 1e-300):
                    u = need / f0
                else:
                    u = (-f0 + math.sqrt(max(f0 * f0 + 2.0 * s * need, 0.0))) / s
                return ex[i] + min(max(u, 0.0), dx)
            need -= seg
        return ex[n - 1]
    fmax = 0.0
    for i in range(n):
        if ef[i] > fmax:
            fmax = ef[i]
    if not fmax > 0.0:
        return np.nan
    tol = fmax * 1e-12
    first = np.nan
    last = np.nan
    for i in range(n):
        if ef[i] >= fmax - tol:
            if first != first:
                first = ex[i]
            last = ex[i]
    if method == SOM:
        return first
    if method == LOM:
        return last
    length = 0.0
    acc = 0.0
    for i in range(n - 1):
        if ef[i] >= fmax - tol and ef[i + 1] >= fmax - tol:
            dx = ex[i + 1] - ex[i]
            length += dx
            acc += dx * 0.5 * (ex[i] + ex[i + 1])
    if length > 0.0:
        return acc / length
    cnt = 0
    acc = 0.0
    prev = np.nan
    for i in range(n):
        if ef[i] >= fmax - tol and ex[i] != prev:
            acc += ex[i]
            cnt += 1
            prev = ex[i]
    return acc / cnt


def _pl_defuzzify_batch(levels, trm, bp, la, lb, act, aidx, an, impl, agg, method, cmax):
    """Exact defuzzification of a batch: ``levels`` (B, M) activation degrees.

    The geometry arrays carry a leading axis of length 1, as :func:`envelope` wants.
    """
    nb_ = levels.shape[0]
    m = levels.shape[1]
    out = np.empty(nb_)
    nbp = bp.shape[1]
    cand = np.empty(cmax)
    ph = np.empty(m)
    pa = np.empty(m)
    pb = np.empty(m)
    ex = np.empty(cmax * (nbp - 1))
    ef = np.empty(cmax * (nbp - 1))
    lev = np.empty((1, m))
    for b in range(nb_):
        lev[0, :] = levels[b]
        n = envelope(
            lev, trm, 0, m, bp, nbp, la, lb, act, aidx, an, impl, agg, cand, ph, pa, pb, ex, ef
        )
        out[b] = polyline_defuzzify(ex, ef, n, method)
    return out


pl_defuzzify_batch = kernel(_pl_defuzzify_batch)


@inline
def pl_membership(x, xs, ys, g, n, left, right):
    """Value at ``x`` of the piecewise-linear term in row ``g`` of ``xs, ys``.

    The upper value at a vertical edge.
    """
    if x < xs[g, 0]:
        return left
    if x > xs[g, n - 1]:
        return right
    best = 0.0
    if n == 1:
        return ys[g, 0]
    for k in range(n - 1):
        x0 = xs[g, k]
        x1 = xs[g, k + 1]
        if x0 <= x <= x1:
            if x1 > x0:
                v = ys[g, k] + (ys[g, k + 1] - ys[g, k]) * (x - x0) / (x1 - x0)
            else:
                v = max(ys[g, k], ys[g, k + 1])
            if v > best:
                best = v
    return best


@inline
def apply_hedge(y, code):
    if code == H_NOT:
        return 1.0 - y
    if code == H_VERY:
        return y * y
    if code == H_SOMEWHAT:
        return math.sqrt(y)
    if code == H_EXTREMELY:
        return 2 * y * y if y <= 0.5 else 1 - 2 * (1 - y) * (1 - y)
    if code == H_SELDOM:
        return math.sqrt(0.5 * y) if y <= 0.5 else 1 - math.sqrt(0.5 * (1 - y))
    if code == H_ANY:
        return 1.0
    return y


@inline
def _hedged(y, hedges, r, p):
    if hedges[r, p, 0] < 0:  # hedges are packed from the front: none here
        return y
    for q in range(hedges.shape[2] - 1, -1, -1):
        c = hedges[r, p, q]
        if c >= 0:
            y = apply_hedge(y, c)
    return y


@inline
def _segment(u0, f0, u1, f1):
    """Twice the area and six times the first moment of the straight segment
    (u0, f0)-(u1, f1): scaled so that no division is left in the sums."""
    du = u1 - u0
    return du * (f0 + f1), du * (f0 * (2.0 * u0 + u1) + f1 * (u0 + 2.0 * u1))


@inline
def _cell(h0, h1):
    """Twice the area and six times the first moment about u = 1/2, over u in [0, 1],
    of max(min(h0, 1 - u), min(h1, u)): the aggregate between two neighbouring peaks of a
    strong triangular partition, the left term falling, the right one rising, clipped at
    their levels. The polyline's vertices are known in closed form (docs/fuzzy.md, the
    grid path); the moment is taken about the middle so that mirrored cells cancel
    exactly."""
    mirror = h1 > h0
    if mirror:  # solve for the higher level on the left, then reflect u -> 1 - u
        h0, h1 = h1, h0
    # s = u - 1/2 along the cell
    area, moment = _segment(-0.5, h0, 0.5 - h0, h0)  # the left term's plateau
    if h1 <= 0.5:  # falls to the right one's plateau
        knot = 0.5 - h1
        a, m = _segment(0.5 - h0, h0, knot, h1)
    else:  # falls to where the two lines cross, then rises to the right one's plateau
        knot = h1 - 0.5
        a, m = _segment(0.5 - h0, h0, 0.0, 0.5)
        area += a
        moment += m
        a, m = _segment(0.0, 0.5, knot, h1)
    area += a
    moment += m
    a, m = _segment(knot, h1, 0.5, h1)
    area += a
    moment += m
    return area, -moment if mirror else moment


@inline
def _grid_rows(x, lo, hi, clamp, in_lo, in_hi, g_peaks, g_n, g_stride, g_start, g_rules,
               q_peaks, q_n, q_pos, r_conn, r_weight, cr_start, c_out, c_term, defaults, out,
               todo):  # fmt: skip
    """The grid path for rows ``lo:hi``: every input a strong triangular partition, the
    rules (any number per cell) a complete or partial grid over them, every output a
    strong triangular partition with min implication, max aggregation and centroid. At
    most two terms per input are active, so only the 2^n rules of the input cell fire,
    and each output's aggregate is integrated interval by interval in closed form
    (:func:`_cell`). A row with an input outside its partition, or not finite, is left
    to the general path: ``todo[b - lo]`` True; returns how many. One call per chunk,
    not per row: every array passed through a call costs its reference counting."""
    n_in = x.shape[1]
    n_out = q_n.shape[0]
    gk = np.empty(n_in, dtype=np.int64)
    gmu = np.empty(n_in)
    lev = np.empty((n_out, q_pos.shape[1]))
    left = 0
    for b in range(lo, hi):
        inside = True
        for v in range(n_in):
            xi = x[b, v]
            if clamp[v]:
                xi = min(max(xi, in_lo[v]), in_hi[v])
            n = g_n[v]
            if not (math.isfinite(x[b, v]) and g_peaks[v, 0] <= xi <= g_peaks[v, n - 1]):
                inside = False
                break
            k = 0
            while k < n - 2 and xi > g_peaks[v, k + 1]:
                k += 1
            p = g_peaks[v, k]
            gk[v] = k
            gmu[v] = (xi - p) / (g_peaks[v, k + 1] - p)  # membership of the upper term
        todo[b - lo] = not inside
        if not inside:
            left += 1
            continue
        for o in range(n_out):
            for t in range(q_n[o]):
                lev[o, t] = 0.0
        for corner in range(1 << n_in):
            idx = 0
            d_min = 1.0
            d_prod = 1.0
            for v in range(n_in):
                upper = (corner >> v) & 1
                idx += (gk[v] + upper) * g_stride[v]
                y = gmu[v] if upper else 1.0 - gmu[v]
                d_min = min(d_min, y)
                d_prod *= y
            if d_min <= 0.0:  # a term at zero: no rule of this cell fires
                continue
            for q in range(g_start[idx], g_start[idx + 1]):
                r = g_rules[q]
                d = r_weight[r] * (d_min if r_conn[r] == AND_MIN else d_prod)
                for c in range(cr_start[r], cr_start[r + 1]):
                    o = c_out[c]
                    t = q_pos[o, c_term[c]]
                    if d > lev[o, t]:
                        lev[o, t] = d
        for o in range(n_out):
            # centroid = (sum w mid a + sum w^2 m) / sum w a with a, m a cell's area and
            # moment; _cell gives 2 a and 6 m, whence the 1/3
            area = 0.0
            about_mids = 0.0
            within = 0.0
            for t in range(q_n[o] - 1):
                h0 = lev[o, t]
                h1 = lev[o, t + 1]
                if h0 == 0.0 and h1 == 0.0:
                    continue
                p0 = q_peaks[o, t]
                p1 = q_peaks[o, t + 1]
                w = p1 - p0
                a, m = _cell(h0, h1)
                area += w * a
                about_mids += w * (0.5 * (p0 + p1)) * a
                within += w * w * m
            out[b, o] = (about_mids + within / 3.0) / area if area > 0.0 else defaults[o]
    return left


# -- the plan's arrays packed into three buffers (floats, integers, flags) ---------------
# Passing 41 arrays from Python costs about 0.1 µs each in unboxing; three buffers and
# their layout cost a tenth of that, and the views are rebuilt here. The order and kind
# of each array are those of :data:`._plan.FIELDS` (a test checks the round trip).
@inline
def _view1(buf, meta, k):
    o = meta[k, 0]
    return buf[o : o + meta[k, 1]]


@inline
def _view2(buf, meta, k):
    o = meta[k, 0]
    return buf[o : o + meta[k, 1] * meta[k, 2]].reshape((meta[k, 1], meta[k, 2]))


@inline
def _view3(buf, meta, k):
    o = meta[k, 0]
    n = meta[k, 1] * meta[k, 2] * meta[k, 3]
    return buf[o : o + n].reshape((meta[k, 1], meta[k, 2], meta[k, 3]))


@inline
def unpack(fb, ib, bb, meta):
    """The plan's arrays, in the order of :data:`._plan.FIELDS`, as views of
    the packed buffers."""
    return (
        _view1(bb, meta, 0),
        _view1(fb, meta, 1),
        _view1(fb, meta, 2),
        _view1(ib, meta, 3),
        _view2(fb, meta, 4),
        _view2(fb, meta, 5),
        _view1(ib, meta, 6),
        _view1(fb, meta, 7),
        _view1(fb, meta, 8),
        _view2(ib, meta, 9),
        _view3(ib, meta, 10),
        _view1(ib, meta, 11),
        _view1(fb, meta, 12),
        _view1(bb, meta, 13),
        _view1(ib, meta, 14),
        _view1(ib, meta, 15),
        _view1(ib, meta, 16),
        _view3(ib, meta, 17),
        _view1(ib, meta, 18),
        _view1(ib, meta, 19),
        _view1(ib, meta, 20),
        _view1(ib, meta, 21),
        _view1(ib, meta, 22),
        _view2(fb, meta, 23),
        _view1(ib, meta, 24),
        _view3(fb, meta, 25),
        _view3(fb, meta, 26),
        _view3(bb, meta, 27),
        _view3(ib, meta, 28),
        _view2(ib, meta, 29),
        _view3(fb, meta, 30),
        _view1(fb, meta, 31),
        _view1(ib, meta, 32),
        _view2(fb, meta, 33),
        _view1(ib, meta, 34),
        _view1(ib, meta, 35),
        _view1(ib, meta, 36),
        _view1(ib, meta, 37),
        _view2(fb, meta, 38),
        _view1(ib, meta, 39),
        _view2(ib, meta, 40),
    )


@inline
def unpack_grid(fb, ib, bb, meta):
    """The fields the grid path reads (a few of :func:`unpack`'s): views cost a little
    each, the grid path should not pay for the general one's."""
    return (
        _view1(bb, meta, 0),
        _view1(fb, meta, 1),
        _view1(fb, meta, 2),
        _view1(ib, meta, 11),
        _view1(fb, meta, 12),
        _view1(ib, meta, 14),
        _view1(ib, meta, 15),
        _view1(ib, meta, 16),
        _view1(fb, meta, 31),
        _view1(ib, meta, 32),
        _view2(fb, meta, 33),
        _view1(ib, meta, 34),
        _view1(ib, meta, 35),
        _view1(ib, meta, 36),
        _view1(ib, meta, 37),
        _view2(fb, meta, 38),
        _view1(ib, meta, 39),
        _view2(ib, meta, 40),
    )


@inline
def _general_rows(x, lo, hi, todo, fb, ib, bb, meta, cmax, out):
    """The general path for the rows ``lo:hi`` marked in ``todo``; returns how many of
    them have a non-finite input."""
    (
        clamp,
        in_lo,
        in_hi,
        it_var,
        it_x,
        it_y,
        it_n,
        it_left,
        it_right,
        r_term,
        r_hedge,
        r_conn,
        r_weight,
        r_sparse,
        cr_start,
        c_out,
        c_term,
        c_hedge,
        o_kind,
        o_impl,
        o_agg,
        o_method,
        o_nterms,
        bp,
        nbp,
        la,
        lb,
        act,
        aidx,
        an,
        ts_coef,
        defaults,
        _g_on,
        _g_peaks,
        _g_n,
        _g_stride,
        _g_start,
        _g_rules,
        _q_peaks,
        _q_n,
        _q_pos,
    ) = unpack(fb, ib, bb, meta)
    n_in = x.shape[1]
    n_it = it_var.shape[0]
    n_rules = r_term.shape[0]
    n_props = r_term.shape[1]
    n_cons = c_out.shape[0]
    n_out = o_kind.shape[0]
    tmax = la.shape[2]
    bad = 0
    xv = np.empty(n_in)
    mu = np.empty(n_it)
    fired = np.empty(n_rules, dtype=np.int64)
    fdeg = np.empty(n_rules)
    lev = np.empty((n_out, n_cons + tmax))
    trm = np.empty((n_out, n_cons + tmax), dtype=np.int64)
    cnt = np.empty(n_out, dtype=np.int64)
    cand = np.empty(cmax)
    ph = np.empty(n_cons + tmax)
    pa = np.empty(n_cons + tmax)
    pb = np.empty(n_cons + tmax)
    ex = np.empty(cmax * bp.shape[1])
    ef = np.empty(cmax * bp.shape[1])
    for b in range(lo, hi):
        if not todo[b - lo]:
            continue
        finite = True
        for v in range(n_in):
            xi = x[b, v]
            finite = finite and math.isfinite(xi)
            if clamp[v]:
                xi = min(max(xi, in_lo[v]), in_hi[v])
            xv[v] = xi
        for g in range(n_it):
            mu[g] = pl_membership(xv[it_var[g]], it_x, it_y, g, it_n[g], it_left[g], it_right[g])
        nf = 0
        for r in range(n_rules):
            sparse = r_sparse[r]
            if sparse and mu[r_term[r, 0]] == 0.0:
                continue
            conn = r_conn[r]
            d = -1.0
            for p in range(n_props):
                g = r_term[r, p]
                if g == -1:
                    continue
                y = 1.0 if g == -2 else mu[g]
                y = _hedged(y, r_hedge, r, p)
                if d < 0.0:
                    d = y
                elif conn == AND_MIN:
                    d = min(d, y)
                elif conn == AND_PROD:
                    d = d * y
                elif conn == OR_MAX:
                    d = max(d, y)
                else:
                    d = d + y - d * y
                if d == 0.0 and sparse:
                    break
            if sparse and d == 0.0:
                continue
            fired[nf] = r
            fdeg[nf] = r_weight[r] * d
            nf += 1
        for o in range(n_out):
            cnt[o] = o_nterms[o] if (o_kind[o] == 1 or o_agg[o] == AGG_MAX) else 0
            for t in range(o_nterms[o]):
                lev[o, t] = 0.0
                trm[o, t] = t
        for i in range(nf):
            r = fired[i]
            for c in range(cr_start[r], cr_start[r + 1]):
                o = c_out[c]
                t = c_term[c]
                y = _hedged(fdeg[i], c_hedge, c, 0)
                if o_agg[o] == AGG_MAX:
                    if y > lev[o, t]:
                        lev[o, t] = y
                elif o_kind[o] == 1:
                    lev[o, t] += y
                else:
                    lev[o, cnt[o]] = y
                    trm[o, cnt[o]] = t
                    cnt[o] += 1
        for o in range(n_out):
            if o_kind[o] == 0:
                n = envelope(
                    lev,
                    trm,
                    o,
                    cnt[o],
                    bp,
                    nbp[o],
                    la,
                    lb,
                    act,
                    aidx,
                    an,
                    o_impl[o],
                    o_agg[o],
                    cand,
                    ph,
                    pa,
                    pb,
                    ex,
                    ef,
                )
                out[b, o] = polyline_defuzzify(ex, ef, n, o_method[o])
                continue
            num = 0.0
            den = 0.0
            for t in range(o_nterms[o]):
                z = ts_coef[o, t, n_in]
                for v in range(n_in):
                    z += ts_coef[o, t, v] * xv[v]
                num += lev[o, t] * z
                den += lev[o, t]
            out[b, o] = num / den if o_method[o] == WAVG else num
        for o in range(n_out):
            if out[b, o] != out[b, o]:  # NaN: no rule fired
                out[b, o] = defaults[o]
        if not finite:
            bad += 1

    return bad


def _fast_eval(x, fb, ib, bb, meta, cmax, nchunks, out):
    """Whole-engine evaluation for flat rule bases with piecewise-linear inputs.

    Outputs no rule fired for take ``defaults`` (NaN for none). Returns the number of rows
    with a NaN or infinite input (their outputs are meaningless; the caller raises).

    Sparse rules (AND rules whose first proposition has no hedge, and whose consequents
    have none) are skipped as soon as a factor is zero: they cannot contribute. All other
    rules contribute whatever their degree, as in fuzzylite.

    Engines on strong triangular partitions take the grid path (:func:`_grid_rows`,
    ``g_on``): the same result in a fraction of the work.
    """
    (clamp, in_lo, in_hi, r_conn, r_weight, cr_start, c_out, c_term, defaults, g_on, g_peaks,
     g_n, g_stride, g_start, g_rules, q_peaks, q_n,
     q_pos) = unpack_grid(fb, ib, bb, meta)  # fmt: skip
    nb_ = x.shape[0]
    chunk = (nb_ + nchunks - 1) // nchunks
    bad = 0
    for ch in nb.prange(nchunks):
        lo = ch * chunk
        hi = min(nb_, (ch + 1) * chunk)
        todo = np.ones(max(hi - lo, 0), dtype=np.bool_)
        left = max(hi - lo, 0)
        if g_on[0] == 1:
            left = _grid_rows(x, lo, hi, clamp, in_lo, in_hi, g_peaks, g_n, g_stride, g_start,
                              g_rules, q_peaks, q_n, q_pos, r_conn, r_weight, cr_start, c_out,
                              c_term, defaults, out, todo)  # fmt: skip
        nbad = _general_rows(x, lo, hi, todo, fb, ib, bb, meta, cmax, out) if left > 0 else 0
        bad += nbad
    return bad


def _renamed(func, name):
    """A copy of ``func`` under another name, so numba caches the two builds apart."""
    clone = types.FunctionType(func.__code__, func.__globals__, name, func.__defaults__)
    clone.__qualname__ = name
    return clone


# with numba's runtime even when called from a kernel built without (the closed loop's):
# it allocates its work arrays; a flag left unset would be inherited from the caller
fast_eval_serial = jit(_nrt=True)(_fast_eval)
fast_eval_parallel = jit(parallel=prange_only())(_renamed(_fast_eval, "_fast_eval_parallel"))
