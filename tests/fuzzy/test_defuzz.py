"""Defuzzifiers on sets whose answer is known by hand; exactness and error bounds."""

import itertools

import numpy as np
import pytest

from fuzzyacc.fuzzy import Engine, InputVariable, OutputVariable, RuleBlock, defuzz, mf
from fuzzyacc.fuzzy.terms import Rectangle, Trapezoid, Triangle


def one_output(
    terms, rules, defuzzifier="centroid", implication="min", aggregation="max", resolution=None
):
    """An engine whose input 'x' (one Ramp-free partition) sets the activation levels."""
    inp = InputVariable(
        "x", (0, 1), {"lo": mf.trimf([0, 0, 1]), "hi": mf.trimf([0, 1, 1]), "one": Rectangle(0, 1)}
    )
    out = OutputVariable(
        "y", (0, 10), terms, defuzzifier=defuzzifier, aggregation=aggregation, resolution=resolution
    )
    return Engine([inp], [out], [RuleBlock(rules, implication=implication)])


def test_centroid_of_full_triangle_is_mean_of_corners():
    e = one_output({"A": Triangle(1, 2, 6)}, ["if x is one then y is A"])
    assert e(np.array([[0.3]]))[0, 0] == pytest.approx(3.0, abs=1e-14)


def test_centroid_of_clipped_triangle_by_hand():
    # triangle (0, 4, 8) clipped at 0.5 -> trapezoid (0, 2, 6, 8) of height 0.5: centroid 4
    # triangle (0, 2, 10) clipped at 0.5 -> trapezoid (0, 1, 6, 10): centroid by formula
    e = one_output({"A": Triangle(0, 2, 10)}, ["if x is lo then y is A"])
    a, b, c, d = 0, 1, 6, 10
    want = (c**2 + d**2 + c * d - a**2 - b**2 - a * b) / (3 * (c + d - a - b))
    assert e(np.array([[0.5]]))[0, 0] == pytest.approx(want, abs=1e-13)


def test_max_of_two_overlapping_clipped_triangles_by_hand():
    # A=(0,2,4) at 1, B=(2,4,6) clipped at 0.5: the union's vertices are
    # (0,0) (2,1) (3,.5) (5,.5) (6,0): A falls to 0.5 at x=3 where clipped B takes over
    e = one_output(
        {"A": Triangle(0, 2, 4), "B": Triangle(2, 4, 6)},
        ["if x is one then y is A", "if x is lo then y is B"],
    )
    xs = np.array([0, 2, 3, 5, 6.0])
    ys = np.array([0, 1, 0.5, 0.5, 0])
    area = float(np.sum(np.diff(xs) * (ys[1:] + ys[:-1]) / 2))
    moment = sum(
        (xs[i + 1] - xs[i])
        * (ys[i] * (2 * xs[i] + xs[i + 1]) + ys[i + 1] * (xs[i] + 2 * xs[i + 1]))
        / 6
        for i in range(4)
    )
    assert e(np.array([[0.5]]))[0, 0] == pytest.approx(moment / area, abs=1e-13)
    e2 = one_output(e.outputs[0].terms, [str(r.text()) for r in e.rules], defuzzifier="bisector")
    # bisector: area 3.0, half 1.5; the area left of 2 is 1, the trapezoid on [2, 3]
    # adds 0.75, so the split lies in (2, 3): 1 + (x-2) - (x-2)^2/4 = 1.5
    half = area / 2
    fine = np.linspace(0, 6, 600001)
    f = np.interp(fine, xs, ys)
    cum = np.concatenate([[0], np.cumsum((f[1:] + f[:-1]) / 2 * np.diff(fine))])
    assert e2(np.array([[0.5]]))[0, 0] == pytest.approx(np.interp(half, cum, fine), abs=1e-6)
    assert e2(np.array([[0.5]]))[0, 0] == pytest.approx(4 - np.sqrt(2), abs=1e-12)


@pytest.mark.parametrize(("method", "want"), [("som", 2.0), ("lom", 6.0), ("mom", 4.0)])
def test_maxima_of_a_plateau(method, want):
    e = one_output({"A": Trapezoid(1, 2, 6, 9)}, ["if x is one then y is A"], defuzzifier=method)
    assert e(np.array([[0.5]]))[0, 0] == pytest.approx(want, abs=1e-12)


def test_product_implication_and_sum_aggregation_exact():
    e = one_output(
        {"A": Triangle(0, 2, 4), "B": Triangle(2, 4, 6)},
        ["if x is hi then y is A", "if x is lo then y is B"],
        implication="prod",
        aggregation="sum",
    )
    # scaled triangles add: centroid = (0.25*area_A*2 + 0.75*area_B*4) / (0.25 a_A + 0.75 a_B)
    assert e.is_exact("y")
    assert e(np.array([[0.25]]))[0, 0] == pytest.approx((0.25 * 2 + 0.75 * 4) / 1.0, abs=1e-13)


def test_no_rule_fires_gives_default():
    e = one_output({"A": Triangle(0, 2, 4)}, ["if x is hi then y is A"])
    assert np.isnan(e(np.array([[0.0]]))[0, 0])
    assert e.with_outputs(default=7.0)(np.array([[0.0]]))[0, 0] == 7.0


def fc_like(resolution=None, implication="min"):
    rng = np.random.default_rng(5)
    terms = {f"T{k}": mf.trimf(sorted(rng.uniform(-3, 3, 3))) for k in range(6)}
    rules = [f"if x is T{k} then y is T{(k * 5) % 6}" for k in range(6)]
    out = OutputVariable("y", (-3, 3), dict(terms), resolution=resolution)
    return Engine(
        [InputVariable("x", (-3, 3), terms)], [out], [RuleBlock(rules, implication=implication)]
    )


@pytest.mark.parametrize("implication", ["min", "prod"])
def test_exact_agrees_with_midpoint_rule_and_error_shrinks_quadratically(implication):
    x = np.linspace(-3, 3, 301)[:, None]
    exact = fc_like(implication=implication)(x)
    errors = []
    for n in (100, 1000, 10_000, 100_000):
        grid = fc_like(resolution=n, implication=implication)(x)
        ok = ~np.isnan(exact)
        errors.append(np.max(np.abs(grid[ok] - exact[ok])))
    # the midpoint rule converges to the exact value, second order away from kinks
    assert all(a / b > 20 for a, b in itertools.pairwise(errors[1:]))
    assert errors[-1] < 1e-6


def test_error_bound_holds_for_smooth_sets():
    inp = InputVariable("x", (0, 10), {"a": mf.gaussmf([2, 2]), "b": mf.gaussmf([2, 8])})
    out = OutputVariable("y", (0, 30), {"lo": mf.gaussmf([4, 5]), "hi": mf.gbellmf([5, 2, 25])})
    e = Engine([inp], [out], [RuleBlock(["if x is a then y is lo", "if x is b then y is hi"])])
    assert not e.is_exact("y")
    x = np.linspace(0, 10, 41)[:, None]
    bound = e.centroid_error_bound(x)
    assert np.all(np.isfinite(bound)) and np.all(bound > 0)
    reference = e.with_outputs(resolution=2_000_000)(x)
    err = np.abs(e(x) - reference)
    assert np.all(err <= bound)
    assert np.all(err < 1e-6)  # the measured error at 10^4 cells, far inside the bound


def test_exact_outputs_have_zero_bound():
    e = fc_like()
    assert np.all(e.centroid_error_bound(np.zeros((3, 1))) == 0)


def test_midpoints_match_fuzzylite_placement():
    np.testing.assert_allclose(defuzz.midpoints(0, 1, 4), [0.125, 0.375, 0.625, 0.875])
