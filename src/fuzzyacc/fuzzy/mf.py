"""Membership functions under MATLAB's names and parameter conventions.

``trimf([a, b, c])``, ``trapmf([a, b, c, d])``, ``gaussmf([sigma, c])``,
``gauss2mf([sig1, c1, sig2, c2])``, ``gbellmf([a, b, c])`` (width, slope, centre),
``sigmf([a, c])`` (slope, inflection), ``dsigmf([a1, c1, a2, c2])``,
``psigmf([a1, c1, a2, c2])``, ``zmf([a, b])``, ``smf([a, b])``, ``pimf([a, b, c, d])``,
as in the Fuzzy Logic Toolbox. Each returns a :class:`~fuzzyacc.fuzzy.terms.Term`.
"""

from __future__ import annotations

from .errors import FuzzyError
from .terms import (
    Bell,
    Constant,
    Gaussian,
    GaussianProduct,
    Linear,
    PiShape,
    Sigmoid,
    SigmoidDifference,
    SigmoidProduct,
    SShape,
    Term,
    Trapezoid,
    Triangle,
    ZShape,
)


def _n(params, n: int, name: str) -> list[float]:
    params = [float(p) for p in params]
    if len(params) != n:
        raise FuzzyError(f"{name} takes {n} parameters, got {len(params)}: {params}")
    return params


def trimf(p) -> Term:
    return Triangle(*_n(p, 3, "trimf"))


def trapmf(p) -> Term:
    return Trapezoid(*_n(p, 4, "trapmf"))


def gaussmf(p) -> Term:
    sigma, c = _n(p, 2, "gaussmf")
    return Gaussian(c, sigma)


def gauss2mf(p) -> Term:
    s1, c1, s2, c2 = _n(p, 4, "gauss2mf")
    return GaussianProduct(c1, s1, c2, s2)


def gbellmf(p) -> Term:
    a, b, c = _n(p, 3, "gbellmf")
    return Bell(c, a, b)


def sigmf(p) -> Term:
    a, c = _n(p, 2, "sigmf")
    return Sigmoid(c, a)


def dsigmf(p) -> Term:
    a1, c1, a2, c2 = _n(p, 4, "dsigmf")
    return SigmoidDifference(c1, a1, a2, c2)


def psigmf(p) -> Term:
    a1, c1, a2, c2 = _n(p, 4, "psigmf")
    return SigmoidProduct(c1, a1, a2, c2)


def zmf(p) -> Term:
    return ZShape(*_n(p, 2, "zmf"))


def smf(p) -> Term:
    return SShape(*_n(p, 2, "smf"))


def pimf(p) -> Term:
    return PiShape(*_n(p, 4, "pimf"))


def constant(p) -> Term:
    return Constant(*_n(p, 1, "constant"))


def linear(p) -> Term:
    return Linear([float(v) for v in p])


#: MATLAB name -> constructor.
MATLAB = {
    f.__name__: f
    for f in (
        trimf,
        trapmf,
        gaussmf,
        gauss2mf,
        gbellmf,
        sigmf,
        dsigmf,
        psigmf,
        zmf,
        smf,
        pimf,
        constant,
        linear,
    )
}


def to_matlab(term: Term) -> tuple[str, list[float]]:
    """MATLAB name and parameters of a term (inverse of the constructors above)."""
    p = list(term.params)
    if term.height != 1.0:
        raise FuzzyError(f"{term!r}: MATLAB membership functions have no height")
    table = {
        Triangle: ("trimf", p),
        Trapezoid: ("trapmf", p),
        Gaussian: ("gaussmf", [p[1], p[0]]) if len(p) == 2 else None,
        GaussianProduct: ("gauss2mf", [p[1], p[0], p[3], p[2]]) if len(p) == 4 else None,
        Bell: ("gbellmf", [p[1], p[2], p[0]]) if len(p) == 3 else None,
        Sigmoid: ("sigmf", [p[1], p[0]]) if len(p) == 2 else None,
        SigmoidDifference: ("dsigmf", [p[1], p[0], p[2], p[3]]) if len(p) == 4 else None,
        SigmoidProduct: ("psigmf", [p[1], p[0], p[2], p[3]]) if len(p) == 4 else None,
        ZShape: ("zmf", p),
        SShape: ("smf", p),
        PiShape: ("pimf", p),
        Constant: ("constant", p),
        Linear: ("linear", p),
    }
    entry = table.get(type(term))
    if entry is None:
        raise FuzzyError(f"{term!r} has no MATLAB equivalent")
    return entry
