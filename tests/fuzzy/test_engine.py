"""The engine: batch semantics, input handling, and the compiled path against numpy."""

import math

import numpy as np
import pytest

from fuzzyacc.fuzzy import Engine, FuzzyError, InputVariable, OutputVariable, RuleBlock, mf
from fuzzyacc.fuzzy.io import builtin_engine
from fuzzyacc.fuzzy.terms import Constant, Linear, Trapezoid, Triangle


@pytest.fixture(scope="module")
def fc():
    return builtin_engine("fc-paper")


def test_fc_paper_is_compiled_and_exact(fc):
    assert fc.plan is not None
    assert all(fc.is_exact(n) for n in fc.output_names)
    assert len(fc.rules) == 49


def test_batch_shapes(fc):
    x = np.random.default_rng(0).uniform(-3, 3, (4, 5, 2))
    y = fc(x)
    assert y.shape == (4, 5, 3)
    np.testing.assert_array_equal(y[2, 3], fc(x[2, 3][None, :])[0])
    out = fc.evaluate({"E2": x[..., 0], "Vr": 0.5})
    assert out["Kp"].shape == (4, 5)
    one = fc.evaluate({"E2": 0.2, "Vr": 0.1})  # every input a scalar: floats
    assert all(type(v) is float for v in one.values())
    assert one["Kp"] == float(fc(np.array([[0.2, 0.1]]))[0, 0])


def test_peak_cells_reproduce_the_table(fc):
    # at the peaks of a strong partition one rule fires fully: output = its terms' centroids
    centroid = {"NB": -8 / 3, "NM": -2, "NS": -1, "ZO": 0, "PS": 1, "PM": 2, "PB": 8 / 3}
    y = fc(np.array([[-2.0, 1.0], [0.0, 3.0]]))
    # row NM, column PS of Figure 13: ZO ZO PS; row ZO, column PB: NB NB PM
    np.testing.assert_allclose(y[0], [centroid["ZO"], centroid["ZO"], centroid["PS"]], atol=1e-13)
    np.testing.assert_allclose(y[1], [centroid["NB"], centroid["NB"], centroid["PM"]], atol=1e-13)


def test_inputs_outside_the_universe_are_clamped(fc):
    np.testing.assert_array_equal(fc(np.array([[7.0, -9.0]])), fc(np.array([[3.0, -3.0]])))


def test_nan_or_inf_input_is_refused_by_name(fc):
    with pytest.raises(FuzzyError, match="input 'Vr' has NaN"):
        fc(np.array([[0.0, np.nan]]))
    with pytest.raises(FuzzyError, match="input 'E2' has NaN or infinite"):
        fc.evaluate({"E2": np.inf, "Vr": 0})


def test_wrong_inputs_are_refused(fc):
    with pytest.raises(FuzzyError, match="last axis 2"):
        fc(np.zeros((3, 3)))
    with pytest.raises(FuzzyError, match="missing"):
        fc.evaluate({"E2": 1.0})
    with pytest.raises(FuzzyError, match=r"unknown \['E3'\] \(did you mean E2\?\)"):
        fc.evaluate({"E3": 1.0, "Vr": 0.0})


def random_engine(
    seed: int,
    hedges: bool,
    connectives: str,
    implication: str,
    aggregation: str,
    weighted: bool = False,
) -> Engine:
    rng = np.random.default_rng(seed)

    def tri():
        return Triangle(*np.sort(rng.uniform(-2, 2, 3)))

    def trap():
        return Trapezoid(*np.sort(rng.uniform(-2, 2, 4)))

    inputs = [
        InputVariable(f"x{i}", (-2, 2), {f"t{k}": (tri() if k % 2 else trap()) for k in range(4)})
        for i in range(3)
    ]
    if weighted:
        outs = [
            OutputVariable(
                "y",
                (-5, 5),
                {
                    f"t{k}": Linear(rng.normal(size=4)) if k % 2 else Constant(rng.normal())
                    for k in range(4)
                },
                defuzzifier="wtaver",
                aggregation=None,
            )
        ]
    else:
        outs = [
            OutputVariable(
                f"y{o}", (-2, 2), {f"t{k}": tri() for k in range(5)}, aggregation=aggregation
            )
            for o in range(2)
        ]
    rules = []
    words = ["", "not ", "very ", "somewhat ", "extremely ", "seldom "] if hedges else [""]
    for _ in range(25):
        n = rng.integers(1, 4)
        conn = connectives if connectives != "mixed" else rng.choice(["and", "or"])
        props = [
            f"x{i} is {rng.choice(words)}t{rng.integers(4)}"
            for i in rng.choice(3, n, replace=False)
        ]
        cons = [
            f"{o.name} is {rng.choice(words) if not weighted else ''}t{rng.integers(4)}"
            for o in outs
        ]
        w = f" with {rng.uniform(0.2, 1):.3f}" if rng.random() < 0.3 else ""
        rules.append(f"if {f' {conn} '.join(props)} then {' and '.join(cons)}{w}")
    conj = "min" if implication == "min" else "prod"
    block = RuleBlock(
        rules,
        conjunction=conj,
        disjunction="max" if conj == "min" else "probor",
        implication=implication,
    )
    return Engine(inputs, outs, [block])


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize(
    ("hedges", "connectives", "implication", "aggregation", "weighted"),
    [
        (False, "and", "min", "max", False),
        (True, "and", "prod", "max", False),
        (True, "or", "min", "sum", False),
        (True, "and", "min", "sum", False),
        (False, "and", "min", "max", True),
        (True, "or", "min", "max", True),
    ],
)
def test_compiled_path_equals_numpy_path(
    seed, hedges, connectives, implication, aggregation, weighted
):
    e = random_engine(seed, hedges, connectives, implication, aggregation, weighted)
    assert e.plan is not None
    x = np.random.default_rng(seed + 100).uniform(-2.5, 2.5, (3000, 3))
    # include every input-term corner, where membership definitions are most delicate
    corners = np.concatenate([t.vertices()[0] for v in e.inputs for t in v.terms.values()])
    x = np.concatenate([x, np.column_stack([corners] * 3)])
    fast = e(x)
    slow = e._finish(e._evaluate_numpy(x))
    np.testing.assert_allclose(fast, slow, rtol=0, atol=1e-12, equal_nan=True)
    assert np.isfinite(fast).mean() > 0.5  # the comparison is not vacuous


def test_mixed_connectives_run_on_numpy_path():
    e = random_engine(1, True, "mixed", "min", "max")
    x = np.random.default_rng(1).uniform(-2, 2, (50, 3))
    assert e(x).shape == (50, 2)


def test_single_sample_equals_batch(fc):
    x = np.random.default_rng(3).uniform(-3, 3, (20, 2))
    batch = fc(x)
    single = np.array([fc(row[None, :])[0] for row in x])
    np.testing.assert_array_equal(batch, single)


def test_parallel_and_serial_kernels_agree(fc):
    x = np.random.default_rng(4).uniform(-3, 3, (10_000, 2))  # above the parallel threshold
    np.testing.assert_array_equal(fc(x), np.concatenate([fc(c) for c in np.split(x, 10)]))


def output_engine(**kw):
    inp = InputVariable("x", (0, 1), {"a": mf.trimf([0.5, 1, 1])})
    out = OutputVariable("y", (0, 1), {"b": mf.trimf([0, 0.5, 1])}, **kw)
    return Engine([inp], [out], [RuleBlock(["if x is a then y is b"])])


def test_lock_previous_then_default_then_lock_range():
    e = output_engine(lock_previous=True)
    y = e(np.array([[0.2], [0.9], [0.1], [0.0]]))[:, 0]
    assert math.isnan(y[0]) and y[1] == pytest.approx(0.5) and y[2] == y[3] == y[1]
    assert e(np.array([[0.1]]))[0, 0] == pytest.approx(0.5)  # remembered across calls
    e.reset()
    assert math.isnan(e(np.array([[0.1]]))[0, 0])
    assert output_engine(default=0.25)(np.array([[0.1]]))[0, 0] == 0.25
    both = output_engine(default=0.25, lock_previous=True)
    assert both.plan is not None
    np.testing.assert_allclose(both(np.array([[0.1], [0.9], [0.1]]))[:, 0], [0.25, 0.5, 0.5])


def test_engine_validation_messages():
    inp = InputVariable("x", (0, 1), {"a": mf.trimf([0, 0.5, 1])})
    out = OutputVariable("y", (0, 1), {"b": mf.trimf([0, 0.5, 1])})
    with pytest.raises(FuzzyError, match="input 'x' has no term 'c'"):
        Engine([inp], [out], [RuleBlock(["if x is c then y is b"])])
    with pytest.raises(FuzzyError, match="no output variable 'z'"):
        Engine([inp], [out], [RuleBlock(["if x is a then z is b"])])
    with pytest.raises(FuzzyError, match="range must be finite with min < max"):
        InputVariable("x", (1, 0), {"a": mf.trimf([0, 0.5, 1])})
    with pytest.raises(FuzzyError, match="unknown defuzzifier"):
        OutputVariable("y", (0, 1), {"b": mf.trimf([0, 0.5, 1])}, defuzzifier="median")
    with pytest.raises(FuzzyError, match="uses 'and' but the block has no conjunction"):
        RuleBlock(["if x is a and x is a then y is b"], conjunction=None)
