"""The paper's FC rule base in our engine against scikit-fuzzy and pyfuzzylite built by hand."""

import numpy as np
import pytest

from fuzzyacc.fuzzy.io import builtin_engine


@pytest.fixture(scope="module")
def comparison(peers):
    engine = builtin_engine("fc-paper")
    rules = [
        [r.propositions()[0].term, r.propositions()[1].term, *(c.term for c in r.consequents)]
        for r in engine.rules
    ]
    x = np.random.default_rng(42).uniform(-3, 3, (150, 2))
    x[:49] = np.array(np.meshgrid(np.arange(-3, 4), np.arange(-3, 4))).reshape(2, -1).T
    theirs = peers(
        "paper_fc.py", stdin={"rules": rules, "inputs": x.tolist(), "skfuzzy_points": 601}
    )
    return engine, x, {k: np.array(v) for k, v in theirs.items()}


def test_pyfuzzylite_like_with_like(comparison):
    engine, x, theirs = comparison
    ours = engine.with_outputs(resolution=1000)(x)
    np.testing.assert_allclose(ours, theirs["pyfuzzylite"], atol=1e-9)


def test_pyfuzzylite_within_its_discretisation(comparison):
    engine, x, theirs = comparison
    err = np.abs(engine(x) - theirs["pyfuzzylite"])
    # 1000 cells over a width of 6: the midpoint rule's error is of order (6/1000)^2
    assert err.max() < 1e-4
    assert err.max() > 1e-9  # the difference is theirs: it is there, and it is small


def test_skfuzzy_within_its_discretisation(comparison):
    engine, x, theirs = comparison
    err = np.abs(engine(x) - theirs["skfuzzy"])
    # scikit-fuzzy samples the universe every 0.01: corners on the grid are exact, the
    # clipping kinks between grid points are not
    assert err.max() < 1e-3
    on_grid = np.abs(engine(x[:49]) - theirs["skfuzzy"][:49])  # term peaks: exact in both
    assert on_grid.max() < 1e-12
