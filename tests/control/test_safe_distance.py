"""Safe-distance policies."""

import numpy as np
import pytest

from fuzzyacc.control import safe_distance
from fuzzyacc.control.safe_distance import policy_params
from fuzzyacc.units import kmh_to_ms


def test_constant_time_gap():
    p = policy_params("constant-time-gap")
    assert p["time_gap"] >= 0.8
    want = [p["standstill_gap"], p["standstill_gap"] + 20 * p["time_gap"]]
    np.testing.assert_allclose(safe_distance("constant-time-gap", [0.0, 20.0]), want)


def test_paper_preset_gives_79_m_at_80_kmh():
    assert safe_distance("paper", kmh_to_ms(80.0)) == pytest.approx(79.0, abs=0.3)


def test_variable_headway_grows_when_closing_or_braking():
    base = safe_distance("variable-headway", 25.0)
    assert safe_distance("variable-headway", 25.0, relative_speed=-5.0) > base
    assert safe_distance("variable-headway", 25.0, acceleration=-2.0) > base
    far = safe_distance("variable-headway", 25.0, relative_speed=-100.0)
    p = policy_params("variable-headway")
    assert far == pytest.approx(p["standstill_gap"] + p["max_time_gap"] * 25.0)


def test_unknown_policy_refused():
    with pytest.raises(ValueError, match="unknown safe-distance policy"):
        safe_distance("telepathy", 10.0)
