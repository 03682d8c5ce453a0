"""Gain tables: the closed loop interpolating tabulated fuzzy surfaces instead of
evaluating the engines; how close it stays to exact evaluation."""

import numpy as np
import pytest

from fuzzyacc.control.settings import load_settings, shipped_settings
from fuzzyacc.scenario.paper import PAPER
from fuzzyacc.sim.closed_loop import simulate


@pytest.fixture(scope="module")
def paper():
    return load_settings("paper")


@pytest.fixture(scope="module")
def exact(paper):
    return simulate(PAPER.values(), settings=paper)


@pytest.mark.parametrize("points, speed_kmh, a_des", [(61, 0.1, 0.06), (241, 0.01, 0.01)])
def test_tables_converge_to_exact_evaluation(exact, paper, points, speed_kmh, a_des):
    """The paper's structure on the paper's tests (the figures acc.yaml quotes)."""
    settings = paper.model_copy(update={"gain_table": points})
    tab = simulate(PAPER.values(), settings=settings)
    assert np.abs(tab.speed - exact.speed).max() * 3.6 < speed_kmh
    assert np.abs(tab.a_des - exact.a_des).max() < a_des


def test_the_shipped_defaults_tables_converge_too():
    """The shipped defaults: at 241 points closer than at 61 (0.019 against 0.058 km/h
    when measured: the planner's and the floor's switching, not the table's resolution,
    set what is left) and within the 61-point bound above."""
    exact = simulate(PAPER.values())
    errors = []
    for points in (61, 241):
        settings = shipped_settings().model_copy(update={"gain_table": points})
        errors.append(np.abs(simulate(PAPER.values(), settings=settings).speed - exact.speed).max())
    assert errors[1] < errors[0] and errors[1] * 3.6 < 0.1, errors


def test_table_of_the_engine_is_the_engine_at_the_grid_points():
    from fuzzyacc.control.acc import ACC

    acc = ACC([20.0], 0.02, settings=shipped_settings().model_copy(update={"gain_table": 7}))
    table = acc.fc.table(7)
    grid = np.linspace(-3, 3, 7)
    np.testing.assert_allclose(table[2, 5], acc.fc.engine(np.array([[grid[2], grid[5]]]))[0])
