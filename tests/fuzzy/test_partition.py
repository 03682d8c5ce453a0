"""Strong triangular partitions read as widths and rebuilt from others: the outer
peaks stay, memberships still sum to one, and the same widths give the same engine."""

from __future__ import annotations

import numpy as np
import pytest

from fuzzyacc.errors import FormatError
from fuzzyacc.fuzzy.errors import FuzzyError
from fuzzyacc.fuzzy.io import builtin_engine
from fuzzyacc.fuzzy.partition import repartitioned, strong_partition, widths


def _var(engine, name):
    return next(v for v in (*engine.inputs, *engine.outputs) if v.name == name)


def test_widths_of_the_papers_partition_and_a_moved_one():
    engine = builtin_engine("fc-paper")
    assert widths(_var(engine, "E2")) == [1.0] * 6
    moved = repartitioned(engine, {"E2": [2, 1, 1, 1, 1, 2], "Kd": [1, 1, 3, 3, 1, 1]})
    peaks, _ = strong_partition(_var(moved, "E2"))
    assert np.array_equal(peaks, [-3, -1.5, -0.75, 0, 0.75, 1.5, 3])
    for name in ("E2", "Kd"):
        x = np.linspace(-3, 3, 601)
        total = sum(t.membership(x) for t in _var(moved, name).terms.values())
        assert np.allclose(total, 1.0, atol=1e-12)  # still a strong partition
    assert _var(moved, "Vr").terms == _var(engine, "Vr").terms  # the others as they were
    x = np.array([[0.7, -1.2], [2.5, 0.3]])
    assert not np.allclose(moved(x), engine(x))


def test_the_same_widths_give_the_same_engine():
    engine = builtin_engine("fc-paper")
    same = repartitioned(engine, {"E2": [1.0] * 6, "Vr": [3.0] * 6})  # any scale
    x = np.random.default_rng(1).uniform(-3, 3, (200, 2))
    assert np.array_equal(same(x), engine(x))


@pytest.mark.parametrize(("given", "says"), [
    ({"E2": [1, 1, 1]}, "6 positive widths"),
    ({"E2": [1, 1, 0, 1, 1, 1]}, "6 positive widths"),
    ({"E3": [1] * 6}, "no such variable"),
])  # fmt: skip
def test_mistakes(given, says):
    with pytest.raises(FuzzyError, match=says):
        repartitioned(builtin_engine("fc-paper"), given)


def test_settings_name_the_field_of_a_bad_partition():
    from fuzzyacc.control.settings import settings_from_mapping

    bad = settings_from_mapping({"following": {"partitions": {"E3": [1] * 6}}}, "mine.yaml")
    with pytest.raises(FormatError, match=r"mine.yaml: following.partitions: E3: no such"):
        bad.engine("following")
