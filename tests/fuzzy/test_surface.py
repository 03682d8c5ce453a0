"""Control surfaces."""

import numpy as np
import pytest

from fuzzyacc.fuzzy import FuzzyError
from fuzzyacc.fuzzy.io import builtin_engine
from fuzzyacc.fuzzy.surface import control_surface


def test_surface_grid_matches_pointwise_evaluation():
    e = builtin_engine("fc-paper")
    s = control_surface(e, points=13)
    assert s.x_name == "E2" and s.y_name == "Vr" and s.z["Kp"].shape == (13, 13)
    i, j = 4, 9
    point = e.evaluate({"E2": s.x[j], "Vr": s.y[i]})
    assert s.z["Ki"][i, j] == point["Ki"]
    np.testing.assert_allclose(s.x, np.linspace(-3, 3, 13))


def test_surface_rejects_unknown_input():
    with pytest.raises(FuzzyError, match="no input 'speed'"):
        control_surface(builtin_engine("fc-paper"), "speed", "Vr")
