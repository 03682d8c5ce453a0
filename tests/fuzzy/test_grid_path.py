"""The grid path: engines on strong triangular partitions, evaluated cell by cell in
closed form, against the general exact path and against quadrature."""

import numpy as np
import pytest

from fuzzyacc.fuzzy import Engine, InputVariable, OutputVariable, RuleBlock
from fuzzyacc.fuzzy._kernels import _cell
from fuzzyacc.fuzzy._plan import build_plan
from fuzzyacc.fuzzy.io import builtin_engine
from fuzzyacc.fuzzy.terms import Trapezoid, Triangle


def partition(peaks, names):
    """Unit triangles with feet at the neighbours' peaks, half triangles at the ends."""
    ends = [peaks[0], *peaks, peaks[-1]]
    return {n: Triangle(ends[k], ends[k + 1], ends[k + 2]) for k, n in enumerate(names)}


def grid_engine(seed, n_inputs=2, conjunction="min", holes=0.0, weights=False, shuffle=True):
    """Irregular partitions, a random rule table (some cells empty, several rules on
    some), the terms declared out of order."""
    rng = np.random.default_rng(seed)

    def variable_terms(n):
        peaks = np.cumsum(rng.uniform(0.3, 2.0, n)) - 4.0
        names = [f"t{k}" for k in range(n)]
        terms = partition(list(peaks), names)
        order = rng.permutation(n) if shuffle else range(n)
        return {names[k]: terms[names[k]] for k in order}, (peaks[0] - 0.5, peaks[-1] + 0.5)

    inputs = []
    for i in range(n_inputs):
        terms, rng_ = variable_terms(int(rng.integers(3, 7)))
        inputs.append(InputVariable(f"x{i}", rng_, terms))
    outputs = []
    for o in range(2):
        terms, rng_ = variable_terms(int(rng.integers(3, 8)))
        outputs.append(OutputVariable(f"y{o}", rng_, terms))
    rules = []
    cells = np.stack(
        np.meshgrid(*[np.arange(len(v.terms)) for v in inputs], indexing="ij"), -1
    ).reshape(-1, n_inputs)
    for cell in cells:
        if rng.random() < holes:
            continue
        for _ in range(int(rng.integers(1, 3))):
            props = " and ".join(f"x{i} is t{k}" for i, k in enumerate(cell))
            outs = [o for o in outputs if rng.random() < 0.7] or outputs[:1]
            cons = " and ".join(f"{o.name} is t{rng.integers(len(o.terms))}" for o in outs)
            w = f" with {rng.uniform(0.2, 1):.3f}" if weights and rng.random() < 0.5 else ""
            rules.append(f"if {props} then {cons}{w}")
    block = RuleBlock(rules, conjunction=conjunction, implication="min")
    return Engine(inputs, outputs, [block])


def inputs_for(engine, n, seed=1):
    """Random points over and just beyond the partitions, and points on every peak."""
    rng = np.random.default_rng(seed)
    cols = []
    for v in engine.inputs:
        lo, hi = v.range
        x = rng.uniform(lo, hi, n)
        peaks = [t.params[1] for t in v.terms.values()]
        x[: n // 4] = rng.choice(peaks, n // 4)
        cols.append(x)
    return np.column_stack(cols)


def both_paths(engine, x):
    grid, general = build_plan(engine), build_plan(engine, grid=False)
    assert grid.args["g_on"][0] == 1 and general.args["g_on"][0] == 0
    (yg, bad_g), (yn, bad_n) = grid.run(x), general.run(x)
    assert bad_g == bad_n
    return yg, yn


@pytest.mark.parametrize("name", ["cc-liu", "fc-paper"])
def test_shipped_engines_take_the_grid_path_and_agree(name):
    engine = builtin_engine(name)
    x = np.random.default_rng(0).uniform(-3.5, 3.5, (50_000, 2))
    x[:2000] = np.round(x[:2000] * 2) / 2  # peaks and midpoints
    yg, yn = both_paths(engine, x)
    np.testing.assert_allclose(yg, yn, rtol=0, atol=1e-12)


@pytest.mark.parametrize(
    "seed, n_inputs, conjunction, holes, weights",
    [
        (1, 2, "min", 0.0, False),
        (2, 2, "prod", 0.2, True),
        (3, 3, "min", 0.3, True),
        (4, 1, "min", 0.0, False),
        (5, 3, "prod", 0.0, False),
    ],
)
def test_random_grid_engines_agree_with_the_general_path(
    seed, n_inputs, conjunction, holes, weights
):
    engine = grid_engine(seed, n_inputs, conjunction, holes, weights)
    yg, yn = both_paths(engine, inputs_for(engine, 20_000))
    assert np.array_equal(np.isnan(yg), np.isnan(yn))  # empty cells: the default, alike
    np.testing.assert_allclose(yg, yn, rtol=0, atol=1e-12)


def test_non_finite_inputs_fall_back_and_are_counted():
    engine = builtin_engine("fc-paper")
    x = np.array([[0.5, np.nan], [np.inf, 0.0], [0.2, 0.3]])
    (yg, bad), (yn, _) = build_plan(engine).run(x), build_plan(engine, grid=False).run(x)
    assert bad == 2
    np.testing.assert_allclose(yg[2], yn[2], atol=1e-12)


def test_engines_off_the_grid_keep_the_general_path():
    base = grid_engine(7)
    x0, x1 = base.inputs
    y0, y1 = base.outputs
    rules = [r.text() for r in base.rules]
    # a trapezoid among the input terms; a hedge in a rule; sum aggregation; a rule on
    # one input only; an overlap that is not a strong partition
    terms = dict(x0.terms)
    first = next(iter(terms))
    terms[first] = Trapezoid(-9, -8, -7, -6)
    cases = [
        Engine([InputVariable("x0", x0.range, terms), x1], [y0, y1], [RuleBlock(rules)]),
        Engine([x0, x1], [y0, y1], [RuleBlock([rules[0].replace(" is ", " is very ", 1)])]),
        Engine(
            [x0, x1],
            [OutputVariable("y0", y0.range, y0.terms, aggregation="sum"), y1],
            [RuleBlock(rules)],
        ),
        Engine([x0, x1], [y0, y1], [RuleBlock([rules[0].split(" and ", 1)[0] + " then y0 is t0"])]),
    ]
    for engine in cases:
        assert engine.plan is not None and engine.plan.args["g_on"][0] == 0
    wide = {k: Triangle(t.params[0] - 0.1, t.params[1], t.params[2]) for k, t in x1.terms.items()}
    off = Engine([x0, InputVariable("x1", x1.range, wide)], [y0, y1], [RuleBlock(rules)])
    assert off.plan.args["g_on"][0] == 0


def test_symmetric_sets_have_their_centroid_exactly_on_the_axis():
    # at the peak (0, 0) of fc-paper one rule fires fully: Kd is ZO, whose centroid is 0
    y = build_plan(builtin_engine("fc-paper")).run(np.array([[0.0, 0.0]]))[0]
    assert y[0, 2] == 0.0


def test_cell_integrals_against_quadrature():
    u = np.linspace(0.0, 1.0, 2_000_001)
    rng = np.random.default_rng(3)
    levels = [*rng.uniform(0, 1, (40, 2)), (0.5, 0.5), (1, 0), (0, 1), (1, 1), (0.3, 0.0)]
    for h0, h1 in levels:
        f = np.maximum(np.minimum(h0, 1 - u), np.minimum(h1, u))
        area, moment = _cell(float(h0), float(h1))  # scaled by 2 and 6
        assert area / 2 == pytest.approx(np.trapezoid(f, u), abs=1e-9)
        assert moment / 6 == pytest.approx(np.trapezoid((u - 0.5) * f, u), abs=1e-9)
