"""Operators and hedges on hand-computed values."""

import numpy as np
import pytest

from fuzzyacc.fuzzy import FuzzyError
from fuzzyacc.fuzzy.hedges import HEDGES
from fuzzyacc.fuzzy.norms import SNORMS, TNORMS, snorm_name, tnorm_name

A, B = np.array([0.2, 0.6, 1.0, 0.0]), np.array([0.5, 0.7, 0.3, 0.0])


@pytest.mark.parametrize(
    ("name", "want"),
    [
        ("Minimum", [0.2, 0.6, 0.3, 0.0]),
        ("AlgebraicProduct", [0.1, 0.42, 0.3, 0.0]),
        ("BoundedDifference", [0.0, 0.3, 0.3, 0.0]),
        ("DrasticProduct", [0.0, 0.0, 0.3, 0.0]),
        ("EinsteinProduct", [0.1 / 1.4, 0.42 / 1.12, 0.3, 0.0]),
        ("HamacherProduct", [0.1 / 0.6, 0.42 / 0.88, 0.3, 0.0]),
        ("NilpotentMinimum", [0.0, 0.6, 0.3, 0.0]),
    ],
)
def test_tnorms(name, want):
    np.testing.assert_allclose(TNORMS[name](A, B), want)


@pytest.mark.parametrize(
    ("name", "want"),
    [
        ("Maximum", [0.5, 0.7, 1.0, 0.0]),
        ("AlgebraicSum", [0.6, 0.88, 1.0, 0.0]),
        ("BoundedSum", [0.7, 1.0, 1.0, 0.0]),
        ("DrasticSum", [1.0, 1.0, 1.0, 0.0]),
        ("EinsteinSum", [0.7 / 1.1, 1.3 / 1.42, 1.0, 0.0]),
        ("HamacherSum", [0.5 / 0.9, 0.46 / 0.58, 1.0, 0.0]),
        ("NilpotentMaximum", [0.5, 1.0, 1.0, 0.0]),
        ("NormalizedSum", [0.7, 1.0, 1.0, 0.0]),
        ("UnboundedSum", [0.7, 1.3, 1.3, 0.0]),
    ],
)
def test_snorms(name, want):
    np.testing.assert_allclose(SNORMS[name](A, B), want)


def test_matlab_aliases():
    assert tnorm_name("prod") == "AlgebraicProduct" and snorm_name("probor") == "AlgebraicSum"
    assert snorm_name("sum") == "UnboundedSum" and tnorm_name("none") is None
    with pytest.raises(FuzzyError, match="unknown T-norm"):
        tnorm_name("median")


@pytest.mark.parametrize(
    ("hedge", "x", "want"),
    [
        ("not", 0.3, 0.7),
        ("very", 0.3, 0.09),
        ("somewhat", 0.25, 0.5),
        ("extremely", 0.25, 0.125),
        ("extremely", 0.75, 0.875),
        ("seldom", 0.32, 0.4),
        ("seldom", 0.68, 0.6),
        ("any", 0.0, 1.0),
    ],
)
def test_hedges(hedge, x, want):
    assert float(HEDGES[hedge](np.array(x))) == pytest.approx(want)
