"""Membership functions against their closed forms (MATLAB's and fuzzylite's definitions)."""

import math

import numpy as np
import pytest

from fuzzyacc.fuzzy import FuzzyError, mf
from fuzzyacc.fuzzy import terms as T
from fuzzyacc.fuzzy._kernels import pl_membership

X = np.linspace(-4, 4, 2001)


def test_trimf_closed_form():
    a, b, c = -1.0, 0.5, 2.0
    want = np.maximum(np.minimum((X - a) / (b - a), (c - X) / (c - b)), 0)
    np.testing.assert_allclose(mf.trimf([a, b, c])(X), want, atol=1e-15)


def test_trapmf_closed_form():
    a, b, c, d = -2.0, -1.0, 1.0, 3.0
    want = np.maximum(np.minimum(np.minimum((X - a) / (b - a), 1), (d - X) / (d - c)), 0)
    np.testing.assert_allclose(mf.trapmf([a, b, c, d])(X), want, atol=1e-15)


def test_gaussmf_matlab_order_sigma_then_centre():
    sigma, c = 0.7, 1.2
    np.testing.assert_allclose(mf.gaussmf([sigma, c])(X), np.exp(-((X - c) ** 2) / (2 * sigma**2)))


def test_gauss2mf_flat_between_centres():
    s1, c1, s2, c2 = 0.5, -1.0, 0.8, 1.0
    y = mf.gauss2mf([s1, c1, s2, c2])(X)
    want = np.where(X < c1, np.exp(-((X - c1) ** 2) / (2 * s1**2)), 1.0) * np.where(
        X > c2, np.exp(-((X - c2) ** 2) / (2 * s2**2)), 1.0
    )
    np.testing.assert_allclose(y, want)
    assert np.all(y[(X >= c1) & (X <= c2)] == 1.0)


def test_gbellmf_matlab_order_width_slope_centre():
    a, b, c = 1.5, 2.0, 0.3
    np.testing.assert_allclose(mf.gbellmf([a, b, c])(X), 1 / (1 + np.abs((X - c) / a) ** (2 * b)))
    assert mf.gbellmf([a, b, c])(np.array([c + a]))[0] == pytest.approx(0.5)


def test_sigmf_dsigmf_psigmf():
    sig = lambda a, c: 1 / (1 + np.exp(-a * (X - c)))  # noqa: E731
    np.testing.assert_allclose(mf.sigmf([2.0, 0.5])(X), sig(2.0, 0.5))
    np.testing.assert_allclose(mf.dsigmf([5, -1, 5, 1])(X), np.abs(sig(5, -1) - sig(5, 1)))
    np.testing.assert_allclose(mf.psigmf([5, -1, -5, 1])(X), sig(5, -1) * sig(-5, 1))


def test_smf_zmf_pimf():
    a, b = -1.0, 2.0
    m = (a + b) / 2
    s = np.select(
        [X <= a, X <= m, X <= b],
        [0, 2 * ((X - a) / (b - a)) ** 2, 1 - 2 * ((X - b) / (b - a)) ** 2],
        1.0,
    )
    np.testing.assert_allclose(mf.smf([a, b])(X), s, atol=1e-15)
    np.testing.assert_allclose(mf.zmf([a, b])(X), 1 - s, atol=1e-15)
    np.testing.assert_allclose(mf.pimf([-3, -1, 1, 3])(X), mf.smf([-3, -1])(X) * mf.zmf([1, 3])(X))
    assert mf.smf([a, b])(np.array([m]))[0] == pytest.approx(0.5)


@pytest.mark.parametrize(
    ("term", "x", "want"),
    [
        (T.Spike(0, 1), 0.1, math.exp(-1.0)),
        (T.Cosine(0, 2), 0.5, 0.5),
        (T.Concave(0, 1), 0, 0.5),
        (T.Concave(0, 1), 1, 1.0),
        (T.Arc(0, 1), 1, 1.0),
        (T.SemiEllipse(-1, 1), 0, 1.0),
        (T.Ramp(0, 2), 1, 0.5),
        (T.Ramp(2, 0), 0.5, 0.75),
        (T.Rectangle(0, 1), 1, 1.0),
        (T.Binary(0, math.inf), 0, 1.0),
        (T.Binary(0, -math.inf), 0.1, 0.0),
        (T.Triangle(0, 1, 2, height=0.5), 1, 0.5),
        (T.Discrete([0, 0, 1, 1, 2, 0]), 1.5, 0.5),
    ],
)
def test_point_values(term, x, want):
    assert term(np.array([x]))[0] == pytest.approx(want)


def test_nan_propagates_and_shape_kept():
    y = mf.trimf([0, 1, 2])(np.array([[np.nan, 1.0]]))
    assert y.shape == (1, 2) and np.isnan(y[0, 0]) and y[0, 1] == 1


PL_TERMS = [
    T.Triangle(-1, 0, 2),
    T.Triangle(0, 0, 1),
    T.Triangle(-1, 1, 1),
    T.Trapezoid(-2, -1, 1, 3),
    T.Trapezoid(0, 0, 1, 1),
    T.Rectangle(-1, 1),
    T.Ramp(-1, 2),
    T.Ramp(2, -1),
    T.Binary(0.5, math.inf),
    T.Binary(0.5, -math.inf),
    T.Discrete([-1, 0.2, 0, 1, 2, 0.3]),
    T.Triangle(-math.inf, 0, 1),
    T.Trapezoid(-1, 0, 1, math.inf),
    T.Triangle(0, 1, 2, height=0.4),
]


@pytest.mark.parametrize("term", PL_TERMS, ids=repr)
def test_vertices_reproduce_membership_everywhere_including_corners(term):
    xs, ys, left, right = term.vertices()
    probe = np.concatenate([X, xs, [-1e9, 1e9]])
    fast = np.array([pl_membership(v, xs[None], ys[None], 0, len(xs), left, right) for v in probe])
    np.testing.assert_allclose(fast, term(probe), atol=1e-15)


@pytest.mark.parametrize(
    "term",
    [
        mf.gaussmf([0.4, 0]),
        mf.gbellmf([1, 2, 0]),
        mf.sigmf([3, 0]),
        mf.smf([-1, 2]),
        T.Spike(0, 3),
        T.Cosine(0, 2),
        mf.pimf([-3, -1, 1, 3]),
        T.Triangle(-1, 0, 2),
    ],
    ids=repr,
)
def test_lipschitz_bound_holds(term):
    x = np.linspace(-5, 5, 400001)
    slope = np.abs(np.diff(term(x))) / np.diff(x)
    assert slope.max() <= term.lipschitz() * (1 + 1e-9)
    assert slope.max() >= 0.4 * term.lipschitz()  # and is not vacuous


@pytest.mark.parametrize(
    "bad",
    [
        lambda: T.Triangle(1, 0, 2),
        lambda: T.Trapezoid(0, 2, 1, 3),
        lambda: T.Gaussian(0, 0),
        lambda: T.Triangle(0, math.nan, 1),
        lambda: mf.trimf([0, 1]),
        lambda: T.Discrete([1, 0, 0, 1]),
        lambda: T.make_term("Nope", [1, 2]),
    ],
)
def test_bad_parameters_are_refused(bad):
    with pytest.raises(FuzzyError):
        bad()


def test_make_term_reads_trailing_height():
    t = T.make_term("Triangle", [0, 1, 2, 0.5])
    assert t.height == 0.5 and t.params == (0.0, 1.0, 2.0)


def test_matlab_round_trip():
    for name, params in [
        ("trimf", [0, 1, 2]),
        ("gaussmf", [0.5, 1]),
        ("gbellmf", [1, 2, 3]),
        ("sigmf", [2, 1]),
        ("gauss2mf", [1, 0, 2, 1]),
        ("dsigmf", [1, 2, 3, 4]),
    ]:
        assert mf.to_matlab(mf.MATLAB[name](params)) == (name, [float(p) for p in params])
